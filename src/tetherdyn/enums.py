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
