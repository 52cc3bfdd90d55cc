"""Table 3.1 slope resistance (seed-notes 6) and lateral inclination (seed-notes 9)."""

import numpy as np
import pytest

from terrain_mobility.model.slope import (
    lateral_inclination_deg,
    lateral_ok,
    slope_resistance_coeff,
    slope_resistance_kn,
)


@pytest.mark.parametrize(
    "alpha, mu",
    [
        (10.0, np.sin(np.radians(10))),  # uphill: sin α
        (0.0, 0.0),  # flat
        (-3.0, np.sin(np.radians(-3))),  # gentle downhill: sin α (expulsive)
        (-5.0, np.sin(np.radians(-5))),  # maximum expulsive force, −0.0871557
        (-7.0, -0.0174311 * -7.0 - 0.174311),  # printed linear piece: −0.0523133
        (-10.0, 0.0),  # expulsive turns resistive
        (-15.0, np.sin(np.radians(5))),  # sin(|α| − 10°) = 0.0871557
        (-30.0, np.sin(np.radians(20))),
    ],
)
def test_table_3_1_breakpoints(alpha, mu):
    assert slope_resistance_coeff(alpha) == pytest.approx(mu, abs=2e-6)


@pytest.mark.parametrize("alpha", [-5.0, -10.0, -15.0])
def test_table_3_1_continuity(alpha):
    eps = 1e-7
    left = slope_resistance_coeff(alpha - eps)
    right = slope_resistance_coeff(alpha + eps)
    assert left == pytest.approx(right, abs=1e-6)


def test_linear_piece_matches_printed_coefficients():
    a = np.linspace(-14.9, -5.1, 50)
    assert np.allclose(slope_resistance_coeff(a), -0.0174311 * a - 0.174311, atol=2e-6)


def test_eq_3_1_force():
    # F_G = sin 10°·301.3632 = 52.331 kN
    assert slope_resistance_kn(10.0, 301.3632) == pytest.approx(0.17364818 * 301.3632, rel=1e-7)


def test_lateral_inclination():
    # gradient 0.1 m/m eastward; moving north the whole slope is lateral: atan 0.1 = 5.7106°
    assert lateral_inclination_deg(0.1, 0.0, 0.0, 1.0) == pytest.approx(5.7105931)
    assert lateral_inclination_deg(0.1, 0.0, 1.0, 0.0) == pytest.approx(0.0)
    # diagonal move (1, 1): |0.1·(−1)| / √2 = 0.0707107 → 4.0446°
    expected = np.degrees(np.arctan(0.1 / np.sqrt(2)))
    assert lateral_inclination_deg(0.1, 0.0, 1.0, 1.0) == pytest.approx(expected)
    assert lateral_ok(8.5) and not lateral_ok(8.51)
