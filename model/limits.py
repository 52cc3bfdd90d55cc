"""How close each cell comes to the cost surface's own go/no-go limits (issue 13 item 3).

The route's segments report the limit a stretch came closest to (model/route/segments.py);
the move model knows the lateral inclination and power limits, the cost surface the others.
:func:`limit_bands` gives them per cell, written after the force components as extra bands
of the cost surface's ``OUTPUT_COMPONENTS`` (:data:`LIMIT_BANDS`, docs/model.md "Why the
route goes there"):

* ``bearing_margin`` = 1 − max over the axles of W_i / W_imax: the wheel load against the safe
  wheel load of eq 3.10–3.16 (unfrozen) or 3.22–3.23 (frozen); 1 on water (ice is judged by
  table 3.7, not by the soil) — already the margin (0 = at the limit, < 0 = over it);
* ``snow_depth_ratio`` = h / (f·d): snow depth against its limit of §3.2.1, f = 30 % of the
  smallest wheel diameter d without chains, 50 % with chains (:func:`model.snow.snow_passable`);
* ``obstacle_height_ratio`` = obstacle height / ground clearance (:func:`model.obstacle.obstacle_passable`).

A ratio ≤ 1 goes; the margin of a ratio is 1 − ratio.  NaN where the input has no value.
"""

from __future__ import annotations

from typing import Dict

import numpy as np

from .machine import Machine, axle_geometry
from .parameters import DEFAULTS, ModelParameters
from .snow import snow_depth_ratio

__all__ = ["LIMIT_BANDS", "limit_bands"]

LIMIT_BANDS = ("bearing_margin", "snow_depth_ratio", "obstacle_height_ratio")
"""The per-cell limit bands, in the order they follow the force components in OUTPUT_COMPONENTS."""


def limit_bands(machine: Machine, snow_depth_m, chains, obstacle_height_m, safe_loads_kn: Dict[str, np.ndarray],
                shape, params: ModelParameters = DEFAULTS) -> Dict[str, np.ndarray]:
    """The :data:`LIMIT_BANDS` of a block of ``shape`` (float arrays).

    ``safe_loads_kn``: the safe wheel load per axle ("front", "rear"), the cost surface's
    ``safe_load_<axle>_kn`` (NaN = no value, inf = not limited by the soil)."""
    parts = []
    for which, safe in safe_loads_kn.items():
        w = axle_geometry(machine, which, params)["wheel_load_kn"]
        s = np.broadcast_to(np.asarray(safe, float), shape)
        with np.errstate(divide="ignore", invalid="ignore"):
            parts.append(np.where(s == np.inf, 1.0, 1.0 - w / s))  # NaN stays NaN
    margin = np.minimum.reduce(parts) if parts else np.full(shape, np.nan)
    diameter = min(machine.tyre_diameter_front_m, machine.tyre_diameter_rear_m)
    h = np.broadcast_to(np.fmax(np.asarray(snow_depth_m, float), 0.0), shape)
    fraction = np.where(np.asarray(chains, bool), params.snow_limit_fraction, params.snow_chains_fraction)
    snow = np.broadcast_to(snow_depth_ratio(h, diameter) / fraction, shape).astype(float)
    obstacle = np.broadcast_to(np.asarray(obstacle_height_m, float) / machine.ground_clearance_m, shape).astype(float)
    return {"bearing_margin": np.array(margin, float), "snow_depth_ratio": snow, "obstacle_height_ratio": obstacle}
