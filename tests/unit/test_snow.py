"""Snow resistance eq 3.5-3.6 and the 30 %/50 % wheel-diameter rules (§3.2.1)."""

import numpy as np
import pytest

from terrain_mobility.model.snow import chains_needed, snow_passable, snow_resistance_kn


def test_eq_3_5_3_6():
    assert snow_resistance_kn(0.4) == pytest.approx(14.0)  # 35·0.4
    assert snow_resistance_kn(0.4, high_density=True) == pytest.approx(24.0)  # 60·0.4
    assert snow_resistance_kn(-0.1) == 0.0
    h = np.linspace(0, 1, 11)
    assert np.all(np.diff(snow_resistance_kn(h)) > 0)
    assert np.all(snow_resistance_kn(h, True) >= snow_resistance_kn(h))


def test_depth_rules_for_a_1_31_m_wheel():
    d = 1.31  # 30 % = 0.393 m, 50 % = 0.655 m
    h = np.array([0.0, 0.39, 0.40, 0.65, 0.66])
    assert list(chains_needed(h, d)) == [False, False, True, True, False]
    assert list(snow_passable(h, d, chains=False)) == [True, True, False, False, False]
    assert list(snow_passable(h, d, chains=True)) == [True, True, True, True, False]
    assert snow_passable(0.393, d) and snow_passable(0.655, d, chains=True)
