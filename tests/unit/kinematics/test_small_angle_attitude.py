"""The small-angle formulation's attitude of theta (``kinematics.orientation.from_small_angle``):
a spin theta_z about the body axis, then the tilt (theta_x, theta_y, 0), against scipy's
rotations; its body axis ignores theta_z; first order it is I + theta~ (thesis 2.19); the
swing-twist inverse."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tetherdyn.kinematics.euler_parameters import rotation_matrix
from tetherdyn.kinematics.orientation import (
    from_small_angle,
    small_angle_attitudes_into,
    to_small_angle,
)

RNG = np.random.default_rng(26)
THETAS = RNG.uniform(-1.0, 1.0, size=(20, 3))


def _skew(v):
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


@pytest.mark.parametrize("theta", THETAS)
def test_attitude_is_a_spin_then_a_tilt(theta):
    ref = (Rotation.from_rotvec([theta[0], theta[1], 0.0])
           * Rotation.from_rotvec([0.0, 0.0, theta[2]])).as_matrix()
    a = rotation_matrix(np.array(from_small_angle(*theta)))
    # round-off of a product of two rotations
    np.testing.assert_allclose(a, ref, atol=1e-14)
    # the body axis is that of the tilt alone, whatever the yaw
    tilt = Rotation.from_rotvec([theta[0], theta[1], 0.0]).as_matrix()[:, 2]
    np.testing.assert_allclose(a[:, 2], tilt, atol=1e-14)


@pytest.mark.parametrize("theta", THETAS)
def test_swing_twist_inverse(theta):
    # |theta| < pi: the split is unique
    back = np.array(to_small_angle(np.array(from_small_angle(*theta))))
    np.testing.assert_allclose(back, theta, atol=1e-13)
    # p and -p are the same attitude
    back = np.array(to_small_angle(-np.array(from_small_angle(*theta))))
    np.testing.assert_allclose(back, theta, atol=1e-13)


def test_first_order_is_the_linearized_rotation():
    # A(eps u) - (I + eps u~) = O(eps^2): the ratio to eps^2 settles as eps shrinks
    u = np.array([0.3, -0.7, 0.5])
    errs = []
    for eps in (1e-1, 1e-2, 1e-3):
        a = rotation_matrix(np.array(from_small_angle(*(eps * u))))
        errs.append(np.max(np.abs(a - np.eye(3) - _skew(eps * u))) / eps**2)
    # second-order entries: theta~^2 / 2 of a rotation (at most |u|^2 / 2) and the
    # composition's commutator [u_h~, u_z~] / 2 (at most |u_h| |u_z| / 2)
    assert max(errs) < 0.5 * u @ u + 0.5 * np.hypot(u[0], u[1]) * abs(u[2])
    assert errs[-1] == pytest.approx(errs[-2], rel=2e-2)


def test_exact_rotation_of_theta_would_lean_the_axis_with_the_yaw():
    # the reason for the spin-then-tilt attitude: Rodrigues' rotation of theta = (0, a, b)
    # puts the body axis at y = a b / 2 + O(3) (docs/theory/small-angle.md)
    a, b = 0.12, 0.3
    axis = Rotation.from_rotvec([0.0, a, b]).as_matrix()[:, 2]
    assert axis[1] == pytest.approx(a * b / 2.0, rel=0.05)
    ours = rotation_matrix(np.array(from_small_angle(0.0, a, b)))[:, 2]
    assert abs(ours[1]) < 1e-15


def test_rows_into_match_the_scalar_function():
    out = np.empty((len(THETAS), 4))
    small_angle_attitudes_into(np.ascontiguousarray(THETAS), out)
    for th, q in zip(THETAS, out, strict=True):
        np.testing.assert_array_equal(q, np.array(from_small_angle(*th)))
