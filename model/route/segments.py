"""Why the route goes there (issue 13, item 3): a route cut into stretches of similar terrain.

The forces of every move come from the one move model (:func:`.moves.evaluate_moves`):
F_G = μ_G(α)·W (table 3.1), F̄_b = ½(F_b(a) + F_b(b)) and F = max(F_G + F̄_b, F_min)
(§7.1).  With the cost surface's force components (``OUTPUT_COMPONENTS``: rolling,
obstacle and snow shares of F_b, kN) F̄_b is split in proportion to the components'
means at a and b, so the shares of a move add up to the F̄_b the route used, exactly.

Grouping rule (:func:`route_segments`): each move gets a class = (dominant force, slope
band).  The dominant force is the largest of |F_G|, F_rolling, F_obstacle, F_snow
(without components: |F_G| against F̄_b, called ``terrain``); the slope bands of the
along-move slope α are cut at :data:`SLOPE_BANDS_DEG` (table 3.1's −15°, −5° and the
mirrored +5°, +15°).  Consecutive moves of one class form a run; a run shorter than
``min_length_m`` (horizontal) joins the stretch before it (the first run takes in the
runs after it until it is long enough), so every stretch but a route shorter than the
minimum is at least ``min_length_m`` long.  A stretch's figures are its own sums:

* ``energy_kj`` = Σ s·F, ``time_s`` = Σ s/v (the move model's, so the stretches' sums are
  the route's ``energy_kj`` and ``time_s``); ``speed_m_s`` = Σ s / Σ t;
* forces are means weighted by the surface length s: f_x = Σ s·F_x / Σ s, so
  ``f_total_kn`` = energy / Σ s and f_slope + f_rolling + f_obstacle + f_snow =
  f_total wherever the F_min floor does not bind; ``floor_share`` is the share of the
  stretch's surface length where it binds (there f_total exceeds the sum);
* ``slope_deg`` = atan(Σ Δz / Σ h) (signed), ``lateral_deg`` = the largest lateral
  inclination at either end of any move;
* ``nearest_limit`` / ``limit_margin``: the limit the stretch comes closest to, as the
  relative margin 1 − value/limit (0 = at the limit; docs/model.md "Why the route goes
  there"), the smallest over its moves (both cells of each move for the cell limits).  The
  move model's limits: ``lateral`` (inclination across the move against the lateral limit,
  §3.1.1) and ``power`` (F against P_net / v_min, eq 2.11); the cost surface's, from the
  extra bands of its OUTPUT_COMPONENTS (model/limits.py): ``bearing`` (the bearing_margin
  band, 1 − W/W_max of the most loaded axle, eq 3.10–3.16, 3.22–3.23), ``snow`` (1 −
  snow_depth_ratio, the depth against its limit of §3.2.1) and ``obstacle`` (1 −
  obstacle_height_ratio, height against ground clearance).  The route model has no uphill
  or downhill slope limit besides power.  Each margin is also its own field
  (``<limit>_margin``), NaN where its band is missing (a three-band COMPONENTS raster or
  none) or has no value on the stretch.
"""

from __future__ import annotations

from typing import Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np

from .moves import evaluate_moves, path_moves
from .surface import RouteSurface

__all__ = ["SLOPE_BANDS_DEG", "MIN_STRETCH_M", "FORCES", "LIMITS", "route_segments", "move_forces"]

SLOPE_BANDS_DEG = (-15.0, -5.0, 5.0, 15.0)
"""Edges of the slope bands of the grouping (α in degrees, uphill positive)."""

MIN_STRETCH_M = 50.0
"""Default shortest stretch (horizontal length, m)."""

FORCES = ("slope", "rolling", "obstacle", "snow")
"""The force names of a stretch (``f_<name>_kn``); ``terrain`` is F̄_b without components."""

COMPONENT_NAMES = ("rolling_kn", "obstacle_kn", "snow_kn")

LIMITS = ("lateral", "power", "bearing", "snow", "obstacle")
"""The limits of ``nearest_limit``, in the order of the ``<limit>_margin`` fields."""

LIMIT_BANDS = {"bearing": ("bearing_margin", False), "snow": ("snow_depth_ratio", True),
               "obstacle": ("obstacle_height_ratio", True)}
"""Cost-surface limit → (its OUTPUT_COMPONENTS band, True when the band is a ratio value/limit:
margin = 1 − ratio; False: the band is the margin)."""


def move_forces(surface: RouteSurface, path: Sequence[Tuple[int, int]],
                components: Optional[Mapping[str, np.ndarray]] = None) -> Dict[str, np.ndarray]:
    """Per move of ``path``: the move model's arrays (:func:`evaluate_moves`) plus
    ``f_slope_kn`` (F_G), ``f_rolling_kn``, ``f_obstacle_kn``, ``f_snow_kn`` (F̄_b split by the
    components; NaN without them), ``floored`` (F_G + F̄_b < F_min), ``dz_m``."""
    r, c, d = path_moves(path)
    m = evaluate_moves(surface, r, c, d)
    p = np.asarray(path, dtype=np.int64).reshape(-1, 2)
    m["dz_m"] = surface.dem[p[1:, 0], p[1:, 1]] - surface.dem[p[:-1, 0], p[:-1, 1]]
    m["f_slope_kn"] = m["slope_force_kn"]
    fb = m["resistance_mean_kn"]
    if components is None:
        for name in COMPONENT_NAMES:
            m["f_" + name] = np.full(fb.shape, np.nan)
    else:
        means = {}
        for name in COMPONENT_NAMES:
            a = np.asarray(components[name], dtype=float)
            if a.shape != surface.shape:
                raise ValueError(f"components {name} shape {a.shape} differs from the surface {surface.shape}")
            a = np.where(np.isfinite(a), np.maximum(a, 0.0), 0.0)
            means[name] = 0.5 * (a[p[:-1, 0], p[:-1, 1]] + a[p[1:, 0], p[1:, 1]])
        total = sum(means.values())
        for name in COMPONENT_NAMES:  # shares of the F̄_b the route used (all rolling where none)
            share = np.where(total > 0, means[name] / np.where(total > 0, total, 1.0),
                             1.0 if name == "rolling_kn" else 0.0)
            m["f_" + name] = fb * share
    m["floored"] = m["f_slope_kn"] + fb < surface.f_min_kn
    return m


def _move_class(m, with_components: bool) -> np.ndarray:
    """Class code per move: dominant force index · 8 + slope band index."""
    if with_components:
        forces = np.stack([np.abs(m["f_slope_kn"]), m["f_rolling_kn"], m["f_obstacle_kn"], m["f_snow_kn"]])
    else:
        forces = np.stack([np.abs(m["f_slope_kn"]), m["resistance_mean_kn"]])
    band = np.searchsorted(np.asarray(SLOPE_BANDS_DEG), m["along_slope_deg"])
    return np.argmax(forces, axis=0) * 8 + band


def _runs(classes: np.ndarray, length: np.ndarray, min_length_m: float) -> List[Tuple[int, int]]:
    """[(first move, last move + 1)] of the stretches: runs of one class, short runs joined."""
    if classes.size == 0:
        return []
    cut = np.flatnonzero(np.diff(classes)) + 1
    bounds = np.concatenate([[0], cut, [classes.size]])
    out: List[List[int]] = []
    for i0, i1 in zip(bounds[:-1], bounds[1:]):
        run_len = float(length[i0:i1].sum())
        if out and (run_len < min_length_m or float(length[out[-1][0]:out[-1][1]].sum()) < min_length_m):
            out[-1][1] = int(i1)
        else:
            out.append([int(i0), int(i1)])
    return [(a, b) for a, b in out]


def _cell_margins(path, components) -> Dict[str, np.ndarray]:
    """Per cell of ``path``: the margin of each cost-surface limit whose band ``components`` has."""
    out = {}
    if components is None:
        return out
    p = np.asarray(path, dtype=np.int64).reshape(-1, 2)
    for limit, (band, ratio) in LIMIT_BANDS.items():
        if band in components:
            v = np.asarray(components[band], dtype=float)[p[:, 0], p[:, 1]]
            out[limit] = 1.0 - v if ratio else v
    return out


def _limits(m, sl, surface: RouteSurface, cells: Mapping[str, np.ndarray]) -> Dict[str, float]:
    """Margin 1 − value/limit of every limit over the moves ``sl`` (the smallest; NaN: unknown)."""
    lat = float(np.maximum(m["lateral_a_deg"][sl], m["lateral_b_deg"][sl]).max())
    margins = {name: float("nan") for name in LIMITS}
    margins["power"] = 1.0 - float(m["force_kn"][sl].max()) * surface.params.min_speed_m_s / surface.net_power_kw
    if surface.lateral_limit_deg > 0:
        margins["lateral"] = 1.0 - lat / surface.lateral_limit_deg
    for limit, per_cell in cells.items():
        v = per_cell[sl.start:sl.stop + 1]  # the cells of moves i0 … i1 − 1: path cells i0 … i1
        if np.isfinite(v).any():
            margins[limit] = float(np.nanmin(v))
    return margins


def _nearest(margins: Mapping[str, float]) -> Tuple[str, float]:
    """(the limit with the smallest known margin, that margin)."""
    known = {k: v for k, v in margins.items() if v == v}
    name = min(known, key=known.get)
    return name, known[name]


def route_segments(surface: RouteSurface, path: Sequence[Tuple[int, int]],
                   components: Optional[Mapping[str, np.ndarray]] = None,
                   min_length_m: float = MIN_STRETCH_M) -> List[dict]:
    """The stretches of ``path`` (cells in travel order) by the rule of the module docstring.

    ``components``: rasters on the surface grid named ``rolling_kn``, ``obstacle_kn``,
    ``snow_kn`` (kN; NaN = none), or None.  Returns one dict per stretch with ``first_cell`` /
    ``last_cell`` (indices into ``path``), ``from_m``, ``to_m``, ``length_m`` (horizontal),
    ``surface_length_m``, ``slope_deg``, ``lateral_deg``, ``f_slope_kn``, ``f_rolling_kn``,
    ``f_obstacle_kn``, ``f_snow_kn`` (NaN without components), ``f_terrain_kn`` (F̄_b),
    ``f_total_kn``, ``floor_share``, ``energy_kj``, ``time_s``, ``speed_m_s``, ``dominant``,
    ``nearest_limit``, ``limit_margin`` and ``<limit>_margin`` of every limit of :data:`LIMITS`.
    ``components`` may also hold the cost surface's limit bands (``bearing_margin``,
    ``snow_depth_ratio``, ``obstacle_height_ratio``) for those limits' margins.
    """
    if not min_length_m >= 0:
        raise ValueError(f"min_length_m must be >= 0, got {min_length_m!r}")
    if len(path) < 2:
        return []
    m = move_forces(surface, path, components)
    cells = _cell_margins(path, components)
    h, s = m["length_m"], m["surface_length_m"]
    start_m = np.concatenate([[0.0], np.cumsum(h)])
    out = []
    for i0, i1 in _runs(_move_class(m, components is not None), h, min_length_m):
        sl = slice(i0, i1)
        ss = float(s[sl].sum())
        energy, time = float(m["energy_kj"][sl].sum()), float(m["time_s"][sl].sum())

        def mean(name, sl=sl, ss=ss):
            return float((s[sl] * m[name][sl]).sum() / ss)

        seg = dict(first_cell=i0, last_cell=i1, from_m=float(start_m[i0]), to_m=float(start_m[i1]),
                   length_m=float(h[sl].sum()), surface_length_m=ss,
                   slope_deg=float(np.degrees(np.arctan2(m["dz_m"][sl].sum(), h[sl].sum()))),
                   lateral_deg=float(np.maximum(m["lateral_a_deg"][sl], m["lateral_b_deg"][sl]).max()),
                   f_slope_kn=mean("f_slope_kn"), f_terrain_kn=mean("resistance_mean_kn"),
                   f_total_kn=energy / ss, floor_share=float(s[sl][m["floored"][sl]].sum() / ss),
                   energy_kj=energy, time_s=time, speed_m_s=ss / time if time > 0 else 0.0)
        for name in COMPONENT_NAMES:
            seg["f_" + name] = mean("f_" + name) if components is not None else float("nan")
        if components is not None:
            dom = {"slope": abs(seg["f_slope_kn"]), "rolling": seg["f_rolling_kn"],
                   "obstacle": seg["f_obstacle_kn"], "snow": seg["f_snow_kn"]}
        else:
            dom = {"slope": abs(seg["f_slope_kn"]), "terrain": seg["f_terrain_kn"]}
        seg["dominant"] = max(dom, key=dom.get)
        margins = _limits(m, sl, surface, cells)
        seg["nearest_limit"], seg["limit_margin"] = _nearest(margins)
        for limit in LIMITS:
            seg[limit + "_margin"] = margins[limit]
        out.append(seg)
    return out
