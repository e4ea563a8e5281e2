"""Irregular seas as sums of linear components: realization of a spectrum, analysis of a record.

Both return the component table of the packed environment, float64[n, 6] with columns
``amp [m], omega [rad/s], k [1/m], phase [rad], cos(dir), sin(dir)``, so that

.. math:: \\eta(x, y, t) = \\sum_i a_i \\cos(k_i(x\\cos\\beta_i + y\\sin\\beta_i) - \\omega_i t
          + \\varphi_i).

**Frequency discretization of a spectrum** (:func:`realize_spectrum`). The band
:math:`[\\omega_{min}, \\omega_{max}]` is cut into N equal bins of width
:math:`\\Delta\\omega`; component i gets a frequency drawn uniformly inside its bin,
:math:`\\omega_i = \\omega_{min} + (i + u_i)\\Delta\\omega`, and the amplitude of the bin's whole
variance, :math:`a_i = \\sqrt{2\\int_{bin} S\\,d\\omega}` (8-point Gauss-Legendre per bin), so
:math:`\\sum a_i^2/2 = \\int_{\\omega_{min}}^{\\omega_{max}} S\\,d\\omega` whatever the draws.
Why the perturbation: equally spaced frequencies :math:`\\omega_i = \\omega_0 + i\\Delta\\omega`
make the sum periodic with the repeat period :math:`2\\pi/\\Delta\\omega` (444 s for 200
components over 0.5-5 f_p at Tp = 10 s, so a 3-hour record would repeat 24 times). With
independent uniform offsets the frequencies are rationally independent (with probability 1),
the sum never repeats, and the autocorrelation at the former repeat lag,
:math:`\\sum_i (a_i^2/2)\\cos(2\\pi u_i)/m_0`, has mean 0 and is of order
:math:`1/\\sqrt{N_{eff}}`. Random draws come from ``numpy.random.default_rng(seed)`` in a fixed
order (N frequency offsets, then one phase per component, frequency-major), so the same seed
always gives the same sea.

**Directional spreading.** With cos-2s spreading, each frequency is split over
``n_directions`` equal bins covering the full circle around the mean heading (the middle one
centred on it when ``n_directions`` is odd), with weights :math:`\\int_{bin} D\\,d\\theta`
(normalized to sum 1) and independent random phases (double summation).

**Record analysis** (:func:`analyse_record`). For n samples at spacing :math:`\\Delta t` the
real FFT :math:`X_m` gives :math:`\\eta(t_0 + p\\Delta t) = \\bar\\eta
+ \\sum_{m=1}^{\\lfloor n/2\\rfloor} |c_m|\\cos(\\omega_m p\\Delta t + \\arg c_m)`
with :math:`\\omega_m = 2\\pi m/(n\\Delta t)`,
:math:`c_m = 2X_m/n` (:math:`X_{n/2}/n` for the Nyquist term of an even n), exactly at the
samples. The mean is removed (the still-water level is z = 0); the phase of component m is
:math:`\\varphi_m = \\omega_m t_0 - \\arg c_m`. The record is periodic with period
:math:`n\\Delta t` in the model (that is what an FFT representation means).

References
----------
M. J. Tucker, P. G. Challenor and D. J. T. Carter, "Numerical simulation of a random sea: a
common error and its effect upon wave group statistics", *Applied Ocean Research* 6(2) (1984)
118-122. doi:10.1016/0141-1187(84)90050-6
DNV-RP-C205 (2021), sec. 3.3.2 (simulation of irregular seas, repeat period).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from tetherdyn.enums import SpectrumKind
from tetherdyn.errors import InputError
from tetherdyn.waves.dispersion import wave_number
from tetherdyn.waves.specs import RecordedSea, SpectralSea
from tetherdyn.waves.spectra import cos2s_spreading, jonswap, pierson_moskowitz

__all__ = ["analyse_record", "realize_spectrum", "spectrum_density"]

_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)


def _bin_integrals(f, edges: NDArray[np.float64]) -> NDArray[np.float64]:
    lo, hi = edges[:-1], edges[1:]
    half = 0.5 * (hi - lo)
    mid = 0.5 * (hi + lo)
    pts = mid[:, None] + half[:, None] * _GL_X[None, :]
    return np.asarray((f(pts) * _GL_W[None, :]).sum(axis=1) * half)


def spectrum_density(sea: SpectralSea, omega: NDArray[np.float64]) -> NDArray[np.float64]:
    """Spectral density S(omega) [m^2 s/rad] of the sea state ``sea``."""
    if SpectrumKind(sea.spectrum) == SpectrumKind.PIERSON_MOSKOWITZ:
        return pierson_moskowitz(omega, sea.hs, sea.tp)
    return jonswap(omega, sea.hs, sea.tp, sea.gamma)


def _positive(field: str, value: float | None, what: str) -> None:
    if value is None or not (math.isfinite(value) and value > 0.0):
        raise InputError(field, value, what)


def realize_spectrum(sea: SpectralSea, depth: float, g: float) -> NDArray[np.float64]:
    """Components of one realization of a spectral sea (see the module docstring).

    Parameters
    ----------
    sea : SpectralSea
        Sea state.
    depth : float
        Depth [m].
    g : float
        Gravitational acceleration [m/s^2].

    Returns
    -------
    ndarray, float64[n_components * n_directions, 6]
        Component table.
    """
    _positive("waves.hs", sea.hs, "a finite Hs > 0 m")
    _positive("waves.tp", sea.tp, "a finite Tp > 0 s")
    try:
        kind = SpectrumKind(sea.spectrum)
    except ValueError as exc:
        raise InputError("waves.spectrum", sea.spectrum, "JONSWAP or PIERSON_MOSKOWITZ") from exc
    if kind == SpectrumKind.JONSWAP and sea.gamma is not None and not (
            math.isfinite(sea.gamma) and sea.gamma >= 1.0):
        raise InputError("waves.gamma", sea.gamma, "gamma >= 1 (or None for DNV's rule)")
    if int(sea.n_components) != sea.n_components or sea.n_components < 1:
        raise InputError("waves.n_components", sea.n_components, "an integer >= 1")
    if int(sea.n_directions) != sea.n_directions or sea.n_directions < 1:
        raise InputError("waves.n_directions", sea.n_directions, "an integer >= 1")
    if sea.spreading_s is not None:
        _positive("waves.spreading_s", sea.spreading_s, "a spreading exponent s > 0")
        if sea.n_directions < 2:
            raise InputError("waves.n_directions", sea.n_directions,
                             ">= 2 directions when spreading_s is given")
    elif sea.n_directions != 1:
        raise InputError("waves.spreading_s", None, "a spreading exponent when n_directions > 1")
    f_min = 0.5 / sea.tp if sea.f_min is None else sea.f_min
    f_max = 5.0 / sea.tp if sea.f_max is None else sea.f_max
    _positive("waves.f_min", f_min, "a frequency > 0 Hz")
    if not (math.isfinite(f_max) and f_max > f_min):
        raise InputError("waves.f_max", f_max, f"a frequency > f_min = {f_min} Hz")

    n = int(sea.n_components)
    rng = np.random.default_rng(sea.seed)
    edges = np.linspace(2.0 * math.pi * f_min, 2.0 * math.pi * f_max, n + 1)
    dw = edges[1] - edges[0]
    omega = edges[:-1] + rng.random(n) * dw
    var = _bin_integrals(lambda w: spectrum_density(sea, w), edges)
    amp = np.sqrt(2.0 * np.maximum(var, 0.0))

    nd = int(sea.n_directions)
    if nd == 1:
        dirs = np.array([sea.heading])
        weights = np.array([1.0])
    else:
        assert sea.spreading_s is not None
        dedges = sea.heading - math.pi + 2.0 * math.pi * np.arange(nd + 1) / nd
        dirs = 0.5 * (dedges[:-1] + dedges[1:])
        s = float(sea.spreading_s)
        weights = _bin_integrals(lambda th: cos2s_spreading(th, sea.heading, s), dedges)
        weights = weights / weights.sum()
    phases = 2.0 * math.pi * rng.random(n * nd)
    k = wave_number(omega, depth, g)
    comp = np.empty((n * nd, 6))
    comp[:, 0] = (amp[:, None] * np.sqrt(weights)[None, :]).ravel()
    comp[:, 1] = np.repeat(omega, nd)
    comp[:, 2] = np.repeat(k, nd)
    comp[:, 3] = phases
    comp[:, 4] = np.tile(np.cos(dirs), n)
    comp[:, 5] = np.tile(np.sin(dirs), n)
    return comp


def analyse_record(record: RecordedSea, depth: float, g: float
                   ) -> tuple[NDArray[np.float64], float]:
    """Components reproducing a measured elevation record (see the module docstring).

    Parameters
    ----------
    record : RecordedSea
        Record and options.
    depth : float
        Depth [m].
    g : float
        Gravitational acceleration [m/s^2].

    Returns
    -------
    (ndarray, float)
        Component table float64[n, 6] and the removed mean of the record [m].

    Raises
    ------
    InputError
        Fewer than 8 samples, mismatched lengths, non-finite values, or sample times that are
        not increasing and uniformly spaced (to 1e-6 of the spacing).
    """
    t = np.asarray(record.time, dtype=float).ravel()
    e = np.asarray(record.elevation, dtype=float).ravel()
    if t.size < 8:
        raise InputError("waves.time", t.size, "a record of at least 8 samples")
    if e.size != t.size:
        raise InputError("waves.elevation", e.size, f"{t.size} samples, one per time")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(e))):
        raise InputError("waves.elevation", "non-finite values", "finite times and elevations")
    dt = (t[-1] - t[0]) / (t.size - 1)
    if not dt > 0.0 or np.max(np.abs(np.diff(t) - dt)) > 1e-6 * dt:
        raise InputError("waves.time", "irregular sampling",
                         "increasing sample times with a constant spacing (to 1e-6 of it)")
    if record.f_max is not None:
        _positive("waves.f_max", record.f_max, "a frequency > 0 Hz")
    n = t.size
    mean = float(e.mean())
    spec = np.fft.rfft(e - mean)
    m = np.arange(1, spec.size)
    c = 2.0 * spec[1:] / n
    if n % 2 == 0:
        c[-1] = spec[-1] / n
    omega = 2.0 * math.pi * m / (n * dt)
    keep = np.abs(c) > 0.0
    if record.f_max is not None:
        keep &= omega <= 2.0 * math.pi * record.f_max
    c, omega = c[keep], omega[keep]
    phase = np.mod(omega * t[0] - np.angle(c), 2.0 * math.pi)
    comp = np.empty((omega.size, 6))
    comp[:, 0] = np.abs(c)
    comp[:, 1] = omega
    comp[:, 2] = wave_number(omega, depth, g) if omega.size else omega
    comp[:, 3] = phase
    comp[:, 4] = math.cos(record.heading)
    comp[:, 5] = math.sin(record.heading)
    return comp, mean
