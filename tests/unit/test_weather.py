"""Weather object: Stefan 6.1, snow coefficient 6.2 / table 6.2, cold content, thaw 6.3."""

import numpy as np
import pytest

from terrain_mobility.model.weather import (
    cold_content_ch,
    modified_cold_content_ch,
    positive_degree_hours,
    season_arrays,
    snow_insulation_coeff,
    stefan_frost_depth_cm,
    thaw_depth_cm,
)

TABLE_6_2 = [(10, 0.90), (20, 0.60), (30, 0.40), (40, 0.20), (50, 0.15), (60, 0.10), (70, 0.05)]


def test_eq_6_1_stefan():
    # z = k·√F = 1.159·√10000 = 115.9 cm (gravel and sand, table 6.1)
    assert stefan_frost_depth_cm(10000.0, 1.159) == pytest.approx(115.9)
    # clay k = 0.828, F = 2500: 0.828·50 = 41.4 cm
    assert stefan_frost_depth_cm(2500.0, 0.828) == pytest.approx(41.4)
    assert stefan_frost_depth_cm(-5.0, 1.0) == 0.0


@pytest.mark.parametrize("cm, a", TABLE_6_2)
def test_table_6_2_rows(cm, a):
    assert snow_insulation_coeff(cm) == pytest.approx(a)


def test_table_6_2_interpolation_and_eq_6_2():
    assert snow_insulation_coeff(0.0) == 1.0  # bare ground
    assert snow_insulation_coeff(15.0) == pytest.approx(0.75)  # halfway 0.90 → 0.60
    assert snow_insulation_coeff(5.0) == pytest.approx(0.95)  # halfway 1.0 → 0.90
    assert snow_insulation_coeff(150.0) == pytest.approx(0.05)  # "> 70 cm"
    assert modified_cold_content_ch(10000.0, 30.0) == pytest.approx(4000.0)  # 0.40·10000
    h = np.linspace(0, 100, 101)
    assert np.all(np.diff(snow_insulation_coeff(h)) <= 0)


def test_cold_content_from_daily_means():
    # negative days −5, −10, −3 → 24·18 = 432 °C·h; the +2 °C day adds nothing
    assert cold_content_ch([-5.0, -10.0, 2.0, -3.0]) == pytest.approx(432.0)
    assert cold_content_ch(np.zeros(5) + 3.0) == 0.0


def test_eq_6_3_thaw_and_thaw_sum():
    assert thaw_depth_cm(100.0) == pytest.approx(11.0)  # 1.1·√100
    # P_t = max(0, P_{t−1} + 24·T): 48, 24, 0, 72, 168
    p = positive_degree_hours([2.0, -1.0, -5.0, 3.0, 4.0])
    assert list(p) == pytest.approx([48.0, 24.0, 0.0, 72.0, 168.0])


def test_season_arrays_per_cell():
    temps = np.array([-10.0, -10.0, 2.0, -10.0, 5.0, 5.0])
    k = np.array([[1.159, 0.828]])
    s = season_arrays(temps, k)
    assert s.frost_depth_cm.shape == (6, 1, 2)
    # day 2: F = 480 °C·h → z = 1.159·√480 = 25.393 cm
    assert s.cold_content_ch[1, 0, 0] == pytest.approx(480.0)
    assert s.frost_depth_cm[1, 0, 0] == pytest.approx(1.159 * np.sqrt(480.0))
    # mid-winter thaw day: F unchanged, surface thawed 1.1·√48 = 7.62 cm, no bearing frost
    assert s.cold_content_ch[2, 0, 0] == pytest.approx(480.0)
    assert s.thaw_depth_cm[2, 0, 0] == pytest.approx(1.1 * np.sqrt(48.0))
    assert s.surface_frost_cm[2, 0, 0] == 0.0
    # next frost day refreezes it: P = max(0, 48 − 240) = 0, F = 720
    assert s.thaw_depth_cm[3, 0, 0] == 0.0
    assert s.surface_frost_cm[3, 0, 1] == pytest.approx(0.828 * np.sqrt(720.0))
    assert np.all(np.diff(s.frost_depth_cm, axis=0) >= 0)
    assert np.all(s.thaw_depth_cm <= s.frost_depth_cm)
    assert np.all(s.frozen_thickness_cm >= 0)


def test_snow_cover_reduces_frost():
    temps = np.full(30, -10.0)
    bare = season_arrays(temps, 1.159)
    snowy = season_arrays(temps, 1.159, snow_depth_cm=30.0)
    # F_mod = 0.4·F → z ratio √0.4
    assert snowy.frost_depth_cm[-1] == pytest.approx(bare.frost_depth_cm[-1] * np.sqrt(0.4))
    varying = season_arrays(temps, 1.159, snow_depth_cm=np.linspace(0, 60, 30))
    assert snowy.frost_depth_cm[-1] < varying.frost_depth_cm[-1] < bare.frost_depth_cm[-1]


def test_one_mild_day_keeps_the_frost_plate():
    # 60 days at −10 °C, then one day at +0.5 °C: P = 0.5·24 = 12 °C·h → thaw 1.1·√12 = 3.81 cm,
    # thinner than the 5 cm of frozen_min_depth_m: the frost still spreads the load (eq 3.22).
    temps = np.array([-10.0] * 60 + [0.5])
    s = season_arrays(temps, np.array([[0.6]]))
    assert s.thaw_depth_cm[-1, 0, 0] == pytest.approx(1.1 * np.sqrt(12.0))
    assert s.surface_frost_cm[-1, 0, 0] == pytest.approx(s.frost_depth_cm[-1, 0, 0])
    # a thaw of 5 cm or more (P ≥ (5/1.1)² = 20.7 °C·h) removes it
    s = season_arrays(np.array([-10.0] * 60 + [1.0]), np.array([[0.6]]))  # P = 24 → 5.39 cm
    assert s.surface_frost_cm[-1, 0, 0] == 0.0
