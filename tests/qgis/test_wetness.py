"""terrainmobility:wetness and the Metsäkeskus soil codes (issue 12 items 1–3) on small generated data."""

import numpy as np
import pytest
from osgeo import ogr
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
from terrain_mobility.model import hydrology
from terrain_mobility.model.moisture import moisture_from_dtw_pct
from terrain_mobility.model.soil import load_soil_table
from tests import gisdata
from tests.qgis.test_costsurface import make_polygons

X0, Y0, CELL = 380000.0, 6670000.0, 10.0
NR, NC = 30, 41
SOILS = load_soil_table()


def valley():
    """A V-valley along the columns' centre falling south: the channel is column NC // 2."""
    r, c = np.mgrid[0:NR, 0:NC]
    return (0.1 * CELL * np.abs(c - NC // 2) + 0.02 * CELL * (NR - 1 - r)).astype("float32")


def ring(c0, c1, r0, r1):
    return [(X0 + c0 * CELL, Y0 - r0 * CELL), (X0 + c1 * CELL, Y0 - r0 * CELL),
            (X0 + c1 * CELL, Y0 - r1 * CELL), (X0 + c0 * CELL, Y0 - r1 * CELL)]


@pytest.fixture()
def dem(tmp_path):
    return gisdata.make_raster(str(tmp_path / "dem.tif"), valley(), X0, Y0, CELL, 3067)


def read(path):
    return rio.read_full(path)


def test_outputs_match_the_model(run_alg, dem, tmp_path):
    out = {k: str(tmp_path / f"{k}.tif") for k in ("dtw", "acc", "streams")}
    res = run_alg("wetness", {"DEM": dem, "STREAM_AREA_HA": 1.0, "OUTPUT_DTW": out["dtw"],
                              "OUTPUT_FLOW_ACCUMULATION": out["acc"], "OUTPUT_STREAMS": out["streams"]})
    ref = hydrology.wetness(valley().astype(float), None, CELL, CELL, stream_area_ha=1.0)
    dtw, dtw_nd = read(res["OUTPUT_DTW"])
    acc, _ = read(res["OUTPUT_FLOW_ACCUMULATION"])
    streams, _ = read(res["OUTPUT_STREAMS"])
    assert not dtw_nd.any()
    np.testing.assert_allclose(dtw, ref.dtw_m, rtol=1e-6)
    np.testing.assert_allclose(acc, ref.contributing_area_ha, rtol=1e-6)
    np.testing.assert_array_equal(streams, ref.streams)
    assert set(np.nonzero(streams)[1]) == {NC // 2}
    assert "OUTPUT_MOISTURE" not in res or not res["OUTPUT_MOISTURE"]


def test_water_polygons_have_dtw_zero(run_alg, dem, tmp_path):
    water = make_polygons(tmp_path / "water.gpkg", [ring(2, 5, 3, 6)])
    res = run_alg("wetness", {"DEM": dem, "STREAM_AREA_HA": 1.0, "WATER": water,
                              "OUTPUT_DTW": str(tmp_path / "d.tif"), "OUTPUT_FLOW_ACCUMULATION": "TEMPORARY_OUTPUT",
                              "OUTPUT_STREAMS": "TEMPORARY_OUTPUT"})
    dtw, _ = read(res["OUTPUT_DTW"])
    assert np.all(dtw[3:6, 2:5] == 0)
    assert dtw[4, 6] < dtw[4, 10]  # next to the lake wetter than further up the slope


def _stands(tmp_path, soiltypes, drainage=None):
    """A Metsäkeskus-like stand layer: four stands across the valley (columns), fields as in the open data."""
    edges = [0, 10, 20, 31, 41]
    rings = [ring(edges[i], edges[i + 1], 0, NR) for i in range(4)]
    fields = {"standid": (ogr.OFTInteger, [101, 102, 103, 104]), "soiltype": (ogr.OFTInteger, soiltypes),
              "fertilityclass": (ogr.OFTInteger, [3, 3, 4, 4])}
    if drainage is not None:
        fields["drainagestate"] = (ogr.OFTInteger, drainage)
    return make_polygons(tmp_path / "stands.gpkg", rings, fields)


def test_moisture_from_metsakeskus_stands_with_drainage(run_alg, dem, tmp_path):
    """Stands (columns): 80 liejumaa (mud) undrained mineral, 24 savimaa (lean clay), 80 on an undrained
    mire (6), 80 on a drained peatland forest (9)."""
    stands = _stands(tmp_path, [80, 24, 80, 80], drainage=[1, 1, 6, 9])
    res = run_alg("wetness", {"DEM": dem, "STREAM_AREA_HA": 1.0, "SOIL_VECTOR": stands, "SOIL_FIELD": "soiltype",
                              "SOIL_CODE_LIST": "metsakeskus", "OUTPUT_DTW": "TEMPORARY_OUTPUT",
                              "OUTPUT_FLOW_ACCUMULATION": "TEMPORARY_OUTPUT", "OUTPUT_STREAMS": "TEMPORARY_OUTPUT",
                              "OUTPUT_MOISTURE": str(tmp_path / "m.tif")})
    w, nd = read(res["OUTPUT_MOISTURE"])
    dtw, _ = read(res["OUTPUT_DTW"])
    assert not nd.any()
    mud, clay = SOILS.row(12), SOILS.row(8)
    nat, ll = mud["natural_moisture_pct"], mud["liquid_limit_pct"]  # 260 % and 125 %: wet end = 260 %
    gamma = mud["unit_weight_kn_m3"]
    r = 20
    # undrained mineral soil (1): the DEM's DTW as it is
    for c in range(10):
        assert w[r, c] == pytest.approx(float(moisture_from_dtw_pct(dtw[r, c], nat, ll, gamma, True)), rel=1e-5)
    # lean clay: natural 52.5 % above its liquid limit 40 %: never drier than natural, so 52.5 % throughout
    assert np.allclose(w[:, 10:20], max(clay["natural_moisture_pct"], clay["liquid_limit_pct"]))
    # undrained mire (6): at the water table → the wet end everywhere
    assert np.allclose(w[:, 20:31], max(nat, ll))
    # drained peatland forest (9): DTW + 0.4 m
    for c in range(31, NC):
        assert w[r, c] == pytest.approx(float(moisture_from_dtw_pct(dtw[r, c] + 0.4, nat, ll, gamma, True)),
                                        rel=1e-5)


def test_drainage_dries_a_fine_till_hollow(run_alg, dem, tmp_path):
    """Two stands of fine till (21 hienoainesmoreeni → silty till) across the channel: the north one undrained
    mineral soil (1), the south one drained (3: DTW + 0.3 m).  Silty till has no liquid limit: its wet end is
    the saturated water content, γ_d = 19.15/1.225 = 15.633 kN/m³, w_sat = 9.81/15.633 − 1/2.65 = 25.017 %."""
    half = NR // 2
    stands = make_polygons(tmp_path / "stands.gpkg", [ring(0, NC, 0, half), ring(0, NC, half, NR)],
                           {"standid": (ogr.OFTInteger, [1, 2]), "soiltype": (ogr.OFTInteger, [21, 21]),
                            "drainagestate": (ogr.OFTInteger, [1, 3])})
    res = run_alg("wetness", {"DEM": dem, "STREAM_AREA_HA": 0.5, "SOIL_VECTOR": stands, "SOIL_FIELD": "soiltype",
                              "SOIL_CODE_LIST": "metsakeskus", "OUTPUT_DTW": "TEMPORARY_OUTPUT",
                              "OUTPUT_FLOW_ACCUMULATION": "TEMPORARY_OUTPUT", "OUTPUT_STREAMS": "TEMPORARY_OUTPUT",
                              "OUTPUT_MOISTURE": str(tmp_path / "m.tif")})
    w, _ = read(res["OUTPUT_MOISTURE"])
    dtw, _ = read(res["OUTPUT_DTW"])
    till = SOILS.row(15)

    def expected(d):
        return float(moisture_from_dtw_pct(d, till["natural_moisture_pct"], till["liquid_limit_pct"],
                                           till["unit_weight_kn_m3"], False))

    assert expected(0.0) == pytest.approx(25.017415, rel=1e-6)
    channel = NC // 2
    for r in range(NR):
        drained = r >= half
        assert w[r, channel] == pytest.approx(expected(dtw[r, channel] + (0.3 if drained else 0.0)), rel=1e-5)
    wet_north = [r for r in range(half) if dtw[r, channel] == 0.0]
    wet_south = [r for r in range(half, NR) if dtw[r, channel] == 0.0]
    assert wet_north and wet_south  # the stream runs through both stands
    assert w[wet_north[0], channel] == pytest.approx(25.017415, rel=1e-5)  # undrained: saturated
    assert w[wet_south[0], channel] == pytest.approx(22.5 + 0.7 * (25.017415 - 22.5), rel=1e-5)  # drained: drier
    assert np.all(w[:, :channel - 2] == pytest.approx(22.5))  # the slopes are dry ground: natural moisture


def test_unknown_metsakeskus_code_names_code_and_layer(run_alg, dem, tmp_path):
    stands = _stands(tmp_path, [11, 99, 21, 60])
    with pytest.raises(QgsProcessingException) as e:
        run_alg("wetness", {"DEM": dem, "SOIL_VECTOR": stands, "SOIL_FIELD": "soiltype",
                            "SOIL_CODE_LIST": "metsakeskus", "OUTPUT_DTW": "TEMPORARY_OUTPUT",
                            "OUTPUT_FLOW_ACCUMULATION": "TEMPORARY_OUTPUT", "OUTPUT_STREAMS": "TEMPORARY_OUTPUT",
                            "OUTPUT_MOISTURE": "TEMPORARY_OUTPUT"})
    msg = str(e.value)
    assert "99" in msg and "SOIL_VECTOR" in msg and "stands" in msg and "Metsäkeskus" in msg


def test_unknown_drainage_state_is_an_error(run_alg, dem, tmp_path):
    stands = _stands(tmp_path, [11, 11, 21, 60], drainage=[1, 4, 3, 9])
    with pytest.raises(QgsProcessingException) as e:
        run_alg("wetness", {"DEM": dem, "SOIL_VECTOR": stands, "SOIL_FIELD": "soiltype",
                            "SOIL_CODE_LIST": "metsakeskus", "OUTPUT_DTW": "TEMPORARY_OUTPUT",
                            "OUTPUT_FLOW_ACCUMULATION": "TEMPORARY_OUTPUT", "OUTPUT_STREAMS": "TEMPORARY_OUTPUT",
                            "OUTPUT_MOISTURE": "TEMPORARY_OUTPUT"})
    assert "4" in str(e.value) and "drainagestate" in str(e.value)


def test_costsurface_reads_a_metsakeskus_stand_layer_as_it_is(run_alg, dem, tmp_path):
    """SOIL_CODE_LIST = metsakeskus: code 60 (peat) gives the cost surface of soil 14, code 11 that of 17."""
    stands = _stands(tmp_path, [11, 11, 60, 60])
    soil = np.full((NR, NC), 17, "int16")
    soil[:, 20:] = 14
    soil_tif = gisdata.make_raster(str(tmp_path / "soil.tif"), soil, X0, Y0, CELL, 3067)
    common = {"DEM": dem, "MACHINE": "jd1110d", "MOISTURE_PCT": 30.0, "OUTPUT_FRICTION": "TEMPORARY_OUTPUT",
              "OUTPUT_REASON": "TEMPORARY_OUTPUT"}
    a = run_alg("costsurface", {**common, "SOIL_VECTOR": stands, "SOIL_FIELD": "soiltype",
                                "SOIL_CODE_LIST": "metsakeskus", "OUTPUT_RESISTANCE": str(tmp_path / "a.tif")})
    b = run_alg("costsurface", {**common, "SOIL": soil_tif, "OUTPUT_RESISTANCE": str(tmp_path / "b.tif")})
    ra, na = read(a["OUTPUT_RESISTANCE"])
    rb, nb = read(b["OUTPUT_RESISTANCE"])
    np.testing.assert_array_equal(na, nb)
    np.testing.assert_allclose(ra[~na], rb[~nb])
    # the same layer without SOIL_CODE_LIST reads 60 as a soil-table code: refused naming it
    with pytest.raises(QgsProcessingException) as e:
        run_alg("costsurface", {**common, "SOIL_VECTOR": stands, "SOIL_FIELD": "soiltype",
                                "OUTPUT_RESISTANCE": "TEMPORARY_OUTPUT"})
    assert "60" in str(e.value)


def test_costsurface_metsakeskus_raster_with_unknown_code(run_alg, dem, tmp_path):
    soil = np.full((NR, NC), 11, "int16")
    soil[0, 0] = 13
    soil_tif = gisdata.make_raster(str(tmp_path / "mk.tif"), soil, X0, Y0, CELL, 3067)
    with pytest.raises(QgsProcessingException) as e:
        run_alg("costsurface", {"DEM": dem, "MACHINE": "jd1110d", "SOIL": soil_tif, "SOIL_CODE_LIST": "metsakeskus",
                                "OUTPUT_RESISTANCE": "TEMPORARY_OUTPUT", "OUTPUT_FRICTION": "TEMPORARY_OUTPUT",
                                "OUTPUT_REASON": "TEMPORARY_OUTPUT"})
    assert "13" in str(e.value) and "SOIL" in str(e.value) and "mk" in str(e.value)


def test_outputs_are_loaded_and_styled(provider, dem, tmp_path):
    import processing

    project = QgsProject.instance()
    context = QgsProcessingContext()
    context.setProject(project)
    res = processing.runAndLoadResults("terrainmobility:wetness", {
        "DEM": dem, "STREAM_AREA_HA": 1.0, "OUTPUT_DTW": str(tmp_path / "d.tif"),
        "OUTPUT_FLOW_ACCUMULATION": str(tmp_path / "a.tif"), "OUTPUT_STREAMS": str(tmp_path / "s.tif")},
        context=context, feedback=QgsProcessingFeedback())
    try:
        layers = {lyr.source(): lyr for lyr in project.mapLayers().values() if isinstance(lyr, QgsRasterLayer)}
        assert isinstance(layers[res["OUTPUT_DTW"]].renderer(), QgsSingleBandPseudoColorRenderer)
        assert isinstance(layers[res["OUTPUT_FLOW_ACCUMULATION"]].renderer(), QgsSingleBandPseudoColorRenderer)
        assert isinstance(layers[res["OUTPUT_STREAMS"]].renderer(), QgsPalettedRasterRenderer)
    finally:
        project.removeAllMapLayers()


def test_cancel_leaves_no_output(run_alg, dem, tmp_path, monkeypatch):
    monkeypatch.setattr(hydrology, "STEP_CELLS", 10)

    class Cancel(QgsProcessingFeedback):
        def setProgress(self, p):  # noqa: N802
            super().setProgress(p)
            if p > 20:
                self.cancel()

    out = tmp_path / "never.tif"
    with pytest.raises(QgsProcessingException):
        run_alg("wetness", {"DEM": dem, "STREAM_AREA_HA": 1.0, "OUTPUT_DTW": str(out),
                            "OUTPUT_FLOW_ACCUMULATION": "TEMPORARY_OUTPUT", "OUTPUT_STREAMS": "TEMPORARY_OUTPUT"},
                feedback=Cancel())
    assert not out.exists()


def test_geographic_dem_and_bad_area_are_refused(run_alg, tmp_path):
    geo = gisdata.make_raster(str(tmp_path / "geo.tif"), valley(), 24.0, 61.0, 0.0001, 4326)
    with pytest.raises(QgsProcessingException) as e:
        run_alg("wetness", {"DEM": geo, "OUTPUT_DTW": "TEMPORARY_OUTPUT",
                            "OUTPUT_FLOW_ACCUMULATION": "TEMPORARY_OUTPUT", "OUTPUT_STREAMS": "TEMPORARY_OUTPUT"})
    assert "geographic" in str(e.value)


def _metsakeskus_copy(src_path, dst_path):
    """The sample stands as a Metsäkeskus stand layer: MultiPolygons with standid, soiltype, drainagestate,
    fertilityclass (as the open forest data has them), no other fields."""
    from osgeo import gdal

    gdal.UseExceptions()
    path, _, layer = str(src_path).partition("|layername=")
    src = ogr.Open(path)
    lyr = src.GetLayerByName(layer) if layer else src.GetLayer(0)
    ds = ogr.GetDriverByName("GPKG").CreateDataSource(str(dst_path))
    out = ds.CreateLayer("stand", lyr.GetSpatialRef(), ogr.wkbMultiPolygon)
    for name in ("standid", "soiltype", "drainagestate", "fertilityclass"):
        out.CreateField(ogr.FieldDefn(name, ogr.OFTInteger))
    soils, drains = [11, 21, 60, 12, 62], [1, 3, 6, 1, 9]
    for i, f in enumerate(lyr):
        g = ogr.ForceToMultiPolygon(f.GetGeometryRef().Clone())
        nf = ogr.Feature(out.GetLayerDefn())
        nf.SetGeometry(g)
        for name, value in (("standid", 1000 + i), ("soiltype", soils[i % 5]), ("drainagestate", drains[i % 5]),
                            ("fertilityclass", 3)):
            nf.SetField(name, value)
        out.CreateFeature(nf)
    n = out.GetFeatureCount()
    ds = None
    return str(dst_path), n


def test_one_metsakeskus_stand_layer_feeds_costsurface_wetness_and_standstoroad(run_alg, tmp_path):
    """The same stand layer is the soil of costsurface and wetness and the STANDS of standstoroad."""
    from terrain_mobility.resources import sample_area

    paths = sample_area.generate(str(tmp_path / "area"), size=(80, 100))
    stands, n = _metsakeskus_copy(paths["stands"], tmp_path / "metsakeskus.gpkg")
    soil = {"SOIL_VECTOR": stands, "SOIL_FIELD": "soiltype", "SOIL_CODE_LIST": "metsakeskus"}
    wet = run_alg("wetness", {"DEM": paths["dem"], **soil, "OUTPUT_DTW": "TEMPORARY_OUTPUT",
                              "OUTPUT_FLOW_ACCUMULATION": "TEMPORARY_OUTPUT", "OUTPUT_STREAMS": "TEMPORARY_OUTPUT",
                              "OUTPUT_MOISTURE": str(tmp_path / "moisture.tif")})
    moisture, nd = read(wet["OUTPUT_MOISTURE"])
    assert (~nd).any() and np.nanmin(moisture[~nd]) >= 0
    cs = run_alg("costsurface", {"DEM": paths["dem"], **soil, "MOISTURE_RASTER": wet["OUTPUT_MOISTURE"],
                                 "MACHINE": "jd1110d", "OUTPUT_RESISTANCE": str(tmp_path / "res.tif"),
                                 "OUTPUT_FRICTION": "TEMPORARY_OUTPUT", "OUTPUT_REASON": str(tmp_path / "rs.tif")})
    out = run_alg("standstoroad", {
        "STANDS": stands, "STAND_ID_FIELD": "standid", "ROADS": paths["roads"], "DEM": paths["dem"],
        "RESISTANCE": cs["OUTPUT_RESISTANCE"], "REASON": cs["OUTPUT_REASON"],
        "OUTPUT_ROUTES": str(tmp_path / "routes.gpkg"), "OUTPUT_STANDS": str(tmp_path / "stands_out.gpkg"),
        "OUTPUT_LANDINGS": str(tmp_path / "landings.gpkg")})
    assert out["STANDS_TOTAL"] == n
    ds = ogr.Open(out["OUTPUT_STANDS"])
    ids = sorted(f.GetField("standid") for f in ds.GetLayer(0))
    assert ids == list(range(1000, 1000 + n))
