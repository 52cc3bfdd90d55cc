"""The pipeline every algorithm runs through (algorithms/pipeline.py): output paths checked before any
work, no output of a failed or canceled run left behind, progress by named step, styles from the run's
own figures, the machine stored in the resistance raster, model errors mapped to the parameter."""

import os

import numpy as np
import pytest
from osgeo import gdal
from qgis.core import (
    QgsProcessingContext,
    QgsProcessingException,
    QgsProcessingFeedback,
    QgsProject,
    QgsRasterLayer,
)

from terrain_mobility.algorithms import raster_io as rio
from terrain_mobility.model.machine_io import load_presets, machine_from_json, machine_json
from tests import gisdata

gdal.UseExceptions()

X0, Y0 = 380000.0, 6670000.0


@pytest.fixture()
def terrain(tmp_path):
    rr, cc = np.mgrid[0:12, 0:16]
    dem = gisdata.make_raster(tmp_path / "dem.tif", (100.0 + 0.4 * cc + 0.2 * rr).astype("float32"), X0, Y0,
                              nodata=-9999.0)
    soil = np.where(cc < 8, 3, 14).astype("int16")
    return {"dem": dem, "soil": gisdata.make_raster(tmp_path / "soil.tif", soil, X0, Y0, nodata=0), "dir": tmp_path}


def cost_params(terrain, out, **extra):
    p = {"DEM": terrain["dem"], "SOIL": terrain["soil"], "PRESET": "jd1110d",
         "OUTPUT_RESISTANCE": str(out / "res.tif"), "OUTPUT_FRICTION": str(out / "fr.tif"),
         "OUTPUT_REASON": str(out / "reason.tif")}
    p.update(extra)
    return p


def error_of(run_alg, alg, params, feedback=None):
    with pytest.raises(QgsProcessingException) as err:
        run_alg(alg, params, feedback=feedback)
    return str(err.value)


class Recorder(QgsProcessingFeedback):
    """Feedback that records the step names, warnings and infos (and cancels at a named step)."""

    def __init__(self, cancel_at=None):
        super().__init__()
        self.steps, self.warnings, self.infos = [], [], []
        self.cancel_at = cancel_at

    def setProgressText(self, text):  # noqa: N802
        self.steps.append(text)
        if self.cancel_at and self.cancel_at in text:
            self.cancel()
        super().setProgressText(text)

    def pushWarning(self, text):  # noqa: N802
        self.warnings.append(text)
        super().pushWarning(text)

    def pushInfo(self, text):  # noqa: N802
        self.infos.append(text)
        super().pushInfo(text)


# ------------------------------------------------------------------------------ output paths


def test_raster_output_with_another_extension_refused_before_work(run_alg, terrain):
    out = terrain["dir"] / "out"
    out.mkdir()
    rec = Recorder()
    msg = error_of(run_alg, "costsurface", cost_params(terrain, out, OUTPUT_RESISTANCE=str(out / "res.png")), rec)
    assert msg.startswith("OUTPUT_RESISTANCE:") and "res.png" in msg and ".tif" in msg
    assert os.listdir(out) == []
    assert rec.steps == []  # refused before the first step


def test_unwritable_output_folder_names_the_parameter(run_alg, terrain):
    blocker = terrain["dir"] / "not_a_folder"
    blocker.write_text("x", encoding="utf-8")
    out = terrain["dir"] / "out"
    out.mkdir()
    msg = error_of(run_alg, "frostdepth", {
        "SOIL": terrain["soil"], "COLD_CONTENT_CH": 9000.0, "OUTPUT_FROST_DEPTH": str(out / "frost.tif"),
        "OUTPUT_THAW_DEPTH": str(blocker / "thaw.tif"), "OUTPUT_SEASON_TABLE": str(out / "s.csv"),
        "OUTPUT_HTML": str(out / "s.html")})
    assert msg.startswith("OUTPUT_THAW_DEPTH: cannot write 'thaw.tif'") and ".part" not in msg
    assert os.listdir(out) == []


def test_vector_output_with_unknown_extension_refused(run_alg, terrain):
    water = terrain["dir"] / "w.gpkg"
    from terrain_mobility.resources import sample_area  # noqa: F401 (a polygon layer is all we need)

    paths = sample_area.generate(str(terrain["dir"] / "area"), size=(20, 25))
    msg = error_of(run_alg, "icebearing", {"WATER": paths["water"], "OUTPUT": str(water.with_suffix(".xyz"))})
    assert msg.startswith("OUTPUT:") and ".gpkg" in msg


# ------------------------------------------------------------------------------ failures leave nothing


def test_failure_after_the_rasters_leaves_no_output(run_alg, terrain, monkeypatch):
    from terrain_mobility.algorithms import frostdepth

    def broken(path, rows):
        raise OSError("disk full")

    monkeypatch.setattr(frostdepth, "_write_csv", broken)
    out = terrain["dir"] / "out"
    out.mkdir()
    with pytest.raises(Exception, match="disk full"):
        run_alg("frostdepth", {"SOIL": terrain["soil"], "COLD_CONTENT_CH": 9000.0,
                               "OUTPUT_FROST_DEPTH": str(out / "frost.tif"), "OUTPUT_THAW_DEPTH": str(out / "thaw.tif"),
                               "OUTPUT_SEASON_TABLE": str(out / "s.csv"), "OUTPUT_HTML": str(out / "s.html")})
    assert os.listdir(out) == []


def test_cancel_at_a_step_leaves_no_output(run_alg, terrain):
    out = terrain["dir"] / "out"
    out.mkdir()
    rec = Recorder(cancel_at="block by block")
    msg = error_of(run_alg, "costsurface", cost_params(terrain, out), rec)
    assert "Canceled" in msg and os.listdir(out) == []


def test_progress_by_named_step(run_alg, terrain):
    rec = Recorder()
    run_alg("costsurface", cost_params(terrain, terrain["dir"]), feedback=rec)
    assert rec.steps == ["Reading the DEM grid", "Aligning the inputs to the DEM grid",
                         "Evaluating the cost surface block by block"]


# ------------------------------------------------------------------------------ styles and the machine


def test_styles_use_the_ranges_of_the_blocks(provider, terrain):
    """The resistance style carries the range the blocks computed: applied to another raster it keeps it
    (a style that recomputed statistics would take the other raster's 1000 … 1001)."""
    import processing

    project = QgsProject()
    context = QgsProcessingContext()
    context.setProject(project)
    snow = gisdata.make_raster(terrain["dir"] / "snow.tif", np.tile(np.linspace(0, 0.3, 16, dtype="float32"),
                                                                     (12, 1)), X0, Y0)
    out = processing.run("terrainmobility:costsurface", cost_params(terrain, terrain["dir"], SNOW_DEPTH_RASTER=snow),
                         context=context)
    res, nd = rio.read_full(out["OUTPUT_RESISTANCE"])
    other = gisdata.make_raster(terrain["dir"] / "other.tif", np.full((4, 4), 1000.0, "float32") +
                                np.eye(4, dtype="float32"), X0, Y0)
    layer = QgsRasterLayer(other, "other")
    details = context.layersToLoadOnCompletion()
    details[out["OUTPUT_RESISTANCE"]].postProcessor().postProcessLayer(layer, context, QgsProcessingFeedback())
    lo, hi = layer.renderer().classificationMin(), layer.renderer().classificationMax()
    assert hi > lo + 1.0
    assert lo == pytest.approx(float(res[~nd].min()), rel=1e-6) and hi == pytest.approx(float(res[~nd].max()),
                                                                                          rel=1e-6)
    del layer, details
    del context
    del project


def test_resistance_carries_the_machine(run_alg, terrain):
    out = run_alg("costsurface", cost_params(terrain, terrain["dir"], PRESET="komatsu875",
                                             INFLATION_PRESSURE_KPA=420))
    text = rio.read_metadata_item(out["OUTPUT_RESISTANCE"], "TM_MACHINE")
    machine = machine_from_json(text)
    assert machine.inflation_pressure_front_kpa == 420.0 and machine.tare_mass_kg == load_presets()[
        "komatsu875"].tare_mass_kg
    assert text == machine_json(machine)  # exactly a machine file
    path = terrain["dir"] / "m.json"
    path.write_text(text, encoding="utf-8")
    again = run_alg("machinereport", {"MACHINE_FILE": str(path)})
    direct = run_alg("machinereport", {"PRESET": "komatsu875", "INFLATION_PRESSURE_KPA": 420})
    assert again["W_TOTAL_KN"] == direct["W_TOTAL_KN"] and again["CONTACT_PRESSURE_REAR_KPA"] == direct[
        "CONTACT_PRESSURE_REAR_KPA"]
    assert rio.read_metadata_item(out["OUTPUT_FRICTION"], "TM_MACHINE") is None


# ------------------------------------------------------------------------------ the route's machine


@pytest.fixture(scope="module")
def area(tmp_path_factory, provider):
    """A small sample area, its cost surface for a Komatsu 875 at 420 kPa, and start/end points.

    All till sandy (``fine_till=False``): on 40 × 50 cells the fine till of the hollows, which the large
    forwarder's wheels overload even dry, would cut the start points off from the end."""
    import processing

    from terrain_mobility.resources import sample_area

    d = tmp_path_factory.mktemp("route_machine")
    paths = dict(sample_area.generate(str(d / "area"), size=(40, 50), fine_till=False))
    out = processing.run("terrainmobility:costsurface", {
        "DEM": paths["dem"], "SOIL": paths["soil"], "WATER": paths["water"], "PRESET": "komatsu875",
        "INFLATION_PRESSURE_KPA": 420, "OUTPUT_RESISTANCE": str(d / "res.tif"), "OUTPUT_FRICTION": str(d / "fr.tif"),
        "OUTPUT_REASON": str(d / "reason.tif")})
    paths["res"] = out["OUTPUT_RESISTANCE"]
    plain = gdal.Translate(str(d / "res_plain.tif"), paths["res"])  # same cells, no TM_MACHINE
    plain.SetMetadataItem("TM_MACHINE", None)
    plain = None
    paths["res_plain"] = str(d / "res_plain.tif")
    gt = gdal.Open(paths["dem"]).GetGeoTransform()
    res, nd = rio.read_full(paths["res"])
    rr, cc = np.nonzero(~nd)

    def passable_near(r, c):
        k = int(np.argmin((rr - r) ** 2 + (cc - c) ** 2))
        return int(rr[k]), int(cc[k])

    for name, cells in (("starts", [passable_near(3, 3), passable_near(35, 8)]), ("ends", [passable_near(36, 45)])):
        lyr = "Point?crs=EPSG:3067"
        from qgis.core import QgsFeature, QgsGeometry, QgsPointXY, QgsVectorLayer

        layer = QgsVectorLayer(lyr, name, "memory")
        feats = []
        for r, c in cells:
            f = QgsFeature()
            f.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(gt[0] + (c + 0.5) * gt[1], gt[3] + (r + 0.5) * gt[5])))
            feats.append(f)
        layer.dataProvider().addFeatures(feats)
        from qgis.core import QgsVectorFileWriter

        QgsVectorFileWriter.writeAsVectorFormat(layer, str(d / f"{name}.gpkg"), "utf-8", layer.crs(), "GPKG")
        paths[name] = str(d / f"{name}.gpkg")
    paths["dir"] = d
    return paths


def route_params(area, out, **extra):
    p = {"DEM": area["dem"], "RESISTANCE": area["res"], "START_POINTS": area["starts"], "END_POINTS": area["ends"],
         "OUTPUT_ROUTES": str(out / "routes.gpkg"), "OUTPUT_ACCUMULATED": str(out / "acc.tif"),
         "OUTPUT_BACKLINK": str(out / "back.tif")}
    p.update(extra)
    return p


def _costs(path):
    from osgeo import ogr

    ds = ogr.Open(str(path))
    return [f.GetField("cost") for f in ds.GetLayer(0)]


def test_route_without_machine_uses_the_resistance_rasters(run_alg, area, tmp_path):
    rec = Recorder()
    implicit = run_alg("optimalroute", route_params(area, tmp_path / "a"), feedback=rec)
    explicit = run_alg("optimalroute", route_params(area, tmp_path / "b", PRESET="komatsu875",
                                                    INFLATION_PRESSURE_KPA=420))
    default = run_alg("optimalroute", route_params(area, tmp_path / "c", PRESET="jd1110d"))
    assert _costs(implicit["OUTPUT_ROUTES"]) == _costs(explicit["OUTPUT_ROUTES"])
    assert _costs(implicit["OUTPUT_ROUTES"]) != _costs(default["OUTPUT_ROUTES"])  # the machine matters
    assert any("TM_MACHINE" in t and "Komatsu" in t for t in rec.infos) and rec.warnings == []


def test_route_with_a_different_machine_warns_naming_the_fields(run_alg, area, tmp_path):
    rec = Recorder()
    out = run_alg("standstoroad", {
        "STANDS": area["stands"], "ROADS": area["roads"], "DEM": area["dem"], "RESISTANCE": area["res"],
        "PRESET": "komatsu875", "OUTPUT_ROUTES": str(tmp_path / "r.gpkg"), "OUTPUT_STANDS": str(tmp_path / "s.gpkg"),
        "OUTPUT_LANDINGS": str(tmp_path / "l.gpkg")}, feedback=rec)
    warned = [t for t in rec.warnings if "differs" in t]
    assert len(warned) == 1
    assert "inflation_pressure_front_kpa" in warned[0] and "inflation_pressure_rear_kpa" in warned[0]
    assert "tare_mass_kg" not in warned[0]  # only what differs
    assert out["STANDS_TOTAL"] > 0


def test_route_on_a_raster_without_machine_falls_back_with_a_note(run_alg, area, tmp_path):
    rec = Recorder()
    out = run_alg("optimalroute", route_params(area, tmp_path / "a", RESISTANCE=area["res_plain"]), feedback=rec)
    default = run_alg("optimalroute", route_params(area, tmp_path / "b", RESISTANCE=area["res_plain"],
                                                   PRESET="jd1110d"))
    assert _costs(out["OUTPUT_ROUTES"]) == _costs(default["OUTPUT_ROUTES"])
    assert any("default preset" in t and "stores no machine" in t for t in rec.infos)


def test_qgis_process_route_takes_the_machine_from_the_raster(qgis_process, run_alg, area, tmp_path):
    result = qgis_process("optimalroute", route_params(area, tmp_path / "q"))
    direct = run_alg("optimalroute", route_params(area, tmp_path / "d", PRESET="komatsu875",
                                                  INFLATION_PRESSURE_KPA=420))
    assert _costs(result["results"]["OUTPUT_ROUTES"]) == _costs(direct["OUTPUT_ROUTES"])
    warned = qgis_process("optimalroute", route_params(area, tmp_path / "w", PRESET="jd1110d"), expect_ok=False)
    assert warned.returncode == 0 and "differs" in warned.stdout + warned.stderr
    plain = qgis_process("optimalroute", route_params(area, tmp_path / "p", RESISTANCE=area["res_plain"]),
                         expect_ok=False)
    assert plain.returncode == 0 and "stores no machine" in plain.stdout + plain.stderr


# ------------------------------------------------------------------------------ route failures leave nothing


def test_route_failure_after_the_sinks_leaves_no_output(run_alg, area, tmp_path, monkeypatch):
    from terrain_mobility.algorithms import route_common, standstoroad_outputs

    def broken(path, gt):
        raise RuntimeError("geometry engine gone")

    monkeypatch.setattr(route_common, "route_line", broken)
    monkeypatch.setattr(standstoroad_outputs, "route_line", broken)
    for alg, params in (
        ("optimalroute", route_params(area, tmp_path / "o")),
        ("standstoroad", {"STANDS": area["stands"], "ROADS": area["roads"], "DEM": area["dem"],
                          "RESISTANCE": area["res"], "OUTPUT_ROUTES": str(tmp_path / "s" / "r.gpkg"),
                          "OUTPUT_STANDS": str(tmp_path / "s" / "s.gpkg"),
                          "OUTPUT_LANDINGS": str(tmp_path / "s" / "l.gpkg")}),
    ):
        with pytest.raises(Exception, match="geometry engine gone"):
            run_alg(alg, params)
        assert os.listdir(tmp_path) == [], alg  # no file, and the output folder it made is gone too


def test_route_cancel_leaves_no_output(run_alg, area, tmp_path):
    out = tmp_path / "o"
    out.mkdir()
    msg = error_of(run_alg, "optimalroute", route_params(area, out), Recorder(cancel_at="accumulated cost"))
    assert "Canceled" in msg and os.listdir(out) == []


# ------------------------------------------------------------------------------ model errors


@pytest.fixture()
def finnish(provider):
    import gc

    from terrain_mobility import i18n_support

    assert i18n_support.reinstall_translator("fi_FI") is not None
    yield "fi_FI"
    i18n_support.remove_translators()
    gc.collect()


def _model_refuses_moisture(monkeypatch):
    """The model refuses the moisture inside the run, as a ModelInputError carrying the field as data."""
    from terrain_mobility.engine import costsurface_blocks
    from terrain_mobility.model.errors import ModelInputError

    def refuse(*args, **kwargs):
        raise ModelInputError("moisture 1300 % is too wet", code="out_of_range", field="moisture_pct", value=1300,
                              minimum=0, maximum=1200)

    monkeypatch.setattr(costsurface_blocks, "horizontal_resistance", refuse)  # the cost surface's blocks


def test_model_error_names_the_parameter_from_its_field(run_alg, terrain, monkeypatch):
    _model_refuses_moisture(monkeypatch)
    out = terrain["dir"] / "out"
    msg = error_of(run_alg, "costsurface", cost_params(terrain, out))
    assert msg == "MOISTURE_PCT: 1300 is outside the accepted range (0 … 1200)."
    assert not out.exists()  # the output folder the run made is gone with its outputs


def test_model_error_in_finnish(run_alg, terrain, monkeypatch, finnish):
    _model_refuses_moisture(monkeypatch)
    msg = error_of(run_alg, "costsurface", cost_params(terrain, terrain["dir"] / "out"))
    assert msg == "MOISTURE_PCT: 1300 on sallitun välin (0 … 1200) ulkopuolella."


def test_machine_problem_named_and_translated_from_its_data(run_alg, finnish):
    msg = error_of(run_alg, "machinereport", {"PRESET": "jd1110d", "INFLATION_PRESSURE_KPA": 5000})
    assert "\nINFLATION_PRESSURE_KPA: inflation_pressure_front_kpa = 5000 on sallitun välin (> 0 ja ≤ 1000)" in msg


def test_series_problem_translated_from_its_data(run_alg, terrain, finnish):
    csv = terrain["dir"] / "t.csv"
    csv.write_text("date,temp_c\n2024-01-01,-5\n2024-01-04,-6\n", encoding="utf-8")
    msg = error_of(run_alg, "frostdepth", {"SOIL": terrain["soil"], "TEMPERATURES": str(csv),
                                           "OUTPUT_FROST_DEPTH": str(terrain["dir"] / "f.tif"),
                                           "OUTPUT_THAW_DEPTH": str(terrain["dir"] / "t.tif")})
    assert msg == ("TEMPERATURES (DATE_FIELD): rivit 1 ja 2: päivien 2024-01-02…2024-01-03 lämpötilat puuttuvat "
                   "(sarjassa on oltava yksi rivi päivää kohden)")


def test_fmi_download_problem_translated_from_its_data(run_alg, terrain, finnish):
    csv = terrain["dir"] / "fmi.csv"
    csv.write_text('"Havaintoasema","Vuosi","Kuukausi","Päivä","Aika [Paikallinen aika]",'
                   '"Ilman keskilämpötila [°C]"\n' + "".join(
                       f'"Oulu lentoasema","2024","1","{d}","00:00","{t}"\n'
                       for d, t in enumerate(["-5", "-", "-", "-", "-7"], start=1)), encoding="utf-8")
    msg = error_of(run_alg, "frostdepth", {"SOIL": terrain["soil"], "TEMPERATURES": str(csv),
                                           "OUTPUT_FROST_DEPTH": str(terrain["dir"] / "f.tif"),
                                           "OUTPUT_THAW_DEPTH": str(terrain["dir"] / "t.tif")})
    assert msg == ("TEMPERATURES (TEMP_FIELD): rivit 2…4: vuorokauden keskilämpötila puuttuu päiviltä "
                   "2024-01-02…2024-01-04 (3 päivää; enintään 2 täydennetään interpoloimalla)")


def test_qgis_process_refuses_a_png_resistance_naming_the_output(qgis_process, terrain):
    out = terrain["dir"] / "q"
    out.mkdir()
    proc = qgis_process("costsurface", cost_params(terrain, out, OUTPUT_RESISTANCE=str(out / "res.png")),
                        expect_ok=False)
    text = proc.stdout + proc.stderr
    assert proc.returncode != 0 and "OUTPUT_RESISTANCE: 'res.png' cannot be written as .png" in text
    assert "Traceback" not in text and os.listdir(out) == []


def test_route_model_error_names_the_route_parameter(run_alg, area, tmp_path, monkeypatch):
    from terrain_mobility.algorithms import route_common
    from terrain_mobility.model.errors import ModelInputError

    def refuse(*args, **kwargs):
        raise ModelInputError("lateral limit 95° is too steep", code="out_of_range", field="lateral_limit_deg",
                              value=95, minimum=0, maximum=90)

    monkeypatch.setattr(route_common.mroute, "prepare_surface", refuse)
    msg = error_of(run_alg, "optimalroute", route_params(area, tmp_path / "o"))
    assert msg == "LATERAL_LIMIT_DEG: 95 is outside the accepted range (0 … 90)."
    assert not (tmp_path / "o").exists()
