"""The combining function horizontal_resistance (model/terrain.py)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from terrain_mobility.model import reasons
from terrain_mobility.model.machine import Machine
from terrain_mobility.model.soil import COLUMNS, load_soil_table
from terrain_mobility.model.terrain import (
    CellConditions,
    disadvantage_coeff,
    horizontal_resistance,
    is_forbidden,
)

W_TOTAL = 301.3632  # Machine(): (20467 + 8500 + 1753)·9.81/1000 kN
F_MIN = 0.015 * W_TOTAL  # 4.520448 kN
SAND, LEAN_CLAY, PEAT = 3, 8, 14


@pytest.fixture(scope="module")
def soils():
    return load_soil_table()


def run(soils, machine=None, **kw):
    kw.setdefault("soil_code", np.array([[SAND]]))
    return horizontal_resistance(machine or Machine(), CellConditions(**kw), soils)


def test_default_machine_on_sand_by_hand(soils):
    r = run(soils)
    # front: z = 0.0021028 m, R = 35.4528 m, μ = 0.0454458 (test_rolling)
    # rear:  q_r = 170.0949 kPa, z = 170.0949·0.71/45000 = 0.0026837 m, R = 41.0253 m,
    #        μ = 0.04 + √(0.0026837/82.0506) = 0.0457191
    assert r.rolling_coeff_front[0, 0] == pytest.approx(0.0454458143, rel=1e-8)
    assert r.rolling_coeff_rear[0, 0] == pytest.approx(0.0457191000, rel=1e-8)
    assert r.sinkage_rear_m[0, 0] == pytest.approx(0.00268371893, rel=1e-8)
    # safe loads eq 3.11: front 49.374 kN (test_soil); rear 0.265873·0.6·16.65·0.290912·81.5512 = 63.013 kN
    assert r.safe_load_front_kn[0, 0] == pytest.approx(49.374361, rel=1e-6)
    assert r.safe_load_rear_kn[0, 0] == pytest.approx(63.013260, rel=1e-6)
    # F_R = 4·0.0454458·30.11719 + 4·0.0457191·45.22361 = 5.47477 + 8.27036 = 13.74513 kN
    assert r.resistance_kn[0, 0] == pytest.approx(13.745132, rel=1e-6)
    assert r.friction[0, 0] == pytest.approx(13.745132 / F_MIN, rel=1e-6)  # 3.0407
    assert r.reason[0, 0] == reasons.GO and r.reason.dtype == np.uint16
    assert not r.chains_needed[0, 0] and r.disadvantage[0, 0] == 1.0


def test_snow_and_obstacles_add(soils):
    base = run(soils).resistance_kn[0, 0]
    r = run(soils, snow_depth_m=0.3, obstacle_m_per_m=0.1)
    # + 35·0.3 = 10.5 kN (per machine) + 0.3·0.1·301.3632 = 9.0409 kN
    assert r.resistance_kn[0, 0] == pytest.approx(base + 10.5 + 9.040896, rel=1e-9)
    r = run(soils, snow_depth_m=0.3, snow_high_density=True)
    assert r.resistance_kn[0, 0] == pytest.approx(base + 18.0, rel=1e-9)


def test_deeper_snow_more_resistance_and_limits(soils):
    h = np.array([[0.0, 0.1, 0.2, 0.3, 0.39, 0.5, 0.66]])
    r = run(soils, soil_code=SAND, snow_depth_m=h)
    f = r.resistance_kn[0, :5]
    assert np.all(np.diff(f) > 0)
    assert list(r.reason[0, 5:]) == [reasons.SNOW_DEPTH] * 2
    assert list(r.chains_needed[0]) == [False] * 5 + [True, False]
    r = run(soils, soil_code=SAND, snow_depth_m=h, chains=True)
    assert r.reason[0, 5] == 0 and r.reason[0, 6] == reasons.SNOW_DEPTH


def test_bearing_capacity_and_moisture(soils):
    # lean clay at natural moisture 52.5 % > liquid limit 40 %: τ = c = 25 kPa,
    # front safe load 40.0125 kN > 30.117;
    # rear π·0.290912²·1.3·25·5·(1 + 0.2·0.374469/0.71) = 0.265873·32.5·5.527462 = 47.7617 kN > 45.224
    r = run(soils, soil_code=np.array([[LEAN_CLAY]]))
    assert r.safe_load_front_kn[0, 0] == pytest.approx(40.012481, rel=1e-6)
    assert r.safe_load_rear_kn[0, 0] == pytest.approx(47.761716, rel=1e-6)
    assert r.reason[0, 0] == 0
    w = np.array([[0.0, 10.0, 20.0, 30.0, 40.0, np.nan]])
    r = run(soils, soil_code=LEAN_CLAY, moisture_pct=w)
    assert np.all(np.diff(r.safe_load_front_kn[0, :5]) < 0)  # wetter → weaker
    assert r.safe_load_front_kn[0, 5] == pytest.approx(40.012481, rel=1e-6)  # NaN → natural moisture
    # frictional soils: moisture does not change φ (§3.2.4), but a water content at saturation (sand:
    # w_sat 30.0 %, so 50 % counts as saturated) makes γ buoyant: 49.374361·(16.65 − 9.81)/16.65 = 20.2835 kN;
    # dry (0 %) keeps γ (docs/model.md "Moisture, E and the water table")
    r = run(soils, soil_code=SAND, moisture_pct=np.array([[0.0, 15.0, 50.0]]))
    assert r.safe_load_front_kn[0, 0] == r.safe_load_front_kn[0, 1] == pytest.approx(49.374361, rel=1e-6)
    assert r.safe_load_front_kn[0, 2] == pytest.approx(20.283521, rel=1e-6)
    # unfrozen peat (c = 10): 0.2259715·1.3·10·5.448267 = 16.005 kN < 30.117 → no-go
    r = run(soils, soil_code=np.array([[PEAT]]))
    assert r.safe_load_front_kn[0, 0] == pytest.approx(16.004992, rel=1e-6)
    assert r.reason[0, 0] & reasons.BEARING_CAPACITY and np.isinf(r.resistance_kn[0, 0])


def test_frost_carries_and_rolls_at_0_06(soils):
    d = np.array([[0.0, 0.05, 0.1, 0.2, 0.4, 0.8]])
    r = run(soils, soil_code=PEAT, frost_depth_m=d)
    assert np.all(np.diff(r.safe_load_front_kn[0]) > 0)  # deeper frost → higher safe load
    # 20 cm of frozen peat: front 56.289 kN (test_frost), rear 61.259 kN → go
    assert r.safe_load_front_kn[0, 3] == pytest.approx(56.28901, rel=1e-6)
    assert r.safe_load_rear_kn[0, 3] == pytest.approx(61.259009, rel=1e-6)
    assert r.reason[0, 3] == 0
    # F_R = 0.06·(4·30.11719 + 4·45.22361) = 0.06·301.3632 = 18.0818 kN
    assert r.resistance_kn[0, 3] == pytest.approx(0.06 * W_TOTAL, rel=1e-9)
    assert r.rolling_coeff_rear[0, 3] == pytest.approx(0.06) and r.sinkage_front_m[0, 3] == 0.0


def test_water_cells_use_ice(soils):
    codes = np.array([[-9999, -9999, -9999, -9999]])
    r = run(
        soils,
        soil_code=codes,
        water=True,
        ice_blue_cm=np.array([[80.0, 70.0, 80.0, 0.0]]),
        air_temp_c=np.array([[-5.0, -5.0, 5.0, -5.0]]),
    )
    # 80 cm carries 31 t ≥ 30.72 t; 70 cm 23 t < 30.72; +5 °C stop; no ice
    assert list(r.reason[0]) == [0, reasons.ICE, reasons.ICE, reasons.ICE]
    # μ_R = 0.015 for every wheel: F_b = 0.015·W = F_min → friction exactly 1
    assert r.resistance_kn[0, 0] == pytest.approx(F_MIN, rel=1e-12)
    assert r.friction[0, 0] == pytest.approx(1.0, rel=1e-12)
    assert r.rolling_coeff_front[0, 0] == 0.015 and np.isposinf(r.safe_load_front_kn[0, 0])


def test_nodata_unknown_codes_and_forbidden(soils):
    r = run(soils, soil_code=np.array([[SAND, -1]]), nodata=np.array([[False, True]]))
    assert list(r.reason[0]) == [0, reasons.NODATA] and np.isinf(r.resistance_kn[0, 1])
    with pytest.raises(ValueError, match="99, 123"):
        run(soils, soil_code=np.array([[SAND, 99, 123, 99]]))
    r = run(soils, soil_code=np.array([[SAND, np.nan]]))  # float codes with NaN → nodata
    assert list(r.reason[0]) == [0, reasons.NODATA]
    dis = np.array([[1.0, 0.0, 2.5, np.inf]])
    r = run(soils, soil_code=SAND, disadvantage=dis)
    assert list(r.disadvantage[0]) == [1.0, 0.1, 2.5, np.inf]
    assert list(r.reason[0]) == [0, 0, 0, reasons.FORBIDDEN]
    # the coefficient is not folded into F_b (seed-notes 8)
    assert r.resistance_kn[0, 2] == r.resistance_kn[0, 0]
    assert is_forbidden(np.inf) and not is_forbidden(1e9)
    assert disadvantage_coeff(np.nan) == np.inf


def test_obstacle_power_and_sinkage_flags(soils, tmp_path):
    r = run(soils, obstacle_height_m=np.array([[0.6, 0.7]]))
    assert list(r.reason[0]) == [0, reasons.OBSTACLE]
    # Σh/d = 10 m/m: F_O = 0.3·10·301.36 = 904 kN > P_net/0.1 = 74.8/0.1 = 748 kN → POWER
    r = run(soils, obstacle_m_per_m=np.array([[8.0, 10.0]]))
    assert list(r.reason[0]) == [0, reasons.POWER]
    # E = 10 kPa: z = 133.28·0.71/10 = 9.46 m ≥ wheel radius → SINKAGE, inf, no NaN
    p = tmp_path / "soft.csv"
    p.write_text(",".join(COLUMNS) + "\n1,soup,organic,,500,10,10,,800,0.6,0.9\n", encoding="utf-8")
    r = run(load_soil_table(p), soil_code=np.array([[1]]))
    assert r.reason[0, 0] == reasons.SINKAGE
    assert np.isposinf(r.rolling_coeff_front[0, 0]) and np.isposinf(r.resistance_kn[0, 0])


def test_each_axle_uses_its_own_wheel_load(soils):
    # an unloaded machine: rear load (0.4·M_T + M_B)·g/4 ; front unchanged
    loaded = run(soils)
    empty = run(soils, machine=Machine(load_mass_kg=0.0))
    assert empty.safe_load_front_kn[0, 0] == loaded.safe_load_front_kn[0, 0]
    assert empty.sinkage_rear_m[0, 0] < loaded.sinkage_rear_m[0, 0]
    assert empty.resistance_kn[0, 0] < loaded.resistance_kn[0, 0]


def test_higher_inflation_pressure_smaller_footprint_sinks_more(soils):
    p = [150.0, 300.0, 450.0]
    z = [
        run(soils, machine=Machine(inflation_pressure_front_kpa=x)).sinkage_front_m[0, 0] for x in p
    ]
    assert z[0] < z[1] < z[2]


@settings(max_examples=150, deadline=None)
@given(
    code=st.integers(1, 17),
    moisture=st.one_of(st.just(float("nan")), st.floats(0, 1200)),
    snow=st.floats(0, 2.0),
    high=st.booleans(),
    chains=st.booleans(),
    frost=st.floats(0, 3.0),
    water=st.booleans(),
    blue=st.floats(0, 200),
    snow_ice=st.floats(0, 100),
    thaw=st.floats(0, 30),
    temp=st.floats(-40, 20),
    obst=st.floats(0, 5),
    height=st.floats(0, 2),
    dis=st.one_of(st.floats(0, 1e6), st.just(float("inf"))),
    pressure=st.floats(80, 800),
    load=st.floats(0, 20000),
)
def test_no_nan_for_valid_inputs(
    soils, code, moisture, snow, high, chains, frost, water, blue, snow_ice, thaw, temp, obst, height, dis,
    pressure, load,
):  # fmt: skip
    p = pressure
    m = Machine(load_mass_kg=load, inflation_pressure_front_kpa=p, inflation_pressure_rear_kpa=p)
    cond = CellConditions(
        soil_code=np.array([[code, code]]), moisture_pct=moisture, snow_depth_m=snow, snow_high_density=high,
        chains=chains, frost_depth_m=frost, water=np.array([[water, False]]), ice_blue_cm=blue,
        ice_snow_cm=snow_ice, thaw_days=thaw, air_temp_c=temp, obstacle_m_per_m=obst,
        obstacle_height_m=height, disadvantage=dis,
    )  # fmt: skip
    r = horizontal_resistance(m, cond, soils)
    for name in ("resistance_kn", "friction", "disadvantage", "rolling_coeff_front", "rolling_coeff_rear",
                 "sinkage_front_m", "sinkage_rear_m", "safe_load_front_kn", "safe_load_rear_kn"):  # fmt: skip
        a = getattr(r, name)
        assert a.shape == (1, 2) and not np.any(np.isnan(a)), name
    go = r.reason == 0
    assert np.all(np.isfinite(r.resistance_kn[go])) and np.all(r.resistance_kn[go] > 0)
    assert np.all(np.isposinf(r.resistance_kn[~go]))
    assert np.all(r.friction[go] >= 1.0 - 1e-12)  # nothing is cheaper than a paved road
