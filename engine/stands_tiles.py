"""Stands to road in tiles: each tile of stands routed in a window of the grid (the tile and a halo of
``MAX_FORWARDING_M`` around it), the tiles in process or on a Dask cluster (docs/cluster.md).

A tile is routed by :func:`route_tile`, which runs where the tile runs (this process or a Dask
worker; QGIS-free): it reads its window of the aligned rasters itself (:func:`.raster_io.read_box`,
one cell more on every side so that the terrain gradient at the window border is that of the whole
grid), builds the route surface of the window with the same functions as the single-machine run
(:func:`route_inputs_arrays`, :func:`model.route.prepare_surface`, :func:`model.route.sub_surface`)
and runs the same request, :func:`model.route.routes_to_nearest_end`, from the road cells of the
window.  Every move inside the window costs what it costs in the whole grid, so a route found in the
window is a route of the grid, and its cost is an upper bound of the stand's optimum.

**The halo certificate.**  A route that leaves the window has a last cell ``a`` inside it before its
first move out, within two cells (a knight move) of a window side that is not the grid edge (the
*ring*); its part stand → ``a`` lies in the window and costs at least ``R(stand)``, the cheapest
stand → ring cost in the window, and every further move costs more than 0.  So when ``R(stand) ≥
C(stand)`` (the window's best cost to a road) no route leaving the window is cheaper: the window's
route is the grid's optimum, the route of the single-machine run (cost, path and figures identical,
up to the order between exactly equal-cost routes).  Otherwise the stand is **flagged**
(``halo_exceeded``): its best route might leave the window.  Both costs come from ONE reverse search
from the road cells and the ring cells together (:func:`_loaded_routes`): a stand whose cheapest end
is a road is proved; only the flagged stands are searched again from the roads alone.  A stand
that reaches neither is enclosed in the window without a road: unreachable for sure.  The empty leg (landing →
stand on RESISTANCE_EMPTY) is certified the same way with a forward search from the ring
(every route entering the window from outside costs at least ring → stand).
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from ..model import route as mroute
from . import blocks
from . import raster_io as rio

__all__ = ["Tile", "TileInputs", "StandResult", "plan_tiles", "route_tile", "run_tiles", "heights",
           "resistance", "risk_masked", "disadvantage", "RING_CELLS"]

RING_CELLS = 2
"""Width of the ring of a window side (cells): the longest move (a knight move) reaches 2 cells."""


# ------------------------------------------------------------------------------ raster values


def _float_with(values, nodata, fill) -> np.ndarray:
    """``values`` as a new float64 array with ``fill`` where ``nodata`` (one whole-grid array, not two)."""
    out = np.array(values, dtype=float)
    np.copyto(out, fill, where=nodata)
    return out


def heights(values, nodata) -> np.ndarray:
    """DEM heights as the route surface takes them [m]: float, NaN where nodata."""
    return _float_with(values, nodata, np.nan)


def resistance(values, nodata) -> np.ndarray:
    """F_b as the route surface takes it [kN]: float, inf (no-go) where nodata."""
    return _float_with(values, nodata, np.inf)


def risk_masked(fb, p_values, p_nodata, max_p_nogo: float):
    """(F_b with the cells of P(no-go) > ``max_p_nogo`` or P nodata as no-go (inf), P(no-go) with NaN)."""
    p = np.where(p_nodata, np.nan, p_values.astype(float))
    risky = ~(p <= max_p_nogo) & np.isfinite(fb)  # NaN (nodata) is no-go too
    return np.where(risky, np.inf, fb), p


def disadvantage(values, nodata) -> np.ndarray:
    """The coefficient of disadvantage as the route surface takes it: float, inf (forbidden) where nodata."""
    return _float_with(values, nodata, np.inf)


# ------------------------------------------------------------------------------ tiles


@dataclass(frozen=True)
class TileInputs:
    """What every tile reads and how it prices moves (picklable; paths on the DEM grid)."""

    shape: tuple
    """(rows, columns) of the DEM grid."""
    dem: str
    resistance: str
    roads: str
    """A raster of road indices on the grid (> 0: a road cell)."""
    surface: Mapping
    """Keyword arguments of :func:`model.route.prepare_surface` but the arrays (cell size, machine figures,
    neighbours, cost, lateral limit, load state)."""
    disadvantage: str | None = None
    p_nogo: str | None = None
    max_p_nogo: float = 1.0
    resistance_empty: str | None = None
    surface_empty: Mapping | None = None
    """prepare_surface arguments of the machine without load (with ``resistance_empty``)."""


@dataclass(frozen=True)
class Tile:
    """One tile of stands: its window ``box`` = (r0, r1, c0, c1) (half open; the tile and its halo,
    clipped to the grid) and its stands (position in the caller's list, cell, whether the loaded
    route is searched — False for a stand whose cell is no-go loaded, which only gets an empty leg)."""

    index: int
    count: int
    box: tuple
    stands: tuple
    cells: tuple
    loaded: tuple


@dataclass
class StandResult:
    """One stand's routes from its tile (global cells)."""

    stand: int
    route: mroute.Route | None = None
    """The loaded route stand → road (None when not searched)."""
    empty: mroute.Route | None = None
    """The empty leg landing → stand (None without RESISTANCE_EMPTY)."""
    halo_exceeded: bool = False
    """The best route (either leg) might leave the window: the result may differ from the whole grid's."""
    tile: int = 0
    """The index of the stand's tile."""


def plan_tiles(cells: Sequence, loaded: Sequence[bool], shape, cellsize, tile_size_m: float,
               halo_m: float) -> list[Tile]:
    """Group the stands (their ``cells``) by the tile of ``tile_size_m`` containing their cell; each tile's
    window is the tile grown by ``halo_m`` on every side, clipped to the grid.  Tiles in row-major
    order, each tile's stands in the order given; tiles without stands are left out."""
    nr, nc = shape
    dx, dy = float(cellsize[0]), float(cellsize[1])
    tr, tc = max(1, int(round(tile_size_m / dy))), max(1, int(round(tile_size_m / dx)))
    hr, hc = int(math.ceil(halo_m / dy)), int(math.ceil(halo_m / dx))
    groups: dict = {}
    for k, (r, c) in enumerate(cells):
        groups.setdefault((int(r) // tr, int(c) // tc), []).append(k)
    keys = sorted(groups)
    tiles = []
    for index, (ti, tj) in enumerate(keys):
        members = groups[ti, tj]
        box = (max(0, ti * tr - hr), min(nr, (ti + 1) * tr + hr), max(0, tj * tc - hc), min(nc, (tj + 1) * tc + hc))
        tiles.append(Tile(index, len(keys), box, tuple(members), tuple(tuple(map(int, cells[k])) for k in members),
                          tuple(bool(loaded[k]) for k in members)))
    return tiles


def _window_surface(inputs: TileInputs, box, resistance_path: str, kwargs) -> mroute.RouteSurface:
    """The route surface of window ``box``, read with one more cell on every side (where the grid has it)
    so that its gradients, hence its move costs, are those of the whole grid."""
    nr, nc = inputs.shape
    r0, r1, c0, c1 = box
    rr0, rr1, cc0, cc1 = max(0, r0 - 1), min(nr, r1 + 1), max(0, c0 - 1), min(nc, c1 + 1)

    def read(path):
        return rio.read_box(path, rr0, cc0, rr1 - rr0, cc1 - cc0)

    with rio._gdal_exceptions():
        z = heights(*read(inputs.dem))
        fb = resistance(*read(resistance_path))
        if inputs.p_nogo:
            fb = risk_masked(fb, *read(inputs.p_nogo), inputs.max_p_nogo)[0]
        dis = disadvantage(*read(inputs.disadvantage)) if inputs.disadvantage else None
    surface = mroute.prepare_surface(z, fb, disadvantage=dis, **dict(kwargs))
    return mroute.sub_surface(surface, r0 - rr0, r1 - rr0, c0 - cc0, c1 - cc0)


def _ring(surface: mroute.RouteSurface, box, shape) -> list:
    """The open cells (local) within :data:`RING_CELLS` of a side of window ``box`` that is not the grid edge."""
    nr, nc = shape
    r0, r1, c0, c1 = box
    ring = np.zeros(surface.shape, bool)
    w = RING_CELLS
    if r0 > 0:
        ring[:w] = True
    if r1 < nr:
        ring[-w:] = True
    if c0 > 0:
        ring[:, :w] = True
    if c1 < nc:
        ring[:, -w:] = True
    rows, cols = np.nonzero(ring & ~surface.blocked)
    return list(zip(rows.tolist(), cols.tolist()))


def _ring_cost(surface, ring, cells, costs, reverse, progress):
    """Per cell: the cheapest cell → ring (``reverse``) or ring → cell cost in the window, exact up to
    max(costs) (inf beyond: enough for the certificate); unlimited when a cost is inf."""
    if not ring or not cells:
        return np.full(len(cells), np.inf)
    limit = max(costs) if costs and all(np.isfinite(costs)) else np.inf
    acc = mroute.accumulate(surface, ring, reverse=reverse, targets=cells, cost_limit=limit, table=True,
                            progress=progress)
    return np.array([acc.cost[c] for c in cells])


def _loaded_routes(surface, starts, ends, ring, progress):
    """[(route, flagged)] of the loaded legs start → road in a window.

    ONE reverse search from the road cells and the ring cells together: a start whose cheapest end is a
    road cell costs no more to the road than to the ring — proved, and its route is the road-only
    search's (every cell on it costs less to the road than to the ring, so the search tree along it is
    the same); a start whose cheapest end is a ring cell is flagged and routed again from the road
    cells alone (its best route inside the window); a start that reaches neither is enclosed in the
    window without a road: no route at all, not flagged."""
    prog = mroute.Progress.of(progress)
    road_set = set(ends)
    ring = [c for c in ring if c not in road_set]
    if not ends and not ring:
        return [(_no_road(k), False) for k in range(len(starts))]
    routes, _acc = mroute.routes_to_nearest_end(surface, starts, list(ends) + ring, progress=prog.sub(0.0, 0.7))
    flagged = [k for k, rt in enumerate(routes) if rt.status == "ok" and rt.end_index >= len(ends)]
    again = []
    if flagged and ends:
        again, _acc = mroute.routes_to_nearest_end(surface, [starts[k] for k in flagged], ends,
                                                   progress=prog.sub(0.7, 1.0))
    for n, k in enumerate(flagged):
        routes[k] = again[n] if again else _no_road(k)
        routes[k].start_index = k
    prog(1.0)
    flags = set(flagged)
    return [(rt, k in flags) for k, rt in enumerate(routes)]


def _no_road(k: int) -> mroute.Route:
    return mroute.Route(k, -1, None, {"cost": np.inf}, status="error", message="no road cell in the window")


def _no_route(route: mroute.Route | None) -> bool:
    """True for a route that failed because nothing connects the stand to a road (not a bad cell)."""
    return route is not None and route.status != "ok" and (
        route.error is None or route.error.code in ("no_route", "no_usable_end", "no_end_points"))


def _shifted(route: mroute.Route, r0: int, c0: int) -> mroute.Route:
    if route.path is not None:
        route.path = [(r + r0, c + c0) for r, c in route.path]
    return route


def route_tile(tile: Tile, inputs: TileInputs, progress=None) -> list[StandResult]:
    """Route the stands of ``tile`` in its window (see the module docstring); results in the tile's order.
    ``progress``: the callback of :func:`model.route.accumulate` (True = cancel)."""
    prog = mroute.Progress.of(progress)
    box = tile.box
    r0, r1, c0, c1 = box
    out = [StandResult(stand=k, tile=tile.index) for k in tile.stands]
    local = [(r - r0, c - c0) for r, c in tile.cells]
    surface = _window_surface(inputs, box, inputs.resistance, inputs.surface)
    with rio._gdal_exceptions():
        idx = rio.read_box(inputs.roads, r0, c0, r1 - r0, c1 - c0)[0]
    er, ec = np.nonzero((idx > 0) & ~surface.blocked)
    ends = list(zip(er.tolist(), ec.tolist()))
    which = [j for j, is_loaded in enumerate(tile.loaded) if is_loaded]
    landings = [None] * len(out)
    if which:
        starts = [local[j] for j in which]
        routes = _loaded_routes(surface, starts, ends, _ring(surface, box, inputs.shape), prog.sub(0.0, 0.5))
        for j, (rt, flagged) in zip(which, routes):
            out[j].halo_exceeded = flagged
            if rt.status == "ok":
                landings[j] = rt.path[-1]
            out[j].route = _shifted(rt, r0, c0)
    if inputs.resistance_empty:
        empty = _window_surface(inputs, box, inputs.resistance_empty, inputs.surface_empty)
        legs = mroute.routes_from_road_to_stands(empty, local, landings, ends, progress=prog.sub(0.5, 0.8))
        costs = [leg.cost if leg.status == "ok" else np.inf for leg in legs]
        ring_cost = _ring_cost(empty, _ring(empty, box, inputs.shape), local, costs, False, prog.sub(0.8, 1.0))
        for j, leg in enumerate(legs):
            if leg.status == "ok":
                out[j].halo_exceeded |= bool(ring_cost[j] < costs[j])
            elif _no_route(leg):
                out[j].halo_exceeded |= bool(np.isfinite(ring_cost[j]))
            out[j].empty = _shifted(leg, r0, c0)
    prog(1.0)
    return out


# ------------------------------------------------------------------------------ running the tiles


def run_tiles(tiles: Sequence[Tile], inputs: TileInputs, scheduler="", feedback=None,
              progress_range: tuple = (0.0, 100.0)) -> list[StandResult]:
    """Route every tile, in this process (one after the other; a cancel stops inside a tile's search)
    or on a Dask cluster (``scheduler``: ``local:N`` or ``tcp://HOST:PORT``, at most 2 tiles per worker
    in flight).  Returns the stands' results ordered by tile, then by the tile's stands (deterministic,
    whatever the order the tiles complete in).  Cancel raises :class:`.raster_io.ProcessingCanceled`; a
    tile whose workers died on every try raises :class:`.blocks.ClusterError`."""
    spec = scheduler if isinstance(scheduler, blocks.Scheduler) else blocks.parse_scheduler(scheduler)
    p0, p1 = progress_range
    n_stands = max(1, sum(len(t.stands) for t in tiles))
    results: dict = {}
    done_stands = 0

    def report(extra=0.0):
        if feedback is not None:
            feedback.setProgress(p0 + (p1 - p0) * (done_stands + extra) / n_stands)

    if spec.kind == "inprocess":
        for t in tiles:
            if feedback is not None and feedback.isCanceled():
                raise rio.ProcessingCanceled("canceled by the user")
            size = len(t.stands)

            def progress(fraction, size=size):
                report(fraction * size)
                return feedback is not None and feedback.isCanceled()

            try:
                results[t.index] = route_tile(t, inputs, progress if feedback is not None else None)
            except mroute.SearchCancelled:
                raise rio.ProcessingCanceled("canceled by the user") from None
            done_stands += size
            report()
        return [r for t in tiles for r in results[t.index]]
    with blocks._dask_client(spec) as client:
        n = max(1, sum(w.get("nthreads", 1) for w in client.scheduler_info().get("workers", {}).values()))
        submit = lambda t: client.submit(route_tile, t, inputs, pure=False)  # noqa: E731
        with contextlib.closing(blocks.completed_in_turn(tiles, submit, n, feedback, client.cancel)) as finished:
            for t, fut in finished:
                results[t.index] = blocks.future_result(
                    fut, f"tile {t.index + 1} of {t.count} (rows {t.box[0]} … {t.box[1]}, "
                         f"columns {t.box[2]} … {t.box[3]})")
                done_stands += len(t.stands)
                report()
    return [r for t in tiles for r in results[t.index]]
