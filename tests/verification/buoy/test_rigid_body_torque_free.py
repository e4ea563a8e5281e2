"""Torque-free asymmetric rigid body: Jacobi-elliptic closed form and invariants.

Reference: Landau & Lifshitz, *Mechanics*, sec. 37, as worked in validation-refs 6.4:
I = diag(1, 2, 3) kg m^2, omega'(0) = (1, 0, 1) rad/s, e(0) = (1, 0, 0, 0); E = 2 J, |H|^2 = 10,
k^2 = 1/3, period of omega(t) 6.935 667 541 s, inertial angular momentum (1, 0, 3).
"""

import math

import numpy as np
import pytest
from scipy.special import ellipj, ellipk

from tetherdyn.buoy.rigid_body import initial_state
from tetherdyn.buoy.simulate import RigidBodyProperties, simulate_buoy

I1, I2, I3 = 1.0, 2.0, 3.0
BODY = RigidBodyProperties(mass=1.0, inertia=[I1, I2, I3])
Y0 = initial_state(omega_body=[1.0, 0.0, 1.0])
E = 0.5 * (I1 * 1.0 + I3 * 1.0)
M2 = (I1 * 1.0) ** 2 + (I3 * 1.0) ** 2


def closed_form(t):
    """Landau-Lifshitz sec. 37 (M^2 > 2 E I2 branch), evaluated with scipy.special.ellipj."""
    tau = t * math.sqrt((I3 - I2) * (M2 - 2 * E * I1) / (I1 * I2 * I3))
    k2 = (I2 - I1) * (2 * E * I3 - M2) / ((I3 - I2) * (M2 - 2 * E * I1))
    sn, cn, dn, _ = ellipj(tau, k2)
    return np.array([
        math.sqrt((2 * E * I3 - M2) / (I1 * (I3 - I1))) * cn,
        math.sqrt((2 * E * I3 - M2) / (I2 * (I3 - I2))) * sn,
        math.sqrt((M2 - 2 * E * I1) / (I3 * (I3 - I1))) * dn,
    ])


def test_closed_form_reproduces_reference_table():
    # guards the test's own reference against the printed values (9 decimals)
    table = {1: (0.577802472, 0.816176638, 0.882015816), 5: (-0.164350430, -0.986402016,
             0.821991700), 10: (-0.921069998, 0.389397044, 0.974400661)}
    for t, w in table.items():
        np.testing.assert_allclose(closed_form(t), w, atol=1e-9)
    k2 = 1.0 / 3.0
    period = 4 * ellipk(k2) / math.sqrt((I3 - I2) * (M2 - 2 * E * I1) / (I1 * I2 * I3))
    assert period == pytest.approx(6.935667541, abs=1e-9)


@pytest.mark.parametrize("scheme", ["abm4", "rk4"])
def test_body_rates_follow_closed_form(scheme):
    run = simulate_buoy(BODY, initial_state=Y0, dt=0.01, duration=20.0, scheme=scheme, tol=1e-12,
                        max_corrector=20, starter="rk4")
    assert run.success and run.n_unconverged == 0
    for t in (1.0, 5.0, 10.0, 20.0):
        i = round(t / 0.01)
        # validation-refs 6.4: 1e-6 for a production integrator at dt = 0.01
        np.testing.assert_allclose(run.omega_body[i], closed_form(t), atol=1e-6)
    # e(10) (validation-refs 6.4, own numeric DOP853 at rtol 1e-12, 9 decimals);
    # orientation error of a 4th-order scheme at dt = 0.01 over 10 s is below 1e-7
    np.testing.assert_allclose(run.quaternion[1000],
                               [0.861441174, 0.107340758, 0.220947322, -0.444498984], atol=1e-7)


def test_heun_rates_second_order_accuracy():
    run = simulate_buoy(BODY, initial_state=Y0, dt=0.001, duration=10.0, scheme="heun", tol=1e-12,
                        max_corrector=30)
    # trapezoidal rule: error ~ h^2/12 |omega'''| t ~ 1e-6/12 x O(1) x 10 -> below 2e-6
    np.testing.assert_allclose(run.omega_body[-1], closed_form(10.0), atol=2e-6)


@pytest.mark.parametrize("scheme", ["abm4", "rk4", "heun"])
def test_invariants_over_long_run(scheme):
    """Energy, |H| and the inertial H = A I omega' over 500 s (72 periods of omega)."""
    dt = 0.01
    run = simulate_buoy(BODY, initial_state=Y0, dt=dt, duration=500.0, scheme=scheme, tol=1e-12,
                        max_corrector=30, starter="rk4")
    assert run.success
    w = run.omega_body
    energy = 0.5 * (I1 * w[:, 0] ** 2 + I2 * w[:, 1] ** 2 + I3 * w[:, 2] ** 2)
    h_body = w * np.array([I1, I2, I3])
    # global angular momentum from the quaternion (A I omega'), rotation by scipy's convention
    from scipy.spatial.transform import Rotation

    q = run.quaternion
    rot = Rotation.from_quat(np.c_[q[:, 1:], q[:, 0]])
    h_glob = rot.apply(h_body)
    if scheme == "heun":
        # trapezoidal rule: bounded O(h^2) oscillation of the invariants, ~1e-5 at dt = 0.01;
        # the inertial H also accumulates the O(h^2) phase error of the precession
        e_tol, h_tol = 1e-4, 2e-4
    else:
        # validation-refs 6.4: H drift 1e-8 per 100 s for ABM4 at dt <= 0.01 -> 5e-8 in 500 s
        e_tol, h_tol = 5e-8, 5e-8
    assert np.max(np.abs(energy - E)) < e_tol
    assert np.max(np.abs(np.sum(h_body**2, axis=1) - M2)) < 10 * e_tol
    assert np.max(np.abs(h_glob - [1.0, 0.0, 3.0])) < h_tol
    # quaternion drift per step before renormalization: local truncation error of |p|,
    # validation-refs 6.4 asks that a renormalised |e| stays within 1e-10
    assert np.max(np.abs(run.norm_drift)) < 1e-8
    assert np.max(np.abs(np.linalg.norm(q, axis=1) - 1.0)) < 1e-14  # after renormalization
