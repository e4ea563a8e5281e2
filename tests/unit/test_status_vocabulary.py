"""One vocabulary of statuses and events: every code has a name and a handler, defined once.

The codes are defined in :mod:`tetherdyn.enums`; the kernels read them through
:mod:`tetherdyn.cable.events`, whose :func:`line_event` is the one map from a line step's status
to the event that the line time loop and both coupled loops log.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

import tetherdyn
from tetherdyn.cable import events
from tetherdyn.cable.results import LineEvent
from tetherdyn.coupling.results import EVENT_NAMES, run_message
from tetherdyn.enums import LINE_STEP_OK, Event, LineStatus, StepStatus, event_name

SRC = Path(tetherdyn.__file__).resolve().parent


@pytest.mark.parametrize("status", list(LineStatus))
def test_every_line_status_has_an_event(status: LineStatus) -> None:
    kind = events.line_event(int(status))
    if status == LineStatus.CONVERGED:
        assert kind == 0
    else:
        # a non-converged step always leaves a trace, and the event is a line event
        assert Event(kind).name.startswith("LINE_")


def test_statuses_keep_their_own_events() -> None:
    """Damped, restarted and lumped steps are told apart; the three Newton failures are one."""
    assert events.line_event(events.DAMPED) == Event.LINE_DAMPED_STEP
    assert events.line_event(events.RESTARTED) == Event.LINE_QUASI_STATIC_RESTART
    assert events.line_event(events.LUMPED) == Event.LINE_LUMPED_STEP
    assert events.line_event(events.NON_FINITE) == Event.LINE_NON_FINITE
    for failed in (LineStatus.MAX_ITER, LineStatus.LINE_SEARCH, LineStatus.SINGULAR):
        assert events.line_event(int(failed)) == Event.LINE_NO_CONVERGENCE


@pytest.mark.parametrize("status", list(LineStatus))
def test_valid_steps(status: LineStatus) -> None:
    assert bool(events.line_step_ok(int(status))) == (status in LINE_STEP_OK)


def test_every_event_has_a_unique_name() -> None:
    assert set(EVENT_NAMES) == {int(k) for k in Event}
    assert len(set(EVENT_NAMES.values())) == len(EVENT_NAMES)
    line_names = {event_name(int(k), line_run=True) for k in Event}
    assert len(line_names) == len(Event)


def test_line_run_event_names_are_the_documented_ones() -> None:
    """Every event a line run can log (a line event or a slack change) is named in the
    docstring of the LineEvent users read."""
    doc = LineEvent.__doc__ or ""
    logged = [k for k in Event if k.name.startswith(("LINE_", "SLACK_"))]
    assert len(logged) == 7
    for kind in logged:
        assert f'"{event_name(int(kind), line_run=True)}"' in doc


@pytest.mark.parametrize("status", list(StepStatus))
def test_every_run_status_has_a_message(status: StepStatus) -> None:
    msg = run_message(int(status), 10, 0.1, 0, [], "buoy-line iteration")
    if status == StepStatus.OK:
        assert msg.startswith("completed")
    else:
        # a stopped run says so, and when
        assert not msg.startswith("completed") and "after t = 1 s" in msg


def test_codes_are_defined_once() -> None:
    """No module other than the vocabulary's own assigns a number to a status or event name."""
    pattern = re.compile(
        r"^(EV_\w+|ST_\w+|CONVERGED|MAX_ITER|LINE_SEARCH|SINGULAR|NON_FINITE|NONFINITE|DAMPED"
        r"|RESTARTED|LUMPED|OK)(, \w+)* = -?\d", re.MULTILINE)
    offenders = [str(f.relative_to(SRC)) for f in SRC.rglob("*.py")
                 if f.name != "enums.py" and pattern.search(f.read_text())]
    assert offenders == []
