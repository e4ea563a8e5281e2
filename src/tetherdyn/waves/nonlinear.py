"""Steady nonlinear regular waves (stream function, Stokes 5) solved by ``raschii``.

raschii (Landet, Apache-2.0) solves Fenton's stream-function equations (Rienecker & Fenton 1981;
Fenton 1988) and evaluates Fenton's (1985) fifth-order Stokes coefficients. It works with the
wave *length* and measures z from the seabed; here the length that gives the requested period
is found by a secant iteration on :math:`T(L) = L/c(L)` to a relative tolerance of 1e-12, and
the solution is converted to the Fourier coefficients evaluated by
:mod:`tetherdyn.waves.fourier_kernels` (so kernels never call Python):

* stream function: :math:`u_h = k\\sum_j j B^{\\psi}_j \\cosh jk(z+h)/\\cosh jkh\\,\\cos j\\theta`,
  so ``B_j = j k B^psi_j``; raschii's elevation is a trapezoidal cosine series of the collocation
  elevations :math:`\\eta_m`, :math:`E_j = (2/N) w_j \\sum_m w_m \\eta_m \\cos(jm\\pi/N)` with
  half weights at the ends, which gives ``E_j`` after subtracting the depth from ``E_0``;
* Stokes 5: :math:`u_h = C_0\\sqrt{g/k^3}\\sum_{i,j}\\epsilon^i A_{ij}\\,jk\\cosh(jkz_b)\\cos
  j\\theta`, so ``B_j = C_0 sqrt(g/k^3) j k sum_i eps^i A_ij cosh(jkh)`` (the product
  ``A_ij cosh(jkh)`` is formed in logarithms, finite for any depth), and the elevation
  harmonics are collected from Fenton's (1985) ``B_ij``.

Waves above the highest-wave limit are refused with the Fenton (1990) fit of Williams's (1981)
highest waves, :func:`max_wave_height`.

References
----------
M. M. Rienecker and J. D. Fenton, *J. Fluid Mech.* 104 (1981) 119-137.
doi:10.1017/S0022112081002851
J. D. Fenton, "A fifth-order Stokes theory for steady waves", *J. Waterway, Port, Coastal and
Ocean Eng.* 111(2) (1985) 216-234. doi:10.1061/(ASCE)0733-950X(1985)111:2(216)
J. D. Fenton, *Computers & Geosciences* 14(3) (1988) 357-368.
doi:10.1016/0098-3004(88)90066-0
J. D. Fenton, "Nonlinear wave theories", in *The Sea* vol. 9, Wiley (1990) 3-25.
J. M. Williams, "Limiting gravity waves in water of finite depth", *Phil. Trans. R. Soc. A* 302
(1981) 139-188. doi:10.1098/rsta.1981.0159
T. Landet, raschii, https://github.com/TormodLandet/raschii
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import raschii
from numpy.typing import NDArray
from raschii.common import NonConvergenceError
from raschii.wave_stokes import stokes_coefficients

from tetherdyn.errors import InputError
from tetherdyn.waves.dispersion import wave_length

__all__ = ["FourierWave", "max_wave_height", "stokes5", "stream_function"]


@dataclass(frozen=True, eq=False)
class FourierWave:
    """A resolved steady wave: Fourier coefficients and integral properties.

    Attributes
    ----------
    coefficients : ndarray, float64[N+1, 2]
        ``B_j`` [m/s] (column 0, row 0 unused) and ``E_j`` [m] (column 1).
    k : float
        Wave number [1/m].
    omega : float
        Angular frequency [rad/s].
    celerity : float
        Phase speed c [m/s].
    length : float
        Wave length [m].
    period : float
        Period [s].
    crest : float
        Crest elevation above the still-water level [m].
    trough : float
        Trough elevation (negative) [m].
    order : int
        Number of Fourier modes N.
    """

    coefficients: NDArray[np.float64]
    k: float
    omega: float
    celerity: float
    length: float
    period: float
    crest: float
    trough: float
    order: int


def max_wave_height(length: float, depth: float) -> float:
    """Height of the highest steady wave [m] (Fenton 1990 fit to Williams 1981).

    .. math:: \\frac{H_{max}}{h} = \\frac{0.141063\\lambda + 0.0095721\\lambda^2
              + 0.0077829\\lambda^3}{1 + 0.0788340\\lambda + 0.0317567\\lambda^2
              + 0.0093407\\lambda^3},\\qquad \\lambda = L/h

    Parameters
    ----------
    length : float
        Wave length L [m].
    depth : float
        Depth h [m].
    """
    lam = length / depth
    num = 0.141063 * lam + 0.0095721 * lam**2 + 0.0077829 * lam**3
    den = 1.0 + 0.0788340 * lam + 0.0317567 * lam**2 + 0.0093407 * lam**3
    return depth * num / den


def _length_for_period(period_of: Callable[[float], float], period: float, l0: float) -> float:
    """Secant iteration on T(L) = period, from the linear length ``l0`` [m]."""
    la, lb = l0, 1.02 * l0
    ta, tb = period_of(la) - period, period_of(lb) - period
    for _ in range(40):
        if tb == ta:
            break
        lc = lb - tb * (lb - la) / (tb - ta)
        la, ta = lb, tb
        lb, tb = lc, period_of(lc) - period
        if abs(lb - la) <= 1e-12 * abs(lb):
            return lb
    raise NonConvergenceError("no wave length found for the requested period")


def _check_breaking(height: float, period: float, depth: float, g: float, length: float | None,
                    ) -> None:
    if length is None:
        # Nonlinear waves are longer than linear ones of the same period (L = cT), but by less
        # than 50 % (deep water: c/c_lin <= 1.092 for the highest wave, so 20 % when
        # kh_lin > 3; solitary limit sqrt(1 + 0.83) = 1.35), so this bound refuses only waves
        # that are certainly too high, before an expensive solve.
        lin = float(wave_length(period, depth, g))
        length = (1.2 if 2.0 * math.pi * depth / lin > 3.0 else 1.5) * lin
    hmax = max_wave_height(length, depth)
    if height > hmax:
        raise InputError("waves.height", height,
                         f"a height below the breaking limit H_max = {hmax:.6g} m "
                         f"(Fenton 1990 fit, L = {length:.6g} m, depth = {depth:.6g} m)")


def _default_order(height: float, period: float, depth: float, g: float) -> int:
    length = float(wave_length(period, depth, g))
    ratio = height / max_wave_height(length, depth)
    n = 16
    if ratio > 0.6:
        n = 24
    if ratio > 0.85:
        n = 32
    if length / depth > 15.0:
        n += 8
    return n


def _check_regular(height: float, period: float) -> None:
    if not (math.isfinite(height) and height > 0.0):
        raise InputError("waves.height", height, "a finite height > 0 m")
    if not (math.isfinite(period) and period > 0.0):
        raise InputError("waves.period", period, "a finite period > 0 s")


def stream_function(height: float, period: float, depth: float, g: float,
                    order: int | None = None) -> FourierWave:
    """Solve a stream-function wave of given height and period (raschii's Fenton solver).

    Parameters
    ----------
    height : float
        Wave height [m].
    period : float
        Period [s] (zero mean Eulerian current).
    depth : float
        Depth [m].
    g : float
        Gravitational acceleration [m/s^2].
    order : int or None
        Number of Fourier modes N; ``None``: chosen from the steepness.

    Returns
    -------
    FourierWave

    Raises
    ------
    InputError
        Non-positive height or period, order < 2, or a wave beyond the breaking limit (or so
        close to it that the solver does not converge).
    """
    _check_regular(height, period)
    _check_breaking(height, period, depth, g, None)
    if order is None:
        order = _default_order(height, period, depth, g)
    if int(order) != order or order < 2:
        raise InputError("waves.order", order, "an integer >= 2")
    n = int(order)

    def solve(length: float) -> raschii.FentonWave:
        return raschii.FentonWave(height=height, depth=depth, length=length, N=n, g=g)

    try:
        length = _length_for_period(lambda ell: solve(ell).period, period,
                                    float(wave_length(period, depth, g)))
        wave = solve(length)
    except (NonConvergenceError, OverflowError, FloatingPointError,
            np.linalg.LinAlgError) as exc:
        raise InputError("waves.height", height,
                         "a wave the stream-function solver converges on; this one is at or "
                         f"beyond the breaking limit ({exc})") from exc
    _check_breaking(height, period, depth, g, length)
    k = float(wave.k)
    coef = np.zeros((n + 1, 2))
    j = np.arange(n + 1)
    coef[1:, 0] = j[1:] * k * wave.data["B"][1:]
    weights = np.full(n + 1, 2.0 / n)
    weights[0] = weights[n] = 1.0 / n
    coef[:, 1] = weights * wave.E
    coef[0, 1] -= depth
    return FourierWave(coefficients=coef, k=k, omega=float(wave.omega), celerity=float(wave.c),
                       length=float(wave.length), period=float(wave.period),
                       crest=float(wave.eta[0] - depth), trough=float(wave.eta[-1] - depth),
                       order=n)


def _log_cosh(x: float) -> float:
    return x + math.log1p(math.exp(-2.0 * x)) - math.log(2.0)


def stokes5(height: float, period: float, depth: float, g: float) -> FourierWave:
    """Fifth-order Stokes wave (Fenton 1985, coefficients from raschii) as a Fourier wave.

    Parameters and errors as :func:`stream_function`.
    """
    _check_regular(height, period)
    _check_breaking(height, period, depth, g, None)

    def solve(length: float) -> raschii.StokesWave:
        return raschii.StokesWave(height=height, depth=depth, length=length, N=5, g=g)

    length = _length_for_period(lambda ell: solve(ell).period, period,
                                float(wave_length(period, depth, g)))
    _check_breaking(height, period, depth, g, length)
    wave = solve(length)
    k = float(wave.k)
    kd = min(k * depth, 50.0 * math.pi)  # raschii's own cap on kd
    d = stokes_coefficients(kd, 5)
    eps = k * height / 2.0
    scale = d["C0"] * math.sqrt(g / k**3)
    coef = np.zeros((6, 2))
    for jj in range(1, 6):
        total = 0.0
        for ii in range(1, 6):
            a = d.get(f"A{ii}{jj}", 0.0)
            if a != 0.0:
                total += math.copysign(
                    math.exp(math.log(abs(a)) + ii * math.log(eps) + _log_cosh(jj * kd)), a)
        coef[jj, 0] = scale * jj * k * total
    b = d
    coef[1, 1] = eps + eps**3 * b["B31"] - eps**5 * (b["B53"] + b["B55"])
    coef[2, 1] = eps**2 * b["B22"] + eps**4 * b["B42"]
    coef[3, 1] = -(eps**3) * b["B31"] + eps**5 * b["B53"]
    coef[4, 1] = eps**4 * b["B44"]
    coef[5, 1] = eps**5 * b["B55"]
    coef[:, 1] /= k
    crest = float(np.sum(coef[:, 1]))
    trough = float(np.sum(coef[:, 1] * (-1.0) ** np.arange(6)))
    return FourierWave(coefficients=coef, k=k, omega=float(wave.omega), celerity=float(wave.c),
                       length=float(wave.length), period=float(wave.period), crest=crest,
                       trough=trough, order=5)
