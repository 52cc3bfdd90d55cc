"""Sensitivity tables (model/sensitivity.py): move model per 100 m, signs, zero effects, bad ranges."""

import math

import numpy as np
import pytest

from terrain_mobility.model.machine import Machine, total_weight_kn
from terrain_mobility.model.sensitivity import (
    OUTPUTS,
    BaseCondition,
    SensitivityError,
    elasticity,
    move_per_100m,
    parse_values_spec,
    scenario_outputs,
    sensitivity_table,
    sweep_values,
)
from terrain_mobility.model.soil import load_soil_table
from terrain_mobility.model.terrain import CellConditions, horizontal_resistance

SAND, SILT, LEAN_CLAY = 3, 5, 8


@pytest.fixture(scope="module")
def soils():
    return load_soil_table()


def _block(rows, name):
    return [r for r in rows if r["parameter"] == name]


def test_move_per_100m_by_hand():
    # W = 300 kN, F_b = 20 kN, P_net = 74.8 kW, slope +10°: F_G = sin10°·300 = 52.094 kN
    out = move_per_100m(20.0, 300.0, 74.8, 10.0, 1.0)
    assert out["force_kn"] == pytest.approx(72.094, abs=1e-3)
    # v = min(v_max 1.0, P_net/F = 1.04, v_terrain): loaded v_0 = 0.75 m/s / (1 + 3·tan10°)
    # / (1 + 5·(20/300 − 0.06)) = 0.4747 m/s (the driving-speed model binds)
    assert out["speed_m_s"] == pytest.approx(0.75 / (1 + 3 * math.tan(math.radians(10))) / (1 + 5 * (20 / 300 - 0.06)))
    assert out["speed_m_s"] == pytest.approx(0.4747, abs=1e-4)
    assert out["cost_kj_per_100m"] == pytest.approx(7209.4, abs=0.1)  # 100 m × 72.094 kN
    # downhill −5°: F_G = sin(−5°)·300 = −26.15 kN → F = −6.15 → floored at F_min = 0.015·300 = 4.5 kN
    down = move_per_100m(20.0, 300.0, 74.8, -5.0, 1.0)
    assert down["force_kn"] == pytest.approx(4.5)
    assert down["cost_kj_per_100m"] == pytest.approx(450.0)
    # power check eq 2.11: F = 800 kN → 74.8/800 = 0.0935 m/s < 0.1
    steep = move_per_100m(800.0, 300.0, 74.8, 0.0, 1.0, load_state="empty")
    assert not bool(steep["power_ok"])
    # empty, terrain term: 0.85 / (1 + 4·(800/300 − 0.06)) = 0.0745 m/s < P_net/F
    assert steep["speed_m_s"] == pytest.approx(0.85 / (1 + 4 * (800 / 300 - 0.06)))


def test_scenario_matches_horizontal_resistance(soils):
    m = Machine()
    out = scenario_outputs(m, soils, BaseCondition(SAND))
    ref = horizontal_resistance(m, CellConditions(soil_code=np.array([SAND])), soils)
    assert out["resistance_kn"] == pytest.approx(float(ref.resistance_kn[0]))
    assert out["rolling_coeff"] == pytest.approx(float(ref.rolling_coeff_rear[0]))
    # flat: F = F_b (above F_min) → cost = 100·F_b
    assert out["cost_kj_per_100m"] == pytest.approx(100.0 * out["resistance_kn"])
    # wheel load of the heavier (rear) bogie, eq 2.2: (0.4·20467 + 8500 + 1753)·9.81/4/1000 = 45.224 kN
    assert out["wheel_load_kn"] == pytest.approx(45.2236, abs=1e-3)
    assert out["go"] == 1


def test_sweep_values():
    assert sweep_values(300.0, 50, 5) == pytest.approx([150, 180, 210, 240, 270, 300, 330, 360, 390, 420, 450])
    assert sweep_values(0.0, 50, 2, "SLOPE_DEG") == pytest.approx([-20, -10, 0, 10, 20])
    assert sweep_values(0.0, 50, 2, "SNOW_DEPTH_M", Machine()) == pytest.approx([0, 0.1637, 0.3275, 0.4912, 0.655],
                                                                               abs=1e-3)
    assert sweep_values(0.0, 50, 5, "COHESION_KPA") == pytest.approx([0.0])


def test_elasticity_by_hand():
    # y = x² around x0 = 10: at x = 11, (121 − 100)/100 / (1/10) = 2.1
    assert elasticity([11.0], [121.0], 10.0, 100.0)[0] == pytest.approx(2.1)
    assert math.isnan(elasticity([10.0], [100.0], 10.0, 100.0)[0])


def test_parameters_that_do_not_matter_show_zero_change(soils):
    # silt: frictional (θ of eq 3.21 is for cohesive soils only, §3.2.4), natural moisture = liquid limit 35 %
    # (no wet end above natural: γ stays), no range of E in the table (E stays)
    rows = sensitivity_table(Machine(), soils, BaseCondition(SILT), ["MOISTURE_PCT"])
    moist = _block(rows, "MOISTURE_PCT")
    assert len(moist) == 11  # natural moisture 35 % ± 50 % in 5 steps each side
    assert moist[0]["value"] == pytest.approx(17.5) and moist[-1]["value"] == pytest.approx(52.5)
    for key in OUTPUTS:
        assert len({round(r[key], 12) for r in moist}) == 1, key
        assert all(r["elasticity_" + key] == 0 or math.isnan(r["elasticity_" + key]) for r in moist)
    rows = sensitivity_table(Machine(), soils, BaseCondition(SAND), ["COHESION_KPA"])
    coh = _block(rows, "COHESION_KPA")  # sand has no cohesion: a single, unchanged row
    assert [r["value"] for r in coh] == [0.0]


def test_wetter_sand_sinks_deeper_and_carries_less(soils):
    # sand: natural 15 %, saturated 30.0 %, E 45000 kPa in 10000–80000 (docs/model.md "Moisture, E and the
    # water table"): 7.5 % (d = 0.5) E = √(45000·80000) = 60000 kPa; 22.5 % (s = 0.4993) E ≈ √(45000·10000)
    rows = _block(sensitivity_table(Machine(), soils, BaseCondition(SAND), ["MOISTURE_PCT"]), "MOISTURE_PCT")
    sinkage = [r["sinkage_m"] for r in rows]
    margin = [r["safe_load_margin"] for r in rows]
    assert np.all(np.diff(sinkage) > 0) and np.all(np.diff(margin[5:]) < 0) and len(set(margin[:6])) == 1
    assert rows[0]["sinkage_m"] == pytest.approx(170.0949 * 0.71 / 60000.0, rel=1e-5)  # the rear bogie, eq 3.19
    assert rows[5]["sinkage_m"] == pytest.approx(170.0949 * 0.71 / 45000.0, rel=1e-5)


def test_signs_where_parameters_matter(soils):
    names = ["INFLATION_PRESSURE_KPA", "SNOW_DEPTH_M", "MOISTURE_PCT", "FROST_DEPTH_M", "YOUNGS_MODULUS_KPA",
             "LOAD_MASS_KG", "TYRE_WIDTH_M", "SLOPE_DEG"]
    rows = sensitivity_table(Machine(), soils, BaseCondition(LEAN_CLAY, snow_depth_m=0.1), names)

    def trend(name, key):
        b = _block(rows, name)
        return np.sign(np.diff([r[key] for r in b]))

    assert np.all(trend("INFLATION_PRESSURE_KPA", "contact_pressure_kpa") > 0)  # higher p_i → higher q
    assert np.all(trend("SNOW_DEPTH_M", "resistance_kn") > 0)  # deeper snow → higher F_b (eq 3.5)
    # wetter clay → lower safe load (eq 3.21); flat above the liquid limit 40 % (θ = 0)
    moist = trend("MOISTURE_PCT", "safe_load_margin")
    assert np.all(moist <= 0) and moist[0] < 0
    above = [r["safe_load_margin"] for r in _block(rows, "MOISTURE_PCT") if r["value"] >= 40.0]
    assert len(set(above)) == 1
    assert np.all(trend("YOUNGS_MODULUS_KPA", "sinkage_m") < 0)  # stiffer soil → less sinkage (eq 3.19)
    assert np.all(trend("LOAD_MASS_KG", "wheel_load_kn") > 0)
    assert np.all(trend("TYRE_WIDTH_M", "contact_pressure_kpa") < 0)
    assert np.all(trend("SLOPE_DEG", "cost_kj_per_100m")[-5:] > 0)  # uphill costs more
    frost = _block(rows, "FROST_DEPTH_M")
    assert frost[0]["value"] == 0.0 and frost[-1]["safe_load_margin"] > frost[0]["safe_load_margin"]
    # snow elasticity of F_b at the base is positive; pressure elasticity of q below 1 (q ∝ p^<1)
    base = [r for r in _block(rows, "INFLATION_PRESSURE_KPA") if r["change_pct"] == 0][0]
    assert 0 < base["elasticity_contact_pressure_kpa"] < 1
    snow_base = [r for r in _block(rows, "SNOW_DEPTH_M") if r["change_pct"] == 0][0]
    assert snow_base["elasticity_resistance_kn"] > 0


def test_wheel_load_elasticity_of_load_mass(soils):
    # W_r ∝ (0.4·M_T + M_L + M_B): elasticity of W_r in M_L at 10 % = M_L / (0.4·M_T + M_L + M_B)
    m = Machine()
    rows = sensitivity_table(m, soils, BaseCondition(SAND), ["LOAD_MASS_KG"], values={"LOAD_MASS_KG": [9350.0]})
    r = [r for r in rows if r["value"] == 9350.0][0]
    expect = 8500.0 / (0.4 * 20467 + 8500 + 1753)  # 0.4616, linear → arc = point elasticity
    assert r["elasticity_wheel_load_kn"] == pytest.approx(expect)
    assert r["change_pct"] == pytest.approx(10.0)
    assert total_weight_kn(m.tare_mass_kg, 9350.0, m.bogie_mass_kg) > 0


@pytest.mark.parametrize(
    "name, kwargs, words",
    [
        ("INFLATION_PRESSURE_KPA", {"range_pct": 100}, "must stay > 0"),
        ("YOUNGS_MODULUS_KPA", {"range_pct": 150}, "must stay > 0"),
        ("MOISTURE_PCT", {"range_pct": 120}, "must not be negative"),
        ("TYRE_WIDTH_M", {"values": {"TYRE_WIDTH_M": [0.5, 2.0]}}, "makes the machine invalid"),
        ("FRICTION_ANGLE_DEG", {"values": {"FRICTION_ANGLE_DEG": [30, 95]}}, "below 90"),
        ("SLOPE_DEG", {"steps": 0}, "STEPS"),
    ],
)
def test_bad_ranges(soils, name, kwargs, words):
    with pytest.raises(SensitivityError) as err:
        sensitivity_table(Machine(), soils, BaseCondition(SAND), [name], **kwargs)
    assert words in str(err.value)


def test_unknown_soil_code(soils):
    with pytest.raises(SensitivityError, match="soil code 99 is not in the soil table") as err:
        sensitivity_table(Machine(), soils, BaseCondition(99), ["SLOPE_DEG"])
    assert err.value.parameter == "SOIL_CODE"


def test_invalid_sweep_values_left_out(soils):
    # 710 mm tyre, d = 1.31 m: −50 % gives d = 0.655 m < b → left out with a note; user values fail
    notes = []
    rows = sensitivity_table(Machine(), soils, BaseCondition(SAND), ["TYRE_DIAMETER_M"], notes=notes)
    values = [r["value"] for r in rows]
    assert min(values) > 0.71 and 1.31 in values and max(values) == pytest.approx(1.965)
    assert notes and "TYRE_DIAMETER_M = 0.655 left out" in notes[0]
    with pytest.raises(SensitivityError, match="VALUES: TYRE_DIAMETER_M = 0.6 makes the machine invalid"):
        sensitivity_table(Machine(), soils, BaseCondition(SAND), ["TYRE_DIAMETER_M"],
                          values={"TYRE_DIAMETER_M": [0.6]})


def test_parse_values_spec():
    spec = parse_values_spec("INFLATION_PRESSURE_KPA=200,300,400; slope_deg=-10,0,10")
    assert spec == {"INFLATION_PRESSURE_KPA": [200, 300, 400], "SLOPE_DEG": [-10, 0, 10]}
    for bad in ("PRESSURE=1,2", "INFLATION_PRESSURE_KPA", "SNOW_DEPTH_M=a,b", "SNOW_DEPTH_M="):
        with pytest.raises(SensitivityError):
            parse_values_spec(bad)


def test_base_row_is_the_real_machine_when_tyres_differ(soils):
    # JD 1270D-like harvester: front 0.71 × 1.14 m, rear 0.65 × 1.45 m. The base row of a
    # tyre sweep must be the machine itself, not one with both bogies set to the rear tyre.
    from terrain_mobility.model.machine_io import preset_machine

    machine = preset_machine("jd1270d")
    base = scenario_outputs(machine, soils, BaseCondition(SAND))
    rows = sensitivity_table(machine, soils, BaseCondition(SAND), ["TYRE_WIDTH_M", "TYRE_DIAMETER_M"])
    for name in ("TYRE_WIDTH_M", "TYRE_DIAMETER_M"):
        at_base = [r for r in _block(rows, name) if abs(r["change_pct"]) < 1e-9]
        assert len(at_base) == 1, name
        for key in ("resistance_kn", "safe_load_margin", "contact_pressure_kpa"):
            assert at_base[0][key] == pytest.approx(base[key], rel=1e-12), (name, key)
