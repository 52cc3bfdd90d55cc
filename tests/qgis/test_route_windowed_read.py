"""optimalroute with one start–end pair and no raster outputs reads only its search windows of the
rasters (issue 13 item 6): the same route, attributes and segments as when it reads them whole, also
with DISADVANTAGE on another grid (a warped VRT), P_NOGO and COMPONENTS; and the window grew."""

import numpy as np
import pytest
from osgeo import gdal, osr
from qgis.core import QgsVectorLayer

from terrain_mobility.algorithms import route_common as rc
from tests.qgis.test_optimalroute import CELL, NODATA, X0, Y0, points, write_tif

gdal.UseExceptions()
SHAPE = (400, 400)


def write_bands(path, arrays, names, gt=(X0, CELL, 0, Y0, 0, -CELL)):
    ds = gdal.GetDriverByName("GTiff").Create(str(path), arrays[0].shape[1], arrays[0].shape[0], len(arrays),
                                              gdal.GDT_Float32, ["TILED=YES"])
    ds.SetGeoTransform(gt)
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(3067)
    ds.SetProjection(srs.ExportToWkt())
    for i, (a, name) in enumerate(zip(arrays, names), 1):
        b = ds.GetRasterBand(i)
        b.SetNoDataValue(NODATA)
        b.SetDescription(name)
        b.WriteArray(np.where(np.isfinite(a), a, NODATA))
    ds = None
    return str(path)


@pytest.fixture()
def big(tmp_path):
    rng = np.random.default_rng(7)
    rr, cc = np.mgrid[0:SHAPE[0], 0:SHAPE[1]]
    z = 100.0 + 0.05 * cc + 3.0 * np.sin(rr / 17.0) + np.cumsum(rng.normal(0, 0.03, SHAPE), axis=1)
    rolling = rng.uniform(20.0, 30.0, SHAPE)
    obstacle = np.where((cc > 100) & (cc < 120), 8.0, 0.0)
    snow = np.where(rr > 200, 5.0, 0.0)
    fb = rolling + obstacle + snow
    fb[60:240, 150] = np.nan                      # a wall between start and end, open north and south
    p = np.clip(rng.uniform(-0.05, 0.1, SHAPE), 0.0, 1.0)
    p[100:110, 140:160] = 0.5                     # too risky with MAX_P_NOGO 0.1
    # the coefficient of disadvantage on a coarser grid (20 m, shifted by 5 m): aligned by a warped VRT
    dis = rng.uniform(1.0, 1.3, (SHAPE[0] // 2 + 1, SHAPE[1] // 2 + 1))
    comp = [np.where(np.isnan(fb), np.nan, a) for a in (rolling, obstacle, snow)]
    return {"dem": write_tif(tmp_path / "dem.tif", z), "res": write_tif(tmp_path / "res.tif", fb),
            "p": write_tif(tmp_path / "p.tif", p),
            "dis": write_bands(tmp_path / "dis.tif", [dis], ["k"], (X0 - 5.0, 2 * CELL, 0, Y0 + 5.0, 0, -2 * CELL)),
            "comp": write_bands(tmp_path / "comp.tif", comp, ["rolling_kn", "obstacle_kn", "snow_kn"]),
            "dir": tmp_path}


def features(out, name):
    lyr = out[name]
    lyr = QgsVectorLayer(lyr, name, "ogr") if isinstance(lyr, str) else lyr
    return [(f.attributes(), [(p.x(), p.y()) for p in f.geometry().asPolyline()]) for f in lyr.getFeatures()]


def test_windowed_read_gives_the_route_of_the_whole_read(run_alg, big, monkeypatch):
    d = big["dir"]
    params = {"DEM": big["dem"], "RESISTANCE": big["res"], "START_POINTS": points([(150, 130)]),
              "END_POINTS": points([(150, 170)]), "NEIGHBOURS": "16", "COST": "time", "LATERAL_LIMIT_DEG": 20.0,
              "DISADVANTAGE": big["dis"], "P_NOGO": big["p"], "MAX_P_NOGO": 0.1, "COMPONENTS": big["comp"]}
    reads = []
    real_read = rc.RouteWindows.read
    monkeypatch.setattr(rc.RouteWindows, "read", lambda self, *box: reads.append(box) or real_read(self, *box))
    fast = run_alg("optimalroute", dict(params, OUTPUT_ROUTES=str(d / "fast.gpkg"),
                                        OUTPUT_SEGMENTS=str(d / "fast_seg.gpkg")))
    searched = [b for b in reads if b[1] - b[0] > 3]           # the windows (the 1-cell reads check the points)
    assert len(searched) >= 2                                  # the window grew at least once
    assert max((r1 - r0) * (c1 - c0) for r0, r1, c0, c1 in reads) < SHAPE[0] * SHAPE[1] / 2
    monkeypatch.setattr(rc.RouteWindows, "open", classmethod(lambda cls, *a: None))   # read whole
    whole = run_alg("optimalroute", dict(params, OUTPUT_ROUTES=str(d / "whole.gpkg"),
                                         OUTPUT_SEGMENTS=str(d / "whole_seg.gpkg")))
    (fa, fg), = features(fast, "OUTPUT_ROUTES")
    (wa, wg), = features(whole, "OUTPUT_ROUTES")
    assert fa[fa.index("ok")] == "ok"
    assert fa[1:] == wa[1:] and fg == wg                       # every attribute (after the fid) and vertex
    assert fa[-1] is not None                                  # max_p_nogo read from the window
    seg_fast, seg_whole = features(fast, "OUTPUT_SEGMENTS"), features(whole, "OUTPUT_SEGMENTS")
    assert len(seg_fast) > 1
    assert [(a[1:], g) for a, g in seg_fast] == [(a[1:], g) for a, g in seg_whole]

