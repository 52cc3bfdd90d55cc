"""Route stretches (model/route/segments.py, issue 13 item 3): the sums add up to the route."""

import numpy as np
import pytest

from terrain_mobility.model import route as R

W, P = 300.0, 75.0  # kN, kW; F_min = 0.015·300 = 4.5 kN


def rough_dem(shape=(30, 40), seed=1, amp=0.6):
    rng = np.random.default_rng(seed)
    return np.cumsum(rng.normal(0, amp, shape), axis=1) + np.cumsum(rng.normal(0, amp, shape), axis=0)


def components(shape, seed=2):
    rng = np.random.default_rng(seed)
    return {"rolling_kn": rng.uniform(2.0, 12.0, shape), "obstacle_kn": rng.uniform(0.0, 6.0, shape) ** 2 / 6,
            "snow_kn": np.where(np.arange(shape[1]) > shape[1] // 2, rng.uniform(0, 15, shape), 0.0)}


def case(cost="energy", nb=16, seed=1):
    z = rough_dem(seed=seed)
    comp = components(z.shape)
    fb = comp["rolling_kn"] + comp["obstacle_kn"] + comp["snow_kn"]
    s = R.prepare_surface(z, fb, (10.0, 10.0), weight_kn=W, net_power_kw=P, neighbours=nb, cost=cost,
                          lateral_limit_deg=30.0)
    route = R.route_point_to_point(s, (2, 2), (27, 37))
    assert route.status == "ok"
    return s, route, comp


@pytest.mark.parametrize("cost", ["energy", "time"])
@pytest.mark.parametrize("min_length", [0.0, 50.0, 200.0])
def test_stretches_sum_to_the_route(cost, min_length):
    s, route, comp = case(cost)
    segs = R.route_segments(s, route.path, comp, min_length_m=min_length)
    assert segs and segs[0]["first_cell"] == 0 and segs[-1]["last_cell"] == len(route.path) - 1
    for a, b in zip(segs[:-1], segs[1:]):  # contiguous, in order
        assert a["last_cell"] == b["first_cell"] and a["to_m"] == b["from_m"]
    assert sum(g["energy_kj"] for g in segs) == pytest.approx(route.stats["energy_kj"], rel=1e-9)
    assert sum(g["time_s"] for g in segs) == pytest.approx(route.stats["time_s"], rel=1e-9)
    assert sum(g["length_m"] for g in segs) == pytest.approx(route.stats["length_m"], rel=1e-9)
    assert segs[-1]["to_m"] == pytest.approx(route.stats["length_m"], rel=1e-9)
    if len(segs) > 1:
        assert all(g["length_m"] >= min_length for g in segs)
    for g in segs:
        parts = g["f_slope_kn"] + g["f_rolling_kn"] + g["f_obstacle_kn"] + g["f_snow_kn"]
        assert parts == pytest.approx(g["f_slope_kn"] + g["f_terrain_kn"], rel=1e-9, abs=1e-9)
        if g["floor_share"] == 0.0:  # no floor: the forces add up to the total
            assert parts == pytest.approx(g["f_total_kn"], rel=1e-9)
        else:
            assert g["f_total_kn"] > parts
        assert g["f_total_kn"] * g["surface_length_m"] == pytest.approx(g["energy_kj"], rel=1e-12)
        assert g["speed_m_s"] == pytest.approx(g["surface_length_m"] / g["time_s"], rel=1e-12)
        assert g["dominant"] in R.FORCES
        assert g["nearest_limit"] in ("lateral", "power") and g["limit_margin"] <= 1.0


def test_floor_is_flagged_and_the_total_is_the_floor():
    """A steep downhill on easy ground: F_G + F̄_b < F_min, the total is F_min, the sum is below it."""
    z = -np.tile(np.arange(12.0) * 0.8, (3, 1))  # 0.8 m drop per 10 m cell: α ≈ −4.6°, F_G ≈ −23.9 kN
    comp = {"rolling_kn": np.full(z.shape, 4.0), "obstacle_kn": np.zeros(z.shape), "snow_kn": np.zeros(z.shape)}
    s = R.prepare_surface(z, comp["rolling_kn"], (10.0, 10.0), weight_kn=W, net_power_kw=P)
    path = [(1, c) for c in range(12)]
    segs = R.route_segments(s, path, comp)
    assert len(segs) == 1
    g = segs[0]
    assert g["floor_share"] == 1.0 and g["f_total_kn"] == pytest.approx(s.f_min_kn, rel=1e-12)
    assert g["f_slope_kn"] + g["f_rolling_kn"] < s.f_min_kn
    assert g["slope_deg"] == pytest.approx(-np.degrees(np.arctan(0.08)), rel=1e-12)
    assert g["dominant"] == "slope" and g["f_rolling_kn"] == pytest.approx(4.0, rel=1e-12)
    assert g["energy_kj"] == pytest.approx(R.route_statistics(s, path)["energy_kj"], rel=1e-12)


def test_classes_split_by_dominant_force_and_limits():
    """Flat ground, snow on the east half: two stretches (rolling, then snow); the power margin is
    1 − F·v_min/P_net; without components the split is slope against terrain."""
    z = np.zeros((3, 20))
    snow = np.where(np.arange(20) >= 10, 20.0, 0.0) * np.ones((3, 1))
    comp = {"rolling_kn": np.full(z.shape, 6.0), "obstacle_kn": np.zeros(z.shape), "snow_kn": snow}
    fb = comp["rolling_kn"] + snow
    s = R.prepare_surface(z, fb, (10.0, 10.0), weight_kn=W, net_power_kw=P)
    path = [(1, c) for c in range(20)]
    segs = R.route_segments(s, path, comp, min_length_m=0.0)
    assert [g["dominant"] for g in segs] == ["rolling", "snow"]
    assert segs[0]["to_m"] == 90.0  # the move 9→10 has F̄_b = 6 + 10 = 16 kN: snow (10) is dominant
    assert segs[1]["f_total_kn"] == pytest.approx((16 + 9 * 26) / 10.0, rel=1e-12)
    assert segs[1]["f_snow_kn"] == pytest.approx((10 + 9 * 20) / 10.0, rel=1e-12)
    assert segs[1]["nearest_limit"] == "power"
    assert segs[1]["limit_margin"] == pytest.approx(1 - 26.0 * 0.1 / P, rel=1e-12)
    bare = R.route_segments(s, path, None, min_length_m=0.0)
    assert [g["dominant"] for g in bare] == ["terrain"] and np.isnan(bare[0]["f_snow_kn"])
    assert bare[0]["energy_kj"] == pytest.approx(sum(g["energy_kj"] for g in segs), rel=1e-12)


def test_refuses_components_of_another_grid():
    s, route, comp = case()
    with pytest.raises(ValueError, match="rolling_kn"):
        R.route_segments(s, route.path, {k: v[:-1] for k, v in comp.items()})


# ------------------------------------------------------------------ nearest limit (issue 13 item 3)

def limit_case(fb_kn=20.0, tilt_deg=0.0, shape=(5, 30), **bands):
    """A straight route along row 2 of a grid tilted north–south by ``tilt_deg`` (the lateral
    inclination of an eastward move), F_b constant, and COMPONENTS with the given limit bands."""
    rr = np.arange(shape[0], dtype=float)[:, None] * np.ones(shape)
    dem = -rr * 10.0 * np.tan(np.radians(tilt_deg))          # rows run south: rising to the north
    s = R.prepare_surface(dem, np.full(shape, fb_kn), (10.0, 10.0), weight_kn=W, net_power_kw=P, neighbours=8,
                          lateral_limit_deg=8.5)
    comp = {"rolling_kn": np.full(shape, fb_kn), "obstacle_kn": np.zeros(shape), "snow_kn": np.zeros(shape)}
    comp.update({k: np.full(shape, v) if np.ndim(v) == 0 else v for k, v in bands.items()})
    path = [(2, c) for c in range(shape[1])]
    return R.route_segments(s, path, comp, min_length_m=1000.0)


def test_each_limit_can_be_the_nearest_with_its_margin():
    # flat, F = F_b = 20 kN: lateral margin 1, power margin 1 − 20·0.1/75
    (g,) = limit_case()
    assert g["lateral_margin"] == pytest.approx(1.0) and g["power_margin"] == pytest.approx(1 - 2.0 / 75)
    assert g["nearest_limit"] == "power" and np.isnan(g["bearing_margin"]) and np.isnan(g["snow_margin"])
    # 7° across the move against the 8.5° limit
    (g,) = limit_case(tilt_deg=7.0)
    assert g["nearest_limit"] == "lateral" and g["limit_margin"] == pytest.approx(1 - 7.0 / 8.5, rel=1e-9)
    # F_b 700 kN against P_net / v_min = 750 kN
    (g,) = limit_case(fb_kn=700.0)
    assert g["nearest_limit"] == "power" and g["limit_margin"] == pytest.approx(1 - 70.0 / 75, rel=1e-9)
    # the cost surface's limits from the extra bands: the smallest cell value on the stretch counts
    bearing = np.full((5, 30), 0.9)
    bearing[2, 17] = 0.3
    (g,) = limit_case(bearing_margin=bearing, snow_depth_ratio=0.5, obstacle_height_ratio=0.2)
    assert g["nearest_limit"] == "bearing" and g["limit_margin"] == pytest.approx(0.3)
    assert g["snow_margin"] == pytest.approx(0.5) and g["obstacle_margin"] == pytest.approx(0.8)
    (g,) = limit_case(bearing_margin=0.9, snow_depth_ratio=0.85, obstacle_height_ratio=0.2)
    assert g["nearest_limit"] == "snow" and g["limit_margin"] == pytest.approx(0.15)
    (g,) = limit_case(bearing_margin=0.9, snow_depth_ratio=0.5, obstacle_height_ratio=0.95)
    assert g["nearest_limit"] == "obstacle" and g["limit_margin"] == pytest.approx(0.05)
    # a cell off the route does not count
    bearing = np.full((5, 30), 0.9)
    bearing[1, 17] = 0.0
    (g,) = limit_case(bearing_margin=bearing)
    assert g["bearing_margin"] == pytest.approx(0.9)


def test_limit_bands_without_values_leave_their_margin_unknown():
    (g,) = limit_case(bearing_margin=np.nan, snow_depth_ratio=0.0)
    assert np.isnan(g["bearing_margin"]) and g["snow_margin"] == 1.0 and g["nearest_limit"] == "power"
