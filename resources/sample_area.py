"""A deterministic, realistic small boreal sample area — the embedded default of the demo.

``generate(out_dir)`` writes, in ETRS-TM35FIN (EPSG:3067), a 5 km × 4 km area near
x 380000–385000, y 6670000–6674000 (10 m cells, 400 × 500 by default):

* ``dem.tif`` — float32 heights, m (about 80–160 m): smooth hills (sums of Gaussians, some
  flanks steeper than the 8.5° lateral limit of §3.1.1), an esker ridge, a flat bog, a lake
  basin with a level water surface, gentle smoothed noise;
* ``soil.tif`` — uint8 soil codes of ``resources/soils.csv`` (nodata 0), as a Finnish till
  terrain: sandy (coarse) till (17) on the hills and ridges, silty (fine-grained) till (15) in
  the hollows and on the lower slopes (ground more than :data:`FINE_TILL_HOLLOW_M` below its
  surroundings' mean height within ~200 m), peat (14) in the bog, sand (3) on the esker, lean
  clay (8) in the lowlands, mud (12) on the lake bottom;
* ``volume.tif`` — float32 growing stock, m³/ha (nodata −9999), for a volume-weighted stand
  centre;
* ``sample_area.gpkg`` with layers ``stands`` (polygons: stand_id, volume_m3, main_species,
  development_class, area_ha, and the Finnish Forest Centre's (Metsäkeskus) stand fields
  ``soiltype``, ``drainagestate``, ``fertilityclass`` with the codes of
  ``resources/metsakeskus_soiltypes.csv`` / ``metsakeskus_drainage.csv``, from the soil at the
  stand's centroid: :data:`METSAKESKUS_STANDS`), ``roads`` (lines, DIGIROAD-like: road_id, road_class, name,
  surface) and ``water`` (lake polygon: water_id, name, blue_ice_cm, snow_ice_cm);
* ``temperatures.csv`` — a winter of daily mean air temperatures and snow depths
  (``date,temp_c,snow_m``), 2022-10-15 … 2023-05-31, for the frost-depth algorithm.

Everything derives from ``numpy.random.default_rng(seed)`` and closed-form shapes, so two
runs give identical rasters (byte-identical GeoTIFFs) and identical features.  Pure numpy,
scipy and GDAL: no QGIS import.

Command line: ``python -m resources.sample_area OUT_DIR [--rows R --cols C --cell M --seed S]``
(from the repository root) or ``python resources/sample_area.py OUT_DIR``.
"""

from __future__ import annotations

import argparse
import contextlib
import csv
import datetime as dt
import json
import math
import os
import sys
from typing import Dict, List, Sequence, Tuple

import numpy as np
from osgeo import gdal, ogr, osr
from scipy import ndimage

__all__ = [
    "EPSG",
    "ORIGIN",
    "SOIL_CODES",
    "METSAKESKUS_STANDS",
    "ROAD_CLASSES",
    "generate",
    "terrain_arrays",
]

EPSG = 3067
"""ETRS89 / TM35FIN(E,N), the Finnish national projected CRS."""

ORIGIN = (380000.0, 6674000.0)
"""Upper-left corner (x, y) of the area, m in EPSG:3067."""

SOIL_CODES = {"sand": 3, "lean_clay": 8, "mud": 12, "peat": 14, "silty_till": 15, "sandy_till": 17}
"""Codes of ``resources/soils.csv`` used by the sample area."""

FINE_TILL_HOLLOW_M = 1.0
"""Till lying more than this (m) below the Gaussian-weighted mean height of its surroundings (σ ≈ 200 m
at the default size) is fine-grained (silty) till: in Finnish till terrain the fines washed from the
slopes collect in the hollows and on the lower slopes, the coarse (sandy) till stays on the hills and
ridges (Geological Survey of Finland's till descriptions; Metsäkeskus soil types 21 and 11)."""

METSAKESKUS_STANDS = {
    # soils.csv code: (soiltype, drainagestate, fertilityclass) of a stand on that soil
    SOIL_CODES["sandy_till"]: (11, 1, 3),  # coarse till, undrained mineral soil, fresh heath (tuore kangas)
    SOIL_CODES["silty_till"]: (21, 1, 2),  # fine till, undrained, herb-rich heath (lehtomainen kangas)
    SOIL_CODES["sand"]: (12, 1, 5),  # coarse sorted soil (the esker), undrained, dry heath (kuiva kangas)
    SOIL_CODES["lean_clay"]: (24, 3, 2),  # clay soil, drained mineral soil, herb-rich heath (lehtomainen kangas)
    SOIL_CODES["peat"]: (62, 6, 5),  # sphagnum peat, undrained mire, poor (the bog)
    SOIL_CODES["mud"]: (80, 1, 3),  # gyttja (a stand on the lake shore)
}
"""Metsäkeskus stand codes per sample soil; each soiltype maps back to the same soils.csv code through
resources/metsakeskus_soiltypes.csv (SOIL_CODE_LIST = metsakeskus; a unit test checks it)."""

ROAD_CLASSES = {3: "regional road", 6: "private forest road", 7: "winter / tractor road"}
"""DIGIROAD-like functional classes (toiminnallinen luokka) of the sample roads."""

SOIL_NODATA = 0
FLOAT_NODATA = -9999.0

# Shapes in area coordinates: u east from the west edge, v north from the south edge, metres,
# for the default 5000 m × 4000 m extent.  Other sizes scale them (see _scale).
_HILLS = (  # (u, v, amplitude m, sigma m)
    (900.0, 3300.0, 58.0, 420.0),
    (4300.0, 3350.0, 48.0, 330.0),
    (1950.0, 2750.0, 40.0, 300.0),
    (4200.0, 1250.0, 52.0, 190.0),  # steep: flanks ≈ 9–10°, beyond the lateral limit
    (600.0, 950.0, 30.0, 280.0),
    (3000.0, 3750.0, 26.0, 230.0),
)
_LAKE = (1600.0, 1500.0, 470.0, 300.0, 0.35)  # centre u, v, semi-axes a, b, rotation rad
_BOG = (3300.0, 2800.0, 520.0, 330.0, -0.25)
_ESKER = ((2750.0, 450.0), (3650.0, 1900.0), 9.0, 55.0)  # end points, height m, half-width m
_ROADS = (
    # (road_id, class, name, surface, vertices (u, v))
    (1, 3, "Metsäkyläntie", "paved",
     ((-150.0, 330.0), (900.0, 280.0), (1800.0, 360.0), (2500.0, 300.0), (3600.0, 250.0),
      (4400.0, 340.0), (5150.0, 300.0))),
    (2, 6, "Kivikorventie", "gravel",
     ((2500.0, 300.0), (2440.0, 900.0), (2600.0, 1500.0), (2520.0, 2200.0), (2650.0, 2900.0),
      (2560.0, 3650.0))),
    (3, 6, "Suonlaidantie", "gravel",
     ((2520.0, 2200.0), (3100.0, 2150.0), (3800.0, 2260.0), (4650.0, 2180.0))),
    (4, 7, "Lammenpolku", "unpaved",
     ((900.0, 280.0), (880.0, 900.0), (960.0, 1500.0), (900.0, 2050.0))),
)
_SPECIES = ("pine", "spruce", "birch")
_DEV_CLASSES = ("02", "03", "04", "05")  # Finnish development classes: 02 young, 03 advanced thinning,
# 04 mature, 05 shelterwood / seed tree


def _ellipse_distance(u, v, spec) -> np.ndarray:
    """Normalised elliptic radius (1 on the ellipse) of points (u, v) for (cu, cv, a, b, rot)."""
    cu, cv, a, b, rot = spec
    du, dv = u - cu, v - cv
    c, s = math.cos(rot), math.sin(rot)
    p = (du * c + dv * s) / a
    q = (-du * s + dv * c) / b
    return np.sqrt(p * p + q * q)


def _smoothstep(x) -> np.ndarray:
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def _segment_distance(u, v, p0, p1) -> np.ndarray:
    (u0, v0), (u1, v1) = p0, p1
    du, dv = u1 - u0, v1 - v0
    t = np.clip(((u - u0) * du + (v - v0) * dv) / (du * du + dv * dv), 0.0, 1.0)
    return np.hypot(u - (u0 + t * du), v - (v0 + t * dv))


def _scale(rows: int, cols: int, cell: float) -> Tuple[float, float]:
    """Scale factors (su, sv) of the shapes from the default 5000 × 4000 m extent."""
    return cols * cell / 5000.0, rows * cell / 4000.0


def _water_level_m(z: np.ndarray, lake: np.ndarray) -> float:
    ring = ndimage.binary_dilation(lake, iterations=2) & ~lake
    return float(np.round(np.percentile(z[ring], 5) - 0.5, 2))


def terrain_arrays(size: Tuple[int, int] = (400, 500), cell: float = 10.0, seed: int = 42,
                   fine_till: bool = True) -> Dict[str, object]:
    """The sample rasters as arrays: ``dem`` (m), ``soil`` (codes), ``volume`` (m³/ha), masks and levels.

    Row 0 is the northern edge.  ``lake``/``bog``/``esker`` are boolean masks; ``water_level_m``
    the lake surface height.  ``fine_till=False``: every till is sandy till (the area before the
    fine-grained till of the hollows; the declared test cases keep it as their input).
    """
    rows, cols = (int(size[0]), int(size[1]))
    if rows < 20 or cols < 20:
        raise ValueError(f"sample area must be at least 20 × 20 cells, got {rows} × {cols}")
    rng = np.random.default_rng(seed)
    su, sv = _scale(rows, cols, cell)
    sm = math.sqrt(su * sv)
    u = (np.arange(cols) + 0.5) * cell
    v = (rows - np.arange(rows) - 0.5) * cell
    uu, vv = np.meshgrid(u, v)

    z = 96.0 + 0.0025 * uu - 0.0015 * vv
    for hu, hv, amp, sigma in _HILLS:
        sig = sigma * sm
        z += amp * np.exp(-((uu - hu * su) ** 2 + (vv - hv * sv) ** 2) / (2.0 * sig * sig))
    (e0, e1, e_h, e_w) = _ESKER
    d_esker = _segment_distance(uu, vv, (e0[0] * su, e0[1] * sv), (e1[0] * su, e1[1] * sv))
    z += e_h * np.exp(-0.5 * (d_esker / (e_w * sm)) ** 2)
    esker = d_esker < 1.6 * e_w * sm

    # gentle micro-relief: white noise smoothed over ~60 m, ±1.5 m
    noise = ndimage.gaussian_filter(rng.standard_normal((rows, cols)), sigma=max(1.0, 60.0 / cell), mode="reflect")
    noise *= 1.5 / max(1e-12, float(np.abs(noise).max()))
    z += noise

    lake_spec = (_LAKE[0] * su, _LAKE[1] * sv, _LAKE[2] * sm, _LAKE[3] * sm, _LAKE[4])
    bog_spec = (_BOG[0] * su, _BOG[1] * sv, _BOG[2] * sm, _BOG[3] * sm, _BOG[4])
    r_lake = _ellipse_distance(uu, vv, lake_spec)
    r_bog = _ellipse_distance(uu, vv, bog_spec)
    # lake basin: a 14 m deep bowl fading out 1.8 radii away; water surface level
    z -= 14.0 * (1.0 - _smoothstep((r_lake - 0.6) / 1.2))
    lake = r_lake <= 1.0
    level = _water_level_m(z, lake)
    z = np.where(lake, level, z)
    # bog: flat peatland (±0.15 m), blended into the surroundings over 0.4 radii
    bog = r_bog <= 1.0
    bog_level = float(np.round(np.percentile(z[bog], 20), 2))
    w = 1.0 - _smoothstep((r_bog - 1.0) / 0.4)
    z = w * (bog_level + 0.1 * noise) + (1.0 - w) * z
    z = np.where(lake, level, z).astype(np.float32)

    # soils: till on higher ground, clay in the lowlands, sand on the esker, peat in the bog
    low = np.percentile(z[~lake & ~bog], 30)
    soil = np.full((rows, cols), SOIL_CODES["sandy_till"], dtype=np.uint8)
    soil[z < low] = SOIL_CODES["lean_clay"]
    if fine_till:  # the hollows and lower slopes of the till: fine-grained (silty) till
        surroundings = ndimage.gaussian_filter(z.astype(float), sigma=max(1.0, 200.0 * sm / cell), mode="nearest")
        soil[(soil == SOIL_CODES["sandy_till"]) & (z < surroundings - FINE_TILL_HOLLOW_M)] = SOIL_CODES["silty_till"]
    soil[esker] = SOIL_CODES["sand"]
    soil[r_bog <= 1.12] = SOIL_CODES["peat"]
    soil[lake] = SOIL_CODES["mud"]

    # growing stock m³/ha: more on till slopes, less on the bog, smooth patches
    patches = ndimage.gaussian_filter(rng.standard_normal((rows, cols)), sigma=max(1.0, 150.0 / cell), mode="reflect")
    patches /= max(1e-12, float(np.abs(patches).max()))
    volume = 160.0 + 90.0 * patches
    volume = np.where(soil == SOIL_CODES["peat"], 0.35 * volume, volume)
    volume = np.where(lake, FLOAT_NODATA, np.clip(volume, 5.0, None)).astype(np.float32)
    return {"dem": z, "soil": soil, "volume": volume, "lake": lake, "bog": bog, "esker": esker,
            "water_level_m": level, "bog_level_m": bog_level, "lake_spec": lake_spec, "bog_spec": bog_spec,
            "rng": rng}


# ------------------------------------------------------------------------------ writing


def _srs() -> osr.SpatialReference:
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(EPSG)
    srs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    return srs


def _write_tif(path: str, arr: np.ndarray, gt, nodata, description: str) -> None:
    gdal_type = {np.dtype(np.float32): gdal.GDT_Float32, np.dtype(np.uint8): gdal.GDT_Byte}[arr.dtype]
    drv = gdal.GetDriverByName("GTiff")
    tmp = path + ".part.tif"
    ds = drv.Create(tmp, arr.shape[1], arr.shape[0], 1, gdal_type,
                    ["COMPRESS=DEFLATE", "PREDICTOR=" + ("3" if arr.dtype.kind == "f" else "2"), "TILED=YES"])
    ds.SetGeoTransform(gt)
    ds.SetProjection(_srs().ExportToWkt())
    band = ds.GetRasterBand(1)
    band.SetNoDataValue(float(nodata))
    band.SetDescription(description)
    band.WriteArray(arr)
    band = None
    ds = None
    os.replace(tmp, path)


def _to_xy(points: Sequence[Tuple[float, float]], su: float, sv: float, origin_y_south: float):
    return [(ORIGIN[0] + pu * su, origin_y_south + pv * sv) for pu, pv in points]


def _ellipse_ring(spec, n: int, rng, wobble: float) -> List[Tuple[float, float]]:
    cu, cv, a, b, rot = spec
    t = np.linspace(0.0, 2.0 * math.pi, n, endpoint=False)
    r = 1.0 + wobble * (0.6 * np.sin(3 * t + rng.uniform(0, 6.28)) + 0.4 * np.sin(5 * t + rng.uniform(0, 6.28)))
    p, q = a * r * np.cos(t), b * r * np.sin(t)
    c, s = math.cos(rot), math.sin(rot)
    ring = [(float(cu + pi * c - qi * s), float(cv + pi * s + qi * c)) for pi, qi in zip(p, q)]
    return ring + [ring[0]]


def _stand_polygons(rows: int, cols: int, cell: float, rng) -> List[List[Tuple[float, float]]]:
    """Stands: a jittered quadrilateral mesh (10 × 8 quads over the area), in area coordinates."""
    width, height = cols * cell, rows * cell
    nu, nv = 10, 8
    margin_u, margin_v = 0.04 * width, 0.04 * height
    gu = np.linspace(margin_u, width - margin_u, nu + 1)
    gv = np.linspace(margin_v + 0.06 * height, height - margin_v, nv + 1)
    du, dv = gu[1] - gu[0], gv[1] - gv[0]
    nodes_u = gu[None, :] + rng.uniform(-0.22, 0.22, (nv + 1, nu + 1)) * du
    nodes_v = gv[:, None] + rng.uniform(-0.22, 0.22, (nv + 1, nu + 1)) * dv
    nodes_u[:, 0], nodes_u[:, -1] = gu[0], gu[-1]
    nodes_v[0, :], nodes_v[-1, :] = gv[0], gv[-1]
    polys = []
    for j in range(nv):
        for i in range(nu):
            ring = [(nodes_u[j, i], nodes_v[j, i]), (nodes_u[j, i + 1], nodes_v[j, i + 1]),
                    (nodes_u[j + 1, i + 1], nodes_v[j + 1, i + 1]), (nodes_u[j + 1, i], nodes_v[j + 1, i])]
            polys.append([(float(a), float(b)) for a, b in ring] + [(float(ring[0][0]), float(ring[0][1]))])
    return polys


def _temperature_rows(rng) -> List[Tuple[str, float, float]]:
    """A southern-Finland winter: cosine seasonal mean (−8 °C in late January) + weather noise;
    snow accumulates on cold days with precipitation and melts at 4 mm/°C·day above 0 °C."""
    start = dt.date(2022, 10, 15)
    days = (dt.date(2023, 5, 31) - start).days + 1
    doy = np.arange(days)
    seasonal = 5.0 - 12.0 * np.cos(2.0 * math.pi * (doy - 97.0) / 365.0)  # coldest ≈ 20 January
    weather = ndimage.gaussian_filter1d(rng.standard_normal(days), sigma=2.0) * 7.0
    temp = np.round(seasonal + weather, 1)
    precip_mm = np.where(rng.uniform(size=days) < 0.4, rng.gamma(1.5, 1.4, days), 0.0)
    snow_mm = 0.0
    snow = np.empty(days)
    for k in range(days):  # a 230-day water balance, sequential by nature
        if temp[k] <= 0.5:
            snow_mm += precip_mm[k]
        else:
            snow_mm = max(0.0, snow_mm - 4.0 * temp[k])
        snow[k] = snow_mm
    snow_m = np.round(snow / 1000.0 * 3.0, 3)  # 1 mm water ≈ 3 mm of settled snow (≈ 330 kg/m³)
    return [((start + dt.timedelta(days=int(k))).isoformat(), float(temp[k]), float(snow_m[k])) for k in doy]


def _write_gpkg(path: str, layers: Dict[str, Tuple[int, List[Tuple[str, int]], List[Tuple[object, dict]]]]) -> None:
    """Write a GeoPackage: name → (ogr geometry type, [(field, ogr type)], [(ogr geometry, attrs)])."""
    tmp = path + ".part.gpkg"
    if os.path.exists(tmp):
        os.remove(tmp)
    drv = ogr.GetDriverByName("GPKG")
    ds = drv.CreateDataSource(tmp)
    for name, (gtype, fields, feats) in layers.items():
        lyr = ds.CreateLayer(name, _srs(), gtype, ["FID=fid", "GEOMETRY_NAME=geom", "SPATIAL_INDEX=YES"])
        for fname, ftype in fields:
            lyr.CreateField(ogr.FieldDefn(fname, ftype))
        defn = lyr.GetLayerDefn()
        lyr.StartTransaction()
        for geom, attrs in feats:
            f = ogr.Feature(defn)
            for k, val in attrs.items():
                f.SetField(k, val)
            f.SetGeometry(geom)
            lyr.CreateFeature(f)
        lyr.CommitTransaction()
    ds = None
    if os.path.exists(path):
        os.remove(path)
    os.replace(tmp, path)


def _polygon(ring_xy) -> ogr.Geometry:
    ring = ogr.Geometry(ogr.wkbLinearRing)
    for x, y in ring_xy:
        ring.AddPoint_2D(x, y)
    poly = ogr.Geometry(ogr.wkbPolygon)
    poly.AddGeometry(ring)
    return poly


def _line(points_xy) -> ogr.Geometry:
    line = ogr.Geometry(ogr.wkbLineString)
    for x, y in points_xy:
        line.AddPoint_2D(x, y)
    return line


@contextlib.contextmanager
def osgeo_exceptions():
    """GDAL, OGR and OSR calls with exceptions on, each module's setting restored afterwards.

    Choosing explicitly also keeps GDAL ≥ 3.9 from printing its FutureWarning about the
    default changing in GDAL 4.0; restoring keeps the caller's (e.g. QGIS's) setting.
    """
    modules = (gdal, ogr, osr)
    was = [m.GetUseExceptions() for m in modules]
    for m in modules:
        m.UseExceptions()
    try:
        yield
    finally:
        for m, on in reversed(list(zip(modules, was))):  # GDAL keeps the handlers as a stack
            if not on:
                m.DontUseExceptions()


def generate(out_dir: str, size: Tuple[int, int] = (400, 500), cell: float = 10.0, seed: int = 42,
             fine_till: bool = True) -> Dict[str, str]:
    """Write the sample area into ``out_dir``; return name → path.

    Keys: ``dem``, ``soil``, ``volume`` (GeoTIFFs), ``gpkg`` and the layer sources ``stands``,
    ``roads``, ``water`` (``path|layername=…``), ``temperatures`` (CSV), ``metadata`` (JSON with
    the dates of the three demo seasons and the layer field names).  ``fine_till``: as in
    :func:`terrain_arrays`.
    """
    with osgeo_exceptions():
        return _generate(out_dir, size, cell, seed, fine_till)


def _generate(out_dir: str, size: Tuple[int, int], cell: float, seed: int, fine_till: bool) -> Dict[str, str]:
    rows, cols = int(size[0]), int(size[1])
    os.makedirs(out_dir, exist_ok=True)
    t = terrain_arrays((rows, cols), cell, seed, fine_till)
    rng = t["rng"]
    su, sv = _scale(rows, cols, cell)
    sm = math.sqrt(su * sv)
    y_south = ORIGIN[1] - rows * cell
    gt = (ORIGIN[0], float(cell), 0.0, ORIGIN[1], 0.0, -float(cell))
    paths = {
        "dem": os.path.join(out_dir, "dem.tif"),
        "soil": os.path.join(out_dir, "soil.tif"),
        "volume": os.path.join(out_dir, "volume.tif"),
        "gpkg": os.path.join(out_dir, "sample_area.gpkg"),
        "temperatures": os.path.join(out_dir, "temperatures.csv"),
        "metadata": os.path.join(out_dir, "sample_area.json"),
    }
    _write_tif(paths["dem"], t["dem"], gt, FLOAT_NODATA, "height_m")
    _write_tif(paths["soil"], t["soil"], gt, SOIL_NODATA, "soil_code")
    _write_tif(paths["volume"], t["volume"], gt, FLOAT_NODATA, "volume_m3_ha")

    def area_to_xy(pts):
        return _to_xy(pts, 1.0, 1.0, y_south)

    # stands: quads of the jittered mesh, minus the lake; volume from the volume raster
    lake_geom = _polygon(area_to_xy(_ellipse_ring(t["lake_spec"], 72, rng, 0.05)))
    lake_geom.CloseRings()
    stands = []
    vol = np.where(t["volume"] > 0, t["volume"], 0.0)
    for ring in _stand_polygons(rows, cols, cell, rng):
        geom = _polygon(area_to_xy(ring)).Difference(lake_geom)
        if geom is None or geom.IsEmpty() or geom.GetArea() < 0.05 * (rows * cell * cols * cell) / 80 / 4:
            continue
        stands.append(geom)
    stand_feats = []
    for k, geom in enumerate(stands):
        cx, cy = geom.Centroid().GetX(), geom.Centroid().GetY()
        c = min(cols - 1, max(0, int((cx - ORIGIN[0]) / cell)))
        r = min(rows - 1, max(0, int((ORIGIN[1] - cy) / cell)))
        area_ha = geom.GetArea() / 1e4
        soil = int(t["soil"][r, c])
        species = "pine" if soil in (SOIL_CODES["peat"], SOIL_CODES["sand"]) else _SPECIES[int(rng.integers(0, 3))]
        dev = _DEV_CLASSES[int(rng.integers(0, len(_DEV_CLASSES)))]
        soiltype, drainage, fertility = METSAKESKUS_STANDS[soil]
        stand_feats.append((geom, {
            "stand_id": 1001 + k,
            "volume_m3": float(np.round(vol[r, c] * area_ha * rng.uniform(0.8, 1.1), 1)),
            "main_species": species,
            "development_class": dev,
            "area_ha": float(np.round(area_ha, 2)),
            "soiltype": soiltype, "drainagestate": drainage, "fertilityclass": fertility,
        }))
    if any(g.GetGeometryType() != ogr.wkbPolygon for g, _ in stand_feats):
        stand_feats = [(ogr.ForceToMultiPolygon(g), a) for g, a in stand_feats]
    road_feats = [(_line(area_to_xy([(pu * su, pv * sv) for pu, pv in verts])),
                   {"road_id": rid, "road_class": rclass, "name": name, "surface": surface})
                  for rid, rclass, name, surface, verts in _ROADS]
    water_feats = [(lake_geom, {"water_id": 1, "name": "Kivijärvi", "blue_ice_cm": 45.0, "snow_ice_cm": 20.0,
                                "water_level_m": t["water_level_m"]})]
    _write_gpkg(paths["gpkg"], {
        "stands": (ogr.wkbPolygon if all(g.GetGeometryType() == ogr.wkbPolygon for g, _ in stand_feats)
                   else ogr.wkbMultiPolygon,
                   [("stand_id", ogr.OFTInteger), ("volume_m3", ogr.OFTReal), ("main_species", ogr.OFTString),
                    ("development_class", ogr.OFTString), ("area_ha", ogr.OFTReal), ("soiltype", ogr.OFTInteger),
                    ("drainagestate", ogr.OFTInteger), ("fertilityclass", ogr.OFTInteger)], stand_feats),
        "roads": (ogr.wkbLineString, [("road_id", ogr.OFTInteger), ("road_class", ogr.OFTInteger),
                                      ("name", ogr.OFTString), ("surface", ogr.OFTString)], road_feats),
        "water": (ogr.wkbPolygon, [("water_id", ogr.OFTInteger), ("name", ogr.OFTString),
                                   ("blue_ice_cm", ogr.OFTReal), ("snow_ice_cm", ogr.OFTReal),
                                   ("water_level_m", ogr.OFTReal)], water_feats),
    })
    for name in ("stands", "roads", "water"):
        paths[name] = f"{paths['gpkg']}|layername={name}"

    temps = _temperature_rows(rng)
    with open(paths["temperatures"], "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["date", "temp_c", "snow_m"])
        for d, tc, sn in temps:
            w.writerow([d, f"{tc:.1f}", f"{sn:.3f}"])
    meta = {
        "crs": f"EPSG:{EPSG}", "rows": rows, "cols": cols, "cell_m": cell, "seed": seed,
        "extent": [ORIGIN[0], y_south, ORIGIN[0] + cols * cell, ORIGIN[1]],
        "water_level_m": t["water_level_m"], "bog_level_m": t["bog_level_m"],
        "soil_codes": SOIL_CODES, "road_classes": {str(k): v for k, v in ROAD_CLASSES.items()},
        "seasons": _season_dates(temps),
        "scale": [su, sv, sm],
    }
    with open(paths["metadata"], "w", encoding="utf-8") as fh:
        json.dump(meta, fh, indent=1, ensure_ascii=False)
        fh.write("\n")
    return paths


def _season_dates(temps) -> Dict[str, str]:
    """Demo dates: deepest frost (frozen winter) and mid-thaw (spring); summer needs no date."""
    dates = [d for d, _, _ in temps]
    t = np.array([tc for _, tc, _ in temps])
    cold = np.cumsum(np.where(t < 0, -t, 0.0))
    k_winter = int(np.argmax(cold >= 0.97 * cold[-1]))
    k_spring = min(len(dates) - 1, k_winter + 30)
    return {"winter": dates[k_winter], "spring": dates[k_spring]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="Write the Terrain Mobility sample area (EPSG:3067).")
    ap.add_argument("out_dir")
    ap.add_argument("--rows", type=int, default=400)
    ap.add_argument("--cols", type=int, default=500)
    ap.add_argument("--cell", type=float, default=10.0)
    ap.add_argument("--seed", type=int, default=42)
    a = ap.parse_args(argv)
    paths = generate(a.out_dir, (a.rows, a.cols), a.cell, a.seed)
    for k, p in paths.items():
        print(f"{k}: {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
