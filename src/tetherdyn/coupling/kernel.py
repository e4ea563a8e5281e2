"""The compiled time loop of the large-angle coupled buoy-mooring model (thesis 3.5-3.7, 5.2).

One call of :func:`run_block` advances the whole system by ``n_steps`` cable steps dt; all of
the kernel's state is carried in arrays between calls (so a Python driver can run a long
simulation block by block and write results as it goes). Every cable step t_n -> t_n + dt
(thesis 3.7, "multiple time steps"; MODEL.md section 3):

1. (the state at t_n is accepted; at n = 0 it is the initial static state);
2. predict the buoy's translation at t_n + dt without rotation,
   :math:`\\hat r = r + v\\,\\Delta t + \\tfrac12 \\ddot r\\,\\Delta t^2`, orientation kept;
3. solve every leg (:func:`tetherdyn.cable.step.line_step`, kinematic terminal condition = its
   attachment point) and take the forces :math:`\\mathbf F^{(0)}_{n+1}` on the buoy;
4. interpolate the tether forces over the interval -- linear between
   :math:`\\mathbf F_n` and :math:`\\mathbf F_{n+1}`, by default (``ctrl_i[CI_TANGENT]``)
   plus each leg's step stiffness times the attachment point's deviation from its linear path
   (:func:`tetherdyn.buoy.time_loop.stiffness_correction`, stiffness from
   :func:`tetherdyn.cable.step.end_stiffness` at the predicted pose), or as in the thesis linear on
   the first interval and the parabola through :math:`\\mathbf F_{n-1}, \\mathbf F_n,
   \\mathbf F_{n+1}` afterwards (``ctrl_i[CI_PARABOLIC]``; unstable for undamped modes, see
   docs/theory/coupling.md) -- and integrate the buoy
   over N sub-steps dt/N with the predictor-corrector (Heun 3.47-3.48, ABM4 3.53-3.54, or RK4;
   :func:`tetherdyn.buoy.time_loop.buoy_step`), wetted properties and wave loads updated at
   every evaluation;
5. re-solve every leg at t_n + dt with the buoy's attachment points -> :math:`\\mathbf
   F^{(k)}_{n+1}`; repeat 4-5 until both the buoy state (relative change 3.58 with floors) and
   the forces (change relative to max(|F|, force floor)) change by less than ``coupling_tol``,
   or ``coupling_max_iter`` is reached (the step is then accepted and recorded as an event).
   Without the tangent correction the force iterate of the next pass is relaxed with
   Aitken's factor (:func:`aitken_update`; the thesis takes the new forces as they are, which
   diverges when a buoy mode held by the legs is faster than the step); with it the new
   forces are taken as they are, the correction's reference pose moving with them.

The interpolant is sampled at the sub-step times and their midpoints (2N + 1 samples), so the
buoy's linear force table reproduces it exactly at every point the schemes evaluate.

Each leg re-solves the same time step from the same history: its state at t_n is saved before
the step and restored before every solve; the previous iterate is the Newton start guess.

Legs: a numba typed ``List`` (a plain list without the JIT) of same-typed tuples
``(props, state, work, backup)``, with ``props, state, work`` from
:func:`tetherdyn.cable.simulate.prepare_line` and ``backup = (hist, ynode, yprev, ylast)``.
"""

from __future__ import annotations

import math

import numpy as np

from tetherdyn._jit import njit
from tetherdyn.buoy.rigid_body import I_P, I_R, I_V, I_W, N_STATE
from tetherdyn.buoy.time_loop import ABM4, HYDRO, buoy_rhs, buoy_step, make_workspace
from tetherdyn.cable.events import (
    EV_BUOY_CORRECTOR,
    EV_BUOY_NONFINITE,
    EV_BUOY_SINGULAR,
    EV_COUPLING,
    EV_SLACK_END,
    EV_SLACK_START,
    ST_NONFINITE,
    ST_OK,
    ST_SINGULAR,
    line_event,
    line_step_ok,
)
from tetherdyn.cable.rhs import P_TSLACK, copy_history
from tetherdyn.cable.step import end_stiffness, line_step
from tetherdyn.coupling.records import K_NBAD, K_NEV, K_STATUS, K_STEP, K_TAKEN
from tetherdyn.integrate.steps import push_history, relative_change
from tetherdyn.kinematics.euler_parameters import norm
from tetherdyn.kinematics.points import point_position
from tetherdyn.waves.field import elevation

# ctrl_f indices
CF_DT, CF_ALPHA, CF_TOL, CF_CTOL, CF_BTOL, CF_FFLOOR = 0, 1, 2, 3, 4, 5
#: ctrl_f[CF_WEIGHTS:CF_WEIGHTS + 4] = (p0, q0, p1, q1): the affine force profile
#: F(t) = (p0 + q0 u) F_n + (p1 + q1 u) F_n+1 over a step (:data:`LINEAR_WEIGHTS` or
#: :func:`consistent_weights`; the parabolic interpolant does not use it).
CF_WEIGHTS = 6
N_CF = 10
# ctrl_i indices
CI_SUB, CI_SCHEME, CI_MAXIT, CI_CMAXIT, CI_BMAXIT, CI_RK4START = 0, 1, 2, 3, 4, 5
#: ctrl_i[CI_PARABOLIC] = 1: the thesis's parabolic force interpolation after the first step.
CI_PARABOLIC = 6
#: ctrl_i[CI_TANGENT] = 1: add the legs' step stiffness times the attachment points' deviation
#: from their linear path to the interpolated forces (:func:`tetherdyn.buoy.time_loop.
#: stiffness_correction`), and update the forces without relaxation.
CI_TANGENT = 7
#: ctrl_i[CI_CONSISTENT] = 1: the tether forces over the step follow the profile whose first two
#: moments match the legs' time scheme (:func:`consistent_weights`); the buoy's derivative at
#: t_n is re-evaluated with it and multistep buoy schemes restart at every step.
CI_CONSISTENT = 8
N_CI = 10
# counters (carried): the K_* slots of tetherdyn.coupling.records; run status
# (counters[K_STATUS]) and event kinds: tetherdyn.cable.events


@njit
def _event(log, counters, t, leg, kind, value):
    """Log an event (:data:`~tetherdyn.coupling.records.EventArrays`); past the log's capacity
    it is counted, not stored."""
    i = counters[K_NEV]
    if i < log.time.shape[0]:
        log.time[i], log.leg[i], log.kind[i], log.value[i] = t, leg, kind, value
    counters[K_NEV] = i + 1


# lint budget: compiled kernel: arrays and scalars passed flat as the inner loop uses them
@njit
def log_leg_step(log, counters, t, legs, i, status, residual, slack):
    """Log leg i's accepted step at t: its line event (:func:`tetherdyn.cable.events.
    line_event`) and the start or end of slack, with hysteresis (slack below the leg's slack
    threshold, taut again above twice it); ``slack`` (L,) the flags, updated in place."""
    kind = line_event(status)
    if kind != 0:
        _event(log, counters, t, i, kind, residual)
    tmin = _min_tension(legs[i].state.ynode)
    tsl = legs[i].props.rp[P_TSLACK]
    if slack[i] == 0 and tmin < tsl:
        slack[i] = 1
        _event(log, counters, t, i, EV_SLACK_START, tmin)
    elif slack[i] == 1 and tmin > 2.0 * tsl:
        slack[i] = 0
        _event(log, counters, t, i, EV_SLACK_END, tmin)


@njit
def solve_legs(legs, n_legs, leg_att, anchors, env, attach, rx, p, t_new, dt, alpha, tol,  # noqa: PLR0913
               max_iter, first, force, lit, lres, lst, val0, val1, kleg, want_k):
    """Solve every leg at t_new with the attachment points of the buoy pose (rx, p).

    The legs' states are restored from their backups first (re-solving the same step);
    ``first``: start from the extrapolation of the saved states, else from the last iterate.
    Writes the forces on the buoy ``-T(L)`` into ``force`` (n_legs, 3) and adds the Newton
    iterations to ``lit``; the last residual and status go to ``lres``, ``lst``. With
    ``want_k`` each leg's terminal step stiffness goes to ``kleg[i]`` (3, 3)
    (:func:`tetherdyn.cable.step.end_stiffness`; zero for a failed step).
    """
    for i in range(n_legs):
        props, state, work, bk = legs[i]
        hist, ynode, yprev = state.hist, state.ynode, state.yprev
        hb, yb, ypb, ylast = bk.hist, bk.ynode, bk.yprev, bk.y
        copy_history(hist, hb)
        if first:
            ynode[:, :] = yb
            yprev[:, :] = ypb
        else:
            ynode[:, :] = ylast
            yprev[:, :] = ylast
        j = leg_att[i]
        val1[0], val1[1], val1[2] = point_position(rx, p, attach[j])
        val0[0], val0[1], val0[2] = anchors[i, 0], anchors[i, 1], anchors[i, 2]
        st, its, res = line_step(props, env, state, work, t_new, dt, alpha, 0, val0, 0, val1,
                                 tol, max_iter)
        lit[i] += its
        lres[i] = res
        lst[i] = st
        if want_k:
            end_stiffness(props, env, state, work, t_new, dt, alpha, st, 0, val0, 0, val1,
                          kleg[i])
        ylast[:, :] = ynode
        m = ynode.shape[0] - 1
        for c in range(3):
            force[i, c] = -ynode[m, 3 + c]


#: Aitken relaxation of the buoy-line iteration: first factor and bounds [-].
AITKEN_W0, AITKEN_MIN, AITKEN_MAX = 1.0, 0.02, 1.5


@njit
def aitken_update(fprev, fnew, rprev, omega, first, n_legs):
    """Relaxed update of the tether-force iterate, in place; returns the new factor.

    With the residual r_k = F(f_k) - f_k of the buoy-line fixed point (``fnew - fprev``),
    f_{k+1} = f_k + omega_k r_k with Aitken's dynamic factor (Irons & Tuck 1969; Kuettler &
    Wall 2008, for strongly coupled fluid-structure problems)

    .. math:: \\omega_k = -\\omega_{k-1}\\,
       \\frac{\\mathbf r_{k-1}\\cdot(\\mathbf r_k - \\mathbf r_{k-1})}
            {|\\mathbf r_k - \\mathbf r_{k-1}|^2},

    omega_1 = :data:`AITKEN_W0` (the thesis's plain iteration) and omega clipped to
    [:data:`AITKEN_MIN`, :data:`AITKEN_MAX`]. The plain iteration diverges when a buoy mode held
    by the legs is faster than the step (legs stiffness x dt^2 / buoy inertia > ~1, e.g. the
    two-leg disc rolling in the legs' plane at dt = 0.5 s); the relaxed one converges there, and
    where the plain one converges it converges in fewer iterations. ``rprev`` (n_legs, 3) keeps
    r_{k-1}.
    """
    if first:
        w = AITKEN_W0
    else:
        num = 0.0
        den = 0.0
        for i in range(n_legs):
            for c in range(3):
                d = (fnew[i, c] - fprev[i, c]) - rprev[i, c]
                num += rprev[i, c] * d
                den += d * d
        w = -omega * num / den if den > 0.0 else omega
        w = min(max(w, AITKEN_MIN), AITKEN_MAX)
    for i in range(n_legs):
        for c in range(3):
            r = fnew[i, c] - fprev[i, c]
            rprev[i, c] = r
            fprev[i, c] += w * r
    return w


#: The linear interpolant (1 - u) F_n + u F_n+1 as an affine profile (p0, q0, p1, q1).
LINEAR_WEIGHTS = (1.0, -1.0, 0.0, 1.0)


def consistent_weights(line_scheme: str, alpha: float) -> tuple[float, float, float, float]:
    """Coefficients (p0, q0, p1, q1) of the consistent tether-force profile over a cable step,

    .. math:: \\mathbf F(t_n + u\\,\\Delta t) = (p_0 + q_0 u)\\,\\mathbf F_n
       + (p_1 + q_1 u)\\,\\mathbf F_{n+1}, \\qquad 0 \\le u \\le 1.

    The buoy integrates F over the step (its sub-steps do so exactly for an affine profile),
    so its velocity and position change by :math:`\\Delta t\\int_0^1 F\\,du / m` and
    :math:`\\Delta t^2\\int_0^1 (1-u)\\,F\\,du / m`. The coefficients make these two moments
    those of the legs' time scheme. For the thesis's relations (2.15),
    :math:`r^{n+1} = r^n + \\Delta t\\,v^n + \\Delta t^2[\\alpha(1-\\alpha)\\,a^n + \\alpha^2
    a^{n+1}]` and :math:`v^{n+1} = v^n + \\Delta t[(1-\\alpha)\\,a^n + \\alpha\\,a^{n+1}]`, so a
    weight with velocity moment V and position moment P is :math:`(6P - 2V) + (6V - 12P)\\,u`
    with (V, P) = (1 - alpha, alpha (1 - alpha)) for F_n and (alpha, alpha^2) for F_n+1.
    At alpha = 1/2 the profile is the constant mean (F_n + F_n+1)/2. BDF2 legs (a two-step
    scheme with no one-step moments) take the alpha = 1/2 profile, second order like BDF2.

    Why: the legs' reaction at the fairlead is mostly inertial when the suspended line is heavy
    against the buoy. With the linear interpolant the buoy and the legs then integrate the same
    point's motion with two different discrete relations, and the mismatch grows even when the
    buoy-line iteration converges at every step (the added-mass instability of partitioned
    schemes). With matching moments, and the iteration converged, the buoy's translation and
    the legs' ends obey the same relations, as one implicit scheme would (docs/theory/
    coupling.md, "Consistent force profile").
    """
    a = 0.5 if line_scheme == "bdf2" else float(alpha)
    v0, m0 = 1.0 - a, a * (1.0 - a)
    v1, m1 = a, a * a
    return 6.0 * m0 - 2.0 * v0, 6.0 * v0 - 12.0 * m0, 6.0 * m1 - 2.0 * v1, 6.0 * v1 - 12.0 * m1


@njit
def _fill_table(tt, tf, t_n, dt, n_sub, fm1, f0, f1, parabolic, n_legs, leg_att, wts):
    """Sample the force interpolant at t_n + k dt/(2N), k = 0..2N, summed per attachment:
    the parabola through F_n-1, F_n, F_n+1 if ``parabolic``, else the affine profile of
    ``wts`` = (p0, q0, p1, q1) (:data:`CF_WEIGHTS`)."""
    n_s = 2 * n_sub + 1
    tf[:, :, :] = 0.0
    for k in range(n_s):
        u = k / (2.0 * n_sub)
        tt[k] = t_n + u * dt
        if parabolic:
            wm, w0, w1 = 0.5 * u * (u - 1.0), 1.0 - u * u, 0.5 * u * (u + 1.0)
        else:
            wm, w0, w1 = 0.0, wts[0] + wts[1] * u, wts[2] + wts[3] * u
        for i in range(n_legs):
            j = leg_att[i]
            for c in range(3):
                tf[k, j, c] += wm * fm1[i, c] + w0 * f0[i, c] + w1 * f1[i, c]
    tt[n_s - 1] = t_n + dt


@njit
def _sum_stiffness(ws, kleg, n_legs, leg_att):
    """Sum the legs' step stiffnesses ``kleg`` (n_legs, 3, 3) per attachment point into
    ``ws.stiffness`` (once per step: they come from the predictor solve)."""
    kk = ws.stiffness
    kk[:, :, :] = 0.0
    for i in range(n_legs):
        j = leg_att[i]
        for r in range(3):
            for c in range(3):
                kk[j, r, c] += kleg[i, r, c]


@njit
def _set_path(ws, attach, y_n, rx, p, t_n, dt, on):
    """Load the reference path of the stiffness correction into ``ws``: the attachment points
    from their position at t_n (buoy state ``y_n``) to the one of the pose (rx, p) the legs
    were last solved with, and the control ``ws.control = (t_n, dt, on)``."""
    path, ctl = ws.path, ws.control
    ctl[0], ctl[1], ctl[2] = t_n, dt, 1.0 if on else 0.0
    if not on:
        return
    for j in range(attach.shape[0]):
        x0, y0, z0 = point_position(y_n[I_R:I_R + 3], y_n[I_P:I_P + 4], attach[j])
        x1, y1, z1 = point_position(rx, p, attach[j])
        path[j, 0], path[j, 1], path[j, 2] = x0, y0, z0
        path[j, 3], path[j, 4], path[j, 5] = x1, y1, z1


@njit
def _finite(a):
    for i in range(a.shape[0]):
        if not math.isfinite(a[i]):
            return False
    return True


# lint budget: compiled kernel: arrays and scalars passed flat as the inner loop uses them
@njit
def _integrate_buoy(y, t_n, dt, n_sub, scheme, rk4_start, btol, bmaxit, floor, body, bp, env,  # noqa: PLR0913
                    attach, tt, tf, ws, f0, fhist, taken0, tmp, f1, stages, out):
    """N sub-steps of the buoy from (t_n, y) in place. Returns (corrector passes, unconverged
    sub-steps, status)."""
    h = dt / n_sub
    taken = taken0
    passes = 0
    bad = 0
    for s in range(n_sub):
        t = t_n + s * h
        it, conv, ok = buoy_step(t, y, h, scheme, taken, rk4_start, btol, bmaxit, floor, HYDRO,
                                 body, bp, env, attach, tt, tf, ws, f0, fhist, tmp, f1, stages,
                                 out)
        passes += it
        if not conv:
            bad += 1
        d = norm(out[I_P:I_P + 4])
        for i in range(4):
            out[I_P + i] /= d
        y[:] = out
        taken += 1
        ok2 = buoy_rhs(t + h, y, HYDRO, body, bp, env, attach, tt, tf, ws, f0)
        push_history(fhist, f0)
        if not (ok and ok2):
            return passes, bad, ST_SINGULAR
        if not (_finite(y) and _finite(f0)):
            return passes, bad, ST_NONFINITE
    return passes, bad, ST_OK


@njit
def _min_tension(ynode):
    tmin = math.inf
    for k in range(ynode.shape[0]):
        t = math.sqrt(ynode[k, 3] ** 2 + ynode[k, 4] ** 2 + ynode[k, 5] ** 2)
        tmin = min(tmin, t)
    return tmin


@njit
def _record(row, t, y, acc, env, legs, n_legs, rows):
    rows.time[row] = t
    rows.y[row, :] = y
    rows.acc[row, :] = acc
    rows.eta[row] = elevation(env, y[I_R], y[I_R + 1], t)
    for i in range(n_legs):
        ynode = legs[i].state.ynode
        m = ynode.shape[0] - 1
        for c in range(3):
            rows.ten[row, i, 0, c] = ynode[0, 3 + c]
            rows.ten[row, i, 1, c] = ynode[m, 3 + c]


@njit
def _store_shapes(row, t, legs, n_legs, shapes):
    shapes.time[row] = t
    for i in range(n_legs):
        props, state = legs[i].props, legs[i].state
        hist, ynode = state.hist, state.ynode
        outn = props.outn
        ns = ynode.shape[0] - 1
        for q in range(outn.shape[0]):
            k = outn[q]
            e = 2 * ns + k  # node rows follow the 2 S collocation rows (cable.step)
            for c in range(3):
                shapes.position[row, i, q, c] = ynode[k, c]
                shapes.velocity[row, i, q, c] = hist[e, 3 + c]
            shapes.tension[row, i, q] = math.sqrt(ynode[k, 3] ** 2 + ynode[k, 4] ** 2
                                           + ynode[k, 5] ** 2)


# lint budget: the whole coupled step in one compiled loop (each extra kernel costs compile time)
@njit
def run_block(legs, n_legs, leg_att, anchors, bp, body, env, ctrl_f, ctrl_i, floor, carried,  # noqa: C901, PLR0915
              n_steps, shp_every, rows, shapes, log):
    """Advance the coupled system by up to ``n_steps`` cable steps (module docstring).

    ``carried``: the :data:`tetherdyn.coupling.records.CoupledState` carried between blocks
    (updated in place), with the legs' states. Outputs go to ``rows``
    (:data:`~tetherdyn.coupling.records.CoupledRows`), ``shapes``
    (:data:`~tetherdyn.coupling.records.ShapeRows`, every ``shp_every`` steps; 0: none) and
    ``log`` (:data:`~tetherdyn.coupling.records.EventArrays`).

    When ``counters[K_STEP] == 0`` the initial state is written first (row 0). Returns the
    number of output rows written and the number of shape rows; stops early (status in
    ``counters[K_STATUS]``) on a non-finite or singular buoy.
    """
    y, acc, f0, fhist = carried.y, carried.acc, carried.f0, carried.fhist
    fbuoy, slack, counters = carried.fbuoy, carried.slack, carried.counters
    dt, alpha, tol = ctrl_f[CF_DT], ctrl_f[CF_ALPHA], ctrl_f[CF_TOL]
    ctol, btol, ffloor = ctrl_f[CF_CTOL], ctrl_f[CF_BTOL], ctrl_f[CF_FFLOOR]
    n_sub, scheme, max_iter = ctrl_i[CI_SUB], ctrl_i[CI_SCHEME], ctrl_i[CI_MAXIT]
    cmax, bmax, rk4_start = ctrl_i[CI_CMAXIT], ctrl_i[CI_BMAXIT], ctrl_i[CI_RK4START] != 0
    attach = bp.attach
    n_att = attach.shape[0]
    n = N_STATE
    ws = make_workspace(n_att)
    tangent = ctrl_i[CI_TANGENT] != 0
    consistent = ctrl_i[CI_CONSISTENT] != 0 and n_legs > 0
    wts = ctrl_f[CF_WEIGHTS:CF_WEIGHTS + 4]
    kleg = np.zeros((max(n_legs, 1), 3, 3))
    p_sol = np.zeros(4)
    n_s = 2 * n_sub + 1
    tt = np.zeros(n_s)
    tf = np.zeros((n_s, n_att, 3))
    tt1 = np.zeros(1)
    tf1 = np.zeros((1, n_att, 3))
    y_save = np.empty(n)
    f0_save = np.empty(n)
    fh_save = np.empty((4, n))
    y_old = np.empty(n)
    tmp = np.empty(n)
    f1 = np.empty(n)
    out = np.empty(n)
    stages = np.empty((4, n))
    fprev = np.zeros((max(n_legs, 1), 3))
    fnew = np.zeros((max(n_legs, 1), 3))
    rprev = np.zeros((max(n_legs, 1), 3))
    omega = 1.0
    lit = np.zeros(max(n_legs, 1), dtype=np.int64)
    lres = np.zeros(max(n_legs, 1))
    lst = np.zeros(max(n_legs, 1), dtype=np.int64)
    val0 = np.zeros(3)
    val1 = np.zeros(3)
    rx = np.zeros(3)
    row = 0
    srow = 0
    if counters[K_STEP] == 0 and counters[K_STATUS] == ST_OK:
        _record(0, 0.0, y, acc, env, legs, n_legs, rows)
        rows.cit[0], rows.cerr[0], rows.bit[0], rows.bbad[0] = 0, 0.0, 0, 0
        for i in range(n_legs):
            rows.lit[0, i], rows.lres[0, i], rows.lst[0, i] = 0, 0.0, 0
        if shp_every > 0:
            _store_shapes(0, 0.0, legs, n_legs, shapes)
            srow = 1
        row = 1
        for i in range(n_legs):
            if slack[i] == 1:
                _event(log, counters, 0.0, i, EV_SLACK_START,
                       _min_tension(legs[i].state.ynode))
    for _ in range(n_steps):
        if counters[K_STATUS] != ST_OK:
            break
        step = counters[K_STEP]
        t_n = step * dt
        t1 = (step + 1) * dt
        # save the accepted state at t_n
        y_save[:] = y
        f0_save[:] = f0
        fh_save[:, :] = fhist
        taken0 = counters[K_TAKEN]
        for i in range(n_legs):
            state, bk = legs[i].state, legs[i].backup
            copy_history(bk.hist, state.hist)
            bk.ynode[:, :] = state.ynode
            bk.yprev[:, :] = state.yprev
            lit[i] = 0
        # 2. predict the translation at t1 without rotation
        for c in range(3):
            rx[c] = y[I_R + c] + dt * y[I_V + c] + 0.5 * dt * dt * acc[c]
        y_old[:] = y
        for c in range(3):
            y_old[I_R + c] = rx[c]
            y_old[I_V + c] = y[I_V + c] + dt * acc[c]
            y_old[I_W + c] = y[I_W + c] + dt * acc[3 + c]
        # 3. legs with the predicted kinematics
        solve_legs(legs, n_legs, leg_att, anchors, env, attach, rx, y[I_P:I_P + 4], t1, dt,
                   alpha, tol, max_iter, True, fprev, lit, lres, lst, val0, val1, kleg,
                   tangent)
        p_sol[:] = y[I_P:I_P + 4]
        if tangent:
            _sum_stiffness(ws, kleg, n_legs, leg_att)
        _set_path(ws, attach, y_save, rx, p_sol, t_n, dt, tangent)
        parabolic = step > 0 and ctrl_i[CI_PARABOLIC] != 0
        passes = 0
        bbad = 0
        err = math.inf
        k = 0
        for k in range(1, cmax + 1):
            # 4. buoy over the N sub-steps with the interpolated forces
            _fill_table(tt, tf, t_n, dt, n_sub, fbuoy[0], fbuoy[1], fprev, parabolic, n_legs,
                        leg_att, wts)
            y[:] = y_save
            f0[:] = f0_save
            fhist[:, :] = fh_save
            taken = taken0
            if consistent:
                # the profile starts at t_n with its own value, not F_n; a multistep buoy
                # scheme restarts (its history would straddle the profile's jump at t_n)
                buoy_rhs(t_n, y, HYDRO, body, bp, env, attach, tt, tf, ws, f0)
                fhist[0, :] = f0
                taken = 0
            elif scheme == ABM4 and n_legs > 0:
                # every other profile has a kink at t_n (its slope changes from step to step):
                # a multistep history across it made ABM4 second order in the sub-step;
                # restarted at t_n, as the thesis integrates the buoy over each step (3.7), it
                # is third order with the Heun start (docs/theory/coupling.md). A buoy without
                # legs has no profile and keeps its history, as the buoy's own loop does.
                taken = 0
            ps, bb, status = _integrate_buoy(y, t_n, dt, n_sub, scheme, rk4_start, btol, bmax,
                                             floor, body, bp, env, attach, tt, tf, ws, f0,
                                             fhist, taken, tmp, f1, stages, out)
            passes += ps
            bbad = bb
            if status != ST_OK:
                counters[K_STATUS] = status
                kind = EV_BUOY_SINGULAR if status == ST_SINGULAR else EV_BUOY_NONFINITE
                _event(log, counters, t1, -1, kind, 0.0)
                break
            # 5. legs at t1 with the buoy's attachment points
            for c in range(3):
                rx[c] = y[I_R + c]
            solve_legs(legs, n_legs, leg_att, anchors, env, attach, rx, y[I_P:I_P + 4], t1,
                       dt, alpha, tol, max_iter, False, fnew, lit, lres, lst, val0, val1, kleg,
                       False)
            err_f = 0.0
            for i in range(n_legs):
                fm = math.sqrt(fnew[i, 0] ** 2 + fnew[i, 1] ** 2 + fnew[i, 2] ** 2)
                sc = max(fm, ffloor)
                for c in range(3):
                    err_f = max(err_f, abs(fnew[i, c] - fprev[i, c]) / sc)
            err_y = relative_change(y, y_old, floor)
            y_old[:] = y
            err = max(err_f, err_y)
            if err < ctol or k == cmax:
                fprev[:, :] = fnew
                break
            if tangent:
                # Newton-like update: the forces at the pose just solved, the correction
                # carries their change with the pose
                fprev[:, :] = fnew
                p_sol[:] = y[I_P:I_P + 4]
                _set_path(ws, attach, y_save, rx, p_sol, t_n, dt, True)
            else:
                omega = aitken_update(fprev, fnew, rprev, omega, k == 1, n_legs)
        if counters[K_STATUS] != ST_OK:
            break
        line_failed = False
        for i in range(n_legs):
            # a damped (alpha = 1) or lumped-mass fallback step converged: not a failure
            if not line_step_ok(lst[i]):
                line_failed = True
        if not (err < ctol) or line_failed:
            # a step whose buoy-line iteration or any line solve failed is not converged
            counters[K_NBAD] += 1
        if not (err < ctol):
            _event(log, counters, t1, -1, EV_COUPLING, err)
        if bbad > 0:
            _event(log, counters, t1, -1, EV_BUOY_CORRECTOR,
                   float(bbad))
        # accept: legs' previous level is t_n, force history shifts
        for i in range(n_legs):
            state, bk = legs[i].state, legs[i].backup
            state.yprev[:, :] = bk.ynode
            for c in range(3):
                fbuoy[0, i, c] = fbuoy[1, i, c]
                fbuoy[1, i, c] = fprev[i, c]
                fbuoy[2, i, c] = fprev[i, c]
            log_leg_step(log, counters, t1, legs, i, lst[i], lres[i], slack)
        # derivative and accelerations at t1 with the accepted forces
        ws.control[2] = 0.0  # the accepted forces at t1, no correction
        tt1[0] = t1
        tf1[:, :, :] = 0.0
        for i in range(n_legs):
            for c in range(3):
                tf1[0, leg_att[i], c] += fprev[i, c]
        buoy_rhs(t1, y, HYDRO, body, bp, env, attach, tt1, tf1, ws, f0)
        fhist[0, :] = f0
        acc[:] = ws.acc
        counters[K_TAKEN] = taken0 + n_sub
        counters[K_STEP] = step + 1
        _record(row, t1, y, acc, env, legs, n_legs, rows)
        rows.cit[row] = k
        rows.cerr[row] = err
        rows.bit[row] = passes
        rows.bbad[row] = bbad
        for i in range(n_legs):
            rows.lit[row, i] = lit[i]
            rows.lres[row, i] = lres[i]
            rows.lst[row, i] = lst[i]
        row += 1
        if shp_every > 0 and (step + 1) % shp_every == 0 and srow < shapes.time.shape[0]:
            _store_shapes(srow, t1, legs, n_legs, shapes)
            srow += 1
    return row, srow
