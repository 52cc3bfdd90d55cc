"""The catalogue of bad inputs (issue 16, item 3): one table per algorithm.

Each row is a bad input a tired user may give, and what must happen: a refusal naming the parameter
(every listed text must be in the message, and no output file may appear), or a run that succeeds with
a warning in the log (every listed text in one warning).  Well-handled cases are listed too, so the
tables are the catalogue.
"""

import math

import numpy as np
import pytest
from osgeo import ogr, osr
from qgis.core import QgsProcessingException, QgsProcessingFeedback

from tests import gisdata

X0, Y0, CELL = 380000.0, 6670000.0, 10.0
SHAPE = (6, 8)
SAND = 3
REFUSE, WARN = "refuse", "warn"


class Feedback(QgsProcessingFeedback):
    """Keeps the warnings and errors of a run."""

    def __init__(self):
        super().__init__()
        self.warnings = []

    def pushWarning(self, text):  # noqa: N802
        self.warnings.append(text)
        super().pushWarning(text)

    def reportError(self, text, fatalError=False):  # noqa: N802, N803
        self.warnings.append(text)
        super().reportError(text, fatalError)


def _raster(path, arr, nodata=-9999.0, epsg=3067):
    return gisdata.make_raster(path, np.asarray(arr), X0, Y0, CELL, epsg, nodata)


def _layer(path, kind, rows, fields=()):
    """A GPKG of ``kind`` ("point", "line", "polygon") features: rows of (wkt, values of ``fields``)."""
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(3067)
    ds = ogr.GetDriverByName("GPKG").CreateDataSource(str(path))
    gtype = {"point": ogr.wkbPoint, "line": ogr.wkbLineString, "polygon": ogr.wkbPolygon}[kind]
    lyr = ds.CreateLayer("layer", srs, gtype)
    for name, ftype in fields:
        lyr.CreateField(ogr.FieldDefn(name, ftype))
    for wkt, values in rows:
        f = ogr.Feature(lyr.GetLayerDefn())
        f.SetGeometry(ogr.CreateGeometryFromWkt(wkt))
        for (name, _t), v in zip(fields, values):
            f.SetField(name, v)
        lyr.CreateFeature(f)
    ds = None
    return str(path)


def _xy(r, c):
    return X0 + (c + 0.5) * CELL, Y0 - (r + 0.5) * CELL


def _box(c0, c1, r0, r1):
    x0, x1, y0, y1 = X0 + c0 * CELL, X0 + c1 * CELL, Y0 - r0 * CELL, Y0 - r1 * CELL
    return f"POLYGON(({x0} {y0},{x1} {y0},{x1} {y1},{x0} {y1},{x0} {y0}))"


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    d = tmp_path_factory.mktemp("bad_inputs")
    rr, cc = np.mgrid[0:SHAPE[0], 0:SHAPE[1]]
    dem = (100.0 + 0.2 * cc + 0.1 * rr).astype("float32")
    soil = np.full(SHAPE, SAND, "int16")
    half_soil = soil.copy()
    half_soil[:, 4:] = -1
    float_soil = soil.astype("float32")
    float_soil[2, 3] = 3.5
    unknown_soil = soil.copy()
    unknown_soil[1, 1] = 99
    half_snow = np.full(SHAPE, 0.1, "float32")
    half_snow[:3, :] = -9999.0
    res = np.full(SHAPE, 20.0, "float32")
    neg = res.copy()
    neg[3, 3] = -5.0
    temps = d / "temps.csv"
    temps.write_text("date,temp_c\n2024-01-01,-5\n2024-01-02,-9999\n2024-01-03,-6\n", encoding="utf-8")
    unsorted = d / "unsorted.csv"
    unsorted.write_text("date,temp_c\n2024-01-02,-5\n2024-01-01,-6\n", encoding="utf-8")
    nan_machine = d / "nan_machine.json"
    nan_machine.write_text('{"machine": {"load_mass_kg": NaN}}', encoding="utf-8")
    typo_machine = d / "typo_machine.json"
    typo_machine.write_text('{"tyre_presure_kpa": 200}', encoding="utf-8")
    list_machine = d / "list_machine.json"
    list_machine.write_text("[1, 2]", encoding="utf-8")
    duplicate = d / "duplicate.csv"
    duplicate.write_text("date,temp_c\n2024-01-01,-5\n2024-01-01,-6\n", encoding="utf-8")
    text_temps = d / "text_temps.csv"
    text_temps.write_text("date,temp_c\n2024-01-01,-5\n2024-01-02,kylmä\n", encoding="utf-8")
    temps_ok = d / "temps_ok.csv"
    temps_ok.write_text("date,temp_c\n2024-01-01,-5\n2024-01-02,-6\n", encoding="utf-8")
    ring = _box(1, 3, 1, 3)
    text = ogr.OFTString
    return {
        "dir": d,
        "dem": _raster(d / "dem.tif", dem),
        "dem_nodata": _raster(d / "dem_nodata.tif", np.full(SHAPE, -9999.0, "float32")),
        "dem_4326": gisdata.make_raster(d / "dem_4326.tif", dem, 25.0, 60.0, 0.0001, 4326, -9999.0),
        "soil": _raster(d / "soil.tif", soil, nodata=-1),
        "half_soil": _raster(d / "half_soil.tif", half_soil, nodata=-1),
        "float_soil": _raster(d / "float_soil.tif", float_soil),
        "unknown_soil": _raster(d / "unknown_soil.tif", unknown_soil, nodata=-1),
        "half_snow": _raster(d / "half_snow.tif", half_snow),
        "neg_snow": _raster(d / "neg_snow.tif", np.full(SHAPE, -0.5, "float32")),
        "res": _raster(d / "res.tif", res),
        "res_neg": _raster(d / "res_neg.tif", neg),
        "res_nodata": _raster(d / "res_nodata.tif", np.full(SHAPE, -9999.0, "float32")),
        "temps": str(temps),
        "unsorted": str(unsorted),
        "nan_machine": str(nan_machine),
        "typo_machine": str(typo_machine),
        "list_machine": str(list_machine),
        "duplicate": str(duplicate),
        "text_temps": str(text_temps),
        "temps_ok": str(temps_ok),
        "no_points": _layer(d / "no_points.gpkg", "point", []),
        "polys": _layer(d / "polys.gpkg", "polygon", [(ring, [2.0, "a", 4.0, 3.0])],
                        [("coef", ogr.OFTReal), ("label", text), ("w", ogr.OFTReal), ("h", ogr.OFTReal)]),
        "points": _layer(d / "points.gpkg", "point", [("POINT({} {})".format(*_xy(1, 1)), [])]),
        "end_points": _layer(d / "end_points.gpkg", "point", [("POINT({} {})".format(*_xy(4, 6)), [])]),
        "lines": _layer(d / "lines.gpkg", "line", [("LINESTRING({} {},{} {})".format(*_xy(1, 1), *_xy(4, 6)), [])],
                        [("kind", text)]),
    }


def _check(run_alg, alg_id, params, kind, words, out_dir):
    """Run; a refusal must name every word and leave no file in ``out_dir``, a warning must name every word."""
    feedback = Feedback()
    if kind == REFUSE:
        with pytest.raises(QgsProcessingException) as err:
            run_alg(alg_id, params, feedback=feedback)
        msg = str(err.value)
        for w in words:
            assert w in msg, msg
        assert sorted(p.name for p in out_dir.iterdir()) == [], "outputs written although refused"
        return msg
    run_alg(alg_id, params, feedback=feedback)
    assert any(all(w in text for w in words) for text in feedback.warnings), feedback.warnings
    return feedback.warnings


def _resolve(data, overrides):
    """Values "@name" are paths of the ``data`` fixture."""
    return {k: data[v[1:]] if isinstance(v, str) and v.startswith("@") else v for k, v in overrides.items()}


# ------------------------------------------------------------------------------------ costsurface

COSTSURFACE = [
    ("5 kPa tyres", {"INFLATION_PRESSURE_KPA": 5}, REFUSE,
     ["INFLATION_PRESSURE_KPA", "tyre deflection", "not below the tyre radius 0.655 m"]),
    ("NaN in machine file", {"MACHINE_FILE": "@nan_machine"}, REFUSE, ["MACHINE_FILE", "load_mass_kg", "finite"]),
    ("2.5 wheels", {"WHEELS_PER_AXLE": 2.5}, REFUSE, ["WHEELS_PER_AXLE: 2.5 is not a whole number"]),
    ("text as a number", {"TARE_MASS_KG": "20 000"}, REFUSE, ["TARE_MASS_KG: '20 000' is not a number"]),
    ("negative moisture", {"MOISTURE_PCT": -5}, REFUSE, ["MOISTURE_PCT", "-5"]),
    ("negative snow raster", {"SNOW_DEPTH_RASTER": "@neg_snow"}, REFUSE, ["SNOW_DEPTH_RASTER", "-0.5"]),
    ("broken disadvantage expression", {"DISADVANTAGE": "@polys", "DISADVANTAGE_FIELD": '"coef" *'}, REFUSE,
     ["DISADVANTAGE_FIELD", "cannot be read"]),
    ("misspelt disadvantage field", {"DISADVANTAGE": "@polys", "DISADVANTAGE_FIELD": '"cofe" * 2'}, REFUSE,
     ["DISADVANTAGE_FIELD", '"cofe"', "coef"]),
    ("disadvantage uses HOUR", {"DISADVANTAGE": "@polys", "DISADVANTAGE_FIELD": '"coef" * "HOUR" / 12'}, None,
     []),
    ("text disadvantage", {"DISADVANTAGE": "@polys", "DISADVANTAGE_FIELD": '"label"'}, REFUSE,
     ["DISADVANTAGE_FIELD", "'a' is not a number"]),
    ("disadvantage as lines", {"DISADVANTAGE": "@lines"}, REFUSE,
     ["DISADVANTAGE: the layer has line geometries; give a polygon layer"]),
    ("water as points", {"WATER": "@points"}, REFUSE, ["WATER: the layer has point geometries"]),
    ("clearance without a field", {"CLEARANCE": "@polys"}, REFUSE, ["CLEARANCE_WIDTH_FIELD"]),
    ("misspelt clearance field", {"CLEARANCE": "@polys", "CLEARANCE_WIDTH_FIELD": "width"}, REFUSE,
     ["CLEARANCE_WIDTH_FIELD: CLEARANCE has no field 'width'"]),
    ("text clearance field", {"CLEARANCE": "@polys", "CLEARANCE_HEIGHT_FIELD": "label"}, REFUSE,
     ["CLEARANCE_HEIGHT_FIELD: the field 'label' of CLEARANCE is not numeric"]),
    ("fractional soil code", {"SOIL": "@float_soil"}, REFUSE, ["SOIL: 3.5 is not a whole soil code"]),
    ("soil code not in the table", {"SOIL": "@unknown_soil"}, REFUSE, ["SOIL", "not in the soil table", "99"]),
    ("two soil inputs", {"SOIL_VECTOR": "@polys", "SOIL_FIELD": "coef"}, REFUSE, ["exactly one soil input"]),
    ("soil polygons as lines", {"SOIL": None, "SOIL_VECTOR": "@lines", "SOIL_FIELD": "kind"}, REFUSE,
     ["SOIL_VECTOR: the layer has line geometries"]),
    ("DEM all nodata", {"DEM": "@dem_nodata"}, REFUSE, ["DEM: every cell is nodata"]),
    ("geographic DEM", {"DEM": "@dem_4326"}, REFUSE, ["geographic CRS"]),
    ("soil covers half the DEM", {"SOIL": "@half_soil"}, WARN, ["SOIL covers 50.0 % of the DEM"]),
    ("snow raster covers half the DEM", {"SNOW_DEPTH_RASTER": "@half_snow"}, WARN,
     ["SNOW_DEPTH_RASTER covers 50.0 %"]),
    ("missing soil table", {"SOIL_TABLE": "/nonexistent/soils.csv"}, REFUSE, ["SOIL_TABLE"]),
    ("hour 25", {"HOUR": 25}, REFUSE, ["HOUR: 25 is outside the accepted range"]),
    ("unknown snow density", {"SNOW_DENSITY": "medium"}, REFUSE, ["SNOW_DENSITY: 'medium' is not one of"]),
    ("zero block rows", {"BLOCK_ROWS": 0}, REFUSE, ["BLOCK_ROWS: 0 is outside the accepted range"]),
    ("text file as DEM", {"DEM": "@temps"}, REFUSE, ["DEM"]),
    ("unknown soil code list", {"SOIL_CODE_LIST": "nonsense"}, REFUSE,
     ["SOIL_CODE_LIST: 'nonsense' is not one of the choices"]),
    ("misspelt scheduler", {"DASK_SCHEDULER": "locl:2"}, REFUSE, ["DASK_SCHEDULER: 'locl:2' is not a Dask scheduler"]),
    ("negative disadvantage", {"DISADVANTAGE": "@polys", "DISADVANTAGE_FIELD": "-1"}, REFUSE,
     ["DISADVANTAGE_FIELD", "must be a number 0"]),
]


@pytest.mark.parametrize("overrides, kind, words", [r[1:] for r in COSTSURFACE], ids=[r[0] for r in COSTSURFACE])
def test_costsurface(run_alg, data, tmp_path, overrides, kind, words):
    params = {"DEM": data["dem"], "SOIL": data["soil"], "OUTPUT_RESISTANCE": str(tmp_path / "res.tif"),
              "OUTPUT_FRICTION": str(tmp_path / "fric.tif"), "OUTPUT_REASON": str(tmp_path / "reason.tif")}
    params.update(_resolve(data, overrides))
    if kind is None:  # a good input next to the bad ones: it runs
        run_alg("costsurface", params)
        return
    _check(run_alg, "costsurface", params, kind, words, tmp_path)


def test_costsurface_no_passable_cell_with_nodata_resistance(run_alg, data, tmp_path):
    """Reason 0 (passable) exactly where the resistance has a value, on a run with low tyre pressure
    (the 5 kPa machine that broke this is refused above; the model's own property test is in tests/unit)."""
    from osgeo import gdal

    out = run_alg("costsurface", {"DEM": data["dem"], "SOIL": data["soil"], "INFLATION_PRESSURE_KPA": 200,
                                  "OUTPUT_RESISTANCE": str(tmp_path / "res.tif"),
                                  "OUTPUT_FRICTION": str(tmp_path / "fric.tif"),
                                  "OUTPUT_REASON": str(tmp_path / "reason.tif")})
    reason = gdal.Open(out["OUTPUT_REASON"]).ReadAsArray()
    ds = gdal.Open(out["OUTPUT_RESISTANCE"])
    res, nodata = ds.ReadAsArray(), ds.GetRasterBand(1).GetNoDataValue()
    assert np.all((reason == 0) == (res != nodata))


# ------------------------------------------------------------------------------------ frostdepth

FROSTDEPTH = [
    ("-9999 in the series", {"TEMPERATURES": "@temps"}, REFUSE,
     ["TEMP_FIELD", "row 2 (2024-01-02)", "-9999 °C", "missing-value code"]),
    ("unsorted series", {"TEMPERATURES": "@unsorted"}, REFUSE, ["DATE_FIELD", "sort the series"]),
    ("misspelt temperature column", {"TEMPERATURES": "@temps", "TEMP_FIELD": "temp"}, REFUSE,
     ["TEMP_FIELD: TEMPERATURES has no field 'temp'"]),
    ("no weather", {}, REFUSE, ["Give the weather"]),
    ("both weathers", {"TEMPERATURES": "@unsorted", "COLD_CONTENT_CH": 1000}, REFUSE, ["not both"]),
    ("negative cold content", {"COLD_CONTENT_CH": -100}, REFUSE, ["COLD_CONTENT_CH", "-100"]),
    ("bad date", {"COLD_CONTENT_CH": 1000, "DATE": "2024-13-01"}, REFUSE, ["DATE"]),
    ("fractional soil code", {"SOIL": "@float_soil", "COLD_CONTENT_CH": 1000}, REFUSE,
     ["SOIL: 3.5 is not a whole soil code"]),
    ("soil code not in the table", {"SOIL": "@unknown_soil", "COLD_CONTENT_CH": 1000}, REFUSE,
     ["SOIL", "not in the soil table", "99"]),
    ("soil all nodata", {"SOIL": "@dem_nodata", "COLD_CONTENT_CH": 1000}, WARN, ["No cell has a soil code"]),
    ("cold raster covers half the soil", {"COLD_CONTENT_RASTER": "@half_snow"}, WARN,
     ["COLD_CONTENT_RASTER covers 50.0 % of the soil cells; the other 24 cell(s) are nodata"]),
    ("snow raster covers half the soil", {"COLD_CONTENT_CH": 1000, "SNOW_DEPTH_RASTER": "@half_snow"}, WARN,
     ["SNOW_DEPTH_RASTER covers 50.0 %", "use SNOW_DEPTH_M = 0 m"]),
    ("soil polygons cover part of the grid", {"SOIL": None, "SOIL_VECTOR": "@polys", "SOIL_FIELD": "coef",
                                              "GRID": "@dem", "COLD_CONTENT_CH": 1000}, WARN,
     ["SOIL_VECTOR covers 8.3 % of the GRID cells; the other 44 cell(s) are nodata"]),
    ("duplicate date", {"TEMPERATURES": "@duplicate"}, REFUSE, ["DATE_FIELD", "duplicate date 2024-01-01"]),
    ("text temperature", {"TEMPERATURES": "@text_temps"}, REFUSE, ["TEMP_FIELD", "not a number: 'kylmä'"]),
    ("day outside the series", {"TEMPERATURES": "@temps_ok", "DATE": "2025-01-01"}, REFUSE,
     ["DATE", "outside the temperature series"]),
    ("snow depth 50 m", {"COLD_CONTENT_CH": 1000, "SNOW_DEPTH_M": 50}, REFUSE, ["SNOW_DEPTH_M"]),
    ("negative cold content raster", {"COLD_CONTENT_RASTER": "@neg_snow"}, REFUSE,
     ["COLD_CONTENT_RASTER", "negative"]),
]


@pytest.mark.parametrize("overrides, kind, words", [r[1:] for r in FROSTDEPTH], ids=[r[0] for r in FROSTDEPTH])
def test_frostdepth(run_alg, data, tmp_path, overrides, kind, words):
    params = {"SOIL": data["soil"], "OUTPUT_FROST_DEPTH": str(tmp_path / "frost.tif"),
              "OUTPUT_THAW_DEPTH": str(tmp_path / "thaw.tif"), "OUTPUT_SEASON_TABLE": str(tmp_path / "s.csv"),
              "OUTPUT_HTML": str(tmp_path / "r.html")}
    params.update(_resolve(data, overrides))
    _check(run_alg, "frostdepth", params, kind, words, tmp_path)


# ------------------------------------------------------------------------------------ icebearing

ICEBEARING = [
    ("lakes as points", {"WATER": "@points"}, REFUSE, ["WATER: the layer has point geometries"]),
    ("misspelt ice field", {"ICE_BLUE_FIELD": "blue"}, REFUSE, ["ICE_BLUE_FIELD: WATER has no field 'blue'"]),
    ("text ice field", {"ICE_BLUE_FIELD": "label"}, REFUSE, ["ICE_BLUE_FIELD: the field 'label'", "not numeric"]),
    ("air temperature out of range", {"AIR_TEMP_C": 80}, REFUSE, ["AIR_TEMP_C"]),
    ("negative thaw days", {"THAW_DAYS": -1}, REFUSE, ["THAW_DAYS"]),
    ("5 kPa tyres", {"INFLATION_PRESSURE_KPA": 5}, REFUSE, ["INFLATION_PRESSURE_KPA", "tyre deflection"]),
    ("NaN in machine file", {"MACHINE_FILE": "@nan_machine"}, REFUSE, ["MACHINE_FILE", "finite"]),
]


@pytest.mark.parametrize("overrides, kind, words", [r[1:] for r in ICEBEARING], ids=[r[0] for r in ICEBEARING])
def test_icebearing(run_alg, data, tmp_path, overrides, kind, words):
    params = {"WATER": data["polys"], "OUTPUT": str(tmp_path / "ice.gpkg")}
    params.update(_resolve(data, overrides))
    _check(run_alg, "icebearing", params, kind, words, tmp_path)


# ------------------------------------------------------------------------------------ optimalroute

OPTIMALROUTE = [
    ("negative resistance", {"RESISTANCE": "@res_neg"}, REFUSE, ["RESISTANCE: 1 cell(s) are negative (lowest -5)"]),
    ("resistance all nodata", {"RESISTANCE": "@res_nodata"}, REFUSE, ["RESISTANCE has no passable cell"]),
    ("lines as start points", {"START_POINTS": "@lines"}, REFUSE,
     ["START_POINTS: the layer has line geometries; give a point layer"]),
    ("polygons as end points", {"END_POINTS": "@polys"}, REFUSE, ["END_POINTS: the layer has polygon geometries"]),
    ("DEM all nodata", {"DEM": "@dem_nodata"}, REFUSE, ["DEM: every cell is nodata"]),
    ("geographic DEM", {"DEM": "@dem_4326"}, REFUSE, ["geographic CRS"]),
    ("negative disadvantage raster", {"DISADVANTAGE": "@res_neg"}, REFUSE, ["DISADVANTAGE", "negative"]),
    ("lateral limit below 0", {"LATERAL_LIMIT_DEG": -3}, REFUSE, ["LATERAL_LIMIT_DEG: -3 is outside"]),
    ("5 kPa tyres", {"INFLATION_PRESSURE_KPA": 5}, REFUSE, ["INFLATION_PRESSURE_KPA", "tyre deflection"]),
    ("2.5 wheels", {"WHEELS_PER_AXLE": 2.5}, REFUSE, ["WHEELS_PER_AXLE: 2.5 is not a whole number"]),
    ("empty start layer", {"START_POINTS": "@no_points"}, REFUSE, ["START_POINTS", "no features"]),
    ("negative alternatives", {"ALTERNATIVES": -1}, REFUSE, ["ALTERNATIVES: -1 is outside"]),
    ("risk limit above 1", {"MAX_P_NOGO": 1.5}, REFUSE, ["MAX_P_NOGO: 1.5 is outside"]),
    ("NaN corridor", {"CORRIDOR_PCT": float("nan")}, REFUSE, ["CORRIDOR_PCT: nan is not a finite number"]),
    ("risk raster of negative probabilities", {"P_NOGO": "@res_neg"}, REFUSE, ["P_NOGO"]),
    ("4 neighbours", {"NEIGHBOURS": "4"}, REFUSE, ["NEIGHBOURS: '4' is not one of the choices: 8, 16"]),
    ("cost in money", {"COST": "money"}, REFUSE, ["COST: 'money' is not one of the choices"]),
]


@pytest.mark.parametrize("overrides, kind, words", [r[1:] for r in OPTIMALROUTE],
                         ids=[r[0] for r in OPTIMALROUTE])
def test_optimalroute(run_alg, data, tmp_path, overrides, kind, words):
    params = {"DEM": data["dem"], "RESISTANCE": data["res"], "START_POINTS": data["points"],
              "END_POINTS": data["end_points"], "OUTPUT_ROUTES": str(tmp_path / "routes.gpkg"),
              "OUTPUT_ACCUMULATED": str(tmp_path / "acc.tif"), "OUTPUT_BACKLINK": str(tmp_path / "back.tif")}
    params.update(_resolve(data, overrides))
    _check(run_alg, "optimalroute", params, kind, words, tmp_path)


# ------------------------------------------------------------------------------------ standstoroad

STANDSTOROAD = [
    ("negative resistance", {"RESISTANCE": "@res_neg"}, REFUSE, ["RESISTANCE: 1 cell(s) are negative"]),
    ("stands as points", {"STANDS": "@points"}, REFUSE, ["STANDS: the layer has point geometries"]),
    ("roads as polygons", {"ROADS": "@polys"}, REFUSE, ["ROADS: the layer has polygon geometries"]),
    ("broken road filter", {"ROAD_FILTER": '"kind" ='}, REFUSE, ["ROAD_FILTER"]),
    ("misspelt road filter field", {"ROAD_FILTER": "\"knid\" = 'track'"}, REFUSE, ["ROAD_FILTER", '"knid"']),
    ("misspelt weight field", {"WEIGHT_FIELD": "volume"}, REFUSE, ["WEIGHT_FIELD: STANDS has no field 'volume'"]),
    ("DEM all nodata", {"DEM": "@dem_nodata"}, REFUSE, ["DEM: every cell is nodata"]),
    ("5 kPa tyres", {"INFLATION_PRESSURE_KPA": 5}, REFUSE, ["INFLATION_PRESSURE_KPA", "tyre deflection"]),
    ("unknown haulage centre", {"CENTRE": "middle"}, REFUSE, ["CENTRE: 'middle' is not one of the choices"]),
    ("text weight field", {"WEIGHT_FIELD": "label"}, REFUSE, ["WEIGHT_FIELD: the field 'label'", "not numeric"]),
    ("zero halo", {"MAX_FORWARDING_M": 0, "TILE_SIZE_M": 100}, REFUSE, ["MAX_FORWARDING_M: 0 m is not a length > 0 m"]),
    ("negative halo", {"MAX_FORWARDING_M": -50}, REFUSE, ["MAX_FORWARDING_M"]),
    ("negative tile size", {"TILE_SIZE_M": -100}, REFUSE, ["TILE_SIZE_M"]),
    ("text tile size", {"TILE_SIZE_M": "big"}, REFUSE, ["TILE_SIZE_M"]),
    ("NaN halo", {"MAX_FORWARDING_M": "nan", "TILE_SIZE_M": 100}, REFUSE, ["MAX_FORWARDING_M"]),
    ("infinite tile size", {"TILE_SIZE_M": "inf"}, REFUSE, ["TILE_SIZE_M"]),
    ("misspelt scheduler", {"DASK_SCHEDULER": "locl:2"}, REFUSE, ["DASK_SCHEDULER: 'locl:2' is not a Dask scheduler"]),
    ("unreachable scheduler", {"DASK_SCHEDULER": "tcp://127.0.0.1:9"}, REFUSE,
     ["DASK_SCHEDULER: cannot reach the Dask scheduler at tcp://127.0.0.1:9"]),
    ("halo larger than the DEM", {"MAX_FORWARDING_M": 1e6, "TILE_SIZE_M": 100}, WARN,
     ["MAX_FORWARDING_M = 1e+06 m is larger than the DEM"]),
    ("halo under 3 cells", {"MAX_FORWARDING_M": 1, "TILE_SIZE_M": 100}, WARN,
     ["MAX_FORWARDING_M = 1 m is less than 3 cells"]),
]


@pytest.mark.parametrize("overrides, kind, words", [r[1:] for r in STANDSTOROAD],
                         ids=[r[0] for r in STANDSTOROAD])
def test_standstoroad(run_alg, data, tmp_path, overrides, kind, words):
    params = {"DEM": data["dem"], "RESISTANCE": data["res"], "STANDS": data["polys"], "ROADS": data["lines"],
              "OUTPUT_ROUTES": str(tmp_path / "routes.gpkg"), "OUTPUT_STANDS": str(tmp_path / "stands.gpkg"),
              "OUTPUT_LANDINGS": str(tmp_path / "landings.gpkg")}
    params.update(_resolve(data, overrides))
    _check(run_alg, "standstoroad", params, kind, words, tmp_path)


# ------------------------------------------------------------------------------------ machinereport

MACHINEREPORT = [
    ("5 kPa tyres", {"INFLATION_PRESSURE_KPA": 5}, REFUSE,
     ["INFLATION_PRESSURE_KPA", "inflation_pressure_front_kpa = 5 kPa gives a tyre deflection of 1.03 m"]),
    ("NaN in machine file", {"MACHINE_FILE": "@nan_machine"}, REFUSE,
     ["MACHINE_FILE", "'load_mass_kg' must be a finite number"]),
    ("2.5 wheels", {"WHEELS_PER_AXLE": 2.5}, REFUSE, ["WHEELS_PER_AXLE: 2.5 is not a whole number"]),
    ("2.5 rear wheels", {"WHEELS_REAR": "2.5"}, REFUSE, ["WHEELS_REAR: 2.5 is not a whole number"]),
    ("infinite power", {"ENGINE_POWER_KW": math.inf}, REFUSE, ["ENGINE_POWER_KW: inf is not a finite number"]),
    ("NaN mass", {"TARE_MASS_KG": math.nan}, REFUSE, ["TARE_MASS_KG: nan is not a finite number"]),
    ("NaN as text", {"LOAD_MASS_KG": "NaN"}, REFUSE, ["LOAD_MASS_KG: NaN is not a finite number"]),
    ("missing machine file", {"MACHINE_FILE": "/nonexistent/m.json"}, REFUSE, ["MACHINE_FILE"]),
    ("negative mass", {"TARE_MASS_KG": -5}, REFUSE, ["TARE_MASS_KG"]),
    ("tyre wider than high", {"TYRE_WIDTH_M": 2.0, "TYRE_DIAMETER_M": 1.0}, REFUSE, ["smaller than"]),
    ("unknown preset", {"PRESET": "tractor9000"}, REFUSE, ["PRESET: 'tractor9000' is not one of the choices"]),
    ("unknown field in machine file", {"MACHINE_FILE": "@typo_machine"}, REFUSE,
     ["MACHINE_FILE", "Unknown machine field(s): tyre_presure_kpa"]),
    ("machine file not an object", {"MACHINE_FILE": "@list_machine"}, REFUSE, ["MACHINE_FILE", "JSON object"]),
    ("unknown machine type", {"MACHINE_TYPE": "tractor"}, REFUSE, ["MACHINE_TYPE: 'tractor' is not one of"]),
]


@pytest.mark.parametrize("overrides, kind, words", [r[1:] for r in MACHINEREPORT],
                         ids=[r[0] for r in MACHINEREPORT])
def test_machinereport(run_alg, data, tmp_path, overrides, kind, words):
    params = {"PRESET": "jd1110d", "OUTPUT_HTML": str(tmp_path / "r.html"),
              "OUTPUT_MACHINE_FILE": str(tmp_path / "m.json")}
    params.update(_resolve(data, overrides))
    _check(run_alg, "machinereport", params, kind, words, tmp_path)


# ------------------------------------------------------------------------------------ sensitivity

SENSITIVITY = [
    ("fractional soil code", {"SOIL_CODE": 3.5}, REFUSE, ["SOIL_CODE: 3.5 is not a whole number"]),
    ("soil code not in the table", {"SOIL_CODE": 99}, REFUSE, ["SOIL_CODE", "99"]),
    ("NaN in own values", {"VALUES": "INFLATION_PRESSURE_KPA=nan,300"}, REFUSE, ["VALUES", "INFLATION_PRESSURE_KPA"]),
    ("5 kPa in own values", {"VALUES": "INFLATION_PRESSURE_KPA=5,300"}, REFUSE,
     ["VALUES", "INFLATION_PRESSURE_KPA", "tyre deflection"]),
    ("5 kPa tyres", {"INFLATION_PRESSURE_KPA": 5}, REFUSE, ["INFLATION_PRESSURE_KPA", "tyre deflection"]),
    ("2.5 steps", {"STEPS": 2.5}, REFUSE, ["STEPS: 2.5 is not a whole number"]),
    ("negative range", {"RANGE_PCT": -5}, REFUSE, ["RANGE_PCT: -5 is outside the accepted range"]),
    ("unknown parameter in own values", {"VALUES": "FOO=1,2"}, REFUSE, ["VALUES", "unknown parameter 'FOO'"]),
    ("own values not numbers", {"VALUES": "INFLATION_PRESSURE_KPA=high"}, REFUSE,
     ["VALUES", "is not a list of numbers"]),
]


@pytest.mark.parametrize("overrides, kind, words", [r[1:] for r in SENSITIVITY], ids=[r[0] for r in SENSITIVITY])
def test_sensitivity(run_alg, data, tmp_path, overrides, kind, words):
    params = {"PRESET": "jd1110d", "SOIL_CODE": SAND, "PARAMETERS": ["INFLATION_PRESSURE_KPA"], "STEPS": 2,
              "OUTPUT_CSV": str(tmp_path / "s.csv"), "OUTPUT_HTML": str(tmp_path / "s.html")}
    params.update(_resolve(data, overrides))
    _check(run_alg, "sensitivity", params, kind, words, tmp_path)


# ------------------------------------------------------------------------------------ headless

def test_headless_refusals_name_the_parameter(qgis_process, data, tmp_path):
    """qgis_process passes every value as text: the same refusals, and no output."""
    proc = qgis_process("machinereport", {"PRESET": "jd1110d", "WHEELS_PER_AXLE": "2.5",
                                          "OUTPUT_HTML": str(tmp_path / "r.html")}, expect_ok=False)
    assert proc.returncode != 0
    assert "WHEELS_PER_AXLE: 2.5 is not a whole number" in proc.stdout + proc.stderr
    proc = qgis_process("optimalroute", {"DEM": data["dem"], "RESISTANCE": data["res"],
                                         "START_POINTS": data["lines"], "END_POINTS": data["end_points"],
                                         "OUTPUT_ROUTES": str(tmp_path / "r.gpkg"),
                                         "OUTPUT_ACCUMULATED": str(tmp_path / "a.tif"),
                                         "OUTPUT_BACKLINK": str(tmp_path / "b.tif")}, expect_ok=False)
    assert proc.returncode != 0
    text = proc.stdout + proc.stderr
    assert "START_POINTS: the layer has line geometries" in text
    assert "Traceback" not in text
    assert sorted(p.name for p in tmp_path.iterdir()) == []


# ------------------------------------------------------------------------------------ wetness, risk map

WETNESS = [
    ("negative stream area", {"STREAM_AREA_HA": -1}, REFUSE, ["STREAM_AREA_HA: -1 is outside"]),
    ("NaN stream area", {"STREAM_AREA_HA": float("nan")}, REFUSE, ["STREAM_AREA_HA: nan is not a finite number"]),
    ("geographic DEM", {"DEM": "@dem_4326"}, REFUSE, ["geographic CRS"]),
    ("water as points", {"WATER": "@points"}, REFUSE, ["WATER: the layer has point geometries"]),
    ("fractional soil code", {"SOIL": "@float_soil", "OUTPUT_MOISTURE": "@moisture_out"}, REFUSE,
     ["SOIL 'float_soil': 3.5 is not a whole soil code"]),
]


@pytest.mark.parametrize("overrides, kind, words", [r[1:] for r in WETNESS], ids=[r[0] for r in WETNESS])
def test_wetness(run_alg, data, tmp_path, overrides, kind, words):
    params = {"DEM": data["dem"], "OUTPUT_DTW": str(tmp_path / "dtw.tif"),
              "OUTPUT_FLOW_ACCUMULATION": str(tmp_path / "acc.tif"), "OUTPUT_STREAMS": str(tmp_path / "str.tif")}
    params.update(_resolve({**data, "moisture_out": str(tmp_path / "w.tif")}, overrides))
    _check(run_alg, "wetness", params, kind, words, tmp_path)


RISK = [
    ("no members", {"MEMBERS": 0}, REFUSE, ["MEMBERS: 0 is outside"]),
    ("2.5 members", {"MEMBERS": 2.5}, REFUSE, ["MEMBERS: 2.5 is not a whole number"]),
    ("negative moisture error", {"MOISTURE_SD_PCT": -2}, REFUSE, ["MOISTURE_SD_PCT: -2 is outside"]),
    ("NaN frost error", {"FROST_DEPTH_SD_M": float("nan")}, REFUSE, ["FROST_DEPTH_SD_M: nan is not a finite number"]),
    ("5 kPa tyres", {"INFLATION_PRESSURE_KPA": 5}, REFUSE, ["INFLATION_PRESSURE_KPA", "tyre deflection"]),
]


@pytest.mark.parametrize("overrides, kind, words", [r[1:] for r in RISK], ids=[r[0] for r in RISK])
def test_trafficabilityrisk(run_alg, data, tmp_path, overrides, kind, words):
    params = {"DEM": data["dem"], "SOIL": data["soil"], "MEMBERS": 5,
              **{o: str(tmp_path / f"{o.lower()}.tif") for o in
                 ("OUTPUT_P_NOGO", "OUTPUT_RESISTANCE_P50", "OUTPUT_RESISTANCE_P90", "OUTPUT_REASON_MODE")}}
    params.update(_resolve(data, overrides))
    _check(run_alg, "trafficabilityrisk", params, kind, words, tmp_path)
