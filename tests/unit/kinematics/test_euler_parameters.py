"""Euler-parameter kernels against scipy.spatial.transform.Rotation and validation-refs 6.3."""

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tetherdyn.kinematics import euler_parameters as ep
from tetherdyn.kinematics import orientation as ori

RNG = np.random.default_rng(20240601)
QUATS = RNG.normal(size=(25, 4))
QUATS /= np.linalg.norm(QUATS, axis=1)[:, None]


def to_scipy(p):
    """scipy stores the scalar last."""
    return Rotation.from_quat([p[1], p[2], p[3], p[0]])


@pytest.mark.parametrize("p", QUATS)
def test_rotation_matrix_matches_scipy(p):
    # 1e-14: both are exact closed forms of a unit quaternion, only rounding differs
    np.testing.assert_allclose(ep.rotation_matrix(p), to_scipy(p).as_matrix(), atol=1e-14)
    x = np.array([0.3, -1.2, 2.5])
    np.testing.assert_allclose(ep.rotate(p, *x), to_scipy(p).apply(x), atol=1e-14)
    np.testing.assert_allclose(ep.rotate_inverse(p, *x), to_scipy(p).inv().apply(x), atol=1e-14)


@pytest.mark.parametrize("p", QUATS[:10])
def test_a_equals_g_lt(p):
    # validation-refs 6.3: A = G L^T (the swapped-sign pair fails by 0.86); 1e-14 is rounding
    np.testing.assert_allclose(ep.g_matrix(p) @ ep.l_matrix(p).T, to_scipy(p).as_matrix(),
                               atol=1e-14)


@pytest.mark.parametrize("i", range(10))
def test_composition_matches_scipy(i):
    p, q = QUATS[i], QUATS[i + 10]
    pq = np.array(ep.multiply(p, q))
    # 1e-14: rounding of a bilinear product
    np.testing.assert_allclose(ep.rotation_matrix(pq), (to_scipy(p) * to_scipy(q)).as_matrix(),
                               atol=1e-14)


def test_quarter_turn_about_z():
    # validation-refs 6.3 worked check: exact matrix, rounding only
    p = np.array([math.cos(math.pi / 4), 0.0, 0.0, math.sin(math.pi / 4)])
    np.testing.assert_allclose(ep.rotation_matrix(p), [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
                               atol=1e-15)


def test_rates_worked_example():
    """validation-refs 6.3: 0.7 rad about (1,2,2)/3 with body rate (0.3, -0.2, 0.5)."""
    p = np.array([0.939372713, 0.114299269, 0.228598538, 0.228598538])
    # the printed quaternion has 9 decimals: this is the exact one it rounds
    p_exact = np.r_[math.cos(0.35), math.sin(0.35) * np.array([1, 2, 2]) / 3]
    np.testing.assert_allclose(p, p_exact, atol=1e-9)
    w_body = np.array([0.3, -0.2, 0.5])
    pdot = np.array(ep.rate_from_body_omega(p_exact, *w_body))
    # 1e-12 is the tolerance the reference states for these identities
    assert abs(p_exact @ pdot) < 1e-12  # constraint derivative p.p' = 0
    np.testing.assert_allclose(ep.body_omega_from_rate(p_exact, pdot), w_body, atol=1e-12)
    w_glob = np.array(ep.global_omega_from_rate(p_exact, pdot))
    # the reference prints 9 decimals
    np.testing.assert_allclose(w_glob, [0.553603358, -0.084462952, 0.257661273], atol=1e-9)
    np.testing.assert_allclose(ep.rate_from_global_omega(p_exact, *w_glob), pdot, atol=1e-12)
    # A is quadratic in p, so the central difference of A(p + pdot t) is exact up to rounding:
    # an independent A' against which omega~ = A' A^T and omega'~ = A^T A' are checked
    d = 1e-4
    adot = (ep.rotation_matrix(p_exact + d * pdot) - ep.rotation_matrix(p_exact - d * pdot)) / (
        2 * d
    )
    a = ep.rotation_matrix(p_exact)
    wt = adot @ a.T
    wbt = a.T @ adot
    # 1e-10: rounding of the difference quotient (1e-16 / 1e-4 times the matrix size)
    np.testing.assert_allclose([wt[2, 1], wt[0, 2], wt[1, 0]], w_glob, atol=1e-10)
    np.testing.assert_allclose([wbt[2, 1], wbt[0, 2], wbt[1, 0]], w_body, atol=1e-10)


@pytest.mark.parametrize("p", QUATS)
def test_rotation_vector_matches_scipy(p):
    rv = np.array(ori.to_rotation_vector(p))
    # 1e-13: atan2 formula vs scipy's, rounding only (angles up to pi)
    np.testing.assert_allclose(rv, to_scipy(p).as_rotvec(), atol=1e-13)
    q = np.array(ori.from_rotation_vector(*rv))
    np.testing.assert_allclose(ep.rotation_matrix(q), to_scipy(p).as_matrix(), atol=1e-13)


def test_rotation_vector_matches_thesis_trace_formula():
    """Thesis 3.9-3.10: phi = acos((tr A - 1)/2), n from the antisymmetric part of A."""
    for p in QUATS:
        a = to_scipy(p).as_matrix()
        phi = math.acos((np.trace(a) - 1) / 2)
        if not 0.1 < phi < math.pi - 0.1:
            continue  # the trace formula is ill-conditioned near 0 and pi
        n = np.array([a[2, 1] - a[1, 2], a[0, 2] - a[2, 0], a[1, 0] - a[0, 1]])
        n /= 2 * math.sin(phi)
        # 1e-12: acos conditioning away from 0 and pi
        np.testing.assert_allclose(ori.to_rotation_vector(p), n * phi, atol=1e-12)


@pytest.mark.parametrize("p", QUATS)
def test_tait_bryan_matches_scipy(p):
    yaw, pitch, roll = to_scipy(p).as_euler("ZYX")
    # 1e-12: asin near +-pi/2 loses digits; random samples stay away from gimbal lock
    np.testing.assert_allclose(ori.to_tait_bryan(p), [roll, pitch, yaw], atol=1e-12)
    q = ori.quaternion_from_tait_bryan(roll, pitch, yaw)
    np.testing.assert_allclose(ep.rotation_matrix(q), to_scipy(p).as_matrix(), atol=1e-13)


@pytest.mark.parametrize("p", QUATS)
def test_from_matrix_matches_scipy(p):
    q = np.array(ori.from_rotation_matrix(to_scipy(p).as_matrix()))
    ref = to_scipy(p).as_quat(canonical=True)  # scalar last, w >= 0
    # 1e-13: Shepperd's method is stable; rounding only
    np.testing.assert_allclose(q, [ref[3], ref[0], ref[1], ref[2]], atol=1e-13)


def test_normalize_reports_drift():
    p = np.array([1.0, 1.0, 1.0, 1.0])
    drift = ep.normalize_inplace(p)
    assert drift == pytest.approx(1.0, abs=1e-15)  # |p| was exactly 2
    assert ep.norm(p) == pytest.approx(1.0, abs=1e-15)
