"""What both coupled formulations share: the legs compiled at the initial pose, the event log,
and the loop that calls a formulation's compiled block kernel block by block.

A formulation (:mod:`tetherdyn.coupling.simulate`, large angle; :mod:`tetherdyn.coupling.
small_angle`) supplies only its step: a function that runs its kernel for ``nb`` steps into
fresh output rows and returns the rows and shapes it wrote and the block's chunk
(:data:`tetherdyn.coupling.results.CHUNK_KEYS`). :func:`run_blocks` sizes the blocks to take
about ``block_seconds`` of wall time each, attaches the shapes and the new events to every chunk
and hands it to ``on_chunk`` as the run goes, so a results writer stores each block before the
next is computed.

Events: every block gets a fresh event log that the block cannot overflow
(:func:`tetherdyn.coupling.event_tally.event_capacity`; the kernels' event counter
``counters[K_NEV]`` counts the block's events and is reset before each block), so every event
reaches its chunk; the run's :class:`~tetherdyn.coupling.event_tally.EventTally` counts them by
kind and keeps the first and the last ``kept_events`` for the summary.

Restarts: :class:`RunState` holds a run's live arrays by name
(:func:`tetherdyn.coupling.checkpoint.kernel_state`) with the digest of its compiled inputs; a
run asked for checkpoints attaches a copy of them to every chunk (``chunk["checkpoint"]``, a
:class:`~tetherdyn.coupling.checkpoint.KernelCheckpoint`), and a run given a
:class:`~tetherdyn.coupling.checkpoint.Restart` copies one back before its first block and
continues from there.
"""

from __future__ import annotations

import functools
import math
import time as _time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from tetherdyn.cable.ends import ExternalEnd, FixedEnd
from tetherdyn.cable.events import ST_OK
from tetherdyn.cable.options import LineSolverOptions
from tetherdyn.cable.properties import ElasticLaw, LineType
from tetherdyn.cable.rhs import P_TSLACK
from tetherdyn.cable.simulate import prepare_line
from tetherdyn.cable.state import CompiledLeg, backup_of
from tetherdyn.coupling.checkpoint import (
    KernelCheckpoint,
    Restart,
    kernel_state,
    restore,
    snapshot,
)
from tetherdyn.coupling.event_tally import EventTally, event_capacity
from tetherdyn.coupling.leg_list import leg_list
from tetherdyn.coupling.records import (
    K_NBAD,
    K_NEV,
    K_NRETRY,
    K_STATUS,
    K_STEP,
    EventArrays,
    ShapeRows,
)
from tetherdyn.coupling.results import (
    CHUNK_KEYS,
    EVENT_NAMES,
    RETRIED_KIND,
    UNCONVERGED_KINDS,
    CoupledEvent,
    CoupledRun,
    add_shapes,
    next_block_size,
    run_message,
)
from tetherdyn.coupling.runaway import RunawayBounds, first_runaway
from tetherdyn.coupling.system import CoupledSystem
from tetherdyn.enums import StepStatus
from tetherdyn.errors import InputError
from tetherdyn.kinematics.orientation import rotation_vectors_into, tait_bryan_into
from tetherdyn.waves.field import PackedEnv, empty_env

__all__ = ["FIRST_BLOCK", "BlockLoop", "CompiledLegs", "EventLog", "RunState", "check_window",
           "compile_legs", "run_blocks", "shape_rows", "summary_message"]

#: Steps of the first block (it includes the JIT warm-up; later blocks are sized by timing).
FIRST_BLOCK = 5


@dataclass
class CompiledLegs:
    """The legs of a coupled system compiled for the cable step at the initial pose.

    Attributes
    ----------
    legs : numba typed List of :class:`tetherdyn.cable.state.CompiledLeg`
        What the kernels take (one placeholder leg, never read, for a system without legs).
    items : list of CompiledLeg
        The same legs (same arrays) as a Python list, for reading them from Python: indexing
        the typed List from Python compiles its accessor, about 10 s per process.
    n_legs : int
    attachment : (max(n_legs, 1),) int
        Buoy attachment point of each leg.
    anchors : (max(n_legs, 1), 3) float
        Anchor positions [m].
    n_points : (n_legs,) int
        Output points of each leg.
    p_max : int
        Largest ``n_points`` (0 without legs).
    shape_s : (n_legs, p_max) float
        Unstretched arc length of the output points [m], nan-padded.
    segments : list of int
        Shooting segments of each leg.
    """

    legs: Any
    items: list[CompiledLeg]
    n_legs: int
    attachment: NDArray[np.int64]
    anchors: NDArray[np.float64]
    n_points: NDArray[np.int64]
    p_max: int
    shape_s: NDArray[np.float64]
    segments: list[int]

    def buoy_forces(self) -> NDArray[np.float64]:
        """Force of each leg on the buoy, -T(L), at the compiled state [N], (max(n, 1), 3)."""
        f = np.zeros((max(self.n_legs, 1), 3))
        for i in range(self.n_legs):
            f[i] = -self.items[i].state.ynode[-1, 3:6]
        return f

    def slack_flags(self) -> NDArray[np.int64]:
        """1 for each leg whose least node tension is below its slack threshold, else 0."""
        slack = np.zeros(max(self.n_legs, 1), dtype=np.int64)
        for i in range(self.n_legs):
            leg = self.items[i]
            tmin = np.min(np.linalg.norm(leg.state.ynode[:, 3:6], axis=1))
            slack[i] = 1 if tmin < leg.props.rp[P_TSLACK] else 0
        return slack


@functools.cache
def _placeholder_leg() -> CompiledLeg:
    """A leg of the kernels' types for a system without legs (never read)."""
    lt = LineType(diameter=0.01, mass_per_length=1.0, cdn=0.0, cdt=0.0, can=0.0,
                  law=ElasticLaw(1e6))
    prep = prepare_line(lt, 1.0, empty_env(10.0, 1000.0, 9.81), FixedEnd((0.0, 0.0, -5.0)),
                        ExternalEnd((0.0, 0.0, -4.0)), 1.0, 3)
    return CompiledLeg(prep.props, prep.state, prep.work, backup_of(prep.state))


def compile_legs(system: CoupledSystem, env: PackedEnv, points: NDArray[np.float64],
                 dt: float, line: LineSolverOptions) -> CompiledLegs:
    """Compile every leg between its anchor and its attachment point ``points[i]`` [m], each in
    its own static equilibrium (:func:`tetherdyn.cable.simulate.prepare_line`), for steps
    solved as ``line`` says."""
    items = []
    for i, lg in enumerate(system.legs):
        try:
            prep = prepare_line(lg.line_type, lg.length, env, FixedEnd(lg.anchor),
                                ExternalEnd(points[i]), float(dt), int(lg.n_points),
                                float(line.alpha), system.seabed, n_segments=line.n_segments,
                                substeps=line.substeps, scheme=line.scheme)
        except InputError as exc:
            raise InputError(f"system.legs[{i}]", getattr(exc, "value", lg), str(exc)) from exc
        items.append(CompiledLeg(prep.props, prep.state, prep.work, backup_of(prep.state)))
    n_legs = len(items)
    n_points = np.array([leg.props.outn.size for leg in items], dtype=np.int64)
    p_max = int(n_points.max()) if n_legs else 0
    shape_s = np.full((n_legs, p_max), np.nan)
    for i, leg in enumerate(items):
        shape_s[i, :n_points[i]] = leg.props.sub_s[leg.props.outn]
    return CompiledLegs(
        legs=leg_list(items if items else [_placeholder_leg()]), items=items, n_legs=n_legs,
        attachment=np.array([lg.attachment for lg in system.legs] or [0], dtype=np.int64),
        anchors=np.array([lg.anchor for lg in system.legs] or [[0.0, 0.0, 0.0]],
                         dtype=np.float64).reshape(-1, 3),
        n_points=n_points, p_max=p_max, shape_s=shape_s,
        segments=[int(leg.props.seg.size - 1) for leg in items])


@dataclass
class EventLog:
    """The kernels' event arrays of one block: time [s], leg (-1: buoy or coupling), kind
    (:class:`tetherdyn.enums.Event`) and value, for at most ``capacity`` events."""

    time: NDArray[np.float64]
    leg: NDArray[np.int64]
    kind: NDArray[np.int64]
    value: NDArray[np.float64]

    @classmethod
    def empty(cls, capacity: int) -> EventLog:
        return cls(np.zeros(capacity), np.zeros(capacity, dtype=np.int64),
                   np.zeros(capacity, dtype=np.int64), np.zeros(capacity))

    @property
    def arrays(self) -> EventArrays:
        """The arrays as the kernels take them."""
        return EventArrays(self.time, self.leg, self.kind, self.value)

    def events(self, lo: int, hi: int, names: list[str]) -> list[CoupledEvent]:
        """Events ``lo`` to ``hi`` (those stored), with ``names`` of the legs."""
        out = []
        for i in range(lo, min(hi, self.time.shape[0])):
            kind = EVENT_NAMES.get(int(self.kind[i]), "unknown")
            leg = int(self.leg[i])
            where = "buoy" if leg < 0 else names[leg]
            out.append(CoupledEvent(float(self.time[i]), leg, kind, float(self.value[i]),
                                    f"{kind} at t = {self.time[i]:.6g} s ({where}, value "
                                    f"{self.value[i]:.3g})"))
        return out


def shape_rows(rows: int, every: int, n_legs: int, p_max: int) -> ShapeRows:
    """Nan-filled :data:`tetherdyn.coupling.records.ShapeRows` for a block of ``rows`` rows
    with a snapshot every ``every`` steps (one unused slot if ``every`` is 0)."""
    n = (rows // every + 2) if every > 0 else 1
    legs, p = max(n_legs, 1), max(p_max, 1)
    return ShapeRows(np.zeros(n), np.full((n, legs, p, 3), np.nan),
                     np.full((n, legs, p), np.nan), np.full((n, legs, p, 3), np.nan))


#: A formulation's block: ``(nb, rows, shapes, log) -> (rows written, shapes written, chunk)``.
BlockStep = Callable[[int, int, ShapeRows, EventLog], tuple[int, int, dict]]


@dataclass
class BlockLoop:
    """What :func:`run_blocks` needs of a run besides its step.

    Attributes
    ----------
    n_total : int
        Steps of the run.
    counters : (N_K,) int
        The kernel's counters (:mod:`tetherdyn.coupling.records`), carried between blocks.
    legs : CompiledLegs
    names : list of str
        Leg names (for the events).
    shape_every : int
        Steps between line-shape snapshots (0: none).
    block_seconds : float
        Target wall time of a block [s].
    tally : EventTally
        The run's events, counted as the blocks come.
    first_row : int
        Output rows written before the first block (a restarted run's).
    checkpoint : callable or None
        ``checkpoint(rows)``: the run's :class:`KernelCheckpoint` once ``rows`` output rows are
        written, attached to every chunk (``None``: no checkpoints).
    runaway : RunawayBounds or None
        Speed and spin bounds checked on every block (:mod:`tetherdyn.coupling.runaway`;
        ``None``: no check).
    """

    n_total: int
    counters: NDArray[np.int64]
    legs: CompiledLegs
    names: list[str]
    shape_every: int
    block_seconds: float
    tally: EventTally
    first_row: int = 0
    checkpoint: Callable[[int], KernelCheckpoint] | None = None
    runaway: RunawayBounds | None = None


@dataclass
class RunState:
    """A run's live arrays between blocks, by name, its event tally and the rows it wrote.

    Attributes
    ----------
    live : dict of arrays
        :func:`~tetherdyn.coupling.checkpoint.kernel_state` of the run, with ``run.rows`` and
        ``run.tally`` (and any extra ``run.*`` array of the formulation).
    digest : str
        :func:`~tetherdyn.coupling.checkpoint.inputs_digest` of its compiled inputs.
    tally : EventTally
    rows : int
        Output rows written (non-zero for a restarted run).
    """

    live: dict[str, NDArray[Any]]
    digest: str
    tally: EventTally
    rows: int = 0

    @classmethod
    def start(cls, carried: Any, legs: CompiledLegs, digest: str, keep: int,
              restart: Restart | None, **extra: NDArray[Any]) -> RunState:
        """The state of a run about to start: as compiled, or restored from ``restart``
        (:func:`~tetherdyn.coupling.checkpoint.restore`, an :class:`InputError` if it is not
        this run's); ``extra`` are the formulation's own ``run.*`` arrays (updated in place
        by it)."""
        tally = EventTally(keep)
        live = kernel_state(carried, legs.items, rows=np.zeros(1, dtype=np.int64),
                            tally=tally.to_array(), **extra)
        if restart is None:
            return cls(live, digest, tally)
        restore(live, digest, restart.checkpoint)
        tally = EventTally.from_array(keep, live["run.tally"], restart.events)
        return cls(live, digest, tally, int(live["run.rows"][0]))

    def checkpoint(self, rows: int) -> KernelCheckpoint:
        """A copy of the live arrays once ``rows`` output rows are written."""
        self.live["run.rows"][0] = rows
        self.live["run.tally"][:] = self.tally.to_array()
        return snapshot(self.live, self.digest)

    def loop(self, n_total: int, counters: NDArray[np.int64], legs: CompiledLegs,
             names: list[str], shape_every: int, block_seconds: float,
             checkpoints: bool, runaway: RunawayBounds | None = None) -> BlockLoop:
        """The :class:`BlockLoop` of this run (checkpoints attached if ``checkpoints``, the
        blocks checked against ``runaway``)."""
        return BlockLoop(n_total, counters, legs, names, shape_every, block_seconds, self.tally,
                         self.rows, self.checkpoint if checkpoints else None, runaway)


def run_blocks(step: BlockStep, loop: BlockLoop,
               on_chunk: Callable[[dict], None] | None) -> int:
    """Run ``loop.n_total`` steps block by block; returns the steps done.

    The first block of a run from t = 0 also writes the initial state (one more row); a
    restarted run continues from its step ``counters[K_STEP]``. The run stops early when the
    kernel's status (``counters[K_STATUS]``) is not OK, or after a block whose motion is a
    runaway (``loop.runaway``: the status becomes runaway, with its event; the block's rows
    after the runaway row are dropped, and so are their steps from the counts of unconverged
    and retried steps, ``counters[K_NBAD]`` and ``counters[K_NRETRY]``). Each block logs its
    events into a fresh :class:`EventLog` it cannot overflow, with ``counters[K_NEV]`` reset
    first; they go to the block's chunk and to ``loop.tally``.
    """
    counters, legs = loop.counters, loop.legs
    done, first_row, block = int(counters[K_STEP]), loop.first_row, FIRST_BLOCK
    while True:
        nb = min(block, loop.n_total - done)
        rows = nb + (1 if done == 0 else 0)
        if nb <= 0 and rows <= 0:
            break
        shapes = shape_rows(rows, loop.shape_every, legs.n_legs, legs.p_max)
        log = EventLog.empty(event_capacity(rows, legs.n_legs))
        counters[K_NEV] = 0
        tic = _time.perf_counter()
        nrow, nsrow, chunk = step(nb, rows, shapes, log)
        wall = _time.perf_counter() - tic
        n_logged = int(counters[K_NEV])
        new_events = log.events(0, n_logged, loop.names)
        if loop.runaway is not None and counters[K_STATUS] == ST_OK:
            stop = _runaway_event(loop.runaway, chunk)
            if stop is not None:
                # the run ends at the first runaway row: what follows is not the physics
                nrow, nsrow, kept = _cut_at(chunk, stop, shapes, nsrow, new_events)
                _uncount_dropped(counters, new_events, stop.time)
                new_events = kept
                counters[K_STATUS] = StepStatus.RUNAWAY
                counters[K_STEP] = done + nrow - (1 if done == 0 else 0)
                n_logged = len(new_events)
        loop.tally.add(new_events, n_logged)
        add_shapes(chunk, shapes.time, shapes.position, shapes.velocity, shapes.tension,
                   nsrow, legs.n_legs, new_events, first_row)
        first_row += nrow
        done = int(counters[K_STEP])
        if loop.checkpoint is not None:
            chunk["checkpoint"] = loop.checkpoint(first_row)
        if on_chunk is not None:
            on_chunk(chunk)
        if counters[K_STATUS] != ST_OK or done >= loop.n_total:
            break
        block = next_block_size(wall, nb, loop.block_seconds)
    return done


def _runaway_event(bounds: RunawayBounds, chunk: dict) -> CoupledEvent | None:
    """The runaway event of a block's chunk (:func:`~tetherdyn.coupling.runaway.
    first_runaway`), or ``None``."""
    hit = first_runaway(bounds, chunk["time"], chunk["velocity"], chunk["omega_body"])
    if hit is None:
        return None
    t, kind, value, message = hit
    return CoupledEvent(t, -1, kind, value, message)


def _cut_at(chunk: dict, stop: CoupledEvent, shapes: ShapeRows, n_shapes: int,
            events: list[CoupledEvent]) -> tuple[int, int, list[CoupledEvent]]:
    """Cut a block's chunk after its row at ``stop.time`` (the runaway event's, which ends the
    events kept); returns the rows, the shapes and the events that stay."""
    times = chunk["time"]
    nrow = int(np.searchsorted(times, stop.time, side="right"))
    for key in CHUNK_KEYS:
        chunk[key] = chunk[key][:nrow]
    kept_shapes = int(np.searchsorted(shapes.time[:n_shapes], stop.time, side="right"))
    return nrow, kept_shapes, [e for e in events if e.time <= stop.time] + [stop]


def _uncount_dropped(counters: NDArray[np.int64], events: list[CoupledEvent],
                     t_stop: float) -> None:
    """Take the steps after ``t_stop`` [s], cut from a block at its runaway row, out of the
    kernel's running counts, so that the run's counts cover only the rows it keeps (those
    of its chunks and its file).

    The kernel counted every step of the block: ``counters[K_NBAD]`` once per step accepted
    without convergence, which logs at least one event of :data:`~tetherdyn.coupling.results.
    UNCONVERGED_KINDS` at its time, and ``counters[K_NRETRY]`` once per retried step, which
    logs one ``coupling_step_retried``. ``events`` are the block's events before the cut (a
    block's log holds them all, :func:`~tetherdyn.coupling.event_tally.event_capacity`).
    """
    dropped = [e for e in events if e.time > t_stop]
    counters[K_NBAD] -= len({e.time for e in dropped if e.kind in UNCONVERGED_KINDS})
    counters[K_NRETRY] -= sum(1 for e in dropped if e.kind == RETRIED_KIND)


def summary_message(status: int, done: int, dt: float, n_bad: int, tally: EventTally,
                    iteration: str, n_retry: int = 0) -> str:
    """:func:`tetherdyn.coupling.results.run_message` with the run's event counts, plus a note
    if a kernel logged more events than its block's log held."""
    msg = run_message(status, done, dt, n_bad, tally.events, iteration, n_retry,
                      counts=tally.counts)
    if tally.lost:
        msg += (f"; {tally.lost} of {tally.total} events were counted but not recorded (a "
                "block logged more than its log's capacity)")
    return msg


def check_window(dt: float, duration: float) -> None:
    """Check the time window both formulations take (their options check themselves when
    made, :mod:`tetherdyn.coupling.options`); an :class:`InputError` names the bad one."""
    if not (math.isfinite(dt) and dt > 0.0):
        raise InputError("dt", dt, "a finite number > 0")
    if not (math.isfinite(duration) and duration >= 0.0):
        raise InputError("duration", duration, "a duration >= 0 [s]")


# lint budget: the arguments of the run it wraps, passed through
def collect_run(run: Callable[..., Any], system: CoupledSystem, dt: float, duration: float,
                options: Any, initial: Any, on_chunk: Callable[[dict], None] | None
                ) -> CoupledRun:
    """Run ``run`` (:func:`tetherdyn.coupling.run_coupled` or
    :func:`tetherdyn.coupling.small_angle.run_small_angle`) and gather its blocks into one
    :class:`~tetherdyn.coupling.results.CoupledRun`, with the rotation vectors and Tait-Bryan
    angles of its quaternions and every event of the blocks; ``on_chunk`` still sees each
    block as it comes."""
    chunks: list[dict] = []

    def keep(ch: dict) -> None:
        chunks.append(ch)
        if on_chunk is not None:
            on_chunk(ch)

    summ = run(system, dt, duration, options, initial=initial, on_chunk=keep)
    cat = {k: np.concatenate([c[k] for c in chunks]) for k in CHUNK_KEYS}
    events = [e for c in chunks for e in c["events"]]
    for k in ("shape_time", "shape_position", "shape_velocity", "shape_tension"):
        cat[k] = np.concatenate([c[k] for c in chunks])
    q = np.ascontiguousarray(cat["quaternion"])
    rv = np.empty((q.shape[0], 3))
    tb = np.empty((q.shape[0], 3))
    rotation_vectors_into(q, rv)
    tait_bryan_into(q, tb)
    return CoupledRun(
        **cat, rotation_vector=rv, tait_bryan=tb, shape_s=summ.shape_s,
        shape_n_points=summ.shape_n_points, leg_names=summ.leg_names, events=events,
        n_unconverged=summ.n_unconverged, initial_residual=summ.initial_residual,
        status=summ.status, message=summ.message, settings=summ.settings,
        event_counts=dict(summ.event_counts))
