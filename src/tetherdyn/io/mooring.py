"""The coupling API for host codes: a mooring the host steps, as MoorDyn's Create/Init/Step.

::

    m = Mooring.from_file("case.yaml")     # a case file or a MoorDyn deck
    f = m.init(r, v)                       # statics with the coupled points at r
    f = m.step(r, v, t, dt)                # from t to t + dt, the points at r at t + dt
    m.tensions(), m.state()                # outputs
    run = m.run(duration)                  # or alone: vessels' and prescribed motions only
    cp = m.checkpoint(); m.restore(cp)     # in memory; m.save(path), Mooring.load(path)
    m.close()

**Coupled points** are the line ends of ``kind: coupled`` (:class:`~tetherdyn.model.lines.
CoupledEnd`; a MoorDyn deck's Coupled points, named ``point<ID>``). Ends naming one point are
one point: the force returned for it is the sum over its lines. ``r``, ``v`` and the forces
are arrays (n_coupled, 3) in the order of :attr:`Mooring.points`: for a MoorDyn deck MoorDyn's
order (its POINTS section), else the order the points first appear along ``lines``. The other
ends keep what the case gives them (anchors, prescribed motions, force ends).

**Vessels the host moves** (``vessels`` without a motion table; a MoorDyn deck's Coupled
bodies) are :attr:`Mooring.bodies`: ``init`` and ``step`` take their poses ``body_pose``
(n_bodies, 6) [x, y, z (m), roll, pitch, yaw (rad)] and rates ``body_rate``, and
:meth:`Mooring.body_forces` gives the force and moment of the lines on each (MoorDyn's 6
coupled degrees of freedom of a body, passed apart from the points').

**Force** on a coupled point [N]: the force the lines exert on it, :math:`+\\mathbf T(0)` of a
line that starts there, :math:`-\\mathbf T(L)` of one that ends there (the lines' ends are
massless: no end-node weight or inertia is included, unlike MoorDyn's lumped end node).

**Time.** ``step(r, v, t, dt)`` takes ``r``, ``v`` at the *end* of the step, t + dt (MoorDyn
takes them at t and moves the point on with v). Each line is advanced by
:func:`tetherdyn.cable.step.line_step`, the compiled step :func:`tetherdyn.cable.step.run_line`
loops over for :func:`tetherdyn.cable.simulate.simulate_line`: a host that moves a coupled end
the way a prescribed motion moves it gets that run's numbers bit for bit. The lines are compiled
(:func:`tetherdyn.cable.simulate.prepare_line`) for the mooring's time step: ``dt`` of
:meth:`Mooring.from_file`, else the case's ``solver.time_step``, else the first step's. A host
step is a whole number n of line steps; within it the coupled points follow the cubic
Hermite curve through ``(r, v)`` at t and at t + dt (at n = 1 only ``r`` enters: the ends'
velocities follow from the time scheme).

**Trouble.** A line step whose dynamics does not converge, even with the retries of
:func:`~tetherdyn.cable.step.line_step` (:data:`tetherdyn.io.mooring_lines.FAILURES`: the best
iterate accepted, a non-finite start, or a quasi-static restart), raises
:class:`MooringStepError` naming the time and the line, after every line has taken the step
(``on_failure="record"``: it is kept in :attr:`Mooring.events` instead). Steps a retry took
as valid steps (``damped_step``, ``lumped_step``) are kept in the events too.

**Checkpoints** hold every array the lines carry from step to step
(:func:`tetherdyn.coupling.checkpoint.kernel_state`), so a restored mooring continues bit for
bit.
"""

from __future__ import annotations

import json
import math
from collections import namedtuple
from numbers import Real
from pathlib import Path
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tetherdyn.cable.results import LineEvent
from tetherdyn.coupling.checkpoint import (
    KernelCheckpoint,
    inputs_digest,
    kernel_state,
    restore,
    snapshot,
)
from tetherdyn.errors import InputError
from tetherdyn.io.case import load_case
from tetherdyn.io.mooring_lines import MooringLines
from tetherdyn.io.mooring_records import LineSnapshot, MooringRun, MooringState, MooringStepError
from tetherdyn.model.case import Case

__all__ = ["LineSnapshot", "Mooring", "MooringRun", "MooringState", "MooringStepError"]

#: Time step used to lay the lines out for the statics of :meth:`Mooring.init` when the
#: mooring's time step is not known yet (the first step lays them out again for its own) [s].
PROVISIONAL_DT = 0.1
#: A host time ``t`` within this fraction of the step of the time the mooring has reached is
#: that time (sums of steps round off) [-].
TIME_SLACK = 1e-6

#: The host's values a checkpoint keeps with the lines' arrays.
HostValues = namedtuple("HostValues", "time r v pose rate n_steps")


def _points(name: str, value: ArrayLike, n: int, points: tuple[str, ...], width: int = 3,
            what: str = "coupled point") -> NDArray[np.float64]:
    """``value`` as a finite (n, width) array; InputError naming ``name`` otherwise."""
    try:
        a = np.array(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise InputError(name, value, f"numbers: an array ({n}, {width}) [SI]") from None
    if a.shape == (width * n,):
        a = a.reshape(n, width)
    if a.shape != (n, width):
        listed = ", ".join(points) if points else "none"
        raise InputError(name, f"an array of shape {a.shape}",
                         f"an array of shape ({n}, {width}), or {width * n} numbers in "
                         f"MoorDyn's order: one row per {what} ({listed})")
    if not np.all(np.isfinite(a)):
        raise InputError(name, a, "finite numbers (no NaN or infinity)")
    return a


def _positive(x: object) -> bool:
    """Whether ``x`` is a finite real number > 0."""
    if not isinstance(x, Real) or isinstance(x, bool):
        return False
    value = float(x)
    return math.isfinite(value) and value > 0.0


def _hermite(tau: float, h: float, r0: NDArray[np.float64], v0: NDArray[np.float64],
             r1: NDArray[np.float64], v1: NDArray[np.float64]) -> NDArray[np.float64]:
    """The cubic Hermite curve through (r0, v0) at tau = 0 and (r1, v1) at tau = 1 over a step
    of h seconds, at tau [m]: exactly r1 at tau = 1."""
    if tau == 1.0:
        return r1
    t2, t3 = tau * tau, tau * tau * tau
    return ((2 * t3 - 3 * t2 + 1) * r0 + (t3 - 2 * t2 + tau) * h * v0
            + (-2 * t3 + 3 * t2) * r1 + (t3 - t2) * h * v1)


class Mooring:
    """A mooring stepped by a host program (see the module docstring).

    Make one with :meth:`from_file` or :meth:`from_case`; then :meth:`init` once, and
    :meth:`step` for every host step.

    Attributes
    ----------
    points : tuple of str
        Names of the coupled points, in the order of ``r``, ``v`` and the forces.
    line_names : tuple of str
        Names of the lines, in the order of :meth:`tensions`.
    events : list of LineEvent
        Steps taken by a retry, and (``on_failure="record"``) steps that did not converge.
    """

    def __init__(self, case: Case, *, dt: float | None = None,
                 on_failure: Literal["raise", "record"] = "raise") -> None:
        if dt is not None and not _positive(dt):
            raise InputError("dt", dt, "a time step > 0 [s], or None (the case's "
                             "solver.time_step, else the first step's)")
        if on_failure not in ("raise", "record"):
            raise InputError("on_failure", on_failure, "'raise' or 'record'")
        self.case = case
        self.on_failure = on_failure
        self._lines = MooringLines(case)
        self._dt = float(dt) if dt is not None else self._lines.time_step
        self.points = self._lines.points
        self.bodies = self._lines.bodies
        self.line_names = self._lines.names
        self.events: list[LineEvent] = []
        n, nb = len(self.points), len(self.bodies)
        self._host = HostValues(np.zeros(1), np.zeros((n, 3)), np.zeros((n, 3)),
                                np.zeros((nb, 6)), np.zeros((nb, 6)), np.zeros(1, np.int64))
        self._pose0 = self._lines.initial_pose.copy()
        self._r0 = np.zeros((n, 3))
        self._state = "created"

    # -- construction ---------------------------------------------------------------------

    @classmethod
    def from_file(cls, path: str | Path, *, dt: float | None = None,
                  on_failure: Literal["raise", "record"] = "raise") -> Mooring:
        """The mooring of a case file or a MoorDyn input file (:func:`tetherdyn.load_case`).

        Parameters
        ----------
        path : str or Path
            Case file, MoorDyn deck (v1 or v2) or a bundled example's name.
        dt : float, optional
            The lines' time step [s]; a host step must be a whole multiple of it. Default: the
            case's ``solver.time_step``, else the first step's ``dt``.
        on_failure : {"raise", "record"}, optional
            What a line step that does not converge does: raise :class:`MooringStepError`, or
            go into :attr:`events`.

        Raises
        ------
        CaseError
            The file is not a valid case or deck.
        InputError
            A line end of kind buoy (a Mooring has no buoy).
        """
        return cls(load_case(path), dt=dt, on_failure=on_failure)

    @classmethod
    def from_case(cls, case: Case, *, dt: float | None = None,
                  on_failure: Literal["raise", "record"] = "raise") -> Mooring:
        """The mooring of a validated case (see :meth:`from_file`)."""
        if not isinstance(case, Case):
            raise InputError("case", type(case).__name__, "a Case (tetherdyn.load_case)")
        return cls(case, dt=dt, on_failure=on_failure)

    def __enter__(self) -> Mooring:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- the host's calls ---------------------------------------------------------------------

    @property
    def time(self) -> float:
        """The time the mooring has reached [s]."""
        return float(self._host.time[0])

    @property
    def dt(self) -> float | None:
        """The lines' time step [s] (``None`` until the first step when nothing gave it)."""
        return self._dt

    def _require(self, call: str, states: tuple[str, ...]) -> None:
        if self._state == "closed":
            raise InputError(call, "after close()", "a Mooring that is not closed")
        if self._state not in states:
            raise InputError(call, "before init()", "init(r, v) first: it solves the static "
                             "state the steps start from")

    def init(self, r: ArrayLike, v: ArrayLike | None = None, *,
             body_pose: ArrayLike | None = None,
             body_rate: ArrayLike | None = None) -> NDArray[np.float64]:
        """Solve the statics with the coupled points at ``r`` (and the vessels the host moves
        at ``body_pose``); the forces on the points (:meth:`body_forces`: on the vessels).

        Parameters
        ----------
        r : array_like
            Positions of the coupled points [m], (n_coupled, 3) (or 3 n_coupled numbers).
        v : array_like, optional
            Their velocities [m/s], same shape (the start of the first step's Hermite curve;
            the statics is at rest). Default zero.
        body_pose, body_rate : array_like, optional
            Poses [x, y, z (m), roll, pitch, yaw (rad)] of the vessels the host moves
            (:attr:`bodies`), (n_bodies, 6), and their rates of change [m/s, rad/s]; default:
            each vessel's ``initial_pose``, at rest.

        Returns
        -------
        ndarray
            Force of the lines on each coupled point [N], (n_coupled, 3); t = 0.

        Raises
        ------
        InputError
            ``r`` or ``v`` of another shape, or not finite.
        ConvergenceError
            A line's statics did not converge (the message names the line).
        """
        self._require("init", ("created", "ready"))
        n = len(self.points)
        r = _points("r", r, n, self.points)
        v = np.zeros((n, 3)) if v is None else _points("v", v, n, self.points)
        pose, rate = self._poses(body_pose, body_rate, self._pose0)
        self._r0[:] = r
        self._pose0[:] = pose
        self._lines.lay_out(self._dt if self._dt is not None else PROVISIONAL_DT, r, pose)
        self._host.time[0] = 0.0
        self._host.r[:] = r
        self._host.v[:] = v
        self._host.pose[:] = pose
        self._host.rate[:] = rate
        self._host.n_steps[0] = 0
        self.events.clear()
        self._state = "ready"
        return self.forces()

    def _poses(self, pose: ArrayLike | None, rate: ArrayLike | None,
               default: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The vessels' poses and rates as (n_bodies, 6) arrays (``default`` pose, at rest)."""
        nb = len(self.bodies)
        q = default.copy() if pose is None else _points("body_pose", pose, nb, self.bodies, 6,
                                                        "vessel the host moves")
        w = np.zeros((nb, 6)) if rate is None else _points("body_rate", rate, nb, self.bodies,
                                                           6, "vessel the host moves")
        return q, w

    def step(self, r: ArrayLike, v: ArrayLike, t: float, dt: float, *,
             body_pose: ArrayLike | None = None,
             body_rate: ArrayLike | None = None) -> NDArray[np.float64]:
        """Advance from ``t`` to ``t + dt``, the coupled points reaching ``r`` with velocity
        ``v``; the forces on them at t + dt.

        Parameters
        ----------
        r, v : array_like
            Positions [m] and velocities [m/s] of the coupled points at t + dt, (n_coupled, 3).
        t : float
            Start of the step [s]: the time the mooring has reached (:attr:`time`).
        dt : float
            Host step [s] > 0: a whole multiple of the lines' time step (:attr:`dt`).
        body_pose, body_rate : array_like
            Poses and their rates at t + dt of the vessels the host moves (:attr:`bodies`),
            (n_bodies, 6) [m, rad; m/s, rad/s]: required when there are such vessels (the
            rates: default zero).

        Returns
        -------
        ndarray
            Force of the lines on each coupled point at t + dt [N], (n_coupled, 3)
            (:meth:`body_forces`: on the vessels).

        Raises
        ------
        InputError
            A step before :meth:`init` or after :meth:`close`; ``r`` or ``v`` of another shape
            or not finite; ``dt`` not > 0 or not a whole multiple of the lines' step; ``t``
            other than the time reached (backwards, or skipping ahead).
        MooringStepError
            A line step did not converge (with ``on_failure="raise"``).
        """
        self._require("step", ("ready",))
        n = len(self.points)
        r1 = _points("r", r, n, self.points)
        v1 = _points("v", v, n, self.points)
        if self.bodies and body_pose is None:
            raise InputError("body_pose", None, f"an array ({len(self.bodies)}, 6): the poses "
                             f"at t + dt of the vessels the host moves "
                             f"({', '.join(self.bodies)})")
        q1, w1 = self._poses(body_pose, body_rate, self._host.pose)
        if not _positive(dt):
            raise InputError("dt", dt, "a time step > 0 [s]")
        dt = float(dt)
        now = self.time
        if not (isinstance(t, Real) and not isinstance(t, bool) and math.isfinite(t)):
            raise InputError("t", t, f"a finite time [s]: the time the mooring has reached, "
                             f"{now:.17g} s")
        if abs(float(t) - now) > TIME_SLACK * dt + 1e-12 * abs(now):
            why = "t goes backwards" if float(t) < now else "t skips ahead"
            raise InputError("t", t, f"the time the mooring has reached, {now:.17g} s ({why}; "
                             "each step starts where the last one ended)")
        if self._dt is None:
            self._dt = dt
        if self._lines.laid_dt != self._dt:
            self._lines.lay_out(self._dt, self._r0, self._pose0)
        n_sub = max(1, round(dt / self._dt))
        if abs(n_sub * self._dt - dt) > 1e-9 * dt:
            raise InputError("dt", dt, f"a whole multiple of the lines' time step, "
                             f"{self._dt:.17g} s (Mooring.from_file(..., dt=...) or the case's "
                             "solver.time_step sets it)")
        r0, v0 = self._host.r.copy(), self._host.v.copy()
        q0, w0 = self._host.pose.copy(), self._host.rate.copy()
        h = dt / n_sub
        failures: list[tuple[float, str, str, float]] = []
        for j in range(1, n_sub + 1):
            t_new = float(t) + j * h if j < n_sub else float(t) + dt
            pos = _hermite(j / n_sub, dt, r0, v0, r1, v1)
            pose = _hermite(j / n_sub, dt, q0, w0, q1, w1)
            self._lines.advance(pos, pose, t_new, h, self.events, failures)
        self._host.time[0] = float(t) + dt
        self._host.r[:] = r1
        self._host.v[:] = v1
        self._host.pose[:] = q1
        self._host.rate[:] = w1
        self._host.n_steps[0] += 1
        if failures and self.on_failure == "raise":
            raise MooringStepError(failures)
        return self.forces()

    def run(self, duration: float) -> MooringRun:
        """Step on alone for ``duration`` [s] in steps of the lines' time step: ends of
        ``kind: vessel`` and prescribed motions move as the case says, coupled points stay where
        the host last put them (at rest). For a mooring run from measured vessel motion.

        Returns
        -------
        MooringRun
            The time levels from the one reached (included) and the end forces of every line.

        Raises
        ------
        InputError
            ``duration`` not >= 0, no time step known (``from_file(..., dt=...)`` or the
            case's ``solver.time_step``), or a call before :meth:`init`.
        MooringStepError
            As :meth:`step`.
        """
        self._require("run", ("ready",))
        if not (isinstance(duration, Real) and math.isfinite(float(duration))
                and float(duration) >= 0.0):
            raise InputError("duration", duration, "a duration >= 0 [s]")
        if self._dt is None:
            raise InputError("dt", None, "a time step: Mooring.from_file(..., dt=...) or the "
                             "case's solver.time_step (run has no host step to take it from)")
        n = int(round(float(duration) / self._dt))
        times = self.time + self._dt * np.arange(n + 1)
        ends = np.empty((n + 1, len(self.line_names), 2, 3))
        ends[0] = self.end_forces()
        r, still = self._host.r.copy(), np.zeros_like(self._host.r)
        pose = self._host.pose.copy()
        for k in range(1, n + 1):
            self.step(r, still, self.time, self._dt, body_pose=pose)
            ends[k] = self.end_forces()
        return MooringRun(times, self.line_names, ends)

    # -- outputs ------------------------------------------------------------------------------

    def end_forces(self) -> NDArray[np.float64]:
        """Force of each line on what holds its start and its end [N], (n_lines, 2, 3):
        :math:`+\\mathbf T(0)` and :math:`-\\mathbf T(L)`."""
        self._require("end_forces", ("ready",))
        return self._lines.end_forces()

    def body_forces(self) -> NDArray[np.float64]:
        """Force and moment of the lines on each vessel the host moves, about its reference
        point where the pose puts it, global axes [N, N m], (n_bodies, 6) (MoorDyn's
        coupled-body force, without the body's own weight and inertia;
        :meth:`~tetherdyn.io.mooring_lines.MooringLines.body_forces`)."""
        self._require("body_forces", ("ready",))
        return self._lines.body_forces(self._host.pose)

    def forces(self) -> NDArray[np.float64]:
        """Force of the lines on each coupled point at the last time level [N], (n_coupled, 3):
        the sum over the lines that end there."""
        self._require("forces", ("ready",))
        return self._lines.point_forces()

    def tensions(self) -> NDArray[np.float64]:
        """Tension magnitude at each line's start and end [N], (n_lines, 2), in the order of
        :attr:`line_names`."""
        self._require("tensions", ("ready",))
        return self._lines.tensions()

    def case_points(self) -> NDArray[np.float64]:
        """Where the case file puts the coupled points [m], (n_coupled, 3): their ends'
        ``position`` (``init(m.case_points())`` starts from the case's own layout)."""
        return self._lines.case_points()

    def line_outcomes(self) -> tuple[NDArray[np.int32], NDArray[np.int32],
                                     NDArray[np.float64]]:
        """Of each line's last step, in the order of :attr:`line_names`: its status (0
        converged; :class:`tetherdyn.enums.LineStatus`), its Newton iterations and its scaled
        residual [-], arrays (n_lines,)."""
        self._require("line_outcomes", ("ready",))
        return self._lines.outcomes()

    def snapshots(self) -> tuple[LineSnapshot, ...]:
        """Every line at its output points at the last time level."""
        self._require("snapshots", ("ready",))
        return self._lines.snapshots()

    def state(self) -> MooringState:
        """The mooring at its last time level: coupled points, vessels and every line's
        shape."""
        self._require("state", ("ready",))
        return MooringState(self.time, self.points, self._host.r.copy(), self._host.v.copy(),
                            self.forces(), self._lines.snapshots(), self.bodies,
                            self._host.pose.copy(), self.body_forces())

    # -- checkpoints ----------------------------------------------------------------------------

    def _live(self) -> dict[str, NDArray[Any]]:
        return kernel_state(self._host, self._lines.arrays(), r0=self._r0, pose0=self._pose0)

    def _digest(self) -> str:
        return inputs_digest(*self._lines.digest_parts())

    def checkpoint(self) -> KernelCheckpoint:
        """A copy of everything the mooring carries from step to step (for :meth:`restore`).

        Only after a step: before it, the lines' layout may still change (see the module
        docstring's time step).
        """
        self._require("checkpoint", ("ready",))
        if self._lines.laid_dt != self._dt:
            raise InputError("checkpoint", "before the first step",
                             "a Mooring whose time step is set (Mooring.from_file(..., dt=...), "
                             "solver.time_step, or a first step)")
        return snapshot(self._live(), self._digest())

    def restore(self, saved: KernelCheckpoint) -> None:
        """Continue from ``saved`` (:meth:`checkpoint` of this mooring, or of one made from the
        same case with the same time step and initial positions), bit for bit.

        Raises
        ------
        InputError
            ``saved`` is another mooring's (other lines, time step or initial positions).
        """
        self._require("restore", ("ready",))
        if not isinstance(saved, KernelCheckpoint):
            raise InputError("saved", type(saved).__name__, "a checkpoint of Mooring."
                             "checkpoint() or Mooring.load")
        if self._lines.laid_dt != self._dt and self._dt is not None:
            self._lines.lay_out(self._dt, self._r0, self._pose0)
        restore(self._live(), self._digest(), saved)
        self.events.clear()

    def save(self, path: str | Path) -> Path:
        """Write :meth:`checkpoint` to ``path`` (NumPy ``.npz``), with the case file's path, for
        :meth:`load`."""
        cp = self.checkpoint()
        src = self.case.source
        meta = {"source": None if src is None else str(Path(src).resolve()), "dt": self._dt,
                "digest": cp.digest, "on_failure": self.on_failure}
        p = Path(path)
        with p.open("wb") as fh:
            arrays: dict[str, Any] = {"__meta__": np.array(json.dumps(meta)), **cp.state}
            np.savez(fh, **arrays)
        return p

    @classmethod
    def load(cls, path: str | Path, case: Case | None = None) -> Mooring:
        """The mooring :meth:`save` wrote to ``path``, ready to step on from its time.

        ``case``: the case to rebuild it from (default: the file's own case, read again).

        Raises
        ------
        InputError
            Not a saved mooring, or the case has changed since (its lines hash otherwise).
        """
        try:
            with np.load(Path(path), allow_pickle=False) as z:
                meta = json.loads(str(z["__meta__"]))
                state = {k: np.array(z[k]) for k in z.files if k != "__meta__"}
        except (OSError, ValueError, KeyError) as exc:
            raise InputError("path", str(path), f"a file Mooring.save wrote ({exc})") from None
        if case is None:
            if meta.get("source") is None:
                raise InputError("case", None, "the case (the saved mooring's case has no "
                                 "file to read it from)")
            m = cls.from_file(meta["source"], dt=meta["dt"], on_failure=meta["on_failure"])
        else:
            m = cls.from_case(case, dt=meta["dt"], on_failure=meta["on_failure"])
        r0, pose0 = state.get("run.r0"), state.get("run.pose0")
        if (r0 is None or r0.shape != (len(m.points), 3) or pose0 is None
                or pose0.shape != (len(m.bodies), 6)):
            raise InputError("path", str(path), "a saved mooring of this case (its coupled "
                             "points differ)")
        m.init(r0, body_pose=pose0)
        m.restore(KernelCheckpoint(state, meta["digest"]))
        return m

    def close(self) -> None:
        """Release the lines' arrays; the mooring takes no further calls."""
        self._lines.release()
        self._state = "closed"
