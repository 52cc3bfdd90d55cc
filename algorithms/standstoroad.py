"""Stands to road (§4 tree stands, §5 roads, §7 routing): every stand's cheapest off-road route to a road.

Thin Processing glue around :mod:`model.route`:

1. the DEM fixes the grid; RESISTANCE (F_b, kN, from *Cost surface*; nodata = no-go) and the
   optional DISADVANTAGE raster are aligned onto it with :mod:`.raster_io`;
2. the roads (optionally filtered by ROAD_FILTER: roads that can take a landing) are
   rasterized onto the grid (every cell a road line touches is a road cell);
3. every stand gets a haulage centre (centroid, point on surface, or the volume-weighted mean
   of the stand's cells) and its cell;
4. ONE reverse multi-source accumulation from all passable road cells
   (:func:`model.route.routes_to_nearest_end`): the cost of a cell is the cheapest route
   *from* it *to* any road cell on the directed grid graph, every move priced in its travel
   direction (stand → road, the direction the loaded forwarder drives);
5. each stand's route is traced back from its centre cell; its landing is the road cell it
   ends on.

Stands that cannot be routed (outside the DEM, centre in a no-go cell, cut off by no-go terrain,
no usable road) stay in OUTPUT_STANDS with ``reachable = no`` and the reason.
"""

from __future__ import annotations

import math
from typing import Dict, List, Tuple

import numpy as np
from qgis.core import (
    NULL,
    QgsCoordinateReferenceSystem,
    QgsCoordinateTransform,
    QgsExpression,
    QgsExpressionContext,
    QgsExpressionContextUtils,
    QgsFeature,
    QgsFeatureRequest,
    QgsFeatureSink,
    QgsField,
    QgsFields,
    QgsGeometry,
    QgsPointXY,
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingFeatureSource,
    QgsProcessingOutputNumber,
    QgsProcessingParameterEnum,
    QgsProcessingParameterExpression,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterField,
    QgsProcessingParameterRasterLayer,
    QgsProcessingUtils,
    QgsWkbTypes,
)

from ..i18n_support import tr
from ..model import reasons as reason_codes
from ..model import route as mroute
from ..model.machine import machine_summary
from . import field_types as ft
from . import raster_io as rio
from .base import TerrainMobilityAlgorithm
from .machine_params import machine_from_parameters, machine_help, machine_problems
from .route_common import (
    DISADVANTAGE,
    ROUTE_STAT_FIELDS,
    add_grid_parameters,
    add_move_parameters,
    add_route_stat_fields,
    cell_centre,
    cell_of_point,
    move_options,
    read_aligned,
    read_route_rasters,
    reprojected,
    route_line,
    route_surface,
    routes_style,
)
from .vector_io import write_gpkg

STANDS = "STANDS"
STAND_ID_FIELD = "STAND_ID_FIELD"
WEIGHT_FIELD = "WEIGHT_FIELD"
ROADS = "ROADS"
ROAD_FILTER = "ROAD_FILTER"
REASON = "REASON"
VOLUME_RASTER = "VOLUME_RASTER"
CENTRE = "CENTRE"
OUTPUT_ROUTES = "OUTPUT_ROUTES"
OUTPUT_STANDS = "OUTPUT_STANDS"
OUTPUT_LANDINGS = "OUTPUT_LANDINGS"
STANDS_TOTAL = "STANDS_TOTAL"
STANDS_REACHABLE = "STANDS_REACHABLE"
MEAN_FORWARDING_DISTANCE_M = "MEAN_FORWARDING_DISTANCE_M"
MEAN_TIME_S = "MEAN_TIME_S"
WEIGHTED_MEAN_FORWARDING_DISTANCE_M = "WEIGHTED_MEAN_FORWARDING_DISTANCE_M"

CENTRES = ("centroid", "point_on_surface", "volume_weighted")

STAND_RESULT_FIELDS = (
    ("forwarding_distance_m", ft.DOUBLE),
    ("surface_distance_m", ft.DOUBLE),
    ("cost", ft.DOUBLE),
    ("energy_kj", ft.DOUBLE),
    ("time_s", ft.DOUBLE),
    ("max_lateral_deg", ft.DOUBLE),
    ("reachable", ft.STRING),
    ("reason", ft.STRING),
    ("landing_id", ft.INT),
    ("centre_x", ft.DOUBLE),
    ("centre_y", ft.DOUBLE),
)


# ------------------------------------------------------------------------------ pure helpers


def weighted_cell_centres(labels: np.ndarray, weights: np.ndarray, geotransform, n_labels: int):
    """Weighted mean (x, y) of the cells of each label 1 … n_labels (0 = no stand).

    ``weights`` per cell (≥ 0, NaN = 0).  Returns (x, y, total_weight, n_cells) arrays of length
    ``n_labels``; x, y are NaN for labels without cells or with zero total weight.  Vectorised
    with ``np.bincount`` (no per-cell loop).
    """
    x0, dx, _, y0, _, dy = geotransform
    rows, cols = labels.shape
    lab = labels.ravel().astype(np.int64)
    w = np.nan_to_num(np.asarray(weights, dtype=float).ravel(), nan=0.0)
    w = np.where((lab > 0) & (w > 0), w, 0.0)
    rr, cc = np.divmod(np.arange(lab.size, dtype=np.int64), cols)
    xc = x0 + (cc + 0.5) * dx
    yc = y0 + (rr + 0.5) * dy
    n = n_labels + 1
    sw = np.bincount(lab, weights=w, minlength=n)[1:n]
    sx = np.bincount(lab, weights=w * xc, minlength=n)[1:n]
    sy = np.bincount(lab, weights=w * yc, minlength=n)[1:n]
    count = np.bincount(lab, minlength=n)[1:n]
    with np.errstate(invalid="ignore", divide="ignore"):
        x = np.where(sw > 0, sx / sw, np.nan)
        y = np.where(sw > 0, sy / sw, np.nan)
    return x, y, sw, count


# ------------------------------------------------------------------------------ algorithm


class StandsToRoadAlgorithm(TerrainMobilityAlgorithm):
    ALG_ID = "standstoroad"
    GROUP_ID = "workflow"
    TAGS = "stands,forwarding,forwarding distance,landing,roadside,road,forest,haulage,route,least cost"

    def displayName(self):  # noqa: N802
        return tr("Stands to road (forwarding routes and landings)")

    def shortHelpString(self):  # noqa: N802
        return tr(
            "<p>For every tree stand (§4) the cheapest off-road route of the machine from the stand's "
            "haulage centre to the nearest reachable road cell (§5), on the cost surface of §7: moves "
            "priced by the route model of <i>Optimal route</i> (slope resistance of table 3.1 in the "
            "direction of travel, F_b of the cells, lateral-inclination and power go/no-go per move).</p>"
            "<p>One multi-source search runs from all road cells on the reversed graph, so each stand's "
            "cost is exact for travel <b>from the stand to the road</b>, and the run time hardly grows "
            "with the number of stands.</p>"
            "<p><b>Inputs</b>: stand polygons (optional id field and volume/weight field), road lines "
            "with an optional filter expression for the roads that can take a landing (e.g. "
            "<code>\"road_class\" &gt;= 5</code>), the DEM (projected CRS), the RESISTANCE raster of "
            "<i>Cost surface</i> (F_b, kN; nodata = no-go) and optionally its coefficient of disadvantage "
            "raster and its reason raster (to say why a stand's centre is no-go). The graphical-modeller "
            "model <i>Stands to road with season</i> chains frost depth → cost surface → this algorithm.</p>"
            "<p><b>Haulage centre</b>: the polygon centroid (may fall outside a concave stand), a point "
            "guaranteed on the polygon, or the mean of the stand's cells weighted by the VOLUME_RASTER "
            "(m³/ha) — by cell area, i.e. the mean of the cell centres, when no volume raster is given.</p>"
            "<p><b>Outputs</b>: routes (one line per reachable stand, with the attributes of <i>Optimal "
            "route</i>), the stands with forwarding distance (horizontal route length, m), surface "
            "distance, cost, energy, time, reachable yes/no and the reason, and the landings (one point "
            "per road cell that receives stands, with the number of stands, their ids, their summed "
            "weight and the road's attributes). Invalid geometries are repaired; multipart stands are "
            "one stand.</p>"
        ) + machine_help()

    def initAlgorithm(self, config=None):  # noqa: N802
        self.addParameter(QgsProcessingParameterFeatureSource(
            STANDS, tr("Tree stands (polygons)"), [QgsProcessing.TypeVectorPolygon]))
        self.addParameter(QgsProcessingParameterField(
            STAND_ID_FIELD, tr("Stand id field (empty: feature id)"), parentLayerParameterName=STANDS,
            optional=True))
        self.addParameter(QgsProcessingParameterField(
            WEIGHT_FIELD, tr("Volume / weight field (e.g. m³), summed per landing"), parentLayerParameterName=STANDS,
            type=QgsProcessingParameterField.Numeric, optional=True))
        self.addParameter(QgsProcessingParameterFeatureSource(
            ROADS, tr("Roads (lines)"), [QgsProcessing.TypeVectorLine]))
        self.addParameter(QgsProcessingParameterExpression(
            ROAD_FILTER, tr("Roads that can take a landing (filter expression; empty: all)"),
            parentLayerParameterName=ROADS, optional=True))
        add_grid_parameters(self)
        self.addParameter(QgsProcessingParameterRasterLayer(
            DISADVANTAGE, tr("Coefficient of disadvantage raster (Cost surface output; nodata = forbidden)"),
            optional=True))
        self.add_parameter(QgsProcessingParameterRasterLayer(
            REASON, tr("No-go reason raster (Cost surface output, for messages)"), optional=True), advanced=True)
        self.addParameter(QgsProcessingParameterRasterLayer(
            VOLUME_RASTER, tr("Growing stock raster [m³/ha] (for the volume-weighted centre)"), optional=True))
        p = QgsProcessingParameterEnum(CENTRE, tr("Haulage centre of a stand"), options=list(CENTRES),
                                       defaultValue="point_on_surface")
        p.setUsesStaticStrings(True)
        self.addParameter(p)
        add_move_parameters(self)
        self.addParameter(QgsProcessingParameterFeatureSink(
            OUTPUT_ROUTES, tr("Forwarding routes"), QgsProcessing.TypeVectorLine))
        self.addParameter(QgsProcessingParameterFeatureSink(
            OUTPUT_STANDS, tr("Stands with forwarding distance"), QgsProcessing.TypeVectorPolygon))
        self.addParameter(QgsProcessingParameterFeatureSink(
            OUTPUT_LANDINGS, tr("Landings"), QgsProcessing.TypeVectorPoint))
        self.addOutput(QgsProcessingOutputNumber(STANDS_TOTAL, tr("Number of stands")))
        self.addOutput(QgsProcessingOutputNumber(STANDS_REACHABLE, tr("Number of stands with a route")))
        self.addOutput(QgsProcessingOutputNumber(MEAN_FORWARDING_DISTANCE_M,
                                                 tr("Mean forwarding distance of the reachable stands [m]")))
        self.addOutput(QgsProcessingOutputNumber(MEAN_TIME_S, tr("Mean one-way driving time [s]")))
        self.addOutput(QgsProcessingOutputNumber(WEIGHTED_MEAN_FORWARDING_DISTANCE_M,
                                                 tr("Weight-weighted mean forwarding distance [m]")))

    # ------------------------------------------------------------------------ checks
    def check_parameters(self, parameters, context):
        problems = list(machine_problems(self, parameters, context))
        if self.is_set(parameters, ROAD_FILTER):
            text = self.parameterAsExpression(parameters, ROAD_FILTER, context)
            if text.strip():
                expr = QgsExpression(text)
                if expr.hasParserError():
                    problems.append(tr("ROAD_FILTER: {0}").format(expr.parserErrorString()))
        return problems

    # ------------------------------------------------------------------------ running
    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        self.fail_on_problems(parameters, context)
        with self.temporary_folder() as workdir:
            return self._run(parameters, context, feedback, workdir)

    def _run(self, parameters, context, feedback, workdir):
        machine = machine_from_parameters(self, parameters, context)
        summary = machine_summary(machine)
        centre_mode = self.parameterAsEnumString(parameters, CENTRE, context) or "point_on_surface"
        neighbours, cost_kind, lateral = move_options(self, parameters, context)

        # --- grid and rasters ---------------------------------------------------------
        rasters = read_route_rasters(self, parameters, context, workdir)
        grid, dem_crs = rasters.grid, rasters.crs
        gt = grid.geotransform
        reason_raster = None
        if self.is_set(parameters, REASON):
            reason_raster = read_aligned(self, parameters, REASON, context, grid, workdir)[0]
        feedback.setProgress(5)
        surface = route_surface(self, machine, summary, rasters, neighbours, cost_kind, lateral)

        # --- roads → road cells ------------------------------------------------------
        road_rows, road_fields, road_cells_idx = self._road_cells(parameters, context, grid, dem_crs, workdir,
                                                                  feedback)
        n_road_cells = int((road_cells_idx > 0).sum())
        usable_roads = (road_cells_idx > 0) & ~surface.blocked
        end_r, end_c = np.nonzero(usable_roads)
        feedback.pushInfo(tr("{0} road cells on the DEM grid, {1} of them passable (landing candidates).").format(
            n_road_cells, end_r.size))
        feedback.setProgress(10)

        # --- stands → haulage centres -------------------------------------------------
        stands = self._stands(parameters, context, dem_crs, feedback)
        centres = self._centres(stands, centre_mode, parameters, context, grid, workdir, feedback)
        feedback.setProgress(20)

        # --- one reverse multi-source search from the road cells ---------------------
        results: List[dict] = [dict() for _ in stands]
        starts: List[Tuple[int, int]] = []
        start_of: List[int] = []
        for i, st in enumerate(stands):
            if st["problem"]:
                results[i]["reason"] = st["problem"]
                continue
            x, y = centres[i]
            cell = cell_of_point(x, y, gt, surface.shape)
            if cell is None:
                results[i]["reason"] = tr("haulage centre outside the DEM")
                continue
            why = surface.cell_status(*cell)
            if why is not None:
                if reason_raster is not None and int(reason_raster[cell]) not in (0,):
                    why = f"{why}: {reason_codes.describe(int(reason_raster[cell]))}"
                results[i]["reason"] = tr("haulage centre {0}").format(why)
                continue
            starts.append(cell)
            start_of.append(i)
        if starts and end_r.size == 0:
            msg = (tr("no road cell within the DEM") if n_road_cells == 0
                   else tr("every road cell is no-go in the cost surface"))
            for i in start_of:
                results[i]["reason"] = msg
            starts, start_of = [], []
        routes = []
        if starts:
            feedback.pushInfo(tr("Accumulating the cost to the roads from {0} road cells ({1} neighbours, {2})…")
                              .format(end_r.size, neighbours, cost_kind))
            ends = list(zip(end_r.tolist(), end_c.tolist()))
            routes, _acc = mroute.routes_to_nearest_end(surface, starts, ends)
        if feedback.isCanceled():
            self.fail(tr("Canceled: no output written."))
        feedback.setProgress(85)

        # --- landings ------------------------------------------------------------------
        landings: Dict[Tuple[int, int], dict] = {}
        for k, rt in enumerate(routes):
            i = start_of[k]
            if rt.status != "ok" or rt.path is None:
                results[i]["reason"] = tr("no passable route to any road: the stand is cut off by no-go terrain")
                continue
            end = tuple(rt.path[-1])
            if end not in landings:
                landings[end] = {"id": len(landings) + 1, "stands": [], "weight": 0.0, "has_weight": False}
            lnd = landings[end]
            lnd["stands"].append(stands[i]["id"])
            if stands[i]["weight"] is not None:
                lnd["weight"] += stands[i]["weight"]
                lnd["has_weight"] = True
            results[i].update(rt.stats)
            results[i]["path"] = rt.path
            results[i]["landing"] = lnd["id"]
            results[i]["reason"] = ""

        # --- outputs --------------------------------------------------------------------
        out = self._write_outputs(parameters, context, stands, centres, results, landings, road_rows,
                                  road_fields, road_cells_idx, gt, dem_crs)
        reach = [r for r in results if "path" in r]
        dist = [r["length_m"] for r in reach]
        out[STANDS_TOTAL] = len(stands)
        out[STANDS_REACHABLE] = len(reach)
        out[MEAN_FORWARDING_DISTANCE_M] = float(np.mean(dist)) if dist else float("nan")
        out[MEAN_TIME_S] = float(np.mean([r["time_s"] for r in reach])) if reach else float("nan")
        wts = [(stands[i]["weight"], r["length_m"]) for i, r in enumerate(results)
               if "path" in r and stands[i]["weight"] is not None and stands[i]["weight"] > 0]
        out[WEIGHTED_MEAN_FORWARDING_DISTANCE_M] = (
            float(sum(w * d for w, d in wts) / sum(w for w, _ in wts)) if wts else float("nan"))
        feedback.pushInfo(tr("{0} of {1} stands reach a road; mean forwarding distance {2:.0f} m; {3} landings.")
                          .format(len(reach), len(stands), out[MEAN_FORWARDING_DISTANCE_M], len(landings)))
        for i, r in enumerate(results):
            if "path" not in r:
                feedback.pushWarning(tr("Stand {0}: not reachable — {1}").format(stands[i]["id"], r["reason"]))
        feedback.setProgress(100)
        return out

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
        return rows, source.fields(), idx.astype(np.int64)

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

    # ------------------------------------------------------------------------ outputs
    def _id_field(self, parameters, context, name: str) -> QgsField:
        source = self.parameterAsSource(parameters, STANDS, context)
        if self.is_set(parameters, STAND_ID_FIELD):
            f = source.fields().field(self.parameterAsString(parameters, STAND_ID_FIELD, context))
            fld = QgsField(f)
            fld.setName(name)
            return fld
        return QgsField(name, ft.LONG)

    def _write_outputs(self, parameters, context, stands, centres, results, landings, road_rows, road_fields,
                       road_idx, gt, crs):
        # routes
        rf = QgsFields()
        rf.append(self._id_field(parameters, context, "start_id"))
        rf.append(QgsField("end_id", ft.INT))
        add_route_stat_fields(rf)
        rf.append(self._id_field(parameters, context, "stand_id"))
        rf.append(QgsField("landing_id", ft.INT))
        sink_r, id_r = self.parameterAsSink(parameters, OUTPUT_ROUTES, context, rf, QgsWkbTypes.LineString, crs)
        # stands
        src_fields = self.parameterAsSource(parameters, STANDS, context).fields()
        extra = QgsFields()
        for name, typ in STAND_RESULT_FIELDS:
            extra.append(QgsField(name, typ))
        sf = QgsProcessingUtils.combineFields(src_fields, extra)
        sink_s, id_s = self.parameterAsSink(parameters, OUTPUT_STANDS, context, sf, QgsWkbTypes.MultiPolygon, crs)
        # landings
        lf0 = QgsFields()
        for name, typ in (("landing_id", ft.INT), ("n_stands", ft.INT), ("stand_ids", ft.STRING),
                          ("weight_sum", ft.DOUBLE), ("road_fid", ft.INT)):
            lf0.append(QgsField(name, typ))
        keep = [k for k in range(road_fields.count()) if road_fields.at(k).name().lower() != "fid"]
        kept = QgsFields()
        for k in keep:
            kept.append(road_fields.at(k))
        lf = QgsProcessingUtils.combineFields(lf0, kept)
        sink_l, id_l = self.parameterAsSink(parameters, OUTPUT_LANDINGS, context, lf, QgsWkbTypes.Point, crs)
        for sink, name in ((sink_r, OUTPUT_ROUTES), (sink_s, OUTPUT_STANDS), (sink_l, OUTPUT_LANDINGS)):
            if sink is None:
                raise QgsProcessingException(self.invalidSinkError(parameters, name))

        for i, (st, r) in enumerate(zip(stands, results)):
            reachable = "path" in r
            f = QgsFeature(sf)
            if st["geom"] is not None:
                g = QgsGeometry(st["geom"])
                g.convertToMultiType()
                f.setGeometry(g)
            vals = list(st["attrs"]) + [
                r.get("length_m") if reachable else None,
                r.get("surface_length_m") if reachable else None,
                r.get("cost") if reachable else None,
                r.get("energy_kj") if reachable else None,
                r.get("time_s") if reachable else None,
                r.get("max_lateral_deg") if reachable else None,
                "yes" if reachable else "no",
                r.get("reason", ""),
                r.get("landing") if reachable else None,
                centres[i][0] if np.isfinite(centres[i][0]) else None,
                centres[i][1] if np.isfinite(centres[i][1]) else None,
            ]
            f.setAttributes([None if v is None else v for v in vals])
            sink_s.addFeature(f, QgsFeatureSink.FastInsert)
            if not reachable:
                continue
            line = QgsFeature(rf)
            line.setGeometry(route_line(r["path"], gt))
            line.setAttributes([st["id"], r["landing"]] + [float(r[k]) for k in ROUTE_STAT_FIELDS]
                               + [st["id"], r["landing"]])
            sink_r.addFeature(line, QgsFeatureSink.FastInsert)

        n_road_attrs = len(keep)
        for cell, lnd in sorted(landings.items(), key=lambda kv: kv[1]["id"]):
            k = int(road_idx[cell]) - 1
            f = QgsFeature(lf)
            f.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(*cell_centre(cell[0], cell[1], gt))))
            attrs = ([road_rows[k][1][j] for j in keep] if 0 <= k < len(road_rows) else [None] * n_road_attrs)
            f.setAttributes([lnd["id"], len(lnd["stands"]), ",".join(str(s) for s in lnd["stands"]),
                             lnd["weight"] if lnd["has_weight"] else None,
                             road_rows[k][0] if 0 <= k < len(road_rows) else None] + attrs)
            sink_l.addFeature(f, QgsFeatureSink.FastInsert)

        out = {OUTPUT_ROUTES: id_r, OUTPUT_STANDS: id_s, OUTPUT_LANDINGS: id_l}
        self._style_outputs(context, out)
        return out

    def _style_outputs(self, context, out):
        """Style the sinks Processing loads into the project (dialog runs); harmless in qgis_process."""
        for name, style in ((OUTPUT_STANDS, stands_style), (OUTPUT_ROUTES, routes_style),
                            (OUTPUT_LANDINGS, landings_style)):
            self.style_sink_on_completion(context, out.get(name), style)


# ------------------------------------------------------------------------------ styles


def stands_style(layer):
    """Reachable stands: outlined, filled by forwarding distance class; unreachable: red hatch."""
    from qgis.core import QgsFillSymbol, QgsRuleBasedRenderer

    root = QgsRuleBasedRenderer.Rule(None)
    classes = ((0, 200, "237,248,233,110"), (200, 400, "186,228,179,110"), (400, 700, "116,196,118,110"),
               (700, 1e12, "35,139,69,110"))
    for lo, hi, colour in classes:
        sym = QgsFillSymbol.createSimple({"color": colour, "outline_color": "#1b4d1b", "outline_width": "0.3"})
        label = tr("forwarding distance {0}–{1} m").format(lo, hi) if hi < 1e11 else tr(
            "forwarding distance ≥ {0} m").format(lo)
        root.appendChild(QgsRuleBasedRenderer.Rule(
            sym, filterExp=f"\"reachable\" = 'yes' AND \"forwarding_distance_m\" >= {lo} "
                           f"AND \"forwarding_distance_m\" < {hi}", label=label))
    sym = QgsFillSymbol.createSimple({"color": "#d7301f", "style": "b_diagonal", "outline_color": "#b30000",
                                      "outline_width": "0.4"})
    root.appendChild(QgsRuleBasedRenderer.Rule(sym, filterExp="\"reachable\" = 'no'",
                                               label=tr("no route to a road")))
    layer.setRenderer(QgsRuleBasedRenderer(root))


def landings_style(layer):
    from qgis.core import QgsMarkerSymbol, QgsSingleSymbolRenderer

    sym = QgsMarkerSymbol.createSimple({"name": "square", "color": "#ffd700", "outline_color": "#000000",
                                        "size": "2.4"})
    layer.setRenderer(QgsSingleSymbolRenderer(sym))
