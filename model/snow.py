"""Snow resistance, §3.2.1 of the paper (eq 3.5-3.6, seed-notes 11).

F_S is a resistance of the whole machine (kN), not of a wheel: the paper's eq 3.5/3.6
give it from the snow depth alone, so it is added once to the machine's horizontal
resistance F_b.  Depth limits use the wheel diameter d: above 30 % of d the machine
needs tyre chains (Nuttal & McGowan 1962), above 50 % even chained tyres fail
(Saarilahti 1991).  Without chains > 30 % d is no-go; with chains > 50 % d is no-go;
where 30 % d < h ≤ 50 % d chains are always reported as needed.
"""

from __future__ import annotations

import numpy as np

from .parameters import DEFAULTS, ModelParameters

__all__ = ["snow_resistance_kn", "snow_depth_ratio", "chains_needed", "snow_passable", "chains_needed_ratio",
           "snow_passable_ratio"]


def snow_resistance_kn(snow_depth_m, high_density=False, params: ModelParameters = DEFAULTS):
    """Snow resistance of the machine, eq 3.5 (low density: 35·h) or 3.6 (high density: 60·h), kN.

    ``high_density`` may be a bool or a bool array broadcasting with ``snow_depth_m``;
    negative depths count as 0.
    """
    h = np.maximum(np.asarray(snow_depth_m, float), 0.0)
    high = np.asarray(high_density, bool)
    if high.ndim == 0:
        coeff = params.snow_high_density_kn_m if high else params.snow_low_density_kn_m
        if h.ndim == 0:
            return coeff * h
        h *= coeff  # in place
        return h
    # per cell: a two-entry lookup (faster than np.where on a block)
    coeff = np.array([params.snow_low_density_kn_m, params.snow_high_density_kn_m])[high.view(np.uint8)]
    return coeff * h


def snow_depth_ratio(snow_depth_m, wheel_diameter_m):
    """Snow depth as a share of the wheel diameter, h/d."""
    h = np.maximum(np.asarray(snow_depth_m, float), 0.0)
    d = np.asarray(wheel_diameter_m, float)
    if h.ndim == 0 or np.broadcast_shapes(h.shape, d.shape) != h.shape:
        return h / d
    h /= d  # in place
    return h


def chains_needed(snow_depth_m, wheel_diameter_m, params: ModelParameters = DEFAULTS):
    """True where 30 % d < h ≤ 50 % d: the program proposes tyre chains (§3.2.1)."""
    return chains_needed_ratio(snow_depth_ratio(snow_depth_m, wheel_diameter_m), params)


def chains_needed_ratio(depth_ratio, params: ModelParameters = DEFAULTS):
    """:func:`chains_needed` of a depth ratio h/d (:func:`snow_depth_ratio`): 0.3 < h/d ≤ 0.5."""
    return (depth_ratio > params.snow_chains_fraction) & (depth_ratio <= params.snow_limit_fraction)


def snow_passable(snow_depth_m, wheel_diameter_m, chains=False, params: ModelParameters = DEFAULTS):
    """Go/no-go of the snow depth: h ≤ 30 % d without chains, h ≤ 50 % d with chains."""
    return snow_passable_ratio(snow_depth_ratio(snow_depth_m, wheel_diameter_m), chains, params)


def snow_passable_ratio(depth_ratio, chains=False, params: ModelParameters = DEFAULTS):
    """:func:`snow_passable` of a depth ratio h/d (:func:`snow_depth_ratio`): h/d ≤ 0.3, with chains ≤ 0.5."""
    limit = np.where(np.asarray(chains, bool), params.snow_limit_fraction, params.snow_chains_fraction)
    return depth_ratio <= limit
