"""Solver options of a line in the time domain: how each step is solved, and what a run keeps.

:class:`LineSolverOptions` are the controls of a line's time step (time scheme, Newton
tolerance and iteration limit, shooting layout), the same for a line run alone
(:func:`tetherdyn.cable.simulate.simulate_line`) and for the legs of both coupled loops
(:mod:`tetherdyn.coupling`). :class:`LineRunOptions` adds what only a line run alone takes: its
number of points, the interval of the stored shapes and the error estimate. Both are frozen and
check their fields when made: an invalid value raises :class:`~tetherdyn.errors.InputError`
naming the field, the value and what is allowed, before any compilation.

The check functions (:func:`check_positive`, :func:`check_integer`, :func:`check_choice`,
:func:`check_alpha`) are shared with the coupling layer's options.
"""

from __future__ import annotations

import math
from collections.abc import Collection
from dataclasses import dataclass
from numbers import Integral, Real

from tetherdyn.errors import InputError

__all__ = ["KEPT_LINE_EVENTS", "SCHEMES", "LineRunOptions", "LineSolverOptions", "check_alpha",
           "check_choice", "check_integer", "check_positive"]

#: Time schemes of the line and their kernel codes (``ip[I_SCHEME]``).
SCHEMES = {"newmark": 0, "bdf2": 1}
#: Events a line run keeps at each end (the first and the last; its counts are complete).
KEPT_LINE_EVENTS = 1000


def check_positive(field: str, value: object, *, optional: bool = False,
                   allowed: str = "a finite number > 0") -> None:
    """InputError unless ``value`` is a finite real number > 0 (or ``None`` if ``optional``)."""
    if optional and value is None:
        return
    if not (isinstance(value, Real) and not isinstance(value, bool)
            and math.isfinite(float(value)) and float(value) > 0.0):
        raise InputError(field, value, allowed + (" or None" if optional else ""))


def check_integer(field: str, value: object, low: int, *, optional: bool = False) -> None:
    """InputError unless ``value`` is an integer >= ``low`` (or ``None`` if ``optional``)."""
    if optional and value is None:
        return
    if not (isinstance(value, Integral) and not isinstance(value, bool) and int(value) >= low):
        raise InputError(field, value, f"an integer >= {low}" + (" or None" if optional else ""))


def check_choice(field: str, value: object, choices: Collection[str], *,
                 optional: bool = False) -> None:
    """InputError unless ``value`` is one of ``choices`` (or ``None`` if ``optional``)."""
    if optional and value is None:
        return
    if not (isinstance(value, str) and value in choices):
        raise InputError(field, value, "one of " + ", ".join(repr(c) for c in choices)
                         + (" or None" if optional else ""))


def check_alpha(field: str, value: object) -> None:
    """InputError unless ``value`` is an integration control in [0.5, 1] (thesis 2.15)."""
    if not (isinstance(value, Real) and not isinstance(value, bool)
            and 0.5 <= float(value) <= 1.0):
        raise InputError(field, value, "an integration control in [0.5, 1] (alpha < 0.5 is "
                         "unstable, thesis 2.15)")


@dataclass(frozen=True, kw_only=True)
class LineSolverOptions:
    """How each time step of a line is solved (every line: alone or a leg of a coupled run).

    Parameters
    ----------
    alpha : float, optional
        Integration control in [0.5, 1] of the Newmark-like relations (thesis 2.15; 0.5 =
        trapezoidal, second order, undamped); also the control of the alpha = 1 retry of a
        failed step.
    tol : float, optional
        Scaled Newton tolerance per step, > 0 (thesis: 0.001).
    max_iter : int, optional
        Newton iteration limit per step, >= 1 (thesis: 50).
    scheme : {"newmark", "bdf2"} or None, optional
        Time discretization: the thesis's Newmark-like relations with ``alpha``, or BDF2
        (second order, L-stable: damps what the step does not resolve). ``None``: BDF2 with a
        seabed, Newmark-like without (:func:`tetherdyn.cable.simulate.scheme_code`).
    n_segments : int or None, optional
        Shooting segments (1 = the thesis's single shooting); default chosen from the growth
        estimate exp(lambda L) at the time step (:mod:`tetherdyn.cable.pack`).
    substeps : int or None, optional
        Fixed number of collocation substeps per interval; default automatic.
    """

    alpha: float = 0.5
    tol: float = 1e-3
    max_iter: int = 50
    scheme: str | None = None
    n_segments: int | None = None
    substeps: int | None = None

    def __post_init__(self) -> None:
        check_alpha("alpha", self.alpha)
        check_positive("tol", self.tol, allowed="a tolerance > 0")
        check_integer("max_iter", self.max_iter, 1)
        check_choice("scheme", self.scheme, sorted(SCHEMES), optional=True)
        check_integer("n_segments", self.n_segments, 1, optional=True)
        check_integer("substeps", self.substeps, 1, optional=True)


@dataclass(frozen=True, kw_only=True)
class LineRunOptions(LineSolverOptions):
    """Options of a line run alone (:func:`tetherdyn.cable.simulate.simulate_line`): the
    step's (:class:`LineSolverOptions`) and the following.

    Parameters
    ----------
    n_points : int, optional
        Output/integration points along the line, >= 3 (thesis: 21-41).
    output_interval : float or None, optional
        Interval between stored shapes [s] (rounded to whole steps); default every step.
    error_estimate : bool, optional
        Also run the line at twice the time step (half the cost again) and report the largest
        end-tension difference as ``LineRun.error_estimate`` (a Richardson pair; see there).
    kept_events : int, optional
        Events the run keeps in ``LineRun.events`` at each end (the first and the last
        ``kept_events``), >= 0; ``LineRun.event_counts`` counts every event by kind.
    """

    n_points: int = 41
    output_interval: float | None = None
    error_estimate: bool = False
    kept_events: int = KEPT_LINE_EVENTS

    def __post_init__(self) -> None:
        super().__post_init__()
        check_integer("n_points", self.n_points, 3)
        if self.n_segments is not None and self.n_segments > self.n_points - 1:
            raise InputError("n_segments", self.n_segments,
                             f"an integer in [1, {self.n_points - 1}] (n_points - 1) or None")
        check_positive("output_interval", self.output_interval, optional=True,
                       allowed="an interval > 0 [s]")
        if not isinstance(self.error_estimate, bool):
            raise InputError("error_estimate", self.error_estimate, "True or False")
        check_integer("kept_events", self.kept_events, 0)
