"""model/ensemble.py: known answers of the risk ensemble (issue 14)."""

import numpy as np
import pytest

from terrain_mobility.model import ensemble, reasons
from terrain_mobility.model.ensemble import Spread, member_soils, risk_of_cells, standard_normals, summarise
from terrain_mobility.model.machine import Machine, axle_geometry
from terrain_mobility.model.parameters import DEFAULTS
from terrain_mobility.model.soil import load_soil_table
from terrain_mobility.model.terrain import CellConditions, horizontal_resistance

HEADER = ("code,name,kind,friction_angle_deg,cohesion_kpa,unit_weight_kn_m3,youngs_modulus_kpa,liquid_limit_pct,"
          "natural_moisture_pct,stefan_k,tan_beta,friction_angle_deg_min,friction_angle_deg_max")


def _table(tmp_path, *rows):
    p = tmp_path / "soils.csv"
    p.write_text("\n".join((HEADER,) + rows) + "\n", encoding="utf-8")
    return load_soil_table(p)


def phi_star(machine):
    """φ* of eq 3.11-3.12 with γ = 16 kN/m³: the friction angle at which the heavier-loaded axle's
    wheel load equals the safe wheel load π·r²·0.6·γ·r·Nγ(φ); the real root of the cubic in 20-40°."""
    need = max(axle_geometry(machine, w)["wheel_load_kn"] / (np.pi * axle_geometry(machine, w)["contact_radius_m"] ** 3
                                                             * 0.6 * 16.0) for w in ("front", "rear"))
    c3, c2, c1, c0 = DEFAULTS.n_gamma_coeffs
    roots = np.roots([c3, c2, c1, c0 - need])
    real = [r.real for r in roots if abs(r.imag) < 1e-9 and 20 <= r.real <= 40]
    assert len(real) == 1
    return real[0]


def test_soil_draws_are_uniform_in_the_range_per_member_and_class():
    soils = load_soil_table()
    st = member_soils(soils, 400, seed=3)
    k = len(soils)
    phi = st.columns["friction_angle_deg"].reshape(400, k)
    sand = list(soils.codes).index(3)
    assert phi[:, sand].min() >= 29.0 and phi[:, sand].max() <= 45.0
    assert phi[:, sand].mean() == pytest.approx(37.0, abs=0.8)  # uniform 29-45: mean 37, sd 4.6/√400
    boulder = list(soils.codes).index(1)
    assert np.all(phi[:, boulder] == 42.0)  # no range: the value in every member
    stefan = st.columns["stefan_k"].reshape(400, k)
    assert np.all(stefan == soils.columns["stefan_k"])
    # each member carries the table's ranges (E moves with the water content within them)
    lo, hi = st.column_range("youngs_modulus_kpa")
    assert np.all(lo.reshape(400, k) == soils.column_range("youngs_modulus_kpa")[0])
    youngs = st.columns["youngs_modulus_kpa"].reshape(400, k)
    assert np.all((lo.reshape(400, k) <= youngs) & (youngs <= hi.reshape(400, k)))
    same = member_soils(soils, 400, seed=3, soil_spread=False)
    assert np.array_equal(same.columns["friction_angle_deg"].reshape(400, k)[7], soils.columns["friction_angle_deg"],
                          equal_nan=True)


def test_normals_are_standard_and_independent_of_the_window():
    z = standard_normals(7, 1, 0, 0, 200001)
    assert abs(z.mean()) < 0.01 and z.std() == pytest.approx(1.0, abs=0.01)
    assert np.corrcoef(z[:-1], z[1:])[0, 1] == pytest.approx(0.0, abs=0.01)  # neighbouring cells independent
    for start, n in ((0, 5), (1, 4), (12345, 777), (99999, 2)):
        assert np.array_equal(standard_normals(7, 1, 0, start, n), z[start:start + n])
    both = standard_normals(7, 1, np.arange(3), 10, 20)  # members at once = one by one
    assert np.array_equal(both[0], z[10:30]) and np.array_equal(both[2], standard_normals(7, 1, 2, 10, 20))
    assert not np.array_equal(both[1], z[10:30])  # another member
    assert not np.array_equal(standard_normals(8, 1, 0, 0, 50), z[:50])  # another seed
    assert not np.array_equal(standard_normals(7, 2, 0, 0, 50), z[:50])  # another condition


def _cells(code, n, **kw):
    return CellConditions(soil_code=np.full(n, code), **kw)


def test_no_spread_equals_the_cost_surface():
    soils = load_soil_table()
    rng = np.random.default_rng(0)
    n = 500
    codes = rng.choice(soils.codes, n)
    snow = rng.uniform(0, 0.6, n)
    frost = rng.uniform(0, 0.4, n)
    moisture = rng.uniform(0, 150, n)
    cond = CellConditions(soil_code=codes, snow_depth_m=snow, frost_depth_m=frost, moisture_pct=moisture)
    spread = Spread(members=5, seed=2, soil_spread=False, sd={"moisture_pct": 0.0})
    reason, res = risk_of_cells(Machine(), cond, soils, spread, 0)
    out = summarise(reason, res)
    det = horizontal_resistance(Machine(), CellConditions(soil_code=codes[None], snow_depth_m=snow[None],
                                                          frost_depth_m=frost[None], moisture_pct=moisture[None]),
                                soils)
    nogo = det.reason[0] != 0
    assert 0 < nogo.sum() < n
    assert set(np.unique(out.p_nogo)) <= {0.0, 1.0}
    assert np.array_equal(out.p_nogo == 1.0, nogo)
    assert np.array_equal(out.resistance_p50_kn[~nogo], det.resistance_kn[0][~nogo])
    assert np.array_equal(out.resistance_p90_kn[~nogo], det.resistance_kn[0][~nogo])
    assert np.isnan(out.resistance_p50_kn[nogo]).all()
    assert np.all((det.reason[0][nogo] & out.reason_mode[nogo]) != 0)  # the mode is one of the cell's bits
    assert np.all(out.reason_mode[~nogo] == 0)


def test_p_nogo_of_phi_uniform_across_the_threshold(tmp_path):
    machine = Machine()
    star = phi_star(machine)
    lo, hi = star - 3.0, star + 1.0
    soils = _table(tmp_path, f"1,test sand,frictional,{star - 1:.6f},,16,45000,,15,1.159,1.0,{lo:.6f},{hi:.6f}")
    # one class: one draw per member; P(φ < φ*) = (φ* − φ_min) / (φ_max − φ_min) = 0.75
    m = 4000
    reason, res = risk_of_cells(machine, _cells(1, 3), soils, Spread(members=m, seed=11), 0)
    p = summarise(reason, res).p_nogo
    assert np.all(p == p[0])  # cells of one soil agree within a member
    expected = (star - lo) / (hi - lo)
    assert p[0] == pytest.approx(expected, abs=3 * np.sqrt(expected * (1 - expected) / m))
    assert set(np.unique(reason[reason != 0])) == {reasons.BEARING_CAPACITY}


def test_p_nogo_rises_with_the_mean_moisture():
    soils = load_soil_table()
    clayey_silt = 7  # no-go between 30 and 40 % water content for Machine()
    ps = []
    for w in (10.0, 20.0, 30.0, 35.0, 38.0, 40.0, 45.0, 60.0):
        cond = _cells(clayey_silt, 200, moisture_pct=np.full(200, w))
        reason, res = risk_of_cells(Machine(), cond, soils, Spread(members=50, seed=5, sd={"moisture_pct": 8.0}), 0)
        ps.append(summarise(reason, res).p_nogo.mean())
    assert all(a <= b for a, b in zip(ps, ps[1:])), ps
    assert ps[0] < 0.5 < ps[-1], ps


def test_ensemble_band_feeds_member_mod_b():
    soils = load_soil_table()
    # 2 bands: no frost (sand passes) and deep snow (no-go); 4 members → bands 0, 1, 0, 1
    snow = np.array([[0.0, 0.0], [2.0, 2.0]])
    reason, _ = risk_of_cells(Machine(), _cells(3, 2, snow_depth_m=snow), soils,
                              Spread(members=4, seed=1, soil_spread=False), 0)
    assert (reason[[1, 3]] & reasons.SNOW_DEPTH).all() and not reason[[0, 2]].any()


def test_errors_are_truncated_at_zero():
    cond = {"frost_depth_m": np.zeros(1000)}
    stacked = member_soils(load_soil_table(), 3, 1)
    row = np.zeros((3, 1000), np.intp)
    v = ensemble.member_conditions(cond, Spread(members=3, seed=1, sd={"frost_depth_m": 0.2}), stacked, row, 0)
    assert v["frost_depth_m"].min() == 0.0
    assert 0.4 < np.mean(v["frost_depth_m"] == 0.0) < 0.6  # half the errors are negative


def test_summary_quantiles_by_hand():
    reason = np.array([[0], [0], [0], [2], [0]], np.uint16)
    res = np.array([[1.0], [4.0], [2.0], [np.inf], [3.0]])
    out = summarise(reason, res)
    assert out.p_nogo[0] == 0.2
    assert out.resistance_p50_kn[0] == 2.5  # passable 1, 2, 3, 4: median 2.5
    assert out.resistance_p90_kn[0] == pytest.approx(3.7)  # position 0.9·3 = 2.7 → 3 + 0.7
    assert out.reason_mode[0] == reasons.BEARING_CAPACITY
