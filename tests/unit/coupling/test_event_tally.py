"""No cap loses events (issue 25, defect 5): a coupled run past its summary's ``kept_events``
keeps complete counts by kind, the first and the last events, and hands every event to its
chunks; a line run alone likewise."""

from __future__ import annotations

import math

from tests._peers.coupling_cases import tethered_sphere

from tetherdyn.cable import (
    ElasticLaw,
    FixedEnd,
    LineRunOptions,
    LineType,
    SinusoidalMotion,
    simulate_line,
)
from tetherdyn.coupling import CoupledEvent, CoupledOptions, run_coupled, simulate_coupled
from tetherdyn.coupling.event_tally import EventTally, event_capacity
from tetherdyn.io.health import run_health
from tetherdyn.waves.field import empty_env

DT, N_STEPS, KEEP = 0.1, 30, 4
#: One buoy-line pass and a tolerance no pass meets: every step logs coupling_not_converged.
UNCONVERGED = CoupledOptions(substeps=10, coupling_max_iter=1, coupling_tol=1e-14,
                             kept_events=KEEP, block_seconds=1e-6)


def _event(t: float, kind: str = "coupling_not_converged") -> CoupledEvent:
    return CoupledEvent(t, -1, kind, 1.0, f"{kind} at t = {t:g} s")


def test_tally_keeps_the_first_and_last_and_counts_all() -> None:
    tally = EventTally(keep=2)
    for block in range(4):  # blocks of three steps, one event each
        tally.add([_event(0.1 * (3 * block + i + 1)) for i in range(3)])
    assert tally.total == 12 and tally.counts == {"coupling_not_converged": 12}
    assert [round(e.time, 6) for e in tally.events] == [0.1, 0.2, 1.1, 1.2]


def test_tally_counts_steps_whose_only_failure_is_the_buoy_corrector() -> None:
    tally = EventTally(keep=10)
    tally.add([_event(0.1), _event(0.1, "buoy_corrector_not_converged"),
               _event(0.2, "buoy_corrector_not_converged"), _event(0.3, "slack_start")])
    assert tally.corrector_only_steps == 1  # t = 0.1 is already unconverged by the coupling
    assert tally.total == 4 and len(tally.events) == 4


def test_tally_round_trips_through_its_integer_form() -> None:
    tally = EventTally(keep=2)
    tally.add([_event(0.1 * i) for i in range(1, 8)] + [_event(0.8, "slack_start")], 9)
    back = EventTally.from_array(2, tally.to_array(), tally.events)
    assert (back.total, back.counts, back.lost) == (9, tally.counts, 1)
    assert back.events == tally.events
    back.add([_event(0.9)])
    tally.add([_event(0.9)])
    assert back.events == tally.events and back.to_array().tolist() == tally.to_array().tolist()


def test_a_block_cannot_overflow_its_log() -> None:
    # per step at most 3 own events and 2 per leg, plus the legs' slack starts at t = 0
    assert event_capacity(10, 3) == 3 + 10 * (3 + 2 * 3)
    assert event_capacity(0, 0) == 0


def test_coupled_run_past_the_cap_keeps_counts_and_the_last_events() -> None:
    s = tethered_sphere()
    chunks: list[dict] = []
    summ = run_coupled(s, DT, N_STEPS * DT, UNCONVERGED, on_chunk=chunks.append)
    assert len(chunks) > 2
    every = [e for c in chunks for e in c["events"]]
    kinds = {e.kind for e in every}
    assert summ.n_events == len(every) > 2 * KEEP
    assert summ.event_counts == {k: sum(e.kind == k for e in every) for k in kinds}
    assert summ.event_counts["coupling_not_converged"] == N_STEPS  # one per step, none lost
    assert summ.events == every[:KEEP] + every[-KEEP:]
    # the last step's event is kept (t = 30 dt)
    assert math.isclose(summ.events[-1].time, N_STEPS * DT, rel_tol=1e-12)
    assert summ.n_events_lost == 0
    # the health of the run comes from the complete counts, not the kept events
    assert run_health(summ).n_unconverged == N_STEPS
    assert f"{N_STEPS} of {N_STEPS} steps accepted without convergence" in summ.message


def test_collected_run_holds_every_event() -> None:
    run = simulate_coupled(tethered_sphere(), DT, N_STEPS * DT, UNCONVERGED)
    assert len(run.events) == sum(run.event_counts.values())
    assert run.event_counts["coupling_not_converged"] == N_STEPS


def test_line_run_past_the_cap_keeps_counts_and_the_last_events() -> None:
    # a Newton limit of one iteration at a tolerance no step meets: every step restarts
    chain = LineType(0.09, 77.7, 1.2, 0.02, 1.0, law=ElasticLaw(384e6))
    drive = SinusoidalMotion([185.0, 0.0, 0.0], [5.0, 0.0, 0.0], 10.0, phase=-math.pi / 2)
    run = simulate_line(chain, 250.0, empty_env(300.0, 1025.0, 9.81), FixedEnd([0, 0, -150.0]),
                        drive, dt=0.5, duration=10.0,
                        options=LineRunOptions(n_points=11, max_iter=1, tol=1e-14,
                                               kept_events=3))
    assert run.n_events == sum(run.event_counts.values()) == 20
    assert len(run.events) == 6
    assert [e.time for e in run.events] == [0.5, 1.0, 1.5, 9.0, 9.5, 10.0]
    assert "20 events (the first and the last 3 listed" in run.message
