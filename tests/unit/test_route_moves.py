"""One move model (model/route/moves.py, issue 11): the kernels' scalar form, the numpy form of
evaluate_moves and the sensitivity table's move_per_100m price every move alike."""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from terrain_mobility.model import route as R
from terrain_mobility.model.parameters import DEFAULTS
from terrain_mobility.model.route import _numba_kernels as nk
from terrain_mobility.model.route import moves as M
from terrain_mobility.model.sensitivity import move_per_100m

moves = st.fixed_dictionaries({
    "dz": st.floats(-25.0, 25.0),
    "h": st.floats(1.0, 30.0),
    "fa": st.floats(0.0, 900.0),
    "fb": st.floats(0.0, 900.0),
    "ka": st.floats(0.0, 4.0),
    "kb": st.floats(0.0, 4.0),
    "weight": st.floats(50.0, 400.0),
    "power": st.floats(20.0, 200.0),
    "vmax": st.floats(0.3, 3.0),
    "cost": st.sampled_from(["energy", "time"]),
    "state": st.sampled_from(["loaded", "empty"]),
})


def one_move_surface(m, **kw):
    """A 1 × 2 grid: the move E from (0, 0) to (0, 1) is the random move."""
    return R.prepare_surface(np.array([[0.0, m["dz"]]]), np.array([[m["fa"], m["fb"]]]), (m["h"], m["h"]),
                             weight_kn=m["weight"], net_power_kw=m["power"], max_speed_m_s=m["vmax"],
                             cost=m["cost"], disadvantage=np.array([[m["ka"], m["kb"]]]),
                             load_state=m.get("state", "loaded"), **kw)


def away_from_the_power_limit(m):
    """Skip moves within rounding of P/F = v_min (the two forms test it in different algebra)."""
    s = one_move_surface(m)
    f = R.evaluate_moves(s, [0], [0], [0])["force_kn"][0]
    assume(abs(m["power"] / f - DEFAULTS.min_speed_m_s) > 1e-9)


def scalar_cost(m, fn=M.move_cost_scalar):
    s = one_move_surface(m)
    k = max(DEFAULTS.disadvantage_min, 0.5 * (m["ka"] + m["kb"]))
    return fn(m["dz"], m["h"], 0.5 * (m["fa"] + m["fb"]), k, M.MoveCoefficients.of_surface(s).packed())


def same(a, b):
    return (math.isinf(a) and math.isinf(b)) or a == pytest.approx(b, rel=1e-9)


@settings(max_examples=200, deadline=None)
@given(moves)
def test_scalar_form_equals_evaluate_moves(m):
    away_from_the_power_limit(m)
    ref = float(R.evaluate_moves(one_move_surface(m), [0], [0], [0])["cost"][0])
    assert same(scalar_cost(m), ref)
    if nk.AVAILABLE:  # the compiled function the kernels inline
        assert same(scalar_cost(m, nk._move_cost), ref)


@settings(max_examples=200, deadline=None)
@given(moves)
def test_sensitivity_move_per_100m_is_the_route_move(m):
    """F of the table = energy / s of the route's move (k = 1), go = the power check."""
    m = dict(m, cost="energy", ka=1.0, kb=1.0)
    away_from_the_power_limit(m)
    alpha = math.degrees(math.atan2(m["dz"], m["h"]))
    table = move_per_100m(0.5 * (m["fa"] + m["fb"]), m["weight"], m["power"], alpha, m["vmax"],
                          load_state=m["state"])
    s_len = math.hypot(m["h"], m["dz"])
    cost = scalar_cost(m)
    assert bool(table["power_ok"]) == math.isfinite(cost)
    if math.isfinite(cost):
        assert float(table["force_kn"]) == pytest.approx(cost / s_len, rel=1e-9)
        assert float(table["cost_kj_per_100m"]) == pytest.approx(100.0 * cost / s_len, rel=1e-9)
    move = R.evaluate_moves(one_move_surface(m), [0], [0], [0])
    assert float(table["speed_m_s"]) == pytest.approx(float(move["speed_m_s"][0]), rel=1e-9)


@pytest.mark.skipif(not R.numba_available(), reason="numba not installed")
@settings(max_examples=60, deadline=None)
@given(moves)
def test_both_kernel_paths_price_the_move_as_evaluate_moves(m):
    """The table fill (bucket search) and the on-the-fly radix heap both cost the single move
    as the numpy move model does."""
    away_from_the_power_limit(m)
    s = one_move_surface(m, lateral_limit_deg=90.0)
    ref = float(R.evaluate_moves(s, [0], [0], [0])["cost"][0])
    for table in (True, False):
        acc = R.accumulate(s, [(0, 0)], targets=[(0, 1)], engine="numba", table=table)
        assert same(float(acc.cost[0, 1]), ref), table


def test_packed_order_is_the_index_constants():
    names = [n for n in dir(M) if n.startswith("I_")]
    idx = sorted(getattr(M, n) for n in names)
    assert idx == list(range(M.N_PACKED))
    c = M.MoveCoefficients(weight_kn=301.0, net_power_kw=74.8, f_min_kn=4.5, max_speed_m_s=1.2, time_cost=True)
    p = c.packed()
    assert p.shape == (M.N_PACKED,) and p.dtype == np.float64
    assert p[M.I_WEIGHT_KN] == 301.0 and p[M.I_F_MIN_KN] == 4.5
    assert p[M.I_INV_MAX_SPEED] == pytest.approx(1 / 1.2) and p[M.I_INV_NET_POWER] == pytest.approx(1 / 74.8)
    assert p[M.I_MAX_FORCE_KN] == pytest.approx(74.8 / DEFAULTS.min_speed_m_s) and p[M.I_TIME_COST] == 1.0
    assert p[M.I_SLOPE_ZERO_DEG] == DEFAULTS.slope_zero_deg
    assert p[M.I_TAN_EXPULSIVE] == pytest.approx(math.tan(math.radians(DEFAULTS.slope_max_expulsive_deg)))
    assert p[M.I_TAN_STEEP] == pytest.approx(math.tan(math.radians(DEFAULTS.slope_steep_deg)))
    assert p[M.I_DISADVANTAGE_MIN] == DEFAULTS.disadvantage_min


def test_driving_speed_falls_with_grade_and_resistance_and_loaded_is_slower():
    """The driving-speed model: v_0 on level firm ground, slower uphill and downhill and on
    softer ground (ρ = F̄_b/W above ρ_0), loaded slower than empty (docs/model.md)."""
    p = DEFAULTS
    for state, v0 in (("loaded", p.speed_loaded_m_s), ("empty", p.speed_empty_m_s)):
        c = M.MoveCoefficients(weight_kn=300.0, net_power_kw=75.0, f_min_kn=4.5, max_speed_m_s=5.0,
                               time_cost=True, load_state=state)
        grades = np.array([-0.3, -0.1, 0.0, 0.1, 0.3])
        v = c.terrain_speed(grades, 10.0)          # ρ = 0.033 < ρ_0: firm
        assert v[2] == pytest.approx(v0)
        assert v[0] < v[1] < v[2] and v[4] < v[3] < v[2]
        soft = c.terrain_speed(0.0, np.array([24.0, 30.0, 60.0]))
        assert v0 > soft[0] > soft[1] > soft[2]
        # the scalar form (numba kernels) computes the same function
        packed = c.packed()
        scalar = M.terrain_speed_m_s(0.1, 30.0 * packed[M.I_INV_WEIGHT_KN], packed[M.I_BASE_SPEED],
                                     packed[M.I_SPEED_UPHILL], packed[M.I_SPEED_DOWNHILL],
                                     packed[M.I_SPEED_RESISTANCE], packed[M.I_SPEED_FREE_RHO])
        assert scalar == pytest.approx(float(c.terrain_speed(0.1, 30.0)), rel=1e-15)
    loaded = M.MoveCoefficients(300.0, 75.0, 4.5, 5.0, True, load_state="loaded")
    empty = M.MoveCoefficients(300.0, 75.0, 4.5, 5.0, True, load_state="empty")
    g = np.linspace(-0.4, 0.4, 9)
    assert np.all(loaded.terrain_speed(g, 40.0) < empty.terrain_speed(g, 40.0))


@pytest.mark.parametrize("nb", [8, 16])
@pytest.mark.parametrize("cost", ["energy", "time"])
@pytest.mark.parametrize("lateral", [12.0, 90.0])
def test_grid_costs_of_the_scipy_graph_are_evaluate_moves_bit_for_bit(nb, cost, lateral):
    """move_cost_grid (shifted slices, the scipy engine's graph) = evaluate_moves' cost (gathers) exactly,
    edges, blocked cells, crossed cells and the disadvantage included."""
    rng = np.random.default_rng(5)
    z = np.cumsum(rng.normal(0, 1.5, (23, 19)), axis=1)
    z[7, 7] = np.nan
    fb = rng.uniform(2.0, 80.0, z.shape)
    fb[3:12, 9] = np.inf
    k = rng.uniform(1.0, 2.0, z.shape)
    k[15, 2:6] = np.inf
    s = R.prepare_surface(z, fb, (7.5, 10.0), weight_kn=300.0, net_power_kw=75.0, neighbours=nb, cost=cost,
                          lateral_limit_deg=lateral, disadvantage=k)
    rr, cc = np.divmod(np.arange(z.size), z.shape[1])
    for d in range(nb):
        ref = R.evaluate_moves(s, rr, cc, d)["cost"].reshape(z.shape)
        got = M.move_cost_grid(s, d, block_rows=5)
        np.testing.assert_array_equal(got, ref)
        assert np.isinf(got).any() and np.isfinite(got).any()
