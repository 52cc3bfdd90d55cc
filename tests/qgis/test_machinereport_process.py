"""The machine report through headless qgis_process, as a script user runs it."""

import pytest


def test_qgis_process_json_matches_processing_run(qgis_process, run_alg):
    result = qgis_process("machinereport", {"PRESET": "komatsu875", "INFLATION_PRESSURE_KPA": 400})
    direct = run_alg("machinereport", {"PRESET": "komatsu875", "INFLATION_PRESSURE_KPA": 400})
    for key in ("W_FRONT_KN", "W_REAR_KN", "W_TOTAL_KN", "W_MAX_KN", "NET_POWER_KW",
                "DEFLECTION_REAR_M", "CONTACT_PRESSURE_REAR_KPA", "CONTACT_RADIUS_FRONT_M"):
        assert result["results"][key] == pytest.approx(direct[key], rel=1e-9)
    # eq 2.2 by hand: (0.4*21000 + 16000 + 2000) * 9.81 / 4 / 1000 = 64.746 kN
    assert result["results"]["W_REAR_KN"] == pytest.approx(64.746, abs=1e-3)


def test_qgis_process_reports_bad_value(qgis_process):
    proc = qgis_process("machinereport", {"TYRE_DIAMETER_M": -1}, expect_ok=False)
    assert proc.returncode != 0
    assert "TYRE_DIAMETER_M" in proc.stdout + proc.stderr
