"""Rolling resistance eq 3.17-3.20 with sinkage 3.19 and the virtual wheel 2.7, by hand."""

import numpy as np
import pytest

from terrain_mobility.model.machine import contact_area_m2, deflection_m, virtual_wheel_radius_m
from terrain_mobility.model.rolling import (
    rolling_coeff,
    rolling_geometry_ok,
    sinkage_m,
    total_rolling_resistance_kn,
    wheel_rolling_resistance_kn,
)

Q_F = 133.2786960480288  # default Machine() front contact pressure (eq 2.6), kPa
D_F = 0.0280591824825  # front deflection (eq 2.5), m
R_WHEEL = 0.655  # 1.31 m tyre


def test_eq_3_19_sinkage_on_sand():
    # z = q·b/E = 133.2787·0.71/45000 = 0.00210284 m
    assert sinkage_m(Q_F, 0.71, 45000.0) == pytest.approx(0.00210284165, rel=1e-8)


def test_eq_3_18_with_virtual_wheel_on_sand():
    z = 0.0021028416487577878
    # eq 2.7: r² − (r − z − δ)² = 0.429025 − 0.624838² = 0.0386025 → √ = 0.196475
    #         r² − (r − δ)²     = 0.429025 − 0.626941² = 0.0359702 → √ = 0.189658
    #         R = (z² + 0.386133²)/(2z) = 0.1491034/0.0042057 = 35.4528 m
    assert virtual_wheel_radius_m(z, R_WHEEL, D_F) == pytest.approx(35.452831, rel=1e-6)
    # μ_R = 0.04 + z/√(2Rz) = 0.04 + √(0.0021028/70.9057) = 0.04 + 0.0054458 = 0.0454458
    assert rolling_coeff(z, R_WHEEL, D_F) == pytest.approx(0.0454458143, rel=1e-8)


def test_zero_sinkage_is_tyre_internal_only():
    assert rolling_coeff(0.0, R_WHEEL, D_F) == pytest.approx(0.04)


def test_geometry_guard_is_inf_never_nan():
    z = np.array([0.5, 0.655, 1.0, 5.0, 1e6])
    with np.errstate(all="raise"):
        mu = rolling_coeff(z, R_WHEEL, D_F)
    ok = rolling_geometry_ok(z, R_WHEEL, D_F)
    assert list(ok) == [True, False, False, False, False]
    assert np.isfinite(mu[0]) and np.all(np.isposinf(mu[1:]))
    assert not np.any(np.isnan(mu))


def test_rolling_grows_with_sinkage():
    z = np.linspace(0.0, 0.6, 61)
    mu = rolling_coeff(z, R_WHEEL, D_F)
    assert np.all(np.diff(mu) > 0)


def test_eq_3_17_3_20():
    assert wheel_rolling_resistance_kn(0.05, 30.0) == pytest.approx(1.5)
    # 4·0.05·30 + 4·0.06·45 = 6 + 10.8 = 16.8 kN
    assert total_rolling_resistance_kn([0.05, 0.06], [30.0, 45.0], [4, 4]) == pytest.approx(16.8)


def test_higher_inflation_pressure_smaller_contact_area():
    p = np.linspace(100, 600, 26)
    area = contact_area_m2(0.71, 1.31, deflection_m(30.117, p))
    assert np.all(np.diff(area) < 0)
