"""OUTPUT_COMPONENTS' limit bands (issue 13 item 3): after rolling_kn, obstacle_kn, snow_kn (unchanged)
come bearing_margin, snow_depth_ratio and obstacle_height_ratio, checked by hand against the machine and
the cost surface's own safe loads; the route segments read them for nearest_limit."""

import numpy as np
import pytest
from osgeo import gdal

from terrain_mobility.model.machine_io import load_presets
from terrain_mobility.model.terrain import axle_geometry
from tests.qgis.test_costsurface import data, params, read  # noqa: F401 - the fixture

gdal.UseExceptions()


def test_limit_bands_by_hand(run_alg, data):  # noqa: F811
    t = data["tmp"]
    out = run_alg("costsurface", params(data, SNOW_DEPTH_M=0.2, OBSTACLE_M_PER_M=0.05, OBSTACLE_HEIGHT_M=0.3,
                                        OUTPUT_COMPONENTS=str(t / "comp.tif")))
    ds = gdal.Open(out["OUTPUT_COMPONENTS"])
    assert [ds.GetRasterBand(i).GetDescription() for i in range(1, ds.RasterCount + 1)] == [
        "rolling_kn", "obstacle_kn", "snow_kn", "bearing_margin", "snow_depth_ratio", "obstacle_height_ratio"]
    ds = None
    m = load_presets()["jd1110d"]
    d = min(m.tyre_diameter_front_m, m.tyre_diameter_rear_m)
    bearing, snow, obstacle = (read(out["OUTPUT_COMPONENTS"], i) for i in (4, 5, 6))
    valid = np.isfinite(snow)
    assert valid.any()
    np.testing.assert_allclose(snow[valid], 0.2 / (0.3 * d), rtol=1e-6)          # h / (30 % d), no chains
    np.testing.assert_allclose(obstacle[valid], 0.3 / m.ground_clearance_m, rtol=1e-6)
    safe = [read(out["OUTPUT_SAFE_LOAD"], i) for i in (1, 2)]
    w = [axle_geometry(m, which)["wheel_load_kn"] for which in ("front", "rear")]
    soil = np.isfinite(safe[0]) & np.isfinite(safe[1])
    assert soil.any()
    hand = np.minimum(1 - w[0] / safe[0], 1 - w[1] / safe[1])
    np.testing.assert_allclose(bearing[soil], hand[soil], rtol=1e-5, atol=1e-6)
    reason = read(out["OUTPUT_REASON"])
    assert (bearing[soil & (hand < 0)] < 0).all() and (reason[soil & (hand < 0)] != 0).all()


def test_segments_report_a_cost_surface_limit(run_alg, tmp_path):
    """A route over cells whose obstacle ratio is 0.95 reports obstacle as its nearest limit (margin
    0.05); the same components without the limit bands report lateral/power with the others NULL."""
    from tests.qgis.test_optimalroute import SHAPE, points, write_tif
    from tests.qgis.test_route_explain import write_components

    z = np.full(SHAPE, 100.0)
    fb = np.full(SHAPE, 20.0)
    comp = [fb, np.zeros(SHAPE), np.zeros(SHAPE), np.full(SHAPE, 0.6), np.full(SHAPE, 0.3), np.full(SHAPE, 0.95)]
    names = ("rolling_kn", "obstacle_kn", "snow_kn", "bearing_margin", "snow_depth_ratio", "obstacle_height_ratio")
    six = write_components(tmp_path / "six.tif", comp, names)
    three = write_components(tmp_path / "three.tif", comp[:3])
    base = {"DEM": write_tif(tmp_path / "dem.tif", z), "RESISTANCE": write_tif(tmp_path / "res.tif", fb),
            "START_POINTS": points([(5, 5)]), "END_POINTS": points([(5, 35)]), "OUTPUT_ROUTES": "memory:"}
    for comp_path, nearest, margin in ((six, "obstacle", 0.05), (three, "power", None)):
        out = run_alg("optimalroute", dict(base, COMPONENTS=comp_path, OUTPUT_SEGMENTS=str(tmp_path / "s.gpkg")))
        from qgis.core import NULL, QgsVectorLayer

        segs = list(QgsVectorLayer(out["OUTPUT_SEGMENTS"], "s", "ogr").getFeatures())
        assert segs and all(s["nearest_limit"] == nearest for s in segs)
        if margin is not None:
            assert all(s["limit_margin"] == pytest.approx(margin, rel=1e-6) for s in segs)
            assert all(s["bearing_margin"] == pytest.approx(0.6, rel=1e-6) for s in segs)
            assert all(s["snow_margin"] == pytest.approx(0.7, rel=1e-6) for s in segs)
        else:
            assert all(s.attribute("bearing_margin") == NULL for s in segs)
            assert all(s["lateral_margin"] == pytest.approx(1.0) for s in segs)
