"""Hypothesis properties of the Euler-parameter kernels and of the kinematic update."""

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from tetherdyn.buoy.rigid_body import initial_state
from tetherdyn.buoy.simulate import RigidBodyProperties, simulate_buoy
from tetherdyn.kinematics import euler_parameters as ep

comp = st.floats(-1.0, 1.0, allow_nan=False)
quat = st.tuples(comp, comp, comp, comp).filter(lambda q: sum(x * x for x in q) > 1e-3)
rate = st.floats(-3.0, 3.0, allow_nan=False)


def unit(q):
    q = np.array(q, dtype=float)
    return q / np.linalg.norm(q)


@settings(deadline=None)  # the first call loads compiled kernels
@given(quat)
def test_rotation_matrix_is_proper_orthonormal(q):
    a = ep.rotation_matrix(unit(q))
    # rounding of a quadratic form of unit-norm numbers
    np.testing.assert_allclose(a @ a.T, np.eye(3), atol=1e-14)
    assert abs(np.linalg.det(a) - 1.0) < 1e-14


@settings(deadline=None)
@given(quat, rate, rate, rate)
def test_rate_is_tangent_to_the_constraint(q, wx, wy, wz):
    p = unit(q)
    # p.p' = 0 for every omega' (derivative of 3.5); rounding only
    assert abs(p @ np.array(ep.rate_from_body_omega(p, wx, wy, wz))) < 1e-15 * (
        1 + abs(wx) + abs(wy) + abs(wz)
    )


@settings(deadline=None)
@given(quat, quat)
def test_composition_preserves_norm_and_inverse_rotates_back(q1, q2):
    p, q = unit(q1), unit(q2)
    assert abs(ep.norm(np.array(ep.multiply(p, q))) - 1.0) < 1e-15 * 4
    x = np.array([0.7, -0.3, 1.1])
    # rotate then rotate back: identity up to rounding
    np.testing.assert_allclose(ep.rotate_inverse(p, *ep.rotate(p, *x)), x, atol=1e-14)


@settings(max_examples=25, deadline=None)
@given(quat, rate, rate, rate, st.sampled_from([0.01, 0.05, 0.1]))
def test_kinematic_update_preserves_norm(q, wx, wy, wz, h):
    """Spherical body (omega' constant): p' = Omega p with Omega skew, and the converged
    trapezoidal (Heun) corrector is the Cayley map, which preserves |p| exactly. So the drift
    before renormalization is set by the corrector tolerance alone, whatever p, omega and h."""
    body = RigidBodyProperties(mass=1.0, inertia=[1.0, 1.0, 1.0])
    y0 = initial_state(quaternion=unit(q), omega_body=[wx, wy, wz])
    run = simulate_buoy(body, dt=h, duration=20 * h, scheme="heun", tol=1e-14,
                        max_corrector=60, initial_state=y0)
    assert run.success and run.n_unconverged == 0
    # drift: tol 1e-14 relative on each component, plus rounding
    assert np.max(np.abs(run.norm_drift)) < 1e-13
    # and the orientation is the exact rotation exp(omega' t) with the Cayley phase error:
    # p' = Omega p has eigenvalues +-i|w|/2; the Cayley factor (1 + h lam/2)/(1 - h lam/2) turns
    # the quaternion phase by 2 atan(|w| h/4), i.e. the body by 4 atan(|w| h/4) instead of |w| h
    wn = math.sqrt(wx * wx + wy * wy + wz * wz)
    if wn > 1e-6:
        ang = 20 * 4 * math.atan(0.25 * wn * h)
        ax = np.array([wx, wy, wz]) / wn
        dq = np.r_[math.cos(ang / 2), math.sin(ang / 2) * ax]
        expected = np.array(ep.multiply(unit(q), dq))
        # corrector tolerance 1e-14 over 20 steps
        np.testing.assert_allclose(run.quaternion[-1] * np.sign(run.quaternion[-1] @ expected),
                                   expected, atol=1e-11)
