"""Observed order of the buoy time loop (Heun 2, ABM4 4, RK4 4) from refinement studies.

Problems with closed forms: (a) a linear spring in heave with constant added mass,
x(t) = x0 cos(w t), w^2 = k / (M + A33); (b) the torque-free asymmetric body of
validation-refs 6.4 (omega'(t) by Jacobi elliptic functions, scipy.special.ellipj).
"""

import math

import numpy as np
import pytest
import scipy.linalg
from scipy.special import ellipj

from tetherdyn.buoy.rigid_body import initial_state
from tetherdyn.buoy.simulate import RigidBodyProperties, simulate_buoy

M, A33, K = 2.0, 0.5, 10.0
W = math.sqrt(K / (M + A33))


def spring_body():
    added = np.zeros((6, 6))
    added[2, 2] = A33
    k = np.zeros((6, 6))
    k[2, 2] = K
    return RigidBodyProperties(mass=M, inertia=[1.0, 1.0, 1.0], added_mass=added, stiffness=k)


def heave_error(scheme, dt, t_end=5.0):
    run = simulate_buoy(spring_body(), initial_state=initial_state(position=[0, 0, 0.1]), dt=dt,
                        duration=t_end, scheme=scheme, tol=1e-13, max_corrector=50,
                        starter="rk4")
    z, vz = run.position[-1, 2], run.velocity[-1, 2]
    return math.hypot(z - 0.1 * math.cos(W * t_end), (vz + 0.1 * W * math.sin(W * t_end)) / W)


@pytest.mark.parametrize("scheme, order", [("heun", 2), ("abm4", 4), ("rk4", 4)])
def test_order_on_heave_oscillator(scheme, order):
    errs = [heave_error(scheme, 5.0 / n) for n in (100, 200, 400)]
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    # validation-refs 6.2: observed order within +-0.3 of the theory in the asymptotic range
    assert abs(orders[-1] - order) < 0.3, orders


def torque_free_error(scheme, dt, t_end=5.0):
    i1, i2, i3 = 1.0, 2.0, 3.0
    run = simulate_buoy(RigidBodyProperties(mass=1.0, inertia=[i1, i2, i3]),
                        initial_state=initial_state(omega_body=[1.0, 0.0, 1.0]), dt=dt,
                        duration=t_end, scheme=scheme, tol=1e-13, max_corrector=50,
                        starter="rk4")
    e, m2 = 2.0, 10.0
    tau = t_end * math.sqrt((i3 - i2) * (m2 - 2 * e * i1) / (i1 * i2 * i3))
    sn, cn, dn, _ = ellipj(tau, (i2 - i1) * (2 * e * i3 - m2) / ((i3 - i2) * (m2 - 2 * e * i1)))
    ref = [math.sqrt((2 * e * i3 - m2) / (i1 * (i3 - i1))) * cn,
           math.sqrt((2 * e * i3 - m2) / (i2 * (i3 - i2))) * sn,
           math.sqrt((m2 - 2 * e * i1) / (i3 * (i3 - i1))) * dn]
    return float(np.linalg.norm(run.omega_body[-1] - ref))


@pytest.mark.parametrize("scheme, order", [("heun", 2), ("abm4", 4), ("rk4", 4)])
def test_order_on_torque_free_body(scheme, order):
    errs = [torque_free_error(scheme, 5.0 / n) for n in (100, 200, 400)]
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert abs(orders[-1] - order) < 0.3, orders  # as above


def test_surge_pitch_added_mass_coupling_frequencies():
    """Surge and pitch springs coupled only through the added mass A15 (C_A26 in the thesis):
    the two natural frequencies are the generalized eigenvalues of (K, M + A), from scipy."""
    m, iyy = 3.0, 2.0
    added = np.zeros((6, 6))
    added[0, 0], added[4, 4], added[0, 4] = 1.0, 0.8, -0.6
    added[4, 0] = added[0, 4]
    k = np.zeros((6, 6))
    k[0, 0], k[4, 4] = 20.0, 15.0
    body = RigidBodyProperties(mass=m, inertia=[1.0, iyy, 1.0], added_mass=added, stiffness=k)
    mm = np.array([[m + 1.0, -0.6], [-0.6, iyy + 0.8]])
    kk = np.diag([20.0, 15.0])
    lam, modes = scipy.linalg.eigh(kk, mm)
    w_ref = np.sqrt(lam)
    # excite mode 0 only (small amplitude: the rotation vector is linear to 1e-8 at 1e-4 rad)
    amp = 1e-4 * modes[:, 0] / np.max(np.abs(modes[:, 0]))
    y0 = initial_state(position=[amp[0], 0, 0],
                       quaternion=[math.cos(amp[1] / 2), 0, math.sin(amp[1] / 2), 0])
    t_end = 4 * 2 * math.pi / w_ref[0]
    run = simulate_buoy(body, initial_state=y0, dt=t_end / 4000, duration=t_end, scheme="rk4")
    x = run.position[:, 0]
    # a pure mode: x(t) = amp0 cos(w0 t); RK4 at 1000 steps/period is accurate to ~1e-10 relative,
    # the neglected Munk terms are quadratic in 1e-4 velocities: 1e-6 relative is ample
    np.testing.assert_allclose(x, amp[0] * np.cos(w_ref[0] * run.time), atol=1e-6 * abs(amp[0]))
    np.testing.assert_allclose(run.rotation_vector[:, 1], amp[1] * np.cos(w_ref[0] * run.time),
                               atol=1e-6 * abs(amp[1]))
