"""Physics-layer descriptions of the sea state (frozen dataclasses, SI floats, radians).

These are what :func:`tetherdyn.waves.environment.make_environment` accepts; the schema layer
builds them from user input. Validation (with :class:`~tetherdyn.errors.InputError` naming the
field, e.g. ``waves.height``) happens when the environment is built, where the depth is known.
Headings are the direction of wave travel, from +x counter-clockwise seen from above [rad].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from tetherdyn.enums import SpectrumKind

__all__ = [
    "AiryWave",
    "RecordedSea",
    "SpectralSea",
    "Stokes5Wave",
    "StreamFunctionWave",
    "WaveSpec",
]


@dataclass(frozen=True)
class AiryWave:
    """Regular linear wave :math:`\\eta = (H/2)\\cos(k(x\\cos\\beta + y\\sin\\beta) - \\omega t
    + \\varphi)`.

    Parameters
    ----------
    height : float
        Wave height H [m], > 0.
    period : float
        Period T [s], > 0.
    heading : float
        Direction of travel beta [rad].
    phase : float
        Phase phi [rad] (crest at the origin at t = 0 for phi = 0).
    """

    height: float
    period: float
    heading: float = 0.0
    phase: float = 0.0


@dataclass(frozen=True)
class StreamFunctionWave:
    """Regular nonlinear wave by Fenton's stream-function (Fourier approximation) method.

    Crest at the origin at t = 0; zero mean Eulerian current (the period is the one seen by a
    fixed observer when no current is added).

    Parameters
    ----------
    height : float
        Wave height H [m], > 0, below the breaking limit.
    period : float
        Period T [s], > 0.
    heading : float
        Direction of travel [rad].
    order : int or None
        Number of Fourier modes N (>= 2); ``None`` chooses it from the steepness (16, 24 or 32
        as H/H_max exceeds 0.6 and 0.85; 8 more for long waves, L/h > 15).
    """

    height: float
    period: float
    heading: float = 0.0
    order: int | None = None


@dataclass(frozen=True)
class Stokes5Wave:
    """Regular fifth-order Stokes wave (Fenton 1985), crest at the origin at t = 0.

    Parameters
    ----------
    height : float
        Wave height H [m], > 0.
    period : float
        Period T [s], > 0.
    heading : float
        Direction of travel [rad].
    """

    height: float
    period: float
    heading: float = 0.0


@dataclass(frozen=True)
class SpectralSea:
    """Irregular sea realized from a spectrum as a sum of linear components.

    Parameters
    ----------
    spectrum : SpectrumKind
        JONSWAP or PIERSON_MOSKOWITZ.
    hs : float
        Significant wave height [m], > 0.
    tp : float
        Peak period [s], > 0.
    gamma : float or None
        JONSWAP peak-enhancement factor (>= 1); ``None``: DNV's rule.
    heading : float
        Mean direction of travel [rad].
    seed : int
        Seed of the random phases and frequencies (numpy ``default_rng``).
    n_components : int
        Number of frequencies.
    f_min, f_max : float or None
        Frequency range [Hz]; defaults 0.5/Tp and 5/Tp.
    spreading_s : float or None
        Cos-2s spreading exponent; ``None``: long-crested.
    n_directions : int
        Number of directions per frequency (> 1 only with ``spreading_s``).
    """

    spectrum: SpectrumKind
    hs: float
    tp: float
    gamma: float | None = None
    heading: float = 0.0
    seed: int = 0
    n_components: int = 200
    f_min: float | None = None
    f_max: float | None = None
    spreading_s: float | None = None
    n_directions: int = 1


@dataclass(frozen=True, eq=False)
class RecordedSea:
    """Irregular sea reproducing a measured elevation record at the origin.

    Parameters
    ----------
    time : ndarray
        Uniformly spaced sample times [s].
    elevation : ndarray
        Surface elevation at the origin [m] (its mean is removed: the still-water level is
        z = 0 by definition).
    heading : float
        Direction of travel of all components [rad].
    f_max : float or None
        Discard components above this frequency [Hz]; ``None`` keeps all up to Nyquist.
    """

    time: NDArray[np.float64]
    elevation: NDArray[np.float64]
    heading: float = 0.0
    f_max: float | None = None


WaveSpec = AiryWave | StreamFunctionWave | Stokes5Wave | SpectralSea | RecordedSea
