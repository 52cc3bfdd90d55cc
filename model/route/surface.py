"""Route surface (§7): the grid the move model reads, its move directions and gradients.

:func:`prepare_surface` checks and bundles the rasters and the machine's figures into a
:class:`RouteSurface`; :func:`terrain_gradient` gives the gradient the lateral inclination
needs (seed-notes 9); the direction tables (:data:`OFFSETS`, :func:`direction_offsets`,
crossed cells, move geometry) are defined here once for every engine.
"""

from __future__ import annotations

import contextlib
import functools
import importlib
from dataclasses import dataclass, field
from typing import Optional, Tuple

import numpy as np

from ..parameters import DEFAULTS, ModelParameters

__all__ = ["OFFSETS", "DIRECTION_NAMES", "COST_KINDS", "RouteSurface", "WindowedSurface", "direction_offsets",
           "terrain_gradient", "prepare_surface"]

OFFSETS = np.array(
    [(0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1), (1, 0), (1, 1),
     (-1, 2), (-2, 1), (-2, -1), (-1, -2), (1, -2), (2, -1), (2, 1), (1, 2)],
    dtype=np.int64,
)
"""(row, col) offset of each direction code; 0-7 the 8-neighbourhood, 8-15 knight moves."""

DIRECTION_NAMES = ("E", "NE", "N", "NW", "W", "SW", "S", "SE",
                   "ENE", "NNE", "NNW", "WNW", "WSW", "SSW", "SSE", "ESE")
COST_KINDS = ("energy", "time")
LOAD_STATES = ("loaded", "empty")

# (dr+2, dc+2) -> direction code, −1 where no move.
CODE_OF_OFFSET = np.full((5, 5), -1, dtype=np.int64)
for _d, (_r, _c) in enumerate(OFFSETS):
    CODE_OF_OFFSET[_r + 2, _c + 2] = _d


def _madvise_setter():
    """numpy's private switch of the transparent-hugepage advice, or None.

    It lives in ``numpy._core.multiarray`` from numpy 2 on and in ``numpy.core.multiarray``
    before (``numpy.core`` warns on access in numpy 2, so it is only imported as fallback)."""
    for name in ("numpy._core.multiarray", "numpy.core.multiarray"):
        try:
            module = importlib.import_module(name)
        except ImportError:
            continue
        return getattr(module, "_set_madvise_hugepage", None)
    return None


_SET_MADVISE_HUGEPAGE = _madvise_setter()


@contextlib.contextmanager
def plain_pages():
    """Allocate without numpy's transparent-hugepage advice (madvise) meanwhile.

    The solver's large arrays are touched once and then accessed at random; measured on
    the benchmark machine (docs/benchmarks/route.md), huge-page faults with the kernel's
    defrag=madvise (direct compaction) made first touch up to ~10× slower and the whole
    job ~40 % slower.  The advice is restored afterwards (it only affects performance)."""
    setter = _SET_MADVISE_HUGEPAGE
    if setter is None:
        yield
        return
    previous = setter(False)
    try:
        yield
    finally:
        setter(previous)


def plain_pages_call(func):
    """Decorator: run ``func`` inside :func:`plain_pages`."""
    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        with plain_pages():
            return func(*args, **kwargs)
    return wrapper


def direction_offsets(neighbours: int = 8) -> np.ndarray:
    """(row, col) offsets of the 8 or 16 move directions, indexed by direction code."""
    if neighbours not in (8, 16):
        raise ValueError(f"neighbours must be 8 or 16, got {neighbours!r}")
    return OFFSETS[:neighbours]


def crossed_cells(neighbours: int) -> np.ndarray:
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


def move_geometry(neighbours: int, cellsize_x: float, cellsize_y: float) -> np.ndarray:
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
    dz_dx = _gradient_along(z, 1, cellsize_x)
    dz_dy = -_gradient_along(z, 0, cellsize_y)
    return dz_dx, dz_dy


def _gradient_along(z, axis, step):
    """∂z/∂axis by central differences, one-sided beside nodata (see :func:`terrain_gradient`)."""
    if min(z.shape) < 2:
        return np.zeros_like(z)
    with np.errstate(invalid="ignore"):
        g = np.gradient(z, step, axis=axis)
    bad = ~np.isfinite(g)
    if not bad.any():
        return g
    # Only cells beside nodata (few): one-sided difference to the valid neighbour.
    idx = np.nonzero(bad & np.isfinite(z))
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


CELL_PROBLEMS = {
    "outside_grid": "outside the DEM",
    "dem_nodata": "on DEM nodata",
    "no_go": "in a no-go cell of the resistance raster",
    "forbidden": "in a forbidden cell (coefficient of disadvantage infinite)",
}
"""Why a cell cannot be a route end: code → English reason (the glue translates by code)."""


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
    load_state: str = "loaded"
    """"loaded" or "empty": the parameter set of the driving-speed model (model/route/moves.py)."""
    bound_minima: Optional[Tuple[float, float]] = None
    """(smallest F_b in kN, smallest coefficient of disadvantage) of the whole input rasters for the
    cost lower bound of point-to-point windows (requests._bound_terms); None: taken over the open
    cells of this surface.  Set by callers that read only windows (:class:`WindowedSurface`), and
    by callers that want the same windows whether they read the rasters whole or by windows."""

    @property
    def shape(self) -> Tuple[int, int]:
        return self.dem.shape

    def cell_problem(self, row: int, col: int) -> Optional[str]:
        """None when (row, col) is a usable route end point, else a code of :data:`CELL_PROBLEMS`."""
        nr, nc = self.shape
        if not (0 <= row < nr and 0 <= col < nc):
            return "outside_grid"
        if self._dem_nodata[row, col]:
            return "dem_nodata"
        if self.blocked[row, col]:
            return "no_go" if self._res_nogo[row, col] else "forbidden"
        return None

    def cell_status(self, row: int, col: int) -> Optional[str]:
        """None when (row, col) is a usable route end point, else the reason in words."""
        code = self.cell_problem(row, col)
        return None if code is None else CELL_PROBLEMS[code]

    _res_nogo: np.ndarray = field(default=None, repr=False)
    _dem_nodata: np.ndarray = field(default=None, repr=False)
    _bounds: Optional[Tuple[float, float]] = field(default=None, repr=False)


def _disadvantage_input(disadvantage, shape):
    """The coefficient of disadvantage as a float copy (NaN → 1), or None."""
    if disadvantage is None:
        return None
    k = np.array(disadvantage, dtype=float, copy=True)
    if k.shape != shape:
        raise ValueError(f"disadvantage shape {k.shape} differs from DEM shape {shape}")
    k[np.isnan(k)] = 1.0
    if np.any(k < 0):
        raise ValueError("coefficient of disadvantage must be >= 0")
    return k


@plain_pages_call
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
    load_state: str = "loaded",
) -> RouteSurface:
    """Check and bundle the inputs of the move model.

    ``dem`` (m, NaN = nodata), ``resistance_kn`` F_b (kN; inf or NaN = no-go),
    ``cellsize`` = (Δx, Δy) in m (positive), ``weight_kn`` W of eq 2.3, ``net_power_kw``
    P_net of §2.1.5, ``f_min_kn`` defaults to params.paved_road_rolling·W (§7.1),
    ``max_speed_m_s`` to params.max_speed_m_s, ``lateral_limit_deg`` to
    params.lateral_limit_deg, ``disadvantage`` (optional raster; NaN → 1, inf = forbidden),
    ``load_state`` "loaded" or "empty" (the driving-speed parameters of the time cost).
    """
    if cost not in COST_KINDS:
        raise ValueError(f"cost must be one of {COST_KINDS}, got {cost!r}")
    if load_state not in LOAD_STATES:
        raise ValueError(f"load_state must be one of {LOAD_STATES}, got {load_state!r}")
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
    k = _disadvantage_input(disadvantage, z.shape)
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
        load_state=load_state,
    )
    surf._res_nogo = res_nogo
    surf._dem_nodata = dem_nodata
    return surf


def sub_surface(s: RouteSurface, r0: int, r1: int, c0: int, c1: int) -> RouteSurface:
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
        lateral_limit_deg=s.lateral_limit_deg, params=s.params, load_state=s.load_state,
        bound_minima=s.bound_minima,
    )
    sub._res_nogo = cut(s._res_nogo)
    sub._dem_nodata = cut(s._dem_nodata)
    return sub


class WindowedSurface:
    """A route surface whose rasters are read window by window (the point-to-point search of
    one start–end pair on a large grid: model.route.route_point_to_point).

    ``read(r0, r1, c0, c1)`` returns (dem, resistance_kn, disadvantage or None) of rows r0:r1,
    columns c0:c1 of the grid, with the conventions of :func:`prepare_surface`; ``shape`` is the
    whole grid's; ``bound_minima`` = (smallest F_b, smallest coefficient of disadvantage, 1 when
    there is none) of the whole rasters (the cost lower bound of the windows needs them);
    ``prepare`` the other keyword arguments of :func:`prepare_surface`.  :meth:`window` reads the
    window with one cell more on every side inside the grid, so its gradients (central
    differences) and hence every move inside it are exactly those of the whole grid's surface.
    The scalar attributes are those of a :class:`RouteSurface` (what the cost bound reads).
    """

    def __init__(self, shape, cellsize, read, bound_minima, **prepare):
        self.shape = (int(shape[0]), int(shape[1]))
        self.cellsize = (float(cellsize[0]), float(cellsize[1]))
        self.read = read
        self.prepare = prepare
        probe = prepare_surface(np.zeros((1, 1)), np.zeros((1, 1)), self.cellsize, **prepare)
        for name in ("cellsize_x", "cellsize_y", "weight_kn", "net_power_kw", "f_min_kn", "max_speed_m_s",
                     "neighbours", "cost", "lateral_limit_deg", "params", "load_state"):
            setattr(self, name, getattr(probe, name))
        self.bound_minima = (float(bound_minima[0]), float(bound_minima[1]))
        self._bounds = None
        self._last = None  # (box, surface) of the last window read

    def window(self, r0: int, r1: int, c0: int, c1: int) -> RouteSurface:
        """The surface of rows r0:r1, columns c0:c1 (read now, or the last one read when it is the same)."""
        box = (int(r0), int(r1), int(c0), int(c1))
        if self._last is not None and self._last[0] == box:
            return self._last[1]
        nr, nc = self.shape
        h0, h1, g0, g1 = max(0, box[0] - 1), min(nr, box[1] + 1), max(0, box[2] - 1), min(nc, box[3] + 1)
        dem, fb, dis = self.read(h0, h1, g0, g1)
        halo = prepare_surface(dem, fb, self.cellsize, disadvantage=dis, **self.prepare)
        sub = sub_surface(halo, box[0] - h0, box[1] - h0, box[2] - g0, box[3] - g0)
        sub.bound_minima = self.bound_minima
        self._last = (box, sub)
        return sub

    def cell_problem(self, row: int, col: int) -> Optional[str]:
        """As :meth:`RouteSurface.cell_problem` (reads the cell's window when the last one lacks it)."""
        nr, nc = self.shape
        if not (0 <= row < nr and 0 <= col < nc):
            return "outside_grid"
        if self._last is not None:
            r0, r1, c0, c1 = self._last[0]
            if r0 <= row < r1 and c0 <= col < c1:
                return self._last[1].cell_problem(row - r0, col - c0)
        return self.window(row, row + 1, col, col + 1).cell_problem(0, 0)

    def cell_status(self, row: int, col: int) -> Optional[str]:
        code = self.cell_problem(row, col)
        return None if code is None else CELL_PROBLEMS[code]
