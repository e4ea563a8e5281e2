"""Wave fields (linear, stream function, Stokes 5, spectral and recorded seas) and kernels.

Python API: :func:`make_environment` and the wave descriptions; kernels in
:mod:`tetherdyn.waves.field` (``elevation``, ``slope``, ``fluid_kinematics``,
``fluid_total_acceleration``).
"""

from tetherdyn.waves.dispersion import group_velocity, phase_velocity, wave_length, wave_number
from tetherdyn.waves.environment import Environment, empty_env, make_environment
from tetherdyn.waves.specs import (
    AiryWave,
    RecordedSea,
    SpectralSea,
    Stokes5Wave,
    StreamFunctionWave,
    WaveSpec,
)
from tetherdyn.waves.spectra import (
    cos2s_spreading,
    dnv_gamma,
    jonswap,
    pierson_moskowitz,
    spectral_moment,
)

__all__ = [
    "AiryWave",
    "Environment",
    "RecordedSea",
    "SpectralSea",
    "Stokes5Wave",
    "StreamFunctionWave",
    "WaveSpec",
    "cos2s_spreading",
    "dnv_gamma",
    "empty_env",
    "group_velocity",
    "jonswap",
    "make_environment",
    "phase_velocity",
    "pierson_moskowitz",
    "spectral_moment",
    "wave_length",
    "wave_number",
]
