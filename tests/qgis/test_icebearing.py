"""terrainmobility:icebearing: table 3.7 at its rows, thaw-day reduction, +4 °C stop, bad input."""

import pytest
from qgis.core import QgsFeature, QgsGeometry, QgsProcessingException, QgsVectorLayer

TABLE_3_7 = [(20, 2.0), (25, 3.0), (30, 4.5), (40, 7.0), (50, 12.0), (60, 17.0), (70, 23.0), (80, 31.0),
             (90, 39.0), (100, 48.0), (105, 60.0)]


def _lakes(rows):
    """Memory layer of square lakes with fields blue, snow, days, air (None = NULL)."""
    layer = QgsVectorLayer("Polygon?crs=EPSG:3067&field=name:string&field=blue:double&field=snow:double"
                           "&field=days:double&field=air:double", "lakes", "memory")
    feats = []
    for i, (blue, snow, days, air) in enumerate(rows):
        f = QgsFeature(layer.fields())
        x = 1000.0 * i
        f.setGeometry(QgsGeometry.fromWkt(f"POLYGON(({x} 0,{x + 500} 0,{x + 500} 500,{x} 500,{x} 0))"))
        f.setAttributes([f"lake{i}", blue, snow, days, air])
        feats.append(f)
    layer.dataProvider().addFeatures(feats)
    return layer


def _run(run_alg, layer, **extra):
    params = {"WATER": layer, "ICE_BLUE_FIELD": "blue", "ICE_SNOW_FIELD": "snow", "THAW_DAYS_FIELD": "days",
              "AIR_TEMP_FIELD": "air", "OUTPUT": "memory:", **extra}
    out = run_alg("icebearing", params)
    return [f for f in out["OUTPUT"].getFeatures()]


def test_table_3_7_rows(run_alg):
    # blue ice = the table depth, no snow ice: allowed mass = the table's mass exactly
    feats = _run(run_alg, _lakes([(cm, 0.0, 0.0, -5.0) for cm, _t in TABLE_3_7]), PRESET="jd1110d")
    assert [f["effective_ice_cm"] for f in feats] == pytest.approx([cm for cm, _ in TABLE_3_7])
    assert [f["allowed_mass_t"] for f in feats] == pytest.approx([t for _, t in TABLE_3_7])
    # JD 1110D loaded: 20467 + 8500 + 1753 kg = 30.72 t → passes from 80 cm (31 t) on
    mass = (20467 + 8500 + 1753) / 1000
    assert feats[0]["machine_mass_t"] == pytest.approx(mass, abs=1e-3)
    assert [f["go"] for f in feats] == [0] * 7 + [1] * 4
    assert "heavier than the allowed 23.0 t" in feats[6]["reason"]
    assert feats[7]["reason"].startswith("ok")


def test_snow_ice_counts_half_and_interpolation(run_alg):
    # 30 cm blue + 20 cm snow ice = 40 cm effective → 7.0 t; 35 cm → halfway 4.5 … 7.0 = 5.75 t
    feats = _run(run_alg, _lakes([(30.0, 20.0, 0.0, -5.0), (35.0, 0.0, 0.0, -5.0), (15.0, 0.0, 0.0, -5.0)]))
    assert feats[0]["effective_ice_cm"] == pytest.approx(40.0)
    assert feats[0]["allowed_mass_t"] == pytest.approx(7.0)
    assert feats[1]["allowed_mass_t"] == pytest.approx(5.75)
    assert feats[2]["allowed_mass_t"] == 0.0 and "thinner than 20 cm" in feats[2]["reason"]


def test_thaw_day_reduction_and_stop(run_alg):
    rows = [
        (80.0, 0.0, 2.0, 2.0),   # 31 t − 2·5 t = 21 t
        (125.0, 0.0, 2.0, 2.0),  # > 105 cm: floor((125 − 105)/10) = 2 free days → 60 t
        (125.0, 0.0, 3.0, 2.0),  # 3 days, 2 free → 60 − 5 = 55 t
        (100.0, 0.0, 20.0, 1.0),  # 48 − 100 → 0 t (never negative)
        (100.0, 0.0, 0.0, 4.5),  # above +4 °C: stop
    ]
    feats = _run(run_alg, _lakes(rows), PRESET="jd1110d")
    assert [f["allowed_mass_t"] for f in feats] == pytest.approx([21.0, 60.0, 55.0, 0.0, 0.0])
    assert [f["go"] for f in feats] == [0, 1, 1, 0, 0]
    assert "+4 °C" in feats[4]["reason"]
    assert "2 allowed without reduction" in feats[2]["reason"]


def test_constants_and_nulls(run_alg):
    layer = _lakes([(None, None, None, None), (60.0, None, None, None)])
    feats = _run(run_alg, layer, ICE_BLUE_CM=90.0, ICE_SNOW_CM=10.0)
    assert feats[0]["effective_ice_cm"] == pytest.approx(95.0)  # 90 + ½·10 from the constants
    assert feats[1]["effective_ice_cm"] == pytest.approx(65.0)  # field 60 + constant ½·10
    assert feats[0]["name"] == "lake0"  # input fields are kept


@pytest.mark.parametrize("row, words", [((-5.0, 0.0, 0.0, -5.0), "ICE_BLUE_FIELD"),
                                         ((40.0, -1.0, 0.0, -5.0), "negative"),
                                         ((40.0, 0.0, -2.0, -5.0), "THAW_DAYS_FIELD")])
def test_negative_thickness(run_alg, row, words):
    with pytest.raises(QgsProcessingException) as err:
        _run(run_alg, _lakes([row]))
    assert words in str(err.value)


def test_negative_constant(run_alg):
    with pytest.raises(QgsProcessingException):
        run_alg("icebearing", {"WATER": _lakes([(40.0, 0, 0, -5)]), "ICE_BLUE_CM": -3, "OUTPUT": "memory:"})


def test_unused_ice_field_is_pointed_out(run_alg):
    from qgis.core import QgsProcessingFeedback

    class Warnings(QgsProcessingFeedback):
        def __init__(self):
            super().__init__()
            self.warnings = []

        def pushWarning(self, text):  # noqa: N802
            self.warnings.append(text)

    layer = QgsVectorLayer("Polygon?crs=EPSG:3067&field=blue_ice_cm:double", "lakes", "memory")
    f = QgsFeature(layer.fields())
    f.setGeometry(QgsGeometry.fromWkt("POLYGON((0 0,500 0,500 500,0 500,0 0))"))
    f.setAttributes([90.0])
    layer.dataProvider().addFeatures([f])
    feedback = Warnings()
    out = run_alg("icebearing", {"WATER": layer, "OUTPUT": "memory:"}, feedback=feedback)
    feat = next(out["OUTPUT"].getFeatures())
    assert feat["effective_ice_cm"] == pytest.approx(40.0)  # the constant, as documented
    assert any("blue_ice_cm" in w and "ICE_BLUE_FIELD" in w for w in feedback.warnings), feedback.warnings
