"""Wetness from the DEM (issue 12): depressions, D8 flow, streams and the depth to water.

Pipeline (every choice in docs/model.md, section "Wetness from the DEM"):

1. :func:`slope_rise_run` — terrain slope (rise/run) by Horn's (1981) 3 × 3 formula, the
   formula of GRASS r.slope.aspect;
2. :func:`fill_depressions` — Priority-Flood + ε (Barnes, Lehman & Mulla 2014): pits and
   flats are raised just enough that every cell drains to the grid edge or to nodata;
3. :func:`d8_receivers` — steepest-descent D8 on the filled DEM (O'Callaghan & Mark 1984);
4. :func:`contributing_area_ha` — the D8 contributing area of every cell, itself included;
5. stream cells where the contributing area ≥ ``stream_area_ha``;
6. :func:`depth_to_water_m` — Murphy et al.'s cartographic depth to water
   DTW = Σ (dz/dx)·a·x_c: the least accumulated cost from any stream or water cell, a step
   between neighbours costing the mean slope of its two cells × its horizontal length (m),
   as GRASS r.cost does with the slope as friction.

:func:`wetness` runs them all.  The heavy steps are numba kernels
(:mod:`._kernels`).  ``progress`` callables take a fraction 0…1 and return False to cancel
(then :class:`HydrologyCanceled` is raised); nothing QGIS here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

from .._compiled import LazyModule
from ..errors import ModelInputError
from ..parameters import DEFAULTS, ModelParameters

K = LazyModule("._kernels", __package__)
"""The compiled kernels (:mod:`._kernels`), imported on first use (:class:`model._compiled.LazyModule`)."""

__all__ = ["HydrologyCanceled", "WetnessResult", "slope_rise_run", "fill_depressions", "d8_receivers",
           "contributing_area_ha", "depth_to_water_m", "wetness", "step_lengths_m"]

Progress = Optional[Callable[[float], bool]]

STEP_CELLS = 1 << 18
"""Cells a long kernel handles between two progress reports / cancel checks."""


class HydrologyCanceled(Exception):
    """The ``progress`` callable asked to stop."""


def _report(progress: Progress, fraction: float) -> None:
    if progress is not None and progress(min(max(fraction, 0.0), 1.0)) is False:
        raise HydrologyCanceled()


def _sub(progress: Progress, lo: float, hi: float) -> Progress:
    """A progress callable mapping 0…1 onto lo…hi of ``progress``."""
    if progress is None:
        return None
    return lambda f: progress(lo + (hi - lo) * f)


def _check_grid(dem_m, nodata, cell_x_m, cell_y_m):
    dem = np.asarray(dem_m, dtype=np.float64)
    if dem.ndim != 2:
        raise ModelInputError("the DEM must be a 2-D array", code="invalid", field="dem_m")
    mask = np.zeros(dem.shape, bool) if nodata is None else np.asarray(nodata, bool)
    if mask.shape != dem.shape:
        raise ModelInputError("the nodata mask must have the DEM's shape", code="invalid", field="nodata")
    mask = mask | ~np.isfinite(dem)
    for name, v in (("cell_x_m", cell_x_m), ("cell_y_m", cell_y_m)):
        if not (math.isfinite(v) and v > 0):
            raise ModelInputError(f"{name} must be > 0 m, got {v}", code="out_of_range", field=name, value=v,
                                  minimum=0.0)
    return dem, mask


def step_lengths_m(cell_x_m: float, cell_y_m: float) -> np.ndarray:
    """Horizontal length (m) of a step to each neighbour, in the kernels' order N, NE, E, … NW."""
    diag = math.hypot(cell_x_m, cell_y_m)
    return np.array([cell_y_m, diag, cell_x_m, diag, cell_y_m, diag, cell_x_m, diag], dtype=np.float64)


def slope_rise_run(dem_m, nodata, cell_x_m: float, cell_y_m: float) -> np.ndarray:
    """Terrain slope tan β (rise/run, m/m) by Horn's (1981) formula, float64.

    dz/dx = ((c + 2f + i) − (a + 2d + g)) / (8·Δx), dz/dy likewise over rows, slope =
    √(dz/dx² + dz/dy²): GRASS r.slope.aspect's formula (its percent output is 100 × this).
    A neighbour outside the grid or without data takes 2·centre − the opposite neighbour
    when that one has data (so the edge slope is the one-sided difference), else the
    centre's value.  Nodata cells get NaN.
    """
    dem, mask = _check_grid(dem_m, nodata, cell_x_m, cell_y_m)
    out = np.empty(dem.size, np.float64)
    K.horn_slope(np.ascontiguousarray(dem).ravel(), np.ascontiguousarray(mask).ravel(), dem.shape[0], dem.shape[1],
                 float(cell_x_m), float(cell_y_m), out)
    return out.reshape(dem.shape)


def fill_depressions(dem_m, nodata=None, progress: Progress = None) -> np.ndarray:
    """The DEM with every depression and flat raised by Priority-Flood + ε (float64, m).

    Seeds are the edge cells and the cells next to nodata (they drain out of the grid);
    cells are flooded from the lowest seed upwards; a cell not higher than the one that
    floods it is raised to the next float above it (Barnes et al. 2014, Algorithm 3), so
    flats get a minute gradient towards their outlet.  Nodata cells stay NaN.
    """
    dem, mask = _check_grid(dem_m, nodata, 1.0, 1.0)
    nr, nc = dem.shape
    z = np.where(mask, np.nan, dem).ravel()
    flat_mask = mask.ravel()
    n = z.size
    keys = np.empty(n, np.float64)
    vals = np.empty(n, np.int64)
    closed = np.zeros(n, np.uint8)
    pit = np.empty(n, np.int64)
    state = np.zeros(4, np.int64)
    state[0] = K.flood_seed(z, flat_mask, nr, nc, keys, vals, closed)
    total = max(1, int(n - flat_mask.sum()))
    while not K.flood_steps(z, nr, nc, keys, vals, closed, pit, state, STEP_CELLS):
        _report(progress, state[3] / total)
    _report(progress, 1.0)
    return z.reshape(dem.shape)


def d8_receivers(filled_m, nodata, cell_x_m: float, cell_y_m: float) -> np.ndarray:
    """Flat index of the D8 receiver of every cell (steepest drop / step length), -1 = outlet or nodata."""
    z, mask = _check_grid(filled_m, nodata, cell_x_m, cell_y_m)
    receivers = np.empty(z.size, np.int64)
    K.d8_receivers(z.ravel(), mask.ravel(), z.shape[0], z.shape[1], step_lengths_m(cell_x_m, cell_y_m), receivers)
    return receivers.reshape(z.shape)


def contributing_area_ha(receivers, nodata, cell_x_m: float, cell_y_m: float) -> np.ndarray:
    """D8 contributing area (ha) of every cell, the cell itself included; 0 on nodata (float64)."""
    rec = np.ascontiguousarray(receivers, dtype=np.int64)
    mask = np.asarray(nodata, bool)
    acc = np.empty(rec.size, np.float64)
    K.accumulate_cells(rec.ravel(), np.ascontiguousarray(mask).ravel(), acc)
    acc *= cell_x_m * cell_y_m / 1.0e4
    return acc.reshape(rec.shape)


def depth_to_water_m(slope_rise_run_, sources, nodata, cell_x_m: float, cell_y_m: float,
                     progress: Progress = None) -> np.ndarray:
    """Cartographic depth to water (m): least Σ ½(s_a + s_b)·L over 8-neighbour steps from a source.

    ``slope_rise_run_`` (m/m) is the friction, ``sources`` (bool) the stream and water
    cells (DTW 0).  Nodata cells are neither crossed nor given a value (NaN); cells no
    source reaches are +inf (the caller decides; with any source in a connected grid
    there are none).  Murphy et al. (2007, 2009): DTW = [Σ (dz_i/dx_i)·a]·x_c.
    """
    s, mask = _check_grid(slope_rise_run_, nodata, cell_x_m, cell_y_m)
    src = np.asarray(sources, bool)
    if src.shape != s.shape:
        raise ModelInputError("the source mask must have the slope's shape", code="invalid", field="sources")
    passable = (~mask & np.isfinite(s)).ravel()
    friction = np.where(passable.reshape(s.shape), s, 0.0).ravel()
    n = friction.size
    cost = np.empty(n, np.float64)
    done = np.zeros(n, np.uint8)
    keys = np.empty(n, np.float64)
    vals = np.empty(n, np.int64)
    state = np.zeros(2, np.int64)
    state[0] = K.cost_seed(np.ascontiguousarray(src).ravel(), passable, cost, keys, vals)
    total = max(1, int(passable.sum()))
    dist = step_lengths_m(cell_x_m, cell_y_m)
    nr, nc = s.shape
    while not K.cost_steps(friction, passable, nr, nc, dist, cost, done, keys, vals, state, STEP_CELLS):
        _report(progress, state[1] / total)
    _report(progress, 1.0)
    cost[~passable] = np.nan
    return cost.reshape(s.shape)


@dataclass
class WetnessResult:
    """Outputs of :func:`wetness` (arrays shaped like the DEM; NaN / 0 on nodata)."""

    dtw_m: np.ndarray
    """Depth to water (m, float32)."""
    contributing_area_ha: np.ndarray
    """D8 contributing area (ha, float32)."""
    streams: np.ndarray
    """1 = stream cell, 0 = other (uint8)."""
    slope_rise_run: np.ndarray
    """Horn slope (m/m, float32)."""
    depression_m: np.ndarray
    """Filled minus original DEM (m, float32): where depression handling raised the surface."""


def wetness(dem_m, nodata, cell_x_m: float, cell_y_m: float, stream_area_ha: Optional[float] = None,
            water=None, progress: Progress = None, params: ModelParameters = DEFAULTS) -> WetnessResult:
    """The whole pipeline of this module; ``water`` (bool, optional) are extra DTW-0 cells.

    ``stream_area_ha`` defaults to :attr:`ModelParameters.stream_area_ha` (4 ha).  Raises
    :class:`~model.errors.ModelInputError` naming the field for bad input and
    :class:`HydrologyCanceled` when ``progress`` returns False.
    """
    area = params.stream_area_ha if stream_area_ha is None else float(stream_area_ha)
    if not (math.isfinite(area) and area > 0):
        raise ModelInputError(f"stream_area_ha must be > 0 ha, got {area}", code="out_of_range",
                              field="stream_area_ha", value=area, minimum=0.0)
    dem, mask = _check_grid(dem_m, nodata, cell_x_m, cell_y_m)
    if mask.all():
        raise ModelInputError("the DEM has no cell with data", code="invalid", field="dem_m")
    _report(progress, 0.0)
    slope = slope_rise_run(dem, mask, cell_x_m, cell_y_m)
    _report(progress, 0.05)
    filled = fill_depressions(dem, mask, _sub(progress, 0.05, 0.40))
    receivers = d8_receivers(filled, mask, cell_x_m, cell_y_m)
    _report(progress, 0.45)
    acc = contributing_area_ha(receivers, mask, cell_x_m, cell_y_m)
    del receivers
    _report(progress, 0.50)
    # a tolerance of a millionth of a cell: the area is a whole number of cells
    streams = (acc >= area - 1e-6 * cell_x_m * cell_y_m / 1.0e4) & ~mask
    sources = streams if water is None else streams | (np.asarray(water, bool) & ~mask)
    dtw = depth_to_water_m(slope, sources, mask, cell_x_m, cell_y_m, _sub(progress, 0.50, 1.0))
    depression = (filled - dem).astype(np.float32)
    depression[mask] = np.nan
    acc = acc.astype(np.float32)
    acc[mask] = np.nan
    return WetnessResult(dtw.astype(np.float32), acc, streams.astype(np.uint8), slope.astype(np.float32),
                         depression)
