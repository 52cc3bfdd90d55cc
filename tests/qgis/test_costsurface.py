"""terrainmobility:costsurface on small generated GeoTIFFs (EPSG:3067), checked by hand and against the model."""

import math
import os

import numpy as np
import pytest
from osgeo import gdal, ogr, osr
from qgis.core import (
    QgsPalettedRasterRenderer,
    QgsProcessingContext,
    QgsProcessingException,
    QgsProcessingFeedback,
    QgsProject,
    QgsRasterLayer,
    QgsSingleBandPseudoColorRenderer,
)

from terrain_mobility.algorithms import raster_io as rio
from terrain_mobility.algorithms import styling
from terrain_mobility.model import reasons
from terrain_mobility.model.machine_io import load_presets
from terrain_mobility.model.soil import load_soil_table
from terrain_mobility.model.terrain import CellConditions, axle_geometry, horizontal_resistance
from tests import gisdata

gdal.UseExceptions()

X0, Y0, CELL = 380000.0, 6670000.0, 10.0
NROWS, NCOLS = 6, 8
SAND, GRAVEL, MUDDY_CLAY, PEAT = 3, 2, 10, 14
# one soil per row; columns 6-7 are a lake (soil nodata = 0 there)
ROW_SOIL = [SAND, MUDDY_CLAY, PEAT, PEAT, SAND, GRAVEL]
# water content per row: the natural moisture of the soil table, except muddy clay above its liquid limit
# (150 % > 102.5 %) and the second sand row beyond saturation (40 % > w_sat 30.0 %)
ROW_MOISTURE = [15.0, 150.0, 800.0, 800.0, 40.0, 10.0]
MACHINE = load_presets()["jd1110d"]
SOILS = load_soil_table()
W_TOTAL_KN = MACHINE.total_mass_kg * 9.81 / 1000.0  # (20467 + 8500 + 1753) · 9.81 / 1000 = 301.36 kN
F_MIN_KN = 0.015 * W_TOTAL_KN


def make_raster(path, arr, x0=X0, y0=Y0, cell=CELL, epsg=3067, nodata=None):
    return gisdata.make_raster(path, arr, x0, y0, cell, epsg, nodata)


def make_polygons(path, rings, fields=None, epsg=3067):
    """GPKG of polygons; ``fields``: name → (ogr type, list of values, None = NULL)."""
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(epsg)
    srs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    ds = ogr.GetDriverByName("GPKG").CreateDataSource(str(path))
    lyr = ds.CreateLayer("polys", srs, ogr.wkbPolygon)
    for name, (ftype, _values) in (fields or {}).items():
        lyr.CreateField(ogr.FieldDefn(name, ftype))
    for i, ring in enumerate(rings):
        r = ogr.Geometry(ogr.wkbLinearRing)
        for x, y in [*ring, ring[0]]:
            r.AddPoint_2D(x, y)
        poly = ogr.Geometry(ogr.wkbPolygon)
        poly.AddGeometry(r)
        f = ogr.Feature(lyr.GetLayerDefn())
        f.SetGeometry(poly)
        for name, (_ftype, values) in (fields or {}).items():
            if values[i] is not None:
                f.SetField(name, values[i])
        lyr.CreateFeature(f)
    ds = None
    return str(path)


def cells(c0, c1, r0, r1):
    """Ring of the rectangle covering columns c0..c1-1 and rows r0..r1-1."""
    return [(X0 + c0 * CELL, Y0 - r0 * CELL), (X0 + c1 * CELL, Y0 - r0 * CELL),
            (X0 + c1 * CELL, Y0 - r1 * CELL), (X0 + c0 * CELL, Y0 - r1 * CELL)]


def soil_array():
    soil = np.array([[c] * NCOLS for c in ROW_SOIL], "int16")
    soil[:, 6:] = 0
    return soil


def moisture_array():
    return np.array([[w] * NCOLS for w in ROW_MOISTURE], "float32")


@pytest.fixture
def data(tmp_path):
    d = {}
    d["dem"] = make_raster(tmp_path / "dem.tif", np.linspace(100, 120, NROWS * NCOLS, dtype="float32")
                           .reshape(NROWS, NCOLS), nodata=-9999.0)
    d["soil"] = make_raster(tmp_path / "soil.tif", soil_array(), nodata=0)
    frost = np.zeros((NROWS, NCOLS), "float32")
    frost[2] = 0.30  # row 2: peat frozen 30 cm
    d["frost"] = make_raster(tmp_path / "frost.tif", frost, nodata=-9999.0)
    d["moisture"] = make_raster(tmp_path / "moisture.tif", moisture_array(), nodata=-9999.0)
    d["water"] = make_polygons(tmp_path / "water.gpkg", [cells(6, 8, 0, NROWS)])
    # forbidden: an empty coefficient (NULL) on columns 0-1 of rows 4-5
    d["forbid"] = make_polygons(tmp_path / "forbid.gpkg", [cells(0, 2, 4, 6)], {"coef": (ogr.OFTReal, [None])})
    d["tmp"] = tmp_path
    return d


def params(d, **extra):
    t = d["tmp"]
    p = {"DEM": d["dem"], "SOIL": d["soil"], "PRESET": "jd1110d", "MOISTURE_RASTER": d["moisture"],
         "FROST_DEPTH_RASTER": d["frost"], "WATER": d["water"], "ICE_BLUE_CM": 40.0,
         "DISADVANTAGE": d["forbid"], "DISADVANTAGE_FIELD": '"coef"',
         "OUTPUT_RESISTANCE": str(t / "res.tif"), "OUTPUT_FRICTION": str(t / "fric.tif"),
         "OUTPUT_REASON": str(t / "reason.tif"), "OUTPUT_SAFE_LOAD": str(t / "safe.tif"),
         "OUTPUT_ROLLING_COEFF": str(t / "mu.tif"), "OUTPUT_SINKAGE": str(t / "z.tif"),
         "OUTPUT_CHAINS": str(t / "chains.tif"), "OUTPUT_DISADVANTAGE": str(t / "dis.tif")}
    p.update(extra)
    return p


def read(path, band=1):
    ds = gdal.Open(str(path))
    b = ds.GetRasterBand(band)
    arr = b.ReadAsArray()
    nd = b.GetNoDataValue()
    if nd is None:
        return arr
    arr = arr.astype(float)
    return np.where(arr == nd, np.nan, arr)


def error_of(run_alg, alg_id, p, feedback=None) -> str:
    """The message of the QgsProcessingException a run raises.

    The exception and its traceback are dropped here on purpose: a traceback kept alive
    (as pytest's raises() does) holds processing.run's context, feedback and algorithm in a
    reference cycle, and the cyclic garbage collector then frees the QGIS objects in an
    arbitrary order; this crashed the interpreter at the end of some sessions.
    """
    try:
        run_alg(alg_id, p, feedback=feedback)
    except QgsProcessingException as exc:
        return str(exc)
    raise AssertionError(f"{alg_id} did not fail")


def n_gamma(phi):
    return 0.0488 * phi**3 - 3.6055 * phi**2 + 90.9482 * phi - 760.7648  # eq 3.12


def sand_by_hand():
    """F_b of an unfrozen sand cell, eq 2.5-2.10, 3.11-3.12, 3.17-3.20, by hand."""
    s = SOILS.row(SAND)
    total, safe = 0.0, []
    for axle in ("front", "rear"):
        g = axle_geometry(MACHINE, axle)
        w, b, d = g["wheel_load_kn"], 0.71, 1.31
        delta = (0.365 + 170 / 300.0) * w / 1000.0                      # eq 2.5
        area = d**0.8 * b**0.8 * delta**0.4                              # eq 2.8
        q = w / area                                                     # eq 2.6
        r = math.sqrt(area / math.pi)                                    # eq 2.10
        safe.append(math.pi * r**2 * 0.6 * s["unit_weight_kn_m3"] * r * n_gamma(s["friction_angle_deg"]))  # 3.11
        z = q * b / s["youngs_modulus_kpa"]                              # eq 3.19
        rr = d / 2
        big_r = (z**2 + (math.sqrt(rr**2 - (rr - z - delta) ** 2) + math.sqrt(rr**2 - (rr - delta) ** 2)) ** 2) / (
            2 * z)                                                       # eq 2.7
        mu = 0.04 + z / math.sqrt(2 * big_r * z)                         # eq 3.18
        total += 4 * mu * w                                              # eq 3.17, 3.20 (4 wheels per bogie)
    return total, safe


def test_cells_by_hand(run_alg, data):
    out = run_alg("costsurface", params(data))
    res, fric, reason = read(out["OUTPUT_RESISTANCE"]), read(out["OUTPUT_FRICTION"]), read(out["OUTPUT_REASON"])

    # sand (row 0): passable, F_b by hand; friction = F_b / (0.015 · W)
    f_sand, safe_sand = sand_by_hand()
    assert reason[0, 2] == reasons.GO
    assert res[0, 2] == pytest.approx(f_sand, rel=1e-5)
    assert fric[0, 2] == pytest.approx(f_sand / F_MIN_KN, rel=1e-5)
    assert read(out["OUTPUT_SAFE_LOAD"], 1)[0, 2] == pytest.approx(safe_sand[0], rel=1e-5)
    assert read(out["OUTPUT_SAFE_LOAD"], 2)[0, 2] == pytest.approx(safe_sand[1], rel=1e-5)

    # muddy clay at 150 % > liquid limit 102.5 % (row 1): θ = 0 (eq 3.21) → τ = c = 10 kPa;
    # front: W_imax = π r² · 1.3 · 10 · 5 (1 + 0.2 B*/L*) (eq 3.16) = π · 0.2682² · 13 · 5.448 ≈ 16.0 kN < 30.1
    g = axle_geometry(MACHINE, "front")
    safe_clay = math.pi * g["contact_radius_m"] ** 2 * 1.3 * 10.0 * 5 * (1 + 0.2 * g["short_side_m"] / 0.71)
    assert safe_clay == pytest.approx(16.0, abs=0.1) and safe_clay < g["wheel_load_kn"]
    assert reason[1, 2] & reasons.BEARING_CAPACITY and np.isnan(res[1, 2]) and np.isnan(fric[1, 2])
    assert read(out["OUTPUT_SAFE_LOAD"], 1)[1, 2] == pytest.approx(safe_clay, rel=1e-5)

    # peat frozen 30 cm (row 2): B*' = B* + 2·0.3·0.9, L*' = 0.71 + 0.54, K = B*'L*'/(B*L*) (eq 3.22),
    # N_c' = 5 (1 + 0.2 B*'/L*')(1 + 0.2·0.3/B*') (eq 3.23); W_imax = K · π r² · 1.3 · c · N_c' ≈ 85 kN > 30.1
    # → go; rolling 0.06 on every wheel: F_b = 0.06 · Σ n_w W_i = 0.06 · W = 18.08 kN, friction 0.06/0.015 = 4
    c_peat = SOILS.row(PEAT)["cohesion_kpa"]
    bp, lp = g["short_side_m"] + 0.54, 0.71 + 0.54
    k = bp * lp / (g["short_side_m"] * 0.71)
    nc = 5 * (1 + 0.2 * bp / lp) * (1 + 0.2 * 0.3 / bp)
    safe_frozen = k * math.pi * g["contact_radius_m"] ** 2 * 1.3 * c_peat * nc
    assert read(out["OUTPUT_SAFE_LOAD"], 1)[2, 2] == pytest.approx(safe_frozen, rel=1e-5)
    assert reason[2, 2] == reasons.GO
    assert res[2, 2] == pytest.approx(0.06 * W_TOTAL_KN, rel=1e-5)
    assert fric[2, 2] == pytest.approx(4.0, rel=1e-5)
    assert read(out["OUTPUT_ROLLING_COEFF"], 2)[2, 2] == pytest.approx(0.06)
    assert read(out["OUTPUT_SINKAGE"], 1)[2, 2] == 0.0

    # sand beyond saturation (row 4: 40 % > w_sat 30.0 %, docs/model.md "Moisture, E and the water table"):
    # γ buoyant 16.65 − 9.81 = 6.84 kN/m³ in eq 3.11 → front 49.374·6.84/16.65 = 20.28 kN < 30.1: no-go;
    # E at table 3.5's lower bound 10000 kPa → rear sinkage q·b/E (eq 3.19)
    assert reason[4, 2] == reasons.BEARING_CAPACITY and np.isnan(res[4, 2])
    assert read(out["OUTPUT_SAFE_LOAD"], 1)[4, 2] == pytest.approx(safe_sand[0] * 6.84 / 16.65, rel=1e-5)
    g_rear = axle_geometry(MACHINE, "rear")
    assert read(out["OUTPUT_SINKAGE"], 2)[4, 2] == pytest.approx(g_rear["contact_pressure_kpa"] * 0.71 / 10000.0,
                                                                 rel=1e-5)

    # lake (columns 6-7, soil nodata there): 40 cm blue ice carries 7.0 t (table 3.7) < 30.72 t → ICE only
    assert np.all(reason[:, 6:] == reasons.ICE) and np.all(np.isnan(res[:, 6:]))

    # forbidden polygon (NULL coefficient): rows 4-5, columns 0-1
    assert np.all(reason[4:, :2] & reasons.FORBIDDEN) and np.all(np.isnan(res[4:, :2]))
    dis = read(out["OUTPUT_DISADVANTAGE"])
    assert np.all(np.isnan(dis[4:, :2])) and np.all(dis[:4, :6] == 1.0)
    assert np.all(read(out["OUTPUT_CHAINS"]) == 0)


def test_whole_raster_matches_the_model(run_alg, data):
    out = run_alg("costsurface", params(data))
    soil = soil_array()
    water = np.zeros(soil.shape, bool)
    water[:, 6:] = True
    frost = read(data["frost"])
    dis = np.ones(soil.shape)
    dis[4:, :2] = np.inf
    cond = CellConditions(soil_code=soil, moisture_pct=moisture_array(), frost_depth_m=frost, water=water,
                          ice_blue_cm=40.0,
                          disadvantage=dis, nodata=(soil == 0) & ~water)
    r = horizontal_resistance(MACHINE, cond, SOILS)
    expect = np.where(r.reason == 0, r.resistance_kn, np.nan)
    assert np.array_equal(read(out["OUTPUT_REASON"]), r.reason)
    np.testing.assert_allclose(read(out["OUTPUT_RESISTANCE"]), expect, rtol=1e-6)
    np.testing.assert_allclose(read(out["OUTPUT_FRICTION"]), np.where(r.reason == 0, r.friction, np.nan), rtol=1e-6)
    np.testing.assert_allclose(read(out["OUTPUT_SINKAGE"], 2), r.sinkage_rear_m, rtol=1e-6)


def test_thick_ice_is_passable_at_paved_road_friction(run_alg, data):
    # 100 cm effective ice → 48 t (table 3.7) ≥ 30.72 t: go, μ_R = 0.015 → F_b = 0.015 W, friction 1
    out = run_alg("costsurface", params(data, ICE_BLUE_CM=100.0))
    assert np.all(read(out["OUTPUT_REASON"])[:, 6:] == 0)
    np.testing.assert_allclose(read(out["OUTPUT_RESISTANCE"])[:, 6:], F_MIN_KN, rtol=1e-5)
    np.testing.assert_allclose(read(out["OUTPUT_FRICTION"])[:, 6:], 1.0, rtol=1e-5)
    # above +4 °C haulage on ice stops at once
    out = run_alg("costsurface", params(data, ICE_BLUE_CM=100.0, AIR_TEMP_C=5.0))
    assert np.all(read(out["OUTPUT_REASON"])[:, 6:] == reasons.ICE)


@pytest.mark.parametrize("expr", ['CASE WHEN @HOUR >= 18 THEN NULL ELSE "coef" END',
                                  'CASE WHEN "HOUR" >= 18 THEN NULL ELSE "coef" END'])
def test_disadvantage_expression_with_hour(run_alg, data, expr):
    vec = make_polygons(data["tmp"] / "dis.gpkg", [cells(0, 3, 0, 2)], {"coef": (ogr.OFTReal, [2.5])})
    out = run_alg("costsurface", params(data, DISADVANTAGE=vec, DISADVANTAGE_FIELD=expr, HOUR=12))
    dis = read(out["OUTPUT_DISADVANTAGE"])
    assert np.all(dis[:2, :3] == 2.5) and np.all(dis[2:, :6] == 1.0)
    assert read(out["OUTPUT_REASON"])[0, 0] == 0
    out = run_alg("costsurface", params(data, DISADVANTAGE=vec, DISADVANTAGE_FIELD=expr, HOUR=20))
    assert np.all(read(out["OUTPUT_REASON"])[:2, :3] & reasons.FORBIDDEN)
    assert np.all(np.isnan(read(out["OUTPUT_DISADVANTAGE"])[:2, :3]))


def test_overlapping_disadvantage_largest_wins_and_huge_is_forbidden(run_alg, data):
    vec = make_polygons(data["tmp"] / "dis2.gpkg", [cells(0, 4, 0, 1), cells(2, 4, 0, 1), cells(4, 5, 0, 1)],
                        {"coef": (ogr.OFTReal, [5.0, 2.0, 1e12])})
    out = run_alg("costsurface", params(data, DISADVANTAGE=vec))
    dis = read(out["OUTPUT_DISADVANTAGE"])
    assert list(dis[0, :4]) == [5.0, 5.0, 5.0, 5.0]
    assert read(out["OUTPUT_REASON"])[0, 4] & reasons.FORBIDDEN


def test_clearance(run_alg, data):
    # gate 2.5 m wide < machine 2.9 m → CLEARANCE; underpass 4.0 m high ≥ 3.8 m → fits
    vec = make_polygons(data["tmp"] / "gates.gpkg", [cells(1, 2, 0, 1), cells(3, 4, 0, 1)],
                        {"w": (ogr.OFTReal, [2.5, None]), "h": (ogr.OFTReal, [None, 4.0])})
    out = run_alg("costsurface", params(data, CLEARANCE=vec, CLEARANCE_WIDTH_FIELD="w",
                                        CLEARANCE_HEIGHT_FIELD="h"))
    reason = read(out["OUTPUT_REASON"])
    assert reason[0, 1] == reasons.CLEARANCE and reason[0, 3] == 0 and reason[0, 0] == 0


def test_coarser_soil_raster_is_aligned(run_alg, data):
    coarse = soil_array()[::2, ::2]  # 20 m cells: rows 0,2,4 / columns 0,2,4,6 of the fine grid
    path = make_raster(data["tmp"] / "soil20.tif", coarse, cell=2 * CELL, nodata=0)
    fine = make_raster(data["tmp"] / "soil10.tif", np.kron(coarse, np.ones((2, 2), "int16")), nodata=0)
    a = run_alg("costsurface", params(data, SOIL=path, OUTPUT_RESISTANCE=str(data["tmp"] / "a.tif"),
                                      OUTPUT_REASON=str(data["tmp"] / "ar.tif")))
    b = run_alg("costsurface", params(data, SOIL=fine, OUTPUT_RESISTANCE=str(data["tmp"] / "b.tif"),
                                      OUTPUT_REASON=str(data["tmp"] / "br.tif")))
    assert np.array_equal(read(a["OUTPUT_REASON"]), read(b["OUTPUT_REASON"]))
    np.testing.assert_array_equal(read(a["OUTPUT_RESISTANCE"]), read(b["OUTPUT_RESISTANCE"]))


def test_polygon_soil_in_another_crs(run_alg, data):
    # one polygon per soil row, corners given in EPSG:4326, on land columns 0-5
    rings = [[gisdata.transform_xy(*p) for p in cells(0, 6, r, r + 1)] for r in range(NROWS)]
    vec = make_polygons(data["tmp"] / "soil4326.gpkg", rings, {"code": (ogr.OFTInteger, ROW_SOIL)}, epsg=4326)
    p = params(data, OUTPUT_RESISTANCE=str(data["tmp"] / "v.tif"), OUTPUT_REASON=str(data["tmp"] / "vr.tif"))
    del p["SOIL"]
    a = run_alg("costsurface", {**p, "SOIL_VECTOR": vec, "SOIL_FIELD": "code"})
    b = run_alg("costsurface", params(data))
    assert np.array_equal(read(a["OUTPUT_REASON"]), read(b["OUTPUT_REASON"]))
    np.testing.assert_allclose(read(a["OUTPUT_RESISTANCE"]), read(b["OUTPUT_RESISTANCE"]), rtol=1e-6)


def test_block_boundaries_identical(run_alg, data):
    names = ["OUTPUT_RESISTANCE", "OUTPUT_FRICTION", "OUTPUT_REASON", "OUTPUT_SAFE_LOAD", "OUTPUT_CHAINS"]
    runs = []
    for rows in (None, 1, 4):
        t = data["tmp"] / f"b{rows}"
        t.mkdir()
        out = run_alg("costsurface", params(data, BLOCK_ROWS=rows, **{n: str(t / f"{n}.tif") for n in names}))
        runs.append([read(out[n], b) for n in names for b in ((1, 2) if n == "OUTPUT_SAFE_LOAD" else (1,))])
    for other in runs[1:]:
        for a, b in zip(runs[0], other):
            np.testing.assert_array_equal(a, b)


class CancelAfter(QgsProcessingFeedback):
    def __init__(self, n):
        super().__init__()
        self.n, self.calls = n, 0

    def setProgress(self, p):  # noqa: N802
        self.calls += 1
        super().setProgress(p)
        if self.calls >= self.n:
            self.cancel()


def test_cancel_leaves_no_output(run_alg, data):
    t = data["tmp"] / "out"
    t.mkdir()
    p = params(data, BLOCK_ROWS=1, **{n: str(t / f"{n}.tif") for n in (
        "OUTPUT_RESISTANCE", "OUTPUT_FRICTION", "OUTPUT_REASON", "OUTPUT_SAFE_LOAD", "OUTPUT_CHAINS",
        "OUTPUT_ROLLING_COEFF", "OUTPUT_SINKAGE", "OUTPUT_DISADVANTAGE")})
    assert "cancel" in error_of(run_alg, "costsurface", p, feedback=CancelAfter(4)).lower()
    assert os.listdir(t) == []


def _bad(data, **kw):
    return params(data, **kw)


def test_unknown_soil_codes_listed(run_alg, data):
    soil = soil_array()
    soil[0, 0], soil[5, 3], soil[2, 6] = 77, 99, 55  # 55 lies under the lake: ignored
    path = make_raster(data["tmp"] / "bad_soil.tif", soil, nodata=0)
    msg = error_of(run_alg, "costsurface", params(data, SOIL=path, BLOCK_ROWS=1))
    assert "77, 99" in msg and "55" not in msg


@pytest.mark.parametrize("case, words", [
    ("empty_water", "no features"),
    ("far_soil", "does not overlap"),
    ("neg_snow", "SNOW_DEPTH_M"),
    ("neg_frost_raster", "FROST_DEPTH_RASTER"),
    ("moisture_1500", "MOISTURE_PCT"),
    ("moisture_raster", "MOISTURE_RASTER"),
    ("text_disadvantage", "not a number"),
    ("negative_disadvantage", "0 … ∞"),
    ("no_soil", "SOIL"),
    ("geographic_dem", "reproject"),
    ("bad_table", "SOIL_TABLE"),
])
def test_bad_input_clear_error(run_alg, data, case, words):
    t = data["tmp"]
    kw = {}
    if case == "empty_water":
        kw["WATER"] = make_polygons(t / "empty.gpkg", [])
    elif case == "far_soil":
        kw["SOIL"] = make_raster(t / "far.tif", soil_array(), x0=X0 + 1e5, nodata=0)
    elif case == "neg_snow":
        kw["SNOW_DEPTH_M"] = -0.2
    elif case == "neg_frost_raster":
        kw["FROST_DEPTH_RASTER"] = make_raster(t / "negf.tif", np.full((NROWS, NCOLS), -0.1, "float32"))
    elif case == "moisture_1500":
        kw["MOISTURE_PCT"] = 1500.0
    elif case == "moisture_raster":
        kw["MOISTURE_RASTER"] = make_raster(t / "m.tif", np.full((NROWS, NCOLS), 1300.0, "float32"))
    elif case in ("text_disadvantage", "negative_disadvantage"):
        ftype, value = (ogr.OFTString, "abc") if case == "text_disadvantage" else (ogr.OFTReal, -2.0)
        kw["DISADVANTAGE"] = make_polygons(t / "td.gpkg", [cells(0, 2, 0, 2)], {"coef": (ftype, [value])})
    elif case == "no_soil":
        kw["SOIL"] = None
    elif case == "geographic_dem":
        kw["DEM"] = make_raster(t / "geo.tif", np.ones((5, 5), "float32"), x0=25.0, y0=60.2, cell=0.001,
                                epsg=4326)
    elif case == "bad_table":
        (t / "bad.csv").write_text("code,name\n1,x\n", encoding="utf-8")
        kw["SOIL_TABLE"] = str(t / "bad.csv")
    assert words in error_of(run_alg, "costsurface", params(data, **kw))


def test_geographic_dem_reprojected_on_request(run_alg, data):
    lon, lat = gisdata.transform_xy(X0, Y0)
    dem = make_raster(data["tmp"] / "geo.tif", np.ones((6, 8), "float32"), x0=lon, y0=lat, cell=0.0002, epsg=4326,
                      nodata=-9999.0)
    out = run_alg("costsurface", params(data, DEM=dem, REPROJECT_DEM=True, WATER=None, DISADVANTAGE=None,
                                        FROST_DEPTH_RASTER=None))
    g = rio.grid_from_raster(out["OUTPUT_RESISTANCE"])
    assert not g.is_geographic
    assert g.srs.GetAuthorityCode(None) == "32635"  # lon ≈ 24.9° → UTM zone 35N


def test_outputs_styled_and_loaded(provider, data):
    import processing

    project = QgsProject()
    context = QgsProcessingContext()
    context.setProject(project)
    out = processing.run("terrainmobility:costsurface", params(data), context=context)
    details = context.layersToLoadOnCompletion()
    assert {d.outputName for d in details.values()} >= {"OUTPUT_RESISTANCE", "OUTPUT_FRICTION", "OUTPUT_REASON"}
    post = details[out["OUTPUT_REASON"]].postProcessor()
    layer = QgsRasterLayer(out["OUTPUT_REASON"], "reasons")
    post.postProcessLayer(layer, context, QgsProcessingFeedback())
    assert isinstance(layer.renderer(), QgsPalettedRasterRenderer)
    labels = [c.label for c in layer.renderer().classes()]
    # codes present: 0 passable, 2 bearing (wet clay), 32 forbidden, 64 ice (and 34 = forbidden on clay? no)
    assert any("soil bearing capacity exceeded" in x for x in labels)
    assert any("ice too weak" in x for x in labels)
    assert any("forbidden" in x for x in labels)
    res = QgsRasterLayer(out["OUTPUT_RESISTANCE"], "res")
    details[out["OUTPUT_RESISTANCE"]].postProcessor().postProcessLayer(res, context, QgsProcessingFeedback())
    assert isinstance(res.renderer(), QgsSingleBandPseudoColorRenderer)
    # deterministic teardown: layers, then the context (points at the project), then the project
    del layer, res, post, details
    del context
    del project


def test_reason_legend_names_combinations():
    classes = styling.reason_classes([0, reasons.SNOW_DEPTH, reasons.SNOW_DEPTH | reasons.FORBIDDEN])
    labels = [c.label for c in classes]
    assert labels[0] == "0: passable" and labels[1] == "4: snow too deep"
    assert labels[2] == "36: several limits: snow too deep, forbidden area"
    assert classes[0].color.alpha() == 0


def test_condition_raster_range_checked_in_blocks(run_alg, data):
    """An on-grid raster is range-checked block by block: one bad cell in the last block fails the run
    with the raster's min/max and leaves no output; an off-grid raster is checked before the warp."""
    t = data["tmp"] / "range"
    t.mkdir()
    m = np.full((NROWS, NCOLS), 150.0, "float32")
    m[NROWS - 1, 2] = 1250.0
    bad = make_raster(data["tmp"] / "m_last.tif", m)
    outs = {n: str(t / f"{n}.tif") for n in ("OUTPUT_RESISTANCE", "OUTPUT_FRICTION", "OUTPUT_REASON",
                                             "OUTPUT_SAFE_LOAD", "OUTPUT_ROLLING_COEFF", "OUTPUT_SINKAGE",
                                             "OUTPUT_CHAINS", "OUTPUT_DISADVANTAGE")}
    msg = error_of(run_alg, "costsurface", params(data, MOISTURE_RASTER=bad, BLOCK_ROWS=1, **outs))
    assert "MOISTURE_RASTER" in msg and "from 150 to 1250" in msg
    assert os.listdir(t) == []
    # a coarser snow raster (20 m cells, warped onto the 10 m grid) with a negative depth
    snow = np.zeros((NROWS // 2, NCOLS // 2), "float32")
    snow[0, 0] = -0.5
    coarse = make_raster(data["tmp"] / "snow20.tif", snow, cell=2 * CELL)
    msg = error_of(run_alg, "costsurface", params(data, SNOW_DEPTH_RASTER=coarse, **outs))
    assert "SNOW_DEPTH_RASTER" in msg and "from -0.5 to 0" in msg
    assert os.listdir(t) == []


def test_components_add_up_to_the_resistance(run_alg, data):
    """OUTPUT_COMPONENTS: three bands named rolling_kn, obstacle_kn, snow_kn adding up to F_b on every go
    cell, nodata on every no-go cell; off by default."""
    t = data["tmp"]
    out = run_alg("costsurface", params(data, SNOW_DEPTH_M=0.2, OBSTACLE_M_PER_M=0.05,
                                        OUTPUT_COMPONENTS=str(t / "comp.tif")))
    ds = gdal.Open(out["OUTPUT_COMPONENTS"])
    assert [ds.GetRasterBand(i).GetDescription() for i in (1, 2, 3)] == ["rolling_kn", "obstacle_kn", "snow_kn"]
    ds = None
    res = read(out["OUTPUT_RESISTANCE"])
    bands = [read(out["OUTPUT_COMPONENTS"], i) for i in (1, 2, 3)]
    go = np.isfinite(res)
    assert go.any() and (~go).any()
    np.testing.assert_allclose((bands[0] + bands[1] + bands[2])[go], res[go], rtol=1e-6)
    assert all(np.isnan(b[~go]).all() for b in bands)
    assert (bands[1][go] > 0).all() and (bands[2][go] > 0).all()
    plain = run_alg("costsurface", params(data, SNOW_DEPTH_M=0.2, OBSTACLE_M_PER_M=0.05))
    assert not plain.get("OUTPUT_COMPONENTS")


def test_dask_scheduler_outputs_identical(run_alg, data):
    """DASK_SCHEDULER local:2 (a real local cluster, worker processes on 127.0.0.1) and the in-process run
    write the same cells, bit for bit; the unknown soil codes of a worker's block are listed as in-process."""
    names = ["OUTPUT_RESISTANCE", "OUTPUT_FRICTION", "OUTPUT_REASON", "OUTPUT_SAFE_LOAD", "OUTPUT_SINKAGE",
             "OUTPUT_CHAINS", "OUTPUT_DISADVANTAGE", "OUTPUT_ROLLING_COEFF"]
    runs = []
    for scheduler, ext in (("", "tif"), ("local:2", "tif"), ("local:2", "vrt")):
        t = data["tmp"] / f"s{len(runs)}"
        t.mkdir()
        out = run_alg("costsurface", params(data, BLOCK_ROWS=2, DASK_SCHEDULER=scheduler,
                                            **{n: str(t / f"{n}.{ext}") for n in names}))
        runs.append({n: gdal.Open(out[n]).ReadAsArray().tobytes() for n in names})
        if ext == "vrt":
            assert rio.read_metadata_item(out["OUTPUT_RESISTANCE"], "TM_MACHINE")
            assert sorted(os.listdir(t)) == sorted([f"{n}.vrt" for n in names] + [f"{n}_tiles" for n in names])
    assert runs[0] == runs[1] == runs[2]
    soil = soil_array()
    soil[5, 3] = 99
    path = make_raster(data["tmp"] / "bad_soil.tif", soil, nodata=0)
    assert "99" in error_of(run_alg, "costsurface", params(data, SOIL=path, BLOCK_ROWS=1, DASK_SCHEDULER="local:1"))


@pytest.mark.parametrize("scheduler", ["", "local:1"])
def test_vrt_outputs_removed_when_the_run_fails_after_the_blocks(run_alg, data, monkeypatch, scheduler):
    """Every block written and the VRTs built, then the run fails (here: its report): no VRT, no tile
    folder, no hidden file of the run is left in the output folder."""
    from terrain_mobility.algorithms.costsurface import CostSurfaceAlgorithm

    def broken(self, req, run, stats):
        raise ValueError("the report failed")

    monkeypatch.setattr(CostSurfaceAlgorithm, "_report", broken)
    t = data["tmp"] / f"fails_after_blocks{len(scheduler)}"
    t.mkdir()
    p = params(data, BLOCK_ROWS=8, DASK_SCHEDULER=scheduler,
               **{n: str(t / f"{n}.vrt") for n in ("OUTPUT_RESISTANCE", "OUTPUT_FRICTION", "OUTPUT_REASON")})
    assert "the report failed" in error_of(run_alg, "costsurface", p)
    assert os.listdir(t) == []


@pytest.mark.parametrize("scheduler, words", [
    ("local:0", "is not a Dask scheduler"),
    ("tcp//localhost", "is not a Dask scheduler"),
    ("tcp://127.0.0.1:9", "cannot reach the Dask scheduler"),
])
def test_bad_dask_scheduler_refused_without_output(run_alg, data, scheduler, words):
    t = data["tmp"] / "bad_scheduler"
    t.mkdir()
    p = params(data, DASK_SCHEDULER=scheduler, **{n: str(t / f"{n}.tif") for n in (
        "OUTPUT_RESISTANCE", "OUTPUT_FRICTION", "OUTPUT_REASON", "OUTPUT_SAFE_LOAD", "OUTPUT_CHAINS",
        "OUTPUT_ROLLING_COEFF", "OUTPUT_SINKAGE", "OUTPUT_DISADVANTAGE")})
    msg = error_of(run_alg, "costsurface", p)
    assert "DASK_SCHEDULER" in msg and words in msg
    assert os.listdir(t) == []


def test_headless_entry_point_equals_the_algorithm(run_alg, data):
    """scripts/costsurface_headless.sh (Debian's python3, no QGIS imported) with the algorithm's parameter
    names and a machine JSON writes the algorithm's cells bit for bit, on a local Dask cluster too."""
    import subprocess
    import sys

    from terrain_mobility.model.machine_io import write_machine_file

    t = data["tmp"]
    machine = t / "machine.json"
    write_machine_file(MACHINE, machine)
    common = {"DEM": data["dem"], "SOIL": data["soil"], "MOISTURE_PCT": 150.0, "SNOW_DEPTH_M": 0.3,
              "FROST_DEPTH_RASTER": data["frost"], "ICE_BLUE_CM": 40.0, "CHAINS": True, "BLOCK_ROWS": 2}
    names = ["OUTPUT_RESISTANCE", "OUTPUT_FRICTION", "OUTPUT_REASON", "OUTPUT_SINKAGE"]
    out = run_alg("costsurface", {**common, "PRESET": "jd1110d", **{n: str(t / f"alg_{n}.tif") for n in names}})
    script = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(__file__))), "scripts",
                          "costsurface_headless.sh")
    for scheduler in ("", "local:2"):
        args = [f"{k}={v}" for k, v in common.items()] + [f"MACHINE_FILE={machine}", f"DASK_SCHEDULER={scheduler}"]
        args += [f"{n}={t / f'cli_{n}.tif'}" for n in names]
        env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
        proc = subprocess.run(["bash", script, *args], capture_output=True, text=True, env=env, check=False)
        assert proc.returncode == 0, proc.stderr
        for n in names:
            assert gdal.Open(str(t / f"cli_{n}.tif")).ReadAsArray().tobytes() == \
                gdal.Open(out[n]).ReadAsArray().tobytes(), n
    assert rio.read_metadata_item(str(t / "cli_OUTPUT_RESISTANCE.tif"), "TM_MACHINE") == rio.read_metadata_item(
        out["OUTPUT_RESISTANCE"], "TM_MACHINE")
    bad = subprocess.run(["bash", script, f"DEM={data['dem']}", f"SOIL={data['soil']}", f"MACHINE_FILE={machine}",
                          "DASK_SCHEDULER=local:0", f"OUTPUT_REASON={t / 'x.tif'}"], capture_output=True, text=True,
                         env=env, check=False)
    assert bad.returncode == 2 and "local:N" in bad.stderr and not (t / "x.tif").exists()
    probe = "import sys; import terrain_mobility.engine.costsurface_headless; " \
            "print(sorted(m for m in sys.modules if m.split('.')[0] in ('qgis', 'PyQt5')))"
    pkg = str(rio.__file__).rsplit("/terrain_mobility/", 1)[0]
    seen = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True,
                          env={**env, "PYTHONPATH": pkg})
    assert seen.stdout.strip() == "[]"


def test_qgis_process_local_cluster_equals_in_process(qgis_process, run_alg, data):
    """qgis_process (whose sys.executable is not a Python) with DASK_SCHEDULER=local:2 and .vrt outputs
    writes the in-process cells; a malformed scheduler is refused naming it."""
    t = data["tmp"]
    names = ["OUTPUT_RESISTANCE", "OUTPUT_FRICTION", "OUTPUT_REASON"]
    common = {"DEM": data["dem"], "SOIL": data["soil"], "PRESET": "jd1110d", "MOISTURE_PCT": 150.0,
              "FROST_DEPTH_RASTER": data["frost"], "BLOCK_ROWS": 2}
    out = run_alg("costsurface", {**common, **{n: str(t / f"in_{n}.tif") for n in names}})
    qgis_process("costsurface", {**common, "DASK_SCHEDULER": "local:2", **{n: str(t / f"qp_{n}.vrt") for n in names}})
    for n in names:
        assert gdal.Open(str(t / f"qp_{n}.vrt")).ReadAsArray().tobytes() == gdal.Open(out[n]).ReadAsArray().tobytes()
    bad = {n: str(t / f"bad_{n}.tif") for n in names}
    proc = qgis_process("costsurface", {**common, "DASK_SCHEDULER": "tcp:/x", **bad}, expect_ok=False)
    assert proc.returncode != 0 and "DASK_SCHEDULER: 'tcp:/x' is not a Dask scheduler" in proc.stdout + proc.stderr
    assert not [p for p in bad.values() if os.path.exists(p)]
