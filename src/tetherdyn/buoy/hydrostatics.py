"""Buoyancy and hydrostatic moment of an axisymmetric hull, two options (thesis 2.4-2.5, A.8, C.38).

Local free surface
------------------
At each evaluation the free surface near the buoy is replaced by a plane
:math:`\\eta \\approx \\bar\\eta + \\bar\\eta_x (x - x_s) + \\bar\\eta_y (y - y_s)` through
:math:`S = (x_s, y_s, \\bar\\eta)`, upward unit normal
:math:`n \\propto (-\\bar\\eta_x, -\\bar\\eta_y, 1)`. The point :math:`(x_s, y_s)` is where the
body axis pierces the surface, found by two fixed-point passes with the point elevation and
slope starting from G's horizontal position. The plane is then the least-squares fit of
:math:`\\eta` over the waterplane disc of radius :math:`r_w` about :math:`(x_s, y_s)`:

.. math::

    \\bar\\eta = \\frac{1}{\\pi r_w^2}\\int \\eta\\, dA,\\qquad
    \\bar\\eta_x = \\frac{1}{I_{wp}}\\int \\eta\\,(x - x_s)\\, dA,\\qquad
    I_{wp} = \\frac{\\pi r_w^4}{4},

so that the plane's buoyancy :math:`\\rho g \\pi r_w^2 \\bar\\eta` and waterplane moment
:math:`\\rho g I_{wp} \\bar\\eta_x` are the linear hydrostatic force and moment of the actual
surface over the waterplane, :math:`\\rho g \\int \\eta\\, dA` and
:math:`\\rho g \\int \\eta\\, x\\, dA`: the waterplane term of the wave pressure split by
Gauss's theorem, whose volume term is the Froude-Krylov load of :mod:`tetherdyn.buoy.loads`.
For a plane wave of wavenumber k and amplitude a this gives
:math:`\\bar\\eta_x = k a\\,8 J_2(k r_w)/(k r_w)^2` and
:math:`\\bar\\eta = a\\, 2 J_1(k r_w)/(k r_w)` times the point values; a tangent plane at one
point kept the full slope :math:`k a` even for waves as short as the buoy. Quadrature:
3 Gauss-Legendre radii times 8 angles (slope within 0.5 % of :math:`k a` up to
:math:`k r_w = 4`). When the axis does not cross the surface inside the hull the point values
are kept.

Heights above the plane are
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

    Discs wholly below or above the plane are integrated exactly with the hull's cumulative
    integrals; the band of cut discs, whose ends are found exactly (a quadratic for a
    spheroid, linear equations for a cylinder or a profile segment), by composite 4-point
    Gauss-Legendre with ``n_slices`` nodes. Buoyancy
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
from tetherdyn.waves.field import RHO, G, elevation, slope

surface_slope = slope  # environment contract: slope(env, x, y, t) -> (deta/dx, deta/dy)

# 4-point Gauss-Legendre on [-1, 1]
_GL_X = np.array([-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526])
_GL_W = np.array([0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538])


_GL3_X = np.array([-0.7745966692414834, 0.0, 0.7745966692414834])
_GL3_W = np.array([0.5555555555555556, 0.8888888888888888, 0.5555555555555556])
_N_ANGLES = 8


@njit
def waterplane_fit(env, xs, ys, rw, t):
    """Least-squares plane of the surface over the disc of radius ``rw`` about (xs, ys).

    Returns ``(eta_mean [m], deta/dx [-], deta/dy [-])``: the area mean of :math:`\\eta` and
    its first moments divided by :math:`I_{wp} = \\pi r_w^4/4` (module notes; polar quadrature,
    3 Gauss-Legendre radii times 8 angles).
    """
    s0 = sx = sy = 0.0
    for i in range(3):
        rr = 0.5 * rw * (_GL3_X[i] + 1.0)
        wr = 0.5 * rw * _GL3_W[i] * rr * (2.0 * math.pi / _N_ANGLES)
        for j in range(_N_ANGLES):
            ph = 2.0 * math.pi * j / _N_ANGLES
            dx, dy = rr * math.cos(ph), rr * math.sin(ph)
            eta = elevation(env, xs + dx, ys + dy, t)
            s0 += wr * eta
            sx += wr * eta * dx
            sy += wr * eta * dy
    area = math.pi * rw * rw
    iwp = 0.25 * area * rw * rw
    return s0 / area, sx / iwp, sy / iwp


@njit
def _plane(kx, ky, kz, ex, ey, ez, xs, ys, eta, dx, dy):
    """Normal, keel height, n.e and axis crossing of the plane through (xs, ys, eta)."""
    nn = math.sqrt(dx * dx + dy * dy + 1.0)
    nx, ny, nz = -dx / nn, -dy / nn, 1.0 / nn
    sk = nx * (kx - xs) + ny * (ky - ys) + nz * (kz - eta)
    c = nx * ex + ny * ey + nz * ez
    if abs(c) > 1e-9:
        zw = -sk / c
    else:
        zw = 1e30 if sk < 0.0 else -1e30
    return nx, ny, nz, sk, c, zw


@njit
def local_plane(kind, sr, prof, keel, env, r, rot, t):
    """Plane of the free surface at the buoy's waterplane (module notes).

    Parameters ``kind, sr, prof`` are the packed shape (for the waterplane radius), ``keel``
    the keel's z' [m]. Returns ``(nx, ny, nz, s_k, c, zeta_w)``: the plane's upward unit
    normal, the keel's height above the plane [m], :math:`c = n\\cdot e` and the axis crossing
    :math:`\\zeta_w = -s_K/c` [m] (``inf``-free: :math:`\\pm 10^{30}` if the axis is parallel
    to the plane).
    """
    hgt = sr[2]
    ex, ey, ez = rot[0, 2], rot[1, 2], rot[2, 2]
    kx, ky, kz = r[0] + keel * ex, r[1] + keel * ey, r[2] + keel * ez
    xs, ys = r[0], r[1]
    nx = ny = 0.0
    nz = 1.0
    sk = 0.0
    c = 1.0
    zw = 0.0
    for _ in range(2):
        eta = elevation(env, xs, ys, t)
        dx, dy = surface_slope(env, xs, ys, t)
        nx, ny, nz, sk, c, zw = _plane(kx, ky, kz, ex, ey, ez, xs, ys, eta, dx, dy)
        if abs(c) < 1e-6 or zw < -hgt or zw > 2.0 * hgt:
            return nx, ny, nz, sk, c, zw  # axis nearly parallel to the surface or far from it
        xs, ys = kx + zw * ex, ky + zw * ey
    if 0.0 < zw < hgt:
        rw = radius_at(kind, sr, prof, zw)
        if rw > 0.0:
            eta, dx, dy = waterplane_fit(env, xs, ys, rw, t)
            nx, ny, nz, sk, c, zw = _plane(kx, ky, kz, ex, ey, ez, xs, ys, eta, dx, dy)
            return nx, ny, nz, sk, c, zw
    eta = elevation(env, xs, ys, t)
    dx, dy = surface_slope(env, xs, ys, t)
    return _plane(kx, ky, kz, ex, ey, ez, xs, ys, eta, dx, dy)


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
    env : PackedEnv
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
    rho, g = env.rpar[RHO], env.rpar[G]
    nx, ny, nz, sk, c, zw = local_plane(kind, sr, prof, keel, env, r, rot, t)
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
def _partial_zone(kind, sr, sk, c, sa, z0, z1, r0, r1):
    """Sub-interval of [z0, z1] where discs are cut by the plane, :math:`|s_c| < r\\sin\\alpha`.

    Exact: for a spheroid the boundary solves a quadratic, for a cylinder or a profile
    segment (r linear) two linear equations. Returns (p0, p1), empty when p1 <= p0.
    """
    if kind == 0 or kind == 1:  # spheroid: (sk + c z)^2 = k^2 sa^2 (2 b z - z^2)
        a, b = sr[0], sr[1]
        k2 = (a / b) ** 2 * sa * sa
        qa = c * c + k2
        qb = 2.0 * sk * c - 2.0 * b * k2
        qc = sk * sk
        disc = qb * qb - 4.0 * qa * qc
        if disc <= 0.0 or qa <= 0.0:
            return z0, z0
        sq = math.sqrt(disc)
        return max((-qb - sq) / (2.0 * qa), z0), min((-qb + sq) / (2.0 * qa), z1)
    # r = r0 + g (z - z0): f+(z) = sa r - s_c > 0 and f-(z) = sa r + s_c > 0 (both linear)
    g = (r1 - r0) / (z1 - z0) if z1 > z0 else 0.0
    p0, p1 = z0, z1
    for sgn in (-1.0, 1.0):
        # f(z) = sa (r0 + g (z - z0)) + sgn (sk + c z) = f0 + f1 (z - z0)
        f0 = sa * r0 + sgn * (sk + c * z0)
        f1 = sa * g + sgn * c
        if abs(f1) < 1e-300:
            if f0 <= 0.0:
                return z0, z0
            continue
        root = z0 - f0 / f1
        if f1 > 0.0:
            p0 = max(p0, root)
        else:
            p1 = min(p1, root)
    return p0, p1


@njit
def _slices(kind, sr, prof, sk, c, sa, p0, p1, nsub):
    """Gauss-Legendre integral over [p0, p1] of the cut discs: (V, int A zeta, int M_w)."""
    vol = mz = mw = 0.0
    dz = (p1 - p0) / nsub
    for i in range(nsub):
        zc = p0 + (i + 0.5) * dz
        for q in range(4):
            z = zc + 0.5 * dz * _GL_X[q]
            wq = 0.5 * dz * _GL_W[q]
            rr = radius_at(kind, sr, prof, z)
            if rr <= 0.0:
                continue
            area, m = _segment(rr, -(sk + c * z) / sa)
            vol += wq * area
            mz += wq * area * z
            mw += wq * m
    return vol, mz, mw


@njit
def _whole(kind, sr, prof, sk, c, z0, z1):
    """Volume and axial moment of [z0, z1] if its discs are wholly wet (tested at the middle)."""
    if z1 <= z0 or sk + c * 0.5 * (z0 + z1) >= 0.0:
        return 0.0, 0.0
    v1, m1, _ = cumulative(kind, sr, prof, z1)
    v0, m0, _ = cumulative(kind, sr, prof, z0)
    return v1 - v0, m1 - m0


@njit
def exact_hydrostatics(kind, sr, prof, keel, n_slices, env, r, rot, t):
    """Buoyancy of the inclined hull under the local surface plane, by slicing (module notes).

    Parameters are those of :func:`axial_hydrostatics`, with ``n_slices`` the number of
    Gauss nodes across the band of cut discs (rounded up to a multiple of 4; for a profile,
    spread over its segments in proportion to length, at least 4 per cut segment). The band's
    ends (where discs start to be cut) are found exactly, so the integrand is smooth inside
    each Gauss panel except at the ends, where it behaves like :math:`x^{3/2}`.

    Returns
    -------
    (Fx, Fy, Fz, Mx, My, Mz, V, lo, hi) : tuple of float
        Force [N] and moment about G [N m], global; wetted volume [m^3]; the axial model's wet
        interval [m] (for the strip loads).
    """
    hgt = sr[2]
    rho, g = env.rpar[RHO], env.rpar[G]
    nx, ny, nz, sk, c, zw = local_plane(kind, sr, prof, keel, env, r, rot, t)
    lo_ax, hi_ax = wet_interval(hgt, sk, c, zw)
    ex, ey, ez = rot[0, 2], rot[1, 2], rot[2, 2]
    # in-disc direction of steepest ascent m = (n - c e)/|n - c e|, sin(alpha) = |n - c e|
    px, py, pz = nx - c * ex, ny - c * ey, nz - c * ez
    sa = math.sqrt(px * px + py * py + pz * pz)
    vol = mom_z = mom_w = 0.0
    mxv = myv = 0.0
    nsub = max((n_slices + 3) // 4, 1)
    if sa < 1e-12:  # upright relative to the plane: discs wholly wet or dry
        lo, hi = wet_interval(hgt, sk, c, zw)
        v1, m1, _ = cumulative(kind, sr, prof, hi)
        v0, m0, _ = cumulative(kind, sr, prof, lo)
        vol, mom_z = v1 - v0, m1 - m0
    else:
        mxv, myv = px / sa, py / sa
        if kind == 3:
            rmax = sr[0]
            band = 2.0 * rmax * sa / abs(c) if abs(c) > 1e-12 else hgt
            step = max(min(band, hgt), 1e-300) / nsub
            for j in range(prof.shape[0] - 1):
                z0, z1 = prof[j, 0], prof[j + 1, 0]
                if z1 <= z0:
                    continue
                p0, p1 = _partial_zone(kind, sr, sk, c, sa, z0, z1, prof[j, 1], prof[j + 1, 1])
                if p1 > p0:
                    dv, dm = _whole(kind, sr, prof, sk, c, z0, p0)
                    vol += dv
                    mom_z += dm
                    dv, dm = _whole(kind, sr, prof, sk, c, p1, z1)
                    vol += dv
                    mom_z += dm
                    ns = max(int(math.ceil((p1 - p0) / step)), 1)
                    dv, dm, dw = _slices(kind, sr, prof, sk, c, sa, p0, p1, ns)
                    vol += dv
                    mom_z += dm
                    mom_w += dw
                else:
                    dv, dm = _whole(kind, sr, prof, sk, c, z0, z1)
                    vol += dv
                    mom_z += dm
        else:
            p0, p1 = _partial_zone(kind, sr, sk, c, sa, 0.0, hgt, sr[0], sr[0])
            if p1 > p0:
                dv, dm = _whole(kind, sr, prof, sk, c, 0.0, p0)
                vol += dv
                mom_z += dm
                dv, dm = _whole(kind, sr, prof, sk, c, p1, hgt)
                vol += dv
                mom_z += dm
                dv, dm, dw = _slices(kind, sr, prof, sk, c, sa, p0, p1, nsub)
                vol += dv
                mom_z += dm
                mom_w += dw
            else:
                dv, dm = _whole(kind, sr, prof, sk, c, 0.0, hgt)
                vol += dv
                mom_z += dm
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
    ipar, rpar, prof = bp.ipar, bp.rpar, bp.prof
    sr = rpar[8:11]
    if ipar[1] == 1:
        return exact_hydrostatics(ipar[0], sr, prof, rpar[7], ipar[5], env, r, rot, t)
    return axial_hydrostatics(ipar[0], sr, prof, rpar[7], rpar[15], env, r, rot, t)
