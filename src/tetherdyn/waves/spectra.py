"""Wave spectra (Pierson-Moskowitz, JONSWAP), directional spreading and spectral moments.

Python-level, vectorized functions of the angular frequency :math:`\\omega` [rad/s]; spectra are
one-sided, :math:`\\int_0^\\infty S(\\omega)\\,d\\omega = m_0 = \\sigma_\\eta^2`.

References
----------
DNV, *Environmental conditions and environmental loads*, DNV-RP-C205 (2021), sec. 3.5.5
(spectra, gamma rule) and 3.5.8 (cos-2s spreading).
K. Hasselmann et al., "Measurements of wind-wave growth and swell decay during the Joint North
Sea Wave Project (JONSWAP)", *Dtsch. Hydrogr. Z.* A8(12) (1973).
W. J. Pierson and L. Moskowitz, *J. Geophys. Res.* 69(24) (1964) 5181-5190.
doi:10.1029/JZ069i024p05181
M. S. Longuet-Higgins, D. E. Cartwright and N. D. Smith, "Observations of the directional
spectrum of sea waves using the motions of a floating buoy", *Ocean Wave Spectra*, Prentice-Hall
(1963) 111-136 (the cos-2s spreading function).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "cos2s_spreading",
    "dnv_gamma",
    "jonswap",
    "pierson_moskowitz",
    "spectral_moment",
]


def pierson_moskowitz(omega: ArrayLike, hs: float, tp: float) -> NDArray[np.float64]:
    """Pierson-Moskowitz spectrum (DNV-RP-C205 eq. 3.5.5.1 form).

    .. math:: S_{PM}(\\omega) = \\frac{5}{16} H_s^2 \\omega_p^4 \\omega^{-5}
              \\exp\\left(-\\frac54 (\\omega/\\omega_p)^{-4}\\right)

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], >= 0 (S(0) = 0).
    hs : float
        Significant wave height [m].
    tp : float
        Peak period [s], :math:`\\omega_p = 2\\pi/T_p`.

    Returns
    -------
    ndarray
        Spectral density [m^2 s/rad].
    """
    w = np.asarray(omega, dtype=float)
    wp = 2.0 * math.pi / tp
    out = np.zeros_like(w)
    pos = w > 0.0
    r = wp / w[pos]
    out[pos] = 5.0 / 16.0 * hs * hs * r**4 / w[pos] * np.exp(-1.25 * r**4)
    return out


def dnv_gamma(hs: float, tp: float) -> float:
    """JONSWAP peak-enhancement factor by DNV's rule (DNV-RP-C205 eq. 3.5.5.5).

    With :math:`r = T_p/\\sqrt{H_s}` (T_p in s, H_s in m): 5 for r <= 3.6,
    :math:`\\exp(5.75 - 1.15 r)` for 3.6 < r < 5, 1 for r >= 5.
    """
    r = tp / math.sqrt(hs)
    if r <= 3.6:
        return 5.0
    if r < 5.0:
        return math.exp(5.75 - 1.15 * r)
    return 1.0


def jonswap(omega: ArrayLike, hs: float, tp: float, gamma: float | None = None
            ) -> NDArray[np.float64]:
    """JONSWAP spectrum with DNV's normalizing factor.

    .. math:: S_J(\\omega) = A_\\gamma S_{PM}(\\omega)\\,
              \\gamma^{\\exp\\left(-\\frac{(\\omega-\\omega_p)^2}{2\\sigma^2\\omega_p^2}\\right)},
              \\quad A_\\gamma = 1 - 0.287\\ln\\gamma,\\quad
              \\sigma = 0.07\\ (\\omega\\le\\omega_p),\\ 0.09\\ (\\omega>\\omega_p)

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s].
    hs : float
        Significant wave height [m].
    tp : float
        Peak period [s].
    gamma : float or None
        Peak-enhancement factor [-] (>= 1); ``None`` applies :func:`dnv_gamma`.

    Returns
    -------
    ndarray
        Spectral density [m^2 s/rad].

    Notes
    -----
    :math:`A_\\gamma` normalizes only approximately: :math:`4\\sqrt{m_0}/H_s` is 0.9989 at
    gamma = 2, 1.0012 at 3.3 and 0.9912 at 7 (validation-refs 5.4). No numerical
    renormalization is applied, so the spectrum is DNV's exactly.
    """
    g = dnv_gamma(hs, tp) if gamma is None else float(gamma)
    w = np.asarray(omega, dtype=float)
    wp = 2.0 * math.pi / tp
    sigma = np.where(w <= wp, 0.07, 0.09)
    peak = g ** np.exp(-((w - wp) ** 2) / (2.0 * sigma**2 * wp**2))
    return (1.0 - 0.287 * math.log(g)) * pierson_moskowitz(w, hs, tp) * peak


def spectral_moment(omega: ArrayLike, spectrum: ArrayLike, n: int) -> float:
    """Spectral moment :math:`m_n = \\int \\omega^n S(\\omega)\\,d\\omega` by the trapezoidal rule.

    Parameters
    ----------
    omega : array_like
        Increasing angular frequencies [rad/s].
    spectrum : array_like
        Spectral density at ``omega`` [m^2 s/rad].
    n : int
        Order of the moment.

    Returns
    -------
    float
        :math:`m_n` [m^2 (rad/s)^n].
    """
    w = np.asarray(omega, dtype=float)
    s = np.asarray(spectrum, dtype=float)
    return float(np.trapezoid(w**n * s, w))


def cos2s_spreading(theta: ArrayLike, theta0: float, s: float) -> NDArray[np.float64]:
    """Cos-2s directional spreading function (Longuet-Higgins et al. 1963).

    .. math:: D(\\theta) = \\frac{\\Gamma(s+1)}{2\\sqrt\\pi\\,\\Gamma(s+\\frac12)}
              \\cos^{2s}\\left(\\frac{\\theta-\\theta_0}{2}\\right),\\qquad
              \\int_{-\\pi}^{\\pi} D\\,d\\theta = 1

    Parameters
    ----------
    theta : array_like
        Direction of travel [rad].
    theta0 : float
        Mean direction [rad].
    s : float
        Spreading exponent [-], > 0.

    Returns
    -------
    ndarray
        D [1/rad].
    """
    from scipy.special import gammaln  # 0.2-0.3 s to import: only where a sea is spread

    th = np.asarray(theta, dtype=float)
    norm = math.exp(gammaln(s + 1.0) - gammaln(s + 0.5)) / (2.0 * math.sqrt(math.pi))
    return norm * np.abs(np.cos(0.5 * (th - theta0))) ** (2.0 * s)
