"""The small-angle dynamics use the angular velocity of the attitude the loads see.

``small_angle_equations.attitude_rate`` must be the angular velocity of the attitude
:func:`tetherdyn.kinematics.orientation.from_small_angle` along theta(t), i.e. the omega of
:math:`\\dot A A^T = \\tilde\\omega`, and ``project_moments`` its transpose (virtual work
:math:`N\\cdot\\omega = (B^T N)\\cdot\\dot\\theta`). Reference: a central difference of the
rotation matrix along a path theta(t), independent of the kernel's formula.
"""

from __future__ import annotations

import numpy as np

from tetherdyn.coupling.small_angle_equations import attitude_rate, project_moments
from tetherdyn.kinematics.euler_parameters import rotation_matrix_into
from tetherdyn.kinematics.orientation import from_small_angle


def _rot(th: np.ndarray) -> np.ndarray:
    r = np.zeros((3, 3))
    rotation_matrix_into(np.array(from_small_angle(*th)), r)
    return r


def test_attitude_rate_is_the_attitude_angular_velocity() -> None:
    rng = np.random.default_rng(3)
    for _ in range(20):
        th = rng.uniform(-0.3, 0.3, 3)
        dth = rng.uniform(-1.0, 1.0, 3)
        h = 1e-6
        w_mat = (_rot(th + h * dth) - _rot(th - h * dth)) / (2 * h) @ _rot(th).T
        ref = np.array([w_mat[2, 1], w_mat[0, 2], w_mat[1, 0]])
        got = np.array(attitude_rate(th[0], th[1], *dth))
        # central difference: error h^2 |dth|^3 ~ 1e-12, round-off 1e-16 / h ~ 1e-10
        assert np.max(np.abs(got - ref)) < 1e-8, (th, dth, got, ref)
        # theta' to first order: omega - theta' = theta_z' (n - e_z) + tau x tau' / 2 + ...,
        # |n - e_z| <= |tau|, so below 2 |theta| |theta'|
        assert np.linalg.norm(got - dth) < 2.0 * np.linalg.norm(th) * np.linalg.norm(dth)
        # the spin rate turns the body about its axis R e_z
        spin = np.array(attitude_rate(th[0], th[1], 0.0, 0.0, 1.0))
        assert np.max(np.abs(spin - _rot(th)[:, 2])) < 1e-14


def test_project_moments_is_the_transpose() -> None:
    rng = np.random.default_rng(4)
    for _ in range(10):
        th = rng.uniform(-0.3, 0.3, 3)
        dth = rng.uniform(-1.0, 1.0, 3)
        n = rng.uniform(-1.0, 1.0, 3)
        r = np.zeros(6)
        r[3:6] = n
        x = np.concatenate([np.zeros(3), th])
        project_moments(x, r)
        # power: (B^T N) . theta' = N . omega
        assert abs(r[3:6] @ dth - n @ np.array(attitude_rate(th[0], th[1], *dth))) < 1e-14
