"""Ice, §3.2.6 and table 3.7 (seed-notes 15)."""

import numpy as np
import pytest

from terrain_mobility.model.ice import (
    effective_ice_cm,
    ice_allowed_mass_t,
    ice_passable,
    ice_rolling_coeff,
    ice_table_mass_t,
    thaw_allowance_days,
)

TABLE_3_7 = [(20, 2.0), (25, 3.0), (30, 4.5), (40, 7.0), (50, 12.0), (60, 17.0), (70, 23.0),
             (80, 31.0), (90, 39.0), (100, 48.0), (105, 60.0)]  # fmt: skip


@pytest.mark.parametrize("cm, t", TABLE_3_7)
def test_table_3_7_rows(cm, t):
    assert ice_table_mass_t(cm) == pytest.approx(t)


def test_interpolation_and_ends():
    assert ice_table_mass_t(22.5) == pytest.approx(2.5)  # halfway 2.0 → 3.0
    assert ice_table_mass_t(35.0) == pytest.approx(5.75)  # halfway 4.5 → 7.0
    assert ice_table_mass_t(102.5) == pytest.approx(54.0)  # halfway 48 → 60
    assert ice_table_mass_t(19.9) == 0.0 and ice_table_mass_t(0.0) == 0.0  # below the table: no-go
    assert ice_table_mass_t(200.0) == pytest.approx(60.0)  # not extrapolated
    h = np.linspace(20, 105, 200)
    assert np.all(np.diff(ice_table_mass_t(h)) > 0)


def test_effective_depth():
    assert effective_ice_cm(30.0, 20.0) == pytest.approx(40.0)  # 30 + ½·20
    assert ice_allowed_mass_t(30.0, 20.0) == pytest.approx(7.0)


def test_thaw_days_and_allowance():
    # 50 cm, 2 days above 0 °C: 12 − 2·5 = 2 t ; 3 days: max(0, 12 − 15) = 0
    assert ice_allowed_mass_t(50.0, 0.0, thaw_days=2) == pytest.approx(2.0)
    assert ice_allowed_mass_t(50.0, 0.0, thaw_days=3) == 0.0
    # 125 cm: floor((125 − 105)/10) = 2 free days; 3 thaw days → 60 − 5 = 55 t
    assert thaw_allowance_days(125.0) == 2 and thaw_allowance_days(114.9) == 0
    assert ice_allowed_mass_t(125.0, 0.0, thaw_days=2) == pytest.approx(60.0)
    assert ice_allowed_mass_t(125.0, 0.0, thaw_days=3) == pytest.approx(55.0)


def test_stop_above_4_degrees():
    assert ice_allowed_mass_t(100.0, 0.0, air_temp_c=4.0) == pytest.approx(48.0)
    assert ice_allowed_mass_t(100.0, 0.0, air_temp_c=4.1) == 0.0


def test_passable_for_default_machine_mass():
    mass_t = 30.72  # Machine() total mass 30 720 kg
    # 23 t at 70 cm, 31 t at 80 cm → 30.72 t needs 70 + 10·(30.72 − 23)/8 = 79.65 cm
    assert not ice_passable(mass_t, 79.6, 0.0) and ice_passable(mass_t, 79.7, 0.0)
    assert not ice_passable(0.5, 10.0, 0.0)  # no ice at all: no-go for any mass
    assert ice_rolling_coeff() == 0.015
