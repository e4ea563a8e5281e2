"""Result containers of a coupled run (plain dataclasses of numpy arrays; no xarray here)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from tetherdyn.enums import Event, StepStatus, event_name

__all__ = ["CHUNK_KEYS", "CORRECTOR_KIND", "EVENT_NAMES", "RETRIED_KIND", "UNCONVERGED_KINDS",
           "CoupledEvent", "CoupledRun", "add_shapes", "next_block_size", "run_message"]

#: Event kind codes of the kernels -> names (generated from :class:`tetherdyn.enums.Event`).
EVENT_NAMES = {int(kind): event_name(kind) for kind in Event}
_LINE_FAILED = (event_name(Event.LINE_NO_CONVERGENCE), event_name(Event.LINE_NON_FINITE))
_LINE_LUMPED = event_name(Event.LINE_LUMPED_STEP)
_LINE_RESTART = event_name(Event.LINE_QUASI_STATIC_RESTART)
#: Event kinds of a step the loop accepted without convergence (counted in its
#: ``n_unconverged``): the buoy-line (small angle: Newton) iteration at its limit, or a line
#: solve that failed or restarted quasi-statically.
UNCONVERGED_KINDS = (event_name(Event.COUPLING_NOT_CONVERGED), *_LINE_FAILED, _LINE_RESTART)
#: The buoy's predictor-corrector at its pass limit in a sub-step (not in ``n_unconverged``).
CORRECTOR_KIND = event_name(Event.BUOY_CORRECTOR_NOT_CONVERGED)
#: A small-angle step retried from a fresh Jacobian (counted in ``n_retried``).
RETRIED_KIND = event_name(Event.COUPLING_STEP_RETRIED)
#: One-line text of each run status.
_STATUS_TEXT = {StepStatus.OK: "completed", StepStatus.NON_FINITE: "non-finite buoy state",
                StepStatus.SINGULAR: "singular mass matrix",
                StepStatus.RUNAWAY: "rotation beyond the small-angle range (runaway)"}

#: Keys of the per-step arrays of a chunk (and of :class:`CoupledRun`), with shape and unit.
CHUNK_KEYS = {
    "time": ("(n,)", "s"),
    "position": ("(n, 3) centre of gravity G, global", "m"),
    "quaternion": ("(n, 4) Euler parameters e0..e3, body -> global", "1"),
    "velocity": ("(n, 3) of G, global", "m/s"),
    "omega_body": ("(n, 3) angular velocity, body axes", "rad/s"),
    "acceleration": ("(n, 6) r'' global [m/s^2], then omega' rate body axes [rad/s^2]",
                     "m/s^2, rad/s^2"),
    "wave_elevation": ("(n,) free-surface elevation at G's horizontal position", "m"),
    "tension": ("(n, n_legs, 2, 3) internal tension vector T at the anchor (s=0) and at the "
                "buoy (s=L), pointing from anchor to buoy; force on the buoy = -T[..., 1, :]",
                "N"),
    "coupling_iterations": ("(n,) buoy-line iterations of the step (0 at t = 0)", "1"),
    "coupling_error": ("(n,) last relative change of buoy state / forces", "1"),
    "buoy_corrector_iterations": ("(n,) corrector passes summed over sub-steps and "
                                  "iterations", "1"),
    "buoy_unconverged_substeps": ("(n,) sub-steps whose corrector hit its limit (last "
                                  "iteration)", "1"),
    "line_iterations": ("(n, n_legs) Newton iterations summed over the step's line solves",
                        "1"),
    "line_residual": ("(n, n_legs) scaled residual of the last line solve", "1"),
    "line_status": ("(n, n_legs) line solver status of the last solve (0 converged)", "1"),
}


@dataclass(frozen=True)
class CoupledEvent:
    """A numerical event of a coupled run.

    Attributes
    ----------
    time : float
        Time [s].
    leg : int
        Leg index, -1 for the buoy or the coupling iteration.
    kind : str
        One of :data:`EVENT_NAMES` values.
    value : float
        Coupling error, line residual, minimum tension [N] or unconverged sub-step count.
    message : str
        Human-readable description.
    """

    time: float
    leg: int
    kind: str
    value: float
    message: str


@dataclass
class CoupledRun:
    """Time history of a coupled buoy-mooring run (:func:`tetherdyn.coupling.simulate_coupled`).

    Per-step arrays (row 0 = the initial state at t = 0) are those of :data:`CHUNK_KEYS`; in
    addition:

    Attributes
    ----------
    rotation_vector : (n, 3) roll, pitch, yaw as n phi (thesis 3.9-3.10) [rad]
    tait_bryan : (n, 3) roll, pitch, yaw, A = Rz Ry Rx [rad]
    shape_time : (m,) times of stored line shapes [s]
    shape_s : (n_legs, p) unstretched arc length of the output points [m] (nan-padded)
    shape_position, shape_velocity : (m, n_legs, p, 3) [m], [m/s] (nan-padded)
    shape_tension : (m, n_legs, p) tension magnitude [N] (nan-padded)
    shape_n_points : (n_legs,) output points of each leg
    leg_names : list of str
    events : list of CoupledEvent
        Every event of the run, in time order.
    n_unconverged : coupling steps accepted without meeting ``coupling_tol``
    initial_residual : (6,) net force [N] and moment about G [N m] on the buoy at rest at t = 0
        (zero for a static-equilibrium start)
    status : 0 completed, 1 non-finite buoy state, 2 singular mass matrix, 3 runaway
    message : str
    settings : dict of the numerical settings used
    event_counts : dict of the number of events of each kind
    """

    time: NDArray[np.float64]
    position: NDArray[np.float64]
    quaternion: NDArray[np.float64]
    velocity: NDArray[np.float64]
    omega_body: NDArray[np.float64]
    acceleration: NDArray[np.float64]
    wave_elevation: NDArray[np.float64]
    tension: NDArray[np.float64]
    coupling_iterations: NDArray[np.int64]
    coupling_error: NDArray[np.float64]
    buoy_corrector_iterations: NDArray[np.int64]
    buoy_unconverged_substeps: NDArray[np.int64]
    line_iterations: NDArray[np.int64]
    line_residual: NDArray[np.float64]
    line_status: NDArray[np.int64]
    rotation_vector: NDArray[np.float64]
    tait_bryan: NDArray[np.float64]
    shape_time: NDArray[np.float64]
    shape_s: NDArray[np.float64]
    shape_position: NDArray[np.float64]
    shape_velocity: NDArray[np.float64]
    shape_tension: NDArray[np.float64]
    shape_n_points: NDArray[np.int64]
    leg_names: list[str]
    events: list[CoupledEvent]
    n_unconverged: int
    initial_residual: NDArray[np.float64]
    status: int
    message: str
    settings: dict = field(default_factory=dict)
    event_counts: dict[str, int] = field(default_factory=dict)

    @property
    def success(self) -> bool:
        """True if the run reached its end with a finite state."""
        return self.status == 0

    @property
    def force_on_buoy(self) -> NDArray[np.float64]:
        """Force of each leg on the buoy, -T(L) [N], (n, n_legs, 3)."""
        return -self.tension[:, :, 1, :]

    @property
    def force_on_anchor(self) -> NDArray[np.float64]:
        """Force of each leg on its anchor, +T(0) [N], (n, n_legs, 3)."""
        return self.tension[:, :, 0, :]

    @property
    def tension_magnitude(self) -> NDArray[np.float64]:
        """|T| at the anchor and at the buoy [N], (n, n_legs, 2)."""
        return np.linalg.norm(self.tension, axis=-1)


#: Events that stop a run as a runaway: the small-angle rotation bound, and the speed and spin
#: bounds of :mod:`tetherdyn.coupling.runaway` (whose events carry their own message).
_RUNAWAY_KINDS = {event_name(Event.BUOY_RUNAWAY): _STATUS_TEXT[StepStatus.RUNAWAY],
                  event_name(Event.BUOY_SPEED_RUNAWAY): "", event_name(Event.BUOY_SPIN_RUNAWAY): ""}


def _runaway_text(events: list) -> str:
    """What stopped a runaway run: the text of its (last) runaway event."""
    for e in reversed(events):
        text = _RUNAWAY_KINDS.get(e.kind)
        if text is not None:
            return text or f"{e.message} from t = {e.time:.6g} s"
    return "runaway motion"


def run_message(status: int, done: int, dt: float, n_bad: int, events: list, iteration: str,
                n_retry: int = 0, counts: Mapping[str, int] | None = None) -> str:
    """The one-line summary of a coupled run (both formulations).

    Parameters
    ----------
    status : int
        Kernel status: 0 completed, 1 non-finite buoy state, 2 singular mass matrix, 3 runaway.
    done : int
        Steps completed.
    dt : float
        Cable time step [s].
    n_bad : int
        Steps accepted without convergence.
    events : list of CoupledEvent
        The recorded events (their kinds are counted unless ``counts`` is given).
    iteration : str
        Name of the step's outer iteration ("buoy-line iteration", "buoy Newton iteration").
    n_retry : int, optional
        Steps that needed a damped retry (small-angle formulation).
    counts : mapping, optional
        Events of the run by kind (complete, where ``events`` may hold only some).
    """
    if counts is None:
        tally: dict[str, int] = {}
        for e in events:
            tally[e.kind] = tally.get(e.kind, 0) + 1
        counts = tally
    msg = _STATUS_TEXT[StepStatus(status)]
    if status == StepStatus.RUNAWAY:
        msg = _runaway_text(events)
    if status != 0:
        msg += f", stopped after t = {done * dt:.6g} s"
    msg += (f"; {n_bad} of {done} steps accepted without convergence ({iteration} or a line "
            "solve)" if n_bad else f"; all {done} steps converged")
    if n_retry > n_bad:
        msg += f" ({n_retry} after a damped retry)"
    n_line = sum(counts.get(k, 0) for k in _LINE_FAILED)
    if n_line:
        msg += f"; {n_line} line solves failed (see events)"
    n_lumped = counts.get(_LINE_LUMPED, 0)
    if n_lumped:
        msg += (f"; {n_lumped} line steps taken by the lumped-mass fallback (slack; see "
                "events)")
    n_restart = counts.get(_LINE_RESTART, 0)
    if n_restart:
        msg += f"; {n_restart} line quasi-static restarts"
    return msg


def add_shapes(chunk: dict, shape_time, shape_position, shape_velocity, shape_tension,
               n_shapes: int, n_legs: int, events: list, first_row: int) -> dict:
    """Attach a block's line-shape snapshots, events and first row index to its chunk."""
    chunk.update(shape_time=shape_time[:n_shapes],
                 shape_position=shape_position[:n_shapes, :n_legs],
                 shape_velocity=shape_velocity[:n_shapes, :n_legs],
                 shape_tension=shape_tension[:n_shapes, :n_legs], events=events,
                 first_row=first_row)
    return chunk


def next_block_size(wall: float, n_done: int, block_seconds: float) -> int:
    """Steps in the next kernel call so that one call takes about ``block_seconds`` of wall time
    (at most ten times the last block)."""
    per_step = wall / max(n_done, 1)
    return int(min(max(1, block_seconds / max(per_step, 1e-9)), 10 * max(n_done, 10)))
