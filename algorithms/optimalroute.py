"""terrainmobility:optimalroute — the optimal off-road route (§7, issue 5).

Thin glue: read the DEM, the horizontal resistance F_b (Cost surface output) and the
optional coefficient of disadvantage aligned to the DEM grid (:mod:`.raster_io`),
reproject the start and end points into the DEM CRS, call
:func:`model.route.routes_to_nearest_end` (one reverse multi-source search from the
ends; exact on the directed grid) or :func:`model.route.routes_to_every_end`, and
write the routes (lines), the accumulated cost raster (cost from each cell to the
nearest end) and the backlink raster (direction code of the first move toward it).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Optional

import numpy as np
from qgis.core import (
    QgsCoordinateTransform,
    QgsFeature,
    QgsFeatureSink,
    QgsField,
    QgsFields,
    QgsProcessing,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterLayer,
    QgsWkbTypes,
)

from ..i18n_support import tr, tr_noop
from ..model import route as mroute
from ..model import timing
from ..model.machine import Machine, machine_summary
from . import field_types as ft
from . import raster_io as rio
from . import route_common as rc
from . import route_explain as rx
from . import styling
from .machine_params import machine_for_resistance, machine_help, machine_problems, resistance_machine_help
from .pipeline import PipelineAlgorithm, RasterOutput

START_POINTS = "START_POINTS"
END_POINTS = "END_POINTS"
EVERY_END = "ROUTE_TO_EVERY_END"
OUTPUT_ROUTES = "OUTPUT_ROUTES"
OUTPUT_ACCUMULATED = "OUTPUT_ACCUMULATED"
OUTPUT_BACKLINK = "OUTPUT_BACKLINK"
ALTERNATIVES = "ALTERNATIVES"
MAX_ALTERNATIVES = 20

FLOAT_NODATA = -9999.0
EXTENDED_FIELDS = (("route_id", ft.LONG), ("rank", ft.LONG), ("extra_cost_pct", ft.DOUBLE),
                   ("shared_fraction", ft.DOUBLE))
"""OUTPUT_ROUTES fields written with ALTERNATIVES or OUTPUT_SEGMENTS (route_id = the feature's position)."""
BACKLINK_NODATA = -1

RASTER_OUTPUTS = (
    RasterOutput(OUTPUT_ACCUMULATED, tr_noop("Accumulated cost to the nearest end"), "float64", FLOAT_NODATA, 1,
                 ("cost",), style=lambda run: styling.pseudocolor_style(run.ranges.get(OUTPUT_ACCUMULATED)),
                 optional=True),
    RasterOutput(OUTPUT_BACKLINK, tr_noop("Backlink (direction of the first move)"), "int16", BACKLINK_NODATA, 1,
                 ("direction code",), tr_noop("Backlink (direction code)"), optional=True),
    rx.CORRIDOR_OUTPUT,
)
"""OUTPUT_ACCUMULATED and OUTPUT_BACKLINK are optional and off by default: without them (and without
a corridor or alternatives) a single start–end pair is routed with the windowed point-to-point
search (model.route.route_point_to_point), no whole-grid search."""


@dataclass(frozen=True)
class RouteRequest:
    """The parameters of one optimal-route run, read once."""

    machine: Machine
    neighbours: int
    cost_kind: str
    lateral_limit_deg: float
    every_end: bool
    alternatives: int
    corridor_pct: Optional[float]


class OptimalRouteAlgorithm(PipelineAlgorithm):
    ALG_ID = "optimalroute"
    GROUP_ID = "routing"
    TAGS = "route,least cost,optimal route,off-road,cost distance,anisotropic,r.walk,forwarder,harvester"
    RASTER_OUTPUTS = RASTER_OUTPUTS
    FIELD_PARAMETERS = {"dem": rc.DEM, "resistance": rc.RESISTANCE, "disadvantage": rc.DISADVANTAGE,
                        "neighbours": rc.NEIGHBOURS, "cost": rc.COST, "lateral_limit_deg": rc.LATERAL_LIMIT_DEG,
                        "start": START_POINTS, "end": END_POINTS}

    def displayName(self):  # noqa: N802
        return tr("Optimal off-road route")

    def shortHelpString(self):  # noqa: N802
        return tr(
            "<p>The cheapest route of the machine across the terrain (§7): every move to one of the 8 "
            "neighbours (or 16 with knight moves) is priced in its direction of travel. For a move a→b: "
            "surface distance <b>s = √(h² + Δz²)</b> [m]; along-move slope α → slope resistance "
            "<b>F_G = μ_G(α)·W</b> (table 3.1, gentle downhill expulsive) [kN]; "
            "<b>F = F_G + ½(F_b(a) + F_b(b))</b>, at least F_min = 0.015·W (paved road) [kN]; "
            "<b>energy = s·F</b> [kJ] or <b>time = s / v</b> [s] with v = min(v_max, v_terrain, P_net/F) [m/s], "
            "v_terrain the driving speed the terrain allows (slower uphill, downhill and on soft ground, "
            "loaded slower than empty; docs/model.md); "
            "both multiplied by the mean coefficient of disadvantage of a and b (≥ 0.1).</p>"
            "<p><b>No-go moves</b>: a lateral inclination across the move above the limit (default 8.5°) "
            "at a or at b; P_net/F below 0.1 m/s (eq 2.11); a no-go cell (resistance nodata, DEM nodata, "
            "forbidden disadvantage) at a, at b, or — for diagonal and knight moves — in a cell the move "
            "passes, so a forbidden line is never jumped.</p>"
            "<p><b>Inputs</b>: DEM in a projected CRS (metres; a geographic DEM is refused); RESISTANCE = "
            "the Cost surface output F_b [kN], nodata = no-go; optional DISADVANTAGE raster (Cost surface "
            "diagnostic, nodata = forbidden). Rasters are aligned to the DEM grid with GDAL (nearest). "
            "Start and end points in any CRS are reprojected.</p>"
            "<p><b>Routes</b>: each start gets the cheapest route to any end (one exact search from all "
            "ends over the reversed moves), or with <i>route to every end</i> one route per start and end. "
            "OUTPUT_ROUTES attributes: start_id, end_id (feature ids), cost (kJ or s, with disadvantage), "
            "length_m (horizontal), surface_length_m, energy_kj (Σ s·F), time_s (Σ s/v), max_slope_deg "
            "(largest |α|), max_lateral_deg, mean_speed_m_s (surface length / time), status (ok/error) and "
            "message (why a start has no route: outside the DEM, on nodata, in a no-go cell, or no route "
            "possible).</p>"
            "<p><b>Rasters</b> (optional, off by default: without them one start and one end are routed with "
            "a fast search in a window around the two points): OUTPUT_ACCUMULATED = cost of the cheapest "
            "route from each cell to the nearest end (nodata where no route); OUTPUT_BACKLINK = direction "
            "code of the first move of that route "
            "(0 E, 1 NE, 2 N, 3 NW, 4 W, 5 SW, 6 S, 7 SE; knight moves 8 ENE, 9 NNE, 10 NNW, 11 WNW, 12 WSW, "
            "13 SSW, 14 SSE, 15 ESE; −1 at the ends and where no route).</p>"
        ) + rc.risk_help() + rx.alternatives_help() + rx.segments_help() + rx.corridor_help() \
            + resistance_machine_help() + machine_help()

    def initAlgorithm(self, config=None):  # noqa: N802
        rc.add_grid_parameters(self)
        self.addParameter(QgsProcessingParameterFeatureSource(
            START_POINTS, tr("Start points"), [QgsProcessing.TypeVectorPoint]))
        self.addParameter(QgsProcessingParameterFeatureSource(
            END_POINTS, tr("End points"), [QgsProcessing.TypeVectorPoint]))
        rc.add_move_parameters(self)
        self.addParameter(QgsProcessingParameterRasterLayer(
            rc.DISADVANTAGE, tr("Coefficient of disadvantage raster (nodata = forbidden)"), optional=True))
        rc.add_risk_parameters(self)
        self.addParameter(QgsProcessingParameterBoolean(
            EVERY_END, tr("Route from every start to every end (else: to the cheapest end)"), defaultValue=False))
        self.addParameter(QgsProcessingParameterNumber(
            ALTERNATIVES, tr("Alternative routes per route (0 = none)"), QgsProcessingParameterNumber.Integer,
            defaultValue=0, minValue=0, maxValue=MAX_ALTERNATIVES))
        self.addParameter(QgsProcessingParameterFeatureSink(OUTPUT_ROUTES, tr("Optimal routes"),
                                                            QgsProcessing.TypeVectorLine))
        rx.add_segment_parameters(self)
        rx.add_corridor_parameters(self)
        self.add_raster_outputs()

    def check_parameters(self, parameters, context):
        return list(machine_problems(self, parameters, context))

    # ------------------------------------------------------------------------ running
    def resolve(self, run) -> RouteRequest:
        p, ctx = run.parameters, run.context
        neighbours, cost_kind, lateral = rc.move_options(self, p, ctx)
        machine = machine_for_resistance(self, p, ctx, run.feedback, self.raster_source(p, rc.RESISTANCE, ctx))
        alternatives = self.parameterAsInt(p, ALTERNATIVES, ctx) if self.is_set(p, ALTERNATIVES) else 0
        return RouteRequest(machine, neighbours, cost_kind, lateral, self.parameterAsBoolean(p, EVERY_END, ctx),
                            alternatives, rx.corridor_pct(self, p, ctx))

    def execute(self, req: RouteRequest, run):
        timing.gap("start-up to execute (QGIS, Processing, parameters)")
        try:
            return self._execute(req, run)
        finally:
            timing.write()

    def _execute(self, req: RouteRequest, run):
        feedback = run.feedback
        p, ctx = run.parameters, run.context
        want_rasters = bool(any(run.paths.get(name) for name in (OUTPUT_ACCUMULATED, OUTPUT_BACKLINK)))
        with run.step(tr("Reading the DEM and the resistance"), 0, 10):
            grid, crs = rc.route_grid(self, p, ctx)
            summary = machine_summary(req.machine)
            feedback.pushInfo(tr("Grid: {0} × {1} cells of {2:g} × {3:g} m; W = {4:.1f} kN, P_net = {5:.1f} kW, "
                                 "F_min = {6:.2f} kN.").format(grid.xsize, grid.ysize, grid.cell_size_x,
                                                                grid.cell_size_y, summary["W_TOTAL_KN"],
                                                                summary["NET_POWER_KW"], summary["F_MIN_KN"]))
            starts = self._points(p, START_POINTS, ctx, crs, grid, feedback)
            ends = self._points(p, END_POINTS, ctx, crs, grid, feedback)
            # One start and one end, no rasters, no corridor, no alternatives: the windowed
            # point-to-point search, which reads only its windows of the rasters.
            windows = None
            if (not want_rasters and req.corridor_pct is None and not req.alternatives and len(starts) == 1
                    and len(ends) == 1 and starts[0][1] and ends[0][1]):
                windows = rc.RouteWindows.open(self, p, ctx, run.workdir, grid, crs)
            if windows is not None:
                rasters = windows
                surface = windows.surface(self, req.machine, summary, req.neighbours, req.cost_kind,
                                          req.lateral_limit_deg)
            else:
                rasters = rc.read_route_rasters(self, p, ctx, run.workdir, (grid, crs))
                with timing.phase("prepare surface (heights, F_b, gradients)"):
                    surface = rc.route_surface(self, req.machine, summary, rasters, req.neighbours, req.cost_kind,
                                               req.lateral_limit_deg)
                # the surface holds its own copies: free the read arrays (F_b only when COMPONENTS is not set)
                rasters = rasters._replace(z=None, fb=rasters.fb if self.is_set(p, rx.COMPONENTS) else None)
        with run.step(tr("Start and end points on the grid"), 10, 12):
            for _fid, cell, problem in ends:  # start problems are reported with their route
                why = problem or surface.cell_problem(*cell)
                if why:
                    feedback.reportError(problem or tr("end {0} is {1}").format(_fid, rc.cell_problem_text(why)),
                                         fatalError=False)
        with run.step(tr("Searching the cheapest routes"), 12, 85):
            # cells on the grid; the model says which are nodata / no-go
            start_cells = [c if c else (-1, -1) for _, c, _ in starts]
            end_cells = [c if c else (-1, -1) for _, c, _ in ends]
            # The accumulated-cost and backlink rasters need the whole grid searched.
            with timing.phase("search"):
                routes, acc = self._search(run, surface, start_cells, end_cells, req.every_end, want_rasters)
        # the segments' force components: on the grid, or on the last window of a windowed search
        box, fb = None, getattr(rasters, "fb", None)
        if windows is not None:
            box, fb = routes[0].window, None
            if box is None:  # no route: only the bands are checked
                (sr, sc) = starts[0][1]
                box = (sr, sr + 1, sc, sc + 1)
            else:  # the last window read holds the box (and its one-cell halo)
                r0, c0 = box[0] - windows.origin[0], box[2] - windows.origin[1]
                fb = windows.last["fb"][r0:r0 + box[1] - box[0], c0:c0 + box[3] - box[2]]
        components = rx.read_components(self, p, ctx, grid, run.workdir, fb, feedback, box=box)
        if req.alternatives:
            with run.step(tr("Searching the alternative routes"), 85, 88):
                routes = self._alternatives(run, surface, routes, start_cells, end_cells, req.alternatives)
        with run.step(tr("Writing the routes"), 88, 89):
            extended = bool(req.alternatives) or self.is_set(run.parameters, rx.OUTPUT_SEGMENTS)
            with timing.phase("write routes"):
                dest, written = self._write_routes(run, routes, starts, ends, surface, grid, crs, rasters, extended)
        with run.step(tr("Writing the route segments"), 89, 90):
            if windows is not None:  # cut on the last window's surface (its cells offset by the box)
                seg_surface, offset = routes[0].window_surface, (box[0], box[2])
            else:
                seg_surface, offset = surface, (0, 0)
            seg_dest = rx.write_segments(run, written, seg_surface, components, grid.geotransform, crs,
                                         offset=offset)
        if req.corridor_pct is not None:
            with run.step(tr("Searching the corridor"), 90, 96):
                rx.write_corridor(run, surface, start_cells, end_cells, req.corridor_pct, grid)
        if want_rasters:  # optional, off by default: no whole-grid arrays without them
            with run.step(tr("Writing the accumulated cost and backlink rasters"), 96, 100):
                with timing.phase("write ACCUMULATED and BACKLINK"):
                    self._write_rasters(run, req, acc, surface, grid)
        self.style_sink_on_completion(run.context, dest, rc.routes_style)
        out = {OUTPUT_ROUTES: dest, **run.written}
        if seg_dest:
            self.style_sink_on_completion(run.context, seg_dest, rx.segments_style)
            out[rx.OUTPUT_SEGMENTS] = seg_dest
        return out

    @staticmethod
    def _alternatives(run, surface, routes, start_cells, end_cells, k):
        """Each found route followed by up to ``k`` alternatives between its start and end."""
        out = []
        n_found = sum(r.status == "ok" for r in routes)
        with rc.route_search(run) as callback:
            progress = mroute.Progress(callback)
            i = 0
            for r in routes:
                if r.status != "ok":
                    out.append(r)
                    continue
                sub = progress.sub(i / n_found, (i + 1) / n_found)
                i += 1
                alts = mroute.alternative_routes(surface, start_cells[r.start_index], end_cells[r.end_index], k,
                                                 progress=sub)
                r.stats.update(rank=0, shared_fraction=0.0, extra_cost_pct=0.0)
                for a in alts[1:]:
                    a.start_index, a.end_index = r.start_index, r.end_index
                out += [r] + alts[1:]
        return out

    def _points(self, parameters, name, context, dem_crs, grid, feedback):
        """[(feature id, (row, col) or None, problem)] of a point layer, in the DEM grid."""
        source = self.parameterAsSource(parameters, name, context)
        if source is None:
            self.fail(tr("{0}: the point layer could not be read.").format(name))
        ct = QgsCoordinateTransform(source.sourceCrs(), dem_crs, context.transformContext())
        what = tr("start") if name == START_POINTS else tr("end")
        out = []
        for f in source.getFeatures():
            fid = f.id()
            if not f.hasGeometry() or f.geometry().isEmpty():
                out.append((fid, None, tr("{0} {1} has no geometry").format(what, fid)))
                continue
            g, exc = rc.reprojected(f.geometry(), ct)
            if g is None:
                out.append((fid, None, tr("{0} {1} cannot be reprojected to the DEM CRS: {2}").format(what, fid, exc)))
                continue
            if g.isMultipart():
                pts = g.asMultiPoint()
                if len(pts) > 1:
                    feedback.pushWarning(tr("{0} {1} is a multipoint: its first point is used.").format(what, fid))
                pt = pts[0]
            else:
                pt = g.asPoint()
            cell = rc.cell_of_point(pt.x(), pt.y(), grid.geotransform, (grid.ysize, grid.xsize))
            out.append((fid, cell, None if cell else tr("{0} {1} is outside the DEM").format(what, fid)))
        if not out:
            self.fail(tr("{0}: the layer has no features.").format(name))
        return out

    def _write_routes(self, run, routes, starts, ends, surface, grid, crs, rasters, extended):
        """OUTPUT_ROUTES: one line per route found, a row with the reason per start without one;
        ``extended``: also route_id, rank, extra_cost_pct, shared_fraction.  Returns (dest,
        [(route_id, path)] of the routes found)."""
        fields = QgsFields()
        fields.append(QgsField("start_id", ft.LONG))
        fields.append(QgsField("end_id", ft.LONG))
        rc.add_route_stat_fields(fields)
        fields.append(QgsField("status", ft.STRING))
        fields.append(QgsField("message", ft.STRING))
        fields.append(QgsField(rc.MAX_P_NOGO_FIELD, ft.DOUBLE))
        if extended:
            for name, kind in EXTENDED_FIELDS:
                fields.append(QgsField(name, kind))
        sink, dest = run.sink(OUTPUT_ROUTES, fields, QgsWkbTypes.LineString, crs)
        n_ok, written = 0, []
        for n, r in enumerate(routes, 1):
            sid = starts[r.start_index][0]
            eid = ends[r.end_index][0] if r.end_index >= 0 else None
            f = QgsFeature(fields)
            if r.status == "ok":
                n_ok += 1
                f.setGeometry(rc.route_line(r.path, grid.geotransform))
                values = ([sid, eid] + [float(r.stats[k]) for k in rc.ROUTE_STAT_FIELDS]
                          + ["ok", "", rasters.route_max_p_nogo(r.path)])
                written.append((n, r.path))
            else:
                msg = self._message(r.message, starts, ends, r, surface)
                run.feedback.reportError(msg, fatalError=False)
                values = [sid, eid] + [None] * len(rc.ROUTE_STAT_FIELDS) + ["error", msg, None]
            if extended:
                values += [n] + [r.stats.get(k, 0 if k == "rank" else 0.0) if r.status == "ok" else None
                                 for k, _kind in EXTENDED_FIELDS[1:]]
            f.setAttributes(values)
            sink.addFeature(f, QgsFeatureSink.FastInsert)
        run.feedback.pushInfo(tr("{0} of {1} routes found.").format(n_ok, len(routes)))
        return dest, written

    def _write_rasters(self, run, req: RouteRequest, acc, surface, grid) -> None:
        """The accumulated cost (cost from each cell to the nearest end) and backlink rasters, block by
        block from the search's arrays (no whole-grid copies; the range of the costs from the blocks)."""
        outputs = {k: v for k, v in run.raster_specs().items() if k in (OUTPUT_ACCUMULATED, OUTPUT_BACKLINK)}
        if not outputs:
            return
        if OUTPUT_ACCUMULATED in outputs:
            outputs[OUTPUT_ACCUMULATED] = replace(outputs[OUTPUT_ACCUMULATED], descriptions=(f"{req.cost_kind} cost",))
        lo, hi = [np.inf], [-np.inf]

        def block(arrays, masks, win):
            sl = slice(win.row_off, win.row_off + win.n_rows)
            if acc is None:
                return {OUTPUT_ACCUMULATED: np.full((win.n_rows, grid.xsize), np.nan),
                        OUTPUT_BACKLINK: np.full((win.n_rows, grid.xsize), BACKLINK_NODATA, np.int16)}
            cost = acc.cost[sl]
            finite = np.isfinite(cost)
            if finite.any():
                lo[0] = min(lo[0], float(np.min(cost, where=finite, initial=np.inf)))
                hi[0] = max(hi[0], float(np.max(cost, where=finite, initial=-np.inf)))
            return {OUTPUT_ACCUMULATED: np.where(finite, cost, np.nan), OUTPUT_BACKLINK: acc.backlink[sl]}

        run.written.update(rio.process_blocks({}, outputs, block, grid, feedback=run.feedback,
                                              progress_range=run.span))
        if lo[0] <= hi[0]:
            run.ranges[OUTPUT_ACCUMULATED] = (lo[0], hi[0])

    @staticmethod
    def _search(run, surface, start_cells, end_cells, every, want_rasters):
        """(routes, accumulation or None): only the searches needed, with progress and cancel.
        One start and one end without raster outputs: the windowed point-to-point search."""
        with rc.route_search(run) as callback:
            if not want_rasters and len(start_cells) == 1 and len(end_cells) == 1:
                return [mroute.route_point_to_point(surface, start_cells[0], end_cells[0], progress=callback)], None
            if not every:
                return mroute.routes_to_nearest_end(surface, start_cells, end_cells, full=want_rasters,
                                                    progress=callback)
            progress = mroute.Progress(callback)
            split = 0.6 if want_rasters else 1.0
            routes = mroute.routes_to_every_end(surface, start_cells, end_cells, progress=progress.sub(0.0, split))
            acc = None
            if want_rasters:  # the rasters: cost to the nearest end over the whole grid
                acc = mroute.nearest_end_accumulation(surface, end_cells, progress=progress.sub(split, 1.0))
            return routes, acc

    @staticmethod
    def _message(model_msg, starts, ends, route, surface):
        """The model numbers points 0…n−1 and says what went wrong as data (route.error):
        say feature ids, in the user's language."""
        if starts[route.start_index][2]:
            return starts[route.start_index][2]
        if route.end_index >= 0 and ends[route.end_index][2]:
            return ends[route.end_index][2]
        err = route.error
        if err is None:
            return model_msg
        if err.code in ("no_usable_end", "no_end_points"):
            bad = [e[2] or tr("end {0} is {1}").format(e[0], rc.cell_problem_text(surface.cell_problem(*e[1])))
                   for e in ends]
            return tr("no usable end point: {0}").format("; ".join(bad))
        sid = starts[route.start_index][0]
        if err.code == "no_route":
            if err.details.get("end_index") is None:
                return tr("no route possible from start {0} to any end").format(sid)
            return tr("no route possible from start {0} to end {1}").format(sid, ends[err.details["end_index"]][0])
        why = rc.cell_problem_text(err.code)
        if err.field == "start":
            return tr("start {0} is {1}").format(sid, why)
        return tr("end {0} is {1}").format(ends[err.index][0], why)
