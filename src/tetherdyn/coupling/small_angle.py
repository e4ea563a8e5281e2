"""Python API of the small-angle coupled formulation (thesis 2.4-2.7, program KBLDYNML).

The buoy's six equations of motion with small rotations, discretized with the line's Newmark
relations (2.31-2.34), are the nonlinear boundary condition at every leg's terminal end, solved
monolithically by Newton on the six buoy unknowns :math:`X = (x_G, \\theta)` with each leg
re-solved at the attachment points' small-angle positions (kernel and equations:
:mod:`tetherdyn.coupling.small_angle_kernel`; derivation: ``docs/theory/small-angle.md``).

:func:`run_small_angle` runs the compiled loop block by block and hands each block to
``on_chunk`` in the same chunk format as the large-angle :func:`tetherdyn.coupling.run_coupled`
(:data:`tetherdyn.coupling.results.CHUNK_KEYS`), so the results layer is shared; it returns a
:class:`~tetherdyn.coupling.simulate.CoupledSummary`. :func:`simulate_small_angle` collects the
chunks into a :class:`~tetherdyn.coupling.results.CoupledRun`. Chunk keys that belong to the
large-angle loop are reused as follows: ``quaternion`` is the attitude of theta the loads use
(:func:`~tetherdyn.kinematics.orientation.from_small_angle`: a spin theta_z about the body axis,
then the tilt; its rotation vector n phi is theta to first order, and equals theta when the
yaw or the tilt is zero), ``omega_body`` and the rotational part of ``acceleration`` are theta'
and theta'' in body axes; ``buoy_corrector_iterations`` holds the number of Jacobian
evaluations of the step and ``buoy_unconverged_substeps`` is 1 if the step was retried with the
damped Newton (0 otherwise).

Multi-leg: any number of legs, several per attachment point; the legs are independent given the
buoy's X, so each Newton evaluation solves them one after the other and the 6x6 system sums
their end stiffnesses (thesis 5.1-5.2 applied to the small-angle loop). Rotations must stay
small (the attachment kinematics are linearized): the run's message warns when |theta| exceeds
:data:`SMALL_ANGLE_LIMIT`.
"""

from __future__ import annotations

import math
import time as _time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tetherdyn.buoy.params import (
    R_MASS,
    BuoyParams,
    pack_buoy,
)
from tetherdyn.buoy.rigid_body import I_P, I_R, I_V, I_W
from tetherdyn.buoy.time_loop import B_ADDED, body_array
from tetherdyn.cable.options import LineSolverOptions
from tetherdyn.coupling import small_angle_kernel as S
from tetherdyn.coupling.checkpoint import Restart, inputs_digest
from tetherdyn.coupling.options import MAX_ROTATION, SmallAngleOptions, options_for
from tetherdyn.coupling.records import (
    K_NBAD,
    K_NRETRY,
    K_STATUS,
    N_K,
    ShapeRows,
    SmallAngleRows,
    SmallAngleState,
    small_angle_rows,
)
from tetherdyn.coupling.results import (
    CoupledRun,
)
from tetherdyn.coupling.runaway import system_bounds
from tetherdyn.coupling.scaffold import (
    CompiledLegs,
    EventLog,
    RunState,
    check_window,
    collect_run,
    compile_legs,
    run_blocks,
    summary_message,
)
from tetherdyn.coupling.simulate import CoupledSummary, _initial_buoy_state, summary_fields
from tetherdyn.coupling.system import CoupledSystem
from tetherdyn.errors import InputError
from tetherdyn.kinematics.euler_parameters import rotate
from tetherdyn.kinematics.orientation import small_angle_attitudes_into, to_small_angle
from tetherdyn.waves.field import G, PackedEnv

__all__ = ["MAX_ROTATION", "SMALL_ANGLE_LIMIT", "run_small_angle",
           "simulate_small_angle", "small_angle_jacobians"]

#: Rotation magnitude [rad] above which the run's message warns (about 17 degrees).
SMALL_ANGLE_LIMIT = 0.3
FIRST_BLOCK = 5
_JAC = {"analytic": S.JAC_ANALYTIC, "finite_difference": S.JAC_FD}
_JEVERY = {"step": 0, "iteration": 1, "reuse": 2}


@dataclass
class _Prepared:
    """Compiled pieces of a small-angle run (internal)."""

    env: PackedEnv
    bp: BuoyParams
    body: NDArray[np.float64]
    attach: NDArray[np.float64]
    legs: CompiledLegs
    x: NDArray[np.float64]
    v: NDArray[np.float64]
    a: NDArray[np.float64]
    slack: NDArray[np.int64]
    initial_residual: NDArray[np.float64]
    fref: float
    size: float


def _prepare(system: CoupledSystem, dt: float, line: LineSolverOptions, initial: Any
             ) -> _Prepared:
    """Pack the buoy, compile the legs at the initial pose, initial X, X', X''."""
    env = system.kernel_env
    bp = pack_buoy(system.buoy).bp
    body = body_array(bp)[:B_ADDED].copy()
    attach = np.ascontiguousarray(bp.attach, dtype=np.float64)
    y = _initial_buoy_state(system, initial)
    x0 = np.zeros(6)
    x0[0:3] = y[I_R:I_R + 3]
    x0[3:6] = to_small_angle(y[I_P:I_P + 4])
    v0 = np.zeros(6)
    v0[0:3] = y[I_V:I_V + 3]
    v0[3:6] = rotate(y[I_P:I_P + 4], y[I_W], y[I_W + 1], y[I_W + 2])
    pts = np.array([S.attachment_point(x0, attach, lg.attachment) for lg in system.legs])
    cl = compile_legs(system, env, pts.reshape(-1, 3), dt, line)
    n_legs = cl.n_legs
    # initial accelerations from the equations of motion at t = 0
    ws = S.make_workspace(n_legs)
    S.buoy_terms(bp, body, env, x0, v0, 0.0, ws)
    rhs = np.array(ws.loads, copy=True)
    forces = cl.buoy_forces()
    fmax = 0.0
    for i in range(n_legs):
        f = forces[i]
        fmax = max(fmax, float(np.linalg.norm(f)))
        arm = np.array(S.attachment_point(x0, attach, cl.attachment[i])) - x0[0:3]
        rhs[0:3] += f
        rhs[3:6] += np.cross(arm, f)
    mt = np.array(ws.mass, copy=True)
    try:
        a0 = np.linalg.solve(mt, rhs)
    except np.linalg.LinAlgError:
        raise InputError("system.buoy", "mass matrix",
                         "a regular mass + added-mass matrix") from None
    gval = float(env.rpar[G])
    fref = max(float(bp.rpar[R_MASS]) * gval, fmax)
    return _Prepared(env=env, bp=bp, body=body, attach=attach, legs=cl, x=x0, v=v0, a=a0,
                     slack=cl.slack_flags(), initial_residual=rhs, fref=fref,
                     size=float(system.buoy.shape.max_radius))


def small_angle_jacobians(system: CoupledSystem, dt: float, *, alpha: float = 0.5,
                          initial: Any = None, tol: float = 1e-3, max_iter: int = 50,
                          offset: ArrayLike | None = None) -> tuple[NDArray[np.float64], ...]:
    """Both Jacobians dR/dX of the first step's buoy residual, at the predictor plus ``offset``.

    Parameters
    ----------
    system : CoupledSystem
    dt : float
        Time step [s].
    alpha : float, optional
        Integration control (2.15).
    initial : optional
        Initial state as in :func:`simulate_small_angle`.
    tol, max_iter : optional
        Line tolerance and iteration limit.
    offset : array_like (6,) or None
        Added to the predicted X = (x_G [m], theta [rad]) before evaluating.

    Returns
    -------
    (J_analytic, J_fd, R) : (6, 6), (6, 6), (6,) arrays
        [N/m, N/rad, N m/m, N m/rad]; R the residual [N, N m] there.
    """
    p = _prepare(system, dt, LineSolverOptions(alpha=alpha, tol=tol, max_iter=max_iter),
                 initial)
    cl = p.legs
    n = max(cl.n_legs, 1)
    for i in range(cl.n_legs):
        st, bk = cl.items[i].state, cl.items[i].backup
        bk.hist[:, :] = st.hist
        bk.ynode[:, :] = st.ynode
        bk.yprev[:, :] = st.yprev
    x = p.x + dt * p.v + 0.5 * dt * dt * p.a
    if offset is not None:
        x = x + np.asarray(offset, dtype=np.float64)
    ws = S.make_workspace(cl.n_legs)
    force = np.zeros((n, 3))
    lit = np.zeros(n, dtype=np.int64)
    lres = np.zeros(n)
    lst = np.zeros(n, dtype=np.int64)
    r = np.zeros(6)
    S.residual(cl.legs, cl.n_legs, cl.attachment, cl.anchors, p.bp, p.body, p.env, p.attach, x, p.x,
               p.v, p.a, dt, dt, alpha, tol, max_iter, True, p.fref, p.size, ws, force, lit,
               lres, lst, r)
    out = []
    for mode in (S.JAC_ANALYTIC, S.JAC_FD):
        jac = np.zeros((6, 6))
        S.jacobian(cl.legs, cl.n_legs, cl.attachment, cl.anchors, p.bp, p.body, p.env, p.attach, x,
                   p.x, p.v, p.a, dt, dt, alpha, max_iter, p.fref, p.size, mode, ws, force,
                   lit, jac)
        out.append(jac)
    return out[0], out[1], r



def _to_chunk(out: SmallAngleRows, m: int, n_legs: int) -> dict:
    q = np.empty((m, 4))
    small_angle_attitudes_into(np.ascontiguousarray(out.x[:m, 3:6]), q)
    e0, e = q[:, 0:1], q[:, 1:4]

    def to_body(w: NDArray[np.float64]) -> NDArray[np.float64]:
        # A^T w = w - 2 e0 (e x w) + 2 e x (e x w) for the unit quaternion (e0, e)
        c = np.cross(e, w)
        return w - 2.0 * e0 * c + 2.0 * np.cross(e, c)

    acc = np.empty((m, 6))
    acc[:, 0:3] = out.a[:m, 0:3]
    acc[:, 3:6] = to_body(out.a[:m, 3:6])
    return {
        "time": out.time[:m].copy(), "position": out.x[:m, 0:3].copy(), "quaternion": q,
        "velocity": out.v[:m, 0:3].copy(), "omega_body": to_body(out.v[:m, 3:6]),
        "acceleration": acc, "wave_elevation": out.eta[:m].copy(),
        "tension": out.ten[:m, :n_legs].copy(), "coupling_iterations": out.cit[:m].copy(),
        "coupling_error": out.cerr[:m].copy(),
        "buoy_corrector_iterations": out.jev[:m].copy(),
        "buoy_unconverged_substeps": out.retry[:m].copy(),
        "line_iterations": out.lit[:m, :n_legs].copy(),
        "line_residual": out.lres[:m, :n_legs].copy(),
        "line_status": out.lst[:m, :n_legs].copy(),
    }


def _options(options: SmallAngleOptions | None) -> SmallAngleOptions:
    return options_for(options, SmallAngleOptions,
                       "the small-angle loop; CoupledOptions are for run_coupled")


def run_small_angle(
    system: CoupledSystem,
    dt: float,
    duration: float,
    options: SmallAngleOptions | None = None,
    *,
    initial: Any = None,
    on_chunk: Callable[[dict], None] | None = None,
    checkpoints: bool = False,
    restart: Restart | None = None,
) -> CoupledSummary:
    """Run the small-angle coupled simulation block by block, handing each block to ``on_chunk``.

    Parameters are those of :func:`simulate_small_angle`; the blocks take about
    ``options.block_seconds`` of wall time each. Chunks have the format of
    :func:`tetherdyn.coupling.run_coupled`, and so have ``checkpoints`` and ``restart``.

    Returns
    -------
    CoupledSummary
    """
    opt = _options(options)
    if not isinstance(system, CoupledSystem):
        raise InputError("system", system, "a CoupledSystem")
    check_window(float(dt), float(duration))
    alpha, tol, max_iter = float(opt.alpha), float(opt.tol), opt.max_iter
    coupling_tol, coupling_max_iter = opt.coupling_tolerance, opt.coupling_iterations
    relaxation, max_rotation = float(opt.relaxation), float(opt.max_rotation)
    wall0 = _time.perf_counter()
    p = _prepare(system, float(dt), opt.line, initial)
    cl = p.legs
    n_legs = cl.n_legs
    legs_n = max(n_legs, 1)
    ctrl_f = np.zeros(S.N_SF)
    ctrl_f[S.SF_DT], ctrl_f[S.SF_ALPHA], ctrl_f[S.SF_TOL] = dt, alpha, tol
    ctrl_f[S.SF_CTOL], ctrl_f[S.SF_FREF], ctrl_f[S.SF_SIZE] = coupling_tol, p.fref, p.size
    ctrl_f[S.SF_LAM] = relaxation
    ctrl_f[S.SF_ROTMAX] = max_rotation
    ctrl_i = np.zeros(S.N_SI, dtype=np.int64)
    ctrl_i[S.SI_MAXIT], ctrl_i[S.SI_CMAXIT] = max_iter, coupling_max_iter
    ctrl_i[S.SI_JAC], ctrl_i[S.SI_JEVERY] = _JAC[opt.jacobian], _JEVERY[opt.jacobian_update]
    ctrl_i[S.SI_RETRY] = 1 if opt.retry else 0
    counters = np.zeros(N_K, dtype=np.int64)
    jac = np.zeros((6, 6))
    n_total = int(round(duration / dt))
    shp_every = (1 if opt.shape_interval is None
                 else max(1, int(round(opt.shape_interval / dt))))
    if n_legs == 0:
        shp_every = 0
    settings = {"formulation": "small_angle", "dt": float(dt), "duration": n_total * float(dt),
                "alpha": alpha, "tol": tol, "max_iter": int(max_iter),
                "coupling_tol": coupling_tol,
                "coupling_max_iter": coupling_max_iter, "jacobian": opt.jacobian,
                "jacobian_update": opt.jacobian_update, "relaxation": relaxation,
                "retry": bool(opt.retry), "shape_every": int(shp_every),
                "max_rotation_allowed": float(max_rotation),
                "leg_segments": cl.segments,
                "force_reference": float(p.fref), "length_reference": float(p.size)}
    x, v, a, slack = p.x, p.v, p.a, p.slack
    theta_max = np.array([np.linalg.norm(x[3:6])])  # largest |theta| so far [rad]

    carried = SmallAngleState(x, v, a, slack, counters, jac)
    digest = inputs_digest(p.env, p.bp, p.body, cl.attachment, cl.anchors, ctrl_f, ctrl_i,
                           n_total, shp_every, *(leg.props for leg in cl.items))
    state = RunState.start(carried, cl, digest, opt.kept_events, restart, theta_max=theta_max)

    def step(nb: int, n_rows: int, shapes: ShapeRows, log: EventLog) -> tuple[int, int, dict]:
        rows = small_angle_rows(n_rows, legs_n)
        nrow, nsrow = S.run_block_small_angle(cl.legs, n_legs, cl.attachment, cl.anchors, p.bp,
                                              p.body, p.env, ctrl_f, ctrl_i, carried, nb,
                                              shp_every, rows, shapes, log.arrays)
        m = int(nrow)
        if m:
            theta_max[0] = max(theta_max[0], np.max(np.linalg.norm(rows.x[:m, 3:6], axis=1)))
        return m, int(nsrow), _to_chunk(rows, m, n_legs)

    runaway = system_bounds(system, opt.runaway_margin, p.env, p.x[0:3], p.v[0:3], p.v[3:6],
                            p.initial_residual)
    loop = state.loop(n_total, counters, cl, system.leg_names, shp_every,
                      float(opt.block_seconds), checkpoints, runaway)
    done = run_blocks(step, loop, on_chunk)
    tally = state.tally
    status = int(counters[K_STATUS])
    n_bad = int(counters[K_NBAD])
    n_retry = int(counters[K_NRETRY])
    msg = summary_message(status, done, dt, n_bad, tally, "buoy Newton iteration", n_retry)
    theta_peak = float(theta_max[0])
    if theta_peak > SMALL_ANGLE_LIMIT:
        msg += (f"; rotation reached {math.degrees(theta_peak):.3g} deg: beyond the small-angle "
                "range, use formulation large_angle")
    settings["n_retried"] = n_retry
    settings["max_rotation"] = theta_peak
    return CoupledSummary(
        n_steps=done, **summary_fields(tally), n_unconverged=n_bad, n_retried=n_retry,
        status=status, message=msg, initial_residual=p.initial_residual, shape_s=cl.shape_s,
        shape_n_points=cl.n_points, leg_names=system.leg_names, settings=settings,
        wall_time=_time.perf_counter() - wall0)


def simulate_small_angle(
    system: CoupledSystem,
    dt: float,
    duration: float,
    options: SmallAngleOptions | None = None,
    *,
    initial: Any = None,
    on_chunk: Callable[[dict], None] | None = None,
) -> CoupledRun:
    """Simulate a moored buoy with the small-angle coupled formulation (thesis 2.4-2.7).

    Parameters
    ----------
    system : CoupledSystem
        Buoy, legs, sea and seabed.
    dt : float
        Time step of buoy and lines [s] (no sub-steps: one Newmark step for both).
    duration : float
        Simulated time [s]; ``round(duration / dt)`` steps.
    options : SmallAngleOptions or None, optional
        Solver controls (:class:`~tetherdyn.coupling.options.SmallAngleOptions`: integration
        control, line and buoy Newton tolerances and limits, Jacobian and its updates,
        relaxation, retry, runaway bound, shape interval, block size, the legs' layout);
        default ``SmallAngleOptions()``.
    initial : array_like (13,) or object with ``buoy_state``, optional
        Initial buoy state (r, p, v, omega'); p is split into the spin and the tilt of theta
        (:func:`~tetherdyn.kinematics.orientation.to_small_angle`).
    on_chunk : callable or None, optional
        Called with each block's arrays (:func:`tetherdyn.coupling.run_coupled` format).

    Returns
    -------
    CoupledRun
        Same content as the large-angle :func:`tetherdyn.coupling.simulate_coupled`.
    """
    return collect_run(run_small_angle, system, dt, duration, options, initial, on_chunk)
