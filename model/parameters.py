"""Every constant of the terrain mobility model, in one place.

Each field cites the equation or table of the paper (seed/terrain-mobility-model.txt)
it comes from.  Model functions take a ``params`` keyword defaulting to
:data:`DEFAULTS`; to change a constant make a copy with
:func:`ModelParameters.with_overrides`::

    p = DEFAULTS.with_overrides(obstacle_loss_k=0.2, lateral_limit_deg=10.0)

Nothing here imports QGIS: the model package is pure numpy/scipy.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Tuple

__all__ = ["ModelParameters", "DEFAULTS"]


@dataclass(frozen=True)
class ModelParameters:
    # --- general -----------------------------------------------------------------
    gravity_m_s2: float = 9.81
    """g, eq 2.1-2.3 and 3.3 (m/s²)."""

    # --- Machine object, §2 ------------------------------------------------------
    front_tare_share: float = 0.6
    """Share of the tractor's own mass carried by the front bogie, eq 2.1 (Anttila 1998)."""
    rear_tare_share: float = 0.4
    """Share of the tractor's own mass carried by the rear bogie, eq 2.2."""
    deflection_a: float = 0.365
    """Constant term of the tyre deflection model, eq 2.5 (Saarilahti 2002a)."""
    deflection_b_kpa: float = 170.0
    """Pressure term of eq 2.5: δ = (a + b/p_i)·W_i/1000 (b in kPa)."""
    contact_exponent_b: float = 0.8
    """Exponent of tyre breadth in eq 2.6/2.8 (Maclaurin 1997)."""
    contact_exponent_d: float = 0.8
    """Exponent of tyre diameter in eq 2.6/2.8."""
    contact_exponent_delta: float = 0.4
    """Exponent of deflection in eq 2.6/2.8."""
    power_factor_din: float = 0.55
    """Usable share of DIN-rated engine power, §2.1.5 (Saarilahti 1991)."""
    power_factor_sae: float = 0.50
    """Usable share of SAE-rated engine power, §2.1.5."""
    min_speed_m_s: float = 0.1
    """Minimum velocity of the power check, eq 2.11 (m/s)."""
    max_speed_m_s: float = 1.0
    """Default top speed off road, used for the time cost (m/s); not in the paper."""

    # --- driving speed (time cost), docs/model.md "Driving speed"; not in the paper ----------
    # v = min(v_max, v_terrain, P_net/F), v_terrain = v_0 / ((1 + c_up·g⁺ + c_down·g⁻)·(1 + c_F·(ρ − ρ_0)⁺)),
    # g = grade Δz/h, ρ = F̄_b/W (model.route.moves.terrain_speed_m_s).
    speed_empty_m_s: float = 0.85
    """v_0 driving empty on level firm ground (m/s): Manner et al. 2016 (Silva Fennica 50(3)
    id 1546, table 1): mean extraction distance 219 m over a mean driving-empty time of 4.3 min."""
    speed_loaded_m_s: float = 0.75
    """v_0 driving loaded on level firm ground (m/s).  Assumed (about 12 % below empty): the
    time studies model the loaded leg separately (Nurminen et al. 2006, Silva Fennica 40(2)
    id 346), but the follow-up means of Manner et al. 2016 do not give the two legs' distances."""
    speed_uphill_empty: float = 2.0
    """c_up driving empty: speed divisor per unit of uphill grade (1/(1 + 2·0.2) = 0.71 at 20 %).
    Assumed form and value (speed falls with slope in the time studies, docs/model.md)."""
    speed_uphill_loaded: float = 3.0
    """c_up driving loaded (0.63 at 20 %); assumed."""
    speed_downhill_empty: float = 1.5
    """c_down driving empty: per unit of downhill grade (0.77 at −20 %); assumed."""
    speed_downhill_loaded: float = 2.5
    """c_down driving loaded: a loaded forwarder brakes downhill (0.67 at −20 %); assumed."""
    speed_resistance_empty: float = 4.0
    """c_F driving empty: per unit of resistance coefficient ρ = F̄_b/W above ρ_0 (soft ground,
    obstacles, snow as summed into F_b; 0.71 at ρ = 0.16); assumed."""
    speed_resistance_loaded: float = 5.0
    """c_F driving loaded (0.67 at ρ = 0.16); assumed."""
    speed_free_resistance_coeff: float = 0.06
    """ρ_0: resistance coefficient below which the terrain does not slow the machine (firm
    mineral soil: tyre internal 0.04 + soil 0.02, §3.2.3/§3.2.5.2)."""

    # --- Terrain object: slope, §3.1.1 -----------------------------------------
    slope_max_expulsive_deg: float = -5.0
    """Downhill angle of maximum expulsive force, table 3.1 (°)."""
    slope_zero_deg: float = -10.0
    """Downhill angle where slope force changes sign again, table 3.1 (°)."""
    slope_steep_deg: float = -15.0
    """Downhill angle below which μ_G = sin(|α| − 10°), table 3.1 / seed-notes 6 (°)."""
    slope_steep_offset_deg: float = 10.0
    """Offset of the steep-downhill piece μ_G = sin(|α| − offset), seed-notes 6 (°)."""
    lateral_limit_deg: float = 8.5
    """Lateral inclination above which a move is no-go, §3.1.1 (°)."""

    # --- obstacles, §3.1.2 --------------------------------------------------------
    obstacle_loss_k: float = 0.3
    """Energy loss factor k of eq 3.4 (Saarilahti 1997: 0.1-0.3)."""

    # --- coefficient of disadvantage, §3.1.3 -------------------------------------
    disadvantage_min: float = 0.1
    """Floor of the coefficient of disadvantage (seed-notes 8): 0 would make a free corridor."""

    # --- snow, §3.2.1 -------------------------------------------------------------
    snow_low_density_kn_m: float = 35.0
    """F_S = 35·h for low-density snow, eq 3.5 (kN per m of snow depth)."""
    snow_high_density_kn_m: float = 60.0
    """F_S = 60·h for high-density snow, eq 3.6 (kN per m)."""
    snow_chains_fraction: float = 0.30
    """Snow depth / wheel diameter above which chains are needed (Nuttal & McGowan 1962)."""
    snow_limit_fraction: float = 0.50
    """Snow depth / wheel diameter above which even chained tyres fail (Saarilahti 1991)."""

    # --- bearing capacity, §3.2.2 -------------------------------------------------
    ss_cohesion_factor: float = 1.3
    """Factor of the cohesive term of eq 3.10 (Silversides & Sundberg 1989)."""
    ss_friction_factor: float = 0.6
    """Factor of the frictional term of eq 3.10."""
    n_gamma_coeffs: Tuple[float, float, float, float] = (0.0488, -3.6055, 90.9482, -760.7648)
    """Cubic of eq 3.12: Nγ = c0·φ³ + c1·φ² + c2·φ + c3 (Balla 1962 nomograms), φ in °."""
    n_gamma_valid_deg: Tuple[float, float] = (20.0, 40.0)
    """Range of φ where eq 3.12 is valid (°); outside it φ is clamped (docs/model.md)."""
    skempton_base: float = 5.0
    """Base value of Skempton's N_c, eq 3.14."""
    skempton_shape: float = 0.2
    """Shape and depth factor of eq 3.14: (1 + 0.2·B*/L*)(1 + 0.2·d/B*)."""

    # --- rolling resistance, §3.2.3 ---------------------------------------------
    tyre_internal_rolling: float = 0.04
    """Tyre internal rolling resistance, eq 3.18."""
    frozen_soil_rolling: float = 0.02
    """Soil part of rolling resistance on frozen ground, §3.2.5.2 (total 0.06)."""
    ice_rolling: float = 0.015
    """Rolling resistance coefficient on ice, §3.2.6."""
    paved_road_rolling: float = 0.015
    """Rolling on a paved road: the minimum horizontal resistance F_min, §7.1 / seed-notes 7."""

    # --- moisture, §3.2.4 -----------------------------------------------------------
    moisture_theta_dry_deg: float = 30.0
    """θ of eq 3.21 at water content 0 (°); 0° at the liquid limit, linear between."""

    # --- moisture beyond eq 3.21 (docs/model.md "Moisture, E and the water table"; not the paper's
    # equations: §3.2.4 states the E effect without a relation, the rest is textbook soil mechanics) ---
    water_unit_weight_kn_m3: float = 9.81
    """γ_w, unit weight of water (kN/m³): the saturated water content and the buoyant unit weight."""
    specific_gravity_mineral: float = 2.65
    """G_s of the solids of mineral soils (quartz and feldspar, 2.6–2.7; Das, Principles of
    Geotechnical Engineering, ch. 3 "Weight–volume relationships", table of specific gravities)."""
    specific_gravity_organic: float = 1.5
    """G_s of the solids of organic soils (peat, humus, mud; about 1.4–1.6 for peat: Das, ch. 3;
    Hobbs 1986, Q. J. Eng. Geol. 19, 7–80)."""
    youngs_wet_share: float = 1.0
    """Share of the way from the soil table's E (natural moisture) to ``youngs_modulus_kpa_min`` (table
    3.5's lower bound), in log E, reached at the wet end (liquid limit or saturation): E(s) =
    E·(E_min/E)^(share·s).  0 keeps E as the paper does (§3.2.4 states the effect, gives no relation)."""
    youngs_dry_share: float = 1.0
    """Likewise towards ``youngs_modulus_kpa_max`` when drier than natural: E(d) = E·(E_max/E)^(share·d),
    d = 1 − w/w_nat (oven-dry d = 1).  0 keeps E."""
    water_table_share: float = 1.0
    """Share of the buoyancy in the Nγ term of eq 3.10/3.11 at the wet end: γ_eff = γ − share·s·γ_w
    (water table at the surface at s = 1; Meyerhof's water-table correction, Das, Principles of
    Foundation Engineering, ch. 3 "Effect of water table on bearing capacity").  0 keeps γ."""

    # --- frost, §3.2.5 --------------------------------------------------------------
    tan_beta_peat: float = 0.9
    """Pressure spreading tanβ in frozen peat, eq 3.22 (Onninen 1992)."""
    tan_beta_mineral: float = 1.0
    """Pressure spreading tanβ in frozen mineral soils, eq 3.22."""
    frozen_min_depth_m: float = 0.05
    """Frost depth from which a cell counts as frozen (rolling 0.06, eq 3.22-3.23), m."""

    # --- ice, §3.2.6 -------------------------------------------------------------------
    ice_table_cm: Tuple[float, ...] = (20, 25, 30, 40, 50, 60, 70, 80, 90, 100, 105)
    """Effective ice depth column of table 3.7 (cm)."""
    ice_table_t: Tuple[float, ...] = (2.0, 3.0, 4.5, 7.0, 12.0, 17.0, 23.0, 31.0, 39.0, 48.0, 60.0)
    """Maximum vehicle mass column of table 3.7 (t)."""
    ice_snow_ice_weight: float = 0.5
    """Share of snow ice counted in the effective ice depth, §3.2.6."""
    ice_thaw_reduction_t_per_day: float = 5.0
    """Reduction of the allowed mass per day with mean temperature above 0 °C (t/day)."""
    ice_allowance_cm_per_day: float = 10.0
    """Above 105 cm: one thaw day without reduction per this many cm of ice (cm)."""
    ice_stop_temp_c: float = 4.0
    """Above this air temperature haulage on ice stops at once (°C)."""

    # --- Weather object, §6 ----------------------------------------------------------
    thaw_coefficient: float = 1.1
    """Thaw depth d = 1.1·√F, eq 6.3 (cm, °C·h)."""
    snow_insulation_cm: Tuple[float, ...] = (0, 10, 20, 30, 40, 50, 60, 70)
    """Snow depth column of table 6.2 (cm); 0 cm → a = 1 (bare ground)."""
    snow_insulation_a: Tuple[float, ...] = (1.0, 0.90, 0.60, 0.40, 0.20, 0.15, 0.10, 0.05)
    """Coefficient a of eq 6.2 (table 6.2); constant 0.05 beyond 70 cm."""

    # --- Wetness from the DEM (issue 12; docs/model.md "Wetness") ----------------------
    stream_area_ha: float = 4.0
    """Flow-initiation area: a cell is a stream cell where its D8 contributing area reaches this (ha).
    A common default of depth-to-water maps (Murphy et al. 2009); the best-fitting value depends on
    the soil: about 1–2 ha on till, 8–16 ha on sorted sediments (Ågren et al. 2014, HESS 18, 3623–3634)."""
    dry_dtw_m: float = 1.0
    """Depth to water (m) from which the ground counts as dry: the moisture mapping reaches the
    soil's natural moisture here.  The project's choice; wet-area maps commonly class cells with a
    DTW below about 1 m as wet (Murphy et al. 2009, Eur J Soil Sci 60, 94–109; Ågren et al. 2014)."""

    # ---------------------------------------------------------------------------------
    def with_overrides(self, **overrides) -> ModelParameters:
        """A copy with some constants replaced; unknown names raise ``KeyError``."""
        names = {f.name for f in fields(self)}
        unknown = sorted(set(overrides) - names)
        if unknown:
            raise KeyError(f"unknown model parameter(s): {', '.join(unknown)}")
        return replace(self, **overrides)

    def as_dict(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}


DEFAULTS = ModelParameters()
"""The paper's values."""

