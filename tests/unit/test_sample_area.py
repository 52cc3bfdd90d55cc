"""Tests of resources/sample_area.py: deterministic, realistic, in EPSG:3067, soil codes from soils.csv."""

import csv
import filecmp
import math

import numpy as np
import pytest
from osgeo import gdal, ogr, osr
from scipy import ndimage

from terrain_mobility.model.soil import load_soil_table
from terrain_mobility.resources import sample_area as sa

gdal.UseExceptions()

SMALL = (120, 150)  # rows, cols: a 1.5 × 1.2 km area, fast


def _raster(path):
    ds = gdal.Open(path)
    return ds.GetRasterBand(1).ReadAsArray(), ds.GetGeoTransform(), ds.GetProjection(), \
        ds.GetRasterBand(1).GetNoDataValue()


def _features(gpkg, layer):
    ds = ogr.Open(gpkg)
    lyr = ds.GetLayerByName(layer)
    return [(f.items(), f.GetGeometryRef().ExportToWkt()) for f in lyr]


@pytest.fixture(scope="module")
def default_area(tmp_path_factory):
    return sa.generate(str(tmp_path_factory.mktemp("area")))


def test_two_runs_are_identical(tmp_path):
    a = sa.generate(str(tmp_path / "a"), size=SMALL, seed=7)
    b = sa.generate(str(tmp_path / "b"), size=SMALL, seed=7)
    for key in ("dem", "soil", "volume", "temperatures"):
        assert filecmp.cmp(a[key], b[key], shallow=False), key
        if key != "temperatures":
            np.testing.assert_array_equal(_raster(a[key])[0], _raster(b[key])[0])
    for layer in ("stands", "roads", "water"):
        assert _features(a["gpkg"], layer) == _features(b["gpkg"], layer), layer


def test_another_seed_changes_the_noise(tmp_path):
    a = sa.generate(str(tmp_path / "a"), size=SMALL, seed=1)
    b = sa.generate(str(tmp_path / "b"), size=SMALL, seed=2)
    za, zb = _raster(a["dem"])[0], _raster(b["dem"])[0]
    assert not np.array_equal(za, zb)
    # only the micro-relief differs: at most the ±1.5 m noise twice, plus the bog/lake levels
    assert np.median(np.abs(za - zb)) < 3.0


def test_grid_crs_and_extent(default_area):
    z, gt, wkt, nodata = _raster(default_area["dem"])
    assert z.shape == (400, 500) and z.dtype == np.float32
    assert gt == (380000.0, 10.0, 0.0, 6674000.0, 0.0, -10.0)
    srs = osr.SpatialReference(wkt=wkt)
    srs.AutoIdentifyEPSG()
    assert srs.GetAuthorityCode(None) == "3067"
    assert nodata == sa.FLOAT_NODATA and not np.any(z == nodata)


def test_terrain_is_boreal_like(default_area):
    t = sa.terrain_arrays()
    z = t["dem"].astype(float)
    assert 80.0 <= z.min() and z.max() <= 160.0 and z.max() - z.min() > 50.0
    gy, gx = np.gradient(z, 10.0)
    slope_deg = np.degrees(np.arctan(np.hypot(gx, gy)))
    # some flanks exceed the 8.5° lateral limit of §3.1.1, but only a small share of the area
    assert 0.001 < np.mean(slope_deg > 8.5) < 0.05
    # the lake surface is level and the lowest ground; the bog is flat (±0.2 m)
    assert np.all(z[t["lake"]] == t["water_level_m"]) and t["water_level_m"] <= z.min() + 1e-6
    assert np.ptp(z[t["bog"]]) < 0.5
    assert np.median(slope_deg[t["bog"]]) < 0.5


def test_soil_codes_come_from_the_soil_table(default_area):
    soil, _, _, nodata = _raster(default_area["soil"])
    table = load_soil_table()
    names = {}
    with open(sa.__file__.replace("sample_area.py", "soils.csv"), encoding="utf-8") as fh:
        for row in csv.DictReader(fh):
            names[int(row["code"])] = row["name"]
    assert names[sa.SOIL_CODES["sandy_till"]] == "sandy till"
    assert names[sa.SOIL_CODES["silty_till"]] == "silty till"
    assert names[sa.SOIL_CODES["peat"]] == "peat"
    assert names[sa.SOIL_CODES["sand"]] == "sand"
    assert names[sa.SOIL_CODES["lean_clay"]] == "lean clay"
    codes = set(np.unique(soil).tolist())
    assert codes == set(sa.SOIL_CODES.values()) and nodata == 0
    assert table is not None
    t = sa.terrain_arrays()
    # till dominates the hills, peat fills the bog, mud lies under the lake
    high = t["dem"] > np.percentile(t["dem"], 80)
    assert np.mean(soil[high] == sa.SOIL_CODES["sandy_till"]) > 0.9
    assert np.all(soil[t["bog"]] == sa.SOIL_CODES["peat"])
    assert np.all(soil[t["lake"]] == sa.SOIL_CODES["mud"])


def test_fine_till_lies_in_the_hollows_coarse_till_on_the_ridges(default_area):
    # a Finnish till terrain: silty (fine-grained) till in the hollows and on the lower slopes, sandy till above
    soil, _, _, _ = _raster(default_area["soil"])
    z = sa.terrain_arrays()["dem"].astype(float)
    fine, coarse = soil == sa.SOIL_CODES["silty_till"], soil == sa.SOIL_CODES["sandy_till"]
    assert 0.15 < fine.sum() / (fine.sum() + coarse.sum()) < 0.5
    surroundings = ndimage.gaussian_filter(z, 20.0, mode="nearest")
    assert np.all(z[fine] < surroundings[fine] - sa.FINE_TILL_HOLLOW_M)
    assert np.median(z[fine]) < np.median(z[coarse]) and np.mean(z[coarse] - surroundings[coarse]) > 0.5
    # without it (the declared test cases' input) every till is sandy, and nothing else moves
    t0 = sa.terrain_arrays(fine_till=False)
    assert not np.any(t0["soil"] == sa.SOIL_CODES["silty_till"])
    np.testing.assert_array_equal(t0["soil"][~fine], soil[~fine])
    assert np.all(t0["soil"][fine] == sa.SOIL_CODES["sandy_till"])


def test_vector_layers(default_area):
    ds = ogr.Open(default_area["gpkg"])
    stands, roads, water = (ds.GetLayerByName(n) for n in ("stands", "roads", "water"))
    assert stands.GetFeatureCount() >= 60
    assert [stands.GetLayerDefn().GetFieldDefn(i).GetName() for i in range(stands.GetLayerDefn().GetFieldCount())] \
        == ["stand_id", "volume_m3", "main_species", "development_class", "area_ha", "soiltype", "drainagestate",
            "fertilityclass"]
    lake_feature = water.GetNextFeature()  # keep the feature alive while using its geometry
    lake = lake_feature.GetGeometryRef().Clone()
    ids = []
    for f in stands:
        g = f.GetGeometryRef()
        assert g.IsValid() and g.GetArea() > 1e4
        assert f["volume_m3"] > 0 and f["main_species"] in ("pine", "spruce", "birch")
        assert f["development_class"] in ("02", "03", "04", "05")
        assert math.isclose(f["area_ha"], g.GetArea() / 1e4, abs_tol=0.006)
        assert g.Intersection(lake).GetArea() < 1.0  # no stand lies on the lake
        ids.append(f["stand_id"])
    assert len(set(ids)) == len(ids)
    classes = {f["road_class"] for f in roads}
    assert classes == set(sa.ROAD_CLASSES)
    w = lake_feature
    assert w["blue_ice_cm"] > 0 and w["snow_ice_cm"] >= 0


def test_temperature_series_is_a_winter(default_area):
    with open(default_area["temperatures"], encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    assert list(rows[0]) == ["date", "temp_c", "snow_m"]
    temps = np.array([float(r["temp_c"]) for r in rows])
    snow = np.array([float(r["snow_m"]) for r in rows])
    dates = [r["date"] for r in rows]
    assert dates == sorted(dates) and len(set(dates)) == len(dates)
    assert temps.min() < -10.0 and temps[:5].mean() > 3.0 and temps[-10:].mean() > 5.0
    assert 0.15 < snow.max() < 0.8 and snow[0] == 0.0 and snow[-1] == 0.0


def test_cli_writes_the_files(tmp_path):
    assert sa.main([str(tmp_path), "--rows", "40", "--cols", "50"]) == 0
    for name in ("dem.tif", "soil.tif", "volume.tif", "sample_area.gpkg", "temperatures.csv", "sample_area.json"):
        assert (tmp_path / name).exists(), name
    assert _raster(str(tmp_path / "dem.tif"))[0].shape == (40, 50)


def test_stands_carry_metsakeskus_codes_matching_the_soil(default_area):
    """soiltype, drainagestate and fertilityclass are codes of the Metsäkeskus lists, and each stand's soiltype
    maps back (SOIL_CODE_LIST = metsakeskus) to the soils.csv code of the soil raster at its centroid."""
    from terrain_mobility.model.soil_codes import load_code_list, load_drainage_states

    codes, drainage = load_code_list(), load_drainage_states()
    to_soil = dict(zip(codes.codes.tolist(), codes.soil_code.tolist()))
    soil, gt, _, _ = _raster(default_area["soil"])
    ds = ogr.Open(default_area["gpkg"])
    seen = set()
    for f in ds.GetLayerByName("stands"):
        c = f.GetGeometryRef().Centroid()
        r, k = int((c.GetY() - gt[3]) / gt[5]), int((c.GetX() - gt[0]) / gt[1])
        assert to_soil[f["soiltype"]] == soil[min(r, soil.shape[0] - 1), min(k, soil.shape[1] - 1)], f["stand_id"]
        assert f["drainagestate"] in drainage.codes and 1 <= f["fertilityclass"] <= 8
        seen.add((f["soiltype"], f["drainagestate"]))
    assert (62, 6) in seen and (11, 1) in seen  # the bog's undrained mire and the till hills
    assert (21, 1) in seen  # stands on the fine till of the hollows
    for soil_code, (soiltype, _, _) in sa.METSAKESKUS_STANDS.items():
        assert to_soil[soiltype] == soil_code
