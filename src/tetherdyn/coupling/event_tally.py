"""The events of a coupled run, counted without a cap and kept at both ends: :class:`EventTally`.

The kernels log events into a fresh log for every block of steps, sized so that the block
cannot overflow it (:func:`event_capacity`); every event therefore reaches the block's chunk
(and the results file, which stores them all). What a run keeps in memory for its summary is
bounded: the count of every kind, the first ``keep`` and the last ``keep`` events.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from tetherdyn.coupling.results import CORRECTOR_KIND, EVENT_NAMES, UNCONVERGED_KINDS, CoupledEvent

__all__ = ["EVENTS_PER_STEP", "EventTally", "event_capacity"]

#: Most events a coupled step logs, per leg and besides the legs: each leg a line event and a
#: slack change (:func:`tetherdyn.coupling.kernel.log_leg_step`); the step at most three of its
#: own (large angle: buoy-line iteration and buoy corrector, or a buoy failure; small angle:
#: a retry, the Newton iteration or a non-finite state, and a runaway).
EVENTS_PER_STEP = {"per_leg": 2, "own": 3}

#: Event kind names in code order (the layout of :meth:`EventTally.to_array`).
_KINDS = tuple(EVENT_NAMES[k] for k in sorted(EVENT_NAMES))


def event_capacity(rows: int, n_legs: int) -> int:
    """Events a block of ``rows`` output rows can log: the slack start of every leg at t = 0
    and :data:`EVENTS_PER_STEP` for every step."""
    per_step = EVENTS_PER_STEP["own"] + EVENTS_PER_STEP["per_leg"] * n_legs
    return n_legs + max(rows, 0) * per_step


@dataclass
class EventTally:
    """Every event of a run counted by kind; the first and the last ``keep`` kept.

    Attributes
    ----------
    keep : int
        Events kept at each end of the run (0: counts only).
    total : int
        Events logged.
    counts : dict
        Events by kind name, complete.
    first, last : list, deque of CoupledEvent
        The first ``keep`` events, and the last ``keep`` of those after them (together every
        event when there are at most ``2 keep``).
    corrector_only_steps : int
        Steps with a ``buoy_corrector_not_converged`` event and none of
        :data:`~tetherdyn.coupling.results.UNCONVERGED_KINDS` (the loop's own count of
        unconverged steps does not hold them; :mod:`tetherdyn.io.health` adds them).
    lost : int
        Events counted by a kernel but not stored by it (a block logged more than
        :func:`event_capacity`; zero unless a kernel's events outgrow that bound).
    """

    keep: int
    total: int = 0
    counts: dict[str, int] = field(default_factory=dict)
    first: list[CoupledEvent] = field(default_factory=list)
    last: deque[CoupledEvent] = field(default_factory=deque)
    corrector_only_steps: int = 0
    lost: int = 0

    def __post_init__(self) -> None:
        self.last = deque(self.last, maxlen=self.keep)

    def add(self, events: Sequence[CoupledEvent], n_logged: int | None = None) -> None:
        """Count the events of one block (all of them: the steps of a block are whole), of
        which the kernel logged ``n_logged`` (default ``len(events)``)."""
        for e in events:
            self.counts[e.kind] = self.counts.get(e.kind, 0) + 1
            if len(self.first) < self.keep:
                self.first.append(e)
            elif self.keep:
                self.last.append(e)
        failed = {e.time for e in events if e.kind in UNCONVERGED_KINDS}
        corrector = {e.time for e in events if e.kind == CORRECTOR_KIND}
        self.corrector_only_steps += len(corrector - failed)
        logged = len(events) if n_logged is None else int(n_logged)
        self.total += logged
        self.lost += max(logged - len(events), 0)

    @property
    def events(self) -> list[CoupledEvent]:
        """The kept events in time order: the first ``keep``, then the last ``keep``."""
        return [*self.first, *self.last]

    def to_array(self) -> NDArray[np.int64]:
        """The counters as integers (a checkpoint's): total, corrector-only steps, lost, then
        the count of every kind in code order."""
        return np.array([self.total, self.corrector_only_steps, self.lost,
                         *(self.counts.get(k, 0) for k in _KINDS)], dtype=np.int64)

    @classmethod
    def from_array(cls, keep: int, values: Iterable[int],
                   kept: Sequence[CoupledEvent] = ()) -> EventTally:
        """The tally :meth:`to_array` wrote, with ``kept`` the first and the last events of the
        run so far (in time order; at most ``2 keep`` are used)."""
        v = [int(x) for x in values]
        if len(v) != 3 + len(_KINDS):
            raise ValueError(f"an event tally of {3 + len(_KINDS)} integers, got {len(v)}")
        counts = {k: n for k, n in zip(_KINDS, v[3:], strict=True) if n}
        kept = list(kept)
        n_first = min(keep, len(kept))
        return cls(keep, total=v[0], counts=counts, first=kept[:n_first],
                   last=deque(kept[n_first:][-keep:] if keep else [], maxlen=keep),
                   corrector_only_steps=v[1], lost=v[2])


def counts_by_kind(events: Iterable[CoupledEvent]) -> Mapping[str, int]:
    """Events by kind name (for a list of events, e.g. a collected run's)."""
    out: dict[str, int] = {}
    for e in events:
        out[e.kind] = out.get(e.kind, 0) + 1
    return out
