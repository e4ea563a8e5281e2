"""Kernels of the linear (Airy) wave field: sums over the components of ``env.comp``.

Each component ``j`` is a linear wave (Airy theory; Dean & Dalrymple 1991, ch. 3-4)

.. math::

    \\eta_j = a_j \\cos\\theta_j,\\qquad
    \\theta_j = k_j (x\\cos\\beta_j + y\\sin\\beta_j) - \\omega_j t + \\varphi_j,

    u_{h,j} = a_j\\omega_j \\frac{\\cosh k_j(z+h)}{\\sinh k_j h}\\cos\\theta_j,\\qquad
    w_j = a_j\\omega_j \\frac{\\sinh k_j(z+h)}{\\sinh k_j h}\\sin\\theta_j,

with the horizontal velocity :math:`u_{h,j}` along :math:`(\\cos\\beta_j, \\sin\\beta_j)`.
The functions here evaluate the *unramped, unstretched* sums at a (possibly stretched)
elevation ``zs``; :mod:`tetherdyn.waves.field` applies the ramp, the stretching and the current.
The depth functions are written with exponentials of negative arguments only
(:func:`depth_ratios`), so they neither overflow in deep water nor lose precision.

References
----------
R. G. Dean and R. A. Dalrymple, *Water Wave Mechanics for Engineers and Scientists*, World
Scientific (1991). doi:10.1142/1232
"""

from __future__ import annotations

import math

import numpy as np

from tetherdyn._jit import njit


@njit
def depth_ratios(k, zs, h):
    """Depth attenuation of linear waves, overflow-free for any kh.

    Returns ``(cosh k(zs+h) / sinh kh, sinh k(zs+h) / sinh kh)`` [-] for ``-h <= zs`` (zs may be
    slightly above 0). Multiplying numerator and denominator by :math:`e^{-kh}`:
    :math:`(e^{k z_s} \\pm e^{-k(z_s+2h)})/(1 - e^{-2kh})`, with
    :math:`e^{-k(z_s+2h)} = e^{-2kh}/e^{k z_s}` (two exponentials instead of three) unless
    :math:`e^{k z_s}` is below 1e-250, where that quotient could be 0/0.
    """
    e2 = math.exp(-2.0 * k * h)
    ez = math.exp(k * zs)
    if ez > 1e-250:
        ezz = e2 / ez
    else:
        ezz = math.exp(-k * (zs + 2.0 * h))
    den = 1.0 - e2
    return (ez + ezz) / den, (ez - ezz) / den


@njit
def linear_elevation(comp, x, y, t):
    """Unramped elevation :math:`\\sum_j a_j\\cos\\theta_j` [m]."""
    eta = 0.0
    for j in range(comp.shape[0]):
        th = comp[j, 2] * (x * comp[j, 4] + y * comp[j, 5]) - comp[j, 1] * t + comp[j, 3]
        eta += comp[j, 0] * math.cos(th)
    return eta


@njit
def phases(comp, x, y, t, cs):
    """Cosine and sine of every component's phase :math:`\\theta_j` into ``cs`` (n, 2).

    The surface and the velocity at one point share them (:func:`surface_from_phases`,
    :func:`velocity_from_phases`): one evaluation of the two trigonometric functions per
    component instead of two.
    """
    for j in range(comp.shape[0]):
        th = comp[j, 2] * (x * comp[j, 4] + y * comp[j, 5]) - comp[j, 1] * t + comp[j, 3]
        cs[j, 0] = math.cos(th)
        cs[j, 1] = math.sin(th)


@njit
def surface_from_phases(comp, cs):
    """Unramped elevation and its derivatives from the phases of :func:`phases`.

    Returns ``(eta [m], d eta/dt [m/s], d eta/dx [-], d eta/dy [-])``.
    """
    eta = et = ex = ey = 0.0
    for j in range(comp.shape[0]):
        a, w, k = comp[j, 0], comp[j, 1], comp[j, 2]
        c, s = cs[j, 0], cs[j, 1]
        eta += a * c
        et += a * w * s
        aks = a * k * s
        ex -= aks * comp[j, 4]
        ey -= aks * comp[j, 5]
    return eta, et, ex, ey


@njit
def velocity_from_phases(comp, cs, zs, h):
    """Unramped velocity, its time derivative and its z-derivative at elevation ``zs``, from
    the phases of :func:`phases`.

    Returns
    -------
    tuple of 9 floats
        ``(ux, uy, uz)`` [m/s], ``(dux/dt, duy/dt, duz/dt)`` [m/s^2] at fixed ``zs``, and
        ``(dux/dzs, duy/dzs, duz/dzs)`` [1/s].
    """
    ux = uy = uz = tx = ty = tz = zx = zy = zz = 0.0
    for j in range(comp.shape[0]):
        a, w, k = comp[j, 0], comp[j, 1], comp[j, 2]
        cd, sd = comp[j, 4], comp[j, 5]
        c, s = cs[j, 0], cs[j, 1]
        ch, sh = depth_ratios(k, zs, h)
        aw = a * w
        uh = aw * ch * c
        ut = aw * w * ch * s
        uzh = aw * k * sh * c
        ux += uh * cd
        uy += uh * sd
        uz += aw * sh * s
        tx += ut * cd
        ty += ut * sd
        tz -= aw * w * sh * c
        zx += uzh * cd
        zy += uzh * sd
        zz += aw * k * ch * s
    return ux, uy, uz, tx, ty, tz, zx, zy, zz


@njit
def linear_surface(comp, x, y, t):
    """Unramped elevation and its derivatives.

    Returns ``(eta [m], d eta/dt [m/s], d eta/dx [-], d eta/dy [-])``.
    """
    cs = np.empty((comp.shape[0], 2))
    phases(comp, x, y, t, cs)
    return surface_from_phases(comp, cs)


@njit
def linear_gradient(comp, x, y, zs, t, h):
    """Second-level derivatives of the unramped linear field at elevation ``zs``.

    Returns
    -------
    tuple of 11 floats
        ``(dux/dx, dux/dy, duy/dy)`` [1/s] (``duy/dx = dux/dy``; ``duz/dx = dux/dzs`` and
        ``duz/dy = duy/dzs`` by irrotationality), ``d^2 u/dzs dt`` (3) [1/s^2], and the
        horizontal derivatives of ``du/dzs``: ``(d2ux/dzs dx, d2ux/dzs dy, d2uy/dzs dy,
        d2uz/dzs dx, d2uz/dzs dy)`` [1/(m s)].
    """
    gxx = gxy = gyy = ztx = zty = ztz = qxx = qxy = qyy = qzx = qzy = 0.0
    for j in range(comp.shape[0]):
        a, w, k = comp[j, 0], comp[j, 1], comp[j, 2]
        cd, sd = comp[j, 4], comp[j, 5]
        th = k * (x * cd + y * sd) - w * t + comp[j, 3]
        c = math.cos(th)
        s = math.sin(th)
        ch, sh = depth_ratios(k, zs, h)
        awk = a * w * k
        g = -awk * ch * s  # d u_h / d(along-heading)
        gxx += g * cd * cd
        gxy += g * cd * sd
        gyy += g * sd * sd
        zth = awk * w * sh * s  # d2 u_h / dzs dt
        ztx += zth * cd
        zty += zth * sd
        ztz -= awk * w * ch * c
        q = -awk * k * sh * s  # d2 u_h / dzs d(along-heading)
        qxx += q * cd * cd
        qxy += q * cd * sd
        qyy += q * sd * sd
        qz = awk * k * ch * c  # d2 uz / dzs d(along-heading)
        qzx += qz * cd
        qzy += qz * sd
    return gxx, gxy, gyy, ztx, zty, ztz, qxx, qxy, qyy, qzx, qzy
