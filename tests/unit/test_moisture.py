"""The moisture relations beyond eq 3.21 (docs/model.md, "Moisture, E and the water table"): the wet end
by the phase relations, E between table 3.5's range, the buoyant unit weight; hand-checked numbers, the
invariant at natural moisture and the monotonicity of the whole model in the water content."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from terrain_mobility.model.machine import Machine
from terrain_mobility.model.moisture import (
    buoyant_unit_weight_kn_m3,
    dryness_fraction,
    moist_youngs_modulus_kpa,
    saturated_moisture_pct,
    saturation_fraction,
    wet_end_moisture_pct,
    youngs_log_ratios,
)
from terrain_mobility.model.parameters import DEFAULTS
from terrain_mobility.model.soil import load_soil_table
from terrain_mobility.model.terrain import CellConditions, ResistanceResult, horizontal_resistance

SOILS = load_soil_table()


def _wet_end(code):
    s = SOILS.row(code)
    return float(wet_end_moisture_pct(s["natural_moisture_pct"], s["liquid_limit_pct"], s["unit_weight_kn_m3"],
                                      s["kind"] == "organic"))


def test_saturated_water_content_by_the_phase_relations():
    # Das, ch. 3: γ_d = γ/(1 + w), w_sat = γ_w/γ_d − 1/G_s
    # silty till: γ_d = 19.15/1.225 = 15.632653, w_sat = 9.81/15.632653 − 1/2.65 = 0.627533 − 0.377358 = 25.0174 %
    assert saturated_moisture_pct(19.15, 22.5) == pytest.approx(25.017415, rel=1e-6)
    # sandy till: γ_d = 19.65/1.125 = 17.466667, w_sat = 0.561641 − 0.377358 = 18.4283 %
    assert saturated_moisture_pct(19.65, 12.5) == pytest.approx(18.428273, rel=1e-6)
    # peat, G_s 1.5: γ_d = 10.3/9 = 1.144444, w_sat = 8.571845 − 0.666667 = 790.518 %
    assert saturated_moisture_pct(10.3, 800.0, organic=True) == pytest.approx(790.5178, rel=1e-6)
    # G_s is a parameter: all-quartz till 2.65 → a lighter mineral 2.60 gives a little less water at saturation
    p = DEFAULTS.with_overrides(specific_gravity_mineral=2.60)
    assert saturated_moisture_pct(19.15, 22.5, params=p) == pytest.approx(100 * (9.81 / 15.632653 - 1 / 2.6), rel=1e-6)
    assert np.isnan(saturated_moisture_pct(np.nan, 22.5))


def test_wet_end_is_the_liquid_limit_else_saturation_never_below_natural():
    assert _wet_end(15) == pytest.approx(25.017415, rel=1e-6)  # silty till: no LL → w_sat
    assert _wet_end(3) == pytest.approx(30.020908, rel=1e-6)  # sand
    assert _wet_end(10) == 102.5  # muddy clay: its LL
    assert _wet_end(8) == 52.5  # lean clay: natural 52.5 % is above its LL 40 %
    assert _wet_end(14) == 800.0  # peat: saturated at its natural moisture already (790.5 % < 800 %)
    assert _wet_end(5) == 35.0  # silt: LL = natural
    assert wet_end_moisture_pct(20.0, np.nan, np.nan) == 20.0  # no γ: natural


def test_saturation_and_dryness_fractions():
    np.testing.assert_allclose(saturation_fraction([22.5, 23.75, 25.0, 40.0, 10.0, np.nan], 22.5, 25.0),
                               [0, 0.5, 1, 1, 0, 0])
    assert saturation_fraction(60.0, 52.5, 52.5) == 0.0  # no wet end above natural: never saturating
    np.testing.assert_allclose(dryness_fraction([15.0, 7.5, 0.0, -1.0, 30.0, np.nan], 15.0), [0, 0.5, 1, 1, 0, 0])


def test_youngs_modulus_log_linear_in_the_range():
    e = moist_youngs_modulus_kpa(45000.0, 10000.0, 80000.0, [0.0, 0.5, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.5, 1.0])
    # geometric means: √(45000·10000) = 21213.2, √(45000·80000) = 60000
    np.testing.assert_allclose(e, [45000.0, 21213.203, 10000.0, 60000.0, 80000.0], rtol=1e-7)
    assert moist_youngs_modulus_kpa(30000.0, 30000.0, 30000.0, 1.0, 0.0) == 30000.0  # no range in the table
    half = DEFAULTS.with_overrides(youngs_wet_share=0.5, youngs_dry_share=0.0)
    assert moist_youngs_modulus_kpa(45000.0, 10000.0, 80000.0, 1.0, 0.0, half) == pytest.approx(21213.203)
    assert moist_youngs_modulus_kpa(45000.0, 10000.0, 80000.0, 0.0, 1.0, half) == 45000.0
    # a value set outside its range (a sensitivity sweep) is not moved back into it
    assert moist_youngs_modulus_kpa(5000.0, 10000.0, 80000.0, 1.0, 0.0) == 5000.0


def test_youngs_modulus_from_row_log_ratios_is_bit_identical():
    """The effects compute ln(E_min/E), ln(E_max/E) once per soil row and pass them gathered: same bits."""
    rng = np.random.default_rng(3)
    n = 5000
    e = rng.choice([5000.0, 30000.0, 45000.0, 120000.0, np.nan], n)
    e_min, e_max = rng.choice([np.nan, 10000.0, 30000.0], n), rng.choice([np.nan, 30000.0, 80000.0], n)
    s, d = rng.uniform(0, 1, n) * (rng.random(n) < 0.5), rng.uniform(0, 1, n) * (rng.random(n) < 0.5)
    for params in (DEFAULTS, DEFAULTS.with_overrides(youngs_wet_share=0.5, youngs_dry_share=0.0)):
        direct = moist_youngs_modulus_kpa(e, e_min, e_max, s, d, params)
        ratios = youngs_log_ratios(e, e_min, e_max)
        given_ratios = moist_youngs_modulus_kpa(e, None, None, s, d, params, log_ratios=ratios)
        np.testing.assert_array_equal(given_ratios, direct)
        assert np.isfinite(direct[np.isfinite(e)]).all()


def test_buoyant_unit_weight_water_table_correction():
    np.testing.assert_allclose(buoyant_unit_weight_kn_m3(19.15, [0.0, 0.5, 1.0]), [19.15, 14.245, 9.34])
    assert buoyant_unit_weight_kn_m3(5.0, 1.0) == 0.0  # never negative
    assert buoyant_unit_weight_kn_m3(19.15, 1.0, DEFAULTS.with_overrides(water_table_share=0.0)) == 19.15


def _results(cond, soils=SOILS, machine=None):
    return horizontal_resistance(machine or Machine(), cond, soils)


def _assert_same(a: ResistanceResult, b: ResistanceResult):
    for name in ("resistance_kn", "friction", "reason", "rolling_coeff_front", "rolling_coeff_rear", "sinkage_front_m",
                 "sinkage_rear_m", "safe_load_front_kn", "safe_load_rear_kn", "chains_needed", "disadvantage"):
        np.testing.assert_array_equal(np.asarray(getattr(a, name)), np.asarray(getattr(b, name)), err_msg=name)


@pytest.mark.parametrize("frost", [0.0, 0.3])
def test_natural_moisture_gives_exactly_the_soil_tables_results(frost):
    # every soil, unfrozen and frozen: no moisture, NaN, a raster of each cell's natural moisture, and per soil
    # a constant equal to its natural moisture give bit-identical results (the fixtures stay as they are)
    codes = np.tile(SOILS.codes, (3, 1))
    nat = SOILS.lookup(codes, "natural_moisture_pct")
    base = _results(CellConditions(soil_code=codes, frost_depth_m=frost))
    _assert_same(base, _results(CellConditions(soil_code=codes, moisture_pct=np.full(codes.shape, np.nan),
                                               frost_depth_m=frost)))
    _assert_same(base, _results(CellConditions(soil_code=codes, moisture_pct=nat, frost_depth_m=frost)))
    for code in SOILS.codes:
        one = np.full((1, 2), code)
        row = _results(CellConditions(soil_code=one, frost_depth_m=frost))
        _assert_same(row, _results(CellConditions(soil_code=one, frost_depth_m=frost,
                                                  moisture_pct=float(SOILS.row(int(code))["natural_moisture_pct"]))))


def test_paper_only_parameters_ignore_moisture_beyond_eq_3_21():
    # with the three shares 0 a water content changes only θ of eq 3.21 (cohesive soils): frictional and organic
    # soils give the natural-moisture results at any water content
    p = DEFAULTS.with_overrides(youngs_wet_share=0.0, youngs_dry_share=0.0, water_table_share=0.0)
    codes = np.tile(SOILS.codes[SOILS.kind != 1], (4, 1))
    w = np.array([[0.0], [5.0], [60.0], [1100.0]]) * np.ones(codes.shape)
    a = horizontal_resistance(Machine(), CellConditions(soil_code=codes, moisture_pct=w), SOILS, p)
    b = horizontal_resistance(Machine(), CellConditions(soil_code=codes), SOILS, p)
    _assert_same(a, b)


@settings(max_examples=80, deadline=None)
@given(code=st.sampled_from([int(c) for c in SOILS.codes]),
       w=st.lists(st.floats(0.0, 1200.0), min_size=2, max_size=12),
       frost=st.sampled_from([0.0, 0.0, 0.08, 0.3]),
       load=st.floats(0.0, 20000.0), pressure=st.floats(80.0, 800.0), constant=st.booleans())
def test_wetter_never_carries_more_or_rolls_easier(code, w, frost, load, pressure, constant):
    """The whole model, raster or constant moisture: safe wheel loads never rise and the rolling resistance
    never falls as the water content rises."""
    w = np.sort(np.array(w))
    machine = Machine(load_mass_kg=load, inflation_pressure_front_kpa=pressure, inflation_pressure_rear_kpa=pressure)
    if constant:
        res = [horizontal_resistance(machine, CellConditions(soil_code=np.array([[code]]), moisture_pct=float(x),
                                                             frost_depth_m=frost), SOILS) for x in w]
        get = {k: np.array([float(getattr(r, k)[0, 0]) for r in res]) for k in
               ("safe_load_front_kn", "safe_load_rear_kn", "rolling_coeff_front", "rolling_coeff_rear")}
        comp = [horizontal_resistance(machine, CellConditions(soil_code=np.array([[code]]), moisture_pct=float(x),
                                                              frost_depth_m=frost), SOILS, components=True)
                .components["rolling_kn"][0, 0] for x in w]
    else:
        r = horizontal_resistance(machine, CellConditions(soil_code=np.full((1, w.size), code), moisture_pct=w[None],
                                                          frost_depth_m=frost), SOILS, components=True)
        get = {k: getattr(r, k)[0] for k in
               ("safe_load_front_kn", "safe_load_rear_kn", "rolling_coeff_front", "rolling_coeff_rear")}
        comp = r.components["rolling_kn"][0]
    for k in ("safe_load_front_kn", "safe_load_rear_kn"):
        assert np.all(np.diff(get[k]) <= 1e-12 * np.abs(get[k][:-1])), k
    for k in ("rolling_coeff_front", "rolling_coeff_rear"):
        v = get[k]
        assert np.all((np.diff(v) >= -1e-12 * v[:-1]) | np.isinf(v[1:])), k
    comp = np.asarray(comp)
    assert np.all((np.diff(comp) >= -1e-12 * comp[:-1]) | np.isinf(comp[1:]))
