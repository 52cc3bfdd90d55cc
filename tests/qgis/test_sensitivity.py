"""terrainmobility:sensitivity through processing.run: CSV contract, zero effects, signs, bad input."""

import csv

import pytest
from qgis.core import QgsProcessingException

CONTRACT = ["parameter", "value", "change_pct", "wheel_load_kn", "contact_pressure_kpa", "sinkage_m",
            "rolling_coeff", "safe_load_margin", "resistance_kn", "speed_m_s", "cost_kj_per_100m", "go",
            "elasticity"]


def _rows(path):
    with open(path, encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def test_csv_and_html(run_alg, tmp_path):
    out = run_alg("sensitivity", {
        "PRESET": "jd1110d", "SOIL_CODE": 3, "SNOW_DEPTH_M": 0.1,
        "PARAMETERS": ["INFLATION_PRESSURE_KPA", "MOISTURE_PCT", "COHESION_KPA", "SNOW_DEPTH_M"],
        "OUTPUT_CSV": str(tmp_path / "s.csv"), "OUTPUT_HTML": str(tmp_path / "s.html"),
    })
    rows = _rows(out["OUTPUT_CSV"])
    assert list(rows[0])[:len(CONTRACT)] == CONTRACT
    by = {}
    for r in rows:
        by.setdefault(r["parameter"], []).append(r)
    assert len(by["INFLATION_PRESSURE_KPA"]) == 11  # ±50 % in 5 steps each side + base
    q = [float(r["contact_pressure_kpa"]) for r in by["INFLATION_PRESSURE_KPA"]]
    assert q == sorted(q) and q[0] < q[-1]  # higher pressure → higher contact pressure
    fb = [float(r["resistance_kn"]) for r in by["SNOW_DEPTH_M"]]
    assert fb == sorted(fb) and fb[0] < fb[-1]  # deeper snow → higher F_b
    # moisture on a frictional sand: θ of eq 3.21 is for cohesive soils, but E moves within table 3.5's range
    # (docs/model.md "Moisture, E and the water table"): wetter sand sinks deeper; the wheel load stays
    moist = by["MOISTURE_PCT"]
    z = [float(r["sinkage_m"]) for r in moist]
    assert z == sorted(z) and z[0] < z[-1]
    assert len({r["wheel_load_kn"] for r in moist}) == 1
    assert len(by["COHESION_KPA"]) == 1  # no cohesion on sand: single unchanged row
    page = (tmp_path / "s.html").read_text(encoding="utf-8")
    assert "<svg" in page and "Elasticities at the base" in page


def test_user_values(run_alg, tmp_path):
    out = run_alg("sensitivity", {
        "PRESET": "jd1110d", "SOIL_CODE": 8, "PARAMETERS": ["SLOPE_DEG"],
        "VALUES": "INFLATION_PRESSURE_KPA=200,300,400\nSLOPE_DEG=-20,-10,0,10,20",
        "OUTPUT_CSV": str(tmp_path / "s.csv"), "OUTPUT_HTML": "",
    })
    rows = _rows(out["OUTPUT_CSV"])
    slope = [r for r in rows if r["parameter"] == "SLOPE_DEG"]
    assert [float(r["value"]) for r in slope] == [-20, -10, 0, 10, 20]
    cost = [float(r["cost_kj_per_100m"]) for r in slope]
    assert cost[3] > cost[2] and cost[4] > cost[3]
    pressure = [r for r in rows if r["parameter"] == "INFLATION_PRESSURE_KPA"]
    assert [float(r["value"]) for r in pressure] == [200, 300, 400]


@pytest.mark.parametrize(
    "params, words",
    [
        ({"PARAMETERS": ["INFLATION_PRESSURE_KPA"], "RANGE_PCT": 100}, "INFLATION_PRESSURE_KPA"),
        ({"PARAMETERS": ["YOUNGS_MODULUS_KPA"], "RANGE_PCT": 120}, "must stay > 0"),
        ({"SOIL_CODE": 99}, "SOIL_CODE"),
        ({"VALUES": "PRESSURE=1,2"}, "VALUES"),
        ({"VALUES": "SNOW_DEPTH_M=-0.1,0.2"}, "must not be negative"),
        ({"TYRE_DIAMETER_M": -1}, "TYRE_DIAMETER_M"),
    ],
)
def test_bad_input(run_alg, tmp_path, params, words):
    with pytest.raises(QgsProcessingException) as err:
        run_alg("sensitivity", {"PRESET": "jd1110d", "OUTPUT_CSV": str(tmp_path / "s.csv"), **params})
    assert words in str(err.value)
