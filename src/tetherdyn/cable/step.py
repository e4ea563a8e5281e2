"""One time step of a mooring line, and the compiled time loop of a line run alone (kernels).

The coupling layer advances a line with :func:`line_step` inside its own compiled loop::

    status, iterations, residual = line_step(props, env, state, work, t_new, dt, alpha,
                                             bc0, val0, bc1, val1, tol, max_iter)

* ``props`` -- packed line, :func:`tetherdyn.cable.pack.pack` (built by
  :func:`tetherdyn.cable.simulate.prepare_line`, which also returns ``state`` and ``work``);
* ``env`` -- packed environment (:mod:`tetherdyn.waves.field`);
* ``state`` -- :class:`tetherdyn.cable.state.LineState` ``(hist, ynode, yprev, y)``: Newmark
  history (3 S + 1, 9) [r, v, a at the 2 S collocation points, then at the S + 1 nodes], the
  solution at the S + 1 substep nodes (S + 1, 6) [r (m), T (N)] at the last accepted level
  (updated in place: this is the output state), the one before (for the extrapolated guess) and
  the segment unknowns (M + 1, 6) (scratch);
* ``work`` -- Newton scratch, :class:`tetherdyn.cable.state.NewtonWork`
  (:func:`tetherdyn.cable.shooting.make_work`);
* ``t_new`` [s], ``dt`` [s] > 0, ``alpha`` in [0.5, 1] -- the new time level, step and
  integration control (thesis 2.15; gamma = (1 - alpha)/alpha);
* ``bc0, val0`` / ``bc1, val1`` -- start / terminal condition: code
  :class:`tetherdyn.enums.LineBoundary` (0 position [m]: ``val`` the end position at t_new;
  1 force [N]: ``val`` the external force applied to the line end) and a float64 (3,) array;
* ``tol`` -- scaled Newton tolerance (relative change and residual, thesis default 1e-3);
  ``max_iter`` -- Newton iteration limit (thesis 50).

Returns the :mod:`tetherdyn.cable.shooting` status (0 converged), the Newton iterations and the
largest scaled residual. The force the line exerts on its attachments is then
``+ynode[0, 3:6]`` at the start and ``-ynode[-1, 3:6]`` at the terminal end.

A step whose Newton fails is first retried from the same start inside a **tension trust
region** (:func:`tetherdyn.cable.shooting.tension_trust`: no node's tension may fall below half
its current value in one iteration). It is the same equation, so a step that converges there
is an ordinary converged step (status 0). Why: on a chain resting on the seabed the full Newton
step can take the tension near the touchdown to under a tenth of its value, where the layout's
substeps no longer resolve the foundation and the stage equations have no solution (a leg of
the bundled three-leg example fails there without it:
tests/regression/cable/test_cable_touchdown_robustness.py). The alpha = 1 retry below then
starts from the trust-region attempt's best iterate.

If that fails too, the step is retried once with alpha = 1 for that step only (status
:data:`DAMPED`, event ``damped_step``): backward Euler damps the unresolved high-frequency
response that makes the trapezoidal rule struggle on stiff nonlinear lines at large dt.

Start guess: the linear extrapolation ``2 y^n - y^(n-1)``; unless its scaled residual is
within :data:`GUESS_ACCEPT` times the tolerance, also the previous solution, and whichever has
the lower merit (at large dt the previous solution is sometimes the better guess).

**Failed steps** (no convergence within ``max_iter``, stalled line search, even with the alpha = 1
retry) are next taken by the **lumped-mass fallback** (status :data:`LUMPED`, event ``lumped_step``,
:mod:`tetherdyn.cable.lumped`): the same step, scheme, loads and history on the same substep nodes,
discretized as a chain of tension-only links, which needs no tangent and so goes through slack. Why:
the three-leg example's chains go slack at the touchdown as the fairlead drops fast; there the
shooting fails on any layout, and the quasi-static restarts that handled it jolted the fairlead
tension (docs/examples.md, the three-leg case). A lumped step that fails at the requested scheme is
retried once with alpha = 1 for that step, as the shooting is (still status :data:`LUMPED`): on a
chain lying slack on the seabed its projected Newton can stall at BDF2 (line search cut to nothing,
residual 0.4 at the fairlead link) where backward Euler converges in 116 iterations (the three-leg
example's leg_1 at 447.0 s: tests/regression/cable/test_cable_slack_seabed_step.py). After a
lumped step, a step that starts **slack** (least node tension below the slack threshold
``P_TSLACK``, 1 % of the line's weight) goes to the lumped step first, and to the shooting only if
that fails: on a slack line the shooting's tangent T/|T| is undefined, and its Newton can "converge"
there to spurious tensions (300 N on a freely falling line,
tests/verification/cable/test_cable_lumped_step.py). Only after a lumped step: a line with a free
end under a small force (the hanging-chain test's tip force of 0.1 % of its weight) is "slack" by
that threshold on every step, and the shooting takes it well. Unless the lumped step takes it, the
step is handled by a **quasi-static restart** (status :data:`RESTARTED`, event
``quasi_static_restart``): the line's static equilibrium at the new end positions (drag of the fluid
velocity at t_new on the line at rest), solved from the last accepted shape, becomes the state, at
rest (giving it the velocity of its displacement over the step was tried and failed more often: the
jump from the failed dynamic shape is not a motion). The line's own dynamics are lost at that step,
but its shape and tensions stay physical and finite and the next step starts cleanly; the
alternative, accepting a non-converged iterate, left kinked shapes that no later step could
integrate. If even that fails, the best (lowest-merit, always finite) iterate is accepted and the
history advanced from it; the caller records an event. Halving the step is not attempted: a smaller
step makes the spatial problem stiffer (lambda ~ 1/(alpha dt)), which the fixed layout cannot
follow. If even the start guess cannot be evaluated (non-finite), the line keeps its previous shape
and its velocities and accelerations are set to zero (event NON_FINITE).
"""

from __future__ import annotations

import math

import numpy as np

from tetherdyn._jit import njit
from tetherdyn.cable.banded import band_apply, band_factor
from tetherdyn.cable.ends import end_condition
from tetherdyn.cable.events import (
    DAMPED,
    EV_LINE_NO_CONV,
    EV_SLACK_END,
    EV_SLACK_START,
    LUMPED,
    NON_FINITE,
    RESTARTED,
    line_event,
)
from tetherdyn.cable.lumped import lumped_step
from tetherdyn.cable.rhs import (
    BED_NODAL,
    H_EPSD,
    H_RM,
    I_BED,
    I_SCHEME,
    P_LREF,
    P_TREF,
    P_TSLACK,
    set_predictors,
)
from tetherdyn.cable.shooting import (
    TENSION_TRUST,
    assemble,
    flip_contact_modes,
    project_contact,
    record_nodes,
    set_contact_modes,
    set_support,
    solve_bvp,
)
from tetherdyn.cable.shooting import _maxabs as max_abs

#: The start guess takes the extrapolation without evaluating the previous solution when the
#: extrapolation's largest scaled residual is at most this many times the Newton tolerance [-]:
#: it is then in the Newton's quadratic basin, where the other guess could save one iteration at
#: most, and its evaluation costs about one (docs/theory/cable.md sec. 12).
GUESS_ACCEPT = 10.0

#: Newton iteration limit of the quasi-static restart.
RESTART_MAX_ITER = 100
#: Nodal seabed contact: contact-state updates of a step before it is solved with the
#: unilateral law itself (:func:`_settle_contact`).
MAX_CONTACT_PASSES = 6


@njit
def _fix_bcs(y, bc0, val0, bc1, val1):
    m = y.shape[0] - 1
    for i in range(3):
        if bc0 == 0:
            y[0, i] = val0[i]
        else:
            y[0, 3 + i] = -val0[i]
        if bc1 == 0:
            y[m, i] = val1[i]
        else:
            y[m, 3 + i] = val1[i]


@njit
def step_constants(scheme, dt, alpha):
    """``(tau, gamma)`` of a time step: alpha dt and (1 - alpha)/alpha for the Newmark-like
    relations (scheme 0, thesis 2.15), 2 dt / 3 and 0 for BDF2 (scheme 1)."""
    if scheme == 1:
        return 2.0 * dt / 3.0, 0.0
    return alpha * dt, (1.0 - alpha) / alpha


@njit
def _start_guess(props, env, hist, adt, gam, t_new, bc0, val0, bc1, val1, ynode, yprev, y, work,
                 tol):
    """Start guess of a step into y: the linear extrapolation ``2 y^n - y^(n-1)``, or the
    previous solution if the extrapolation's largest scaled residual exceeds
    :data:`GUESS_ACCEPT` ``tol`` and the previous solution's merit is lower.

    What is left behind is the evaluation of the guess chosen: its residual in ``work.resid``, its
    stage slopes and substep states in ``work``, so that the Newton starts from it (``reuse`` 2
    of :func:`~tetherdyn.cable.shooting.solve_bvp`) and its first Jacobian starts its stage
    equations solved. The extrapolation's slopes and states wait in ``work.step_slopes`` (the step's
    start slopes, which :func:`line_step` sets after this) and ``work.node_base`` (which
    ``solve_bvp`` sets before use) while the previous solution is evaluated."""
    seg = props.seg
    m = y.shape[0] - 1
    n = 6 * (m + 1)
    f, ft, a, yt = work.resid, work.resid_trial, work.band, work.y_trial
    slopes, kept = work.slopes, work.step_slopes
    node_in, node_kept = work.node_in, work.node_base
    for j in range(m + 1):
        k = seg[j]
        for c in range(6):
            y[j, c] = 2.0 * ynode[k, c] - yprev[k, c]
            yt[j, c] = ynode[k, c]
    _fix_bcs(y, bc0, val0, bc1, val1)
    _fix_bcs(yt, bc0, val0, bc1, val1)
    if props.ip[I_BED] == BED_NODAL:
        project_contact(props.rp, yt, y)  # no node extrapolated deep into the seabed
    m1 = assemble(props, env, hist, 1, adt, gam, t_new, bc0, val0, bc1, val1, y, f, a, False,
                  work)
    if math.isfinite(m1) and max_abs(f, n) <= GUESS_ACCEPT * tol:
        return
    kept[:, :] = slopes
    node_kept[:, :] = node_in
    m2 = assemble(props, env, hist, 1, adt, gam, t_new, bc0, val0, bc1, val1, yt, ft, a, False,
                  work)
    if m1 <= m2:
        slopes[:, :] = kept
        node_in[:, :] = node_kept
        return
    for i in range(n):
        f[i] = ft[i]
    for j in range(m + 1):
        for c in range(6):
            y[j, c] = yt[j, c]


@njit
def _lumped_with(props, env, state, work, t_new, adt, gam, scheme, bc0, val0, bc1, val1, tol):
    """:func:`~tetherdyn.cable.lumped.lumped_step` with the predictors of the time constants
    ``(adt, gam)`` and ``scheme`` set first; returns its ``(ok, iterations, residual)``."""
    set_predictors(state.hist, adt, gam, scheme)
    return lumped_step(props, env, state, work, t_new, adt, gam, bc0, val0, bc1, val1, tol)


@njit
def _settle_contact(props, env, hist, adt, gam, t_new, bc0, val0, bc1, val1, y, work,
                    tol, max_iter, res):
    """Update the nodal contact states after a converged step until they are consistent
    (:func:`~tetherdyn.cable.shooting.flip_contact_modes`), re-solving the step from its
    solution after each change; after :data:`MAX_CONTACT_PASSES` changes the step is solved
    once more with the unilateral law itself (contact modes 0) from where it stands. Returns
    ``(status, iterations, residual)``."""
    its = 0
    for _ in range(MAX_CONTACT_PASSES):
        if flip_contact_modes(props, env, hist, 1, adt, gam, t_new, y, work) == 0:
            return 0, its, res
        st, it1, res = solve_bvp(props, env, hist, 1, adt, gam, t_new, bc0, val0, bc1, val1, y,
                                 work, tol, max_iter, 0.0, 1)
        its += it1
        if st != 0:
            return st, its, res
    work.contact_mode[:] = 0
    st, it1, res = solve_bvp(props, env, hist, 1, adt, gam, t_new, bc0, val0, bc1, val1, y,
                             work, tol, max_iter, 0.0, 0)
    return st, its + it1, res


@njit
def line_step(props, env, state, work, t_new, dt, alpha, bc0, val0, bc1, val1, tol, max_iter):
    """Advance one line by one time step (see the module docstring for the arguments)."""
    hist, ynode, yprev, y = state.hist, state.ynode, state.yprev, state.y
    seg = props.seg
    m = y.shape[0] - 1
    scheme = props.ip[I_SCHEME]
    adt, gam = step_constants(scheme, dt, alpha)
    set_predictors(hist, adt, gam, scheme)
    its = 0
    flag = work.lumped.flag
    slack = flag[0] > 0.0 and _min_tension(ynode, props.sub_s)[0] < props.rp[P_TSLACK]
    flag[0] = 0.0
    if slack:
        # still slack after a lumped step: the direct method has no tangent where T = 0 (its
        # shooting can even converge there to spurious tensions), the lumped chain takes it
        ok, its, res = lumped_step(props, env, state, work, t_new, adt, gam, bc0, val0, bc1,
                                   val1, tol)
        if ok:
            return LUMPED, its, res
    slopes, y_start, slopes_start = work.slopes, work.step_guess, work.step_slopes
    nodal = props.ip[I_BED] == BED_NODAL
    if nodal:
        set_contact_modes(props, ynode, yprev, work.contact_mode)
        set_support(props, hist, _last_level(hist, work.node_scratch), work.contact_mode, 1)
    _start_guess(props, env, hist, adt, gam, t_new, bc0, val0, bc1, val1, ynode, yprev, y, work,
                 tol)
    y_start[:, :] = y
    slopes_start[:, :] = slopes
    status, its0, res = solve_bvp(props, env, hist, 1, adt, gam, t_new, bc0, val0, bc1, val1,
                                  y, work, tol, max_iter, 0.0, 2)
    its += its0
    if nodal and status == 0:
        status, its_c, res = _settle_contact(props, env, hist, adt, gam, t_new, bc0, val0,
                                             bc1, val1, y, work, tol, max_iter, res)
        its += its_c
    if status != 0:
        # retry from the same start (guess and stage slopes) inside the tension trust region
        y[:, :] = y_start
        slopes[:, :] = slopes_start
        status, its1, res = solve_bvp(props, env, hist, 1, adt, gam, t_new, bc0, val0, bc1,
                                      val1, y, work, tol, max_iter, TENSION_TRUST, 0)
        its += its1
    if status != 0 and (alpha < 1.0 or scheme == 1):
        # retry this one step with alpha = 1 (backward Euler: strongly damped), from the best
        # iterate; the history is untouched until the commit below
        adt = dt
        gam = 0.0
        set_predictors(hist, adt, gam, 0)
        st2, its2, res2 = solve_bvp(props, env, hist, 1, adt, gam, t_new, bc0, val0, bc1, val1,
                                    y, work, tol, max_iter, 0.0, 0)
        its += its2
        if st2 == 0:
            status = DAMPED
            res = res2
        elif st2 != NON_FINITE:
            res = res2
    if status != 0 and status != DAMPED and not slack:
        # the same step as a lumped-mass chain of tension-only links, at the requested scheme
        adt, gam = step_constants(scheme, dt, alpha)
        ok, its4, res4 = _lumped_with(props, env, state, work, t_new, adt, gam, scheme, bc0,
                                      val0, bc1, val1, tol)
        its += its4
        if ok:
            return LUMPED, its, res4
    if status != 0 and status != DAMPED and (alpha < 1.0 or scheme == 1):
        # the lumped step once more with alpha = 1 for this step, as the shooting was
        ok, its5, res5 = _lumped_with(props, env, state, work, t_new, dt, 0.0, 0, bc0, val0,
                                      bc1, val1, tol)
        its += its5
        if ok:
            return LUMPED, its, res5
        adt, gam = step_constants(scheme, dt, alpha)
        set_predictors(hist, adt, gam, scheme)
    if status != 0 and status != DAMPED:
        # quasi-static restart: the equilibrium at the new end positions (fluid velocity at
        # t_new for the drag), from the last accepted shape; the line is then at rest there
        work.contact_mode[:] = 0
        for j in range(m + 1):
            k = seg[j]
            for c in range(6):
                y[j, c] = ynode[k, c]
        _fix_bcs(y, bc0, val0, bc1, val1)
        st3, its3, res3 = solve_bvp(props, env, hist, 0, adt, gam, t_new, bc0, val0, bc1, val1,
                                    y, work, tol, RESTART_MAX_ITER, 0.0, 0)
        its += its3
        if st3 == 0:
            record_nodes(props, env, hist, 0, adt, gam, t_new, y, ynode, work, 2)
            for k in range(ynode.shape[0]):
                for c in range(6):
                    yprev[k, c] = ynode[k, c]
            return RESTARTED, its, res3
    if status == NON_FINITE:
        for i in range(hist.shape[0]):
            for c in range(3, 9):
                hist[i, c] = 0.0
            hist[i, H_EPSD] = 0.0
        return status, its, res
    for k in range(ynode.shape[0]):
        for c in range(6):
            yprev[k, c] = ynode[k, c]
    record_nodes(props, env, hist, 1, adt, gam, t_new, y, ynode, work, 1)
    return status, its, res


@njit
def _last_level(hist, out):
    """The substep nodes' positions at the last time level, from the history's node rows
    ``2 S + k``, into ``out`` (S+1, 6) [m]; returns it. Why not ``state.ynode``: a coupled
    buoy-line iteration restarts a step from its last iterate there (the history is restored),
    and a seabed support taken from the iterate would change between the iterations, in steps,
    and the iteration would not converge."""
    ns = out.shape[0] - 1
    for k in range(ns + 1):
        for c in range(3):
            out[k, c] = hist[2 * ns + k, c]
    return out


@njit
def _swap_last_level(hist):
    """Swap every point's committed position ``hist[:, 0:3]`` with the level before it
    (``H_RM``): after a committed step, the nodal contact's damping share
    (:func:`~tetherdyn.cable.rhs.last_damping_share`) reads the last time level's position
    there, and :func:`end_stiffness` must assemble the equations the step was solved with."""
    for e in range(hist.shape[0]):
        for c in range(3):
            x = hist[e, c]
            hist[e, c] = hist[e, H_RM + c]
            hist[e, H_RM + c] = x


@njit
def end_stiffness(props, env, state, work, t_new, dt, alpha, status, bc0, val0, bc1, val1,
                  kout):
    """Step stiffness of the terminal end after :func:`line_step`: kout (3, 3) [N/m].

    ``kout[i, j]`` = :math:`\\partial F_i/\\partial x_j`, the change of the force the line
    exerts on its terminal attachment, :math:`\\mathbf F = -\\mathbf T(L)`, with the
    terminal position :math:`\\mathbf x` at t_new, the history at t_n fixed: the discrete
    dynamic stiffness of this time step (elastic, geometric, inertial, drag and seabed terms,
    as the step's equations have them). From the implicit-function theorem on the converged
    shooting system :math:`\\mathbf F(\\mathbf Y, \\mathbf x) = 0`:
    :math:`d\\mathbf Y/d\\mathbf x = -\\mathbf A^{-1}\\partial\\mathbf F/\\partial
    \\mathbf x`, one Jacobian assembly and three banded solves. Returns False (kout = 0)
    unless the step converged (status 0 or :data:`DAMPED`) with a position end condition at
    the terminal end.
    """
    for i in range(3):
        for j in range(3):
            kout[i, j] = 0.0
    if bc1 != 0 or not (status == 0 or status == DAMPED):
        return False
    hist, y = state.hist, state.y
    if status == DAMPED:
        adt, gam = dt, 0.0  # the retry's predictors (alpha = 1) are in hist
    else:
        adt, gam = step_constants(props.ip[I_SCHEME], dt, alpha)
    a, f, key = work.band, work.resid, work.jac_key
    key[0] = 0.0
    nodal = props.ip[I_BED] == BED_NODAL
    if nodal:
        _swap_last_level(hist)
    merit = assemble(props, env, hist, 1, adt, gam, t_new, bc0, val0, bc1, val1, y, f, a, True,
                     work)
    if nodal:
        _swap_last_level(hist)
    if not math.isfinite(merit):
        return False
    rp = props.rp
    lref, tref = rp[P_LREF], rp[P_TREF]
    m = y.shape[0] - 1
    n = 6 * (m + 1)
    rhs = work.dz  # the Newton correction's scratch, free once the step is done
    if not band_factor(a, work.band_pivots, n):
        return False
    # the factors at the converged step: the next step's first chord (solve_bvp's reuse)
    key[0], key[1], key[2], key[3] = 1.0, adt, gam, 1.0
    for j in range(3):
        rhs[:n] = 0.0
        rhs[n - 3 + j] = 1.0 / lref  # -dF/dx_j of the row (Y_M - x)/lref, scaled units
        band_apply(a, work.band_pivots, rhs, n)
        for i in range(3):
            kout[i, j] = -tref * rhs[6 * m + 3 + i]
    return True


@njit
def worst_place(props, env, state, work, t_new, dt, alpha, bc0, val0, bc1, val1):
    """Arc length [m] of the segment end with the largest scaled residual (for events)."""
    hist, y = state.hist, state.y
    sub_s, seg = props.sub_s, props.seg
    f, a = work.resid_trial, work.band
    adt, gam = step_constants(props.ip[I_SCHEME], dt, alpha)
    assemble(props, env, hist, 1, adt, gam, t_new, bc0, val0, bc1, val1, y, f, a, False, work)
    n = 6 * y.shape[0]
    best = -1.0
    row = 0
    for i in range(n):
        if abs(f[i]) > best:
            best = abs(f[i])
            row = i
    if row < 3:
        return sub_s[0]
    j = min((row - 3) // 6 + 1, y.shape[0] - 1)
    return sub_s[seg[j]]


@njit
def _min_tension(ynode, sub_s):
    tmin = math.inf
    smin = 0.0
    for k in range(ynode.shape[0]):
        t = math.sqrt(ynode[k, 3] ** 2 + ynode[k, 4] ** 2 + ynode[k, 5] ** 2)
        if t < tmin:
            tmin = t
            smin = sub_s[k]
    return tmin, smin


@njit
def _store_shape(props, state, io, shape_pos, shape_ten, shape_vel):
    hist, ynode = state.hist, state.ynode
    outn = props.outn
    ns = ynode.shape[0] - 1
    for i in range(outn.shape[0]):
        k = outn[i]
        e = 2 * ns + k
        for c in range(3):
            shape_pos[io, i, c] = ynode[k, c]
            shape_vel[io, i, c] = hist[e, 3 + c]
        shape_ten[io, i] = math.sqrt(ynode[k, 3] ** 2 + ynode[k, 4] ** 2 + ynode[k, 5] ** 2)


@njit
def run_line(props, env, state, work, dt, alpha, n_steps, end0, end1, tol, max_iter, out_every,
             rows, shapes, log):
    """Compiled time loop of one line with prescribed end conditions.

    ``end0`` / ``end1``: :data:`tetherdyn.cable.ends.EndDrive` of the start and terminal ends.
    Row 0 of every output is the initial state (t = 0); row n holds t = n dt: the end tensions,
    Newton iterations, residual and status (:class:`tetherdyn.enums.LineStatus`) go to ``rows``
    (:data:`tetherdyn.cable.state.LineRows`), the shapes every ``out_every`` steps to
    ``shapes`` (:data:`tetherdyn.cable.state.LineShapes`). Events (time [s], arc length [m],
    kind a :class:`tetherdyn.enums.Event` code, value: residual for a failed step, tension [N]
    for slack) go to ``log`` (:data:`tetherdyn.cable.state.LineEvents`); returns the number of
    events (possibly larger than their capacity, which then holds the first ones).
    """
    t_start, t_end, iters, resid = rows.t_start, rows.t_end, rows.iters, rows.resid
    status_out = rows.status
    shape_pos, shape_ten, shape_vel = shapes.position, shapes.tension, shapes.velocity
    ev_time, ev_s, ev_kind, ev_value = log.time, log.s, log.kind, log.value
    code0, par0, tab0 = end0.code, end0.par, end0.table
    code1, par1, tab1 = end1.code, end1.par, end1.table
    ynode = state.ynode
    sub_s = props.sub_s
    ns = ynode.shape[0] - 1
    tsl = props.rp[P_TSLACK]
    val0 = np.zeros(3)
    val1 = np.zeros(3)
    n_ev = 0
    cap = ev_time.shape[0]
    tmin, smin = _min_tension(ynode, sub_s)
    slack = tmin < tsl
    if slack:
        ev_time[0], ev_s[0], ev_kind[0], ev_value[0] = 0.0, smin, EV_SLACK_START, tmin
        n_ev = 1
    for c in range(3):
        t_start[0, c] = ynode[0, 3 + c]
        t_end[0, c] = ynode[ns, 3 + c]
    _store_shape(props, state, 0, shape_pos, shape_ten, shape_vel)
    io = 1
    for n in range(1, n_steps + 1):
        t = n * dt
        bc0, x0, y0, z0 = end_condition(code0, par0, tab0, t)
        bc1, x1, y1, z1 = end_condition(code1, par1, tab1, t)
        val0[0], val0[1], val0[2] = x0, y0, z0
        val1[0], val1[1], val1[2] = x1, y1, z1
        st, its, res = line_step(props, env, state, work, t, dt, alpha, bc0, val0, bc1, val1,
                                 tol, max_iter)
        iters[n] = its
        resid[n] = res
        status_out[n] = st
        kind = line_event(st)
        if kind != 0:
            where = math.nan
            if kind == EV_LINE_NO_CONV:
                where = worst_place(props, env, state, work, t, dt, alpha, bc0, val0, bc1,
                                    val1)
            if n_ev < cap:
                ev_time[n_ev], ev_s[n_ev], ev_kind[n_ev], ev_value[n_ev] = t, where, kind, res
            n_ev += 1
        tmin, smin = _min_tension(ynode, sub_s)
        if (not slack) and tmin < tsl:
            slack = True
            if n_ev < cap:
                ev_time[n_ev], ev_s[n_ev], ev_kind[n_ev], ev_value[n_ev] = (t, smin,
                                                                            EV_SLACK_START, tmin)
            n_ev += 1
        elif slack and tmin > 2.0 * tsl:
            slack = False
            if n_ev < cap:
                ev_time[n_ev], ev_s[n_ev], ev_kind[n_ev], ev_value[n_ev] = (t, smin,
                                                                            EV_SLACK_END, tmin)
            n_ev += 1
        for c in range(3):
            t_start[n, c] = ynode[0, 3 + c]
            t_end[n, c] = ynode[ns, 3 + c]
        if n % out_every == 0 and io < shape_pos.shape[0]:
            _store_shape(props, state, io, shape_pos, shape_ten, shape_vel)
            io += 1
    return n_ev
