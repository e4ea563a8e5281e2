"""A case of mooring lines without a buoy, run by ``tetherdyn run`` through :class:`tetherdyn.
io.mooring.Mooring`: the lines' results in the layout of a coupled run's file.

A case with ``lines`` and no ``buoy`` (a line or a mooring driven by anchors, prescribed
motions, vessels' motion tables or forces; coupled points held at their ``position``) is the
:class:`~tetherdyn.io.mooring.Mooring` of the case stepped alone: :func:`prepare_lines` lays
the lines out in statics at t = 0 (:meth:`Mooring.init` at the case's points), and
:func:`run_lines` steps it with the case's time step, handing the run over in blocks of steps,
each a chunk of :data:`tetherdyn.model.result.CHUNK_KEYS` that
:class:`tetherdyn.io.netcdf.ResultWriter` appends to the file as it comes. Each line steps
through :func:`tetherdyn.cable.step.line_step`, the compiled step of
:func:`tetherdyn.cable.simulate.simulate_line`'s loop, so the file holds that run's numbers.

The file has a coupled run's line variables (``tension``, ``tension_vector``,
``line_iterations``, ``line_residual``, ``line_status``, ``not_converged``, the shape snapshots
and the events) and none of the buoy's (docs/outputs.md, "Lines without a buoy"). A line step
the direct method did not converge (its event ``line_no_convergence``, ``line_non_finite`` or
``line_quasi_static_restart``) makes its time row ``not_converged`` and counts in the run's
``n_unconverged``; a step a retry took (``line_damped_step``, ``line_lumped_step``) is a
fallback, as in a coupled run (:mod:`tetherdyn.io.health`).
"""

from __future__ import annotations

import json
import time as _time
from collections import Counter
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from tetherdyn.cable.events import line_event
from tetherdyn.coupling.options import CouplingOptions
from tetherdyn.coupling.results import next_block_size, run_message
from tetherdyn.coupling.scaffold import FIRST_BLOCK
from tetherdyn.enums import LINE_STEP_OK, event_name
from tetherdyn.errors import InputError
from tetherdyn.io.mooring import Mooring
from tetherdyn.io.signals import StopRequested
from tetherdyn.model.case import Case
from tetherdyn.model.compile import SolverSettings, compile_solver
from tetherdyn.model.result import ResultLayout

__all__ = ["LinesSummary", "PreparedLines", "is_lines_run", "prepare_lines", "run_lines"]

#: Target wall time of a block [s], as the coupled loops' default.
BLOCK_SECONDS = float(CouplingOptions.block_seconds)
#: Line statuses of a valid step (converged, damped or lumped), as an array.
_STEP_OK = np.array(LINE_STEP_OK, dtype=np.int32)


def is_lines_run(attrs: Mapping[str, Any]) -> bool:
    """Whether a result file's global attributes are those of a run of lines without a buoy
    (its ``settings`` say ``"run": "lines"``)."""
    try:
        return json.loads(str(attrs.get("settings", "{}"))).get("run") == "lines"
    except (ValueError, AttributeError):
        return False


@dataclass(frozen=True)
class LinesSummary:
    """How a run of lines ended (read by :func:`tetherdyn.io.health.run_health`).

    Attributes
    ----------
    status : int
        0: the run reached its end.
    message : str
        What happened, for the file's ``status_message``.
    n_steps : int
        Steps computed (t = 0 not included).
    n_unconverged : int
        Steps where a line step did not converge by the direct method.
    event_counts : dict
        Every event of the run by kind.
    """

    status: int
    message: str
    n_steps: int
    n_unconverged: int
    event_counts: dict[str, int] = field(default_factory=dict)
    n_corrector_only: int = 0  # no buoy: its corrector never runs
    n_events_lost: int = 0


@dataclass
class PreparedLines:
    """The lines of a case laid out in statics at t = 0, ready to step.

    Attributes
    ----------
    mooring : Mooring
        The case's lines, initialised at the case's coupled points.
    settings : SolverSettings
        The case's solver section.
    layout : ResultLayout
        Lines, their ends' kinds and output points, for the result file.
    time_step : float
        The lines' time step [s].
    """

    mooring: Mooring
    settings: SolverSettings
    layout: ResultLayout
    time_step: float

    def settings_record(self) -> dict[str, Any]:
        """The line solver's settings, for the file's ``settings`` attribute."""
        s = self.settings
        return {"run": "lines", "line_scheme": s.line_scheme, "alpha": float(s.alpha),
                "tolerance": float(s.tolerance), "max_iterations": int(s.max_iterations),
                "n_segments": s.n_segments}


def prepare_lines(case: Case, time_step: float) -> PreparedLines:
    """Compile the lines of ``case`` (no buoy) for ``time_step`` [s] and solve their statics
    at t = 0 with the coupled points at their ``position``.

    Raises
    ------
    InputError
        No line, or a line end the lines cannot drive alone (kind buoy).
    ConvergenceError
        A line's statics did not converge (the message names the line).
    """
    if not case.lines:
        raise InputError("lines", "none", "at least one line, or a buoy section: the case is a "
                         "sea alone, nothing to run (`tetherdyn waves` shows it)")
    m = Mooring.from_case(case, dt=time_step, on_failure="record")
    m.init(m.case_points())
    lines = case.lines
    layout = ResultLayout(tuple(m.line_names), tuple(str(ln.start.kind) for ln in lines),
                          tuple(str(ln.end.kind) for ln in lines),
                          tuple(snap.s for snap in m.snapshots()))
    return PreparedLines(m, compile_solver(case), layout, float(time_step))


def _shape_columns(m: Mooring, layout: ResultLayout) -> dict[str, NDArray[np.float64]]:
    """One shape snapshot of every line, NaN-padded to the layout's node dimension."""
    nl, nn = layout.n_legs, layout.n_nodes
    pos, vel = np.full((1, nl, nn, 3), np.nan), np.full((1, nl, nn, 3), np.nan)
    ten = np.full((1, nl, nn), np.nan)
    for i, snap in enumerate(m.snapshots()):
        k = snap.s.size
        pos[0, i, :k], vel[0, i, :k], ten[0, i, :k] = snap.position, snap.velocity, snap.tension
    return {"shape_position": pos, "shape_velocity": vel, "shape_tension": ten}


class _Block:
    """The rows of one block of steps, filled as the steps go."""

    def __init__(self, n: int, n_lines: int) -> None:
        self.time = np.empty(n)
        self.tension = np.empty((n, n_lines, 2, 3))
        self.status = np.zeros((n, n_lines), dtype=np.int32)
        self.iterations = np.zeros((n, n_lines), dtype=np.int32)
        self.residual = np.zeros((n, n_lines))
        self.shapes: list[tuple[float, dict[str, NDArray[np.float64]]]] = []
        self.events: list[dict[str, Any]] = []
        self.rows = 0

    def record(self, m: Mooring, t: float) -> None:
        """The mooring's time level ``t`` [s] as the next row."""
        k = self.rows
        ends = m.end_forces()  # +T(0) on the start, -T(L) on the terminal end
        self.time[k] = t
        self.tension[k, :, 0] = ends[:, 0]
        self.tension[k, :, 1] = -ends[:, 1]
        self.rows += 1

    def chunk(self, layout: ResultLayout, first: bool) -> dict[str, Any]:
        """The block as a chunk of :data:`tetherdyn.model.result.CHUNK_KEYS`."""
        n = self.rows
        st = self.status[:n]
        out: dict[str, Any] = {
            "time": self.time[:n], "tension": self.tension[:n], "line_status": st,
            "line_iterations": self.iterations[:n], "line_residual": self.residual[:n],
            "converged": np.all(np.isin(st, _STEP_OK), axis=1),
            "events": self.events}
        if first:
            nn = layout.n_nodes
            s = np.full((layout.n_legs, nn), np.nan)
            for i, si in enumerate(layout.node_arc_length):
                s[i, : si.size] = si
            out["shape_s"] = s
            out["shape_n_points"] = np.array([si.size for si in layout.node_arc_length])
        if self.shapes:
            out["shape_time"] = np.array([t for t, _ in self.shapes])
            for name in ("shape_position", "shape_velocity", "shape_tension"):
                out[name] = np.concatenate([cols[name] for _, cols in self.shapes])
        return out


def _step_events(m: Mooring, seen: int, t: float, status: NDArray[np.int32],
                 residual: NDArray[np.float64]) -> list[dict[str, Any]]:
    """The events of the step to ``t`` [s]: one per line whose step did not converge at once,
    in the coupled runs' vocabulary, with the Mooring's message (its events past ``seen``,
    one per such line in the lines' order)."""
    new = m.events[seen:]
    out = []
    for i in np.flatnonzero(status != 0):
        msg = new.pop(0).message if new else ""
        out.append({"time": t, "leg": int(i), "kind": event_name(int(line_event(status[i]))),
                    "value": float(residual[i]), "message": msg})
    return out


def run_lines(prep: PreparedLines, duration: float, shape_interval: float,
              on_chunk: Callable[[dict[str, Any]], None]) -> LinesSummary:
    """Step the lines of ``prep`` from t = 0 to ``duration`` [s], handing every block of steps
    to ``on_chunk`` (t = 0, the statics, is the first row); a line shape snapshot every
    ``shape_interval`` [s] (at least every step, a whole number of steps), t = 0 included.
    Coupled points stay at the case's positions and vessels the host would move at their
    ``initial_pose``. A stop signal or Ctrl-C during a block hands over the steps it has
    completed before it propagates."""
    m, layout, dt = prep.mooring, prep.layout, prep.time_step
    n_total = int(round(duration / dt))
    shape_every = max(1, int(round(shape_interval / dt)))
    run = _Stepping(m, np.zeros((len(m.points), 3)), m.state().body_pose)
    block = _Block(1 + min(FIRST_BLOCK, n_total), layout.n_legs)
    block.record(m, 0.0)
    block.shapes.append((0.0, _shape_columns(m, layout)))
    first = True
    while True:
        started = _time.perf_counter()
        try:
            for _ in range(block.time.size - block.rows):
                run.step(block, dt, layout, shape_every)
        except (KeyboardInterrupt, StopRequested):
            if block.rows:
                on_chunk(block.chunk(layout, first))
            raise
        elapsed = _time.perf_counter() - started
        on_chunk(block.chunk(layout, first))
        first = False
        if run.done >= n_total:
            break
        size = next_block_size(elapsed, block.rows, BLOCK_SECONDS)
        block = _Block(min(size, n_total - run.done), layout.n_legs)
    message = run_message(0, run.done, dt, run.n_bad, [], "the line's Newton iteration",
                          counts=run.counts)
    return LinesSummary(0, message, run.done, run.n_bad, dict(run.counts))


class _Stepping:
    """The steps of a run of lines: the mooring, what holds its host's ends, the counts."""

    def __init__(self, m: Mooring, still: NDArray[np.float64],
                 pose: NDArray[np.float64]) -> None:
        # coupled points at the case's positions and vessels the host would move at their
        # initial poses, at rest
        self.m, self.r, self.still, self.pose = m, m.case_points(), still, pose
        self.counts: Counter[str] = Counter()
        self.n_bad = self.done = 0

    def step(self, block: _Block, dt: float, layout: ResultLayout, shape_every: int) -> None:
        """One step of every line, recorded as the block's next row (its status and tensions
        whole, or not at all)."""
        m = self.m
        seen = len(m.events)
        m.step(self.r, self.still, m.time, dt, body_pose=self.pose)
        self.done += 1
        t = self.done * dt
        st, its, res = m.line_outcomes()
        events = _step_events(m, seen, t, st, res)
        del m.events[seen:]  # kept in the blocks' events: the list stays short
        k = block.rows
        block.status[k], block.iterations[k], block.residual[k] = st, its, res
        block.record(m, t)  # the row counts from here
        block.events.extend(events)
        if self.done % shape_every == 0:
            block.shapes.append((t, _shape_columns(m, layout)))
        self.counts.update(e["kind"] for e in events)
        self.n_bad += int(not np.all(np.isin(st, _STEP_OK)))
