"""Equations of the small-angle formulation: buoy residual, leg solves and Jacobians (kernels).

The residual R(X) of the buoy equations at t_{n+1} (with the Newmark relations and the legs'
end forces, see :mod:`tetherdyn.coupling.small_angle_kernel`) and its Jacobian dR/dX.

**Load evaluation.** The tether kinematics are the formulation's linearized ones (2.19,
A.9: point and moment arm :math:`s' + \\theta\\times s'`), but the buoy's own loads are evaluated
with an orthonormal attitude: the hydrostatic and wetted-volume kernels need a unit body axis
(with :math:`I + \\tilde\\theta` the axis is not a unit vector and the immersion would be wrong
to second order, a spurious heave force). That attitude is
:func:`tetherdyn.kinematics.orientation.from_small_angle`, a spin :math:`\\theta_z` about the
body axis followed by the tilt :math:`(\\theta_x, \\theta_y, 0)`: :math:`I + \\tilde\\theta` to
first order, with the body axis independent of :math:`\\theta_z` as in the linearized
kinematics. (The exact rotation of :math:`\\theta` tilts the axis sideways by
:math:`\\tfrac12\\theta_y\\theta_z`; in a head sea that gave the yaw of the sphere a negative
mean stiffness and the run diverged, ``docs/theory/small-angle.md``.)

**Rates of that attitude.** The dynamics use the same attitude's angular velocity
:math:`\\omega = B(\\theta)\\dot\\theta` (:func:`attitude_rate`: the spin rate turns the
body about its own axis) and acceleration :math:`\\dot\\omega` in :math:`\\mathcal M
[\\ddot x_G; \\dot\\omega]`, the drag and the rigid body's gyroscopic moment
:math:`\\omega\\times I_g\\omega`; the moment rows are the generalized forces
:math:`B^T(\\ldots)` of theta (:func:`project_moments`), so the equation of
:math:`\\theta_z` is the moment about the body axis. B = I + O(theta): the same equations to
first order (2.21-2.22, where omega = theta'). Taking omega = theta' instead made the yaw rate
a turn about the global z axis, which for a pitched, elongated hull carries a transverse
rotation of inertia :math:`(I_t - I_a)\\sin\\theta_y\\cos\\theta_y`: the spar's yaw and roll
then grew from round-off in a head sea (``docs/theory/small-angle.md``, "The yaw of the spar").

**Newton (2.37-2.45).** Eliminating the three recombination coefficients of the thesis's 6x6
system (2.39) leaves the same Newton step on X with the Jacobian
:math:`J = \\partial R/\\partial X`; the thesis's homogeneous solutions give the line's end
stiffness :math:`K_j = \\partial F_j/\\partial r_L` that enters J. ``jac_mode``:

* ``JAC_ANALYTIC`` (0, appendix B): :math:`\\mathcal M/(\\alpha\\Delta t)^2`, the hydrostatic
  stiffness (:math:`\\rho g A_{wp}` in heave, :math:`\\rho g (I_{wp} + V z_{GB})` in roll and
  pitch, A.8), the drag damping at the centre of buoyancy divided by :math:`\\alpha\\Delta t`
  (linearized A.6), and the tether blocks
  :math:`-[K_j, -K_j\\tilde s_j;\\ \\tilde a_j K_j,
  -\\tilde a_j K_j \\tilde s_j + \\tilde F_j\\tilde s_j]`
  (:math:`a_j = s'_j + \\theta\\times s'_j`), with :math:`K_j` from three re-solves of the leg
  with its end moved by :math:`\\pm\\delta` along x, y, z from the same snapshot (the numerical
  counterpart of the three homogeneous solutions: only the public line step is used), and the
  turning of the global mass matrix with theta, :math:`\\partial (M_g X'')/\\partial\\theta_k
  = E_k M_g X'' - M_g E_k X''` (E_k = diag(n_k~, n_k~) with n_k = e_x, e_y for the tilt, first
  order in theta, and the body axis for the spin theta_z).
  Neglected: the gradients of the wave kinematics and of the added mass with immersion.
* ``JAC_FD`` (1): forward differences of R in the six components of X, every evaluation
  re-solving the legs from the same snapshot.

Both re-solve the base point first with the tight tolerance :data:`FD_TOL` (so perturbed and
base solutions carry the same, negligible, solver error).

Scratch: the tuple of :func:`make_workspace`.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np

from tetherdyn._jit import njit
from tetherdyn.buoy.added_mass import added_mass_body, rotate_6x6
from tetherdyn.buoy.geometry import radius_at, wet_properties
from tetherdyn.buoy.hydrostatics import hydrostatic_load
from tetherdyn.buoy.loads import total_loads_into
from tetherdyn.cable.rhs import copy_history
from tetherdyn.cable.step import line_step
from tetherdyn.kinematics.euler_parameters import rotation_matrix_into
from tetherdyn.kinematics.orientation import from_small_angle
from tetherdyn.waves.field import DEPTH, RHO, G, fluid_kinematics

JAC_ANALYTIC, JAC_FD = 0, 1
#: Tolerance and iteration limit of the line re-solves of a Jacobian (scaled residual).
FD_TOL = 1e-9
FD_MAXIT = 8
#: Relative perturbation of the Jacobians (times r_w for positions, rad for rotations).
FD_REL = 1e-6


@njit
def rotation_of(th0, th1, th2, pbuf, rot):
    """Rotation matrix of the attitude of theta [rad] (a spin about the body axis, then a tilt:
    :func:`~tetherdyn.kinematics.orientation.from_small_angle`) into ``rot`` (3, 3)."""
    q0, q1, q2, q3 = from_small_angle(th0, th1, th2)
    pbuf[0], pbuf[1], pbuf[2], pbuf[3] = q0, q1, q2, q3
    rotation_matrix_into(pbuf, rot)


@njit
def newmark(x, xn, vn, an, adt, gam, v, a):
    """Newmark velocity and acceleration at t_{n+1} (2.31-2.34) of the 6 unknowns, into v, a."""
    for i in range(6):
        v[i] = (x[i] - xn[i]) / adt - gam * vn[i]
        a[i] = (v[i] - vn[i]) / adt - gam * an[i]


@njit
def attachment_point(x, attach, j):
    """Small-angle position of attachment point j, x + s' + theta x s' (2.19) [m]."""
    sx, sy, sz = attach[j, 0], attach[j, 1], attach[j, 2]
    tx, ty, tz = x[3], x[4], x[5]
    return (x[0] + sx + ty * sz - tz * sy, x[1] + sy + tz * sx - tx * sz,
            x[2] + sz + tx * sy - ty * sx)


@njit
def _tilt_coefficients(tx, ty):
    """(1 - cos phi) / phi^2, (phi - sin phi) / phi^3 and sin phi / phi of the tilt (tx, ty, 0)."""
    p2 = tx * tx + ty * ty
    if p2 < 1e-8:  # series: the next terms are below 1e-17
        return 0.5 - p2 / 24.0, 1.0 / 6.0 - p2 / 120.0, 1.0 - p2 / 6.0
    phi = math.sqrt(p2)
    return (1.0 - math.cos(phi)) / p2, (phi - math.sin(phi)) / (p2 * phi), math.sin(phi) / phi


@njit
def attitude_rate(th0, th1, dth0, dth1, dth2):
    """Angular velocity (global) [rad/s] of the attitude of theta at the rate theta' (tuple).

    For the attitude :func:`rotation_of`, a spin :math:`\\theta_z` about the body axis, then
    the tilt :math:`\\tau = (\\theta_x, \\theta_y, 0)`,

    .. math:: \\omega = J(\\tau)\\,\\dot\\tau + \\dot\\theta_z\\, n(\\tau),\\qquad
              J = I + \\frac{1 - \\cos\\phi}{\\phi^2}\\tilde\\tau
              + \\frac{\\phi - \\sin\\phi}{\\phi^3}\\tilde\\tau^2,

    :math:`\\phi = |\\tau|`, :math:`n = (\\theta_y, -\\theta_x, \\phi\\cot\\phi)\\,
    \\sin\\phi/\\phi` the body axis (:math:`J` the rotation vector's kinematics, thesis
    3.9-3.10 in differential form). It is :math:`\\dot\\theta` to first order (2.21): the
    spin rate turns the body about its own axis, not about the global z.
    """
    c1, c2, sp = _tilt_coefficients(th0, th1)
    # tau x u and tau x (tau x u), tau = (th0, th1, 0), u = (dth0, dth1, 0)
    # tau x u = (0, 0, cz); tau x (tau x u) = (th1 cz, -th0 cz, 0)
    cz = th0 * dth1 - th1 * dth0
    wx = dth0 + c2 * th1 * cz
    wy = dth1 - c2 * th0 * cz
    wz = c1 * cz
    nx, ny = th1 * sp, -th0 * sp
    nz = math.cos(math.sqrt(th0 * th0 + th1 * th1))
    return wx + dth2 * nx, wy + dth2 * ny, wz + dth2 * nz


@njit
def attitude_rates_into(x, v, a, vk, ak):
    """Velocity and acceleration of the buoy with the attitude's angular rates, into vk, ak.

    ``vk = (x_G', omega)``, ``ak = (x_G'', omega')`` [m/s, rad/s, m/s^2, rad/s^2] from the
    Newmark rates ``v = X'``, ``a = X''`` (:func:`attitude_rate`); omega' is
    :math:`B\\ddot\\theta + \\dot B\\dot\\theta` with :math:`B = \\partial\\omega/\\partial
    \\dot\\theta`, its second term by a central difference of :math:`\\omega(\\theta,
    \\dot\\theta)` along :math:`\\pm h\\dot\\theta` (:math:`h |\\dot\\theta| = 10^{-4}` rad,
    relative error 1e-8).
    """
    th0, th1 = x[3], x[4]
    for i in range(3):
        vk[i] = v[i]
        ak[i] = a[i]
    w0, w1, w2 = attitude_rate(th0, th1, v[3], v[4], v[5])
    vk[3], vk[4], vk[5] = w0, w1, w2
    b0, b1, b2 = attitude_rate(th0, th1, a[3], a[4], a[5])
    ak[3], ak[4], ak[5] = b0, b1, b2
    vm = max(abs(v[3]), abs(v[4]))
    if vm > 0.0:
        h = 1e-4 / vm
        p0, p1, p2 = attitude_rate(th0 + h * v[3], th1 + h * v[4], v[3], v[4], v[5])
        m0, m1, m2 = attitude_rate(th0 - h * v[3], th1 - h * v[4], v[3], v[4], v[5])
        ak[3] += (p0 - m0) / (2.0 * h)
        ak[4] += (p1 - m1) / (2.0 * h)
        ak[5] += (p2 - m2) / (2.0 * h)


@njit
def project_moments(x, rvec):
    """Moment rows of R as generalized forces of theta: rows 3-5 <- B^T rows 3-5.

    :math:`B = \\partial\\omega/\\partial\\dot\\theta` (:func:`attitude_rate`): a moment N
    does the work :math:`N\\cdot\\omega = (B^T N)\\cdot\\dot\\theta`, so the equation of
    :math:`\\theta_z` is the moment about the body axis. B = I at theta = 0 and
    :math:`I + O(\\theta)`: first order unchanged.
    """
    th0, th1 = x[3], x[4]
    r3, r4, r5 = rvec[3], rvec[4], rvec[5]
    b0 = attitude_rate(th0, th1, 1.0, 0.0, 0.0)
    b1 = attitude_rate(th0, th1, 0.0, 1.0, 0.0)
    b2 = attitude_rate(th0, th1, 0.0, 0.0, 1.0)
    rvec[3] = b0[0] * r3 + b0[1] * r4 + b0[2] * r5
    rvec[4] = b1[0] * r3 + b1[1] * r4 + b1[2] * r5
    rvec[5] = b2[0] * r3 + b2[1] * r4 + b2[2] * r5


@njit
def solve_leg(leg, env, anchor, px, py, pz, t1, dt, alpha, tol, max_iter, first, keep, val0,
              val1):
    """Solve one leg at t1 with its terminal end at (px, py, pz) from the step's snapshot.

    ``first``: start from the line's own extrapolation (saved state), else from the last kept
    solution; ``keep``: store the solution as the new last kept one. Returns ``(status,
    iterations, residual, Fx, Fy, Fz)`` with F = -T(L) the force on the buoy [N].
    """
    props, state, work, bk = leg.props, leg.state, leg.work, leg.backup
    hist, ynode, yprev = state.hist, state.ynode, state.yprev
    copy_history(hist, bk.hist)
    if first:
        ynode[:, :] = bk.ynode
        yprev[:, :] = bk.yprev
    else:
        ynode[:, :] = bk.y
        yprev[:, :] = bk.y
    for c in range(3):
        val0[c] = anchor[c]
    val1[0], val1[1], val1[2] = px, py, pz
    st, its, res = line_step(props, env, state, work, t1, dt, alpha, 0, val0, 0, val1, tol,
                             max_iter)
    if keep:
        bk.y[:, :] = ynode
    m = ynode.shape[0] - 1
    return st, its, res, -ynode[m, 3], -ynode[m, 4], -ynode[m, 5]


@njit
def buoy_terms(bp, body, env, x, v, t, ws):
    """External loads (ws.loads, 6) and mass + added-mass matrix (ws.mass, 6x6) at (x, v, t).

    ``v = X'``; the loads see the attitude's angular velocity :func:`attitude_rate` (into
    ``ws.omega``).

    The matrix is :math:`T (M_{rb} + A) T^T`, T = diag(R, R) with R the attitude of theta
    (:func:`rotation_of`): rigid-body inertia about G and added mass (A.3-A.5) are given in
    body axes and the equations are written in global axes. (Taking body = global axes, exact
    to first order, leaves a second-order coupling of the tilt with the anisotropic added mass:
    a mean heave set-down and a second harmonic, 1 % of the range on the spar in 1.9 degree
    waves against the large-angle loop, 2.6-12 % of the sphere's pitch range at 3-10
    degrees.)

    ``body``: ``[M, I_G (9, row-major)]``. Returns the wetted volume [m^3].
    """
    loads, mt, rot, pbuf, zf, out8 = ws.loads, ws.mass, ws.rot, ws.quat, ws.no_tether, ws.load_out
    rotation_of(x[3], x[4], x[5], pbuf, rot)
    w = ws.omega
    w[0], w[1], w[2] = attitude_rate(x[3], x[4], v[3], v[4], v[5])
    total_loads_into(bp, env, x[0:3], rot, v[0:3], w, t, zf, out8)
    for i in range(6):
        loads[i] = out8[i]
    mb = ws.mass_body
    added_mass_body(bp, env.rpar[RHO], out8[6], mb)
    for i in range(3):
        mb[i, i] += body[0]
        for j in range(3):
            mb[3 + i, 3 + j] += body[1 + 3 * i + j]
    rotate_6x6(mb, rot, mt)
    return out8[6]


@njit
def _subtract_tether(rvec, x, px, py, pz, fx, fy, fz):
    """Subtract a tether force F on the buoy at (px, py, pz) and its moment about G from R."""
    ax, ay, az = px - x[0], py - x[1], pz - x[2]
    rvec[0] -= fx
    rvec[1] -= fy
    rvec[2] -= fz
    rvec[3] -= ay * fz - az * fy
    rvec[4] -= az * fx - ax * fz
    rvec[5] -= ax * fy - ay * fx


@njit
def _buoy_residual(bp, body, env, x, xn, vn, an, t1, dt, alpha, ws, rvec):
    """The buoy's part of R(X), M X'' - F_ext, into ``rvec`` (Newmark X', X'' into ``ws.vel``,
    ``ws.acc``)."""
    v, a, vk, ak = ws.vel, ws.acc, ws.vel_kin, ws.acc_kin
    newmark(x, xn, vn, an, alpha * dt, (1.0 - alpha) / alpha, v, a)
    buoy_terms(bp, body, env, x, v, t1, ws)
    attitude_rates_into(x, v, a, vk, ak)
    loads, mt = ws.loads, ws.mass
    for i in range(6):
        s = 0.0
        for j in range(6):
            s += mt[i, j] * ak[j]
        rvec[i] = s - loads[i]
    _add_gyroscopic(body, ws.rot, vk, rvec)


@njit
def _add_gyroscopic(body, rot, vk, rvec):
    """Add the rigid body's gyroscopic moment :math:`\\omega\\times I_g\\omega` to rows 3-5.

    .. math:: \\frac{d}{dt}(I_g\\,\\omega) = I_g\\dot\\omega + \\omega\\times I_g\\omega,
              \\qquad I_g = R\\,I_G\\,R^T

    (the term the large-angle loop carries in body axes, :mod:`tetherdyn.buoy.rigid_body`;
    its added mass has none, the Munk terms being neglected there too). Second order in the
    small angles, as the turning of :math:`I_g` with theta it pairs with.
    """
    wx, wy, wz = vk[3], vk[4], vk[5]
    # h = R I_G R^T w: body-axes rate, inertia, back to global
    b0 = rot[0, 0] * wx + rot[1, 0] * wy + rot[2, 0] * wz
    b1 = rot[0, 1] * wx + rot[1, 1] * wy + rot[2, 1] * wz
    b2 = rot[0, 2] * wx + rot[1, 2] * wy + rot[2, 2] * wz
    i0 = body[1] * b0 + body[2] * b1 + body[3] * b2
    i1 = body[4] * b0 + body[5] * b1 + body[6] * b2
    i2 = body[7] * b0 + body[8] * b1 + body[9] * b2
    hx = rot[0, 0] * i0 + rot[0, 1] * i1 + rot[0, 2] * i2
    hy = rot[1, 0] * i0 + rot[1, 1] * i1 + rot[1, 2] * i2
    hz = rot[2, 0] * i0 + rot[2, 1] * i1 + rot[2, 2] * i2
    rvec[3] += wy * hz - wz * hy
    rvec[4] += wz * hx - wx * hz
    rvec[5] += wx * hy - wy * hx


# lint budget: compiled kernel: arrays and scalars passed flat as the inner loop uses them
@njit
def residual(legs, n_legs, leg_att, anchors, bp, body, env, attach, x, xn, vn, an, t1, dt,  # noqa: PLR0913
             alpha, tol, max_iter, first, fref, size, ws, force, lit, lres, lst, rvec):
    """Buoy residual R(X) (module docstring) into ``rvec``; legs solved (and kept) at X.

    Returns the scaled residual max(|R_F| / F_ref, |R_M| / (F_ref r_w)) (inf if not finite).
    """
    _buoy_residual(bp, body, env, x, xn, vn, an, t1, dt, alpha, ws, rvec)
    val0, val1 = ws.val0, ws.val1
    for i in range(n_legs):
        j = leg_att[i]
        px, py, pz = attachment_point(x, attach, j)
        st, its, res, fx, fy, fz = solve_leg(legs[i], env, anchors[i], px, py, pz, t1, dt,
                                             alpha, tol, max_iter, first, True, val0, val1)
        lit[i] += its
        lres[i] = res
        lst[i] = st
        force[i, 0], force[i, 1], force[i, 2] = fx, fy, fz
        _subtract_tether(rvec, x, px, py, pz, fx, fy, fz)
    project_moments(x, rvec)
    m = 0.0
    for i in range(6):
        sc = fref if i < 3 else fref * size
        e = abs(rvec[i]) / sc
        if not math.isfinite(e):
            return math.inf
        m = max(m, e)
    return m


@njit
def _skew_into(sx, sy, sz, out):
    out[0, 0], out[0, 1], out[0, 2] = 0.0, -sz, sy
    out[1, 0], out[1, 1], out[1, 2] = sz, 0.0, -sx
    out[2, 0], out[2, 1], out[2, 2] = -sy, sx, 0.0


@njit
def _buoy_jacobian(bp, env, x, v, t1, adt, mt, jac, rot, bm):
    """Analytic buoy part of dR/dX: inertia, hydrostatic stiffness, drag damping (appendix B).

    ``v`` holds the attitude's angular velocity (:func:`attitude_rates_into`), ``bm`` (3, 3)
    B = d omega / d theta' (:func:`rate_matrix_into`): the rates and accelerations of theta
    enter as B theta', B theta''.
    """
    for i in range(6):
        for j in range(3):
            jac[i, j] = mt[i, j] / (adt * adt)
            s = 0.0
            for k in range(3):
                s += mt[i, 3 + k] * bm[k, j]
            jac[i, 3 + j] = s / (adt * adt)
    ipar, rpar, prof = bp.ipar, bp.rpar, bp.prof
    kind, sr, keel = ipar[0], rpar[8:11], rpar[7]
    rho, g = env.rpar[RHO], env.rpar[G]
    h = hydrostatic_load(bp, env, x[0:3], rot, t1)
    vol, lo, hi = h[6], h[7], h[8]
    if vol <= 0.0 or hi <= lo:
        return
    _, zb, a_perp, a_par = wet_properties(kind, sr, prof, lo, hi)
    arm = keel + zb
    awp = 0.0
    iwp = 0.0
    if lo <= 0.0 and hi < sr[2]:
        rw = radius_at(kind, sr, prof, hi)
        awp = math.pi * rw * rw
        iwp = 0.25 * math.pi * rw ** 4
    jac[2, 2] += rho * g * awp
    jac[3, 3] += rho * g * (iwp + vol * arm)
    jac[4, 4] += rho * g * (iwp + vol * arm)
    # drag at B: F = R diag(k) R^T q |q|, q = u_B - v - theta' x b, b = arm e
    bx, by, bz = arm * rot[0, 2], arm * rot[1, 2], arm * rot[2, 2]
    # query point clamped to the seabed as the line's loads do (cable.rhs)
    u = fluid_kinematics(env, x[0] + bx, x[1] + by, max(x[2] + bz, -env.rpar[DEPTH]), t1)
    wx, wy, wz = v[3], v[4], v[5]
    q0 = u[0] - v[0] - (wy * bz - wz * by)
    q1 = u[1] - v[1] - (wz * bx - wx * bz)
    q2 = u[2] - v[2] - (wx * by - wy * bx)
    qm = math.sqrt(q0 * q0 + q1 * q1 + q2 * q2)
    if qm <= 0.0:
        return
    kt = 0.5 * rho * rpar[13] * a_perp
    ka = 0.5 * rho * rpar[12] * a_par
    kd = np.empty((3, 3))  # R diag(k) R^T
    for i in range(3):
        for j in range(3):
            kd[i, j] = (kt * (rot[i, 0] * rot[j, 0] + rot[i, 1] * rot[j, 1])
                        + ka * rot[i, 2] * rot[j, 2])
    f = np.empty(3)
    for i in range(3):
        f[i] = kd[i, 0] * q0 + kd[i, 1] * q1 + kd[i, 2] * q2
    q = (q0, q1, q2)
    d = np.empty((3, 3))  # dF/dq
    for i in range(3):
        for j in range(3):
            d[i, j] = kd[i, j] * qm + f[i] * q[j] / qm
    bs = np.empty((3, 3))
    _skew_into(bx, by, bz, bs)
    # dq/dv = -I, dq/dtheta' = b~ ; dF/dX' = [-D, D b~]; dM/dX' = b~ dF/dX'
    dfx = np.zeros((3, 6))
    for i in range(3):
        for j in range(3):
            dfx[i, j] = -d[i, j]
            s = 0.0
            for k in range(3):
                for m in range(3):
                    s += d[i, k] * bs[k, m] * bm[m, j]
            dfx[i, 3 + j] = s
    for i in range(3):
        for j in range(6):
            jac[i, j] -= dfx[i, j] / adt
            s = 0.0
            for k in range(3):
                s += bs[i, k] * dfx[k, j]
            jac[3 + i, j] -= s / adt


@njit
def _cross_n(n, v0, v1, v2):
    """n x v for the unit vector ``n`` (3-tuple)."""
    return n[1] * v2 - n[2] * v1, n[2] * v0 - n[0] * v2, n[0] * v1 - n[1] * v0


@njit
def _rotated_mass_jacobian(mt, a, rot, jac):
    """Add d(M_g a)/dtheta to ``jac``: the global mass matrix M_g = T M_b T^T turns with theta.

    A change d of the tilt turns the body as R -> (I + d~) R to first order in theta; a change
    d of the spin theta_z as R -> R (I + d e_z~) = (I + d (R e_z)~) R. So dM_g/dtheta_k =
    E_k M_g - M_g E_k with E_k = diag(n_k~, n_k~), n_k = e_x, e_y and the body axis R e_z:
    column 3 + k gains E_k (M_g a) - M_g (E_k a) (nothing from the spin for an axisymmetric
    M_b).
    """
    f = np.empty(6)
    for i in range(6):
        s = 0.0
        for j in range(6):
            s += mt[i, j] * a[j]
        f[i] = s
    ea = np.empty(6)
    for k in range(3):
        if k == 0:
            n = (1.0, 0.0, 0.0)
        elif k == 1:
            n = (0.0, 1.0, 0.0)
        else:
            n = (rot[0, 2], rot[1, 2], rot[2, 2])
        c0, c1, c2 = _cross_n(n, f[0], f[1], f[2])
        c3, c4, c5 = _cross_n(n, f[3], f[4], f[5])
        ea[0], ea[1], ea[2] = _cross_n(n, a[0], a[1], a[2])
        ea[3], ea[4], ea[5] = _cross_n(n, a[3], a[4], a[5])
        col = (c0, c1, c2, c3, c4, c5)
        for i in range(6):
            s = 0.0
            for j in range(6):
                s += mt[i, j] * ea[j]
            jac[i, 3 + k] += col[i] - s


# lint budget: compiled kernel: arrays and scalars passed flat as the inner loop uses them
@njit
def jacobian(legs, n_legs, leg_att, anchors, bp, body, env, attach, x, xn, vn, an, t1, dt,  # noqa: PLR0913
             alpha, max_iter, fref, size, mode, ws, force, lit, jac):
    """dR/dX at X (module docstring), analytic (``mode`` 0) or by finite differences (1).

    The legs are re-solved at X with :data:`FD_TOL` first (kept as the new base). Returns the
    number of Jacobian line solves that did not converge.
    """
    adt = alpha * dt
    val0, val1, r0, r1, xp = ws.val0, ws.val1, ws.res_base, ws.res_trial, ws.x_trial
    kmat, sk, ak, fk = ws.kmat, ws.sk, ws.ak, ws.fk
    fwork = ws.leg_force
    bad = 0
    tmp_lres = np.zeros(max(n_legs, 1))
    tmp_lst = np.zeros(max(n_legs, 1), dtype=np.int64)
    if mode == JAC_FD:
        m0 = residual(legs, n_legs, leg_att, anchors, bp, body, env, attach, x, xn, vn, an, t1,
                      dt, alpha, FD_TOL, FD_MAXIT, False, fref, size, ws, force, lit, tmp_lres,
                      tmp_lst, r0)
        for i in range(n_legs):
            if tmp_lst[i] != 0:
                bad += 1
        if not math.isfinite(m0):
            return bad + 1
        for k in range(6):
            h = FD_REL * (size if k < 3 else 1.0)
            xp[:] = x
            xp[k] += h
            # perturbed solves start from the base solution and are not kept
            _residual_nokeep(legs, n_legs, leg_att, anchors, bp, body, env, attach, xp, xn,
                             vn, an, t1, dt, alpha, fref, size, ws, fwork, lit, r1)
            for i in range(6):
                jac[i, k] = (r1[i] - r0[i]) / h
        return bad
    # analytic: the unprojected residual (for the turning of B^T), the buoy's own terms (its
    # Newmark rates, loads, mass and attitude rates left in ws) ...
    _buoy_residual(bp, body, env, x, xn, vn, an, t1, dt, alpha, ws, r0)
    bm = np.empty((3, 3))
    rate_matrix_into(x, bm)
    _buoy_jacobian(bp, env, x, ws.vel_kin, t1, adt, ws.mass, jac, ws.rot, bm)
    _rotated_mass_jacobian(ws.mass, ws.acc_kin, ws.rot, jac)
    # ... and the legs' end stiffness K = dF/dr_L, three re-solves each
    for i in range(n_legs):
        j = leg_att[i]
        px, py, pz = attachment_point(x, attach, j)
        st, its, res, fx, fy, fz = solve_leg(legs[i], env, anchors[i], px, py, pz, t1, dt,
                                             alpha, FD_TOL, FD_MAXIT, False, True, val0, val1)
        lit[i] += its
        if st != 0:
            bad += 1
        force[i, 0], force[i, 1], force[i, 2] = fx, fy, fz
        _subtract_tether(r0, x, px, py, pz, fx, fy, fz)
        h = FD_REL * size
        for c in range(3):
            qx, qy, qz = px, py, pz
            if c == 0:
                qx += h
            elif c == 1:
                qy += h
            else:
                qz += h
            st2, its2, _, gx, gy, gz = solve_leg(legs[i], env, anchors[i], qx, qy, qz, t1, dt,
                                                 alpha, FD_TOL, FD_MAXIT, False, False, val0,
                                                 val1)
            lit[i] += its2
            if st2 != 0:
                bad += 1
            kmat[0, c], kmat[1, c], kmat[2, c] = (gx - fx) / h, (gy - fy) / h, (gz - fz) / h
        sx, sy, sz = attach[j, 0], attach[j, 1], attach[j, 2]
        _skew_into(sx, sy, sz, sk)
        _skew_into(px - x[0], py - x[1], pz - x[2], ak)
        _skew_into(fx, fy, fz, fk)
        for r in range(3):
            for c in range(3):
                ks = 0.0  # (K S)[r, c]
                ak_ = 0.0  # (a~ K)[r, c]
                aks = 0.0  # (a~ K S)[r, c]
                fs = 0.0  # (F~ S)[r, c]
                for m in range(3):
                    ks += kmat[r, m] * sk[m, c]
                    ak_ += ak[r, m] * kmat[m, c]
                    fs += fk[r, m] * sk[m, c]
                    for n in range(3):
                        aks += ak[r, m] * kmat[m, n] * sk[n, c]
                jac[r, c] -= kmat[r, c]
                jac[r, 3 + c] += ks
                jac[3 + r, c] -= ak_
                jac[3 + r, 3 + c] -= -aks + fs
    _project_jacobian(x, jac, r0, r1)
    _rate_jacobian(body, x, ws.vel, adt, ws.mass, ws.rot, jac)
    return bad


@njit
def _quadratic_rate_terms(body, x, v, mt, rot, out):
    """The terms of R quadratic in theta' (``v``): :math:`\\mathcal M [0; \\dot B\\dot\\theta]
    + [0; \\omega\\times I_g\\omega]`, rows 3-5 projected (:func:`project_moments`), into
    ``out`` (6,)."""
    vk = np.empty(6)
    ak = np.empty(6)
    zero = np.zeros(6)
    attitude_rates_into(x, v, zero, vk, ak)  # X'' = 0: ak = (0, B' theta')
    for i in range(6):
        s = 0.0
        for j in range(6):
            s += mt[i, j] * ak[j]
        out[i] = s
    _add_gyroscopic(body, rot, vk, out)
    project_moments(x, out)


@njit
def _rate_jacobian(body, x, v, adt, mt, rot, jac):
    """Add d/dX of the terms quadratic in theta' (:func:`_quadratic_rate_terms`; theta' =
    (theta - theta_n) / (alpha dt) - ...): central differences in theta' (1e-4 rad/s, exact
    for a quadratic)."""
    vp = np.empty(6)
    qp = np.empty(6)
    qm = np.empty(6)
    e = 1e-4
    for k in range(3):
        vp[:] = v
        vp[3 + k] += e
        _quadratic_rate_terms(body, x, vp, mt, rot, qp)
        vp[3 + k] -= 2.0 * e
        _quadratic_rate_terms(body, x, vp, mt, rot, qm)
        for i in range(6):
            jac[i, 3 + k] += (qp[i] - qm[i]) / (2.0 * e * adt)


@njit
def _project_jacobian(x, jac, rvec, work):
    """The analytic J of the projected residual (:func:`project_moments`): rows 3-5 <- B^T
    rows 3-5, plus the turning of B^T with the tilt applied to the unprojected residual
    ``rvec`` (central differences, 1e-6 rad; ``work`` (6,) scratch). The turning of B in
    B theta'' is left out (of order theta'' against 1/(alpha dt)^2)."""
    b = np.empty((3, 3))
    rate_matrix_into(x, b)
    tmp = np.empty(3)
    for c in range(6):
        for k in range(3):
            tmp[k] = b[0, k] * jac[3, c] + b[1, k] * jac[4, c] + b[2, k] * jac[5, c]
        jac[3, c], jac[4, c], jac[5, c] = tmp[0], tmp[1], tmp[2]
    h = 1e-6
    xs = np.empty(6)
    for k in range(2):  # B does not depend on the spin theta_z
        for sgn in (1.0, -1.0):
            xs[:] = x
            xs[3 + k] += sgn * h
            work[:] = rvec
            project_moments(xs, work)
            for i in range(3):
                jac[3 + i, 3 + k] += sgn * work[3 + i] / (2.0 * h)


@njit
def rate_matrix_into(x, b):
    """B = d omega / d theta' (3, 3) at theta = x[3:6] (:func:`attitude_rate`), into ``b``."""
    for k in range(3):
        u = attitude_rate(x[3], x[4], 1.0 if k == 0 else 0.0, 1.0 if k == 1 else 0.0,
                          1.0 if k == 2 else 0.0)
        b[0, k], b[1, k], b[2, k] = u[0], u[1], u[2]


# lint budget: compiled kernel: arrays and scalars passed flat as the inner loop uses them
@njit
def _residual_nokeep(legs, n_legs, leg_att, anchors, bp, body, env, attach, x, xn, vn, an, t1,  # noqa: PLR0913
                     dt, alpha, fref, size, ws, force, lit, rvec):
    """R(X) with the legs solved from the kept base solution, which is not replaced."""
    _buoy_residual(bp, body, env, x, xn, vn, an, t1, dt, alpha, ws, rvec)
    val0, val1 = ws.val0, ws.val1
    for i in range(n_legs):
        j = leg_att[i]
        px, py, pz = attachment_point(x, attach, j)
        st, its, res, fx, fy, fz = solve_leg(legs[i], env, anchors[i], px, py, pz, t1, dt,
                                             alpha, FD_TOL, FD_MAXIT, False, False, val0, val1)
        lit[i] += its
        _subtract_tether(rvec, x, px, py, pz, fx, fy, fz)
    project_moments(x, rvec)


#: Scratch of the small-angle kernels for n legs: loads (6,) [N, N m], mass + added-mass
#: matrix (6, 6), rotation matrix (3, 3), Euler-parameter buffer (4,), zero tether forces
#: (n, 3) for the external loads, load output (8,), Newmark X' and X'' (6,), the legs' end
#: values (3,) at the anchor and the buoy, the base and perturbed residuals (6,), the
#: perturbed state (6,), the analytic Jacobian's 3x3 blocks (kmat, sk, ak, fk), the legs'
#: forces at a perturbed state (n, 3) [N] and the body-axes added mass (6, 6).
SmallAngleWork = namedtuple(
    "SmallAngleWork", "loads mass rot quat no_tether load_out vel acc val0 val1 res_base "
    "res_trial x_trial kmat sk ak fk leg_force mass_body omega vel_kin acc_kin")


def make_workspace(n_legs):
    """The :data:`SmallAngleWork` of a system of ``n_legs`` legs."""
    n = max(n_legs, 1)
    return SmallAngleWork(np.zeros(6), np.zeros((6, 6)), np.zeros((3, 3)), np.zeros(4),
                          np.zeros((n, 3)), np.zeros(8), np.zeros(6), np.zeros(6), np.zeros(3),
                          np.zeros(3), np.zeros(6), np.zeros(6), np.zeros(6), np.zeros((3, 3)),
                          np.zeros((3, 3)), np.zeros((3, 3)), np.zeros((3, 3)), np.zeros((n, 3)),
                          np.zeros((6, 6)), np.zeros(3), np.zeros(6), np.zeros(6))


make_workspace_jit = njit(make_workspace)
