"""The compiled time loop of the small-angle coupled formulation (thesis 2.4-2.7, KBLDYNML).

Unknowns of a step t_n -> t_{n+1} = t_n + dt: the buoy's generalized displacement
:math:`X = (x_G, \\theta)` at t_{n+1} (centre of gravity, global [m]; small rotation vector about
G, global [rad], body and global axes coinciding at :math:`\\theta = 0`). Velocities and
accelerations follow from the same Newmark relations as the line (2.31-2.34, MODEL.md 1):

.. math::

    \\dot X_{n+1} = \\frac{X_{n+1} - X_n}{\\alpha\\,\\Delta t} - \\gamma \\dot X_n, \\qquad
    \\ddot X_{n+1} = \\frac{\\dot X_{n+1} - \\dot X_n}{\\alpha\\,\\Delta t} - \\gamma \\ddot X_n,
    \\qquad \\gamma = \\frac{1 - \\alpha}{\\alpha}.

Buoy equations (2.22, 2.25-2.26, appendix A) as the residual of the terminal boundary condition
of every leg (2.35-2.36):

.. math::

    R(X) = \\mathcal M\\,\\ddot X_{n+1} - F_{ext}(X, \\dot X, t_{n+1})
           - \\sum_j \\begin{bmatrix} F_j \\\\ (s'_j + \\theta\\times s'_j)\\times F_j
           \\end{bmatrix} = 0,
    \\qquad F_j = -T_j(L)\\big|_{r_L = x_G + s'_j + \\theta\\times s'_j}

with :math:`\\mathcal M` the mass plus added-mass matrix about G (A.3, body axes taken as global:
small angles), :math:`F_{ext}` weight, buoyancy with its righting moment, Froude-Krylov and
fluid inertia, drag, concentrated and wind loads (:func:`tetherdyn.buoy.loads.total_loads_into`),
and :math:`T_j(L)` the end tension of leg j solved by :func:`tetherdyn.cable.step.line_step`
with the attachment point's small-angle position (2.19) as its terminal position.

**Load evaluation.** The tether kinematics are the formulation's linearized ones (2.19,
A.9: point and moment arm :math:`s' + \\theta\\times s'`), but the buoy's own loads are evaluated
with the exact rotation matrix of :math:`\\theta` (Rodrigues): the hydrostatic and wetted-volume
kernels need an orthonormal body axis (with :math:`I + \\tilde\\theta` the axis is not a unit
vector and the immersion would be wrong to second order, a spurious heave force). The angular
velocity is :math:`\\dot\\theta` and the gyroscopic term is dropped (both exact to first order).

**Newton (2.37-2.45).** Eliminating the three recombination coefficients of the thesis's 6x6
system (2.39) leaves the same Newton step on X with the Jacobian
:math:`J = \\partial R/\\partial X`; the thesis's homogeneous solutions give the line's end
stiffness :math:`K_j = \\partial F_j/\\partial r_L` that enters J. ``jac_mode``:

* ``JAC_ANALYTIC`` (0, appendix B): :math:`\\mathcal M/(\\alpha\\Delta t)^2`, the hydrostatic
  stiffness (:math:`\\rho g A_{wp}` in heave, :math:`\\rho g (I_{wp} + V z_{GB})` in roll and
  pitch, A.8), the drag damping at the centre of buoyancy divided by :math:`\\alpha\\Delta t`
  (linearized A.6), and the tether blocks
  :math:`-[K_j, -K_j\\tilde s_j; \\tilde a_j K_j, -\\tilde a_j K_j \\tilde s_j + \\tilde F_j\\tilde s_j]`
  (:math:`a_j = s'_j + \\theta\\times s'_j`), with :math:`K_j` from three re-solves of the leg
  with its end moved by :math:`\\pm\\delta` along x, y, z from the same snapshot (the numerical
  counterpart of the three homogeneous solutions: only the public line step is used).
  Neglected: the gradients of the wave kinematics and of the added mass with X.
* ``JAC_FD`` (1): forward differences of R in the six components of X, every evaluation
  re-solving the legs from the same snapshot.

Both re-solve the base point first with the tight tolerance :data:`FD_TOL` (so perturbed and
base solutions carry the same, negligible, solver error).

**Loop of a step (2.7 steps 1-5).** 1 extrapolate :math:`X^{(0)} = X_n + \\Delta t\\dot X_n +
\\tfrac12\\Delta t^2\\ddot X_n` (the legs start from their own extrapolation); 2 integrate every
leg to the buoy at :math:`X^{(k)}`; 3 solve :math:`J\\,\\Delta X = -R`; 4 recombine
:math:`X^{(k+1)} = X^{(k)} + \\lambda\\Delta X` (:math:`\\lambda \\le \\lambda_{max}` halved up to
:data:`MAX_HALVINGS` times until the scaled residual decreases or is below ``ctol``: at the
lines' own noise floor, set by their tolerance, a decrease cannot be demanded); 5 converged when the scaled
residual (forces / F_ref, moments / (F_ref r_w)) and the scaled change (|dx| / r_w, |d theta|
[rad]) are both below ``ctol``. ``jac_every`` 0: Jacobian at the first iteration of the step only
(chord Newton; refreshed if the line search fails), 1: every iteration.

**Non-converged steps (spikes).** If ``cmax`` iterations do not converge, the step is retried
once from the predictor with the relaxation capped at 1/2 (damped Newton), the Jacobian
refreshed at every iteration and 2 ``cmax`` iterations (event ``coupling_step_retried``). If that
fails too, the best iterate of both attempts (lowest scaled residual; it is finite) is accepted,
the legs are re-solved there, the step is counted and an event ``coupling_not_converged`` with
that residual is recorded. The accepted state always comes from the same Newmark relations, so
the series stays continuous.

Legs: a typed list of ``(props, state, work, backup)`` as in :mod:`tetherdyn.coupling.kernel`.
"""

from __future__ import annotations

import math

import numpy as np

from tetherdyn._jit import njit
from tetherdyn.buoy.added_mass import added_mass_body
from tetherdyn.buoy.geometry import radius_at, wet_properties
from tetherdyn.buoy.hydrostatics import hydrostatic_load
from tetherdyn.buoy.loads import total_loads_into
from tetherdyn.buoy.rigid_body import solve6_inplace
from tetherdyn.cable.rhs import P_TSLACK
from tetherdyn.cable.shooting import NON_FINITE
from tetherdyn.cable.step import line_step
from tetherdyn.coupling.kernel import _min_tension, _store_shapes
from tetherdyn.kinematics.euler_parameters import rotation_matrix_into
from tetherdyn.kinematics.orientation import from_rotation_vector
from tetherdyn.waves.field import RHO, G, elevation, fluid_kinematics

# ctrl_f indices
SF_DT, SF_ALPHA, SF_TOL, SF_CTOL, SF_FREF, SF_SIZE, SF_LAM = 0, 1, 2, 3, 4, 5, 6
N_SF = 8
# ctrl_i indices
SI_MAXIT, SI_CMAXIT, SI_JAC, SI_JEVERY, SI_RETRY = 0, 1, 2, 3, 4
N_SI = 8
JAC_ANALYTIC, JAC_FD = 0, 1
# counters: steps done, events, unconverged steps, status, retried steps
K_STEP, K_NEV, K_NBAD, K_STATUS, K_NRETRY = 0, 1, 2, 3, 4
N_K = 8
ST_OK, ST_NONFINITE, ST_SINGULAR = 0, 1, 2
# event kinds (codes 1-8 as tetherdyn.coupling.results.EVENT_NAMES; 9 added here)
EV_COUPLING, EV_LINE_NO_CONV, EV_SLACK_START, EV_SLACK_END, EV_LINE_NONFINITE = 1, 2, 3, 4, 5
EV_BUOY_NONFINITE, EV_BUOY_SINGULAR, EV_RETRIED = 7, 8, 9

#: Tolerance and iteration limit of the line re-solves of a Jacobian (scaled residual).
FD_TOL = 1e-9
FD_MAXIT = 8
#: Relative perturbation of the Jacobians (times r_w for positions, rad for rotations).
FD_REL = 1e-6
#: Step halvings of the Newton line search.
MAX_HALVINGS = 4


@njit
def _event(ev_time, ev_leg, ev_kind, ev_value, counters, t, leg, kind, value):
    i = counters[K_NEV]
    if i < ev_time.shape[0]:
        ev_time[i], ev_leg[i], ev_kind[i], ev_value[i] = t, leg, kind, value
    counters[K_NEV] = i + 1


@njit
def rotation_of(th0, th1, th2, pbuf, rot):
    """Exact rotation matrix of the rotation vector theta [rad] into ``rot`` (3, 3)."""
    q0, q1, q2, q3 = from_rotation_vector(th0, th1, th2)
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
def solve_leg(leg, env, anchor, px, py, pz, t1, dt, alpha, tol, max_iter, first, keep, val0,
              val1):
    """Solve one leg at t1 with its terminal end at (px, py, pz) from the step's snapshot.

    ``first``: start from the line's own extrapolation (saved state), else from the last kept
    solution; ``keep``: store the solution as the new last kept one. Returns ``(status,
    iterations, residual, Fx, Fy, Fz)`` with F = -T(L) the force on the buoy [N].
    """
    props, state, work, bk = leg[0], leg[1], leg[2], leg[3]
    hist, ynode, yprev = state[0], state[1], state[2]
    hist[:, :] = bk[0]
    if first:
        ynode[:, :] = bk[1]
        yprev[:, :] = bk[2]
    else:
        ynode[:, :] = bk[3]
        yprev[:, :] = bk[3]
    for c in range(3):
        val0[c] = anchor[c]
    val1[0], val1[1], val1[2] = px, py, pz
    st, its, res = line_step(props, env, state, work, t1, dt, alpha, 0, val0, 0, val1, tol,
                             max_iter)
    if keep:
        bk[3][:, :] = ynode
    m = ynode.shape[0] - 1
    return st, its, res, -ynode[m, 3], -ynode[m, 4], -ynode[m, 5]


@njit
def buoy_terms(bp, body, env, x, v, t, ws):
    """External loads (ws[0], 6) and mass + added-mass matrix (ws[1], 6x6) at (x, v, t).

    ``body``: ``[M, I_G (9, row-major)]``. Returns the wetted volume [m^3].
    """
    loads, mt, rot, pbuf, zf, out8 = ws[0], ws[1], ws[2], ws[3], ws[4], ws[5]
    rotation_of(x[3], x[4], x[5], pbuf, rot)
    total_loads_into(bp, env, x[0:3], rot, v[0:3], v[3:6], t, zf, out8)
    for i in range(6):
        loads[i] = out8[i]
    added_mass_body(bp, env[1][RHO], out8[6], mt)
    for i in range(3):
        mt[i, i] += body[0]
        for j in range(3):
            mt[3 + i, 3 + j] += body[1 + 3 * i + j]
    return out8[6]


@njit
def residual(legs, n_legs, leg_att, anchors, bp, body, env, attach, x, xn, vn, an, t1, dt,
             alpha, tol, max_iter, first, fref, size, ws, force, lit, lres, lst, rvec):
    """Buoy residual R(X) (module docstring) into ``rvec``; legs solved (and kept) at X.

    Returns the scaled residual max(|R_F| / F_ref, |R_M| / (F_ref r_w)) (inf if not finite).
    """
    adt = alpha * dt
    gam = (1.0 - alpha) / alpha
    v, a, val0, val1 = ws[6], ws[7], ws[8], ws[9]
    newmark(x, xn, vn, an, adt, gam, v, a)
    buoy_terms(bp, body, env, x, v, t1, ws)
    loads, mt = ws[0], ws[1]
    for i in range(6):
        s = 0.0
        for j in range(6):
            s += mt[i, j] * a[j]
        rvec[i] = s - loads[i]
    for i in range(n_legs):
        j = leg_att[i]
        px, py, pz = attachment_point(x, attach, j)
        st, its, res, fx, fy, fz = solve_leg(legs[i], env, anchors[i], px, py, pz, t1, dt,
                                             alpha, tol, max_iter, first, True, val0, val1)
        lit[i] += its
        lres[i] = res
        lst[i] = st
        force[i, 0], force[i, 1], force[i, 2] = fx, fy, fz
        ax, ay, az = px - x[0], py - x[1], pz - x[2]
        rvec[0] -= fx
        rvec[1] -= fy
        rvec[2] -= fz
        rvec[3] -= ay * fz - az * fy
        rvec[4] -= az * fx - ax * fz
        rvec[5] -= ax * fy - ay * fx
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
def _buoy_jacobian(bp, env, x, v, t1, adt, mt, jac, rot):
    """Analytic buoy part of dR/dX: inertia, hydrostatic stiffness, drag damping (appendix B)."""
    for i in range(6):
        for j in range(6):
            jac[i, j] = mt[i, j] / (adt * adt)
    ipar, rpar, prof = bp[0], bp[1], bp[2]
    kind, sr, keel = ipar[0], rpar[8:11], rpar[7]
    rho, g = env[1][RHO], env[1][G]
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
    u = fluid_kinematics(env, x[0] + bx, x[1] + by, x[2] + bz, t1)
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
            kd[i, j] = kt * (rot[i, 0] * rot[j, 0] + rot[i, 1] * rot[j, 1]) + ka * rot[i, 2] * rot[j, 2]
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
                s += d[i, k] * bs[k, j]
            dfx[i, 3 + j] = s
    for i in range(3):
        for j in range(6):
            jac[i, j] -= dfx[i, j] / adt
            s = 0.0
            for k in range(3):
                s += bs[i, k] * dfx[k, j]
            jac[3 + i, j] -= s / adt


@njit
def jacobian(legs, n_legs, leg_att, anchors, bp, body, env, attach, x, xn, vn, an, t1, dt,
             alpha, max_iter, fref, size, mode, ws, force, lit, jac):
    """dR/dX at X (module docstring), analytic (``mode`` 0) or by finite differences (1).

    The legs are re-solved at X with :data:`FD_TOL` first (kept as the new base). Returns the
    number of Jacobian line solves that did not converge.
    """
    adt = alpha * dt
    val0, val1, r0, r1, xp = ws[8], ws[9], ws[10], ws[11], ws[12]
    kmat, sk, ak, fk = ws[13], ws[14], ws[15], ws[16]
    fwork = ws[17]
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
    # analytic: the buoy's own terms ...
    v, a = ws[6], ws[7]
    gam = (1.0 - alpha) / alpha
    newmark(x, xn, vn, an, adt, gam, v, a)
    buoy_terms(bp, body, env, x, v, t1, ws)
    _buoy_jacobian(bp, env, x, v, t1, adt, ws[1], jac, ws[2])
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
    return bad


@njit
def _residual_nokeep(legs, n_legs, leg_att, anchors, bp, body, env, attach, x, xn, vn, an, t1,
                     dt, alpha, fref, size, ws, force, lit, rvec):
    """R(X) with the legs solved from the kept base solution, which is not replaced."""
    adt = alpha * dt
    gam = (1.0 - alpha) / alpha
    v, a, val0, val1 = ws[6], ws[7], ws[8], ws[9]
    newmark(x, xn, vn, an, adt, gam, v, a)
    buoy_terms(bp, body, env, x, v, t1, ws)
    loads, mt = ws[0], ws[1]
    for i in range(6):
        s = 0.0
        for j in range(6):
            s += mt[i, j] * a[j]
        rvec[i] = s - loads[i]
    for i in range(n_legs):
        j = leg_att[i]
        px, py, pz = attachment_point(x, attach, j)
        st, its, res, fx, fy, fz = solve_leg(legs[i], env, anchors[i], px, py, pz, t1, dt,
                                             alpha, FD_TOL, FD_MAXIT, False, False, val0, val1)
        lit[i] += its
        ax, ay, az = px - x[0], py - x[1], pz - x[2]
        rvec[0] -= fx
        rvec[1] -= fy
        rvec[2] -= fz
        rvec[3] -= ay * fz - az * fy
        rvec[4] -= az * fx - ax * fz
        rvec[5] -= ax * fy - ay * fx


def make_workspace(n_legs):
    """Scratch tuple of the kernels (loads, mass matrix, rotation, ..., see the code)."""
    return (np.zeros(6), np.zeros((6, 6)), np.zeros((3, 3)), np.zeros(4),
            np.zeros((max(n_legs, 1), 3)), np.zeros(8), np.zeros(6), np.zeros(6), np.zeros(3),
            np.zeros(3), np.zeros(6), np.zeros(6), np.zeros(6), np.zeros((3, 3)),
            np.zeros((3, 3)), np.zeros((3, 3)), np.zeros((3, 3)), np.zeros((max(n_legs, 1), 3)))


make_workspace_jit = njit(make_workspace)


@njit
def _newton_step(jac, rvec, dx, work):
    for i in range(6):
        dx[i] = -rvec[i]
        for j in range(6):
            work[i, j] = jac[i, j]
    return solve6_inplace(work, dx)


@njit
def _change(dx, lam, size):
    e = 0.0
    for i in range(6):
        sc = size if i < 3 else 1.0
        e = max(e, abs(lam * dx[i]) / sc)
    return e


@njit
def _record(row, t, x, v, a, env, legs, n_legs, out_time, out_x, out_v, out_a, out_eta,
            out_ten):
    out_time[row] = t
    for i in range(6):
        out_x[row, i] = x[i]
        out_v[row, i] = v[i]
        out_a[row, i] = a[i]
    out_eta[row] = elevation(env, x[0], x[1], t)
    for i in range(n_legs):
        ynode = legs[i][1][1]
        m = ynode.shape[0] - 1
        for c in range(3):
            out_ten[row, i, 0, c] = ynode[0, 3 + c]
            out_ten[row, i, 1, c] = ynode[m, 3 + c]


@njit
def run_block_small_angle(legs, n_legs, leg_att, anchors, bp, body, env, ctrl_f, ctrl_i, xs,
                          vs, acs, slack, counters, n_steps, shp_every, out_time, out_x,
                          out_v, out_a, out_eta, out_ten, out_cit, out_cerr, out_jev,
                          out_retry, out_lit, out_lres, out_lst, shp_time, shp_pos, shp_ten,
                          shp_vel, ev_time, ev_leg, ev_kind, ev_value):
    """Advance the coupled system by up to ``n_steps`` steps (module docstring).

    Carried state (in place): ``xs``, ``vs``, ``acs`` (6,) the buoy's X, X', X'' at the last
    accepted time; ``slack`` (n_legs,); ``counters`` (``K_*``); the legs' states. When
    ``counters[K_STEP] == 0`` the initial state is written first (row 0). Returns the numbers of
    output rows and of shape rows written.
    """
    dt, alpha, tol = ctrl_f[SF_DT], ctrl_f[SF_ALPHA], ctrl_f[SF_TOL]
    ctol, fref, size, lam_max = ctrl_f[SF_CTOL], ctrl_f[SF_FREF], ctrl_f[SF_SIZE], ctrl_f[SF_LAM]
    max_iter, cmax, jmode = ctrl_i[SI_MAXIT], ctrl_i[SI_CMAXIT], ctrl_i[SI_JAC]
    jevery, allow_retry = ctrl_i[SI_JEVERY], ctrl_i[SI_RETRY] != 0
    attach = bp[4]
    nl = max(n_legs, 1)
    ws = make_workspace_jit(n_legs)
    adt = alpha * dt
    gam = (1.0 - alpha) / alpha
    xk = np.zeros(6)
    xt = np.zeros(6)
    xbest = np.zeros(6)
    xpred = np.zeros(6)
    dx = np.zeros(6)
    rk = np.zeros(6)
    rt = np.zeros(6)
    jac = np.zeros((6, 6))
    work = np.zeros((6, 6))
    vnew = np.zeros(6)
    anew = np.zeros(6)
    force = np.zeros((nl, 3))
    lit = np.zeros(nl, dtype=np.int64)
    lres = np.zeros(nl)
    lst = np.zeros(nl, dtype=np.int64)
    row = 0
    srow = 0
    if counters[K_STEP] == 0 and counters[K_STATUS] == ST_OK:
        _record(0, 0.0, xs, vs, acs, env, legs, n_legs, out_time, out_x, out_v, out_a, out_eta,
                out_ten)
        out_cit[0], out_cerr[0], out_jev[0], out_retry[0] = 0, 0.0, 0, 0
        for i in range(n_legs):
            out_lit[0, i], out_lres[0, i], out_lst[0, i] = 0, 0.0, 0
            if slack[i] == 1:
                _event(ev_time, ev_leg, ev_kind, ev_value, counters, 0.0, i, EV_SLACK_START,
                       _min_tension(legs[i][1][1]))
        if shp_every > 0:
            _store_shapes(0, 0.0, legs, n_legs, shp_time, shp_pos, shp_ten, shp_vel)
            srow = 1
        row = 1
    for _ in range(n_steps):
        if counters[K_STATUS] != ST_OK:
            break
        step = counters[K_STEP]
        t1 = (step + 1) * dt
        for i in range(n_legs):
            state, bk = legs[i][1], legs[i][3]
            bk[0][:, :] = state[0]
            bk[1][:, :] = state[1]
            bk[2][:, :] = state[2]
            lit[i] = 0
        # 1. extrapolate
        for i in range(6):
            xpred[i] = xs[i] + dt * vs[i] + 0.5 * dt * dt * acs[i]
        best = math.inf
        n_jac = 0
        retried = 0
        conv = False
        err = math.inf
        k_tot = 0
        last_is_best = False
        n_att = 2 if allow_retry else 1
        for attempt in range(n_att):
            lam0 = lam_max if attempt == 0 else 0.5 * lam_max
            every = jevery != 0 or attempt == 1
            kmax = cmax if attempt == 0 else 2 * cmax
            xk[:] = xpred
            # 2. integrate the legs to the buoy at the estimate
            mk = residual(legs, n_legs, leg_att, anchors, bp, body, env, attach, xk, xs, vs,
                          acs, t1, dt, alpha, tol, max_iter, True, fref, size, ws, force, lit,
                          lres, lst, rk)
            if not math.isfinite(mk):
                break
            if mk < best:
                best = mk
                xbest[:] = xk
            last_is_best = mk <= best
            have_jac = False
            for _k in range(kmax):
                k_tot += 1
                if every or not have_jac:
                    jacobian(legs, n_legs, leg_att, anchors, bp, body, env, attach, xk, xs, vs,
                             acs, t1, dt, alpha, max_iter, fref, size, jmode, ws, force, lit,
                             jac)
                    n_jac += 1
                    have_jac = True
                    fresh = True
                else:
                    fresh = False
                # 3. solve the 6x6 system
                if not _newton_step(jac, rk, dx, work):
                    last_is_best = False
                    break
                # 4. recombine with a damped step
                lam = lam0
                ok = False
                mt = math.inf
                for _h in range(MAX_HALVINGS + 1):
                    for i in range(6):
                        xt[i] = xk[i] + lam * dx[i]
                    mt = residual(legs, n_legs, leg_att, anchors, bp, body, env, attach, xt, xs,
                                  vs, acs, t1, dt, alpha, tol, max_iter, False, fref, size, ws,
                                  force, lit, lres, lst, rt)
                    if mt <= (1.0 - 1e-4 * lam) * mk or mt < ctol:
                        ok = True
                        break
                    lam *= 0.5
                if not ok:
                    last_is_best = False
                    if not fresh:
                        have_jac = False  # refresh the Jacobian and try again
                        continue
                    break
                xk[:] = xt
                rk[:] = rt
                mk = mt
                if mk < best:
                    best = mk
                    xbest[:] = xk
                last_is_best = mk <= best
                # 5. test convergence
                err = max(mk, _change(dx, lam, size))
                if err < ctol:
                    conv = True
                    break
            if conv:
                break
            if attempt == 0 and allow_retry:
                retried = 1
                counters[K_NRETRY] += 1
                _event(ev_time, ev_leg, ev_kind, ev_value, counters, t1, -1, EV_RETRIED,
                       min(err, mk))
        if not math.isfinite(best):
            counters[K_STATUS] = ST_NONFINITE
            _event(ev_time, ev_leg, ev_kind, ev_value, counters, t1, -1, EV_BUOY_NONFINITE, 0.0)
            break
        if not conv:
            counters[K_NBAD] += 1
            _event(ev_time, ev_leg, ev_kind, ev_value, counters, t1, -1, EV_COUPLING, best)
            err = best
            xk[:] = xbest
            if not last_is_best:
                residual(legs, n_legs, leg_att, anchors, bp, body, env, attach, xk, xs, vs,
                         acs, t1, dt, alpha, tol, max_iter, False, fref, size, ws, force, lit,
                         lres, lst, rt)
        # accept (the legs hold their solution at xk, history at t1)
        newmark(xk, xs, vs, acs, adt, gam, vnew, anew)
        xs[:] = xk
        vs[:] = vnew
        acs[:] = anew
        for i in range(n_legs):
            state, bk = legs[i][1], legs[i][3]
            state[2][:, :] = bk[1]
            if lst[i] != 0:
                kind = EV_LINE_NONFINITE if lst[i] == NON_FINITE else EV_LINE_NO_CONV
                _event(ev_time, ev_leg, ev_kind, ev_value, counters, t1, i, kind, lres[i])
            tmin = _min_tension(state[1])
            tsl = legs[i][0][0][P_TSLACK]
            if slack[i] == 0 and tmin < tsl:
                slack[i] = 1
                _event(ev_time, ev_leg, ev_kind, ev_value, counters, t1, i, EV_SLACK_START, tmin)
            elif slack[i] == 1 and tmin > 2.0 * tsl:
                slack[i] = 0
                _event(ev_time, ev_leg, ev_kind, ev_value, counters, t1, i, EV_SLACK_END, tmin)
        counters[K_STEP] = step + 1
        _record(row, t1, xs, vs, acs, env, legs, n_legs, out_time, out_x, out_v, out_a, out_eta,
                out_ten)
        out_cit[row] = k_tot
        out_cerr[row] = err
        out_jev[row] = n_jac
        out_retry[row] = retried
        for i in range(n_legs):
            out_lit[row, i] = lit[i]
            out_lres[row, i] = lres[i]
            out_lst[row, i] = lst[i]
        row += 1
        if shp_every > 0 and (step + 1) % shp_every == 0 and srow < shp_time.shape[0]:
            _store_shapes(srow, t1, legs, n_legs, shp_time, shp_pos, shp_ten, shp_vel)
            srow += 1
    return row, srow
