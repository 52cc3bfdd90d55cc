"""Vector glue shared by the algorithms: the temporary GeoPackages that GDAL rasterizes onto a grid.

* :func:`vector_source` — a vector parameter's source with features (fails naming the parameter);
* :func:`write_gpkg` — (value, WKB) rows → a one-field GeoPackage layer in a CRS (WKT);
* :func:`write_value_polygons` — the polygons of a source with a numeric ``value`` per feature.
"""

from __future__ import annotations

from typing import Callable, Iterable, List, Optional, Tuple

from osgeo import ogr, osr
from qgis.core import QgsCoordinateReferenceSystem, QgsFeatureRequest

from ..i18n_support import tr
from . import raster_io as rio


def vector_source(alg, parameters, name: str, context):
    """The feature source of parameter ``name``; fails if it cannot be read or has no features."""
    source = alg.parameterAsSource(parameters, name, context)
    if source is None:
        alg.fail(tr("{0}: the vector layer could not be read.").format(name))
    if source.featureCount() == 0:
        alg.fail(tr("{0}: the vector layer has no features.").format(name))
    return source


def write_gpkg(path: str, wkt: str, rows: Iterable[Tuple[float, bytes]], field: str = "value",
               integer: bool = False, layer: str = "polygons") -> str:
    """Write ``rows`` of (value, WKB geometry) as layer ``layer`` of a new GeoPackage ``path``.

    The one attribute ``field`` is a real (an integer when ``integer``); the layer's CRS is ``wkt``.
    """
    ds = ogr.GetDriverByName("GPKG").CreateDataSource(path)
    srs = osr.SpatialReference()
    srs.ImportFromWkt(wkt)
    lyr = ds.CreateLayer(layer, srs, ogr.wkbUnknown)
    lyr.CreateField(ogr.FieldDefn(field, ogr.OFTInteger if integer else ogr.OFTReal))
    defn = lyr.GetLayerDefn()
    lyr.StartTransaction()
    for value, wkb in rows:
        feat = ogr.Feature(defn)
        feat.SetGeometry(ogr.CreateGeometryFromWkb(bytes(wkb)))
        feat.SetField(field, value)
        lyr.CreateFeature(feat)
    lyr.CommitTransaction()
    ds = None
    return path


def write_value_polygons(alg, source, name: str, workdir: str, value_of: Callable, order: bool = False,
                         problems: Optional[List] = None, problem_message: str = "{0}",
                         empty_message: Optional[str] = None) -> str:
    """Copy the polygons of ``source`` (parameter ``name``) with ``value`` = value_of(feature) to a GPKG.

    Features without geometry, or whose value is None, are skipped.  ``value_of`` may append to
    ``problems``; if it did, fail with ``problem_message`` (the first ten).  No polygon left: fail
    with ``empty_message`` (default: no polygon with a usable value).  ``order``: rows sorted by
    value, so that the largest value wins where GDAL burns overlapping polygons.
    """
    crs = source.sourceCrs()
    if not crs.isValid():
        alg.fail(tr("{0}: the vector layer has no valid CRS.").format(name))
    rows = []
    for f in source.getFeatures(QgsFeatureRequest()):
        if not f.hasGeometry():
            continue
        value = value_of(f)
        if value is None:
            continue
        rows.append((float(value), f.geometry().asWkb()))
    if problems:
        alg.fail(problem_message.format("; ".join(str(p) for p in problems[:10])))
    if not rows:
        alg.fail(empty_message or tr("{0}: no polygon with a usable value.").format(name))
    if order:
        rows.sort(key=lambda r: r[0])  # burnt in order: the largest value wins where polygons overlap
    path = rio.temp_path(name.lower(), ".gpkg", workdir)
    return write_gpkg(path, crs.toWkt(QgsCoordinateReferenceSystem.WKT_PREFERRED_GDAL), rows)
