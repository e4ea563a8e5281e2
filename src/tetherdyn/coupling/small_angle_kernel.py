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

with :math:`\\mathcal M` the mass plus added-mass matrix about G (A.3), given in body axes and
turned to global axes with the attitude of theta (a spin about the body axis, then the tilt:
:func:`tetherdyn.kinematics.orientation.from_small_angle`), :math:`F_{ext}` weight, buoyancy with
its righting moment, Froude-Krylov and fluid inertia, drag, concentrated and wind loads
(:func:`tetherdyn.buoy.loads.total_loads_into`),
and :math:`T_j(L)` the end tension of leg j solved by :func:`tetherdyn.cable.step.line_step`
with the attachment point's small-angle position (2.19) as its terminal position.

The equations, the leg solves and the Jacobians are in
:mod:`tetherdyn.coupling.small_angle_equations`.

**Loop of a step (2.7 steps 1-5).** 1 extrapolate :math:`X^{(0)} = X_n + \\Delta t\\dot X_n +
\\tfrac12\\Delta t^2\\ddot X_n` (the legs start from their own extrapolation); 2 integrate every
leg to the buoy at :math:`X^{(k)}`; 3 solve :math:`J\\,\\Delta X = -R`; 4 recombine
:math:`X^{(k+1)} = X^{(k)} + \\lambda\\Delta X` (:math:`\\lambda \\le \\lambda_{max}` halved up to
:data:`MAX_HALVINGS` times until the scaled residual decreases or is below ``ctol``: at the
lines' own noise floor, set by their tolerance, a decrease cannot be demanded); 5 converged
when the scaled residual (forces / F_ref, moments / (F_ref r_w)) and the scaled change
(|dx| / r_w, |d theta| [rad]) are both below ``ctol``. ``jac_every`` 0: Jacobian at the
first iteration of the step only (chord Newton; refreshed if the line search fails), 1: at
every iteration, 2: kept from step to step while steps converge in at most
:data:`REUSE_MAX_ITER` iterations (refreshed otherwise, and when the line search fails).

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
from tetherdyn.buoy.rigid_body import solve6_inplace
from tetherdyn.cable.events import (
    EV_BUOY_NONFINITE,
    EV_COUPLING,
    EV_RETRIED,
    EV_RUNAWAY,
    EV_SLACK_START,
    ST_NONFINITE,
    ST_OK,
    ST_RUNAWAY,
    line_step_ok,
)
from tetherdyn.cable.rhs import copy_history
from tetherdyn.coupling.kernel import _event, _min_tension, _store_shapes, log_leg_step
from tetherdyn.coupling.records import K_JACOK, K_NBAD, K_NRETRY, K_STATUS, K_STEP
from tetherdyn.coupling.small_angle_equations import (
    FD_MAXIT,
    FD_REL,
    FD_TOL,
    JAC_ANALYTIC,
    JAC_FD,
    attachment_point,
    buoy_terms,
    jacobian,
    make_workspace,
    make_workspace_jit,
    newmark,
    residual,
)
from tetherdyn.waves.field import elevation

__all__ = ["FD_MAXIT", "FD_REL", "FD_TOL", "JAC_ANALYTIC", "JAC_FD", "attachment_point",
           "buoy_terms", "jacobian", "make_workspace", "residual", "run_block_small_angle"]

# ctrl_f indices
SF_DT, SF_ALPHA, SF_TOL, SF_CTOL, SF_FREF, SF_SIZE, SF_LAM = 0, 1, 2, 3, 4, 5, 6
#: ctrl_f[SF_ROTMAX]: rotation magnitude |theta| [rad] beyond which the run stops (runaway).
SF_ROTMAX = 7
N_SF = 8
# ctrl_i indices
SI_MAXIT, SI_CMAXIT, SI_JAC, SI_JEVERY, SI_RETRY = 0, 1, 2, 3, 4
N_SI = 8
# counters (carried): the K_* slots of tetherdyn.coupling.records; run status
# (counters[K_STATUS]) and event kinds: tetherdyn.cable.events
#: Step halvings of the Newton line search.
MAX_HALVINGS = 4
#: Iterations of a step up to which a reused Jacobian is kept for the next step.
REUSE_MAX_ITER = 2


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
def _record(row, t, x, v, a, env, legs, n_legs, rows):
    rows.time[row] = t
    for i in range(6):
        rows.x[row, i] = x[i]
        rows.v[row, i] = v[i]
        rows.a[row, i] = a[i]
    rows.eta[row] = elevation(env, x[0], x[1], t)
    for i in range(n_legs):
        ynode = legs[i].state.ynode
        m = ynode.shape[0] - 1
        for c in range(3):
            rows.ten[row, i, 0, c] = ynode[0, 3 + c]
            rows.ten[row, i, 1, c] = ynode[m, 3 + c]


# lint budget: the whole coupled step in one compiled loop (each extra kernel costs compile time)
@njit
def run_block_small_angle(legs, n_legs, leg_att, anchors, bp, body, env, ctrl_f, ctrl_i,  # noqa: C901, PLR0915
                          carried, n_steps, shp_every, rows, shapes, log):
    """Advance the coupled system by up to ``n_steps`` steps (module docstring).

    ``carried``: the :data:`tetherdyn.coupling.records.SmallAngleState` carried between blocks
    (in place): X, X', X'' (6,) at the last accepted time, slack flags, counters (``K_*``) and
    the last Jacobian (reused across steps with ``jac_every`` 2); the legs' states too. Outputs
    go to ``rows`` (:data:`~tetherdyn.coupling.records.SmallAngleRows`), ``shapes`` and ``log``
    as in :func:`tetherdyn.coupling.kernel.run_block`. When ``counters[K_STEP] == 0`` the
    initial state is written first (row 0). Returns the numbers of output rows and of shape rows
    written.
    """
    xs, vs, acs, slack = carried.x, carried.v, carried.a, carried.slack
    counters, jac = carried.counters, carried.jac
    dt, alpha, tol = ctrl_f[SF_DT], ctrl_f[SF_ALPHA], ctrl_f[SF_TOL]
    ctol, fref, size, lam_max = ctrl_f[SF_CTOL], ctrl_f[SF_FREF], ctrl_f[SF_SIZE], ctrl_f[SF_LAM]
    rot_max = ctrl_f[SF_ROTMAX]
    max_iter, cmax, jmode = ctrl_i[SI_MAXIT], ctrl_i[SI_CMAXIT], ctrl_i[SI_JAC]
    jevery, allow_retry = ctrl_i[SI_JEVERY], ctrl_i[SI_RETRY] != 0
    attach = bp.attach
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
        _record(0, 0.0, xs, vs, acs, env, legs, n_legs, rows)
        rows.cit[0], rows.cerr[0], rows.jev[0], rows.retry[0] = 0, 0.0, 0, 0
        for i in range(n_legs):
            rows.lit[0, i], rows.lres[0, i], rows.lst[0, i] = 0, 0.0, 0
            if slack[i] == 1:
                _event(log, counters, 0.0, i, EV_SLACK_START,
                       _min_tension(legs[i].state.ynode))
        if shp_every > 0:
            _store_shapes(0, 0.0, legs, n_legs, shapes)
            srow = 1
        row = 1
    for _ in range(n_steps):
        if counters[K_STATUS] != ST_OK:
            break
        step = counters[K_STEP]
        t1 = (step + 1) * dt
        for i in range(n_legs):
            state, bk = legs[i].state, legs[i].backup
            copy_history(bk.hist, state.hist)
            bk.ynode[:, :] = state.ynode
            bk.yprev[:, :] = state.yprev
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
            every = jevery == 1 or attempt == 1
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
            have_jac = jevery == 2 and attempt == 0 and counters[K_JACOK] == 1
            fresh = False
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
                _event(log, counters, t1, -1, EV_RETRIED,
                       min(err, mk))
        if not math.isfinite(best):
            counters[K_STATUS] = ST_NONFINITE
            _event(log, counters, t1, -1, EV_BUOY_NONFINITE, 0.0)
            break
        line_failed = False
        for i in range(n_legs):
            # a damped (alpha = 1) or lumped-mass fallback step converged: not a failure
            if not line_step_ok(lst[i]):
                line_failed = True
        if not conv or line_failed:
            # a step whose Newton iteration or any line solve failed is not converged
            counters[K_NBAD] += 1
        if not conv:
            _event(log, counters, t1, -1, EV_COUPLING, best)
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
            state, bk = legs[i].state, legs[i].backup
            state.yprev[:, :] = bk.ynode
            log_leg_step(log, counters, t1, legs, i, lst[i], lres[i], slack)
        counters[K_JACOK] = 1 if (jevery == 2 and conv and retried == 0
                                  and k_tot <= REUSE_MAX_ITER) else 0
        counters[K_STEP] = step + 1
        _record(row, t1, xs, vs, acs, env, legs, n_legs, rows)
        rows.cit[row] = k_tot
        rows.cerr[row] = err
        rows.jev[row] = n_jac
        rows.retry[row] = retried
        for i in range(n_legs):
            rows.lit[row, i] = lit[i]
            rows.lres[row, i] = lres[i]
            rows.lst[row, i] = lst[i]
        row += 1
        if shp_every > 0 and (step + 1) % shp_every == 0 and srow < shapes.time.shape[0]:
            _store_shapes(srow, t1, legs, n_legs, shapes)
            srow += 1
        theta = math.sqrt(xs[3] ** 2 + xs[4] ** 2 + xs[5] ** 2)
        if theta > rot_max:
            # the linearized rotation has left any range it describes: stop, keep what is done
            counters[K_STATUS] = ST_RUNAWAY
            _event(log, counters, t1, -1, EV_RUNAWAY, theta)
            break
    return row, srow
