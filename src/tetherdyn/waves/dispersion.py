"""Linear dispersion relation of surface gravity waves on water of finite or infinite depth.

.. math:: \\omega^2 = g k \\tanh(k h)

solved for the wave number :math:`k` by Newton's method on :math:`X = kh` from Eckart's
(1952) explicit approximation :math:`X_0 = \\alpha / \\sqrt{\\tanh \\alpha}`,
:math:`\\alpha = \\omega^2 h/g`,
which is within 5 % everywhere, so that four to six Newton steps reach machine precision.
All functions are vectorized over numpy arrays and are Python-level (they run once per case,
when the environment is built; kernels receive the resolved wave numbers).

References
----------
C. Eckart, "The propagation of gravity waves from deep to shallow water", National Bureau of
Standards Circular 521 (1952) 165-173.
R. G. Dean and R. A. Dalrymple, *Water Wave Mechanics for Engineers and Scientists*, World
Scientific (1991), ch. 3-4. doi:10.1142/1232
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "group_velocity",
    "phase_velocity",
    "wave_length",
    "wave_number",
]

_MAX_NEWTON = 50


def wave_number(omega: ArrayLike, depth: float, g: float) -> NDArray[np.float64]:
    """Wave number from angular frequency by the linear dispersion relation.

    .. math:: \\omega^2 = g k \\tanh(k h)

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], > 0.
    depth : float
        Water depth h [m], > 0; ``math.inf`` gives deep water, :math:`k = \\omega^2/g`.
    g : float
        Gravitational acceleration [m/s^2].

    Returns
    -------
    ndarray
        Wave number k [1/m], same shape as ``omega``.

    Notes
    -----
    Newton's method on :math:`f(X) = X \\tanh X - \\alpha`, :math:`X = kh`,
    :math:`f'(X) = \\tanh X + X (1 - \\tanh^2 X)`, started from Eckart's approximation. ``f`` is
    convex-increasing for X > 0 so Newton's iterates converge monotonically after the first step;
    the loop stops when the relative change is below 4 ulp (at most 50 steps, never reached in
    practice).
    """
    w = np.asarray(omega, dtype=float)
    if np.any(~np.isfinite(w)) or np.any(w <= 0.0):
        raise ValueError("omega must be finite and > 0")
    k_deep = w * w / g
    if math.isinf(depth):
        return np.asarray(k_deep, dtype=float)
    alpha = k_deep * depth
    x = alpha / np.sqrt(np.tanh(alpha))
    for _ in range(_MAX_NEWTON):
        th = np.tanh(x)
        dx = (x * th - alpha) / (th + x * (1.0 - th * th))
        x = x - dx
        if np.all(np.abs(dx) <= 4.0 * np.finfo(float).eps * x):
            break
    return np.asarray(x / depth, dtype=float)


def wave_length(period: ArrayLike, depth: float, g: float) -> NDArray[np.float64]:
    """Linear wave length :math:`L = 2\\pi/k` [m] of waves of period ``period`` [s]."""
    return 2.0 * np.pi / wave_number(2.0 * np.pi / np.asarray(period, dtype=float), depth, g)


def phase_velocity(omega: ArrayLike, depth: float, g: float) -> NDArray[np.float64]:
    """Phase velocity (celerity) :math:`c = \\omega / k` [m/s]."""
    w = np.asarray(omega, dtype=float)
    return w / wave_number(w, depth, g)


def group_velocity(omega: ArrayLike, depth: float, g: float) -> NDArray[np.float64]:
    """Group velocity [m/s].

    .. math:: c_g = \\frac{c}{2}\\left(1 + \\frac{2kh}{\\sinh 2kh}\\right)

    (:math:`c_g = c/2` in deep water, :math:`c_g = c = \\sqrt{gh}` in the shallow limit).
    """
    w = np.asarray(omega, dtype=float)
    k = wave_number(w, depth, g)
    c = w / k
    if math.isinf(depth):
        return 0.5 * c
    kh2 = 2.0 * k * depth
    # 2kh/sinh(2kh) written with exp(-2kh) so that it underflows to 0 instead of overflowing.
    ratio = np.where(kh2 > 700.0, 0.0, kh2 / np.sinh(np.minimum(kh2, 700.0)))
    return 0.5 * c * (1.0 + ratio)
