"""Frozen ground, eq 3.22-3.23 and §3.2.5.2, by hand."""

import numpy as np
import pytest

from terrain_mobility.model.frost import (
    frost_spread_factor,
    frozen_nc,
    frozen_rolling_coeff,
    frozen_safe_wheel_load_kn,
    is_frozen,
    spread_sides_m,
)
from terrain_mobility.model.soil import safe_wheel_load_cohesive_kn, safe_wheel_load_frictional_kn

R_F = 0.268195770156072  # default Machine() front contact radius (eq 2.10)
L_F = 0.3182697567338742  # front contact length (eq 2.9) = B*; L* = b = 0.71


def test_eq_3_22_3_23_peat_20_cm():
    # B*' = 0.318270 + 2·0.2·0.9 = 0.678270 ; L*' = 0.71 + 0.36 = 1.07
    b2, l2 = spread_sides_m(L_F, 0.71, 0.2, 0.9)
    assert b2 == pytest.approx(0.678270, abs=1e-6) and l2 == pytest.approx(1.07)
    # K = 0.678270·1.07 / (0.318270·0.71) = 0.725750 / 0.225972 = 3.211682
    assert frost_spread_factor(L_F, 0.71, 0.2, 0.9) == pytest.approx(3.2116818, rel=1e-6)
    # N_c' = 5·(1 + 0.2·0.678270/1.07)·(1 + 0.2·0.2/0.678270) = 5·1.126779·1.058973 = 5.966148
    assert frozen_nc(L_F, 0.71, 0.2, 0.9) == pytest.approx(5.966148, rel=1e-6)
    # peat c = 10: K·π·r²·1.3·c·N_c' = 3.211682·0.2259715·1.3·10·5.966148 = 56.289 kN
    w = frozen_safe_wheel_load_kn(R_F, L_F, 0.71, 0.2, 0.9, 10.0)
    assert w == pytest.approx(56.28901, rel=1e-6)
    assert w > 30.117  # Lehtonen et al. 2019: 20 cm of frost carries heavy machines


def test_no_frost_reduces_to_unfrozen_equations():
    assert frost_spread_factor(L_F, 0.71, 0.0, 1.0) == 1.0
    assert frozen_safe_wheel_load_kn(R_F, L_F, 0.71, 0.0, 1.0, 25.0) == pytest.approx(
        safe_wheel_load_cohesive_kn(R_F, 25.0, L_F, 0.71)
    )
    # frictional: K × eq 3.11 (the Nγ term), no cohesion
    assert frozen_safe_wheel_load_kn(R_F, L_F, 0.71, 0.0, 1.0, 0.0, 16.65, 34.0) == pytest.approx(
        safe_wheel_load_frictional_kn(R_F, 16.65, 34.0)
    )
    k = frost_spread_factor(L_F, 0.71, 0.3, 1.0)
    assert frozen_safe_wheel_load_kn(R_F, L_F, 0.71, 0.3, 1.0, 0.0, 16.65, 34.0) == pytest.approx(
        k * safe_wheel_load_frictional_kn(R_F, 16.65, 34.0)
    )


def test_deeper_frost_carries_more():
    d = np.linspace(0, 1.5, 151)
    for tan_beta in (0.9, 1.0):
        w = frozen_safe_wheel_load_kn(R_F, L_F, 0.71, d, tan_beta, 10.0)
        assert np.all(np.diff(w) > 0)
    # a wider spreading angle carries more
    assert frozen_safe_wheel_load_kn(R_F, L_F, 0.71, 0.2, 1.0, 10.0) > frozen_safe_wheel_load_kn(
        R_F, L_F, 0.71, 0.2, 0.9, 10.0
    )


def test_frozen_rolling_and_threshold():
    assert frozen_rolling_coeff() == pytest.approx(0.06)  # 0.04 + 0.02
    assert list(is_frozen(np.array([0.0, 0.049, 0.05, 0.5]))) == [False, False, True, True]
