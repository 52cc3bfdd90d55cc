"""Bearing capacity of ice and rolling on ice, §3.2.6 of the paper (table 3.7, seed-notes 15).

* Effective ice depth = blue ice + ½·snow ice (cm).
* Allowed vehicle mass from table 3.7 (Puutavaran veteen- ja jäälleajo 1991),
  **interpolated linearly between rows**.  Below the first row (20 cm) the allowed mass
  is 0 (no-go: the table gives no safe mass for thinner ice).  Above the last row
  (105 cm, 60 t) the allowed mass stays 60 t (no extrapolation).
* Thaw: the allowed mass falls 5 t per day with mean temperature above 0 °C.  Ice thicker
  than 105 cm allows one such day (at 0…+4 °C) without reduction per full 10 cm above
  105 cm (floor((h − 105)/10) days); only the days beyond that allowance reduce the mass.
  The allowed mass never goes below 0.
* Above +4 °C haulage on ice stops: allowed mass 0.
* The machine passes where its total mass (t) ≤ the allowed mass and the allowed mass > 0.
* Rolling resistance on ice: 0.015 for every wheel.
"""

from __future__ import annotations

import numpy as np

from .parameters import DEFAULTS, ModelParameters

__all__ = [
    "effective_ice_cm",
    "ice_table_mass_t",
    "thaw_allowance_days",
    "ice_allowed_mass_t",
    "ice_passable",
    "ice_rolling_coeff",
]


def effective_ice_cm(blue_ice_cm, snow_ice_cm, params: ModelParameters = DEFAULTS):
    """Effective ice depth: blue ice + ½·snow ice (cm), §3.2.6."""
    return np.maximum(np.asarray(blue_ice_cm, float), 0.0) + params.ice_snow_ice_weight * np.maximum(
        np.asarray(snow_ice_cm, float), 0.0
    )


def ice_table_mass_t(effective_cm, params: ModelParameters = DEFAULTS):
    """Maximum vehicle mass of table 3.7 (t), linear between rows, 0 below 20 cm, 60 t above 105 cm."""
    h = np.asarray(effective_cm, float)
    xs = np.asarray(params.ice_table_cm, float)
    ys = np.asarray(params.ice_table_t, float)
    m = np.interp(h, xs, ys)
    return np.where(h < xs[0], 0.0, m)


def thaw_allowance_days(effective_cm, params: ModelParameters = DEFAULTS):
    """Thaw days without reduction: one per full 10 cm of effective ice above 105 cm."""
    over = np.asarray(effective_cm, float) - params.ice_table_cm[-1]
    return np.floor(np.maximum(over, 0.0) / params.ice_allowance_cm_per_day)


def ice_allowed_mass_t(
    blue_ice_cm, snow_ice_cm, thaw_days=0.0, air_temp_c=-5.0, params: ModelParameters = DEFAULTS
):
    """Allowed vehicle mass on the ice (t) after the thaw-day reduction and the +4 °C stop."""
    h = effective_ice_cm(blue_ice_cm, snow_ice_cm, params)
    base = ice_table_mass_t(h, params)
    days = np.maximum(np.asarray(thaw_days, float) - thaw_allowance_days(h, params), 0.0)
    allowed = np.maximum(base - params.ice_thaw_reduction_t_per_day * days, 0.0)
    return np.where(np.asarray(air_temp_c, float) > params.ice_stop_temp_c, 0.0, allowed)


def ice_passable(
    total_mass_t, blue_ice_cm, snow_ice_cm, thaw_days=0.0, air_temp_c=-5.0, params: ModelParameters = DEFAULTS
):
    """Go/no-go on ice: 0 < machine total mass ≤ allowed mass (t)."""
    allowed = ice_allowed_mass_t(blue_ice_cm, snow_ice_cm, thaw_days, air_temp_c, params)
    return (allowed > 0) & (np.asarray(total_mass_t, float) <= allowed)


def ice_rolling_coeff(params: ModelParameters = DEFAULTS):
    """Rolling resistance coefficient on ice, §3.2.6: 0.015 whatever the wheel."""
    return params.ice_rolling
