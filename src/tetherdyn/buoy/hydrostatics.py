"""Buoyancy and hydrostatic moment of an axisymmetric hull, two options (thesis 2.4-2.5, A.8, C.38).

Local free surface
------------------
At each evaluation the free surface near the buoy is replaced by its tangent plane: the plane
through the surface point :math:`S = (x_s, y_s, \\eta(x_s, y_s, t))` with the local slope
:math:`(\\eta_x, \\eta_y)`, upward unit normal :math:`n \\propto (-\\eta_x, -\\eta_y, 1)`. The
point :math:`(x_s, y_s)` is where the body axis pierces the surface, found by two fixed-point
passes starting from G's horizontal position. Heights above the plane are
:math:`s(p) = n\\cdot(p - S)`; along the axis, :math:`s(\\zeta) = s_K + c\\,\\zeta` with
:math:`c = n\\cdot e` (:math:`e = R e_z` the body axis) and :math:`s_K` the keel's height, so the
axis crosses the plane at :math:`\\zeta_w = -s_K/c`.

``axial`` (the thesis)
    Immersion along the axis at the local free surface: the wet axial interval is
    :math:`[0, \\zeta_w]` (:math:`[\\zeta_w, H]` if the buoy is upside down). Buoyancy
    :math:`\\rho g V e_z` acts at the axial centre of buoyancy :math:`B` (2.4), plus the
    waterplane righting moment :math:`\\rho g I_{wp}\\tan\\theta_{rel}` (2.5, A.8, C.38) about
    :math:`e\\times n`, i.e. :math:`M_{wp} = \\rho g I_{wp}\\,(e\\times n)/(e\\cdot n)`;
    :math:`\\theta_{rel}` is the tilt relative to the local wave slope. :math:`|\\tan\\theta_{rel}|`
    is capped at ``rpar[R_TAN_MAX]`` (default 10): the model is for small to moderate tilt.
``exact`` (beyond the thesis)
    The wetted volume and its centroid of the inclined hull under the local surface plane, by
    integration over the body: the hull is sliced into discs along its axis; a disc of radius r
    whose centre is at height :math:`s_c` has heights :math:`s_c + w \\sin\\alpha` across it
    (:math:`w` along the in-disc direction :math:`m` of steepest ascent), so its submerged part
    is the circular segment :math:`w < w_0 = -s_c/\\sin\\alpha`, of area and first moment

    .. math::

        A(w_0) = r^2\\left[\\pi - \\arccos\\frac{w_0}{r}\\right] + w_0\\sqrt{r^2 - w_0^2},\\qquad
        \\int w\\, dA = -\\tfrac23 (r^2 - w_0^2)^{3/2}.

    Discs wholly below or above the plane (outside :math:`|\\zeta - \\zeta_w| \\le r_{max}
    \\tan\\alpha`) are integrated exactly with the hull's cumulative integrals; the band in
    between by composite 4-point Gauss-Legendre with ``n_slices`` nodes. Buoyancy
    :math:`\\rho g V e_z` acts at the centroid; the moment about G follows. No separate
    waterplane term: the centroid's shift *is* the righting moment.

Both return force and moment about G in global axes [N, N m] and the wetted volume [m^3].
Buoyancy is vertical in both (the dynamic pressure of the wave is in the Froude-Krylov load).
"""

from __future__ import annotations

import math

import numpy as np

from tetherdyn._jit import njit
from tetherdyn.buoy.geometry import cumulative, radius_at
from tetherdyn.waves.field import G, RHO, elevation

try:  # the environment contract provides slope(env, x, y, t) -> (deta/dx, deta/dy)
    from tetherdyn.waves.field import slope as _slope
except ImportError:  # pragma: no cover - until the waves helper adds it
    _slope = None

if _slope is None:  # pragma: no cover

    @njit
    def surface_slope(env, x, y, t):
        """Free-surface slope by central differences of the elevation (fallback)."""
        dx = 1e-3
        ex = (elevation(env, x + dx, y, t) - elevation(env, x - dx, y, t)) / (2.0 * dx)
        ey = (elevation(env, x, y + dx, t) - elevation(env, x, y - dx, t)) / (2.0 * dx)
        return ex, ey

else:
    surface_slope = _slope

# 4-point Gauss-Legendre on [-1, 1]
_GL_X = np.array([-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526])
_GL_W = np.array([0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538])


@njit
def local_plane(keel, hgt, env, r, rot, t):
    """Tangent plane of the free surface where the body axis pierces it (module notes).

    Returns ``(nx, ny, nz, s_k, c, zeta_w)``: the plane's upward unit normal, the keel's height
    above the plane [m], :math:`c = n\\cdot e` and the axis crossing :math:`\\zeta_w = -s_K/c` [m]
    (``inf``-free: :math:`\\pm 10^{30}` if the axis is parallel to the plane).
    """
    ex, ey, ez = rot[0, 2], rot[1, 2], rot[2, 2]
    kx, ky, kz = r[0] + keel * ex, r[1] + keel * ey, r[2] + keel * ez
    xs, ys = r[0], r[1]
    nx = ny = 0.0
    nz = 1.0
    sk = 0.0
    c = 1.0
    zw = 0.0
    for _ in range(3):
        eta = elevation(env, xs, ys, t)
        dx, dy = surface_slope(env, xs, ys, t)
        nn = math.sqrt(dx * dx + dy * dy + 1.0)
        nx, ny, nz = -dx / nn, -dy / nn, 1.0 / nn
        sk = nx * (kx - xs) + ny * (ky - ys) + nz * (kz - eta)
        c = nx * ex + ny * ey + nz * ez
        if abs(c) > 1e-9:
            zw = -sk / c
        else:
            zw = 1e30 if sk < 0.0 else -1e30
        if abs(c) < 1e-6 or zw < -hgt or zw > 2.0 * hgt:
            break  # axis nearly parallel to the surface or far from it: keep G's position
        xs, ys = kx + zw * ex, ky + zw * ey
    return nx, ny, nz, sk, c, zw


@njit
def wet_interval(hgt, sk, c, zw):
    """Wet axial interval [lo, hi] of the axial model (upright, upside down, or level axis)."""
    if c > 1e-9:
        return 0.0, min(max(zw, 0.0), hgt)
    if c < -1e-9:
        return min(max(zw, 0.0), hgt), hgt
    if sk + 0.5 * hgt * c < 0.0:
        return 0.0, hgt
    return 0.0, 0.0


@njit
def axial_hydrostatics(kind, sr, prof, keel, tan_max, env, r, rot, t):
    """Buoyancy and righting moment, thesis model (2.4-2.5, A.8, C.38); see the module notes.

    Parameters
    ----------
    kind, sr, prof
        Packed shape (:mod:`tetherdyn.buoy.geometry`).
    keel : float
        Keel position z'_K in the body frame [m].
    tan_max : float
        Cap on |tan(theta_rel)| [-].
    env : tuple
        Environment (:mod:`tetherdyn.waves.field`).
    r : (3,) array
        Position of G, global [m].
    rot : (3, 3) array
        Rotation matrix body -> global.
    t : float
        Time [s].

    Returns
    -------
    (Fx, Fy, Fz, Mx, My, Mz, V, lo, hi) : tuple of float
        Force [N] and moment about G [N m], global; wetted volume [m^3]; wet axial interval [m].
    """
    hgt = sr[2]
    rho, g = env[1][RHO], env[1][G]
    nx, ny, nz, sk, c, zw = local_plane(keel, hgt, env, r, rot, t)
    lo, hi = wet_interval(hgt, sk, c, zw)
    v1, m1, _ = cumulative(kind, sr, prof, hi)
    v0, m0, _ = cumulative(kind, sr, prof, lo)
    vol = v1 - v0
    if vol <= 0.0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, lo, hi
    zb = (m1 - m0) / vol
    ex, ey, ez = rot[0, 2], rot[1, 2], rot[2, 2]
    arm = keel + zb  # G -> B along the axis
    fz = rho * g * vol
    # (arm e) x (0, 0, fz)
    mx = arm * ey * fz
    my = -arm * ex * fz
    mz = 0.0
    if 0.0 < zw < hgt:
        rw = radius_at(kind, sr, prof, zw)
        iwp = 0.25 * math.pi * rw**4
        cx, cy, cz = ey * nz - ez * ny, ez * nx - ex * nz, ex * ny - ey * nx  # e x n
        sn = math.sqrt(cx * cx + cy * cy + cz * cz)
        fac = 1.0 / c
        if sn > tan_max * abs(c):
            fac = math.copysign(tan_max / sn, c)
        k = rho * g * iwp * fac
        mx += k * cx
        my += k * cy
        mz += k * cz
    return 0.0, 0.0, fz, mx, my, mz, vol, lo, hi


@njit
def _segment(r, w0):
    """Area and first moment (along w) of the part w < w0 of a disc of radius r."""
    if w0 >= r:
        return math.pi * r * r, 0.0
    if w0 <= -r:
        return 0.0, 0.0
    q = math.sqrt(r * r - w0 * w0)
    area = r * r * (math.pi - math.acos(w0 / r)) + w0 * q
    return area, -2.0 / 3.0 * q * q * q


@njit
def exact_hydrostatics(kind, sr, prof, keel, n_slices, env, r, rot, t):
    """Buoyancy of the inclined hull under the local surface plane, by slicing (module notes).

    Parameters are those of :func:`axial_hydrostatics`, with ``n_slices`` the number of
    Gauss nodes across the partially wet band (rounded up to a multiple of 4).

    Returns
    -------
    (Fx, Fy, Fz, Mx, My, Mz, V, lo, hi) : tuple of float
        Force [N] and moment about G [N m], global; wetted volume [m^3]; the axial model's wet
        interval [m] (for the strip loads).
    """
    hgt = sr[2]
    rho, g = env[1][RHO], env[1][G]
    nx, ny, nz, sk, c, zw = local_plane(keel, hgt, env, r, rot, t)
    lo_ax, hi_ax = wet_interval(hgt, sk, c, zw)
    ex, ey, ez = rot[0, 2], rot[1, 2], rot[2, 2]
    # in-disc direction of steepest ascent m = (n - c e)/|n - c e|, sin(alpha) = |n - c e|
    px, py, pz = nx - c * ex, ny - c * ey, nz - c * ez
    sa = math.sqrt(px * px + py * py + pz * pz)
    if sa > 1e-12:
        mxv, myv, mzv = px / sa, py / sa, pz / sa
    else:
        mxv = myv = mzv = 0.0
    rmax = sr[0]  # maximum radius for every shape kind (profiles pack r_max there)
    # partially wet band in zeta
    if abs(c) > 1e-12:
        half = rmax * sa / abs(c)
        b0, b1 = zw - half, zw + half
    else:
        b0, b1 = -1e30, 1e30
    b0 = min(max(b0, 0.0), hgt)
    b1 = min(max(b1, 0.0), hgt)
    vol = 0.0
    mom_z = 0.0  # int A zeta
    mom_w = 0.0  # int (int w dA)
    # wholly wet parts outside the band: below (c > 0) or above (c < 0)
    if c > 0.0:
        v, m, _ = cumulative(kind, sr, prof, b0)
        vol += v
        mom_z += m
    elif c < 0.0:
        v1, m1, _ = cumulative(kind, sr, prof, hgt)
        v0, m0, _ = cumulative(kind, sr, prof, b1)
        vol += v1 - v0
        mom_z += m1 - m0
    if b1 > b0:
        nsub = max((n_slices + 3) // 4, 1)
        dz = (b1 - b0) / nsub
        for i in range(nsub):
            zc = b0 + (i + 0.5) * dz
            for q in range(4):
                z = zc + 0.5 * dz * _GL_X[q]
                wq = 0.5 * dz * _GL_W[q]
                rr = radius_at(kind, sr, prof, z)
                if rr <= 0.0:
                    continue
                sc = sk + c * z
                if sa > 1e-12:
                    area, mw = _segment(rr, -sc / sa)
                else:
                    area, mw = (math.pi * rr * rr, 0.0) if sc < 0.0 else (0.0, 0.0)
                vol += wq * area
                mom_z += wq * area * z
                mom_w += wq * mw
    if vol <= 0.0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, lo_ax, hi_ax
    za = keel + mom_z / vol  # axial position of the centroid relative to G
    wl = mom_w / vol
    bx = za * ex + wl * mxv
    by = za * ey + wl * myv
    fz = rho * g * vol
    return 0.0, 0.0, fz, by * fz, -bx * fz, 0.0, vol, lo_ax, hi_ax


@njit
def hydrostatic_load(bp, env, r, rot, t):
    """Buoyancy with its moment about G for the packed buoy, by its chosen option.

    Returns ``(Fx, Fy, Fz, Mx, My, Mz, V, lo, hi)`` as :func:`axial_hydrostatics`.
    """
    ipar, rpar, prof = bp[0], bp[1], bp[2]
    sr = rpar[8:11]
    if ipar[1] == 1:
        return exact_hydrostatics(ipar[0], sr, prof, rpar[7], ipar[5], env, r, rot, t)
    return axial_hydrostatics(ipar[0], sr, prof, rpar[7], rpar[15], env, r, rot, t)

