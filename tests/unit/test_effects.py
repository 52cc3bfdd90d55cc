"""Each effect of model/effects/ alone, with the hand-checked numbers of the paper's equations.

W_total = 301.3632 kN for Machine() ((20467 + 8500 + 1753)·9.81/1000); the wheel loads are
30.11719 kN (front, 4 wheels) and 45.22361 kN (rear, 4 wheels); clearance 0.65 m; d = 1.31 m.
"""

from dataclasses import fields

import numpy as np
import pytest

from terrain_mobility.model import reasons
from terrain_mobility.model.effects import (
    EFFECTS,
    EffectResult,
    bearing,
    disadvantage,
    frost,
    ice,
    obstacle,
    prepare_block,
    rolling,
    snow,
)
from terrain_mobility.model.machine import Machine
from terrain_mobility.model.parameters import DEFAULTS
from terrain_mobility.model.soil import COLUMNS, load_soil_table
from terrain_mobility.model.terrain import CellConditions, horizontal_resistance

W_TOTAL = 301.3632
SAND, LEAN_CLAY, PEAT = 3, 8, 14


@pytest.fixture(scope="module")
def soils():
    return load_soil_table()


def block(soils, machine=None, **kw):
    """The prepared block of CellConditions(**kw) (default: one sand cell)."""
    kw.setdefault("soil_code", np.array([[SAND]]))
    cond = CellConditions(**kw)
    raw = {f.name: np.asarray(getattr(cond, f.name)) for f in fields(cond)}
    shape = np.broadcast_shapes(*(a.shape for a in raw.values()))
    return prepare_block(machine or Machine(), raw, shape, soils, DEFAULTS)


def bits(res, shape):
    return np.broadcast_to(np.asarray(res.reason, np.uint16), shape)


# --- rolling, eq 3.17-3.20 -----------------------------------------------------------------------
def test_rolling_on_sand_by_hand(soils):
    r = rolling.evaluate(block(soils))
    # front z = 0.0021028 m, R = 35.4528 m, μ = 0.0454458; rear z = 170.0949·0.71/45000 = 0.0026837 m,
    # μ = 0.04 + √(0.0026837/82.0506) = 0.0457191; F_R = 4·0.0454458·30.11719 + 4·0.0457191·45.22361
    assert r.diagnostics["rolling_coeff_front"][0, 0] == pytest.approx(0.0454458143, rel=1e-8)
    assert r.diagnostics["rolling_coeff_rear"][0, 0] == pytest.approx(0.0457191000, rel=1e-8)
    assert r.diagnostics["sinkage_rear_m"][0, 0] == pytest.approx(0.00268371893, rel=1e-8)
    assert r.resistance_kn[0, 0] == pytest.approx(13.745132, rel=1e-6)
    assert bits(r, (1, 1))[0, 0] == 0


def test_rolling_frozen_ice_and_nodata_grounds(soils):
    b = block(soils, soil_code=np.array([[PEAT, -9999, SAND, SAND]]), frost_depth_m=np.array([[0.2, 0, 0, 0.2]]),
              water=np.array([[False, True, False, False]]), nodata=np.array([[False, False, True, True]]))
    r = rolling.evaluate(b)
    # frozen: 0.04 + 0.02 (§3.2.5.2); ice: 0.015 (§3.2.6); nodata: μ at z = 0 (0.04) in F_b, NaN shown
    assert r.resistance_kn[0] == pytest.approx([0.06 * W_TOTAL, 0.015 * W_TOTAL, 0.04 * W_TOTAL, 0.06 * W_TOTAL])
    assert r.diagnostics["rolling_coeff_front"][0, :2] == pytest.approx([0.06, 0.015])
    assert list(r.diagnostics["sinkage_front_m"][0, :2]) == [0.0, 0.0]
    assert np.isnan(r.diagnostics["rolling_coeff_rear"][0, 2:]).all()


def test_rolling_sinkage_beyond_the_wheel(tmp_path):
    # E = 10 kPa: z = 133.28·0.71/10 = 9.46 m ≥ wheel radius → SINKAGE, μ = inf (no NaN)
    p = tmp_path / "soft.csv"
    p.write_text(",".join(COLUMNS) + "\n1,soup,organic,,500,10,10,,800,0.6,0.9\n", encoding="utf-8")
    r = rolling.evaluate(block(load_soil_table(p), soil_code=np.array([[1]])))
    assert bits(r, (1, 1))[0, 0] == reasons.SINKAGE
    assert np.isposinf(r.diagnostics["rolling_coeff_front"][0, 0]) and np.isposinf(r.resistance_kn[0, 0])


# --- bearing capacity of unfrozen soil, eq 3.10-3.16, 3.21 ---------------------------------------
def test_bearing_frictional_and_cohesive_by_hand(soils):
    r = bearing.evaluate(block(soils, soil_code=np.array([[SAND, LEAN_CLAY, PEAT]])))
    # sand eq 3.11: front 49.374 kN, rear 0.265873·0.6·16.65·0.290912·81.5512 = 63.013 kN
    # lean clay above its liquid limit (52.5 > 40 %): τ = c = 25 kPa, 40.0125 / 47.7617 kN (eq 3.15)
    # peat c = 10: 0.2259715·1.3·10·5.448267 = 16.005 kN < 30.117 → BEARING_CAPACITY
    assert r.diagnostics["safe_load_front_kn"][0] == pytest.approx([49.374361, 40.012481, 16.004992], rel=1e-6)
    assert r.diagnostics["safe_load_rear_kn"][0, :2] == pytest.approx([63.013260, 47.761716], rel=1e-6)
    assert list(bits(r, (1, 3))[0]) == [0, 0, reasons.BEARING_CAPACITY]


def test_bearing_moisture_raster_eq_3_21(soils):
    w = np.array([[0.0, 10.0, 20.0, 30.0, 40.0, np.nan]])
    r = bearing.evaluate(block(soils, soil_code=LEAN_CLAY, moisture_pct=w))
    safe = r.diagnostics["safe_load_front_kn"][0]
    assert np.all(np.diff(safe[:5]) < 0)  # wetter → weaker
    assert safe[4] == pytest.approx(40.012481, rel=1e-6)  # at the liquid limit θ = 0: τ = c
    assert safe[5] == pytest.approx(40.012481, rel=1e-6)  # NaN → the natural moisture
    # sand: θ stays 0 (§3.2.4) and dry sand keeps γ; at saturation (w_sat 30.0 %, 50 % is beyond it) the
    # water table at the surface makes γ buoyant: 49.374361·(16.65 − 9.81)/16.65 = 20.283521 kN
    r = bearing.evaluate(block(soils, soil_code=SAND, moisture_pct=np.array([[0.0, np.nan, 50.0]])))
    safe = r.diagnostics["safe_load_front_kn"][0]
    assert safe[0] == safe[1] == pytest.approx(49.374361, rel=1e-6)
    assert safe[2] == pytest.approx(20.283521, rel=1e-6)


SILTY_TILL, SANDY_TILL = 15, 17


def test_wet_fine_till_hollow_fails_where_coarse_till_carries(soils):
    # rear bogie r = 0.290912 m (rounded: 1e-5), π r² = 0.265873 m², W = 45.2236 kN; eq 3.11 π r²·0.6·γ·r·Nγ:
    # silty till φ 32° (Nγ 56.624): dry γ 19.15 → 50.3217 kN (go), saturated γ 19.15 − 9.81 = 9.34 → 24.5433 kN
    # (no-go); sandy till φ 37.5° (Nγ 152.996): saturated γ 9.84 → 69.8652 kN (go)
    till = np.array([[SILTY_TILL, SILTY_TILL, SANDY_TILL]])
    w = np.array([[22.5, 30.0, 30.0]])  # silty till natural, and both tills beyond saturation (25.0 %, 18.4 %)
    r = bearing.evaluate(block(soils, soil_code=till, moisture_pct=w))
    np.testing.assert_allclose(r.diagnostics["safe_load_rear_kn"][0], [50.321706, 24.543328, 69.865168], rtol=1e-5)
    assert list(bits(r, (1, 3))[0]) == [0, reasons.BEARING_CAPACITY, 0]
    # half way from natural to saturated (s = 0.5): γ = 19.15 − 0.5·9.81 = 14.245 → 37.4325 kN, no-go too
    w_half = 22.5 + 0.5 * (25.017415 - 22.5)
    r = bearing.evaluate(block(soils, soil_code=np.array([[SILTY_TILL]]), moisture_pct=np.array([[w_half]])))
    assert r.diagnostics["safe_load_rear_kn"][0, 0] == pytest.approx(50.321706 * 14.245 / 19.15, rel=1e-5)
    # the same as a constant: one value per soil row
    r = bearing.evaluate(block(soils, soil_code=till, moisture_pct=30.0))
    np.testing.assert_allclose(r.diagnostics["safe_load_rear_kn"][0, 1:], [24.543328, 69.865168], rtol=1e-5)


def test_rolling_on_wet_and_dry_sand_by_hand(soils):
    # sand E 45000 kPa in 10000–80000 (table 3.5), natural 15 %, saturated 30.020908 %: half way wet (s = 0.5)
    # E = 45000·(10000/45000)^0.5 = 21213.203 kPa, rear z = 170.0949·0.71/21213.203 = 0.0056930 m (eq 3.19);
    # half way dry (7.5 %, d = 0.5) E = √(45000·80000) = 60000 kPa, z = 0.0020128 m
    w = np.array([[15.0 + 0.5 * 15.020908, 7.5, 15.0]])
    r = rolling.evaluate(block(soils, soil_code=np.array([[SAND, SAND, SAND]]), moisture_pct=w))
    z = r.diagnostics["sinkage_rear_m"][0]
    np.testing.assert_allclose(z, [170.0949 * 0.71 / 21213.203, 170.0949 * 0.71 / 60000.0, 0.00268371893],
                               rtol=1e-5)
    mu = r.diagnostics["rolling_coeff_rear"][0]
    assert mu[0] > mu[2] > mu[1] and r.resistance_kn[0, 0] > r.resistance_kn[0, 2] > r.resistance_kn[0, 1]
    assert r.resistance_kn[0, 2] == pytest.approx(13.745132, rel=1e-6)  # natural: the table's E
    # a till has no range of E in the table: its rolling does not change with moisture
    r = rolling.evaluate(block(soils, soil_code=np.array([[SANDY_TILL, SANDY_TILL]]),
                               moisture_pct=np.array([[12.5, 18.0]])))
    assert r.resistance_kn[0, 0] == r.resistance_kn[0, 1]


def test_bearing_leaves_frozen_cells_to_frost_and_water_unlimited(soils):
    b = block(soils, soil_code=np.array([[PEAT, -9999]]), frost_depth_m=np.array([[0.2, 0.0]]),
              water=np.array([[False, True]]))
    r = bearing.evaluate(b)
    assert np.isnan(r.diagnostics["safe_load_front_kn"][0, 0])
    assert np.isposinf(r.diagnostics["safe_load_rear_kn"][0, 1]) and bits(r, (1, 2)).max() == 0


# --- frozen ground, eq 3.22-3.23 ---------------------------------------------------------------------
def test_frost_plate_on_peat_by_hand(soils):
    d = np.array([[0.0, 0.05, 0.1, 0.2, 0.4]])
    r = frost.evaluate(block(soils, soil_code=PEAT, frost_depth_m=d))
    assert list(r.cells) == [1, 2, 3, 4]  # from 5 cm on (frozen_min_depth_m)
    safe = r.diagnostics["safe_load_front_kn"]
    assert np.all(np.diff(safe) > 0)  # deeper frost → higher safe load
    # 20 cm: K = 3.211682, N_c' = 5.966148: 3.211682·0.2259715·1.3·10·5.966148 = 56.289 kN; rear 61.259 kN
    assert safe[2] == pytest.approx(56.28901, rel=1e-6)
    assert r.diagnostics["safe_load_rear_kn"][2] == pytest.approx(61.259009, rel=1e-6)
    want = np.where((30.11719 > safe) | (45.22361 > r.diagnostics["safe_load_rear_kn"]), reasons.BEARING_CAPACITY, 0)
    assert list(r.reason) == list(want) and r.reason[2] == 0


def test_frost_without_frozen_cells_adds_nothing(soils):
    r = frost.evaluate(block(soils, soil_code=PEAT, frost_depth_m=np.array([[0.0, 0.049, np.nan]])))
    assert r == EffectResult()


# --- ice, table 3.7 ----------------------------------------------------------------------------------
def test_ice_carries_the_machine_or_not(soils):
    b = block(soils, soil_code=np.array([[-9999] * 4 + [SAND]]), water=np.array([[True] * 4 + [False]]),
              ice_blue_cm=np.array([[80.0, 70.0, 80.0, 0.0, 0.0]]), air_temp_c=np.array([[-5.0, -5.0, 5.0, -5.0, 0.0]]))
    r = ice.evaluate(b)
    # 80 cm carries 31 t ≥ 30.72 t; 70 cm 23 t < 30.72 t; +5 °C stop; no ice; the land cell is not ice's
    assert list(r.cells) == [0, 1, 2, 3]
    assert list(r.reason) == [0, reasons.ICE, reasons.ICE, reasons.ICE]
    assert ice.evaluate(block(soils)) == EffectResult()


# --- snow, eq 3.5-3.6 and §3.2.1 ---------------------------------------------------------------------
def test_snow_resistance_limits_and_chains(soils):
    assert snow.evaluate(block(soils, snow_depth_m=0.3)).resistance_kn == pytest.approx(10.5)  # 35·0.3
    assert snow.evaluate(block(soils, snow_depth_m=0.3, snow_high_density=True)).resistance_kn == pytest.approx(18.0)
    h = np.array([[0.0, 0.1, 0.39, 0.5, 0.66, np.nan, -0.2]])
    r = snow.evaluate(block(soils, snow_depth_m=h))
    # d = 1.31 m: chains between 0.393 and 0.655 m; without chains > 0.393 m is no-go, with chains > 0.655 m
    assert list(r.diagnostics["chains_needed"][0]) == [False, False, False, True, False, False, False]
    assert list(r.reason[0]) == [0, 0, 0, reasons.SNOW_DEPTH, reasons.SNOW_DEPTH, 0, 0]
    assert r.resistance_kn[0, 5] == 0.0 and r.resistance_kn[0, 6] == 0.0  # NaN and negative count as 0
    r = snow.evaluate(block(soils, snow_depth_m=h, chains=True))
    assert list(r.reason[0]) == [0, 0, 0, 0, reasons.SNOW_DEPTH, 0, 0]


# --- obstacles, eq 3.4 -------------------------------------------------------------------------------
def test_obstacle_resistance_and_clearance(soils):
    r = obstacle.evaluate(block(soils, obstacle_m_per_m=np.array([[0.1, np.nan]]),
                                obstacle_height_m=np.array([[0.6, 0.7]])))
    assert r.resistance_kn[0, 0] == pytest.approx(0.3 * 0.1 * W_TOTAL, rel=1e-12)  # 9.0409 kN
    assert r.resistance_kn[0, 1] == 0.0
    assert list(r.reason[0]) == [0, reasons.OBSTACLE]  # 0.7 m > 0.65 m ground clearance
    assert obstacle.evaluate(block(soils, obstacle_height_m=np.nan)).reason == reasons.OBSTACLE


# --- coefficient of disadvantage, §3.1.3 -------------------------------------------------------------
def test_disadvantage_floor_forbidden_and_nodata(soils):
    r = disadvantage.evaluate(block(soils, disadvantage=np.array([[1.0, 0.0, 2.5, np.inf, np.nan]])))
    assert list(r.diagnostics["disadvantage"][0]) == [1.0, 0.1, 2.5, np.inf, np.inf]
    assert list(r.reason[0]) == [0, 0, 0, reasons.FORBIDDEN, 0]
    assert list(r.nodata[0]) == [False] * 4 + [True]
    assert r.resistance_kn == 0.0  # a cost multiplier, not a force (seed-notes 8)


# --- the combination ---------------------------------------------------------------------------------
def test_combination_sums_the_shares_and_adds_power_and_nodata(soils):
    assert {e.__name__.rsplit(".", 1)[1] for e in EFFECTS} == {
        "rolling", "bearing", "frost", "ice", "obstacle", "snow", "disadvantage"}
    kw = dict(soil_code=np.array([[SAND, SAND, SAND]]), snow_depth_m=0.3, obstacle_m_per_m=np.array([[0.1, 10.0, 0.1]]),
              disadvantage=np.array([[1.0, 1.0, np.nan]]))
    res = horizontal_resistance(Machine(), CellConditions(**kw), soils)
    b = block(soils, **kw)
    want = rolling.evaluate(b).resistance_kn + obstacle.evaluate(b).resistance_kn + snow.evaluate(b).resistance_kn
    assert res.resistance_kn[0, 0] == pytest.approx(want[0, 0], rel=1e-15)  # F_b = F_R + F_O + F_S
    # 10 m/m: F_O = 904 kN > P_net/0.1 m/s = 748 kN → POWER; NaN disadvantage → NODATA, diagnostics NaN
    assert list(res.reason[0]) == [0, reasons.POWER, reasons.NODATA]
    assert np.isnan(res.safe_load_front_kn[0, 2]) and np.isnan(res.rolling_coeff_rear[0, 2])
    assert np.isposinf(res.disadvantage[0, 2]) and not res.chains_needed[0, 2]


def test_combination_components_are_the_effects_shares(soils, monkeypatch):
    """components=True: rolling/obstacle/snow shares of F_b, summing to F_b on every go cell,
    the same by row chunks; the default returns None and the same F_b."""
    from terrain_mobility.model import terrain
    from terrain_mobility.model.effects import COMPONENTS

    rng = np.random.default_rng(3)
    shape = (7, 5)
    kw = dict(soil_code=rng.choice([SAND, LEAN_CLAY, PEAT], shape), snow_depth_m=rng.uniform(0, 0.5, shape),
              obstacle_m_per_m=rng.uniform(0, 0.3, shape), frost_depth_m=rng.choice([0.0, 0.4], shape))
    plain = horizontal_resistance(Machine(), CellConditions(**kw), soils)
    res = horizontal_resistance(Machine(), CellConditions(**kw), soils, components=True)
    assert plain.components is None and set(res.components) == set(COMPONENTS)
    np.testing.assert_array_equal(res.resistance_kn, plain.resistance_kn)
    b = block(soils, **kw)
    np.testing.assert_array_equal(res.components["obstacle_kn"], obstacle.evaluate(b).resistance_kn)
    np.testing.assert_array_equal(res.components["snow_kn"], snow.evaluate(b).resistance_kn)
    go = np.isfinite(res.resistance_kn)
    assert go.any()
    total = res.components["rolling_kn"] + res.components["obstacle_kn"] + res.components["snow_kn"]
    np.testing.assert_allclose(total[go], res.resistance_kn[go], rtol=1e-15)
    monkeypatch.setattr(terrain, "_CHUNK_CELLS", 5)  # one row per chunk
    chunked = horizontal_resistance(Machine(), CellConditions(**kw), soils, components=True)
    for name in COMPONENTS:
        np.testing.assert_array_equal(chunked.components[name], res.components[name])
