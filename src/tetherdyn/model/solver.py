"""The ``solver:`` and ``output:`` sections of a case file.

``solver`` holds the time integration (time step, duration, the cable's integration control
alpha and Newton settings, the buoy's scheme) and, under ``statics``, the static solver's
settings. ``time_step`` and ``duration`` are needed only by time-domain runs; ``tetherdyn
statics`` ignores them. :func:`tetherdyn.model.compile.compile_solver` maps the names to the
physics codes.

``output`` is deliberately light for now (file, interval, variable names); a later release
checks the variable names against the results' metadata table.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from tetherdyn.model.spec import PositiveInt, Spec
from tetherdyn.model.units import Dimensionless, Positive, Range, Time, bounded


class StaticsSettings(Spec):
    """Settings of the static solver (multiple shooting with a damped Newton method)."""

    tolerance: bounded(Dimensionless, Range(gt=0.0, le=0.1)) = Field(  # type: ignore[valid-type]
        1e-10, description="Scaled Newton tolerance on the change and on the residual.")
    max_iterations: Annotated[PositiveInt, Field(le=10_000)] = Field(
        100, description="Newton iteration limit per layout pass.")
    guess: Literal["catenary", "straight"] = Field(
        "catenary", description="Start guess: Irvine's elastic catenary or a straight line.")


class SolverSpec(Spec):
    """Time integration and iteration control (thesis 2.15, 3.47-3.54)."""

    time_step: Positive[Time] | None = Field(
        None, description="Time step dt (required by time-domain runs; thesis: 0.066 s "
                          "regular, 0.033 s irregular).")
    duration: Positive[Time] | None = Field(
        None, description="Simulated time (required by time-domain runs).")
    alpha: bounded(Dimensionless, Range(ge=0.5, le=1.0)) = Field(  # type: ignore[valid-type]
        0.5, description="Integration control of the cable (thesis 2.15): 0.5 trapezoidal "
                         "(second order, no numerical damping), up to 1 (damped, first "
                         "order); below 0.5 is unstable.")
    line_scheme: Literal["auto", "newmark", "bdf2"] = Field(
        "auto", description="Time scheme of the lines: the thesis's Newmark-like relations "
                            "with `alpha` (2.15), or `bdf2`, the second-order backward "
                            "difference, which damps the line modes the time step does not "
                            "resolve (seabed contact, stiff light lines at large time steps, "
                            "snap loads; large-angle formulation only). `auto`: `bdf2` where "
                            "the lines rest on a seabed in the large-angle formulation, else "
                            "`newmark`.")
    tolerance: bounded(Dimensionless, Range(gt=0.0, le=0.1)) = Field(  # type: ignore[valid-type]
        1e-3, description="Newton tolerance of each cable time step (thesis: 0.001).")
    max_iterations: Annotated[PositiveInt, Field(le=10_000)] = Field(
        50, description="Newton iteration limit per cable time step (thesis: 50).")
    n_segments: Annotated[PositiveInt, Field(le=10_000)] | None = Field(
        None, description="Shooting segments per line (1 = single shooting). Default: chosen "
                          "from the line's stiffness and the time step.")
    error_estimate: bool = Field(
        False, description="Also run the case at twice the time step and report the largest "
                           "differences of the buoy's position and orientation and of the end "
                           "tensions (a Richardson pair: the run's time-step error is about a "
                           "third of them; docs/theory/coupling.md, \"Error estimate\"); costs "
                           "half the run again.")
    runaway_margin: bounded(Dimensionless, Range(gt=1.0, le=1e6)) | None = Field(  # type: ignore[valid-type]
        10.0, description="The run stops as a runaway when the buoy moves faster than this "
                          "factor times the speed its sea, wind and loads can drive (plus 3 "
                          "times what its initial state holds; docs/theory/coupling.md, "
                          "\"Runaway detection\"); `null`: no check.")
    substeps: Annotated[PositiveInt, Field(le=100_000)] = Field(
        50, description="Buoy sub-steps per cable time step in the large-angle formulation "
                        "(thesis 3.7: 20 for the spar, 50 for the disc and sphere).")
    coupling_tolerance: bounded(Dimensionless, Range(gt=0.0, le=0.1)) | None = Field(  # type: ignore[valid-type]
        None, description="Relative tolerance of the buoy-line iteration of each step "
                          "(default: the cable tolerance).")
    coupling_max_iterations: Annotated[PositiveInt, Field(le=10_000)] | None = Field(
        None, description="Iteration limit of the buoy-line iteration of each step "
                          "(default: the cable iteration limit).")
    initial_state: Literal["static", "as_given"] = Field(
        "static", description="Initial state of a coupled run: the static equilibrium of the "
                              "buoy and all its legs found from the given pose (thesis 4.2.5), "
                              "or the given pose at rest.")
    formulation: Literal["large_angle", "small_angle"] = Field(
        "large_angle", description="Coupled formulation: the thesis's large-angle "
                                   "(KBLDYN94, Euler parameters, buoy sub-steps) or small-angle "
                                   "(KBLDYNML, buoy equations as the lines' terminal condition) "
                                   "equations.")
    force_interpolation: Literal["auto", "consistent", "tangent", "linear", "parabolic"] = Field(
        "auto", description="Tether forces over a cable step, as the buoy sub-steps see them "
                            "(large-angle formulation): `auto`, `consistent` when the legs' "
                            "mass (with their normal added mass) exceeds half the buoy's, else "
                            "`tangent`; `consistent`, the profile whose first two moments over "
                            "the step match the legs' time scheme (the mean of F_n and F_n+1 "
                            "for alpha = 1/2 and BDF2), so that buoy and legs advance the "
                            "fairlead with the same discrete relations, stable for legs heavier "
                            "than the buoy; `linear` between t_n and t_n+1; `tangent`, linear "
                            "plus each leg's step stiffness times the attachment point's "
                            "deviation from its linear path, which integrates a light stiff "
                            "tether at the sub-step; or the thesis's `parabolic` through t_n-1, "
                            "t_n, t_n+1 (3.7), which slowly amplifies undamped modes even when "
                            "every step converges (docs/theory/coupling.md).")
    buoy_scheme: Literal["heun", "abm4", "rk4"] = Field(
        "heun", description="Buoy time integration: modified Euler/Heun (thesis 3.47-3.48), "
                            "Adams-Bashforth-Moulton 4 (3.53-3.54) or classical RK4.")
    statics: StaticsSettings = Field(
        default_factory=lambda: StaticsSettings.model_validate({}),
        description="Static solver settings (also used for the initial state of a run).")


class OutputSpec(Spec):
    """Where results go (light for now; extended with the run command)."""

    file: str | None = Field(None, description="Results file (NetCDF), relative to the case "
                                               "file. Default: next to the case, named after "
                                               "it.")
    interval: Positive[Time] | None = Field(
        None, description="Output interval (default: every time step).")
    variables: list[str] | Literal["all"] = Field(
        "all", description="Names of the variables to write, or `all`.")
