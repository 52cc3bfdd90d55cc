"""Optimal off-road route, §7 of the paper (issue 5): the move model and an exact solver.

The grid is a directed graph: every cell is a node, every move a→b to one of the 8 (or
16, with knight moves) neighbours an edge whose cost depends on its direction.

Move model (seed-notes 7 and 9; formulas in docs/model.md), for a→b:

* horizontal length h from the cell sizes, Δz = z_b − z_a, surface distance s = √(h² + Δz²);
* along-move slope α = atan(Δz / h) (uphill positive) → F_G = μ_G(α)·W, table 3.1;
* lateral inclination across the move, at a and at b, from the terrain gradient
  (seed-notes 9) → no-go above the limit (8.5°, §3.1.1);
* F = F_G + ½(F_b(a) + F_b(b)), floored at F_min (rolling on a paved road, §7.1);
* power check eq 2.11: no-go where P_net / F < 0.1 m/s;
* energy cost = s·F·k (kJ) or time cost = s / v · k with v = min(v_max, P_net / F), where
  k = max(k_min, ½(k(a) + k(b))) is the coefficient of disadvantage (§3.1.3, seed-notes 8).

Solver: exact Dijkstra, single- or multi-source, forward (cost *from* the sources) or
reverse (cost *to* the sources, each move still costed in its travel direction a→b).
Engines: a numba kernel on the implicit grid (model/_route_numba.py) and a pure
numpy/scipy fallback (fixed-slot CSR + scipy.sparse.csgraph.dijkstra) that gives the
same accumulated costs.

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

from __future__ import annotations

import contextlib
import functools
from dataclasses import dataclass, field
from typing import List, Optional, Sequence, Tuple

import numpy as np

from . import _route_numba
from .parameters import DEFAULTS, ModelParameters
from .slope import lateral_inclination_deg, slope_resistance_coeff

__all__ = [
    "OFFSETS",
    "DIRECTION_NAMES",
    "ENGINES",
    "COST_KINDS",
    "RouteSurface",
    "Accumulation",
    "Route",
    "direction_offsets",
    "terrain_gradient",
    "prepare_surface",
    "evaluate_moves",
    "move_cost_grid",
    "accumulate",
    "trace_path",
    "path_moves",
    "route_statistics",
    "point_problem",
    "route_point_to_point",
    "route_cost_lower_bound",
    "routes_to_nearest_end",
    "routes_to_every_end",
    "backlink_degrees",
    "numba_available",
]

OFFSETS = np.array(
    [(0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1), (1, 0), (1, 1),
     (-1, 2), (-2, 1), (-2, -1), (-1, -2), (1, -2), (2, -1), (2, 1), (1, 2)],
    dtype=np.int64,
)
"""(row, col) offset of each direction code; 0-7 the 8-neighbourhood, 8-15 knight moves."""

DIRECTION_NAMES = ("E", "NE", "N", "NW", "W", "SW", "S", "SE",
                   "ENE", "NNE", "NNW", "WNW", "WSW", "SSW", "SSE", "ESE")
ENGINES = ("auto", "numba", "scipy")
COST_KINDS = ("energy", "time")

# (dr+2, dc+2) -> direction code, −1 where no move.
_CODE_OF_OFFSET = np.full((5, 5), -1, dtype=np.int64)
for _d, (_r, _c) in enumerate(OFFSETS):
    _CODE_OF_OFFSET[_r + 2, _c + 2] = _d


@contextlib.contextmanager
def _plain_pages():
    """Allocate without numpy's transparent-hugepage advice (madvise) meanwhile.

    The solver's large arrays are touched once and then accessed at random; measured on
    the benchmark machine (docs/benchmarks/route.md), huge-page faults with the kernel's
    defrag=madvise (direct compaction) made first touch up to ~10× slower and the whole
    job ~40 % slower.  The advice is restored afterwards (it only affects performance)."""
    setter = getattr(np.core.multiarray, "_set_madvise_hugepage", None)
    if setter is None:
        yield
        return
    previous = setter(False)
    try:
        yield
    finally:
        setter(previous)


def _plain_pages_call(func):
    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        with _plain_pages():
            return func(*args, **kwargs)
    return wrapper


def numba_available() -> bool:
    """True when the compiled engine can be used."""
    return _route_numba.AVAILABLE


def direction_offsets(neighbours: int = 8) -> np.ndarray:
    """(row, col) offsets of the 8 or 16 move directions, indexed by direction code."""
    if neighbours not in (8, 16):
        raise ValueError(f"neighbours must be 8 or 16, got {neighbours!r}")
    return OFFSETS[:neighbours]


def _crossed_cells(neighbours: int) -> np.ndarray:
    """Per direction: (has_cross, r1, c1, r2, c2), the cells a move passes between a and b.

    Diagonal (dr, dc): the two orthogonal neighbours (dr, 0) and (0, dc), so a move can
    not cut the corner of an 8-connected barrier.  Knight (dr, ±2): (0, dc/2) and
    (dr, dc/2); knight (±2, dc): (dr/2, 0) and (dr/2, dc) — the two cells the straight
    segment between the cell centres crosses.
    """
    out = np.zeros((neighbours, 5), dtype=np.int64)
    for d, (dr, dc) in enumerate(direction_offsets(neighbours)):
        if abs(dr) == 1 and abs(dc) == 1:
            out[d] = (1, dr, 0, 0, dc)
        elif abs(dc) == 2:
            out[d] = (1, 0, dc // 2, dr, dc // 2)
        elif abs(dr) == 2:
            out[d] = (1, dr // 2, 0, dr // 2, dc)
    return out


def _move_geometry(neighbours: int, cellsize_x: float, cellsize_y: float) -> np.ndarray:
    """Per direction: (h, mx, my, |m|): horizontal length and move vector (x east, y north), m."""
    offs = direction_offsets(neighbours).astype(float)
    mx = offs[:, 1] * cellsize_x
    my = -offs[:, 0] * cellsize_y
    h = np.hypot(mx, my)
    return np.column_stack([h, mx, my, np.hypot(mx, my)])


def terrain_gradient(dem, cellsize_x: float, cellsize_y: float) -> Tuple[np.ndarray, np.ndarray]:
    """Terrain gradient (dz/dx east, dz/dy north), m/m, for the lateral inclination.

    Central differences as ``np.gradient`` ((z[i+1] − z[i−1]) / 2Δ); at the raster edge and
    beside nodata (NaN) the one-sided difference to the valid neighbour; 0 where neither
    neighbour is valid.  Rows run south, so dz/dy = −(∂z/∂row) / Δy.
    """
    z = np.asarray(dem, dtype=float)
    valid = np.isfinite(z)

    def along(axis, step):
        if min(z.shape) < 2:
            return np.zeros_like(z)
        with np.errstate(invalid="ignore"):
            g = np.gradient(z, step, axis=axis)
        bad = ~np.isfinite(g)
        if not bad.any():
            return g
        # Only cells beside nodata (few): one-sided difference to the valid neighbour.
        idx = np.nonzero(bad & valid)
        pos = idx[axis]
        n = z.shape[axis]
        plus = list(idx)
        minus = list(idx)
        plus[axis] = np.minimum(pos + 1, n - 1)
        minus[axis] = np.maximum(pos - 1, 0)
        zc = z[idx]
        zp = np.where(pos + 1 < n, z[tuple(plus)], np.nan)
        zm = np.where(pos > 0, z[tuple(minus)], np.nan)
        okp, okm = np.isfinite(zp), np.isfinite(zm)
        with np.errstate(invalid="ignore"):
            fix = np.where(okp & okm, (zp - zm) / (2.0 * step),
                           np.where(okp, (zp - zc) / step, np.where(okm, (zc - zm) / step, 0.0)))
        g[bad] = 0.0
        g[idx] = fix
        return g

    dz_dx = along(1, cellsize_x)
    dz_dy = -along(0, cellsize_y)
    return dz_dx, dz_dy


@dataclass
class RouteSurface:
    """Everything the move model needs, on one grid (arrays are C-contiguous float64)."""

    dem: np.ndarray
    resistance_kn: np.ndarray
    """F_b per cell (kN), finite; no-go cells are marked in ``blocked``."""
    disadvantage: np.ndarray
    """Coefficient of disadvantage per cell (NaN input → 1), finite."""
    blocked: np.ndarray
    """True where the cell is no-go: DEM nodata, resistance inf/NaN, disadvantage inf."""
    dz_dx: np.ndarray
    dz_dy: np.ndarray
    cellsize_x: float
    cellsize_y: float
    weight_kn: float
    net_power_kw: float
    f_min_kn: float
    max_speed_m_s: float
    neighbours: int
    cost: str
    lateral_limit_deg: float
    params: ModelParameters = field(default=DEFAULTS, repr=False)

    @property
    def shape(self) -> Tuple[int, int]:
        return self.dem.shape

    def cell_status(self, row: int, col: int) -> Optional[str]:
        """None when (row, col) is a usable route end point, else the reason in words."""
        nr, nc = self.shape
        if not (0 <= row < nr and 0 <= col < nc):
            return "outside the DEM"
        if self._dem_nodata[row, col]:
            return "on DEM nodata"
        if self.blocked[row, col]:
            if self._res_nogo[row, col]:
                return "in a no-go cell of the resistance raster"
            return "in a forbidden cell (coefficient of disadvantage infinite)"
        return None

    _res_nogo: np.ndarray = field(default=None, repr=False)
    _dem_nodata: np.ndarray = field(default=None, repr=False)
    _bounds: Optional[Tuple[float, float]] = field(default=None, repr=False)


@_plain_pages_call
def prepare_surface(
    dem,
    resistance_kn,
    cellsize: Tuple[float, float],
    *,
    weight_kn: float,
    net_power_kw: float,
    f_min_kn: Optional[float] = None,
    max_speed_m_s: Optional[float] = None,
    neighbours: int = 8,
    cost: str = "energy",
    lateral_limit_deg: Optional[float] = None,
    disadvantage=None,
    params: ModelParameters = DEFAULTS,
) -> RouteSurface:
    """Check and bundle the inputs of the move model.

    ``dem`` (m, NaN = nodata), ``resistance_kn`` F_b (kN; inf or NaN = no-go),
    ``cellsize`` = (Δx, Δy) in m (positive), ``weight_kn`` W of eq 2.3, ``net_power_kw``
    P_net of §2.1.5, ``f_min_kn`` defaults to params.paved_road_rolling·W (§7.1),
    ``max_speed_m_s`` to params.max_speed_m_s, ``lateral_limit_deg`` to
    params.lateral_limit_deg, ``disadvantage`` (optional raster; NaN → 1, inf = forbidden).
    """
    if cost not in COST_KINDS:
        raise ValueError(f"cost must be one of {COST_KINDS}, got {cost!r}")
    direction_offsets(neighbours)
    z = np.ascontiguousarray(dem, dtype=float)
    if z.ndim != 2:
        raise ValueError("dem must be a 2-D array")
    fb = np.ascontiguousarray(resistance_kn, dtype=float)
    if fb.shape != z.shape:
        raise ValueError(f"resistance shape {fb.shape} differs from DEM shape {z.shape}")
    dx, dy = (float(cellsize[0]), float(cellsize[1]))
    if not (dx > 0 and dy > 0):
        raise ValueError(f"cell sizes must be positive, got {cellsize!r}")
    if disadvantage is None:
        k = None
    else:
        k = np.array(disadvantage, dtype=float, copy=True)
        if k.shape != z.shape:
            raise ValueError(f"disadvantage shape {k.shape} differs from DEM shape {z.shape}")
        k[np.isnan(k)] = 1.0
        if np.any(k < 0):
            raise ValueError("coefficient of disadvantage must be >= 0")
    dem_nodata = ~np.isfinite(z)
    res_nogo = ~np.isfinite(fb)
    blocked = dem_nodata | res_nogo
    fb = np.where(res_nogo, 0.0, fb)
    if k is None:
        k = np.ones_like(z)
    else:
        forbidden = ~np.isfinite(k)
        blocked |= forbidden
        k[forbidden] = 1.0
    gx, gy = terrain_gradient(z, dx, dy)
    w = float(weight_kn)
    f_min = params.paved_road_rolling * w if f_min_kn is None else float(f_min_kn)
    if not f_min > 0:
        raise ValueError("F_min must be positive (no move may be free)")
    surf = RouteSurface(
        dem=np.where(dem_nodata, 0.0, z),
        resistance_kn=np.ascontiguousarray(fb),
        disadvantage=np.ascontiguousarray(k),
        blocked=np.ascontiguousarray(blocked),
        dz_dx=gx,
        dz_dy=gy,
        cellsize_x=dx,
        cellsize_y=dy,
        weight_kn=w,
        net_power_kw=float(net_power_kw),
        f_min_kn=f_min,
        max_speed_m_s=float(params.max_speed_m_s if max_speed_m_s is None else max_speed_m_s),
        neighbours=int(neighbours),
        cost=cost,
        lateral_limit_deg=float(params.lateral_limit_deg if lateral_limit_deg is None else lateral_limit_deg),
        params=params,
    )
    surf._res_nogo = res_nogo
    surf._dem_nodata = dem_nodata
    return surf


def evaluate_moves(surface: RouteSurface, rows, cols, dirs) -> dict:
    """The move model for moves from cells (rows, cols) in direction codes ``dirs`` (arrays).

    Returns a dict of arrays: ``go`` (bool), ``length_m`` (h), ``surface_length_m`` (s),
    ``along_slope_deg`` (α, signed), ``lateral_a_deg``, ``lateral_b_deg``, ``force_kn``
    (F, floored), ``speed_m_s`` (v), ``disadvantage`` (k), ``energy_kj`` (s·F, without k),
    ``time_s`` (s/v, without k) and ``cost`` (energy or time × k; inf where not ``go``).
    Moves leaving the grid are not ``go``.
    """
    s_ = surface
    r = np.asarray(rows, dtype=np.int64)
    c = np.asarray(cols, dtype=np.int64)
    d = np.broadcast_to(np.asarray(dirs, dtype=np.int64), r.shape)
    nr, nc = s_.shape
    offs = direction_offsets(s_.neighbours)
    geom = _move_geometry(s_.neighbours, s_.cellsize_x, s_.cellsize_y)
    cross = _crossed_cells(s_.neighbours)
    rb = r + offs[d, 0]
    cb = c + offs[d, 1]
    inside = (r >= 0) & (r < nr) & (c >= 0) & (c < nc) & (rb >= 0) & (rb < nr) & (cb >= 0) & (cb < nc)
    a = np.where(inside, r * nc + c, 0)
    b = np.where(inside, rb * nc + cb, 0)
    blocked = s_.blocked.ravel()
    open_ = inside & ~blocked[a] & ~blocked[b]
    has_cross = cross[d, 0] != 0
    c1 = np.where(inside & has_cross, (r + cross[d, 1]) * nc + c + cross[d, 2], 0)
    c2 = np.where(inside & has_cross, (r + cross[d, 3]) * nc + c + cross[d, 4], 0)
    open_ &= ~(has_cross & (blocked[c1] | blocked[c2]))
    h, mx, my = geom[d, 0], geom[d, 1], geom[d, 2]
    gx, gy = s_.dz_dx.ravel(), s_.dz_dy.ravel()
    lat_a = lateral_inclination_deg(gx[a], gy[a], mx, my)
    lat_b = lateral_inclination_deg(gx[b], gy[b], mx, my)
    z = s_.dem.ravel()
    dz = z[b] - z[a]
    surf_len = np.sqrt(h * h + dz * dz)
    alpha = np.degrees(np.arctan2(dz, h))
    mu = slope_resistance_coeff(alpha, s_.params)
    fb = s_.resistance_kn.ravel()
    force = np.maximum(mu * s_.weight_kn + 0.5 * (fb[a] + fb[b]), s_.f_min_kn)
    v_power = s_.net_power_kw / force
    speed = np.minimum(s_.max_speed_m_s, v_power)
    kd = s_.disadvantage.ravel()
    k = np.maximum(0.5 * (kd[a] + kd[b]), s_.params.disadvantage_min)
    go = open_ & (lat_a <= s_.lateral_limit_deg) & (lat_b <= s_.lateral_limit_deg)
    go &= v_power >= s_.params.min_speed_m_s
    energy = surf_len * force
    time = surf_len / speed
    base = energy if s_.cost == "energy" else time
    return {
        "go": go,
        "length_m": np.broadcast_to(h, r.shape).astype(float),
        "surface_length_m": surf_len,
        "along_slope_deg": alpha,
        "lateral_a_deg": lat_a,
        "lateral_b_deg": lat_b,
        "force_kn": force,
        "speed_m_s": speed,
        "disadvantage": k,
        "energy_kj": energy,
        "time_s": time,
        "cost": np.where(go, base * k, np.inf),
    }


def move_cost_grid(surface: RouteSurface, direction: int, block_rows: int = 512) -> np.ndarray:
    """Cost of the move from every cell in one direction (2-D float64, inf = no-go / off grid)."""
    nr, nc = surface.shape
    out = np.empty((nr, nc), dtype=float)
    cols = np.arange(nc)
    for r0 in range(0, nr, block_rows):
        r1 = min(nr, r0 + block_rows)
        rr, cc = np.meshgrid(np.arange(r0, r1), cols, indexing="ij")
        out[r0:r1] = evaluate_moves(surface, rr, cc, direction)["cost"]
    return out


# --------------------------------------------------------------------------------- solver
@dataclass
class Accumulation:
    """Result of :func:`accumulate`.

    ``cost`` (float64, inf where unreached), ``backlink`` (int8 direction code, −1 at
    sources and unreached cells), ``reverse`` (True: cost *to* the sources),
    ``sources`` (flat indices), ``settled`` (number of exact cells).
    """

    cost: np.ndarray
    backlink: np.ndarray
    reverse: bool
    sources: np.ndarray
    neighbours: int
    settled: int
    engine: str


def _as_flat(points, shape) -> np.ndarray:
    pts = np.asarray(points, dtype=np.int64).reshape(-1, 2)
    nr, nc = shape
    if np.any((pts[:, 0] < 0) | (pts[:, 0] >= nr) | (pts[:, 1] < 0) | (pts[:, 1] >= nc)):
        raise ValueError("a source or target cell lies outside the grid")
    return pts[:, 0] * nc + pts[:, 1]


def _pick_engine(engine: str) -> str:
    if engine not in ENGINES:
        raise ValueError(f"engine must be one of {ENGINES}, got {engine!r}")
    if engine == "auto":
        return "numba" if _route_numba.AVAILABLE else "scipy"
    if engine == "numba" and not _route_numba.AVAILABLE:
        raise RuntimeError("engine='numba' requested but numba is not installed")
    return engine


def _kernel_tables(s: RouteSurface):
    """Per-direction geometry and scalars of the numba kernel (order: _route_numba._edge_cost)."""
    p = s.params
    g = _move_geometry(s.neighbours, s.cellsize_x, s.cellsize_y)
    lat = s.lateral_limit_deg
    tan_lat = np.tan(np.radians(lat)) if lat < 90.0 else np.inf
    geom = np.column_stack([
        g[:, 0], g[:, 1], g[:, 2], g[:, 3] * tan_lat,
        g[:, 0] * np.tan(np.radians(p.slope_max_expulsive_deg)),
        g[:, 0] * np.tan(np.radians(p.slope_steep_deg)),
    ])
    a1, a0 = p.slope_max_expulsive_deg, p.slope_zero_deg
    linear = np.sin(np.radians(a1)) / (a1 - a0)
    off = np.radians(p.slope_steep_offset_deg)
    scal = np.array([
        s.weight_kn, s.net_power_kw, s.f_min_kn, 1.0 / s.max_speed_m_s,
        s.net_power_kw / p.min_speed_m_s, 1.0 if s.cost == "time" else 0.0, a0, linear,
        p.disadvantage_min, np.cos(off), np.sin(off), 1.0 / s.net_power_kw,
    ], dtype=float)
    return geom, scal


PRECOMPUTE_MAX_BYTES = 2.0e9
"""Largest move-cost table (N·K·8 bytes) the numba engine precomputes (else: on the fly)."""

TABLE_MAX_CELLS_BOUNDED = 1 << 22
"""A bounded search (targets or cost limit) on a grid of at most this many cells also uses
the table + bucket kernel (windows of point-to-point routes); larger grids price moves on
the fly and touch only the cells the search settles."""

DINITZ_MARGIN = 1e-6
"""Bucket width Δ = w_min·(1 − margin): the margin (relative) must exceed the rounding of
the accumulated costs relative to w_min (≈ 2.2e-16 × number of buckets passed), so that
a relaxation from the current bucket always lands in a later one."""

DINITZ_MAX_BUCKETS = 1 << 22
"""Largest circular bucket array (⌈w_max/Δ⌉ + 2) of the bucket kernel; beyond it (very
unequal move costs, e.g. large coefficients of disadvantage) the radix heap is used."""


def _to_tiles(a, fill, tile):
    """Row-major 2-D array → flat array in the kernel's tiled order (padded with ``fill``)."""
    nr, nc = a.shape
    ntr, ntc = -(-nr // tile), -(-nc // tile)
    pad = np.full((ntr * tile, ntc * tile), fill, dtype=a.dtype)
    pad[:nr, :nc] = a
    return pad.reshape(ntr, tile, ntc, tile).transpose(0, 2, 1, 3).ravel()


def _from_tiles(flat, shape, tile):
    nr, nc = shape
    ntr, ntc = -(-nr // tile), -(-nc // tile)
    return flat.reshape(ntr, ntc, tile, tile).transpose(0, 2, 1, 3).reshape(ntr * tile, ntc * tile)[:nr, :nc].copy()


def _flat(a):
    return np.ascontiguousarray(a).ravel()


def _accumulate_table(s: RouteSurface, src, reverse, targets, limit):
    """Numba engine with a move-cost table: fill the row-major (N, K) table of all move
    costs in parallel (both cores), then run the bucket kernel (Dinitz) with width Δ =
    w_min·(1 − DINITZ_MARGIN) from the table's smallest positive entry; when ⌈w_max/Δ⌉ + 2 exceeds
    DINITZ_MAX_BUCKETS the radix-heap Dijkstra over the same table."""
    nr, nc = s.shape
    n = nr * nc
    k = s.neighbours
    geom, scal = _kernel_tables(s)
    has_dis = bool(np.any(s.disadvantage != 1.0))
    dis = _flat(s.disadvantage) if has_dis else np.ones(1)
    offs, cross = direction_offsets(k), _crossed_cells(k)
    fbi = np.where(s.blocked, np.inf, s.resistance_kn).ravel()
    w = np.empty((n, k), dtype=float)
    wmin_row = np.empty(nr)
    wmax_row = np.empty(nr)
    _route_numba.precompute_moves_rowmajor(nr, nc, bool(reverse), w, wmin_row, wmax_row, _flat(s.dem),
                                           _flat(s.dz_dx), _flat(s.dz_dy), fbi, dis, has_dis, offs, cross,
                                           geom, scal)
    del fbi
    w_min, w_max = float(wmin_row.min()), float(wmax_row.max())
    cost = np.full(n, np.inf)
    back = np.full(n, -1, dtype=np.int8)
    if not np.isfinite(w_min):  # no finite move at all
        w_min = w_max = 1.0
    delta = w_min * (1.0 - DINITZ_MARGIN)
    nbuckets = 1 << int(np.ceil(w_max / delta) + 2).bit_length()  # a power of two ≥ ⌈w_max/Δ⌉ + 2
    dummy = np.zeros(1)
    if nbuckets <= DINITZ_MAX_BUCKETS:
        nxt = np.empty(n, dtype=np.int32)
        prv = np.full(n, -2, dtype=np.int32)
        settled = _route_numba.dinitz_grid(nr, nc, src, bool(reverse), targets, float(limit), cost, back, w,
                                           offs, 1.0 / delta, nbuckets, nxt, prv)
        del nxt, prv
    else:
        settled = _route_numba.dijkstra_grid(nr, nc, 0, src, bool(reverse), targets, float(limit), cost, back,
                                             True, w, dummy, dummy, dummy, dummy, dis, has_dis, offs, cross,
                                             geom, scal)
    return cost.reshape(nr, nc), back.reshape(nr, nc), int(settled)


def _accumulate_numba(s: RouteSurface, src, reverse, targets, limit, table=None):
    """Numba engine.  A full search (no targets, no limit), or a bounded one on a grid of
    at most TABLE_MAX_CELLS_BOUNDED cells (``table`` None; True: always while the table
    fits in PRECOMPUTE_MAX_BYTES), uses the move-cost table and the bucket kernel
    (:func:`_accumulate_table`); a bounded search on a larger grid prices moves on the fly
    and touches only the cells it settles (radix heap; cells stored in 16 × 16 tiles for
    memory locality, _route_numba.TILE)."""
    nr, nc = s.shape
    k = s.neighbours
    bounded = targets.size > 0 or np.isfinite(limit)
    if table is None:
        table = not bounded or nr * nc <= TABLE_MAX_CELLS_BOUNDED
    if table and nr * nc * k * 8 <= PRECOMPUTE_MAX_BYTES:
        return _accumulate_table(s, src, reverse, targets, limit)
    tile = _route_numba.TILE
    ntc = -(-nc // tile)
    n = (-(-nr // tile)) * ntc * tile * tile
    geom, scal = _kernel_tables(s)
    has_dis = bool(np.any(s.disadvantage != 1.0))
    dis = _to_tiles(s.disadvantage, 1.0, tile) if has_dis else np.ones(1)
    offs, cross = direction_offsets(k), _crossed_cells(k)
    cell = np.empty((n, 4), dtype=float)  # one cache line per cell for the on-the-fly search
    cell[:, 0] = _to_tiles(s.dem, 0.0, tile)
    cell[:, 1] = _to_tiles(s.dz_dx, 0.0, tile)
    cell[:, 2] = _to_tiles(s.dz_dy, 0.0, tile)
    cell[:, 3] = _to_tiles(np.where(s.blocked, np.inf, s.resistance_kn), np.inf, tile)
    w = np.empty((1, k), dtype=float)

    def tiled(flat):
        r, c = np.divmod(flat, nc)
        return (((r // tile) * ntc + c // tile) * tile * tile + (r % tile) * tile + c % tile).astype(np.int64)

    cost = np.full(n, np.inf)
    back = np.full(n, -1, dtype=np.int8)
    settled = _route_numba.dijkstra_grid(
        nr, nc, ntc, tiled(src), bool(reverse), tiled(targets), float(limit), cost, back, False, w,
        cell[:, 0], cell[:, 1], cell[:, 2], cell[:, 3], dis, has_dis, offs, cross, geom, scal,
    )
    del w, cell
    return _from_tiles(cost, (nr, nc), tile), _from_tiles(back, (nr, nc), tile), int(settled)


def _csr_graph(s: RouteSurface, reverse: bool):
    """Fixed-slot CSR (K slots per node, no COO sort): row = node, slot d = direction d.

    Forward: slot d of a holds a→a+off[d].  Reverse: slot d of b holds the edge to
    a = b − off[d] weighted with the travel cost of a→b.  Missing neighbours point to the
    node itself with weight inf (never relaxes).
    """
    from scipy.sparse import csr_matrix

    nr, nc = s.shape
    n = nr * nc
    k = s.neighbours
    offs = direction_offsets(k)
    data = np.empty((n, k), dtype=float)
    indices = np.empty((n, k), dtype=np.int32)
    rr, cc = np.divmod(np.arange(n, dtype=np.int64), nc)
    for d in range(k):
        grid = move_cost_grid(s, d).ravel()
        sign = -1 if reverse else 1
        r2 = rr + sign * offs[d, 0]
        c2 = cc + sign * offs[d, 1]
        inside = (r2 >= 0) & (r2 < nr) & (c2 >= 0) & (c2 < nc)
        other = np.where(inside, r2 * nc + c2, np.arange(n))
        indices[:, d] = other
        if reverse:
            data[:, d] = np.where(inside, grid[np.where(inside, other, 0)], np.inf)
        else:
            data[:, d] = np.where(inside, grid, np.inf)
        del grid
    indptr = np.arange(0, n * k + 1, k, dtype=np.int64)
    if n * k < 2**31:
        indptr = indptr.astype(np.int32)
    return csr_matrix((data.ravel(), indices.ravel(), indptr), shape=(n, n))


def _accumulate_scipy(s: RouteSurface, src, reverse, limit):
    from scipy.sparse.csgraph import dijkstra

    nr, nc = s.shape
    graph = _csr_graph(s, reverse)
    dist, pred, _ = dijkstra(graph, directed=True, indices=src, return_predecessors=True,
                             min_only=True, limit=limit)
    del graph
    n = nr * nc
    back = np.full(n, -1, dtype=np.int8)
    has = pred >= 0
    node = np.nonzero(has)[0]
    p = pred[has].astype(np.int64)
    r, c = np.divmod(node, nc)
    pr, pc = np.divmod(p, nc)
    dr, dc = (pr - r, pc - c) if reverse else (r - pr, c - pc)
    back[node] = _CODE_OF_OFFSET[dr + 2, dc + 2]
    dist = np.where(np.isfinite(dist) & (dist <= limit), dist, np.inf)
    back[~np.isfinite(dist)] = -1
    return dist.reshape(nr, nc), back.reshape(nr, nc), int(np.isfinite(dist).sum())


@_plain_pages_call
def accumulate(
    surface: RouteSurface,
    sources: Sequence[Tuple[int, int]],
    *,
    reverse: bool = False,
    targets: Optional[Sequence[Tuple[int, int]]] = None,
    cost_limit: float = np.inf,
    engine: str = "auto",
    table: Optional[bool] = None,
) -> Accumulation:
    """Exact accumulated cost from (or, ``reverse=True``, to) a set of source cells.

    Forward: cost[b] = min over sources s of the cheapest s→…→b route.  Reverse:
    cost[a] = min over sources s of the cheapest a→…→s route, every move priced in its
    travel direction (the reversed graph).  ``targets`` (numba engine): stop as soon as
    all are settled; ``cost_limit``: stop above it.  Cells not settled when the search
    stops get cost inf and backlink −1 (the values present are exact).  Sources on
    blocked cells are allowed but cannot move.  ``table`` (numba engine): True = always
    price all moves first (bucket kernel), False = on the fly for bounded searches, None =
    by grid size (see :func:`_accumulate_numba`); same results.
    """
    eng = _pick_engine(engine)
    src = _as_flat(sources, surface.shape)
    if src.size == 0:
        raise ValueError("at least one source cell is needed")
    tgt = np.zeros(0, np.int64) if targets is None else _as_flat(targets, surface.shape)
    if eng == "numba":
        cost, back, settled = _accumulate_numba(surface, src, reverse, tgt, cost_limit, table)
    else:
        cost, back, settled = _accumulate_scipy(surface, src, reverse, cost_limit)
    return Accumulation(cost=cost, backlink=back, reverse=bool(reverse), sources=src,
                        neighbours=surface.neighbours, settled=settled, engine=eng)


def trace_path(acc: Accumulation, row: int, col: int) -> Optional[List[Tuple[int, int]]]:
    """The route through (row, col) in travel order, or None if the cell was not reached.

    Forward accumulation: [source, …, (row, col)].  Reverse: [(row, col), …, source].
    """
    nr, nc = acc.cost.shape
    if not (0 <= row < nr and 0 <= col < nc) or not np.isfinite(acc.cost[row, col]):
        return None
    cells = _route_numba.trace_grid(int(row) * nc + int(col), acc.reverse, acc.backlink.ravel(),
                                    OFFSETS, nc, nr * nc)
    r, c = np.divmod(np.asarray(cells, dtype=np.int64), nc)
    path = list(zip(r.tolist(), c.tolist()))
    if not acc.reverse:
        path.reverse()
    return path


def path_moves(path: Sequence[Tuple[int, int]]) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(rows, cols, direction codes) of the moves of a path given as consecutive cells."""
    p = np.asarray(path, dtype=np.int64).reshape(-1, 2)
    step = np.diff(p, axis=0)
    if step.size and np.any(np.abs(step) > 2):
        raise ValueError("path cells are not neighbours")
    codes = _CODE_OF_OFFSET[step[:, 0] + 2, step[:, 1] + 2] if step.size else np.zeros(0, np.int64)
    if np.any(codes < 0):
        raise ValueError("path contains a step that is not a move")
    return p[:-1, 0], p[:-1, 1], codes


def route_statistics(surface: RouteSurface, path: Sequence[Tuple[int, int]]) -> dict:
    """Sums and extremes of the moves of a path (travel order).

    ``cost`` (Σ move cost, with disadvantage), ``length_m`` (Σ h), ``surface_length_m``
    (Σ s), ``energy_kj`` (Σ s·F), ``time_s`` (Σ s/v), ``max_slope_deg`` (max |α|),
    ``max_lateral_deg`` (max lateral inclination at either end of any move),
    ``mean_speed_m_s`` (surface length / time), ``n_moves``, ``all_go``.
    """
    r, c, d = path_moves(path)
    if d.size == 0:
        return dict(cost=0.0, length_m=0.0, surface_length_m=0.0, energy_kj=0.0, time_s=0.0,
                    max_slope_deg=0.0, max_lateral_deg=0.0, mean_speed_m_s=0.0, n_moves=0, all_go=True)
    m = evaluate_moves(surface, r, c, d)
    t = float(m["time_s"].sum())
    s = float(m["surface_length_m"].sum())
    return dict(
        cost=float(m["cost"].sum()),
        length_m=float(m["length_m"].sum()),
        surface_length_m=s,
        energy_kj=float(m["energy_kj"].sum()),
        time_s=t,
        max_slope_deg=float(np.abs(m["along_slope_deg"]).max()),
        max_lateral_deg=float(np.maximum(m["lateral_a_deg"], m["lateral_b_deg"]).max()),
        mean_speed_m_s=s / t if t > 0 else 0.0,
        n_moves=int(d.size),
        all_go=bool(m["go"].all()),
    )


# ------------------------------------------------------------------------ route requests
@dataclass
class Route:
    """One start's route.  ``status`` is "ok" or "error" (then ``message`` says why)."""

    start_index: int
    end_index: int
    path: Optional[List[Tuple[int, int]]]
    stats: dict
    status: str = "ok"
    message: str = ""

    @property
    def cost(self) -> float:
        return self.stats.get("cost", np.inf)


def point_problem(surface: RouteSurface, cells: Sequence[Tuple[int, int]], what: str) -> List[Optional[str]]:
    """Per cell: None if usable as a route end, else "<what> <i> … <reason>"."""
    out = []
    for i, (r, c) in enumerate(cells):
        why = surface.cell_status(int(r), int(c))
        out.append(None if why is None else f"{what} {i} is {why}")
    return out


def _fail(i, j, msg):
    return Route(start_index=i, end_index=j, path=None, stats={"cost": np.inf}, status="error", message=msg)


def _sub_surface(s: RouteSurface, r0: int, r1: int, c0: int, c1: int) -> RouteSurface:
    """The surface cut to rows r0:r1, columns c0:c1 (copies).  The gradients are those of
    the whole surface, so every move inside the window costs exactly what it costs in the
    whole grid (a window cut from the DEM would change them at its border)."""
    def cut(a):
        return None if a is None else np.ascontiguousarray(a[r0:r1, c0:c1])

    sub = RouteSurface(
        dem=cut(s.dem), resistance_kn=cut(s.resistance_kn), disadvantage=cut(s.disadvantage),
        blocked=cut(s.blocked), dz_dx=cut(s.dz_dx), dz_dy=cut(s.dz_dy), cellsize_x=s.cellsize_x,
        cellsize_y=s.cellsize_y, weight_kn=s.weight_kn, net_power_kw=s.net_power_kw, f_min_kn=s.f_min_kn,
        max_speed_m_s=s.max_speed_m_s, neighbours=s.neighbours, cost=s.cost,
        lateral_limit_deg=s.lateral_limit_deg, params=s.params,
    )
    sub._res_nogo = cut(s._res_nogo)
    sub._dem_nodata = cut(s._dem_nodata)
    return sub


def _bound_terms(s: RouteSurface) -> Tuple[float, float]:
    """(F_b lower bound in kN, k lower bound) over the open cells, for :func:`route_cost_lower_bound`.

    Every go move a→b has ½(F_b(a) + F_b(b)) ≥ min F_b and k ≥ max(k_min, min k).  The
    slope part: μ_G(α) ≥ sin α + g with g = min over α of (μ_G(α) − sin α) (0 with the
    paper's table 3.1: the expulsive and steep-downhill pieces lie above sin α), so
    s·F ≥ Δz·W + s·(F̄_b + g·W).
    """
    if getattr(s, "_bounds", None) is None:
        open_ = ~s.blocked
        fb_min = float(np.min(s.resistance_kn, where=open_, initial=np.inf))
        k_min = float(np.min(s.disadvantage, where=open_, initial=np.inf))
        alpha = np.linspace(-90.0, 0.0, 90001)
        g = float(np.min(slope_resistance_coeff(alpha, s.params) - np.sin(np.radians(alpha))))
        g = min(0.0, g) - 1e-12
        s._bounds = (max(0.0, fb_min + g * s.weight_kn) if np.isfinite(fb_min) else 0.0,
                     max(s.params.disadvantage_min, k_min if np.isfinite(k_min) else 0.0))
    return s._bounds


def route_cost_lower_bound(surface: RouteSurface, distance_m, rise_m) -> np.ndarray:
    """A lower bound of the cost of any route whose moves have a horizontal length of at
    least ``distance_m`` in total and whose end lies ``rise_m`` above its start.

    Per go move: s·F ≥ s·F_min (the floor) and s·F ≥ Δz·W + s·(F̄_b + g·W) (see
    :func:`_bound_terms`); summed, with Σs ≥ Σh ≥ distance: E ≥ max(F_min·D, W·Δz_total +
    F_b,lo·D).  Energy cost ≥ k_lo·E; time cost = Σ max(s/v_max, s·F/P_net)·k ≥
    k_lo·max(D/v_max, E/P_net).
    """
    fb_lo, k_lo = _bound_terms(surface)
    d = np.asarray(distance_m, dtype=float)
    e = np.maximum(surface.f_min_kn * d, surface.weight_kn * np.asarray(rise_m, dtype=float) + fb_lo * d)
    if surface.cost == "energy":
        return k_lo * e
    return k_lo * np.maximum(d / surface.max_speed_m_s, e / surface.net_power_kw)


def _window_exit_bound(s: RouteSurface, start, end, box) -> float:
    """Lower bound of the cost of every start→end route that visits a cell outside ``box``
    = (r0, r1, c0, c1) (half open).  Such a route passes a cell o beyond one side of the
    box, and its straight line start→o crosses the line of cell centres just outside that
    side, at a point p with |s−p| + |p−e| ≤ |s−o| + |o−e| ≤ the route's horizontal
    length.  The minimum of |s−p| + |p−e| over that line is |s − e′| with e′ the end
    mirrored in the line.  Sides on the grid edge have no outside."""
    nr, nc = s.shape
    r0, r1, c0, c1 = box
    (sr, sc), (er, ec) = start, end
    mirrored = []
    if r0 > 0:
        mirrored.append((2 * (r0 - 1) - er, ec))
    if r1 < nr:
        mirrored.append((2 * r1 - er, ec))
    if c0 > 0:
        mirrored.append((er, 2 * (c0 - 1) - ec))
    if c1 < nc:
        mirrored.append((er, 2 * c1 - ec))
    if not mirrored:
        return np.inf
    d = min(np.hypot((sr - mr) * s.cellsize_y, (sc - mc) * s.cellsize_x) for mr, mc in mirrored)
    rise = float(s.dem[er, ec] - s.dem[sr, sc])
    return float(route_cost_lower_bound(s, d, rise))


def _reaches_window_border(cost, box, shape) -> bool:
    """True when a cell within two cells (a knight move) of an open side of the window
    ``box`` has a finite cost: only then can a route of the window continue outside."""
    nr, nc = shape
    r0, r1, c0, c1 = box
    ring = []
    if r0 > 0:
        ring.append(cost[:2])
    if r1 < nr:
        ring.append(cost[-2:])
    if c0 > 0:
        ring.append(cost[:, :2])
    if c1 < nc:
        ring.append(cost[:, -2:])
    return any(bool(np.isfinite(x).any()) for x in ring)


def route_point_to_point(surface: RouteSurface, start, end, *, engine: str = "auto",
                         cost_limit: float = np.inf, window_margin_m: Optional[float] = 500.0) -> Route:
    """Cheapest route start→end: forward search that stops when ``end`` is settled.

    The search runs in windows (cut with :func:`_sub_surface`, so no whole-grid array is
    built): first the bounding box of start and end grown by max(``window_margin_m``,
    ½ start–end distance) on every side.  A window's route is the optimum of the whole
    grid when its cost C is ≤ the lower bound B of every route that leaves the window
    (:func:`_window_exit_bound`).  Otherwise C is still an upper bound of the optimum, so
    the next window is the smallest (margin grown in steps of 25 %) whose B ≥ C: its
    route is then accepted.  Without any route in the window: if no cell within two cells
    of an open side was reached, the start's reachable region is enclosed in the window and
    there is no route at all; else the margin doubles (when ``cost_limit`` is finite: until
    B > cost_limit).  A window of more than half the grid becomes the whole grid;
    ``window_margin_m=None`` searches the whole grid at once.  Same result as without
    windows (cost exact; the path may differ only between equal-cost routes).
    """
    bad = point_problem(surface, [start], "start")[0] or point_problem(surface, [end], "end")[0]
    if bad:
        return _fail(0, 0, bad)
    nr, nc = surface.shape
    (sr, sc), (er, ec) = (int(start[0]), int(start[1])), (int(end[0]), int(end[1]))
    dist = float(np.hypot((er - sr) * surface.cellsize_y, (ec - sc) * surface.cellsize_x))

    def window(margin):
        mr = int(min(nr, np.ceil(margin / surface.cellsize_y)))
        mc = int(min(nc, np.ceil(margin / surface.cellsize_x)))
        return (max(0, min(sr, er) - mr), min(nr, max(sr, er) + mr + 1),
                max(0, min(sc, ec) - mc), min(nc, max(sc, ec) + mc + 1))

    margin = np.inf if window_margin_m is None else max(float(window_margin_m), 0.5 * dist, 1.0)
    while True:
        box = window(margin)
        if (box[1] - box[0]) * (box[3] - box[2]) * 2 > nr * nc:
            box = (0, nr, 0, nc)  # more than half the grid: search it all at once
        whole = box == (0, nr, 0, nc)
        r0, c0 = box[0], box[2]
        sub = surface if whole else _sub_surface(surface, *box)
        acc = accumulate(sub, [(sr - r0, sc - c0)], targets=[(er - r0, ec - c0)], cost_limit=cost_limit,
                         engine=engine, table=True)
        found = float(acc.cost[er - r0, ec - c0])
        if whole:
            break
        exit_bound = _window_exit_bound(surface, (sr, sc), (er, ec), box)
        if found <= exit_bound or exit_bound > cost_limit:
            break
        if not np.isfinite(found) and not _reaches_window_border(acc.cost, box, surface.shape):
            break  # the search exhausted the window without touching its open sides: no route at all
        need = min(found, cost_limit) if np.isfinite(min(found, cost_limit)) else None
        if need is None:
            margin *= 2.0
            continue
        while True:  # smallest window whose exit bound covers the upper bound (no search)
            margin *= 1.25
            box = window(margin)
            if box == (0, nr, 0, nc) or _window_exit_bound(surface, (sr, sc), (er, ec), box) >= need:
                break
    path = trace_path(acc, er - r0, ec - c0)
    if path is None:
        return _fail(0, 0, "no route possible from start 0 to end 0")
    path = [(r + r0, c + c0) for r, c in path]
    stats = route_statistics(surface, path)
    stats["cost"] = found
    return Route(0, 0, path, stats)


def routes_to_nearest_end(surface: RouteSurface, starts, ends, *, engine: str = "auto", full: bool = False):
    """Each start's cheapest route to any end: ONE reverse multi-source search from the ends.

    Exact on the directed grid: the reverse search prices the move a→b when it expands
    a from b, so cost[a] is the cheapest a→…→end.  Returns (routes, accumulation); the
    accumulation's cost is "cost from this cell to the nearest end".  With ``full`` the
    search covers the whole grid (for an accumulated-cost raster); otherwise it stops once
    every start is settled.  Both use the move-cost table and the bucket kernel where the
    table fits in memory (on big grids the on-the-fly heap is much slower).
    """
    starts = [tuple(map(int, p)) for p in starts]
    ends = [tuple(map(int, p)) for p in ends]
    end_bad = point_problem(surface, ends, "end")
    good_ends = [e for e, b in zip(ends, end_bad) if b is None]
    start_bad = point_problem(surface, starts, "start")
    routes: List[Route] = []
    if not good_ends:
        msg = "no usable end point: " + "; ".join(b for b in end_bad if b) if ends else "no end points"
        return [_fail(i, -1, msg) for i in range(len(starts))], None
    targets = [s for s, b in zip(starts, start_bad) if b is None]
    acc = accumulate(surface, good_ends, reverse=True, targets=None if full else (targets or None),
                     engine=engine, table=True)
    end_of = {e: j for j, e in reversed(list(enumerate(ends)))}
    for i, st in enumerate(starts):
        if start_bad[i]:
            routes.append(_fail(i, -1, start_bad[i]))
            continue
        path = trace_path(acc, *st)
        if path is None:
            routes.append(_fail(i, -1, f"no route possible from start {i} to any end"))
            continue
        stats = route_statistics(surface, path)
        stats["cost"] = float(acc.cost[st])
        routes.append(Route(i, end_of[path[-1]], path, stats))
    return routes, acc


def routes_to_every_end(surface: RouteSurface, starts, ends, *, engine: str = "auto"):
    """Every start's cheapest route to every end: one reverse search per end (stops when all
    starts are settled).  Returns a list of routes (start-major order)."""
    starts = [tuple(map(int, p)) for p in starts]
    ends = [tuple(map(int, p)) for p in ends]
    start_bad = point_problem(surface, starts, "start")
    end_bad = point_problem(surface, ends, "end")
    targets = [s for s, b in zip(starts, start_bad) if b is None]
    table = {}
    for j, e in enumerate(ends):
        if end_bad[j] or not targets:
            continue
        acc = accumulate(surface, [e], reverse=True, targets=targets, engine=engine, table=True)
        for i, st in enumerate(starts):
            if start_bad[i]:
                continue
            path = trace_path(acc, *st)
            if path is not None:
                stats = route_statistics(surface, path)
                stats["cost"] = float(acc.cost[st])
                table[i, j] = Route(i, j, path, stats)
    routes = []
    for i in range(len(starts)):
        for j in range(len(ends)):
            if start_bad[i]:
                routes.append(_fail(i, j, start_bad[i]))
            elif end_bad[j]:
                routes.append(_fail(i, j, end_bad[j]))
            elif (i, j) in table:
                routes.append(table[i, j])
            else:
                routes.append(_fail(i, j, f"no route possible from start {i} to end {j}"))
    return routes


def backlink_degrees(acc: Accumulation, cellsize: Tuple[float, float] = (1.0, 1.0)) -> np.ndarray:
    """GRASS-like backlink (r.cost/r.walk ``outdir``): degrees CCW from east, (0, 360], of
    the direction from each cell to its search parent (forward: the cell it came from;
    reverse: the next cell toward the end); NaN at sources and unreached cells."""
    offs = OFFSETS.astype(float)
    sign = 1.0 if acc.reverse else -1.0
    ang = np.degrees(np.arctan2(-sign * offs[:, 0] * cellsize[1], sign * offs[:, 1] * cellsize[0]))
    ang = np.where(ang <= 0, ang + 360.0, ang)
    b = acc.backlink.astype(np.int64)
    return np.where(b >= 0, ang[np.maximum(b, 0)], np.nan)
