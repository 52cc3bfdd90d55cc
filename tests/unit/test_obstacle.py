"""Obstacle resistance eq 3.3-3.4 (k = 0.3) and the no-go height."""

import pytest

from terrain_mobility.model.obstacle import (
    obstacle_coeff,
    obstacle_passable,
    obstacle_resistance_kn,
    potential_energy_j,
)
from terrain_mobility.model.parameters import DEFAULTS


def test_eq_3_3():
    assert potential_energy_j(1000.0, 0.2) == pytest.approx(1962.0)  # 1000 kg · 9.81 · 0.2 m


def test_eq_3_4_and_force():
    # Σh/d = 0.1 m/m → μ_o = 0.3·0.1 = 0.03 ; F_O = 0.03·301.3632 = 9.0409 kN
    assert obstacle_coeff(0.1) == pytest.approx(0.03)
    assert obstacle_resistance_kn(0.1, 301.3632) == pytest.approx(9.040896)
    p = DEFAULTS.with_overrides(obstacle_loss_k=0.1)
    assert obstacle_coeff(0.1, p) == pytest.approx(0.01)


def test_no_go_height():
    assert obstacle_passable(0.6, 0.6) and not obstacle_passable(0.61, 0.6)
