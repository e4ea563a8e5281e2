"""A case turned into a coupled run: the initial state and the solver settings in one place.

The command line (``tetherdyn run``) and Python users go through :func:`prepare_run`, so both
start from the same state: by default the static equilibrium of the buoy and all its legs
(thesis 4.2.5, MODEL.md section 5), found by :func:`tetherdyn.statics.solve_equilibrium` from the
pose the case gives. ``coupling`` and ``statics`` are sibling layers, so this bridge lives here.
The case's solver section (:class:`~tetherdyn.model.compile.SolverSettings`) becomes the run's
options (:class:`~tetherdyn.coupling.options.CoupledOptions` or
:class:`~tetherdyn.coupling.options.SmallAngleOptions`) here and nowhere else.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any

from tetherdyn.coupling.options import CoupledOptions, CouplingOptions, SmallAngleOptions
from tetherdyn.coupling.simulate import CoupledSummary
from tetherdyn.coupling.system import CoupledSystem
from tetherdyn.enums import CableFormulation
from tetherdyn.errors import ConvergenceError, InputError
from tetherdyn.model.case import Case
from tetherdyn.model.compile import SolverSettings, compile_solver
from tetherdyn.model.system import compile_system
from tetherdyn.statics import MooredBuoy, SystemEquilibrium, solve_equilibrium

__all__ = ["PreparedRun", "coupled_runner", "initial_state", "prepare_run", "run_options"]

if TYPE_CHECKING:
    # statics types the coupled system structurally (it may not import coupling, a sibling
    # layer); here, above both, mypy checks that CoupledSystem is a MooredBuoy
    _MOORED: type[MooredBuoy] = CoupledSystem


@dataclass(frozen=True)
class PreparedRun:
    """Everything a coupled run needs besides the time window.

    Attributes
    ----------
    system : CoupledSystem
        Buoy, legs and sea (SI).
    settings : SolverSettings
        The case's solver section in the physics' terms.
    initial : SystemEquilibrium or None
        Static equilibrium the run starts from (``None``: the given pose at rest).
    options : CoupledOptions or SmallAngleOptions
        The options of the loop ``solver.formulation`` selects (:func:`coupled_runner`), from
        the settings (:func:`run_options`).
    """

    system: CoupledSystem
    settings: SolverSettings
    initial: SystemEquilibrium | None
    options: CouplingOptions


def initial_state(system: CoupledSystem, settings: SolverSettings) -> SystemEquilibrium | None:
    """The state a coupled run starts from, as ``solver.initial_state`` asks.

    Raises
    ------
    tetherdyn.errors.ConvergenceError
        The static equilibrium was asked for and did not converge; the message gives the
        remaining residual and how to start from the given pose instead.
    """
    if settings.initial_state == "as_given":
        return None
    eq = solve_equilibrium(system, tol=min(settings.statics_tolerance, 1e-6),
                           max_iter=max(settings.statics_max_iterations, 40))
    if not eq.converged:
        raise ConvergenceError(
            "solver.initial_state: static: the static equilibrium of the buoy and its legs did "
            f"not converge ({eq.message}; residual {abs(eq.residual).max():.3g} N or N m). "
            "Check the buoy's mass against its buoyancy and the legs' lengths, or set "
            "solver.initial_state: as_given to start from the given pose at rest.")
    return eq


def prepare_run(case: Case, env: Any = None) -> PreparedRun:
    """Compile a case for a coupled run and find its initial state.

    Parameters
    ----------
    case : Case
        Validated case with ``buoy`` and ``lines``.
    env : Environment, optional
        The compiled sea (default compiled from the case).
    """
    settings = compile_solver(case)
    coupled_runner(settings)  # rejects an unknown formulation early
    if settings.line_scheme == "auto":
        large = settings.formulation == CableFormulation.LARGE_ANGLE
        on_bed = large and case.environment.seabed is not None
        settings = replace(settings, line_scheme="bdf2" if on_bed else "newmark")
    if settings.line_scheme != "newmark" and settings.formulation != CableFormulation.LARGE_ANGLE:
        raise InputError("solver.line_scheme", settings.line_scheme,
                         "newmark with solver.formulation: small_angle (the thesis's "
                         "small-angle equations share the lines' Newmark relations)")
    system = compile_system(case, env)
    if settings.n_segments is not None:
        most = min((lg.n_points - 1 for lg in system.legs), default=settings.n_segments)
        if settings.n_segments > most:
            raise InputError("solver.n_segments", settings.n_segments,
                             f"an integer in [1, {most}]: at most the integration intervals "
                             "(n_points - 1) of the leg with the fewest points")
    options = run_options(settings)
    return PreparedRun(system, settings, initial_state(system, settings), options)


def run_options(settings: SolverSettings) -> CoupledOptions | SmallAngleOptions:
    """The options of the coupled loop ``settings.formulation`` selects, from the settings.

    ``settings.line_scheme`` must be resolved (not ``auto``, :func:`prepare_run` does it). The
    small-angle loop takes no buoy scheme, sub-steps, force interpolation or line scheme (its
    legs' scheme is the default of :class:`~tetherdyn.cable.options.LineSolverOptions`).
    """
    common: dict[str, Any] = {
        "alpha": settings.alpha,
        "tol": settings.tolerance,
        "max_iter": settings.max_iterations,
        "coupling_tol": settings.coupling_tolerance,
        "coupling_max_iter": settings.coupling_max_iterations,
        "n_segments": settings.n_segments,
        "runaway_margin": settings.runaway_margin,
    }
    if settings.formulation == CableFormulation.SMALL_ANGLE:
        return SmallAngleOptions(**common)
    return CoupledOptions(**common, substeps=settings.substeps,
                          scheme=settings.buoy_scheme.name.lower(),
                          line_scheme=settings.line_scheme,
                          force_interpolation=settings.force_interpolation)


def coupled_runner(settings: SolverSettings) -> Callable[..., CoupledSummary]:
    """The coupled loop ``solver.formulation`` selects (same signature and chunk format; each
    takes the options :func:`run_options` makes for it).

    ``large_angle``: :func:`tetherdyn.coupling.run_coupled` (thesis 3.5-3.7);
    ``small_angle``: :func:`tetherdyn.coupling.run_small_angle` (thesis 2.4-2.7).
    """
    from tetherdyn.coupling import run_coupled, run_small_angle

    if settings.formulation == CableFormulation.LARGE_ANGLE:
        return run_coupled
    if settings.formulation == CableFormulation.SMALL_ANGLE:
        return run_small_angle
    raise InputError("solver.formulation", settings.formulation, "large_angle or small_angle")
