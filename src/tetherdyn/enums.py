"""Integer codes that kernels see in place of the names users write (leaf module).

Users write names in case files (``kind: stream_function``); ``model/compile.py`` maps them to
these codes. Kernels never see strings.
"""

from enum import IntEnum


class WaveKind(IntEnum):
    """How the wave field is represented in the kernel."""

    NONE = 0
    LINEAR_SUM = 1  # Airy regular wave, irregular sea or record: sum of linear components
    FOURIER = 2  # stream-function (Fenton) or Stokes-5 wave evaluated from its Fourier series


class Stretching(IntEnum):
    """Kinematics above the still-water level."""

    WHEELER = 0
    EXTRAPOLATION = 1
    NONE = 2


class CurrentKind(IntEnum):
    """Current depth profile."""

    NONE = 0
    UNIFORM = 1
    POWER_LAW = 2
    PIECEWISE_LINEAR = 3


class SpectrumKind(IntEnum):
    """Wave spectrum of an irregular sea."""

    JONSWAP = 0
    PIERSON_MOSKOWITZ = 1


class IntegrationScheme(IntEnum):
    """Fixed-step scheme of the buoy (and any first-order) time integration."""

    HEUN = 0  # modified Euler predictor-corrector (thesis 3.47-3.48)
    ABM4 = 1  # Adams-Bashforth-Moulton 4 predictor-corrector (thesis 3.53-3.54)
    RK4 = 2  # classical Runge-Kutta 4 (reference)


class BuoyShape(IntEnum):
    """Axisymmetric hull shape of a buoy (closed forms, or a piecewise-linear profile)."""

    SPHERE = 0
    SPHEROID = 1
    CYLINDER = 2
    PROFILE = 3


class Hydrostatics(IntEnum):
    """Buoyancy model: thesis axial immersion + waterplane moment, or exact inclined volume."""

    AXIAL = 0
    EXACT = 1


class LoadIntegration(IntEnum):
    """Where the buoy's drag / fluid-inertia loads are evaluated."""

    POINT = 0  # at the centre of buoyancy (thesis A.6, A.7)
    STRIPS = 1  # integrated in strips along the wetted length (thesis 2.7-2.8, C.14-C.19)


class AddedMassScaling(IntEnum):
    """Whether the added-mass matrix scales with the instantaneous wetted volume."""

    CONSTANT = 0
    WETTED = 1  # thesis A.3: rho V_wet(t) C_A


class LoadFrame(IntEnum):
    """Frame in which a concentrated load's direction is fixed."""

    GLOBAL = 0
    BODY = 1


class LoadTime(IntEnum):
    """Time dependence of a concentrated load (thesis 2.2.4)."""

    CONSTANT = 0
    SINUSOIDAL = 1
    TABLE = 2


class StrainLaw(IntEnum):
    """Constitutive law eps(T) of a mooring line (cable kernels)."""

    ELASTIC = 0  # T = EA eps
    POLYNOMIAL = 1  # T = c1 eps + c2 eps^2 + c3 eps^3 (thesis cubic)
    TABLE = 2  # piecewise-linear (strain, tension) table


class LineEndKind(IntEnum):
    """How one end of a mooring line is driven (cable time loop)."""

    FIXED = 0
    SINUSOIDAL = 1
    TABULATED_MOTION = 2
    FORCE = 3
    TABULATED_FORCE = 4
    EXTERNAL = 5  # position handed step by step by the coupling layer


class LineBoundary(IntEnum):
    """Boundary-condition type of one line end as the step kernel sees it."""

    POSITION = 0  # r(end) prescribed [m]
    FORCE = 1  # external force applied to the line end prescribed [N]


class LineEventKind(IntEnum):
    """Kinds of numerical events recorded by the cable solver."""

    NO_CONVERGENCE = 1  # Newton did not reach the tolerance; best iterate kept
    SLACK_START = 2  # |T| fell below the slack threshold somewhere on the line
    SLACK_END = 3  # the line is taut again
    NON_FINITE = 4  # a non-finite value was met; the previous state was kept
    DAMPED_STEP = 5  # the step converged only when retried with alpha = 1


class CableFormulation(IntEnum):
    """Cable equations: the thesis's large-angle or small-angle formulation (thesis 2.3)."""

    LARGE_ANGLE = 0
    SMALL_ANGLE = 1


class LineStatus(IntEnum):
    """Outcome of one line solve (``cable.shooting.solve_bvp``: 0-4) or line step
    (``cable.step.line_step``: any).

    The kernels read these codes as the module constants of :mod:`tetherdyn.cable.events`;
    :func:`tetherdyn.cable.events.line_event` maps each to the :class:`Event` it logs.
    """

    CONVERGED = 0
    MAX_ITER = 1  # Newton iteration limit reached
    LINE_SEARCH = 2  # the line search found no decrease of the merit function
    SINGULAR = 3  # Newton matrix singular
    NON_FINITE = 4  # the start guess could not be evaluated (the line keeps its last shape)
    DAMPED = 5  # converged only when retried with alpha = 1 (backward Euler)
    RESTARTED = 6  # the dynamic step failed; quasi-static equilibrium at the new end positions
    LUMPED = 7  # taken by the lumped-mass fallback (cable.lumped) at the requested scheme


#: Line statuses of a step that is a valid step of the requested (or the damped) scheme.
LINE_STEP_OK = (LineStatus.CONVERGED, LineStatus.DAMPED, LineStatus.LUMPED)


class StepStatus(IntEnum):
    """Status of a buoy or coupled time loop (``counters[K_STATUS]``); non-zero stops the run."""

    OK = 0
    NON_FINITE = 1  # non-finite buoy state
    SINGULAR = 2  # singular buoy mass matrix
    RUNAWAY = 3  # runaway motion: the small-angle rotation bound, or motion faster than the
    #              inputs can drive (tetherdyn.coupling.runaway)


class Event(IntEnum):
    """Kind of a numerical event logged by a line run or a coupled run (one vocabulary).

    The name users see is :func:`event_name`: the member's name in lower case; a line run (one
    line, so no leg) drops the ``line_`` prefix (``LINE_LUMPED_STEP`` is ``lumped_step`` there).
    """

    COUPLING_NOT_CONVERGED = 1  # value: coupling error or residual [-]
    LINE_NO_CONVERGENCE = 2  # value: scaled residual of the best iterate [-]
    SLACK_START = 3  # value: minimum tension [N]
    SLACK_END = 4  # value: minimum tension [N]
    LINE_NON_FINITE = 5
    BUOY_CORRECTOR_NOT_CONVERGED = 6  # value: number of unconverged sub-steps
    BUOY_NON_FINITE = 7
    BUOY_SINGULAR_MASS_MATRIX = 8
    LINE_DAMPED_STEP = 9
    LINE_QUASI_STATIC_RESTART = 10
    LINE_LUMPED_STEP = 11
    COUPLING_STEP_RETRIED = 12  # small-angle: the step is retried from a fresh Jacobian
    BUOY_RUNAWAY = 13  # value: rotation magnitude |theta| [rad] that stopped the run
    BUOY_SPEED_RUNAWAY = 14  # value: speed of G [m/s] beyond the run's bound (coupling.runaway)
    BUOY_SPIN_RUNAWAY = 15  # value: angular speed [rad/s] beyond the run's bound


def event_name(kind: int, line_run: bool = False) -> str:
    """Name of event code ``kind`` (``line_run``: as a line run reports it, without ``line_``)."""
    name = Event(kind).name.lower()
    return name.removeprefix("line_") if line_run else name
