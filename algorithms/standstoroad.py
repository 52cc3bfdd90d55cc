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

The parameter and output names, the help and the parameters with their checks are in
:mod:`.standstoroad_params`; roads, stands, haulage centres, start cells and landings in
:mod:`.standstoroad_inputs`; the forwarding cycle's empty leg in :mod:`.standstoroad_cycle`; the output
writers and styles in :mod:`.standstoroad_outputs`.  This module holds the request and the run.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Optional

import numpy as np

from ..engine import blocks
from ..engine import stands_tiles as tiles_engine
from ..i18n_support import tr
from ..model import route as mroute
from ..model.forwarding import forwarding_summary, weighted_cell_centres
from ..model.machine import Machine, machine_summary
from . import route_explain as rx
from .machine_params import machine_for_resistance
from .pipeline import PipelineAlgorithm
from .route_common import (
    COST,
    DEM,
    DISADVANTAGE,
    LATERAL_LIMIT_DEG,
    MAX_P_NOGO,
    MAX_P_NOGO_FIELD,
    NEIGHBOURS,
    P_NOGO,
    RESISTANCE,
    aligned_path,
    cell_of_point,
    move_options,
    read_aligned,
    read_route_rasters,
    route_max_p_nogo,
    route_search,
    route_surface,
    routes_style,
    surface_options,
)
from .standstoroad_cycle import StandsCycle
from .standstoroad_inputs import StandsInputs
from .standstoroad_outputs import StandsOutputs, landings_style, stands_style
from .standstoroad_params import (  # noqa: F401  (the parameter and output names, also standstoroad.<NAME>)
    CENTRE,
    CENTRES,
    DASK_SCHEDULER,
    HALO_EXCEEDED_FIELD,
    MAX_FORWARDING_M,
    MEAN_FORWARDING_DISTANCE_M,
    MEAN_TIME_S,
    OUTPUT_LANDINGS,
    OUTPUT_ROUTES,
    OUTPUT_STANDS,
    REASON,
    RESISTANCE_EMPTY,
    ROAD_FILTER,
    ROADS,
    STAND_ID_FIELD,
    STAND_RESULT_FIELDS,
    STANDS,
    STANDS_REACHABLE,
    STANDS_TOTAL,
    TILE_SIZE_M,
    VOLUME_RASTER,
    WEIGHT_FIELD,
    WEIGHTED_MEAN_FORWARDING_DISTANCE_M,
    StandsParameters,
    stands_help,
)

__all__ = ["StandsToRoadAlgorithm", "cell_of_point", "weighted_cell_centres", "routes_style", "stands_style",
           "landings_style", "CENTRES"]


@dataclass(frozen=True)
class StandsRequest:
    """The parameters of one stands-to-road run, read once."""

    machine: Machine
    centre_mode: str
    neighbours: int
    cost_kind: str
    lateral_limit_deg: float
    cycle: bool
    """True with RESISTANCE_EMPTY: the empty leg road → stand is routed too."""
    tiling: Optional[tuple] = None
    """(scheduler, tile size m, halo m) of a tiled run (TILE_SIZE_M or DASK_SCHEDULER), None: one search."""


# ------------------------------------------------------------------------------ tiles


class StandsTiles:
    """Stands to road in tiles with a halo, in process or on a Dask cluster (:mod:`..engine.stands_tiles`)."""

    def _route_tiles(self, run, req, rasters, results, start_of, road_raster) -> dict:
        """Route the stands in tiles: {"routes": the loaded routes of the stands ``start_of``, "results": the tiles'
        StandResult per stand position, "tiles", "stands"} (every stand with a cell on the grid when the
        cycle is routed, else the stands of ``starts``)."""
        p, ctx, grid, feedback = run.parameters, run.context, rasters.grid, run.feedback
        scheduler, tile_m, halo_m = req.tiling
        extent = max(grid.xsize * grid.cell_size_x, grid.ysize * grid.cell_size_y)
        cell = max(grid.cell_size_x, grid.cell_size_y)
        if halo_m > extent:
            feedback.pushWarning(tr("{0} = {1:g} m is larger than the DEM ({2:g} m): every window is the whole grid.")
                                 .format(MAX_FORWARDING_M, halo_m, extent))
        elif halo_m < 3 * cell:
            feedback.pushWarning(tr("{0} = {1:g} m is less than 3 cells ({2:g} m): most stands will be flagged.")
                                 .format(MAX_FORWARDING_M, halo_m, 3 * cell))
        start_set = set(start_of)
        cellsize = (grid.cell_size_x, grid.cell_size_y)
        which = [i for i, r in enumerate(results) if "cell" in r] if req.cycle else list(start_of)
        empty_path = empty_options = None
        if req.cycle:
            self._empty_resistance(run, rasters)  # its checks; the tiles read their windows of it
            empty_path = aligned_path(self, p, RESISTANCE_EMPTY, ctx, grid, run.workdir)
            empty = replace(req.machine, load_mass_kg=0.0)
            empty_options = dict(surface_options(empty, machine_summary(empty), req.neighbours, req.cost_kind,
                                                 req.lateral_limit_deg, "empty"), cellsize=cellsize)
        inputs = tiles_engine.TileInputs(
            shape=(grid.ysize, grid.xsize), dem=aligned_path(self, p, DEM, ctx, grid, run.workdir, "bilinear"),
            resistance=aligned_path(self, p, RESISTANCE, ctx, grid, run.workdir), roads=road_raster,
            surface=dict(surface_options(req.machine, machine_summary(req.machine), req.neighbours, req.cost_kind,
                                         req.lateral_limit_deg), cellsize=cellsize),
            disadvantage=aligned_path(self, p, DISADVANTAGE, ctx, grid, run.workdir) if self.is_set(
                p, DISADVANTAGE) else None,
            p_nogo=aligned_path(self, p, P_NOGO, ctx, grid, run.workdir) if self.is_set(p, P_NOGO) else None,
            max_p_nogo=self.parameterAsDouble(p, MAX_P_NOGO, ctx),
            resistance_empty=empty_path, surface_empty=empty_options)
        tiles = tiles_engine.plan_tiles([results[i]["cell"] for i in which], [i in start_set for i in which],
                                        inputs.shape, cellsize, tile_m, halo_m)
        feedback.pushInfo(tr("Routing {0} stands in {1} tiles of {2:g} m with a halo of {3:g} m ({4})…").format(
            len(which), len(tiles), tile_m, halo_m, tr("in this process") if scheduler.kind == "inprocess"
            else scheduler.address or f"local:{scheduler.workers}"))
        try:
            done = tiles_engine.run_tiles(tiles, inputs, scheduler, feedback, run.span)
        except blocks.ClusterError as exc:
            self.fail(tr("DASK_SCHEDULER: {0}").format(str(exc)))
        by_stand = {which[res.stand]: res for res in done}
        return {"routes": [by_stand[i].route for i in start_of], "results": by_stand, "tiles": len(tiles),
                "stands": len(which)}

    def _apply_tiles(self, rasters, results, tiled, req) -> None:
        """The halo flags, their reasons and the empty legs of a tiled run into ``results``."""
        halo_m = req.tiling[2]
        for i, res in tiled["results"].items():
            results[i][HALO_EXCEEDED_FIELD] = int(res.halo_exceeded)
            if res.halo_exceeded and res.route is not None:  # (a stand only flagged by its empty leg keeps its reason)
                results[i]["reason"] = (tr("the best route may leave the halo of MAX_FORWARDING_M = {0:g} m around "
                                           "its tile (this is the best route inside it); increase MAX_FORWARDING_M")
                                        if "path" in results[i] else
                                        tr("no route within the halo of MAX_FORWARDING_M = {0:g} m around its tile; "
                                           "increase MAX_FORWARDING_M")).format(halo_m)
        if req.cycle:
            which = sorted(tiled["results"])
            self._apply_empty_legs(rasters, results, which, [tiled["results"][i].empty for i in which])
        for r in results:
            r.setdefault(HALO_EXCEEDED_FIELD, 0)


# ------------------------------------------------------------------------------ algorithm


class StandsToRoadAlgorithm(StandsParameters, StandsInputs, StandsCycle, StandsTiles, StandsOutputs,
                             PipelineAlgorithm):
    ALG_ID = "standstoroad"
    GROUP_ID = "workflow"
    TAGS = "stands,forwarding,forwarding distance,landing,roadside,road,forest,haulage,route,least cost"
    FIELD_PARAMETERS = {"dem": DEM, "resistance": RESISTANCE, "disadvantage": DISADVANTAGE,
                        "neighbours": NEIGHBOURS, "cost": COST, "lateral_limit_deg": LATERAL_LIMIT_DEG,
                        "start": STANDS, "end": ROADS}
    LEGS = ("empty", "loaded")

    def displayName(self):  # noqa: N802
        return tr("Stands to road (forwarding routes and landings)")

    def shortHelpString(self):  # noqa: N802
        return stands_help()

    # ------------------------------------------------------------------------ running
    def resolve(self, run) -> StandsRequest:
        p, ctx = run.parameters, run.context
        neighbours, cost_kind, lateral = move_options(self, p, ctx)
        machine = machine_for_resistance(self, p, ctx, run.feedback, self.raster_source(p, RESISTANCE, ctx))
        return StandsRequest(machine, self.parameterAsEnumString(p, CENTRE, ctx) or "point_on_surface",
                             neighbours, cost_kind, lateral, self.is_set(p, RESISTANCE_EMPTY), self.tiling(p, ctx))

    def execute(self, req: StandsRequest, run):
        p, ctx, feedback, workdir = run.parameters, run.context, run.feedback, run.workdir
        with run.step(tr("Reading the DEM and the resistance"), 0, 5):
            rasters = read_route_rasters(self, p, ctx, workdir)
            grid, dem_crs = rasters.grid, rasters.crs
            reason_raster = read_aligned(self, p, REASON, ctx, grid, workdir)[0] if self.is_set(p, REASON) else None
            surface = route_surface(self, req.machine, machine_summary(req.machine), rasters, req.neighbours,
                                    req.cost_kind, req.lateral_limit_deg)
            components = rx.read_components(self, p, ctx, grid, workdir, rasters.fb, feedback)
        with run.step(tr("Roads on the grid"), 5, 10):
            road_rows, road_fields, road_cells_idx, road_raster = self._road_cells(p, ctx, grid, dem_crs, workdir,
                                                                                      feedback)
            n_road_cells = int((road_cells_idx > 0).sum())
            end_r, end_c = np.nonzero((road_cells_idx > 0) & ~surface.blocked)
            feedback.pushInfo(tr("{0} road cells on the DEM grid, {1} of them passable (landing candidates).")
                              .format(n_road_cells, end_r.size))
        with run.step(tr("Stands and their haulage centres"), 10, 20):
            stands = self._stands(p, ctx, dem_crs, feedback)
            centres = self._centres(stands, req.centre_mode, p, ctx, grid, workdir, feedback)
            results, starts, start_of = self._start_cells(stands, centres, surface, reason_raster, grid)
        with run.step(tr("Searching the routes to the roads"), 20, 85):
            if starts and end_r.size == 0:
                msg = (tr("no road cell within the DEM") if n_road_cells == 0
                       else tr("every road cell is no-go in the cost surface"))
                for i in start_of:
                    results[i]["reason"] = msg
                starts, start_of = [], []
            routes, tiled = [], None
            if req.tiling is not None and (starts or (req.cycle and any("cell" in r for r in results))):
                tiled = self._route_tiles(run, req, rasters, results, start_of, road_raster)
                routes = tiled["routes"]
            elif starts:
                feedback.pushInfo(tr("Accumulating the cost to the roads from {0} road cells ({1} neighbours, "
                                     "{2})…").format(end_r.size, req.neighbours, req.cost_kind))
                with route_search(run) as progress:
                    routes, _acc = mroute.routes_to_nearest_end(surface, starts,
                                                                list(zip(end_r.tolist(), end_c.tolist())),
                                                                progress=progress)
        with run.step(tr("Landings and forwarding figures"), 85, 86):
            landings = self._landings(stands, results, routes, start_of)
            for r in results:
                if "path" in r:
                    r[MAX_P_NOGO_FIELD] = route_max_p_nogo(rasters, r["path"])
        if tiled is not None:
            self._apply_tiles(rasters, results, tiled, req)
        elif req.cycle:
            with run.step(tr("Searching the empty legs from the landings to the stands"), 86, 90):
                self._empty_legs(run, req, rasters, results, list(zip(end_r.tolist(), end_c.tolist())))
        with run.step(tr("Writing the stands, routes and landings"), 90, 100):
            out = self._write_outputs(run, stands, centres, results, landings, road_rows, road_fields,
                                      road_cells_idx, grid.geotransform, dem_crs, halo=req.tiling is not None)
            # route_id of a segment: the position of its (loaded) route in OUTPUT_ROUTES (1, 2, …), where
            # each stand's empty leg, if any, is written just before its loaded leg
            paths, position = [], 0
            for r in results:
                position += 1 if r.get("empty") else 0
                if "path" in r:
                    position += 1
                    paths.append((position, r["path"]))
            seg_dest = rx.write_segments(run, paths, surface, components, grid.geotransform, dem_crs)
            if seg_dest:
                self.style_sink_on_completion(ctx, seg_dest, rx.segments_style)
                out[rx.OUTPUT_SEGMENTS] = seg_dest
        if tiled is not None:
            flagged = sum(1 for r in results if r.get(HALO_EXCEEDED_FIELD))
            feedback.pushInfo(tr("{0} tiles of {1:g} m with a halo of {2:g} m; {3} of {4} stands proved equal to one "
                                 "search over the whole grid.").format(tiled["tiles"], req.tiling[1], req.tiling[2],
                                                                       tiled["stands"] - flagged, tiled["stands"]))
            if flagged:
                feedback.pushWarning(tr("{0} stand(s) flagged halo_exceeded = 1: their best route may leave the halo "
                                        "of MAX_FORWARDING_M = {1:g} m around their tile (their route is the best "
                                        "inside it); increase MAX_FORWARDING_M.").format(flagged, req.tiling[2]))
        reach = [i for i, r in enumerate(results) if "path" in r]
        out.update(forwarding_summary(len(stands), [results[i]["length_m"] for i in reach],
                                      [results[i]["time_s"] for i in reach], [stands[i]["weight"] for i in reach]))
        feedback.pushInfo(tr("{0} of {1} stands reach a road; mean forwarding distance {2:.0f} m; {3} landings.")
                          .format(len(reach), len(stands), out[MEAN_FORWARDING_DISTANCE_M], len(landings)))
        for i, r in enumerate(results):
            if "path" not in r:
                feedback.pushWarning(tr("Stand {0}: not reachable — {1}").format(stands[i]["id"], r["reason"]))
        return out

