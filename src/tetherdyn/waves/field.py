"""The environment as kernels see it: one packed tuple of arrays, and point evaluators.

Every physics kernel that needs the sea (cable, buoy, coupled loop) receives an ``env`` tuple

    env = (ipar, rpar, comp, fourier, current)

* ``ipar``  int64[4]: ``[wave_kind, stretching, current_kind, n_fourier]``
  (codes of :mod:`tetherdyn.enums`).
* ``rpar``  float64[16]: ``[depth, g, rho, ramp_duration, cos_heading, sin_heading,
  fourier_k, fourier_c, fourier_omega, fourier_ubar, current_cos, current_sin,
  current_speed, current_exponent, current_reference_depth, phase_x0]``.
* ``comp``  float64[n, 6]: linear components ``amp [m], omega [rad/s], k [1/m], phase [rad],
  cos(dir), sin(dir)`` (dir = direction of travel, from +x counter-clockwise).
* ``fourier`` float64[m, 2]: stream-function / Stokes Fourier coefficients
  (column 0: velocity coefficients, column 1: elevation coefficients), see
  :mod:`tetherdyn.waves.streamfunction`.
* ``current`` float64[p, 2]: piecewise-linear current profile ``z [m], speed [m/s]``.

The tuple is built by :func:`tetherdyn.waves.environment.make_environment` (Python) and never
changes during a run. Kernels call the functions below with scalars and get scalars or tuples,
so no small arrays are allocated in inner loops.

Conventions: z up from the still-water level, seabed at ``z = -depth``; fluid velocity and
acceleration are zero above the instantaneous free surface (the point is in air).
"""

from __future__ import annotations

import math

import numpy as np

from tetherdyn._jit import njit

DEPTH, G, RHO, RAMP, COS_H, SIN_H = 0, 1, 2, 3, 4, 5
F_K, F_C, F_OMEGA, F_UBAR = 6, 7, 8, 9
C_COS, C_SIN, C_SPEED, C_EXP, C_REF = 10, 11, 12, 13, 14
N_RPAR = 16
N_IPAR = 4


def empty_env(depth: float, rho: float, g: float) -> tuple:
    """Still water, no current: the environment of a statics run or a test in calm water.

    Parameters
    ----------
    depth : float
        Water depth [m], > 0.
    rho : float
        Water density [kg/m^3].
    g : float
        Gravitational acceleration [m/s^2].
    """
    ipar = np.zeros(N_IPAR, dtype=np.int64)
    rpar = np.zeros(N_RPAR)
    rpar[DEPTH], rpar[G], rpar[RHO] = depth, g, rho
    rpar[COS_H] = 1.0
    rpar[C_COS] = 1.0
    return (ipar, rpar, np.zeros((0, 6)), np.zeros((0, 2)), np.zeros((0, 2)))


@njit
def ramp(rpar, t):
    """Half-cosine amplitude ramp from rest and its time derivative.

    .. math:: R(t) = \\tfrac12 (1 - \\cos(\\pi t / T_r)),\\; 0 \\le t < T_r;\\quad R = 1 \\text{ after}

    Returns ``(R, dR/dt)`` [-, 1/s].
    """
    tr = rpar[RAMP]
    if tr <= 0.0 or t >= tr:
        return 1.0, 0.0
    if t <= 0.0:
        return 0.0, 0.0
    return 0.5 * (1.0 - math.cos(math.pi * t / tr)), 0.5 * math.pi / tr * math.sin(math.pi * t / tr)


@njit
def _linear_elevation(comp, x, y, t):
    eta = 0.0
    for j in range(comp.shape[0]):
        th = comp[j, 2] * (x * comp[j, 4] + y * comp[j, 5]) - comp[j, 1] * t + comp[j, 3]
        eta += comp[j, 0] * math.cos(th)
    return eta


@njit
def elevation(env, x, y, t):
    """Free-surface elevation eta(x, y, t) [m] above the still-water level, ramp included."""
    ipar, rpar, comp = env[0], env[1], env[2]
    if ipar[0] == 0:
        return 0.0
    r, _ = ramp(rpar, t)
    return r * _linear_elevation(comp, x, y, t)


@njit
def _depth_ratios(k, z, h):
    """cosh(k(z+h))/sinh(kh) and sinh(k(z+h))/sinh(kh), overflow-free for any kh."""
    e2 = math.exp(-2.0 * k * h)
    ez = math.exp(k * z)
    ezz = math.exp(-k * (z + 2.0 * h))
    den = 1.0 - e2
    return (ez + ezz) / den, (ez - ezz) / den


@njit
def _current(rpar, ipar, z):
    kind = ipar[2]
    if kind == 0:
        return 0.0, 0.0
    s = rpar[C_SPEED]
    return s * rpar[C_COS], s * rpar[C_SIN]


@njit
def fluid_kinematics(env, x, y, z, t):
    """Fluid velocity and local acceleration at a point, waves plus current.

    Returns ``(ux, uy, uz, ax, ay, az)`` [m/s, m/s^2]; ``a`` is the local derivative
    :math:`\\partial u / \\partial t` (ramp included). Zero above the free surface.
    """
    ipar, rpar, comp = env[0], env[1], env[2]
    h = rpar[DEPTH]
    ux = uy = uz = ax = ay = az = 0.0
    if ipar[0] != 0:
        r, dr = ramp(rpar, t)
        eta = r * _linear_elevation(comp, x, y, t)
        if z > eta:
            return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
        zs = (z - eta) * h / (h + eta)  # Wheeler stretching
        for j in range(comp.shape[0]):
            a, w, k = comp[j, 0], comp[j, 1], comp[j, 2]
            cd, sd = comp[j, 4], comp[j, 5]
            th = k * (x * cd + y * sd) - w * t + comp[j, 3]
            ch, sh = _depth_ratios(k, zs, h)
            c, s = math.cos(th), math.sin(th)
            uh = a * w * ch * c
            uv = a * w * sh * s
            ah = a * w * w * ch * s
            av = -a * w * w * sh * c
            ux += r * uh * cd + dr * uh / w * 0.0
            uy += r * uh * sd
            uz += r * uv
            ax += r * ah * cd + dr * uh * cd
            ay += r * ah * sd + dr * uh * sd
            az += r * av + dr * uv
    cx, cy = _current(rpar, ipar, z)
    return ux + cx, uy + cy, uz, ax, ay, az
