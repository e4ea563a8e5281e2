"""The lines of a host-stepped mooring (:class:`tetherdyn.io.mooring.Mooring`) and how each end
is driven: by the host (a coupled point, a point of a vessel the host moves) or by the case (an
anchor, a prescribed motion, a vessel's motion table, a force). An end on a vessel with a motion
table is put on the rigid body at each step's own time (the table's pose interpolated there,
:func:`tetherdyn.kinematics.rigid_path.pose_at`), whatever the mooring's time step.

Every line is compiled for the mooring's time step (:func:`tetherdyn.cable.simulate.
prepare_line`) and advanced by :func:`tetherdyn.cable.step.line_step`, the step that
:func:`tetherdyn.cable.step.run_line` loops over for :func:`tetherdyn.cable.simulate.
simulate_line`.
"""

from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from tetherdyn.cable.ends import EndDrive, ExternalEnd, encode_end, end_condition
from tetherdyn.cable.events import CONVERGED, DAMPED, LUMPED, line_event
from tetherdyn.cable.results import LineEvent
from tetherdyn.cable.simulate import PreparedLine, prepare_line
from tetherdyn.cable.statics import kernel_env
from tetherdyn.cable.step import line_step, worst_place
from tetherdyn.enums import event_name
from tetherdyn.errors import ConvergenceError, InputError
from tetherdyn.io.case import build_environment
from tetherdyn.io.mooring_records import LineSnapshot
from tetherdyn.kinematics.rigid_path import body_points, pose_at
from tetherdyn.model.case import Case
from tetherdyn.model.compile import compile_solver
from tetherdyn.model.compile_lines import (
    BuoyAttachedEnd,
    CompiledLine,
    CoupledPointEnd,
    OnVessel,
    VesselPathEnd,
    VesselPointEnd,
    compile_lines,
    compile_seabed,
    coupled_point_names,
    hosted_vessel_names,
)

__all__ = ["FAILURES", "LineArrays", "MooringLines"]

#: Line events of a step whose dynamics did not converge
#: (:class:`~tetherdyn.io.mooring_records.MooringStepError`): the best iterate accepted, a
#: non-finite start, or the line restarted from its static equilibrium at the new time (its
#: dynamics lost at that step).
FAILURES = ("no_convergence", "non_finite", "quasi_static_restart")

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
    tabled: tuple[str, str] = ("", "")  # vessel with a motion table of (start, end), "": none
    prep: PreparedLine | None = None
    val: tuple[NDArray[np.float64], NDArray[np.float64]] = field(
        default_factory=lambda: (np.zeros(3), np.zeros(3)))  # the end values of a step
    outcome: tuple[int, int, float] = (0, 0, 0.0)  # last step: status, iterations, residual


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


class MooringLines:
    """The lines of a case, compiled for a Mooring: the names of the coupled points
    (:attr:`points`) and of the vessels the host moves (:attr:`bodies`), each line's ends.

    Raises
    ------
    InputError
        A line end of kind buoy (a Mooring has no buoy).
    """

    def __init__(self, case: Case) -> None:
        settings = compile_solver(case)
        self.alpha = float(settings.alpha)
        self.scheme = None if settings.line_scheme == "auto" else settings.line_scheme
        self.tol, self.max_iter = float(settings.tolerance), int(settings.max_iterations)
        self.n_segments = settings.n_segments
        self.time_step = settings.time_step
        self.env = kernel_env(build_environment(case))
        self.seabed = compile_seabed(case)
        self.points = tuple(_coupled_order(case))
        self.bodies = tuple(hosted_vessel_names(case))
        slot = {name: i for i, name in enumerate(self.points)}
        body = {name: i for i, name in enumerate(self.bodies)}
        self.frames = [(np.array(case.vessels[b].reference_point, dtype=float),
                        case.vessels[b].rotation) for b in self.bodies]
        self.initial_pose = np.array([case.vessels[b].initial_pose for b in self.bodies],
                                     dtype=float).reshape(len(self.bodies), 6)
        # the vessels with a motion table: times, poses, reference point, rotation order
        self.tables = {n: (*v.arrays(), np.array(v.reference_point, dtype=float), v.rotation)
                       for n, v in case.vessels.items() if not v.hosted}
        self.lines: list[_Line] = []
        for i, cl in enumerate(compile_lines(case)):
            slots = []
            on_body = [body[e.vessel] if isinstance(e, VesselPointEnd) else -1
                       for e in (cl.start, cl.end)]
            rests = tuple(np.array(e.rest, dtype=float)
                          if isinstance(e, OnVessel)
                          else np.zeros(3) for e in (cl.start, cl.end))
            tabled = tuple(e.vessel if isinstance(e, VesselPathEnd) else ""
                           for e in (cl.start, cl.end))
            for which, end in (("start", cl.start), ("end", cl.end)):
                if isinstance(end, BuoyAttachedEnd):
                    raise InputError(f"lines[{i}].{which}.kind", "buoy",
                                     "an end a Mooring drives: coupled (moved by the host), "
                                     "anchor, fixed, sinusoidal, tabulated, vessel or force "
                                     "(a buoy end is a coupled run's: tetherdyn run)")
                slots.append(slot[end.point] if isinstance(end, CoupledPointEnd) else -1)
            drives = (encode_end(cl.start, f"lines[{i}].start"),
                      encode_end(cl.end, f"lines[{i}].end"))
            self.lines.append(_Line(cl, (slots[0], slots[1]), drives,
                                    (on_body[0], on_body[1]), (rests[0], rests[1]),
                                    tabled=(tabled[0], tabled[1])))
        self.names = tuple(ln.spec.name for ln in self.lines)
        self.laid_dt: float | None = None

    def end_position(self, ln: _Line, k: int, r: NDArray[np.float64],
                     pose: NDArray[np.float64], t: float) -> NDArray[np.float64] | None:
        """Where end ``k`` of line ``ln`` is at time ``t`` [m] when the host or a vessel's
        motion table puts it (``None``: the end's own drive, :func:`~tetherdyn.cable.ends.
        end_condition`): a coupled point at ``r``, a point of a vessel the host moves at its
        ``pose``, a point of a vessel with a table on the rigid body at the table's pose at t
        (exact at any t, not the chords between the compiled path's samples)."""
        if ln.slots[k] >= 0:
            return r[ln.slots[k]]
        b = ln.bodies[k]
        if b >= 0:
            ref, order = self.frames[b]
            return body_points(pose[b], ref, ln.rests[k], order)[0]
        if ln.tabled[k]:
            times, poses, ref, order = self.tables[ln.tabled[k]]
            q = pose_at(times, poses, np.array([t]))[0]
            return body_points(q, ref, ln.rests[k], order)[0]
        return None

    def lay_out(self, dt: float, r: NDArray[np.float64], pose: NDArray[np.float64]) -> None:
        """Compile every line for time step ``dt``, at rest in statics with the points at r
        and the vessels at ``pose``.

        Raises
        ------
        ConvergenceError
            A line's statics did not converge (the message names the line).
        """
        for ln in self.lines:
            cl = ln.spec
            ends = []
            for k, e in enumerate((cl.start, cl.end)):
                at = self.end_position(ln, k, r, pose, 0.0)
                ends.append(e if at is None else ExternalEnd(at))
            try:
                ln.prep = prepare_line(cl.line_type, cl.length, self.env, ends[0], ends[1], dt,
                                       cl.n_points, self.alpha, self.seabed,
                                       n_segments=self.n_segments, scheme=self.scheme)
            except ConvergenceError as exc:
                raise ConvergenceError(f"line {cl.name}: {exc}") from None
            ln.outcome = (0, 0, 0.0)
        self.laid_dt = dt

    def advance(self, r: NDArray[np.float64], pose: NDArray[np.float64], t_new: float,
                h: float, events: list[LineEvent],
                failures: list[tuple[float, str, str, float]]) -> None:
        """One line step of every line to ``t_new`` [s], ``h`` [s] long, the host's points at
        ``r`` and its vessels at ``pose``; its events go to ``events``, and those of
        :data:`FAILURES` as (time, line, kind, residual) to ``failures`` too."""
        for ln in self.lines:
            self._step(ln, r, pose, t_new, h, events, failures)

    def _step(self, ln: _Line, r: NDArray[np.float64], pose: NDArray[np.float64],
              t_new: float, h: float, events: list[LineEvent],
              failures: list[tuple[float, str, str, float]]) -> None:
        prep = ln.prep
        assert prep is not None
        bcs = []
        for k in range(2):
            val, at = ln.val[k], self.end_position(ln, k, r, pose, t_new)
            if at is not None:
                val[:] = at
                bcs.append(0)
            else:
                d = ln.drives[k]
                bc, x, y, z = end_condition(d.code, d.par, d.table, t_new)
                val[0], val[1], val[2] = x, y, z
                bcs.append(int(bc))
        st, its, res = line_step(prep.props, self.env, prep.state, prep.work, t_new, h,
                               self.alpha, bcs[0], ln.val[0], bcs[1], ln.val[1], self.tol,
                               self.max_iter)
        st = int(st)
        ln.outcome = (st, int(its), float(res))
        if st == CONVERGED:
            return
        kind = event_name(int(line_event(st)), line_run=True)
        name = ln.spec.name
        where = math.nan
        if st not in (DAMPED, LUMPED) and kind == "no_convergence":
            where = float(worst_place(prep.props, self.env, prep.state, prep.work, t_new, h,
                                      self.alpha, bcs[0], ln.val[0], bcs[1], ln.val[1]))
        place = f", s = {where:.6g} m" if math.isfinite(where) else ""
        events.append(LineEvent(t_new, where, kind, f"{kind} of line {name} at t = "
                                f"{t_new:.6g} s{place} (scaled residual {res:.3g})"))
        if kind in FAILURES:
            failures.append((t_new, name, kind, float(res)))

    def case_points(self) -> NDArray[np.float64]:
        """Where the case puts each coupled point [m], (n_coupled, 3): its ends' ``position``
        (where statics and runs without a host hold it)."""
        out = np.zeros((len(self.points), 3))
        for ln in self.lines:
            for k, end in enumerate((ln.spec.start, ln.spec.end)):
                if ln.slots[k] >= 0:
                    assert isinstance(end, CoupledPointEnd)
                    out[ln.slots[k]] = end.position
        return out

    def outcomes(self) -> tuple[NDArray[np.int32], NDArray[np.int32], NDArray[np.float64]]:
        """Of each line's last step: its status (:class:`tetherdyn.enums.LineStatus`), Newton
        iterations and scaled residual, (n_lines,) each (zeros before the first step)."""
        rows = [ln.outcome for ln in self.lines]
        return (np.array([r[0] for r in rows], dtype=np.int32),
                np.array([r[1] for r in rows], dtype=np.int32),
                np.array([r[2] for r in rows], dtype=np.float64))

    def _ynode(self, ln: _Line) -> NDArray[np.float64]:
        assert ln.prep is not None
        return ln.prep.state.ynode

    def end_forces(self) -> NDArray[np.float64]:
        """Force of each line on what holds its start and its end [N], (n_lines, 2, 3):
        :math:`+\\mathbf T(0)` and :math:`-\\mathbf T(L)`."""
        out = np.empty((len(self.lines), 2, 3))
        for i, ln in enumerate(self.lines):
            y = self._ynode(ln)
            out[i, 0] = y[0, 3:6]
            out[i, 1] = -y[-1, 3:6]
        return out

    def point_forces(self) -> NDArray[np.float64]:
        """Force of the lines on each coupled point [N], (n_coupled, 3): the sum over the
        lines that end there."""
        f = np.zeros((len(self.points), 3))
        ends = self.end_forces()
        for i, ln in enumerate(self.lines):
            for k in range(2):
                if ln.slots[k] >= 0:
                    f[ln.slots[k]] += ends[i, k]
        return f

    def body_forces(self, pose: NDArray[np.float64]) -> NDArray[np.float64]:
        """Force and moment of the lines on each vessel the host moves at ``pose``, about its
        reference point where the pose puts it, global axes [N, N m], (n_bodies, 6):
        :math:`\\mathbf F = \\sum_i \\mathbf f_i`,
        :math:`\\mathbf M = \\sum_i (\\mathbf r_i - \\mathbf c - \\mathbf d) \\times
        \\mathbf f_i` over the line ends on it."""
        out = np.zeros((len(self.bodies), 6))
        ends = self.end_forces()
        for i, ln in enumerate(self.lines):
            y = self._ynode(ln)
            for k, node in ((0, 0), (1, -1)):
                b = ln.bodies[k]
                if b < 0:
                    continue
                ref = self.frames[b][0] + pose[b, 0:3]
                out[b, 0:3] += ends[i, k]
                out[b, 3:6] += np.cross(y[node, 0:3] - ref, ends[i, k])
        return out

    def tensions(self) -> NDArray[np.float64]:
        """Tension magnitude at each line's start and end [N], (n_lines, 2)."""
        return np.linalg.norm(self.end_forces(), axis=-1)

    def snapshots(self) -> tuple[LineSnapshot, ...]:
        """Every line at its output points, at the last time level."""
        out = []
        for ln in self.lines:
            assert ln.prep is not None
            props, st = ln.prep.props, ln.prep.state
            k = props.outn
            ns = st.ynode.shape[0] - 1
            out.append(LineSnapshot(
                ln.spec.name, props.sub_s[k].copy(), st.ynode[k, 0:3].copy(),
                st.hist[2 * ns + k, 3:6].copy(), np.linalg.norm(st.ynode[k, 3:6], axis=1)))
        return tuple(out)

    def arrays(self) -> list[LineArrays]:
        """The arrays every line carries from step to step (for a checkpoint)."""
        out = []
        for ln in self.lines:
            assert ln.prep is not None
            out.append(LineArrays(ln.prep.props, ln.prep.state, ln.prep.work))
        return out

    def digest_parts(self) -> list[Any]:
        """What the lines are compiled from, for :func:`tetherdyn.coupling.checkpoint.
        inputs_digest`: the sea, the controls, the points and every line's properties."""
        parts: list[Any] = [self.env, np.array([self.laid_dt or 0.0, self.alpha, self.tol,
                                                self.max_iter]), "|".join(self.points),
                            "|".join(self.bodies)]
        return parts + [ln.prep.props for ln in self.lines if ln.prep is not None]

    def release(self) -> None:
        """Drop the compiled lines."""
        for ln in self.lines:
            ln.prep = None
