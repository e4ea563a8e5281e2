"""Python API of the coupled buoy-mooring simulation: :func:`run_coupled`, :func:`simulate_coupled`.

The time loop is compiled (:func:`tetherdyn.coupling.kernel.run_block`); this module validates
inputs, compiles the legs for the cable step (:func:`tetherdyn.cable.simulate.prepare_line`)
and the buoy (:func:`tetherdyn.buoy.params.pack_buoy`), and calls the kernel for blocks of
steps, each sized to take about ``block_seconds`` of wall time
(:class:`~tetherdyn.coupling.options.CoupledOptions`), handing every block's outputs to
``on_chunk`` so a results writer can store them as the run goes. The kernel's state (buoy state,
ABM4 history, the legs' Newmark histories, the tension history of the interpolation) lives in
arrays carried between calls, so blocking does not change the result.

Initial state: the buoy at rest in the pose given by ``initial`` (a 13-state, or an object with
``buoy_state`` such as :func:`tetherdyn.statics.solve_equilibrium`'s result) or, by default, the
pose in the BuoySpec; every leg starts in its own static equilibrium between its anchor and
that attachment point. Only the pose from the coupled static solver is an equilibrium of the
whole system; the net load on the buoy at t = 0 is reported as ``initial_residual``.
"""

from __future__ import annotations

import math
import time as _time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from tetherdyn.buoy import time_loop as tl
from tetherdyn.buoy.params import (
    R_MASS,
    pack_buoy,
)
from tetherdyn.buoy.rigid_body import I_P, I_R, I_V, I_W, N_STATE
from tetherdyn.coupling import kernel as K
from tetherdyn.coupling.checkpoint import Restart, inputs_digest
from tetherdyn.coupling.event_tally import EventTally
from tetherdyn.coupling.options import FORCE_INTERPOLATIONS, CoupledOptions, options_for
from tetherdyn.coupling.records import (
    K_NBAD,
    K_STATUS,
    N_K,
    CoupledRows,
    CoupledState,
    ShapeRows,
    coupled_rows,
)
from tetherdyn.coupling.results import (
    CoupledEvent,
    CoupledRun,
)
from tetherdyn.coupling.runaway import system_bounds
from tetherdyn.coupling.scaffold import (
    EventLog,
    RunState,
    check_window,
    collect_run,
    compile_legs,
    run_blocks,
    summary_message,
)
from tetherdyn.coupling.system import CoupledSystem
from tetherdyn.errors import InputError
from tetherdyn.integrate.schemes import scheme_code
from tetherdyn.waves.field import RHO, G

__all__ = ["FORCE_INTERPOLATIONS", "CoupledSummary", "run_coupled", "simulate_coupled"]

@dataclass
class CoupledSummary:
    """What :func:`run_coupled` returns besides the chunks: status, events, metadata.

    Attributes
    ----------
    n_steps : int
        Cable steps completed.
    events : list of CoupledEvent
        The first and the last ``options.kept_events`` events (every event if there are at
        most twice as many; every chunk holds all of its block's).
    n_events : int
        Events logged (may exceed ``len(events)``).
    n_unconverged : int
        Coupling steps accepted without meeting the coupling tolerance.
    status : int
        0 completed, 1 non-finite buoy state, 2 singular mass matrix.
    message : str
    initial_residual : ndarray (6,)
        Net force [N] and moment about G [N m] on the buoy at t = 0 (at rest).
    shape_s : ndarray (n_legs, p)
        Arc length of each leg's output points [m] (nan-padded).
    shape_n_points : ndarray (n_legs,)
    leg_names : list of str
    settings : dict
    wall_time : float
        Wall time of the run [s].
    n_retried : int
        Steps that needed a damped retry (small angle).
    event_counts : dict
        Events of every kind logged (complete).
    n_corrector_only : int
        Steps whose only failure was the buoy corrector at its pass limit
        (:attr:`~tetherdyn.coupling.event_tally.EventTally.corrector_only_steps`).
    n_events_lost : int
        Events counted but not recorded (0 unless a kernel outgrew its block's log).
    """

    n_steps: int
    events: list[CoupledEvent]
    n_events: int
    n_unconverged: int
    status: int
    message: str
    initial_residual: NDArray[np.float64]
    shape_s: NDArray[np.float64]
    shape_n_points: NDArray[np.int64]
    leg_names: list[str]
    settings: dict[str, Any]
    wall_time: float
    n_retried: int = 0
    event_counts: dict[str, int] = field(default_factory=dict)
    n_corrector_only: int = 0
    n_events_lost: int = 0


def summary_fields(tally: EventTally) -> dict[str, Any]:
    """The event fields of a :class:`CoupledSummary` from the run's tally."""
    return {"events": tally.events, "n_events": tally.total,
            "event_counts": dict(sorted(tally.counts.items())),
            "n_corrector_only": tally.corrector_only_steps, "n_events_lost": tally.lost}


#: ``auto`` takes the consistent profile above this ratio of the legs' mass (with their
#: normal added mass) to the buoy's mass [-]: a buoy carrying a rigid line mass is stable
#: with the linear interpolant up to 0.5 and grows from 1 (docs/theory/coupling.md).
HEAVY_LEGS_RATIO = 0.5


def legs_mass_ratio(system: CoupledSystem, rho: float) -> float:
    """Sum over the legs of (m + rho pi d^2/4 C_an) L, over the buoy's mass [-]."""
    total = 0.0
    for lg in system.legs:
        lt = lg.line_type
        total += (lt.mass_per_length + rho * math.pi * lt.diameter**2 / 4.0 * lt.can) * lg.length
    return total / float(system.buoy.mass)


def resolve_force_interpolation(name: str, system: CoupledSystem, rho: float) -> str:
    """The interpolation a run uses: ``auto`` is ``consistent`` for legs heavier than
    :data:`HEAVY_LEGS_RATIO` times the buoy (where the others let the legs' inertia grow),
    else ``tangent`` (more accurate for light tethers stiff against the step: it integrates
    their stiffness at the sub-step)."""
    if name != "auto":
        return name
    return "consistent" if legs_mass_ratio(system, rho) > HEAVY_LEGS_RATIO else "tangent"


def _initial_buoy_state(system: CoupledSystem, initial: Any) -> NDArray[np.float64]:
    y0 = np.zeros(N_STATE)
    if initial is None:
        y0[I_R:I_R + 3] = system.buoy.initial_position
        y0[I_P:I_P + 4] = system.buoy.initial_orientation
    else:
        src = getattr(initial, "buoy_state", initial)
        y0 = np.array(src, dtype=np.float64).ravel()
        if y0.shape != (N_STATE,) or not np.all(np.isfinite(y0)):
            raise InputError("initial", initial, "a buoy state of 13 finite numbers (r, p, v, "
                             "omega') or an equilibrium with .buoy_state")
    y0[I_P:I_P + 4] /= np.linalg.norm(y0[I_P:I_P + 4])
    return y0


def _options(options: CoupledOptions | None) -> CoupledOptions:
    return options_for(options, CoupledOptions,
                       "the large-angle loop; SmallAngleOptions are for run_small_angle")


def run_coupled(
    system: CoupledSystem,
    dt: float,
    duration: float,
    options: CoupledOptions | None = None,
    *,
    initial: Any = None,
    on_chunk: Callable[[dict], None] | None = None,
    checkpoints: bool = False,
    restart: Restart | None = None,
) -> CoupledSummary:
    """Run the coupled buoy-mooring simulation block by block, handing each block to ``on_chunk``.

    Parameters are those of :func:`simulate_coupled`; the blocks take about
    ``options.block_seconds`` of wall time each. Each chunk is a dict of numpy arrays for that
    block's rows (:data:`tetherdyn.coupling.results.CHUNK_KEYS`; the first chunk starts with
    the initial state at t = 0), plus ``shape_time`` (m,), ``shape_position`` / ``shape_velocity``
    (m, n_legs, p, 3), ``shape_tension`` (m, n_legs, p) for the shapes stored in the block,
    ``events`` (list of CoupledEvent of the block) and ``first_row`` (index of its first row).

    With ``checkpoints`` every chunk also holds ``checkpoint``, the
    :class:`~tetherdyn.coupling.checkpoint.KernelCheckpoint` of the run after the block; a run
    given a ``restart`` (:class:`~tetherdyn.coupling.checkpoint.Restart`, a checkpoint of a run
    of the same system, time window and options) continues from it, its chunks those of the
    uninterrupted run after that block, bit for bit.

    Returns
    -------
    CoupledSummary
    """
    opt = _options(options)
    if not isinstance(system, CoupledSystem):
        raise InputError("system", system, "a CoupledSystem")
    check_window(float(dt), float(duration))
    alpha, tol, max_iter, substeps = float(opt.alpha), float(opt.tol), opt.max_iter, opt.substeps
    coupling_tol, coupling_max_iter = opt.coupling_tolerance, opt.coupling_iterations
    code = scheme_code(opt.scheme)
    wall0 = _time.perf_counter()
    env = system.kernel_env
    requested = opt.force_interpolation
    force_interpolation = resolve_force_interpolation(requested, system, float(env.rpar[RHO]))
    bp = pack_buoy(system.buoy).bp
    body = tl.body_array(bp)
    attach = np.ascontiguousarray(bp.attach, dtype=np.float64)
    n_att = attach.shape[0]
    y = _initial_buoy_state(system, initial)
    pts = system.attachment_global(y[I_R:I_R + 3], y[I_P:I_P + 4])
    cl = compile_legs(system, env, pts, dt, opt.line)
    n_legs, leg_att = cl.n_legs, cl.attachment
    # forces on the buoy at t = 0, history of the interpolation
    fbuoy = np.zeros((3, max(n_legs, 1), 3))
    fbuoy[:] = cl.buoy_forces()
    slack = cl.slack_flags()
    # initial derivative and accelerations
    ws = tl.make_workspace(n_att)
    tt1 = np.zeros(1)
    tf1 = np.zeros((1, n_att, 3))
    for i in range(n_legs):
        tf1[0, leg_att[i]] += fbuoy[1, i]
    f0 = np.zeros(N_STATE)
    ok = tl.buoy_rhs(0.0, y, tl.HYDRO, body, bp, env, attach, tt1, tf1, ws, f0)
    if not ok:
        raise InputError("system.buoy", "mass matrix", "a regular mass + added-mass matrix")
    acc = np.array(ws.acc, copy=True)
    initial_residual = np.array(ws.loads, copy=True)
    runaway = system_bounds(system, opt.runaway_margin, env, y[I_R:I_R + 3], y[I_V:I_V + 3],
                            y[I_W:I_W + 3], initial_residual)
    fhist = np.zeros((4, N_STATE))
    fhist[0] = f0
    # scales: relative-change floors and force floor
    size = float(system.buoy.shape.max_radius)
    gval = float(env.rpar[G])
    tsc = math.sqrt(size / gval)
    floor = np.ones(N_STATE)
    floor[I_R:I_R + 3] = size
    floor[I_V:I_V + 3] = size / tsc
    floor[I_W:I_W + 3] = 1.0 / tsc
    fscale = max(float(bp.rpar[R_MASS]) * gval,
                 float(np.max(np.linalg.norm(fbuoy[1], axis=1))) if n_legs else 0.0)
    ctrl_f = np.zeros(K.N_CF)
    ctrl_f[K.CF_DT], ctrl_f[K.CF_ALPHA], ctrl_f[K.CF_TOL] = dt, alpha, tol
    ctrl_f[K.CF_CTOL], ctrl_f[K.CF_BTOL], ctrl_f[K.CF_FFLOOR] = coupling_tol, tol, 1e-3 * fscale
    ctrl_i = np.zeros(K.N_CI, dtype=np.int64)
    ctrl_i[K.CI_SUB], ctrl_i[K.CI_SCHEME], ctrl_i[K.CI_MAXIT] = substeps, code, max_iter
    ctrl_i[K.CI_CMAXIT], ctrl_i[K.CI_BMAXIT] = coupling_max_iter, max_iter
    ctrl_i[K.CI_RK4START] = 1 if opt.starter == "rk4" else 0
    ctrl_i[K.CI_PARABOLIC] = 1 if force_interpolation == "parabolic" else 0
    ctrl_i[K.CI_TANGENT] = 1 if force_interpolation == "tangent" else 0
    ctrl_i[K.CI_CONSISTENT] = 1 if force_interpolation == "consistent" else 0
    ctrl_f[K.CF_WEIGHTS:K.CF_WEIGHTS + 4] = (K.consistent_weights(opt.line_scheme, alpha)
                                             if force_interpolation == "consistent"
                                             else K.LINEAR_WEIGHTS)
    counters = np.zeros(N_K, dtype=np.int64)
    n_total = int(round(duration / dt))
    shp_every = (1 if opt.shape_interval is None
                 else max(1, int(round(opt.shape_interval / dt))))
    if n_legs == 0:
        shp_every = 0
    settings = {"dt": float(dt), "duration": n_total * float(dt), "substeps": int(substeps),
                "scheme": str(opt.scheme), "alpha": alpha, "tol": tol,
                "line_scheme": str(opt.line_scheme), "force_interpolation": force_interpolation,
                "force_interpolation_requested": requested,
                "max_iter": int(max_iter),
                "coupling_tol": float(coupling_tol),
                "coupling_max_iter": int(coupling_max_iter), "starter": opt.starter,
                "shape_every": int(shp_every), "relative_change_floor": floor.tolist(),
                "force_floor": float(ctrl_f[K.CF_FFLOOR]),
                "leg_segments": cl.segments}
    legs_n = max(n_legs, 1)

    carried = CoupledState(y, acc, f0, fhist, fbuoy, slack, counters)
    digest = inputs_digest(env, bp, body, attach, leg_att, cl.anchors, ctrl_f, ctrl_i, floor,
                           n_total, shp_every, *(leg.props for leg in cl.items))
    state = RunState.start(carried, cl, digest, opt.kept_events, restart)

    def step(nb: int, n_rows: int, shapes: ShapeRows, log: EventLog) -> tuple[int, int, dict]:
        rows = coupled_rows(n_rows, legs_n)
        nrow, nsrow = K.run_block(cl.legs, n_legs, leg_att, cl.anchors, bp, body, env, ctrl_f,
                                  ctrl_i, floor, carried, nb, shp_every, rows, shapes,
                                  log.arrays)
        m = int(nrow)
        return m, int(nsrow), _chunk(rows, m, n_legs)

    loop = state.loop(n_total, counters, cl, system.leg_names, shp_every,
                      float(opt.block_seconds), checkpoints, runaway)
    done = run_blocks(step, loop, on_chunk)
    tally = state.tally
    status = int(counters[K_STATUS])
    n_bad = int(counters[K_NBAD])
    msg = summary_message(status, done, dt, n_bad, tally, "buoy-line iteration")
    return CoupledSummary(
        n_steps=done, **summary_fields(tally), n_unconverged=n_bad, status=status, message=msg,
        initial_residual=initial_residual, shape_s=cl.shape_s, shape_n_points=cl.n_points,
        leg_names=system.leg_names, settings=settings, wall_time=_time.perf_counter() - wall0)


def _chunk(r: CoupledRows, m: int, n_legs: int) -> dict:
    """The chunk (:data:`tetherdyn.coupling.results.CHUNK_KEYS`) of the first ``m`` rows."""
    ys = r.y
    return {
        "time": r.time[:m].copy(), "position": ys[:m, I_R:I_R + 3].copy(),
        "quaternion": ys[:m, I_P:I_P + 4].copy(), "velocity": ys[:m, I_V:I_V + 3].copy(),
        "omega_body": ys[:m, I_W:I_W + 3].copy(), "acceleration": r.acc[:m].copy(),
        "wave_elevation": r.eta[:m].copy(), "tension": r.ten[:m, :n_legs].copy(),
        "coupling_iterations": r.cit[:m].copy(), "coupling_error": r.cerr[:m].copy(),
        "buoy_corrector_iterations": r.bit[:m].copy(),
        "buoy_unconverged_substeps": r.bbad[:m].copy(),
        "line_iterations": r.lit[:m, :n_legs].copy(),
        "line_residual": r.lres[:m, :n_legs].copy(), "line_status": r.lst[:m, :n_legs].copy(),
    }


def simulate_coupled(
    system: CoupledSystem,
    dt: float,
    duration: float,
    options: CoupledOptions | None = None,
    *,
    initial: Any = None,
    on_chunk: Callable[[dict], None] | None = None,
) -> CoupledRun:
    """Simulate a moored buoy with the large-angle coupled algorithm (thesis 3.5-3.7, 5.2).

    Parameters
    ----------
    system : CoupledSystem
        Buoy, legs, sea and seabed.
    dt : float
        Cable time step [s] (thesis: 0.066 s for the wave-channel cases).
    duration : float
        Simulated time [s]; ``round(duration / dt)`` steps.
    options : CoupledOptions or None, optional
        Solver controls (:class:`~tetherdyn.coupling.options.CoupledOptions`: buoy sub-steps
        and scheme, the legs' integration control, scheme and layout, tolerances and
        iteration limits, shape interval, block size, tether-force interpolation); default
        ``CoupledOptions()``.
    initial : array_like (13,) or object with ``buoy_state``, optional
        Initial buoy state; default the BuoySpec's pose at rest. Pass the result of
        :func:`tetherdyn.statics.solve_equilibrium` to start from the static equilibrium.
    on_chunk : callable or None, optional
        Called with each block's arrays as the run goes (see :func:`run_coupled`).

    Returns
    -------
    CoupledRun
        Buoy motions, tensions at both ends of every leg [N], shapes, diagnostics and events.

    Notes
    -----
    ``options.force_interpolation`` chooses the tether forces over a step for the buoy
    sub-steps. ``auto`` (default): ``consistent`` when the legs' mass exceeds
    :data:`HEAVY_LEGS_RATIO` times the buoy's (:func:`legs_mass_ratio`), else ``tangent``; the
    run's settings record the choice. ``consistent``: the profile whose first two moments over
    the step are those of the legs' time scheme
    (:func:`tetherdyn.coupling.kernel.consistent_weights`; the constant mean of F_n and F_n+1
    at alpha = 1/2 and for BDF2), so that with the iteration converged the buoy's translation
    and the legs' ends follow the same discrete relations; it stays stable when the legs'
    inertia at the fairlead exceeds the buoy's (the added-mass instability of the other three)
    and for legs stiff against the step. ``linear`` between t_n and t_n+1; ``tangent``, linear
    plus each leg's step stiffness times the attachment point's deviation from its linear path
    (:func:`tetherdyn.buoy.time_loop.stiffness_correction`); or the thesis's ``parabolic``
    through t_n-1, t_n, t_n+1 after the first step. The parabolic rule amplifies an undamped
    mode by 1.017 per step at omega dt = 1 (1.0005 at 0.4) even with a converged iteration.
    The linear one is neutral only up to omega dt = 2 sqrt(3) (Newmark's linear-acceleration
    method) for a mode held by the legs; the tangent one follows such a mode at the sub-step.
    Linear and tangent both grow when the legs are heavier than the buoy
    (docs/theory/coupling.md).
    """
    return collect_run(run_coupled, system, dt, duration, options, initial, on_chunk)
