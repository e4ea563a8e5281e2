"""Solver options of the coupled loops: :class:`CoupledOptions` (large angle) and
:class:`SmallAngleOptions`, both :class:`CouplingOptions`.

The fields are the run controls of the case file's ``solver`` section in the physics' terms
(:func:`tetherdyn.model.simulation.prepare_run` makes them from a case). What both formulations
share (the legs' step, the buoy-line iteration, the stored shapes, the block size) is in
:class:`CouplingOptions`; the legs' step is handed on as a
:class:`~tetherdyn.cable.options.LineSolverOptions` (:attr:`CouplingOptions.line`). The options
are frozen and check their fields when made: an invalid value raises
:class:`~tetherdyn.errors.InputError` naming the field, the value and what is allowed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, TypeVar

from tetherdyn.cable.options import (
    SCHEMES,
    LineSolverOptions,
    check_alpha,
    check_choice,
    check_integer,
    check_positive,
)
from tetherdyn.coupling.runaway import MARGIN
from tetherdyn.errors import InputError
from tetherdyn.integrate.schemes import scheme_code

T = TypeVar("T", bound="CouplingOptions")

__all__ = ["FORCE_INTERPOLATIONS", "JACOBIANS", "JACOBIAN_UPDATES", "KEPT_EVENTS", "MAX_ROTATION",
           "STARTERS", "CoupledOptions", "CouplingOptions", "SmallAngleOptions"]

#: Tether-force interpolations over a cable step (large-angle formulation).
FORCE_INTERPOLATIONS = ("auto", "consistent", "tangent", "linear", "parabolic")
#: Starters of the buoy's ABM4 scheme.
STARTERS = ("heun", "rk4")
#: Jacobians of the small-angle buoy residual, and when they are evaluated.
JACOBIANS = ("analytic", "finite_difference")
JACOBIAN_UPDATES = ("step", "iteration", "reuse")
#: Events a coupled run's summary keeps at each end of the run (the first and the last; the
#: counts by kind are complete and every block's chunk holds all of its events). 5000 + 5000
#: events of about 200 bytes each keep the summary near 2 MB.
KEPT_EVENTS = 5000
#: Default rotation magnitude [rad] at which a small-angle run stops as a runaway (90 degrees:
#: five times the warning limit; sin(theta) is then 0.64 of theta and the linearized rotation
#: describes no motion of the buoy).
MAX_ROTATION = 0.5 * math.pi


@dataclass(frozen=True, kw_only=True)
class CouplingOptions:
    """Controls both coupled formulations take.

    Parameters
    ----------
    alpha : float, optional
        Cable integration control in [0.5, 1] (thesis 2.15).
    tol : float, optional
        Tolerance of the line Newton iteration (and of the large-angle buoy corrector), > 0
        (thesis 0.001).
    max_iter : int, optional
        Iteration limit of the line Newton iteration (and of the large-angle corrector), >= 1
        (thesis 50).
    coupling_tol : float or None, optional
        Tolerance of the buoy-line iteration on the relative change of the buoy state (3.58)
        and of the tether forces, > 0; default ``tol``.
    coupling_max_iter : int or None, optional
        Limit of the buoy-line iteration, >= 1; default ``max_iter``. Steps reaching it are
        accepted, counted in ``n_unconverged`` and recorded as events.
    shape_interval : float or None, optional
        Interval between stored line shapes [s] (whole steps); default every step.
    block_seconds : float, optional
        Target wall time of one kernel call [s], > 0 (the run hands every block to its
        ``on_chunk`` callback).
    n_segments : int or None, optional
        Shooting segments of every leg (1 = the thesis's single shooting); default chosen per
        leg from its growth estimate exp(lambda L) at this time step
        (:mod:`tetherdyn.cable.pack`).
    kept_events : int, optional
        Events the run's summary keeps at each end (the first and the last ``kept_events``),
        >= 0; the counts by kind are complete and each block's chunk holds all its events.
    runaway_margin : float or None, optional
        Factor (> 1) on the speed the run's inputs can drive beyond which the buoy's motion is
        a runaway and the run stops (:mod:`tetherdyn.coupling.runaway`; default
        :data:`~tetherdyn.coupling.runaway.MARGIN`, 10); ``None``: no check.
    """

    alpha: float = 0.5
    tol: float = 1e-3
    max_iter: int = 50
    coupling_tol: float | None = None
    coupling_max_iter: int | None = None
    shape_interval: float | None = None
    block_seconds: float = 2.0
    n_segments: int | None = None
    kept_events: int = KEPT_EVENTS
    runaway_margin: float | None = MARGIN

    def __post_init__(self) -> None:
        check_alpha("alpha", self.alpha)
        check_positive("tol", self.tol)
        check_integer("max_iter", self.max_iter, 1)
        check_positive("coupling_tol", self.coupling_tol, optional=True)
        check_integer("coupling_max_iter", self.coupling_max_iter, 1, optional=True)
        check_positive("shape_interval", self.shape_interval, optional=True,
                       allowed="an interval > 0 [s]")
        check_positive("block_seconds", self.block_seconds)
        check_integer("n_segments", self.n_segments, 1, optional=True)
        check_integer("kept_events", self.kept_events, 0)
        if self.runaway_margin is not None and not (
                isinstance(self.runaway_margin, int | float)
                and math.isfinite(self.runaway_margin) and self.runaway_margin > 1.0):
            raise InputError("runaway_margin", self.runaway_margin,
                             "a factor > 1, or None for no runaway check")

    @property
    def coupling_tolerance(self) -> float:
        """The buoy-line iteration's tolerance: ``coupling_tol``, or ``tol`` if not given."""
        return float(self.tol if self.coupling_tol is None else self.coupling_tol)

    @property
    def coupling_iterations(self) -> int:
        """The buoy-line iteration's limit: ``coupling_max_iter``, or ``max_iter``."""
        return int(self.max_iter if self.coupling_max_iter is None else self.coupling_max_iter)

    @property
    def line(self) -> LineSolverOptions:
        """How the legs' steps are solved (time scheme chosen from the seabed)."""
        return LineSolverOptions(alpha=self.alpha, tol=self.tol, max_iter=self.max_iter,
                                 n_segments=self.n_segments)


@dataclass(frozen=True, kw_only=True)
class CoupledOptions(CouplingOptions):
    """Controls of the large-angle loop (:func:`tetherdyn.coupling.simulate_coupled`): those of
    :class:`CouplingOptions` and the following.

    Parameters
    ----------
    substeps : int, optional
        Buoy sub-steps N per cable step, >= 1 (thesis: 20-50).
    scheme : {'heun', 'abm4', 'rk4'}, optional
        Buoy integrator: modified Euler (3.47-3.48), Adams-Bashforth-Moulton 4 (3.53-3.54,
        started by three Heun steps, or RK4 with ``starter='rk4'``), or classical RK4.
    starter : {'heun', 'rk4'}, optional
        Starter of ABM4.
    line_scheme : {'newmark', 'bdf2'}, optional
        Time scheme of the legs (:class:`~tetherdyn.cable.options.LineSolverOptions`): the
        thesis's Newmark-like relations with ``alpha``, or BDF2, which damps the line modes the
        step does not resolve (use it for stiff light lines at large dt).
    force_interpolation : {'auto', 'consistent', 'tangent', 'linear', 'parabolic'}, optional
        Tether forces over a step for the buoy sub-steps
        (:func:`tetherdyn.coupling.simulate.simulate_coupled` describes each; ``auto``:
        ``consistent`` for legs heavier than
        :data:`~tetherdyn.coupling.simulate.HEAVY_LEGS_RATIO` times the buoy, else
        ``tangent``).
    """

    substeps: int = 50
    scheme: str = "heun"
    starter: str = "heun"
    line_scheme: str = "newmark"
    force_interpolation: str = "auto"

    def __post_init__(self) -> None:
        super().__post_init__()
        check_integer("substeps", self.substeps, 1)
        scheme_code(self.scheme)
        check_choice("starter", self.starter, STARTERS)
        check_choice("line_scheme", self.line_scheme, sorted(SCHEMES))
        check_choice("force_interpolation", self.force_interpolation, FORCE_INTERPOLATIONS)

    @property
    def line(self) -> LineSolverOptions:
        """How the legs' steps are solved (time scheme ``line_scheme``)."""
        return LineSolverOptions(alpha=self.alpha, tol=self.tol, max_iter=self.max_iter,
                                 scheme=self.line_scheme, n_segments=self.n_segments)


@dataclass(frozen=True, kw_only=True)
class SmallAngleOptions(CouplingOptions):
    """Controls of the small-angle loop (:func:`tetherdyn.coupling.simulate_small_angle`):
    those of :class:`CouplingOptions` and the following. Here ``alpha`` is the integration
    control of lines and buoy alike (2.15, 2.31-2.34); ``coupling_tol`` is the tolerance of the
    buoy Newton iteration on the scaled residual (forces / F_ref, moments / (F_ref r_w), F_ref =
    max(M g, initial tether forces)) and on the scaled change (|dx| / r_w, |d theta| [rad]);
    ``coupling_max_iter`` its iterations before the damped retry (which gets twice as many).

    Parameters
    ----------
    jacobian : {'analytic', 'finite_difference'}, optional
        Jacobian of the buoy residual (appendix B with the line end stiffness, or forward
        differences in all six unknowns); see :mod:`tetherdyn.coupling.small_angle_kernel`.
    jacobian_update : {'step', 'iteration', 'reuse'}, optional
        Jacobian once per step (chord Newton), at every iteration, or kept from step to step
        while steps converge within two iterations (refreshed otherwise and when the line
        search fails; the fastest, see ``benchmarks/bench_formulations.py``).
    relaxation : float, optional
        Largest Newton step fraction, in (0, 1] (halved in the retry).
    retry : bool, optional
        Retry non-converged steps with the damped Newton before accepting the best iterate.
    max_rotation : float, optional
        Rotation magnitude |theta| [rad], > 0, at which the run stops with status runaway and
        an event ``buoy_runaway`` at that time (default :data:`MAX_ROTATION`, 90 degrees); the
        steps before it are kept.
    """

    jacobian: str = "analytic"
    jacobian_update: str = "reuse"
    relaxation: float = 1.0
    retry: bool = True
    max_rotation: float = MAX_ROTATION

    def __post_init__(self) -> None:
        super().__post_init__()
        check_choice("jacobian", self.jacobian, JACOBIANS)
        check_choice("jacobian_update", self.jacobian_update, JACOBIAN_UPDATES)
        check_positive("relaxation", self.relaxation, allowed="a Newton relaxation in (0, 1]")
        if self.relaxation > 1.0:
            raise InputError("relaxation", self.relaxation, "a Newton relaxation in (0, 1]")
        if not isinstance(self.retry, bool):
            raise InputError("retry", self.retry, "True or False")
        check_positive("max_rotation", self.max_rotation,
                       allowed="a rotation magnitude > 0 [rad]")

    @property
    def line(self) -> LineSolverOptions:
        """How the legs' steps are solved: always by the Newmark-like rule (thesis 2.15), on a
        seabed too, because the small-angle equations take the buoy's motion through the same
        Newmark relations as the lines' boundary condition (docs/theory/small-angle.md); a case
        file that asks for another line scheme with this formulation is refused
        (``solver.line_scheme``)."""
        return replace(super().line, scheme="newmark")


def options_for(options: Any, kind: type[T], loop: str) -> T:
    """``options`` if it is a ``kind`` (``kind()`` for None), else an InputError naming the
    field and the type allowed; ``loop`` says which loop takes it (in parentheses)."""
    opt = kind() if options is None else options
    if not isinstance(opt, kind):
        raise InputError("options", options, f"a {kind.__name__} or None ({loop})")
    return opt
