"""Finnish translation: the compiled .qm is complete, current and loaded under a Finnish locale."""

import gc
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from qgis.core import (
    QgsApplication,
    QgsCoordinateReferenceSystem,
    QgsProcessingException,
    QgsRasterLayer,
)

ROOT = Path(__file__).resolve().parents[2]
I18N = ROOT / "scripts" / "i18n.py"
QM = ROOT / "i18n" / "terrain_mobility_fi.qm"


def _i18n(*args):
    return subprocess.run([sys.executable, str(I18N), *args], capture_output=True, text=True, cwd=ROOT)


@pytest.fixture()
def finnish(provider):
    """The plugin's translator switched to Finnish for one test, then removed again."""
    from terrain_mobility import i18n_support

    # Yield no Qt object: a failing test's traceback would keep it alive past QGIS's exit.
    assert i18n_support.reinstall_translator("fi_FI") is not None, "i18n/terrain_mobility_fi.qm did not load"
    yield "fi_FI"
    i18n_support.remove_translators()
    gc.collect()  # free Qt objects of the test while QGIS still runs


def _alg(alg_id):
    alg = QgsApplication.processingRegistry().algorithmById(f"terrainmobility:{alg_id}")
    assert alg is not None, alg_id
    return alg


def test_no_source_string_is_missing_from_the_ts_file():
    proc = _i18n("check", "--allow-unfinished")
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_every_string_is_translated_with_placeholders_and_tags_kept():
    proc = _i18n("check")
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_committed_qm_is_compiled_from_the_ts(tmp_path):
    lrelease = shutil.which("lrelease") or "/usr/lib/qt5/bin/lrelease"
    if not os.path.exists(lrelease):
        pytest.skip("lrelease (qttools5-dev-tools) is not installed")
    out = tmp_path / "fi.qm"
    subprocess.run([lrelease, "-silent", "-nounfinished", str(ROOT / "i18n" / "terrain_mobility_fi.ts"),
                    "-qm", str(out)], check=True)
    assert out.read_bytes() == QM.read_bytes(), "run: make translations (the .qm is older than the .ts)"


def test_locale_setting_selects_the_finnish_file(provider, monkeypatch):
    from terrain_mobility import i18n_support

    monkeypatch.setenv("TERRAIN_MOBILITY_LOCALE", "fi_FI")
    assert i18n_support.current_locale() == "fi_FI"
    try:
        assert i18n_support.reinstall_translator() is not None
        assert i18n_support.tr("Machine report") == "Koneraportti"
    finally:
        i18n_support.remove_translators()
    # Without a translator the source (English) text comes back.
    assert i18n_support.tr("Machine report") == "Machine report"
    assert i18n_support.install_translator("sv_SE") is None  # no Swedish file: English stays


def test_provider_group_and_algorithm_names_in_finnish(provider, finnish):
    assert provider.name() == "Maastoliikkuvuus"
    alg = _alg("machinereport")
    assert alg.displayName() == "Koneraportti"
    assert alg.group() == "Kone"
    assert "kuormatraktori" in alg.tags()
    cost = _alg("costsurface")
    assert cost.displayName() == "Kustannuspinta (vaakasuora kulkuvastus)"
    assert "kantavuus" in cost.tags()
    assert "Laskee" in cost.shortHelpString()


def test_parameter_labels_in_finnish(provider, finnish):
    # Labels are built when an instance is created: a fresh instance has the Finnish ones.
    report = _alg("machinereport").create()
    assert report.parameterDefinition("INFLATION_PRESSURE_KPA").description() == "Renkaan täyttöpaine p_i [kPa]"
    assert report.parameterDefinition("LOAD_MASS_KG").description() == \
        "Kuorman massa M_L [kg] (kuormaa kantavat koneet)"
    cost = _alg("costsurface").create()
    assert cost.parameterDefinition("ICE_BLUE_CM").description() == "Teräsjään paksuus [cm]"
    assert cost.parameterDefinition("ICE_SNOW_CM").description() == "Kohvajään paksuus [cm]"


def _texts(provider):
    """Plain strings of every algorithm (fresh instances, deleted here: no Qt object outlives the call)."""
    from terrain_mobility.algorithms import ALGORITHMS

    ids = {cls.ALG_ID for cls in ALGORITHMS}  # shipped .model3 models are not translated by tr()
    out = {}
    for alg in provider.algorithms():
        if alg.name() not in ids:
            continue
        fresh = alg.create()
        out[alg.id()] = (
            fresh.displayName(), fresh.shortHelpString(),
            {p.name(): p.description() for p in fresh.parameterDefinitions()},
            {o.name(): o.description() for o in fresh.outputDefinitions()},
        )
        del fresh
    return out


def test_every_label_and_help_of_every_algorithm_is_translated(provider, finnish):
    from terrain_mobility import i18n_support

    i18n_support.remove_translators()
    english = _texts(provider)
    i18n_support.reinstall_translator("fi")
    finnish_texts = _texts(provider)
    untranslated = []
    for alg_id, (name_en, help_en, params_en, outputs_en) in english.items():
        name_fi, help_fi, params_fi, outputs_fi = finnish_texts[alg_id]
        if name_fi == name_en:
            untranslated.append(f"{alg_id}: name {name_en!r}")
        if help_fi == help_en:
            untranslated.append(f"{alg_id}: help")
        for key, label in params_fi.items():
            if label == params_en[key]:
                untranslated.append(f"{alg_id}: parameter {key} {label!r}")
        for key, label in outputs_fi.items():
            if label == outputs_en[key] and key not in params_en:
                untranslated.append(f"{alg_id}: output {key} {label!r}")
    assert not untranslated, "\n".join(untranslated)


def _projected_error(path) -> str:
    """The message of require_projected for a raster file (only a string leaves this function)."""
    layer = QgsRasterLayer(path, "dem")
    assert layer.isValid() and layer.crs() == QgsCoordinateReferenceSystem("EPSG:4326")
    alg = _alg("machinereport").create()
    try:
        alg.require_projected(layer, "DEM")
    except QgsProcessingException as exc:
        return str(exc)
    return ""


def test_error_message_in_finnish(provider, finnish, tmp_path):
    from osgeo import gdal, osr

    path = str(tmp_path / "geographic.tif")
    ds = gdal.GetDriverByName("GTiff").Create(path, 4, 4, 1, gdal.GDT_Float32)
    ds.SetGeoTransform((24.0, 0.001, 0, 61.0, 0, -0.001))
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(4326)
    ds.SetProjection(srs.ExportToWkt())
    ds = None
    message = _projected_error(path)
    assert "maantieteellisessä koordinaattijärjestelmässä (EPSG:4326, asteina)" in message
    assert "ETRS-TM35FIN (EPSG:3067)" in message


def test_check_message_in_finnish(provider, finnish):
    from qgis.core import QgsProcessingContext

    alg = _alg("costsurface").create()
    problems = alg.check_parameters({"DEM": None}, QgsProcessingContext())
    assert "Anna täsmälleen yksi maalajisyöte: SOIL (rasteri) tai SOIL_VECTOR (polygonit)." in problems
