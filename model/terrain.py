"""Terrain object, §3 of the paper: the one function that combines the sub-models.

:func:`horizontal_resistance` evaluates, for one :class:`~model.machine.Machine` and a
block of per-cell conditions (:class:`CellConditions`), the direction-independent
horizontal resistance of §7.1 "horizontal factor (b)":

    F_b = F_R (rolling, eq 3.17-3.20, every wheel with its axle's own wheel load)
        + F_O (obstacles, eq 3.3-3.4) + F_S (snow, eq 3.5-3.6; per machine), kN

with the go/no-go limits as bit flags of :mod:`model.reasons`.  Slope (table 3.1) and
lateral inclination depend on the move direction and are applied per move by the route
layer (seed-notes 7, 9).  The coefficient of disadvantage (§3.1.3) is returned floored
but is *not* folded into F_b: the route multiplies the move cost by it (seed-notes 8).

Per cell:

* **water** cells (lake/river): ice rules (§3.2.6) — no soil bearing check, μ_R = 0.015
  for every wheel, ICE where the ice cannot carry the machine's total mass (t), where
  air temperature > +4 °C, or where there is no (< 20 cm effective) ice.  The soil code
  is ignored there (may be nodata).
* **frozen** ground (frost depth ≥ ``params.frozen_min_depth_m``): safe wheel load
  K × eq 3.10 with N_c of eq 3.23 (module :mod:`model.frost`), μ_R = 0.06, sinkage 0.
* **unfrozen** soil: safe wheel load eq 3.11 (frictional) or 3.16 with τ of eq 3.21
  (cohesive; organic soils θ = 0), sinkage eq 3.19, μ_R eq 3.18 with the virtual wheel
  of eq 2.7; a wheel that cannot roll (sinkage ≥ wheel radius, eq 2.7 without solution)
  is SINKAGE.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Union

import numpy as np

from . import reasons
from .frost import frost_spread_factor, frozen_nc, frozen_rolling_coeff, is_frozen
from .ice import ice_passable, ice_rolling_coeff
from .machine import (
    Machine,
    contact_length_m,
    contact_pressure_kpa,
    contact_radius_m,
    deflection_m,
    front_wheel_load_kn,
    net_power_kw,
    power_sufficient,
    rear_wheel_load_kn,
    total_weight_kn,
)
from .obstacle import obstacle_passable, obstacle_resistance_kn
from .parameters import DEFAULTS, ModelParameters
from .rolling import rolling_coeff, rolling_geometry_ok, sinkage_m
from .snow import chains_needed, snow_passable, snow_resistance_kn
from .soil import (
    COHESIVE,
    FRICTIONAL,
    ORGANIC,
    SoilTable,
    contact_sides_m,
    moisture_angle_deg,
    n_gamma,
    safe_wheel_load_kn,
    skempton_nc,
)

__all__ = [
    "CellConditions",
    "ResistanceResult",
    "horizontal_resistance",
    "disadvantage_coeff",
    "is_forbidden",
    "axle_geometry",
]

ArrayLike = Union[np.ndarray, float, bool]


@dataclass
class CellConditions:
    """Per-cell conditions; all arrays broadcastable to one 2-D block shape, scalars allowed."""

    soil_code: np.ndarray
    moisture_pct: ArrayLike = np.nan
    snow_depth_m: ArrayLike = 0.0
    snow_high_density: bool = False
    chains: bool = False
    frost_depth_m: ArrayLike = 0.0
    water: ArrayLike = False
    ice_blue_cm: ArrayLike = 0.0
    ice_snow_cm: ArrayLike = 0.0
    thaw_days: ArrayLike = 0.0
    air_temp_c: ArrayLike = -5.0
    obstacle_m_per_m: ArrayLike = 0.0
    obstacle_height_m: ArrayLike = 0.0
    disadvantage: ArrayLike = 1.0
    nodata: ArrayLike = False


@dataclass
class ResistanceResult:
    resistance_kn: np.ndarray
    """F_b = rolling + obstacle + snow (kN); inf where no-go."""
    friction: np.ndarray
    """F_b / F_min, F_min = paved-road rolling × total weight (seed-notes 7); inf where no-go."""
    reason: np.ndarray
    """uint16 bit flags of :mod:`model.reasons` (0 = go)."""
    disadvantage: np.ndarray
    """Coefficient of disadvantage floored at ``params.disadvantage_min``; inf where forbidden."""
    rolling_coeff_front: np.ndarray
    rolling_coeff_rear: np.ndarray
    sinkage_front_m: np.ndarray
    sinkage_rear_m: np.ndarray
    safe_load_front_kn: np.ndarray
    safe_load_rear_kn: np.ndarray
    chains_needed: np.ndarray
    """True where the snow is between 30 % and 50 % of the (smallest) wheel diameter."""


def disadvantage_coeff(disadvantage, params: ModelParameters = DEFAULTS):
    """Coefficient of disadvantage (§3.1.3) as a cost multiplier: floored at ``disadvantage_min``
    (seed-notes 8: 0 would make a free corridor); +inf (forbidden) and NaN stay/become inf."""
    d = np.asarray(disadvantage, float)
    return np.where(np.isnan(d) | np.isposinf(d), np.inf, np.maximum(d, params.disadvantage_min))


def is_forbidden(disadvantage):
    """True where the coefficient of disadvantage is +inf: a forbidden element (§3.1.3)."""
    return np.isposinf(np.asarray(disadvantage, float))


def axle_geometry(machine: Machine, which: str, params: ModelParameters = DEFAULTS) -> dict:
    """Scalars of one axle: wheel load W (eq 2.1/2.2), δ (2.5), q (2.6), L (2.9), r (2.10), B*, L*."""
    m = machine
    a = m.axle(which)
    if which == "front":
        w = float(front_wheel_load_kn(m.tare_mass_kg, m.wheels_front, params))
    else:
        w = float(
            rear_wheel_load_kn(
                m.tare_mass_kg, m.effective_load_mass_kg, m.bogie_mass_kg, m.wheels_rear, params
            )
        )
    b, d, p = a["tyre_width_m"], a["tyre_diameter_m"], a["inflation_pressure_kpa"]
    defl = float(deflection_m(w, p, params))
    length = float(contact_length_m(b, d, defl, params))
    short, long_ = contact_sides_m(b, length)
    return {
        "wheels": int(a["wheels"]),
        "wheel_load_kn": w,
        "tyre_width_m": float(b),
        "tyre_diameter_m": float(d),
        "wheel_radius_m": float(d) / 2.0,
        "deflection_m": defl,
        "contact_pressure_kpa": float(contact_pressure_kpa(w, b, d, defl, params)),
        "contact_length_m": length,
        "contact_radius_m": float(contact_radius_m(b, d, defl, params)),
        "short_side_m": float(short),
        "long_side_m": float(long_),
    }


def horizontal_resistance(
    machine: Machine, cond: CellConditions, soils: SoilTable, params: ModelParameters = DEFAULTS
) -> ResistanceResult:
    """Direction-independent horizontal resistance F_b of a block of cells (§7.1 horizontal factor (b)).

    Raises ``ValueError`` listing soil codes (outside nodata and water cells) that are
    not in ``soils``.
    """
    raw = {f.name: np.asarray(getattr(cond, f.name)) for f in fields(cond)}
    shape = np.broadcast_shapes(*(a.shape for a in raw.values()))

    def bc(name, dtype=float):
        return np.broadcast_to(raw[name].astype(dtype, copy=False), shape)

    water = bc("water", bool)
    nodata = bc("nodata", bool).copy()
    code_raw = np.broadcast_to(raw["soil_code"], shape)
    if np.issubdtype(code_raw.dtype, np.floating):
        nodata |= ~np.isfinite(code_raw) & ~water
    need_soil = ~nodata & ~water
    fallback = int(soils.codes[0])
    with np.errstate(invalid="ignore"):
        codes = np.where(need_soil, code_raw, fallback)
    if np.issubdtype(codes.dtype, np.floating):
        bad_int = need_soil & (codes != np.round(codes))
        if np.any(bad_int):
            raise ValueError(f"soil codes must be integers; got {sorted(set(codes[bad_int].tolist()))[:10]}")
    codes = codes.astype(np.int64)
    unknown = soils.unknown_codes(codes[need_soil])
    if unknown:
        raise ValueError(
            f"soil code(s) not in the soil table {soils.source or ''}: {', '.join(map(str, unknown))}"
        )

    props = soils.arrays(codes)
    kind = props["kind"]
    frictional = kind == FRICTIONAL
    cohesive = kind == COHESIVE
    phi = np.nan_to_num(props["friction_angle_deg"], nan=0.0)
    cohesion = np.nan_to_num(props["cohesion_kpa"], nan=0.0)
    gamma = np.nan_to_num(props["unit_weight_kn_m3"], nan=0.0)
    youngs = props["youngs_modulus_kpa"]
    tan_beta = props["tan_beta"]
    tan_beta = np.where(
        np.isnan(tan_beta), np.where(kind == ORGANIC, params.tan_beta_peat, params.tan_beta_mineral), tan_beta
    )
    moisture = bc("moisture_pct")
    moisture = np.where(np.isnan(moisture), props["natural_moisture_pct"], moisture)

    frost = np.maximum(np.nan_to_num(bc("frost_depth_m"), nan=0.0), 0.0)
    frozen = is_frozen(frost, params) & ~water
    # θ of eq 3.21: cohesive soils only (seed-notes 13); organic and frictional θ = 0
    theta = np.where(cohesive, moisture_angle_deg(moisture, props["liquid_limit_pct"], params), 0.0)
    ngam = np.where(frictional, n_gamma(phi, params), 0.0)
    gam = np.where(frictional, gamma, 0.0)

    reason = np.zeros(shape, dtype=np.uint16)
    diag = {}
    rolling_total = np.zeros(shape)
    for which in ("front", "rear"):
        g = axle_geometry(machine, which, params)
        q, r = g["contact_pressure_kpa"], g["contact_radius_m"]
        bs, ls = g["short_side_m"], g["long_side_m"]
        # shear strength: eq 3.21 (cohesive: c + q·tanθ); frictional rows keep their c (eq 3.10)
        tau = cohesion + q * np.tan(np.radians(theta))
        # unfrozen: eq 3.10 in general → 3.11 (c = 0) and 3.16 (Nγ = 0), N_c of eq 3.14 with d = 0
        safe_unfrozen = safe_wheel_load_kn(r, tau, skempton_nc(bs, ls, 0.0, params), gam, ngam, params)
        # frozen: K × eq 3.10 with N_c of eq 3.23 (seed-notes 14)
        fd = np.where(frozen, frost, 0.0)
        k = frost_spread_factor(bs, ls, fd, tan_beta)
        nc_f = frozen_nc(bs, ls, fd, tan_beta, params)
        safe_frozen = k * safe_wheel_load_kn(r, tau, nc_f, gam, ngam, params)
        safe = np.where(frozen, safe_frozen, safe_unfrozen)
        safe = np.where(water, np.inf, safe)

        z = sinkage_m(q, g["tyre_width_m"], np.where(need_soil & ~frozen, youngs, np.inf))
        geometry_ok = rolling_geometry_ok(z, g["wheel_radius_m"], g["deflection_m"])
        mu = rolling_coeff(z, g["wheel_radius_m"], g["deflection_m"], params)
        mu = np.where(frozen, frozen_rolling_coeff(params), mu)
        mu = np.where(water, ice_rolling_coeff(params), mu)
        z = np.where(frozen | water, 0.0, z)

        soil_cell = need_soil
        reason |= np.where(soil_cell & (g["wheel_load_kn"] > safe), reasons.BEARING_CAPACITY, 0).astype(
            np.uint16
        )
        reason |= np.where(soil_cell & ~frozen & ~geometry_ok, reasons.SINKAGE, 0).astype(np.uint16)
        rolling_total = rolling_total + g["wheels"] * mu * g["wheel_load_kn"]
        diag[which] = (mu, z, safe)

    m = machine
    weight = float(total_weight_kn(m.tare_mass_kg, m.effective_load_mass_kg, m.bogie_mass_kg, params))
    mass_t = m.total_mass_kg / 1000.0
    f_min = params.paved_road_rolling * weight

    snow = np.maximum(np.nan_to_num(bc("snow_depth_m"), nan=0.0), 0.0)
    f_snow = snow_resistance_kn(snow, bc("snow_high_density", bool), params)
    diameter = min(m.tyre_diameter_front_m, m.tyre_diameter_rear_m)
    chains = chains_needed(snow, diameter, params)
    reason |= np.where(
        ~snow_passable(snow, diameter, bc("chains", bool), params), reasons.SNOW_DEPTH, 0
    ).astype(np.uint16)

    obst = np.nan_to_num(bc("obstacle_m_per_m"), nan=0.0)
    f_obst = obstacle_resistance_kn(obst, weight, params)
    reason |= np.where(
        ~obstacle_passable(bc("obstacle_height_m"), m.ground_clearance_m), reasons.OBSTACLE, 0
    ).astype(np.uint16)

    ice_ok = ice_passable(
        mass_t, bc("ice_blue_cm"), bc("ice_snow_cm"), bc("thaw_days"), bc("air_temp_c"), params
    )
    reason |= np.where(water & ~nodata & ~ice_ok, reasons.ICE, 0).astype(np.uint16)

    dis_in = bc("disadvantage")
    reason |= np.where(is_forbidden(dis_in), reasons.FORBIDDEN, 0).astype(np.uint16)
    nodata |= np.isnan(dis_in)
    dis = disadvantage_coeff(dis_in, params)

    f_b = rolling_total + f_obst + f_snow
    finite = np.isfinite(f_b)
    p_net = float(net_power_kw(m.engine_power_kw, m.power_norm, params))
    reason |= np.where(
        finite & ~power_sufficient(p_net, np.where(finite, f_b, 0.0), params), reasons.POWER, 0
    ).astype(np.uint16)
    reason |= np.where(nodata, reasons.NODATA, 0).astype(np.uint16)

    go = reason == 0
    resistance = np.where(go, f_b, np.inf)

    def diag_out(a, fill=np.nan):
        return np.where(nodata, fill, a)

    return ResistanceResult(
        resistance_kn=resistance,
        friction=resistance / f_min,
        reason=reason,
        disadvantage=dis,
        rolling_coeff_front=diag_out(diag["front"][0]),
        rolling_coeff_rear=diag_out(diag["rear"][0]),
        sinkage_front_m=diag_out(diag["front"][1]),
        sinkage_rear_m=diag_out(diag["rear"][1]),
        safe_load_front_kn=diag_out(diag["front"][2]),
        safe_load_rear_kn=diag_out(diag["rear"][2]),
        chains_needed=np.asarray(chains, bool) & ~nodata,
    )
