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
:func:`~tetherdyn.cable.step.line_step` (:data:`FAILURES`: the best iterate accepted, a
non-finite start, or a quasi-static restart), raises :class:`MooringStepError` naming the time
and the line, after every line has taken the step (``on_failure="record"``: it is kept in
:attr:`Mooring.events` instead). Steps a retry took as valid steps (``damped_step``,
``lumped_step``) are kept in the events too.

**Checkpoints** hold every array the lines carry from step to step
(:func:`tetherdyn.coupling.checkpoint.kernel_state`), so a restored mooring continues bit for
bit.
"""

from __future__ import annotations

import json
import math
from collections import namedtuple
from dataclasses import dataclass, field
from numbers import Real
from pathlib import Path
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tetherdyn.cable.ends import EndDrive, ExternalEnd, encode_end, end_condition
from tetherdyn.cable.events import CONVERGED, DAMPED, LUMPED, line_event
from tetherdyn.cable.results import LineEvent
from tetherdyn.cable.simulate import PreparedLine, prepare_line
from tetherdyn.cable.statics import kernel_env
from tetherdyn.cable.step import line_step, worst_place
from tetherdyn.coupling.checkpoint import (
    KernelCheckpoint,
    inputs_digest,
    kernel_state,
    restore,
    snapshot,
)
from tetherdyn.enums import event_name
from tetherdyn.errors import ConvergenceError, InputError
from tetherdyn.io.case import build_environment, load_case
from tetherdyn.io.mooring_records import LineSnapshot, MooringRun, MooringState, MooringStepError
from tetherdyn.kinematics.rigid_path import body_points
from tetherdyn.model.case import Case
from tetherdyn.model.compile import compile_solver
from tetherdyn.model.compile_lines import (
    BuoyAttachedEnd,
    CompiledLine,
    CoupledPointEnd,
    VesselPointEnd,
    compile_lines,
    compile_seabed,
    coupled_point_names,
    hosted_vessel_names,
)

__all__ = ["LineSnapshot", "Mooring", "MooringRun", "MooringState", "MooringStepError"]

#: Time step used to lay the lines out for the statics of :meth:`Mooring.init` when the
#: mooring's time step is not known yet (the first step lays them out again for its own) [s].
PROVISIONAL_DT = 0.1
#: A host time ``t`` within this fraction of the step of the time the mooring has reached is
#: that time (sums of steps round off) [-].
TIME_SLACK = 1e-6

#: Line events of a step whose dynamics did not converge (:class:`MooringStepError`): the
#: best iterate accepted, a non-finite start, or the line restarted from its static
#: equilibrium at the new time (its dynamics lost at that step).
FAILURES = ("no_convergence", "non_finite", "quasi_static_restart")

#: The host's values a checkpoint keeps with the lines' arrays.
HostValues = namedtuple("HostValues", "time r v pose rate n_steps")
#: The arrays of one line the step kernel reads and writes.
LineArrays = namedtuple("LineArrays", "props state work")


@dataclass
class _Line:
    """A line of the mooring: its compiled form and how each end is driven."""

    spec: CompiledLine
    slots: tuple[int, int]  # coupled point of (start, end), -1: not on one
    drives: tuple[EndDrive, EndDrive]
    bodies: tuple[int, int] = (-1, -1)  # vessel the host moves of (start, end), -1: not on one
    rests: tuple[NDArray[np.float64], NDArray[np.float64]] = field(
        default_factory=lambda: (np.zeros(3), np.zeros(3)))  # their positions at zero pose
    prep: PreparedLine | None = None
    val: tuple[NDArray[np.float64], NDArray[np.float64]] = field(
        default_factory=lambda: (np.zeros(3), np.zeros(3)))  # the end values of a step


def _coupled_order(case: Case) -> list[str]:
    """The coupled points' order: MoorDyn's for a deck (its POINTS section), else the case's."""
    names = coupled_point_names(case)
    src = case.source
    if src is not None:
        from tetherdyn.io.moordyn_deck import is_moordyn_deck, read_deck

        if Path(src).is_file() and is_moordyn_deck(Path(src)):
            from tetherdyn.io.moordyn_case import coupled_point_order

            order = [n for n in coupled_point_order(read_deck(Path(src))) if n in names]
            return order + [n for n in names if n not in order]
    return names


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
        settings = compile_solver(case)
        self._alpha = float(settings.alpha)
        self._scheme = None if settings.line_scheme == "auto" else settings.line_scheme
        self._tol, self._max_iter = float(settings.tolerance), int(settings.max_iterations)
        self._n_segments = settings.n_segments
        self._dt = float(dt) if dt is not None else settings.time_step
        self._env = kernel_env(build_environment(case))
        self._seabed = compile_seabed(case)
        self.points = tuple(_coupled_order(case))
        self.bodies = tuple(hosted_vessel_names(case))
        slot = {name: i for i, name in enumerate(self.points)}
        body = {name: i for i, name in enumerate(self.bodies)}
        self._frames = [(np.array(case.vessels[b].reference_point, dtype=float),
                         case.vessels[b].rotation) for b in self.bodies]
        self._lines: list[_Line] = []
        for i, cl in enumerate(compile_lines(case)):
            slots = []
            on_body = [body[e.vessel] if isinstance(e, VesselPointEnd) else -1
                       for e in (cl.start, cl.end)]
            rests = tuple(np.array(e.rest, dtype=float) if isinstance(e, VesselPointEnd)
                          else np.zeros(3) for e in (cl.start, cl.end))
            for which, end in (("start", cl.start), ("end", cl.end)):
                if isinstance(end, BuoyAttachedEnd):
                    raise InputError(f"lines[{i}].{which}.kind", "buoy",
                                     "an end a Mooring drives: coupled (moved by the host), "
                                     "anchor, fixed, sinusoidal, tabulated or force (a buoy "
                                     "end is a coupled run's: tetherdyn run)")
                slots.append(slot[end.point] if isinstance(end, CoupledPointEnd) else -1)
            drives = (encode_end(cl.start, f"lines[{i}].start"),
                      encode_end(cl.end, f"lines[{i}].end"))
            self._lines.append(_Line(cl, (slots[0], slots[1]), drives,
                                     (on_body[0], on_body[1]), (rests[0], rests[1])))
        self.line_names = tuple(ln.spec.name for ln in self._lines)
        self.events: list[LineEvent] = []
        n, nb = len(self.points), len(self.bodies)
        self._host = HostValues(np.zeros(1), np.zeros((n, 3)), np.zeros((n, 3)),
                                np.zeros((nb, 6)), np.zeros((nb, 6)), np.zeros(1, np.int64))
        self._pose0 = np.array([case.vessels[b].initial_pose for b in self.bodies],
                               dtype=float).reshape(nb, 6)
        self._r0 = np.zeros((n, 3))
        self._laid_dt: float | None = None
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
        self._lay_out(self._dt if self._dt is not None else PROVISIONAL_DT, r, pose)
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

    def _end_position(self, ln: _Line, k: int, r: NDArray[np.float64],
                      pose: NDArray[np.float64]) -> NDArray[np.float64] | None:
        """Where the host puts end ``k`` of line ``ln`` [m] (``None``: the case drives it)."""
        if ln.slots[k] >= 0:
            return r[ln.slots[k]]
        b = ln.bodies[k]
        if b >= 0:
            ref, order = self._frames[b]
            return body_points(pose[b], ref, ln.rests[k], order)[0]
        return None

    def _lay_out(self, dt: float, r: NDArray[np.float64], pose: NDArray[np.float64]) -> None:
        """Compile every line for time step ``dt``, at rest in statics with the points at r
        and the vessels at ``pose``."""
        for ln in self._lines:
            cl = ln.spec
            ends = []
            for k, e in enumerate((cl.start, cl.end)):
                at = self._end_position(ln, k, r, pose)
                ends.append(e if at is None else ExternalEnd(at))
            try:
                ln.prep = prepare_line(cl.line_type, cl.length, self._env, ends[0], ends[1], dt,
                                       cl.n_points, self._alpha, self._seabed,
                                       n_segments=self._n_segments, scheme=self._scheme)
            except ConvergenceError as exc:
                raise ConvergenceError(f"line {cl.name}: {exc}") from None
        self._laid_dt = dt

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
        if self._laid_dt != self._dt:
            self._lay_out(self._dt, self._r0, self._pose0)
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
            for ln in self._lines:
                self._step_line(ln, pos, pose, t_new, h, failures)
        self._host.time[0] = float(t) + dt
        self._host.r[:] = r1
        self._host.v[:] = v1
        self._host.pose[:] = q1
        self._host.rate[:] = w1
        self._host.n_steps[0] += 1
        if failures and self.on_failure == "raise":
            raise MooringStepError(failures)
        return self.forces()

    def _step_line(self, ln: _Line, pos: NDArray[np.float64], pose: NDArray[np.float64],
                   t_new: float, h: float,
                   failures: list[tuple[float, str, str, float]]) -> None:
        """One line step of line ``ln`` to ``t_new`` (:func:`~tetherdyn.cable.step.line_step`)."""
        prep = ln.prep
        assert prep is not None
        bcs = []
        for k in range(2):
            val, at = ln.val[k], self._end_position(ln, k, pos, pose)
            if at is not None:
                val[:] = at
                bcs.append(0)
            else:
                d = ln.drives[k]
                bc, x, y, z = end_condition(d.code, d.par, d.table, t_new)
                val[0], val[1], val[2] = x, y, z
                bcs.append(int(bc))
        st, _, res = line_step(prep.props, self._env, prep.state, prep.work, t_new, h,
                               self._alpha, bcs[0], ln.val[0], bcs[1], ln.val[1], self._tol,
                               self._max_iter)
        st = int(st)
        if st == CONVERGED:
            return
        kind = event_name(int(line_event(st)), line_run=True)
        name = ln.spec.name
        where = math.nan
        if st not in (DAMPED, LUMPED) and kind == "no_convergence":
            where = float(worst_place(prep.props, self._env, prep.state, prep.work, t_new, h,
                                      self._alpha, bcs[0], ln.val[0], bcs[1], ln.val[1]))
        place = f", s = {where:.6g} m" if math.isfinite(where) else ""
        self.events.append(LineEvent(t_new, where, kind, f"{kind} of line {name} at t = "
                                     f"{t_new:.6g} s{place} (scaled residual {res:.3g})"))
        if kind in FAILURES:
            failures.append((t_new, name, kind, float(res)))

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
        ends = np.empty((n + 1, len(self._lines), 2, 3))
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
        out = np.empty((len(self._lines), 2, 3))
        for i, ln in enumerate(self._lines):
            assert ln.prep is not None
            y = ln.prep.state.ynode
            out[i, 0] = y[0, 3:6]
            out[i, 1] = -y[-1, 3:6]
        return out

    def body_forces(self) -> NDArray[np.float64]:
        """Force and moment of the lines on each vessel the host moves, about its reference
        point where the pose puts it, global axes [N, N m], (n_bodies, 6):
        :math:`\\mathbf F = \\sum_i \\mathbf f_i`,
        :math:`\\mathbf M = \\sum_i (\\mathbf r_i - \\mathbf c - \\mathbf d) \\times \\mathbf f_i`
        over the line ends on it (MoorDyn's coupled-body force, without its bodies' own
        weight and inertia)."""
        self._require("body_forces", ("ready",))
        out = np.zeros((len(self.bodies), 6))
        ends = self.end_forces()
        for i, ln in enumerate(self._lines):
            assert ln.prep is not None
            y = ln.prep.state.ynode
            for k, node in ((0, 0), (1, -1)):
                b = ln.bodies[k]
                if b < 0:
                    continue
                ref = self._frames[b][0] + self._host.pose[b, 0:3]
                out[b, 0:3] += ends[i, k]
                out[b, 3:6] += np.cross(y[node, 0:3] - ref, ends[i, k])
        return out

    def forces(self) -> NDArray[np.float64]:
        """Force of the lines on each coupled point at the last time level [N], (n_coupled, 3):
        the sum over the lines that end there."""
        self._require("forces", ("ready",))
        f = np.zeros((len(self.points), 3))
        for ln in self._lines:
            assert ln.prep is not None
            y = ln.prep.state.ynode
            if ln.slots[0] >= 0:
                f[ln.slots[0]] += y[0, 3:6]
            if ln.slots[1] >= 0:
                f[ln.slots[1]] -= y[-1, 3:6]
        return f

    def tensions(self) -> NDArray[np.float64]:
        """Tension magnitude at each line's start and end [N], (n_lines, 2), in the order of
        :attr:`line_names`."""
        self._require("tensions", ("ready",))
        out = np.empty((len(self._lines), 2))
        for i, ln in enumerate(self._lines):
            assert ln.prep is not None
            y = ln.prep.state.ynode
            out[i] = np.linalg.norm(y[0, 3:6]), np.linalg.norm(y[-1, 3:6])
        return out

    def state(self) -> MooringState:
        """The mooring at its last time level: coupled points and every line's shape."""
        self._require("state", ("ready",))
        lines = []
        for ln in self._lines:
            assert ln.prep is not None
            props, st = ln.prep.props, ln.prep.state
            k = props.outn
            ns = st.ynode.shape[0] - 1
            lines.append(LineSnapshot(
                ln.spec.name, props.sub_s[k].copy(), st.ynode[k, 0:3].copy(),
                st.hist[2 * ns + k, 3:6].copy(), np.linalg.norm(st.ynode[k, 3:6], axis=1)))
        return MooringState(self.time, self.points, self._host.r.copy(), self._host.v.copy(),
                            self.forces(), tuple(lines), self.bodies, self._host.pose.copy(),
                            self.body_forces())

    # -- checkpoints ----------------------------------------------------------------------------

    def _live(self) -> dict[str, NDArray[Any]]:
        legs = []
        for ln in self._lines:
            assert ln.prep is not None
            legs.append(LineArrays(ln.prep.props, ln.prep.state, ln.prep.work))
        return kernel_state(self._host, legs, r0=self._r0, pose0=self._pose0)

    def _digest(self) -> str:
        parts: list[Any] = [self._env, np.array([self._laid_dt or 0.0, self._alpha, self._tol,
                                                 self._max_iter]), "|".join(self.points)]
        parts += [ln.prep.props for ln in self._lines if ln.prep is not None]
        return inputs_digest(*parts)

    def checkpoint(self) -> KernelCheckpoint:
        """A copy of everything the mooring carries from step to step (for :meth:`restore`).

        Only after a step: before it, the lines' layout may still change (see the module
        docstring's time step).
        """
        self._require("checkpoint", ("ready",))
        if self._laid_dt != self._dt:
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
        if self._laid_dt != self._dt and self._dt is not None:
            self._lay_out(self._dt, self._r0, self._pose0)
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
        for ln in self._lines:
            ln.prep = None
        self._state = "closed"
