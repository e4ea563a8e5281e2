"""The buoy's compiled time loop: right-hand side, one step of each scheme, the whole run.

The loop calls the buoy's right-hand side directly (no function arguments), so it is cached by
Numba; the scheme arithmetic comes from :mod:`tetherdyn.integrate.steps`.

Load models (``mode``):

* ``FREE`` (0): no external load except the tether-force table (a body in vacuum, no gravity);
  the added mass is the constant matrix of ``body``. Used for the torque-free rigid body.
* ``LINEAR`` (1): a linear spring-damper about a reference pose,
  ``[F, N] = -K (x - x_0) - C x'`` with ``x = (r, rotation vector)`` and ``x' = (v, omega)``
  (global), plus the tether table; constant added mass. An idealization for verification.
* ``HYDRO`` (2): all loads of :mod:`tetherdyn.buoy.loads` (weight, buoyancy, Froude-Krylov,
  drag, concentrated loads, tether forces) and the immersion-dependent added mass; ``bp`` is
  the packed buoy of :mod:`tetherdyn.buoy.params` (``body`` then only carries M and I_G).

``body`` float64[N_BODY]: ``[mass, I_G (9, row-major, body axes), added (36), K (36), C (36),
x_0 (6)]``.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np

from tetherdyn._jit import njit
from tetherdyn.buoy.added_mass import added_mass_body
from tetherdyn.buoy.loads import total_loads_into
from tetherdyn.buoy.params import R_IXX, R_IXY, R_IXZ, R_IYY, R_IYZ, R_IZZ, R_MASS
from tetherdyn.buoy.rigid_body import (
    I_P,
    I_R,
    I_V,
    I_W,
    N_STATE,
    accelerations_into,
    state_derivative_into,
)
from tetherdyn.enums import IntegrationScheme, StepStatus
from tetherdyn.integrate.schemes import RK4_C
from tetherdyn.integrate.steps import (
    ab4_predict,
    am4_correct,
    euler_predict,
    heun_correct,
    push_history,
    relative_change,
    rk4_combine,
    rk4_stage_state,
)
from tetherdyn.kinematics.euler_parameters import norm, rotate, rotation_matrix_into
from tetherdyn.kinematics.orientation import to_rotation_vector
from tetherdyn.kinematics.points import point_position
from tetherdyn.waves.field import RHO

FREE, LINEAR, HYDRO = 0, 1, 2
HEUN, ABM4, RK4 = (int(k) for k in IntegrationScheme)

B_MASS, B_INERTIA, B_ADDED, B_K, B_C, B_X0, N_BODY = 0, 1, 10, 46, 82, 118, 124


def body_array(bp):
    """The body array (N_BODY,) of a packed buoy: mass [kg] at ``B_MASS`` and the inertia
    tensor about G in body axes [kg m^2], row-major, at ``B_INERTIA``; the rest zero. Its first
    ``B_ADDED`` entries are the ``[M, I_G]`` the small-angle kernels read."""
    arr = np.zeros(N_BODY)
    r = bp.rpar
    ixx, iyy, izz = r[R_IXX], r[R_IYY], r[R_IZZ]
    ixy, ixz, iyz = r[R_IXY], r[R_IXZ], r[R_IYZ]
    arr[B_MASS] = r[R_MASS]
    arr[B_INERTIA:B_INERTIA + 9] = [ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz]
    return arr

#: Run status codes (:class:`tetherdyn.enums.StepStatus`).
OK, NONFINITE, SINGULAR = int(StepStatus.OK), int(StepStatus.NON_FINITE), int(StepStatus.SINGULAR)


@njit
def interpolate_forces(tt, tf, t, out):
    """Tether forces at time t by linear interpolation in the table (held outside it) [N].

    ``tt`` float64[n_t] increasing times [s]; ``tf`` float64[n_t, n_points, 3] forces [N];
    ``out`` float64[n_points, 3].
    """
    n = tt.shape[0]
    if n == 0:
        out[:, :] = 0.0
        return
    if t <= tt[0] or n == 1:
        out[:, :] = tf[0]
        return
    if t >= tt[n - 1]:
        out[:, :] = tf[n - 1]
        return
    lo, hi = 0, n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if tt[mid] <= t:
            lo = mid
        else:
            hi = mid
    w = (t - tt[lo]) / (tt[hi] - tt[lo])
    for j in range(out.shape[0]):
        for k in range(3):
            out[j, k] = (1.0 - w) * tf[lo, j, k] + w * tf[hi, j, k]


@njit
def _hydro_loads_into(bp, env, y, t, forces, ws):
    """All loads of :mod:`tetherdyn.buoy.loads` and the added mass at this immersion, into ``ws``.

    Loads (global, about G) go to ``ws.loads``; the 6x6 added mass about G in body axes
    (:func:`tetherdyn.buoy.added_mass.added_mass_body`, scaled by the wetted volume if the buoy
    says so) to ``ws.added_mass``.
    """
    added, loads, rot, kin, out8 = ws.added_mass, ws.loads, ws.rot, ws.kin, ws.load_out
    p = y[I_P : I_P + 4]
    rotation_matrix_into(p, rot)
    wx, wy, wz = rotate(p, y[I_W], y[I_W + 1], y[I_W + 2])
    for i in range(3):
        kin[i] = y[I_R + i]
        kin[3 + i] = y[I_V + i]
    kin[6], kin[7], kin[8] = wx, wy, wz
    total_loads_into(bp, env, kin[0:3], rot, kin[3:6], kin[6:9], t, forces, out8)
    for i in range(6):
        loads[i] = out8[i]
    added_mass_body(bp, env.rpar[RHO], out8[6], added)


@njit
def buoy_rhs(t, y, mode, body, bp, env, attach, tt, tf, ws, out):
    """Right-hand side y' = f(t, y) of the buoy (see :mod:`tetherdyn.buoy.rigid_body`).

    ``ws`` is the workspace tuple of :func:`make_workspace`. The accelerations are left in
    ``ws.acc`` (``r''`` global, ``omega''`` body). Returns False if the mass matrix is singular.
    """
    fbuf, added, work, loads, acc = ws.tether_force, ws.added_mass, ws.mat6, ws.loads, ws.acc
    interpolate_forces(tt, tf, t, fbuf)
    stiffness_correction(t, y, attach, ws, fbuf)
    p = y[I_P : I_P + 4]
    if mode == HYDRO:
        _hydro_loads_into(bp, env, y, t, fbuf, ws)
    else:
        for i in range(6):
            loads[i] = 0.0
            for j in range(6):
                added[i, j] = body[B_ADDED + 6 * i + j]
        for j in range(attach.shape[0]):
            dx, dy, dz = rotate(p, attach[j, 0], attach[j, 1], attach[j, 2])
            fx, fy, fz = fbuf[j, 0], fbuf[j, 1], fbuf[j, 2]
            loads[0] += fx
            loads[1] += fy
            loads[2] += fz
            loads[3] += dy * fz - dz * fy
            loads[4] += dz * fx - dx * fz
            loads[5] += dx * fy - dy * fx
        if mode == LINEAR:
            rx, ry, rz = to_rotation_vector(p)
            wx, wy, wz = rotate(p, y[I_W], y[I_W + 1], y[I_W + 2])
            x0 = y[I_R] - body[B_X0]
            x1 = y[I_R + 1] - body[B_X0 + 1]
            x2 = y[I_R + 2] - body[B_X0 + 2]
            x3, x4, x5 = rx - body[B_X0 + 3], ry - body[B_X0 + 4], rz - body[B_X0 + 5]
            v0, v1, v2 = y[I_V], y[I_V + 1], y[I_V + 2]
            for i in range(6):
                k = body[B_K + 6 * i : B_K + 6 * i + 6]
                c = body[B_C + 6 * i : B_C + 6 * i + 6]
                loads[i] -= k[0] * x0 + k[1] * x1 + k[2] * x2 + k[3] * x3 + k[4] * x4 + k[5] * x5
                loads[i] -= c[0] * v0 + c[1] * v1 + c[2] * v2 + c[3] * wx + c[4] * wy + c[5] * wz
    inertia = body[B_INERTIA : B_INERTIA + 9].reshape((3, 3))
    ok = accelerations_into(y, body[B_MASS], inertia, added, loads[0:3], loads[3:6], work, acc)
    state_derivative_into(y, acc, out)
    return ok


#: Scratch of :func:`buoy_rhs` for n attachment points: tether forces (n, 3) [N], added mass
#: (6, 6), a 6x6 work matrix, loads (6,) [N, N m], accelerations (6,) (r'' global [m/s^2],
#: omega' body [rad/s^2]), rotation matrix (3, 3), kinematics (9,), load output (8,), then the
#: tether-stiffness correction of :func:`stiffness_correction`: stiffness (n, 3, 3) [N/m],
#: reference path (n, 6) [m], control (3,) = (t_n [s], dt [s], on).
BuoyWork = namedtuple("BuoyWork", "tether_force added_mass mat6 loads acc rot kin load_out "
                      "stiffness path control")


@njit
def make_workspace(n_points):
    """The :data:`BuoyWork` of a buoy with ``n_points`` attachment points."""
    return BuoyWork(np.zeros((n_points, 3)), np.zeros((6, 6)), np.zeros((6, 6)), np.zeros(6),
                    np.zeros(6), np.zeros((3, 3)), np.zeros(9), np.zeros(8),
                    np.zeros((n_points, 3, 3)), np.zeros((n_points, 6)), np.zeros(3))


@njit
def stiffness_correction(t, y, attach, ws, forces):
    """Add the tethers' step stiffness times the attachment points' deviation from their
    reference path to the interpolated tether forces ``forces`` (n, 3) [N], in place.

    .. math:: \\mathbf F_j(t) = \\mathbf F_j^{interp}(t) + \\mathbf K_j\\,
       \\big(\\mathbf x_j(t) - \\bar{\\mathbf x}_j(t)\\big), \\qquad
       \\bar{\\mathbf x}_j = (1-u)\\,\\mathbf x_j^n + u\\,\\mathbf x_j^{*},\\;
       u = (t - t_n)/\\Delta t,

    with :math:`\\mathbf x_j(t)` the attachment point of the buoy state y, :math:`\\mathbf
    x_j^n` its position at t_n and :math:`\\mathbf x_j^*` the position the legs were last
    solved with (whose forces end the interpolant), :math:`\\mathbf K_j` = ``ws.stiffness[j]``
    (:func:`tetherdyn.cable.step.end_stiffness`, summed over the legs at point j), the path in
    ``ws.path``, and ``ws.control = (t_n, dt, on)``; nothing is added unless ``on``. See
    :mod:`tetherdyn.coupling.kernel` and docs/theory/coupling.md.
    """
    ctl = ws.control
    if ctl[2] == 0.0:
        return
    kk, path = ws.stiffness, ws.path
    u = min(max((t - ctl[0]) / ctl[1], 0.0), 1.0)
    r, p = y[I_R : I_R + 3], y[I_P : I_P + 4]
    for j in range(attach.shape[0]):
        xj, yj, zj = point_position(r, p, attach[j])
        ex = xj - ((1.0 - u) * path[j, 0] + u * path[j, 3])
        ey = yj - ((1.0 - u) * path[j, 1] + u * path[j, 4])
        ez = zj - ((1.0 - u) * path[j, 2] + u * path[j, 5])
        for c in range(3):
            forces[j, c] += kk[j, c, 0] * ex + kk[j, c, 1] * ey + kk[j, c, 2] * ez


# lint budget: compiled kernel: arrays and scalars passed flat as the inner loop uses them
@njit
def buoy_step(t, y, h, scheme, n_taken, rk4_start, tol, max_iter, floor, mode, body, bp, env,  # noqa: PLR0913
              attach, tt, tf, ws, f0, fhist, tmp, f1, stages, out):
    """Advance the buoy one step h [s] from (t, y) with the given scheme, into ``out``.

    ``f0`` must hold f(t, y). ``fhist`` (ABM4, rows f_n, f_{n-1}, ...) is read but not updated;
    ``n_taken`` is the number of steps taken before (ABM4 uses its starter for the first three).
    The quaternion of ``out`` is **not** renormalized here.

    Returns
    -------
    tuple
        ``(corrector passes, converged, mass matrix regular)``.
    """
    ok = True
    if scheme == RK4 or (scheme == ABM4 and n_taken < 3 and rk4_start):
        stages[0, :] = f0
        for j in range(1, 4):
            rk4_stage_state(y, stages, j, h, tmp)
            ok &= buoy_rhs(t + RK4_C[j] * h, tmp, mode, body, bp, env, attach, tt, tf, ws,
                           stages[j])
        rk4_combine(y, stages, h, out)
        return 0, True, ok
    if scheme == HEUN or n_taken < 3:
        euler_predict(y, f0, h, tmp)
    else:
        ab4_predict(y, fhist, h, tmp)
    for k in range(max_iter):
        ok &= buoy_rhs(t + h, tmp, mode, body, bp, env, attach, tt, tf, ws, f1)
        if scheme == HEUN or n_taken < 3:
            heun_correct(y, f0, f1, h, out)
        else:
            am4_correct(y, f1, fhist, h, out)
        err = relative_change(out, tmp, floor)
        tmp[:] = out
        if err < tol:
            return k + 1, True, ok
    return max_iter, False, ok


@njit
def _all_finite(y):
    for i in range(y.shape[0]):
        if not math.isfinite(y[i]):
            return False
    return True


# lint budget: compiled kernel: arrays and scalars passed flat as the inner loop uses them
@njit
def run_buoy(y0, t0, dt, n_out, substeps, scheme, rk4_start, tol, max_iter, floor, mode, body,  # noqa: PLR0913
             bp, env, attach, tt, tf):
    """Integrate the buoy over ``n_out`` output steps of ``dt`` [s], each of ``substeps`` steps.

    Returns
    -------
    tuple
        ``(ys (n_out+1, 13), acc (n_out+1, 6), iterations (n_out,), drift (n_out,),
        n_unconverged, first_unconverged_time, status, n_done)``; ``drift`` is the largest
        |p| - 1 (before renormalization) over the sub-steps of each output step; ``status``
        is OK, NONFINITE or SINGULAR, and ``n_done`` the number of output steps completed.
    """
    n = N_STATE
    ys = np.full((n_out + 1, n), np.nan)
    accs = np.full((n_out + 1, 6), np.nan)
    iters = np.zeros(n_out, dtype=np.int64)
    drift = np.zeros(n_out)
    ws = make_workspace(tf.shape[1])
    y = y0.copy()
    nq = norm(y[I_P : I_P + 4])
    for i in range(4):
        y[I_P + i] /= nq
    f0 = np.empty(n)
    f1 = np.empty(n)
    tmp = np.empty(n)
    out = np.empty(n)
    stages = np.empty((4, n))
    fhist = np.zeros((4, n))
    h = dt / substeps
    ok = buoy_rhs(t0, y, mode, body, bp, env, attach, tt, tf, ws, f0)
    push_history(fhist, f0)
    ys[0] = y
    accs[0] = ws.acc
    if not ok:
        return ys, accs, iters, drift, 0, np.nan, SINGULAR, 0
    bad = 0
    t_bad = np.nan
    taken = 0
    for k in range(n_out):
        dmax = 0.0
        for s in range(substeps):
            t = t0 + k * dt + s * h
            it, conv, ok = buoy_step(t, y, h, scheme, taken, rk4_start, tol, max_iter, floor, mode,
                                     body, bp, env, attach, tt, tf, ws, f0, fhist, tmp, f1,
                                     stages, out)
            iters[k] += it
            if not conv:
                bad += 1
                if bad == 1:
                    t_bad = t + h
            d = norm(out[I_P : I_P + 4])
            for i in range(4):
                out[I_P + i] /= d
            if abs(d - 1.0) > abs(dmax):
                dmax = d - 1.0
            y[:] = out
            taken += 1
            ok2 = buoy_rhs(t + h, y, mode, body, bp, env, attach, tt, tf, ws, f0)
            push_history(fhist, f0)
            if not (ok and ok2):
                return ys, accs, iters, drift, bad, t_bad, SINGULAR, k
            if not (_all_finite(y) and _all_finite(f0)):
                return ys, accs, iters, drift, bad, t_bad, NONFINITE, k
        drift[k] = dmax
        ys[k + 1] = y
        accs[k + 1] = ws.acc
    return ys, accs, iters, drift, bad, t_bad, OK, n_out
