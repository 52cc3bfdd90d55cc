"""Optimal off-road route, §7 of the paper (issue 5): the move model and an exact solver.

The grid is a directed graph: every cell is a node, every move a→b to one of the 8 (or
16, with knight moves) neighbours an edge whose cost depends on its direction.  The
package, by job:

* :mod:`.surface` — :class:`RouteSurface` / :func:`prepare_surface` (inputs checked and
  bundled), :func:`terrain_gradient`, the direction tables;
* :mod:`.moves` — the move model, defined once (:class:`MoveCoefficients`,
  :func:`move_cost_scalar` for the kernels, :func:`evaluate_moves` in numpy), route statistics;
* :mod:`.search` — :func:`accumulate` (numba or scipy engine; progress and cancel),
  :func:`trace_path`, :func:`backlink_degrees`;
* :mod:`.requests` — point to point (windows exact by a cost bound), nearest end, every end;
* :mod:`._numba_kernels` — the compiled kernels and their cache.

Move model (seed-notes 7 and 9; formulas in docs/model.md), for a→b:

* horizontal length h from the cell sizes, Δz = z_b − z_a, surface distance s = √(h² + Δz²);
* along-move slope α = atan(Δz / h) (uphill positive) → F_G = μ_G(α)·W, table 3.1;
* lateral inclination across the move, at a and at b, from the terrain gradient
  (seed-notes 9) → no-go above the limit (8.5°, §3.1.1);
* F = F_G + ½(F_b(a) + F_b(b)), floored at F_min (rolling on a paved road, §7.1);
* power check eq 2.11: no-go where P_net / F < 0.1 m/s;
* energy cost = s·F·k (kJ) or time cost = s / v · k with v = min(v_max, P_net / F), where
  k = max(k_min, ½(k(a) + k(b))) is the coefficient of disadvantage (§3.1.3, seed-notes 8).

Direction codes (the backlink raster stores them; row offsets point south, columns east):

====  ========  ======  ===  ====  ========  ======
code  (dr, dc)  name    .    code  (dr, dc)  name
====  ========  ======  ===  ====  ========  ======
0     (0, 1)    E            8     (−1, 2)   ENE
1     (−1, 1)   NE           9     (−2, 1)   NNE
2     (−1, 0)   N            10    (−2, −1)  NNW
3     (−1, −1)  NW           11    (−1, −2)  WNW
4     (0, −1)   W            12    (1, −2)   WSW
5     (1, −1)   SW           13    (2, −1)   SSW
6     (1, 0)    S            14    (2, 1)    SSE
7     (1, 1)    SE           15    (1, 2)    ESE
====  ========  ======  ===  ====  ========  ======

The code is always the direction of the physical move (travel direction).  Forward
search: back[b] = d means the route reached b from a = b − off[d].  Reverse search:
back[a] = d means the route leaves a to b = a + off[d].  −1 marks sources and
unreached cells.
"""

from .corridor import ALTERNATIVE_MAX_SHARED, ALTERNATIVE_PENALTY, alternative_routes, route_corridor, shared_fraction
from .moves import (
    MoveCoefficients,
    evaluate_moves,
    move_cost_grid,
    move_cost_scalar,
    path_moves,
    route_statistics,
)
from .requests import (
    Route,
    bound_terms,
    nearest_end_accumulation,
    point_errors,
    point_problem,
    route_cost_lower_bound,
    route_point_to_point,
    routes_from_road_to_stands,
    routes_to_every_end,
    routes_to_nearest_end,
)
from .search import (
    ENGINES,
    Accumulation,
    Progress,
    SearchCancelled,
    accumulate,
    backlink_degrees,
    numba_available,
    trace_path,
)
from .segments import FORCES, MIN_STRETCH_M, SLOPE_BANDS_DEG, move_forces, route_segments
from .surface import (
    CELL_PROBLEMS,
    COST_KINDS,
    DIRECTION_NAMES,
    OFFSETS,
    RouteSurface,
    WindowedSurface,
    direction_offsets,
    prepare_surface,
    sub_surface,
    terrain_gradient,
)

__all__ = [
    "ALTERNATIVE_MAX_SHARED",
    "ALTERNATIVE_PENALTY",
    "alternative_routes",
    "route_corridor",
    "shared_fraction",
    "FORCES",
    "MIN_STRETCH_M",
    "SLOPE_BANDS_DEG",
    "move_forces",
    "route_segments",
    "OFFSETS",
    "DIRECTION_NAMES",
    "ENGINES",
    "COST_KINDS",
    "CELL_PROBLEMS",
    "RouteSurface",
    "WindowedSurface",
    "bound_terms",
    "Accumulation",
    "Route",
    "MoveCoefficients",
    "Progress",
    "SearchCancelled",
    "direction_offsets",
    "terrain_gradient",
    "prepare_surface",
    "sub_surface",
    "evaluate_moves",
    "move_cost_scalar",
    "move_cost_grid",
    "accumulate",
    "trace_path",
    "path_moves",
    "route_statistics",
    "point_problem",
    "point_errors",
    "route_point_to_point",
    "route_cost_lower_bound",
    "routes_to_nearest_end",
    "nearest_end_accumulation",
    "routes_to_every_end",
    "routes_from_road_to_stands",
    "backlink_degrees",
    "numba_available",
]
