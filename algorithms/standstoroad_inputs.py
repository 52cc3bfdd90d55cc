"""Stands to road: the roads on the grid, the stands and their haulage centres, the start cells and the
landings (a mixin of :class:`.standstoroad.StandsToRoadAlgorithm`)."""

from __future__ import annotations

import math
from typing import List, Tuple

import numpy as np
from qgis.core import (
    NULL,
    QgsCoordinateReferenceSystem,
    QgsCoordinateTransform,
    QgsExpressionContext,
    QgsExpressionContextUtils,
    QgsFeatureRequest,
    QgsGeometry,
    QgsProcessingFeatureSource,
    QgsWkbTypes,
)

from ..i18n_support import tr
from ..model import reasons as reason_codes
from ..model.forwarding import assign_landings, weighted_cell_centres
from . import raster_io as rio
from .route_common import cell_of_point, read_aligned, reprojected
from .standstoroad_params import ROAD_FILTER, ROADS, STAND_ID_FIELD, STANDS, VOLUME_RASTER, WEIGHT_FIELD
from .vector_io import write_gpkg


class StandsInputs:
    """Roads, stands, haulage centres, start cells and landings."""

    @staticmethod
    @staticmethod
    def _start_cells(stands, centres, surface, reason_raster, grid):
        """(per-stand results with the reason of the stands that cannot start, start cells, their stands)."""
        results: List[dict] = [dict() for _ in stands]
        starts: List[Tuple[int, int]] = []
        start_of: List[int] = []
        for i, st in enumerate(stands):
            if st["problem"]:
                results[i]["reason"] = st["problem"]
                continue
            x, y = centres[i]
            cell = cell_of_point(x, y, grid.geotransform, surface.shape)
            if cell is None:
                results[i]["reason"] = tr("haulage centre outside the DEM")
                continue
            results[i]["cell"] = cell
            why = surface.cell_status(*cell)
            if why is not None:
                if reason_raster is not None and int(reason_raster[cell]) not in (0,):
                    why = f"{why}: {reason_codes.describe(int(reason_raster[cell]))}"
                results[i]["reason"] = tr("haulage centre {0}").format(why)
                continue
            starts.append(cell)
            start_of.append(i)
        return results, starts, start_of

    @staticmethod
    def _landings(stands, results, routes, start_of):
        """Each routed stand's route and landing into ``results`` (:func:`model.forwarding.assign_landings`)."""
        ends = [None] * len(stands)
        for k, rt in enumerate(routes):
            i = start_of[k]
            if rt.status != "ok" or rt.path is None:
                results[i]["reason"] = tr("no passable route to any road: the stand is cut off by no-go terrain")
                continue
            ends[i] = tuple(rt.path[-1])
            results[i].update(rt.stats)
            results[i]["path"] = rt.path
            results[i]["reason"] = ""
        of_stand, landings = assign_landings(ends, [st["id"] for st in stands], [st["weight"] for st in stands])
        for i, landing_id in enumerate(of_stand):
            if landing_id is not None:
                results[i]["landing"] = landing_id
        return landings

    # ------------------------------------------------------------------------ roads
    def _road_cells(self, parameters, context, grid, dem_crs, workdir, feedback):
        source = self.parameterAsSource(parameters, ROADS, context)
        if source is None:
            self.fail(tr("ROADS: the vector layer could not be read."))
        if not source.sourceCrs().isValid():
            self.fail(tr("ROADS: the vector layer has no valid CRS."))
        request = QgsFeatureRequest()
        text = self.parameterAsExpression(parameters, ROAD_FILTER, context) if self.is_set(
            parameters, ROAD_FILTER) else ""
        if text.strip():
            ectx = QgsExpressionContext()
            ectx.appendScope(QgsExpressionContextUtils.globalScope())
            if context.project() is not None:
                ectx.appendScope(QgsExpressionContextUtils.projectScope(context.project()))
            request.setFilterExpression(text)
            request.setExpressionContext(ectx)
        ct = QgsCoordinateTransform(source.sourceCrs(), dem_crs, context.transformContext())
        rows = []
        for f in source.getFeatures(request, QgsProcessingFeatureSource.FlagSkipGeometryValidityChecks):
            if not f.hasGeometry() or f.geometry().isEmpty():
                continue
            g, exc = reprojected(f.geometry(), ct)
            if g is None:
                self.fail(tr("ROADS: feature {0} cannot be reprojected to the DEM CRS: {1}").format(f.id(), exc))
            rows.append((f.id(), f.attributes(), g))
        if not rows:
            if text.strip():
                self.fail(tr("ROADS: the filter {0} selects no road (of {1} features). Loosen the expression.")
                          .format(text, source.featureCount()))
            self.fail(tr("ROADS: the layer has no road lines."))
        path = write_gpkg(rio.temp_path("roads", ".gpkg", workdir),
                          dem_crs.toWkt(QgsCoordinateReferenceSystem.WKT_PREFERRED_GDAL),
                          ((k + 1, g.asWkb()) for k, (_fid, _attrs, g) in enumerate(rows)),
                          field="tm_idx", integer=True, layer="roads")
        try:
            raster = rio.rasterize_polygons(path, grid, field="tm_idx", all_touched=True, init=0, dtype="int32",
                                            workdir=workdir)
        except rio.RasterIOError:
            self.fail(tr("ROADS: no road lies within the DEM (check the layers' extents and CRS)."))
        idx, _nd = rio.read_full(raster)
        if not np.any(idx > 0):
            self.fail(tr("ROADS: no road lies within the DEM (check the layers' extents and CRS)."))
        return rows, source.fields(), idx.astype(np.int64), raster

    # ------------------------------------------------------------------------ stands
    def _stands(self, parameters, context, dem_crs, feedback) -> List[dict]:
        source = self.parameterAsSource(parameters, STANDS, context)
        if source is None:
            self.fail(tr("STANDS: the vector layer could not be read."))
        if not source.sourceCrs().isValid():
            self.fail(tr("STANDS: the vector layer has no valid CRS."))
        fields = source.fields()
        id_idx = w_idx = -1
        if self.is_set(parameters, STAND_ID_FIELD):
            name = self.parameterAsString(parameters, STAND_ID_FIELD, context)
            id_idx = fields.lookupField(name)
            if id_idx < 0:
                self.fail(tr("STAND_ID_FIELD: STANDS has no field '{0}'.").format(name))
        if self.is_set(parameters, WEIGHT_FIELD):
            name = self.parameterAsString(parameters, WEIGHT_FIELD, context)
            w_idx = fields.lookupField(name)
            if w_idx < 0:
                self.fail(tr("WEIGHT_FIELD: STANDS has no field '{0}'.").format(name))
        ct = QgsCoordinateTransform(source.sourceCrs(), dem_crs, context.transformContext())
        stands = []
        # invalid geometries are repaired below (makeValid), not refused by Processing's check
        for f in source.getFeatures(QgsFeatureRequest(), QgsProcessingFeatureSource.FlagSkipGeometryValidityChecks):
            sid = f.attribute(id_idx) if id_idx >= 0 else f.id()
            if sid is None or sid == NULL:
                sid = f.id()
            weight = None
            if w_idx >= 0:
                v = f.attribute(w_idx)
                try:
                    weight = None if v is None or v == NULL else float(v)
                except (TypeError, ValueError):
                    weight = None
            st = {"id": sid, "attrs": f.attributes(), "weight": weight, "geom": None, "problem": ""}
            if not f.hasGeometry() or f.geometry().isEmpty():
                st["problem"] = tr("the stand has no geometry")
                stands.append(st)
                continue
            g, exc = reprojected(f.geometry(), ct)
            if g is None:
                st["problem"] = tr("cannot reproject the stand to the DEM CRS: {0}").format(exc)
                stands.append(st)
                continue
            if not g.isGeosValid():
                fixed = g.makeValid()
                if fixed.type() != QgsWkbTypes.PolygonGeometry:
                    fixed = fixed.convertToType(QgsWkbTypes.PolygonGeometry, True) or QgsGeometry()
                if fixed.isNull() or fixed.isEmpty():
                    st["problem"] = tr("invalid geometry that cannot be repaired")
                    stands.append(st)
                    continue
                feedback.pushInfo(tr("Stand {0}: invalid geometry repaired (makeValid).").format(sid))
                g = fixed
            st["geom"] = g
            stands.append(st)
        if not stands:
            self.fail(tr("STANDS: the layer has no features."))
        return stands

    def _centres(self, stands, mode, parameters, context, grid, workdir, feedback):
        """(x, y) in the DEM CRS of every stand's haulage centre (NaN for stands with a problem)."""
        centres = [(math.nan, math.nan)] * len(stands)
        for i, st in enumerate(stands):
            if st["geom"] is None:
                continue
            g = st["geom"].centroid() if mode == "centroid" else st["geom"].pointOnSurface()
            if g.isNull() or g.isEmpty():
                g = st["geom"].pointOnSurface()
            p = g.asPoint()
            centres[i] = (p.x(), p.y())
        if mode != "volume_weighted":
            return centres
        # volume-weighted mean of the stand's cells: rasterize the stands (cell centre inside)
        path = write_gpkg(rio.temp_path("stands", ".gpkg", workdir), grid.wkt,
                          ((i + 1, st["geom"].asWkb()) for i, st in enumerate(stands) if st["geom"] is not None),
                          field="tm_idx", integer=True, layer="stands")
        try:
            labels = rio.read_full(rio.rasterize_polygons(path, grid, field="tm_idx", init=0, dtype="int32",
                                                          workdir=workdir))[0]
        except rio.RasterIOError:
            return centres  # no stand on the grid: every centre is outside the DEM anyway
        weights = np.full(labels.shape, grid.cell_size_x * grid.cell_size_y)
        if self.is_set(parameters, VOLUME_RASTER):
            vol, vol_nd = read_aligned(self, parameters, VOLUME_RASTER, context, grid, workdir, "bilinear")
            weights = np.where(vol_nd, 0.0, np.clip(vol.astype(float), 0.0, None)) * weights
        else:
            feedback.pushInfo(tr("CENTRE volume_weighted without VOLUME_RASTER: the cells are weighted by area."))
        x, y, _sw, _count = weighted_cell_centres(labels, weights, grid.geotransform, len(stands))
        for i in range(len(stands)):
            if stands[i]["geom"] is None:
                continue
            if np.isfinite(x[i]):
                centres[i] = (float(x[i]), float(y[i]))
            else:
                feedback.pushInfo(tr("Stand {0}: no weighted cell centre inside; using a point on its surface.")
                                  .format(stands[i]["id"]))
        return centres
