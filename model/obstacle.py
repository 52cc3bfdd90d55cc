"""Obstacle resistance, §3.1.2 of the paper (eq 3.3-3.4, seed-notes 10).

The obstacle input is a raster of summed obstacle height per metre travelled
(Σh_i / d, m/m); μ_o = k·Σh_i/d (eq 3.4, k = 0.3) and F_O = μ_o·W with W the machine's
total weight (eq 2.3).  A single obstacle higher than the machine's ground clearance
cannot be driven over: no-go.
"""

from __future__ import annotations

import numpy as np

from .parameters import DEFAULTS, ModelParameters

__all__ = ["potential_energy_j", "obstacle_coeff", "obstacle_resistance_kn", "obstacle_passable"]


def potential_energy_j(wheel_mass_kg, obstacle_height_m, params: ModelParameters = DEFAULTS):
    """Potential energy of a wheel on top of an obstacle, eq 3.3: E_p = m·g·h (J)."""
    return np.asarray(wheel_mass_kg, float) * params.gravity_m_s2 * np.asarray(obstacle_height_m, float)


def obstacle_coeff(obstacle_m_per_m, params: ModelParameters = DEFAULTS):
    """Obstacle resistance coefficient, eq 3.4: μ_o = k·Σh_i/d with Σh_i/d in m/m (k = 0.3)."""
    mu = np.maximum(np.asarray(obstacle_m_per_m, float), 0.0)
    if mu.ndim == 0:
        return params.obstacle_loss_k * mu
    mu *= params.obstacle_loss_k  # in place: one temporary for a whole block
    return mu


def obstacle_resistance_kn(obstacle_m_per_m, weight_kn, params: ModelParameters = DEFAULTS):
    """Obstacle resistance F_O = μ_o·W (kN), W the machine's total weight."""
    mu = obstacle_coeff(obstacle_m_per_m, params)
    w = np.asarray(weight_kn, float)
    if mu.ndim == 0 or np.broadcast_shapes(mu.shape, w.shape) != mu.shape:
        return mu * w
    mu *= w  # in place
    return mu


def obstacle_passable(obstacle_height_m, ground_clearance_m):
    """Go/no-go of the highest single obstacle: h ≤ ground clearance."""
    return np.asarray(obstacle_height_m, float) <= np.asarray(ground_clearance_m, float)
