"""Point to point on a WindowedSurface (rasters read window by window, issue 13 item 6): the same
windows, route and figures as on the whole grid's surface, and nothing read outside the windows."""

import numpy as np
import pytest

from terrain_mobility.model import route as R

W, P = 300.0, 75.0


def grid(shape=(400, 400), seed=4):
    rng = np.random.default_rng(seed)
    z = np.cumsum(rng.normal(0, 0.05, shape), axis=1) + np.cumsum(rng.normal(0, 0.05, shape), axis=0)
    fb = rng.uniform(38.0, 50.0, shape)
    fb[60:200, 120] = np.inf          # a no-go wall between start and end, open to the north and south
    z[5, 7] = np.nan                  # DEM nodata: one-sided gradients beside it
    dis = np.where(rng.random(shape) < 0.01, np.inf, rng.uniform(1.0, 1.5, shape))
    return z, fb, dis


def surfaces(z, fb, dis, **kw):
    fb_ok, k_ok = np.isfinite(fb), np.isfinite(dis)
    minima = (float(fb[fb_ok].min()), float(dis[k_ok].min()))
    full = R.prepare_surface(z, fb, (10.0, 10.0), weight_kn=W, net_power_kw=P, disadvantage=dis, **kw)
    full.bound_minima = minima
    reads = []

    def read(r0, r1, c0, c1):
        reads.append((r0, r1, c0, c1))
        return z[r0:r1, c0:c1].copy(), fb[r0:r1, c0:c1].copy(), dis[r0:r1, c0:c1].copy()

    lazy = R.WindowedSurface(z.shape, (10.0, 10.0), read, minima, weight_kn=W, net_power_kw=P, **kw)
    return full, lazy, reads


@pytest.mark.parametrize("kw", [dict(neighbours=16, cost="energy", lateral_limit_deg=8.5),
                                dict(neighbours=8, cost="time", lateral_limit_deg=90.0)])
def test_windowed_route_is_the_whole_grid_route(kw):
    z, fb, dis = grid()
    full, lazy, reads = surfaces(z, fb, dis, **kw)
    start, end = (120, 100), (120, 140)                  # 400 m apart across the wall
    a = R.route_point_to_point(full, start, end, window_margin_m=300.0)
    b = R.route_point_to_point(lazy, start, end, window_margin_m=300.0)
    assert a.status == b.status == "ok"
    assert b.path == a.path and b.cost == a.cost and b.stats == a.stats
    assert b.window == a.window
    # the window grew at least once, and only windows (with their one-cell halo) were read
    searched = [r for r in reads if (r[1] - r[0]) > 3]
    assert len(searched) >= 2
    assert max((r1 - r0) * (c1 - c0) for r0, r1, c0, c1 in reads) < z.size
    # and the route is the optimum of the whole grid (one search without windows)
    acc = R.accumulate(full, [start])
    assert b.cost == pytest.approx(float(acc.cost[end]), rel=1e-12)
    ref = R.route_statistics(full, b.path)
    assert {k: v for k, v in ref.items() if k != "cost"} == {k: v for k, v in b.stats.items() if k != "cost"}


def test_windowed_problems_at_the_points_are_those_of_the_whole_surface():
    z, fb, dis = grid()
    full, lazy, _ = surfaces(z, fb, dis)
    for cell in [(5, 7), (100, 120), (-1, 3), (3, 400)]:
        assert lazy.cell_problem(*cell) == full.cell_problem(*cell)
    r = R.route_point_to_point(lazy, (5, 7), (20, 20))
    assert r.status == "error" and r.error.code == "dem_nodata"
