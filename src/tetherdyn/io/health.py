"""How well a coupled run converged, from its summary: :func:`run_health`.

A step is **unconverged** when it was accepted without meeting the solver's tolerance by its
primary method: the coupled loop's own count (``CoupledSummary.n_unconverged``: the buoy-line
iteration, or the small-angle Newton iteration, ended at its limit, or a line solve failed:
``line_no_convergence``, ``line_non_finite``, ``line_quasi_static_restart``), plus the steps
where the buoy's predictor-corrector hit its pass limit in a sub-step
(``buoy_corrector_not_converged``) and that the loop's count does not already hold. A
**fallback** step converged by another method: a line step taken with alpha = 1
(``line_damped_step``) or by the lumped-mass model (``line_lumped_step``), or a small-angle step
that converged after a damped retry (``coupling_step_retried``); fallbacks are reported as a
note and do not make a run unconverged.

The file's ``status`` is ``complete`` only with no unconverged step; otherwise
``complete_unconverged`` with the count in the attribute ``n_unconverged``
(``docs/outputs.md``).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from tetherdyn.coupling.results import CORRECTOR_KIND, UNCONVERGED_KINDS
from tetherdyn.enums import Event, event_name

__all__ = ["FAILURE_KINDS", "FALLBACK_KINDS", "RunHealth", "run_health"]

#: Event kinds of a step accepted without convergence.
FAILURE_KINDS = UNCONVERGED_KINDS
#: The buoy corrector's pass limit in a sub-step (not in the loop's own count).
BUOY_KIND = CORRECTOR_KIND
#: Event kinds of a step that converged by a fallback method.
FALLBACK_KINDS = tuple(event_name(k) for k in (
    Event.LINE_DAMPED_STEP, Event.LINE_LUMPED_STEP, Event.COUPLING_STEP_RETRIED))


@dataclass(frozen=True)
class RunHealth:
    """Convergence account of a coupled run.

    Attributes
    ----------
    n_steps : int
        Steps computed (t = 0 not included).
    n_unconverged : int
        Steps accepted without convergence (see the module notes).
    n_fallback : int
        Fallback line steps and retried steps (events; a note, not a failure).
    failures : dict
        Events of the failure kinds by kind (with ``buoy_corrector_not_converged``).
    fallbacks : dict
        Events of the fallback kinds by kind.
    events_dropped : int
        Events counted by the loop but not counted by kind (a summary without complete counts
        whose events list is shorter than its ``n_events``, or events a kernel could not
        record): the counts by kind are then lower bounds.
    n_loop : int
        The coupled loop's own count of unconverged steps (``CoupledSummary.n_unconverged``).
    """

    n_steps: int
    n_unconverged: int
    n_fallback: int
    failures: dict[str, int] = field(default_factory=dict)
    fallbacks: dict[str, int] = field(default_factory=dict)
    events_dropped: int = 0
    n_loop: int = 0

    @property
    def converged(self) -> bool:
        """Every step converged by its primary method."""
        return self.n_unconverged == 0

    def describe(self) -> str:
        """One line: the unconverged steps' events by kind, then the fallback note."""
        parts = []
        if self.n_unconverged:
            kinds = ", ".join(f"{k} {n}" for k, n in self.failures.items())
            extra = self.n_unconverged - self.n_loop
            parts.append(f"{self.n_unconverged} of {self.n_steps} steps unconverged"
                         + (f" ({extra} with only the buoy corrector at its limit)"
                            if extra > 0 else "")
                         + (f", events: {kinds}" if kinds else ""))
        if self.n_fallback:
            kinds = ", ".join(f"{k} {n}" for k, n in self.fallbacks.items())
            parts.append(f"note: {self.n_fallback} steps converged by a fallback ({kinds})")
        if self.events_dropped:
            parts.append(f"{self.events_dropped} events past the stored ones are not counted "
                         "by kind")
        return "; ".join(parts)


def run_health(summary: Any) -> RunHealth:
    """The :class:`RunHealth` of a coupled run's summary (``CoupledSummary`` of
    :func:`tetherdyn.coupling.run_coupled` or :func:`~tetherdyn.coupling.run_small_angle`).

    A summary with ``event_counts`` (complete counts by kind) and ``n_corrector_only`` is read
    from those, whatever part of its events it keeps; otherwise its ``events`` are counted.
    """
    counts = getattr(summary, "event_counts", None)
    n_loop = int(getattr(summary, "n_unconverged", 0))
    n_steps = int(getattr(summary, "n_steps", 0))
    if isinstance(counts, Mapping):
        kinds = Counter({str(k): int(n) for k, n in counts.items()})
        n_buoy_only = int(getattr(summary, "n_corrector_only", 0))
        dropped = int(getattr(summary, "n_events_lost", 0))
    else:
        events = list(getattr(summary, "events", []) or [])
        kinds = Counter(str(e.kind) for e in events)
        failed_at = {float(e.time) for e in events if e.kind in FAILURE_KINDS}
        n_buoy_only = len({float(e.time) for e in events if e.kind == BUOY_KIND} - failed_at)
        dropped = max(int(getattr(summary, "n_events", len(events))) - len(events), 0)
    return RunHealth(
        n_steps=n_steps, n_unconverged=n_loop + n_buoy_only,
        n_fallback=sum(kinds[k] for k in FALLBACK_KINDS),
        failures={k: kinds[k] for k in (*FAILURE_KINDS, BUOY_KIND) if kinds[k]},
        fallbacks={k: kinds[k] for k in FALLBACK_KINDS if kinds[k]},
        events_dropped=dropped, n_loop=n_loop)
