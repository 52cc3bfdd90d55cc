import pytest
from qgis.core import QgsProcessingException


def test_provider_loads(provider):
    assert provider is not None
    assert provider.name() == "Terrain mobility"
    assert provider.algorithm("machinereport") is not None


def test_machinereport_numbers(run_alg, tmp_path):
    out = run_alg("machinereport", {"PRESET": "jd1110d", "OUTPUT_HTML": str(tmp_path / "r.html")})
    # eq 2.1: 0.6 * 20467 kg * 9.81 / 4 / 1000 = 30.117 kN
    assert out["W_FRONT_KN"] == pytest.approx(0.6 * 20467 * 9.81 / 4 / 1000)
    assert out["W_TOTAL_KN"] == pytest.approx((20467 + 8500 + 1753) * 9.81 / 1000)
    assert out["NET_POWER_KW"] == pytest.approx(0.55 * 136)
    assert "Machine report" in (tmp_path / "r.html").read_text(encoding="utf-8")


def test_explicit_value_overrides_preset(run_alg):
    out = run_alg("machinereport", {"PRESET": "jd1110d", "INFLATION_PRESSURE_KPA": 450, "WHEELS_PER_AXLE": 2})
    w = 0.6 * 20467 * 9.81 / 2 / 1000
    assert out["W_FRONT_KN"] == pytest.approx(w)
    assert out["DEFLECTION_FRONT_M"] == pytest.approx((0.365 + 170 / 450) * w / 1000)


def test_unloaded_machine_ignores_load(run_alg):
    out = run_alg("machinereport", {"PRESET": "jd1110d", "MACHINE_TYPE": "unloaded"})
    assert out["W_TOTAL_KN"] == pytest.approx((20467 + 1753) * 9.81 / 1000)


@pytest.mark.parametrize(
    "params, words",
    [
        ({"TARE_MASS_KG": -5}, "TARE_MASS_KG"),
        ({"INFLATION_PRESSURE_KPA": 0}, "INFLATION_PRESSURE_KPA"),
        ({"INFLATION_PRESSURE_KPA": 5000}, "1000"),
        ({"TYRE_WIDTH_M": 2.0, "TYRE_DIAMETER_M": 1.0}, "smaller than"),
        ({"WHEELS_PER_AXLE": 0}, "WHEELS_PER_AXLE"),
        ({"TARE_MASS_KG": 250000}, "200000"),
    ],
)
def test_bad_input_clear_error(run_alg, params, words):
    with pytest.raises(QgsProcessingException) as err:
        run_alg("machinereport", {"PRESET": "jd1110d", **params})
    assert words in str(err.value)


def test_machine_file_round_trip(run_alg, tmp_path):
    path = tmp_path / "m.json"
    first = run_alg("machinereport", {"PRESET": "jd1270d", "OUTPUT_MACHINE_FILE": str(path)})
    again = run_alg("machinereport", {"PRESET": "jd1110d", "MACHINE_FILE": str(path)})
    assert again["W_REAR_KN"] == pytest.approx(first["W_REAR_KN"])
    assert again["W_FRONT_KN"] == pytest.approx(first["W_FRONT_KN"])


def test_malformed_machine_file(run_alg, tmp_path):
    path = tmp_path / "bad.json"
    path.write_text("{not json", encoding="utf-8")
    with pytest.raises(QgsProcessingException) as err:
        run_alg("machinereport", {"MACHINE_FILE": str(path)})
    assert "MACHINE_FILE" in str(err.value)


def test_unknown_preset(run_alg):
    with pytest.raises(QgsProcessingException):
        run_alg("machinereport", {"PRESET": "tractor9000"})
