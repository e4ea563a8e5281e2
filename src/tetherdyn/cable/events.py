"""Status and event codes as the compiled kernels read them, and the one status -> event map.

The vocabulary is defined once, in :class:`tetherdyn.enums.LineStatus`,
:class:`tetherdyn.enums.StepStatus` and :class:`tetherdyn.enums.Event`; this module gives the
kernels their values as plain integer constants (frozen into the compiled code) and the mapping
that the line time loop and both coupled time loops share, so a status cannot be logged as a
different event in one of them.
"""

from __future__ import annotations

from tetherdyn._jit import njit
from tetherdyn.enums import Event, LineStatus, StepStatus

CONVERGED = int(LineStatus.CONVERGED)
MAX_ITER = int(LineStatus.MAX_ITER)
LINE_SEARCH = int(LineStatus.LINE_SEARCH)
SINGULAR = int(LineStatus.SINGULAR)
NON_FINITE = int(LineStatus.NON_FINITE)
DAMPED = int(LineStatus.DAMPED)
RESTARTED = int(LineStatus.RESTARTED)
LUMPED = int(LineStatus.LUMPED)

ST_OK = int(StepStatus.OK)
ST_NONFINITE = int(StepStatus.NON_FINITE)
ST_SINGULAR = int(StepStatus.SINGULAR)
ST_RUNAWAY = int(StepStatus.RUNAWAY)

EV_COUPLING = int(Event.COUPLING_NOT_CONVERGED)
EV_LINE_NO_CONV = int(Event.LINE_NO_CONVERGENCE)
EV_SLACK_START = int(Event.SLACK_START)
EV_SLACK_END = int(Event.SLACK_END)
EV_LINE_NONFINITE = int(Event.LINE_NON_FINITE)
EV_BUOY_CORRECTOR = int(Event.BUOY_CORRECTOR_NOT_CONVERGED)
EV_BUOY_NONFINITE = int(Event.BUOY_NON_FINITE)
EV_BUOY_SINGULAR = int(Event.BUOY_SINGULAR_MASS_MATRIX)
EV_LINE_DAMPED = int(Event.LINE_DAMPED_STEP)
EV_LINE_RESTART = int(Event.LINE_QUASI_STATIC_RESTART)
EV_LINE_LUMPED = int(Event.LINE_LUMPED_STEP)
EV_RETRIED = int(Event.COUPLING_STEP_RETRIED)
EV_RUNAWAY = int(Event.BUOY_RUNAWAY)


@njit
def line_event(status):
    """Event kind logged for a line step of ``status``; 0 for a converged step (no event)."""
    if status == CONVERGED:
        return 0
    if status == NON_FINITE:
        return EV_LINE_NONFINITE
    if status == DAMPED:
        return EV_LINE_DAMPED
    if status == RESTARTED:
        return EV_LINE_RESTART
    if status == LUMPED:
        return EV_LINE_LUMPED
    return EV_LINE_NO_CONV


@njit
def line_step_ok(status):
    """True if a line step of ``status`` is a valid step: converged at the requested scheme,
    with alpha = 1 (damped), or by the lumped-mass fallback."""
    return status == CONVERGED or status == DAMPED or status == LUMPED
