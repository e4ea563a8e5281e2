"""Body-point kinematics against a motion built with scipy rotations and finite differences."""

import numpy as np
from scipy.spatial.transform import Rotation

from tetherdyn.kinematics import points as pk

R0 = np.array([1.0, -2.0, 0.5])
V0 = np.array([0.3, 0.1, -0.2])
W = np.array([0.4, -0.3, 0.7])  # constant global angular velocity [rad/s]
ROT0 = Rotation.from_rotvec([0.2, 0.5, -0.1])
S = np.array([0.5, -0.2, 1.5])


def motion(t):
    """r(t) = R0 + V0 t, A(t) = exp(W~ t) A0: independent of our kernels (scipy)."""
    rot = Rotation.from_rotvec(W * t) * ROT0
    q = rot.as_quat()
    return R0 + V0 * t, np.array([q[3], q[0], q[1], q[2]]), rot


def test_point_position_velocity_acceleration():
    t, d = 0.7, 1e-4
    r, p, rot = motion(t)
    np.testing.assert_allclose(pk.point_position(r, p, S), r + rot.apply(S), atol=1e-14)
    pos = [np.array(pk.point_position(*motion(t + k * d)[:2], S)) for k in (-1, 0, 1)]
    v_fd = (pos[2] - pos[0]) / (2 * d)
    a_fd = (pos[2] - 2 * pos[1] + pos[0]) / d**2
    w_body = rot.inv().apply(W)
    v = pk.point_velocity(V0, p, w_body, S)
    a = pk.point_acceleration(np.zeros(3), p, w_body, np.zeros(3), S)
    # central differences: truncation O(d^2 |W|^3 |S|) ~ 1e-8, rounding 1e-16/d ~ 1e-12
    np.testing.assert_allclose(v, v_fd, atol=1e-8)
    # second difference: rounding 1e-16/d^2 ~ 1e-8 times |r| -> 1e-6
    np.testing.assert_allclose(a, a_fd, atol=1e-6)


def test_point_acceleration_angular_part():
    # spin-up about a fixed axis from rest: a_P = alpha x d exactly (omega = 0 at this instant)
    p = np.array([1.0, 0.0, 0.0, 0.0])
    a = pk.point_acceleration(np.zeros(3), p, np.zeros(3), np.array([0.0, 0.0, 2.0]), S)
    np.testing.assert_allclose(a, np.cross([0.0, 0.0, 2.0], S), atol=1e-15)


def test_small_angle_kinematics_is_first_order_in_theta():
    theta = np.array([1e-3, -2e-3, 0.5e-3])
    exact = R0 + Rotation.from_rotvec(theta).apply(S)
    approx = np.array(pk.small_angle_point_position(R0, theta, S))
    # the neglected term is 1/2 theta x (theta x s): |theta|^2 |s| / 2 ~ 4e-6
    err = np.linalg.norm(exact - approx)
    assert err < 0.6 * np.linalg.norm(theta) ** 2 * np.linalg.norm(S)
    assert err > 1e-3 * np.linalg.norm(theta) ** 2 * np.linalg.norm(S)  # it is second order
    v = pk.small_angle_point_velocity(V0, W, S)
    np.testing.assert_allclose(v, V0 + np.cross(W, S), atol=1e-15)  # 2.22: exact identity
