"""The one bridge from validated specs to physics objects (STYLE.md section 1).

Users write names (``kind: stream_function``, ``stretching: wheeler``); the physics sees the
classes of :mod:`tetherdyn.waves.environment` and :mod:`tetherdyn.current` and the integer codes
of :mod:`tetherdyn.enums`. All values are already SI floats (angles in radians) in the specs.

This module compiles the environment and the solver settings; lines and the seabed are in
:mod:`tetherdyn.model.compile_lines`, the buoy in :mod:`tetherdyn.model.compile_buoy`, and
their entry points are re-exported here (:func:`compile_lines`, :func:`compile_buoy`,
:func:`compile_seabed`).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Any

import numpy as np

from tetherdyn import enums
from tetherdyn.enums import CableFormulation, CurrentKind, IntegrationScheme, Stretching
from tetherdyn.errors import InputError
from tetherdyn.model import user_cache
from tetherdyn.model.case import Case
from tetherdyn.model.compile_buoy import compile_buoy, initial_attachment_positions
from tetherdyn.model.compile_lines import (
    BuoyAttachedEnd,
    CompiledLine,
    compile_line,
    compile_lines,
    compile_seabed,
)
from tetherdyn.model.environment import (
    AiryWaves,
    EnvironmentSpec,
    JonswapSea,
    NoCurrent,
    NoWaves,
    PiecewiseLinearCurrent,
    PiersonMoskowitzSea,
    PowerLawCurrent,
    RecordedSea,
    Stokes5Waves,
    StreamFunctionWaves,
    UniformCurrent,
)

STRETCHING: dict[str, Stretching] = {
    "wheeler": Stretching.WHEELER,
    "extrapolation": Stretching.EXTRAPOLATION,
    "none": Stretching.NONE,
}

Record = tuple[np.ndarray, np.ndarray]

FORMULATION: dict[str, CableFormulation] = {
    "large_angle": CableFormulation.LARGE_ANGLE,
    "small_angle": CableFormulation.SMALL_ANGLE,
}
BUOY_SCHEME: dict[str, IntegrationScheme] = {
    "heun": IntegrationScheme.HEUN,
    "abm4": IntegrationScheme.ABM4,
    "rk4": IntegrationScheme.RK4,
}

__all__ = ["BuoyAttachedEnd", "CompiledLine", "RECORD_HS_FACTOR", "RECORD_MAX_ELEVATION",
           "SolverSettings", "compile_buoy", "compile_current", "compile_environment",
           "compile_line", "compile_lines", "compile_seabed", "compile_solver", "compile_waves",
           "initial_attachment_positions", "record_problems"]


def compile_waves(spec: Any, record: Record | None = None) -> Any:
    """The physics wave object of a wave spec (``None`` for still water).

    Parameters
    ----------
    spec : NoWaves | AiryWaves | StreamFunctionWaves | Stokes5Waves | JonswapSea | ...
        Validated wave spec (SI).
    record : (ndarray, ndarray), optional
        Time [s] and elevation [m] of the record, required for ``kind: record``
        (read by :func:`tetherdyn.io.record.read_record`).
    """
    from tetherdyn.waves import environment as w

    if isinstance(spec, NoWaves):
        return None
    if isinstance(spec, AiryWaves):
        return w.AiryWave(spec.height, spec.period, heading=spec.heading, phase=spec.phase)
    if isinstance(spec, StreamFunctionWaves):
        return w.StreamFunctionWave(spec.height, spec.period, heading=spec.heading,
                                    order=spec.order)
    if isinstance(spec, Stokes5Waves):
        return w.Stokes5Wave(spec.height, spec.period, heading=spec.heading)
    if isinstance(spec, JonswapSea | PiersonMoskowitzSea):
        jonswap = isinstance(spec, JonswapSea)
        spread = spec.spreading
        return w.SpectralSea(
            enums.SpectrumKind.JONSWAP if jonswap else enums.SpectrumKind.PIERSON_MOSKOWITZ,
            spec.hs, spec.tp,
            gamma=spec.gamma if isinstance(spec, JonswapSea) else None,
            heading=spec.heading, seed=spec.seed, n_components=spec.n_components,
            f_min=spec.f_min, f_max=spec.f_max,
            spreading_s=None if spread is None else spread.s,
            n_directions=1 if spread is None else spread.n_directions,
        )
    if isinstance(spec, RecordedSea):
        if record is None:
            raise InputError("waves.file", spec.file,
                             "the record's arrays must be read first (tetherdyn.io.record)")
        t, eta = record
        return w.RecordedSea(np.asarray(t, dtype=float), np.asarray(eta, dtype=float),
                             heading=spec.heading, f_max=spec.f_max)
    raise TypeError(f"not a wave spec: {type(spec).__name__}")  # pragma: no cover


def compile_current(spec: Any) -> Any:
    """The physics current profile of a current spec (``None`` for no current)."""
    from tetherdyn.current import CurrentProfile

    if isinstance(spec, NoCurrent):
        return None
    if isinstance(spec, UniformCurrent):
        return CurrentProfile(CurrentKind.UNIFORM, spec.speed, heading=spec.heading)
    if isinstance(spec, PowerLawCurrent):
        return CurrentProfile(CurrentKind.POWER_LAW, spec.speed, heading=spec.heading,
                              exponent=spec.exponent)
    if isinstance(spec, PiecewiseLinearCurrent):
        z = np.array([p[0] for p in spec.profile])
        s = np.array([p[1] for p in spec.profile])
        return CurrentProfile(CurrentKind.PIECEWISE_LINEAR, float(s[-1]), heading=spec.heading,
                              z=z, speeds=s)
    raise TypeError(f"not a current spec: {type(spec).__name__}")  # pragma: no cover


def compile_environment(case: Case | EnvironmentSpec, *, record: Record | None = None) -> Any:
    """The :class:`tetherdyn.waves.environment.Environment` of a case.

    Parameters
    ----------
    case : Case or EnvironmentSpec
        Validated case (or its environment section), SI.
    record : (ndarray, ndarray), optional
        Time [s] and elevation [m] for ``waves: {kind: record}``.

    Raises
    ------
    tetherdyn.errors.InputError
        From the physics, with ``field`` relative to the environment section
        (``waves.height``); :func:`tetherdyn.io.case.build_environment` prefixes
        ``environment.``. The errors of :func:`record_problems`; its warnings go to the logger
        ``tetherdyn.checks`` (as those of :func:`tetherdyn.model.checks.case_problems`).
    """
    from tetherdyn.waves.environment import make_environment

    env = case.environment if isinstance(case, Case) else case
    waves = env.waves
    if isinstance(waves, RecordedSea) and record is not None:
        for severity, exc in record_problems(record[0], record[1], env.depth):
            if severity == "error":
                raise exc
            logger.warning("warning: environment.%s: %s (SI): %s", exc.field, f"{exc.value:g}",
                           exc.allowed)
    stretching = STRETCHING[getattr(waves, "stretching", "wheeler")]
    fourier = None
    if isinstance(waves, StreamFunctionWaves):
        # about 1 s to solve: kept on disk for the next check or run of the case
        fourier = user_cache.stream_function(waves.height, waves.period, env.depth,
                                             env.gravity, waves.order)
    return make_environment(
        depth=env.depth, rho=env.water_density, g=env.gravity,
        waves=compile_waves(waves, record), current=compile_current(env.current),
        stretching=stretching, ramp_duration=float(getattr(waves, "ramp", 0.0)),
        fourier=fourier,
    )


#: Where the warnings of :func:`record_problems` go (the logger of
#: :mod:`tetherdyn.model.checks`).
logger = logging.getLogger("tetherdyn.checks")

#: A record sample farther from the record's median than this many significant wave heights
#: is suspect [-].
RECORD_HS_FACTOR = 100.0
#: A record sample farther from the record's median than this is suspect [m].
RECORD_MAX_ELEVATION = 1e3


def record_problems(time: np.ndarray, elevation: np.ndarray, depth: float
                    ) -> list[tuple[str, InputError]]:
    """The implausible samples of a wave record: ``[(severity, error)]``, field ``waves.file``.

    Elevations are taken from the record's median level. The significant wave height is the
    robust 4 sigma with sigma = 1.4826 MAD (the median absolute deviation; a spike does not
    move it). **Error**: a sample farther than the depth from the median (the surface below
    the seabed, or a crest no breaking limit allows: no result can be right). **Warning**: a
    sample beyond :data:`RECORD_HS_FACTOR` significant wave heights or
    :data:`RECORD_MAX_ELEVATION` (a spike or a unit mistake). One message per rule, for the
    largest sample, which it names with its time.
    """
    t = np.asarray(time, dtype=float).ravel()
    e = np.asarray(elevation, dtype=float).ravel()
    if e.size == 0 or not np.all(np.isfinite(e)):
        return []
    dev = e - float(np.median(e))
    i = int(np.argmax(np.abs(dev)))
    big = float(abs(dev[i]))
    at = f"at t = {float(t[i]):.6g} s" if i < t.size else f"(sample {i + 1})"
    if big > depth:
        return [("error", InputError(
            "waves.file", float(e[i]),
            f"a record whose samples stay within the depth ({depth:.6g} m) of its median "
            f"level: the sample {at} is {big:.6g} m from it, a surface below the seabed or a "
            "crest above any breaking limit; check the record and units.elevation"))]
    hs = 4.0 * 1.4826 * float(np.median(np.abs(dev)))
    if big > RECORD_HS_FACTOR * hs or big > RECORD_MAX_ELEVATION:
        return [("warning", InputError(
            "waves.file", float(e[i]),
            f"the sample {at} is {big:.6g} m from the record's median level, more than "
            f"{RECORD_HS_FACTOR:g} significant wave heights (robust Hs = {hs:.3g} m) or "
            f"{RECORD_MAX_ELEVATION:g} m: a spike or a unit mistake in the record"))]
    return []


@dataclass(frozen=True)
class SolverSettings:
    """Solver settings in the physics' terms (SI, integer codes).

    Attributes
    ----------
    time_step, duration : float or None
        Time step and simulated time [s] (``None``: not given; needed by runs only).
    alpha : float
        Cable integration control [-] (thesis 2.15).
    line_scheme : str
        Time scheme of the lines, ``"newmark"`` or ``"bdf2"`` (the cable API takes the name).
    force_interpolation : str
        ``"tangent"``, ``"linear"`` or ``"parabolic"`` tether forces over a step (large-angle
        formulation).
    tolerance : float
        Newton tolerance per cable time step [-].
    max_iterations : int
        Newton iteration limit per cable time step.
    n_segments : int or None
        Shooting segments per line (``None``: automatic).
    substeps : int
        Buoy sub-steps per cable step (thesis 3.7).
    coupling_tolerance : float or None
        Relative tolerance of the buoy-line iteration (``None``: the cable tolerance).
    coupling_max_iterations : int or None
        Iteration limit of the buoy-line iteration (``None``: the cable limit).
    initial_state : str
        ``"static"`` (static equilibrium of buoy and legs) or ``"as_given"``.
    formulation : CableFormulation
        Cable formulation code.
    buoy_scheme : IntegrationScheme
        Buoy time-integration scheme code.
    statics_tolerance : float
        Scaled Newton tolerance of the static solver [-].
    statics_max_iterations : int
        Newton iteration limit of the static solver.
    statics_guess : str
        Static start guess, ``"catenary"`` or ``"straight"`` (the cable API takes the name).
    runaway_margin : float or None
        Factor of the runaway bound (:mod:`tetherdyn.coupling.runaway`; ``None``: no check).
    error_estimate : bool
        Also run at 2 dt and report the differences (:mod:`tetherdyn.io.run_error`).
    """

    time_step: float | None
    duration: float | None
    alpha: float
    line_scheme: str
    force_interpolation: str
    tolerance: float
    max_iterations: int
    n_segments: int | None
    substeps: int
    coupling_tolerance: float | None
    coupling_max_iterations: int | None
    initial_state: str
    formulation: CableFormulation
    buoy_scheme: IntegrationScheme
    statics_tolerance: float
    statics_max_iterations: int
    statics_guess: str
    runaway_margin: float | None = 10.0
    error_estimate: bool = False


def compile_solver(case: Case) -> SolverSettings:
    """The solver section in the physics' terms."""
    s = case.solver
    return SolverSettings(
        time_step=s.time_step, duration=s.duration, alpha=s.alpha, line_scheme=s.line_scheme,
        force_interpolation=s.force_interpolation,
        tolerance=s.tolerance,
        max_iterations=s.max_iterations, n_segments=s.n_segments, substeps=s.substeps,
        coupling_tolerance=s.coupling_tolerance, coupling_max_iterations=s.coupling_max_iterations,
        initial_state=s.initial_state,
        formulation=FORMULATION[s.formulation], buoy_scheme=BUOY_SCHEME[s.buoy_scheme],
        statics_tolerance=s.statics.tolerance, statics_max_iterations=s.statics.max_iterations,
        statics_guess=s.statics.guess, runaway_margin=s.runaway_margin,
        error_estimate=s.error_estimate)
