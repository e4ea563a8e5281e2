"""Loads on the buoy: force and moment about G in global axes (thesis 2.2, appendices A and C).

Every kernel returns ``(Fx, Fy, Fz, Mx, My, Mz)`` [N, N m] in global axes, moments about G.
Common arguments: ``bp`` the packed buoy (:mod:`tetherdyn.buoy.params`), ``env`` the packed
environment (:mod:`tetherdyn.waves.field`), ``r`` (3,) position of G [m], ``rot`` (3, 3) rotation
matrix body -> global, ``v`` (3,) velocity of G [m/s], ``omega`` (3,) angular velocity, global
axes [rad/s], ``t`` time [s]. Body axis :math:`e = R e_z`; a point at axial distance
:math:`\\zeta` from the keel is :math:`p = r + (z'_K + \\zeta) e`.

Entry point for the equations of motion
---------------------------------------
``total_loads(bp, env, r, rot, v, omega, t, tether_points_forces) -> (F, M)``: the sum of
weight, buoyancy (with its righting moment), Froude-Krylov plus fluid-inertia, drag,
concentrated, wind and tether loads -- **without** the added-mass reaction of the body's own
acceleration, which belongs on the left-hand side
(:func:`tetherdyn.buoy.added_mass.added_mass_global`).
``tether_points_forces`` is float64[n_att, 3]: the force each tether exerts **on the buoy** at
attachment point j (global axes [N]; for a line ending at the buoy that is :math:`-T(L)`).
:func:`total_loads_into` writes the same into a preallocated ``out`` float64[8]:
``F (3), M (3), V_wet [m^3], wet axial length [m]`` (use ``V_wet`` to scale the added mass).

Drag and inertia use the axial model's wet interval :math:`[\\zeta_{lo}, \\zeta_{hi}]`
(:mod:`tetherdyn.buoy.hydrostatics`) whichever hydrostatics option is chosen.
"""

from __future__ import annotations

import math

import numpy as np

from tetherdyn._jit import njit
from tetherdyn.buoy.geometry import cumulative, radius_at, wet_properties
from tetherdyn.buoy.hydrostatics import hydrostatic_load
from tetherdyn.waves.field import DEPTH, RHO, G, elevation, fluid_kinematics


@njit
def _cross(ax, ay, az, bx, by, bz):
    return ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx


@njit
def _arm(rot, px, py, pz):
    """R p: a body-frame vector in global axes."""
    return (
        rot[0, 0] * px + rot[0, 1] * py + rot[0, 2] * pz,
        rot[1, 0] * px + rot[1, 1] * py + rot[1, 2] * pz,
        rot[2, 0] * px + rot[2, 1] * py + rot[2, 2] * pz,
    )


@njit
def weight_load(bp, env):
    """Dry weight at G (2.3): :math:`F = -M g e_z`, no moment about G."""
    return 0.0, 0.0, -bp.rpar[0] * env.rpar[G], 0.0, 0.0, 0.0


@njit
def _added_part(bp, rho, vs, rot, ax, ay, az):
    """Added-mass part of the fluid-inertia load, :math:`R\\,\\rho V C_G[:, 0:3]\\,R^T \\dot u`."""
    c = bp.amass
    ub0 = rot[0, 0] * ax + rot[1, 0] * ay + rot[2, 0] * az
    ub1 = rot[0, 1] * ax + rot[1, 1] * ay + rot[2, 1] * az
    ub2 = rot[0, 2] * ax + rot[1, 2] * ay + rot[2, 2] * az
    k = rho * vs
    f0 = k * (c[0, 0] * ub0 + c[0, 1] * ub1 + c[0, 2] * ub2)
    f1 = k * (c[1, 0] * ub0 + c[1, 1] * ub1 + c[1, 2] * ub2)
    f2 = k * (c[2, 0] * ub0 + c[2, 1] * ub1 + c[2, 2] * ub2)
    m0 = k * (c[3, 0] * ub0 + c[3, 1] * ub1 + c[3, 2] * ub2)
    m1 = k * (c[4, 0] * ub0 + c[4, 1] * ub1 + c[4, 2] * ub2)
    m2 = k * (c[5, 0] * ub0 + c[5, 1] * ub1 + c[5, 2] * ub2)
    fx, fy, fz = _arm(rot, f0, f1, f2)
    mx, my, mz = _arm(rot, m0, m1, m2)
    return fx, fy, fz, mx, my, mz


@njit
def _drag_point(bp, rho, rot, qx, qy, qz, a_perp, a_par):
    """Per-body-axis drag :math:`\\tfrac12\\rho C_{D,i} A_{D,i} |q| q_i`, global force (A.6)."""
    rpar = bp.rpar
    qb0 = rot[0, 0] * qx + rot[1, 0] * qy + rot[2, 0] * qz
    qb1 = rot[0, 1] * qx + rot[1, 1] * qy + rot[2, 1] * qz
    qb2 = rot[0, 2] * qx + rot[1, 2] * qy + rot[2, 2] * qz
    qm = math.sqrt(qx * qx + qy * qy + qz * qz)
    kt = 0.5 * rho * rpar[13] * a_perp * qm
    ka = 0.5 * rho * rpar[12] * a_par * qm
    f0, f1, f2 = kt * qb0, kt * qb1, ka * qb2
    return (
        rot[0, 0] * f0 + rot[0, 1] * f1 + rot[0, 2] * f2,
        rot[1, 0] * f0 + rot[1, 1] * f1 + rot[1, 2] * f2,
        rot[2, 0] * f0 + rot[2, 1] * f1 + rot[2, 2] * f2,
    )


@njit
def froude_krylov_spread_moment(bp, env, rot, t, lo, hi, bx, by, bz):
    """Moment of the Froude-Krylov load from its variation across the hull's discs [N m].

    The axis strips put each disc's fluid acceleration at its centre on the axis; across a
    disc the acceleration varies, :math:`\\dot u(p_a + x') \\approx \\dot u(p_a) + \\nabla\\dot u\\,
    x'`, which adds the moment

    .. math:: M = \\rho\\, J \\sum_{i=1,2} m_i \\times (\\nabla\\dot u\\; m_i),\\qquad
              J = \\int_{\\zeta_{lo}}^{\\zeta_{hi}} \\frac{\\pi r^4}{4}\\, d\\zeta,

    :math:`m_{1,2} = R e_{x'}, R e_{y'}` the in-disc directions (for an upright hull:
    :math:`M_y = -\\rho J\\, \\partial\\dot u_z/\\partial x`, the moment of the vertical
    Froude-Krylov force about the axis). Without it the hydrostatic waterplane moment
    (:mod:`tetherdyn.buoy.hydrostatics`) is not balanced: for a floating sphere, whose pressure
    loads all pass through its centre, the two then left a pitch moment of about 0.4 k r_w
    times the waterplane moment. :math:`\\nabla\\dot u\\, m_i` is the central difference of
    the fluid acceleration at the centre of buoyancy ``(bx, by, bz)`` over
    :math:`\\pm r_{max}/2` along :math:`m_i`; :math:`J` by the midpoint rule on
    ``ipar[I_NSTRIPS]`` strips.
    """
    ipar, rpar, prof = bp.ipar, bp.rpar, bp.prof
    kind = ipar[0]
    sr = rpar[8:11]
    rho = env.rpar[RHO]
    zfloor = -env.rpar[DEPTH]
    n = ipar[4]
    dz = (hi - lo) / n
    jj = 0.0
    for i in range(n):
        rr = radius_at(kind, sr, prof, lo + (i + 0.5) * dz)
        jj += 0.25 * math.pi * rr * rr * rr * rr * dz
    hh = 0.5 * rpar[11]
    mx = my = mz = 0.0
    if jj <= 0.0 or hh <= 0.0:
        return mx, my, mz
    for i in range(2):
        m0, m1, m2 = rot[0, i], rot[1, i], rot[2, i]
        _, _, _, pax, pay, paz = fluid_kinematics(
            env, bx + hh * m0, by + hh * m1, max(bz + hh * m2, zfloor), t
        )
        _, _, _, qax, qay, qaz = fluid_kinematics(
            env, bx - hh * m0, by - hh * m1, max(bz - hh * m2, zfloor), t
        )
        k = rho * jj / (2.0 * hh)
        cx, cy, cz = _cross(m0, m1, m2, k * (pax - qax), k * (pay - qay), k * (paz - qaz))
        mx += cx
        my += cy
        mz += cz
    return mx, my, mz


# lint budget: one closed-form evaluation, term by term as the docstring's equations
@njit
def hydrodynamic_load(bp, env, r, rot, v, omega, t, lo, hi, want_drag, want_inertia):  # noqa: PLR0915
    """Drag plus Froude-Krylov and fluid-inertia loads on the wet interval [lo, hi].

    Fluid inertia (A.7, C.18-C.21, C.33-C.35): the Froude-Krylov part is the volume integral
    :math:`\\int \\rho \\dot u\\, dV` with its moment, the added-mass part
    :math:`\\rho V C_G [\\bar{\\dot u}_b; 0]` with the body-axes coefficients about G (so the
    coupled :math:`C_{A26}` gives its moment), :math:`\\bar{\\dot u}` the volume-weighted mean
    fluid acceleration. For a uniform acceleration this is
    :math:`\\rho V (1 + C_{A,i}) \\dot u_i` per body axis. The Froude-Krylov moment adds
    the variation of the acceleration across the hull's discs
    (:func:`froude_krylov_spread_moment`), the volume counterpart of the waterplane moment.

    Drag (2.7-2.8, A.6, C.14-C.17, C.30-C.32): relative velocity
    :math:`q = u - (v + \\omega\\times(p - r))` (waves + current minus body);
    transverse :math:`\\tfrac12\\rho C_{D\\perp} D(\\zeta)\\,d\\zeta\\,|q|\\,q_\\perp` and axial
    :math:`\\tfrac12\\rho C_{D\\parallel} A_\\parallel |q| q_\\parallel`, :math:`|q|` the full
    relative speed as in the thesis.

    ``ipar[I_DRAG]``, ``ipar[I_INERTIA]`` choose evaluation at the centre of buoyancy (0) or in
    ``ipar[I_NSTRIPS]`` equal strips along [lo, hi] (1) (exact strip volumes and areas of the
    hull, fluid kinematics at each strip's axis midpoint). The axial drag always acts at the
    centre of buoyancy (on the axis: no moment about G).

    Returns ``(Fx, Fy, Fz, Mx, My, Mz)`` [N, N m].
    """
    ipar, rpar, prof = bp.ipar, bp.rpar, bp.prof
    kind = ipar[0]
    sr = rpar[8:11]
    keel = rpar[7]
    rho = env.rpar[RHO]
    fx = fy = fz = mx = my = mz = 0.0
    if hi <= lo:
        return fx, fy, fz, mx, my, mz
    vol, zb, a_perp, a_par = wet_properties(kind, sr, prof, lo, hi)
    if vol <= 0.0:
        return fx, fy, fz, mx, my, mz
    ex, ey, ez = rot[0, 2], rot[1, 2], rot[2, 2]
    vs = vol if ipar[6] == 1 else rpar[14]
    # centre of buoyancy on the axis
    arm_b = keel + zb
    bx, by, bz = r[0] + arm_b * ex, r[1] + arm_b * ey, r[2] + arm_b * ez
    # a part of the hull below the seabed (a diverging or grounded buoy) queries the water at
    # the bed, as the line kernels do (cable/rhs.py), never the wave field below it
    zfloor = -env.rpar[DEPTH]
    ubx, uby, ubz, abx, aby, abz = fluid_kinematics(env, bx, by, max(bz, zfloor), t)
    wx, wy, wz = _cross(omega[0], omega[1], omega[2], arm_b * ex, arm_b * ey, arm_b * ez)
    qbx, qby, qbz = ubx - v[0] - wx, uby - v[1] - wy, ubz - v[2] - wz
    strips_i = want_inertia and ipar[3] == 1
    strips_d = want_drag and ipar[2] == 1
    if want_inertia and not strips_i:
        kx, ky, kz = rho * vol * abx, rho * vol * aby, rho * vol * abz
        cx, cy, cz = _cross(arm_b * ex, arm_b * ey, arm_b * ez, kx, ky, kz)
        ax_, ay_, az_, bx_, by_, bz_ = _added_part(bp, rho, vs, rot, abx, aby, abz)
        fx += kx + ax_
        fy += ky + ay_
        fz += kz + az_
        mx += cx + bx_
        my += cy + by_
        mz += cz + bz_
        sx_, sy_, sz_ = froude_krylov_spread_moment(bp, env, rot, t, lo, hi, bx, by, bz)
        mx += sx_
        my += sy_
        mz += sz_
    if want_drag:
        # axial component always at B; transverse at B unless strips
        a_tr = 0.0 if strips_d else a_perp
        dx, dy, dz = _drag_point(bp, rho, rot, qbx, qby, qbz, a_tr, a_par)
        cx, cy, cz = _cross(arm_b * ex, arm_b * ey, arm_b * ez, dx, dy, dz)
        fx += dx
        fy += dy
        fz += dz
        mx += cx
        my += cy
        mz += cz
    if strips_i or strips_d:
        n = ipar[4]
        dz_ = (hi - lo) / n
        sax = say = saz = 0.0
        v_prev, _, a_prev = cumulative(kind, sr, prof, lo)
        for i in range(n):
            z1 = lo + (i + 1) * dz_
            v_next, _, a_next = cumulative(kind, sr, prof, z1)
            dv = v_next - v_prev
            da = a_next - a_prev
            v_prev, a_prev = v_next, a_next
            arm = keel + lo + (i + 0.5) * dz_
            lx, ly, lz = arm * ex, arm * ey, arm * ez
            ux, uy, uz, ax, ay, az = fluid_kinematics(
                env, r[0] + lx, r[1] + ly, max(r[2] + lz, zfloor), t
            )
            if strips_i:
                kx, ky, kz = rho * dv * ax, rho * dv * ay, rho * dv * az
                cx, cy, cz = _cross(lx, ly, lz, kx, ky, kz)
                fx += kx
                fy += ky
                fz += kz
                mx += cx
                my += cy
                mz += cz
                sax += dv * ax
                say += dv * ay
                saz += dv * az
            if strips_d:
                wx, wy, wz = _cross(omega[0], omega[1], omega[2], lx, ly, lz)
                dx, dy, dz = _drag_point(
                    bp, rho, rot, ux - v[0] - wx, uy - v[1] - wy, uz - v[2] - wz, da, 0.0
                )
                cx, cy, cz = _cross(lx, ly, lz, dx, dy, dz)
                fx += dx
                fy += dy
                fz += dz
                mx += cx
                my += cy
                mz += cz
        if strips_i:
            ax_, ay_, az_, bx_, by_, bz_ = _added_part(
                bp, rho, vs, rot, sax / vol, say / vol, saz / vol
            )
            fx += ax_
            fy += ay_
            fz += az_
            mx += bx_
            my += by_
            mz += bz_
            sx_, sy_, sz_ = froude_krylov_spread_moment(bp, env, rot, t, lo, hi, bx, by, bz)
            mx += sx_
            my += sy_
            mz += sz_
    return fx, fy, fz, mx, my, mz


@njit
def concentrated_load_force(bp, j, rot, t):
    """Force [N] of concentrated load j at time t, global axes (2.2.4)."""
    cl_int, cl_real, tab = bp.cl_int, bp.cl_real, bp.cl_table
    kind, frame = cl_int[j, 0], cl_int[j, 1]
    f0, f1, f2 = cl_real[j, 3], cl_real[j, 4], cl_real[j, 5]
    if kind == 1:
        s = math.sin(cl_real[j, 9] * t + cl_real[j, 10])
        f0 += cl_real[j, 6] * s
        f1 += cl_real[j, 7] * s
        f2 += cl_real[j, 8] * s
    elif kind == 2:
        i0, nr = cl_int[j, 2], cl_int[j, 3]
        if t <= tab[i0, 0]:
            f0, f1, f2 = tab[i0, 1], tab[i0, 2], tab[i0, 3]
        elif t >= tab[i0 + nr - 1, 0]:
            f0, f1, f2 = tab[i0 + nr - 1, 1], tab[i0 + nr - 1, 2], tab[i0 + nr - 1, 3]
        else:
            k = i0 + np.searchsorted(tab[i0 : i0 + nr, 0], t, side="right") - 1
            w = (t - tab[k, 0]) / (tab[k + 1, 0] - tab[k, 0])
            f0 = (1.0 - w) * tab[k, 1] + w * tab[k + 1, 1]
            f1 = (1.0 - w) * tab[k, 2] + w * tab[k + 1, 2]
            f2 = (1.0 - w) * tab[k, 3] + w * tab[k + 1, 3]
    if frame == 1:
        return (
            rot[0, 0] * f0 + rot[0, 1] * f1 + rot[0, 2] * f2,
            rot[1, 0] * f0 + rot[1, 1] * f1 + rot[1, 2] * f2,
            rot[2, 0] * f0 + rot[2, 1] * f1 + rot[2, 2] * f2,
        )
    return f0, f1, f2


@njit
def concentrated_loads(bp, rot, t):
    """Sum of the concentrated loads (2.2.4) with moments :math:`(R s'_j)\\times F_j` (2.2)."""
    cl_real = bp.cl_real
    fx = fy = fz = mx = my = mz = 0.0
    for j in range(bp.ipar[8]):
        f0, f1, f2 = concentrated_load_force(bp, j, rot, t)
        lx, ly, lz = _arm(rot, cl_real[j, 0], cl_real[j, 1], cl_real[j, 2])
        cx, cy, cz = _cross(lx, ly, lz, f0, f1, f2)
        fx += f0
        fy += f1
        fz += f2
        mx += cx
        my += cy
        mz += cz
    return fx, fy, fz, mx, my, mz


@njit
def wind_loads(bp, env, r, rot, v, omega, t):
    """Wind drag :math:`\\tfrac12\\rho_a C_D A |U - v_p|(U - v_p)` at each wind point (2.2.4).

    Zero while the point is below the local free surface :math:`\\eta(x_p, y_p, t)`.
    """
    wind = bp.wind
    fx = fy = fz = mx = my = mz = 0.0
    for j in range(bp.ipar[9]):
        lx, ly, lz = _arm(rot, wind[j, 0], wind[j, 1], wind[j, 2])
        if r[2] + lz <= elevation(env, r[0] + lx, r[1] + ly, t):
            continue
        wx, wy, wz = _cross(omega[0], omega[1], omega[2], lx, ly, lz)
        qx, qy, qz = wind[j, 3] - v[0] - wx, wind[j, 4] - v[1] - wy, wind[j, 5] - v[2] - wz
        k = 0.5 * wind[j, 7] * wind[j, 6] * math.sqrt(qx * qx + qy * qy + qz * qz)
        f0, f1, f2 = k * qx, k * qy, k * qz
        cx, cy, cz = _cross(lx, ly, lz, f0, f1, f2)
        fx += f0
        fy += f1
        fz += f2
        mx += cx
        my += cy
        mz += cz
    return fx, fy, fz, mx, my, mz


@njit
def tether_loads(bp, rot, tether_points_forces):
    """Given tether forces at the attachment points and their moments about G (A.9).

    ``tether_points_forces`` float64[n_att, 3]: force on the buoy at each attachment point,
    global [N] (:math:`-T_j(L)` for a line ending at the buoy). Moment
    :math:`\\sum_j (R s'_{T_j}) \\times F_j`.
    """
    att = bp.attach
    if tether_points_forces.shape[0] != att.shape[0]:
        raise ValueError("tether_points_forces must have one row per attachment point")
    fx = fy = fz = mx = my = mz = 0.0
    for j in range(att.shape[0]):
        f0, f1, f2 = (
            tether_points_forces[j, 0],
            tether_points_forces[j, 1],
            tether_points_forces[j, 2],
        )
        lx, ly, lz = _arm(rot, att[j, 0], att[j, 1], att[j, 2])
        cx, cy, cz = _cross(lx, ly, lz, f0, f1, f2)
        fx += f0
        fy += f1
        fz += f2
        mx += cx
        my += cy
        mz += cz
    return fx, fy, fz, mx, my, mz


@njit
def total_loads_into(bp, env, r, rot, v, omega, t, tether_points_forces, out):
    """All loads but the added-mass reaction, into ``out`` float64[8] (module docstring).

    ``out = [Fx, Fy, Fz, Mx, My, Mz, V_wet, wet_length]`` [N, N m, m^3, m].
    """
    h = hydrostatic_load(bp, env, r, rot, t)
    lo, hi = h[7], h[8]
    w = weight_load(bp, env)
    d = hydrodynamic_load(bp, env, r, rot, v, omega, t, lo, hi, True, True)
    c = concentrated_loads(bp, rot, t)
    wl = wind_loads(bp, env, r, rot, v, omega, t)
    tl = tether_loads(bp, rot, tether_points_forces)
    for i in range(6):
        out[i] = h[i] + w[i] + d[i] + c[i] + wl[i] + tl[i]
    out[6] = h[6]
    out[7] = hi - lo


@njit
def total_loads(bp, env, r, rot, v, omega, t, tether_points_forces):
    """Total force and moment about G, global axes, without the added-mass reaction.

    Returns ``(F, M)``, two float64[3] arrays [N, N m]. See :func:`total_loads_into` for the
    allocation-free form that also reports the wetted volume.
    """
    out = np.zeros(8)
    total_loads_into(bp, env, r, rot, v, omega, t, tether_points_forces, out)
    return out[0:3].copy(), out[3:6].copy()
