"""Analytic Jacobian of the cable ODE's right-hand side (kernel).

:func:`line_rhs_jacobian` returns :math:`\\mathbf f(s, \\mathbf y)` of
:func:`tetherdyn.cable.rhs.line_rhs` and writes :math:`\\mathbf J = \\partial\\mathbf f /
\\partial\\mathbf y`, :math:`\\mathbf y = (\\mathbf r, \\mathbf T)`, in one call (the
collocation's stage Newton and the step sensitivities need both; forward differences cost six
extra right-hand sides, each with a wave-field evaluation). Notation as in :mod:`~.rhs`:
:math:`T = |\\mathbf T|`, :math:`\\mathbf e = \\mathbf T / T`,
:math:`\\mathsf P = \\mathsf I - \\mathbf e\\mathbf e^\\top`, :math:`\\mathsf E =
\\mathbf e\\mathbf e^\\top`, :math:`D = \\max(T, T_f)`, :math:`s_1 = 1 + \\varepsilon(T)`,
:math:`\\varepsilon' = d\\varepsilon/dT` [1/N] of the law (in dynamics with internal damping
:math:`1/(EA + B_A/\\tau)`, :func:`~tetherdyn.cable.rhs.damped_strain`: the strain depends on
T alone there too), :math:`\\tau` = ``adt`` [s].

**Tangent.** :math:`d\\mathbf r/ds = (s_1/D)\\,\\mathbf T`, so
:math:`\\partial/\\partial\\mathbf r = 0` and

.. math:: \\frac{\\partial}{\\partial\\mathbf T}\\frac{d\\mathbf r}{ds} = \\frac{s_1}{D}\\mathsf I
   + T\\Big(\\frac{\\varepsilon'}{D} - [T > T_f]\\frac{s_1}{D^2}\\Big)\\mathsf E .

**Kinematics.** :math:`\\mathbf v = (\\mathbf r - \\mathbf P)/\\tau`,
:math:`\\mathbf a = (\\mathbf v - \\mathbf Q)/\\tau`: :math:`\\partial\\mathbf v/\\partial
\\mathbf r = \\mathsf I/\\tau`, :math:`\\partial\\mathbf a/\\partial\\mathbf r =
\\mathsf I/\\tau^2` (zero in statics). :math:`\\mathbf q = \\mathbf u - \\mathbf v`,
:math:`q_t = \\mathbf q\\cdot\\mathbf e`, :math:`\\mathbf q_n = \\mathsf P\\mathbf q`.
The fluid velocity gradient :math:`\\mathsf G = \\partial\\mathbf u/\\partial\\mathbf r`
[1/s] and the gradient of the local acceleration :math:`\\mathsf G_a` [1/s^2]: a steady
current alone gives :math:`\\mathsf G` analytically (:math:`dU/dz`, from
:func:`~tetherdyn.current.profile.profile_speed`). Where the sea is locally expanded
(:func:`~tetherdyn.cable.rhs.point_fluid`, :mod:`tetherdyn.waves.local_expansion`) the wave
parts come with the expansion, at no cost, and are always included. Elsewhere, with waves, both
are taken by forward differences of :func:`~tetherdyn.waves.field.fluid_kinematics` in the
three positions (step :data:`FLUID_FD_STEP`; three more wave evaluations) when ``wave_grad`` is
set, else the wave part is neglected: J is then inexact by :math:`O(k|\\mathbf u_w|\\tau)`
relative to the drag-velocity term :math:`a_1|\\mathbf q_n|/\\tau` (and, for the added-mass term,
:math:`O(k\\tau^2|\\dot{\\mathbf u}_w| a_{3n}/m_{eff})` relative to the inertia term
:math:`m_{eff}/\\tau^2`), well below 1 % for ocean waves at the steps used.

**Hydrodynamic force** (per unit stretched length, module :mod:`~.rhs`)
:math:`\\mathbf f_h = a_1|\\mathbf q_n|\\mathbf q_n + a_2|q_t|q_t\\mathbf e + (a_{3n}\\mathsf P
+ a_{3t}\\mathsf E)\\dot{\\mathbf u} - (a_{4n}\\mathsf P + a_{4t}\\mathsf E)\\mathbf a`. With
:math:`\\mathsf N = |\\mathbf q_n|\\mathsf P + \\mathbf q_n\\mathbf q_n^\\top/|\\mathbf q_n|`
(the derivative of :math:`|\\mathbf w|\\mathbf w` is
:math:`|\\mathbf w|\\mathsf I + \\mathbf w\\mathbf w^\\top/|\\mathbf w|`):

.. math::

   \\frac{\\partial\\mathbf f_h}{\\partial\\mathbf r} &= (a_1\\mathsf N + 2a_2|q_t|\\mathsf E)
      (\\mathsf G - [\\text{dyn}]\\mathsf I/\\tau) + (a_{3n}\\mathsf P + a_{3t}\\mathsf E)
      \\mathsf G_a - [\\text{dyn}](a_{4n}\\mathsf P + a_{4t}\\mathsf E)/\\tau^2 \\\\
   \\frac{\\partial\\mathbf f_h}{\\partial\\mathbf e} &=
      -a_1 (|\\mathbf q_n|\\mathsf I + \\mathbf q_n\\mathbf q_n^\\top/|\\mathbf q_n|)
      (\\mathbf e\\mathbf q^\\top + q_t\\mathsf I)
      + a_2 |q_t| (q_t \\mathsf I + 2\\mathbf e\\mathbf q^\\top)
      + (a_{3t} - a_{3n})(\\mathbf e\\dot{\\mathbf u}^\\top + \\dot u_t\\mathsf I)
      + (a_{4n} - a_{4t})(\\mathbf e\\mathbf a^\\top + a_t\\mathsf I),

:math:`\\partial\\mathbf e/\\partial\\mathbf T = \\mathsf P/T`.

**Equilibrium.** :math:`d\\mathbf T/ds = m\\mathbf a + w\\mathbf e_z - s_1\\mathbf f_h
- \\mathbf f_b`:
:math:`\\partial/\\partial\\mathbf r = m\\,\\partial\\mathbf a/\\partial\\mathbf r -
s_1\\partial\\mathbf f_h/\\partial\\mathbf r - \\partial\\mathbf f_b/\\partial\\mathbf r`,
:math:`\\partial/\\partial\\mathbf T = -\\varepsilon'\\mathbf f_h\\mathbf e^\\top -
s_1 (\\partial\\mathbf f_h/\\partial\\mathbf e)\\mathsf P/T`.

**Seabed** (in contact, :math:`f_n > 0`): normal :math:`\\mathbf n`, penetration
:math:`p = (z_b(x) - z)\\,c` with :math:`\\partial p/\\partial\\mathbf r = -\\mathbf n^\\top`,
:math:`f_n = k p - c_b\\,\\rho(p)\\,\\mathbf v\\cdot\\mathbf n` (damping ramp
:math:`\\rho`, :func:`~tetherdyn.cable.rhs.damping_ramp`), so
:math:`\\nabla f_n = -(k - c_b v_n \\rho' + [\\text{dyn}] c_b\\rho/\\tau)\\,\\mathbf n`;
sliding velocity
:math:`\\mathbf s = (\\mathsf I - \\mathbf n\\mathbf n^\\top)\\mathbf v`, friction
:math:`-\\phi\\mathbf s` with :math:`\\phi = \\mu f_n g(|\\mathbf s|)`,
:math:`g(x) = \\tanh(x/v_r)/x`:

.. math:: \\frac{\\partial\\mathbf f_b}{\\partial\\mathbf r} = \\mathbf n\\nabla f_n^\\top
   - \\mathbf s\\Big(\\mu g\\nabla f_n + \\mu f_n g'(|\\mathbf s|)
   \\frac{\\mathbf s}{|\\mathbf s|\\tau}\\Big)^\\top - \\frac{\\phi}{\\tau}
   (\\mathsf I - \\mathbf n\\mathbf n^\\top).

The contact switch (:math:`z < z_b`, :math:`f_n > 0`), the free surface, the tension floor
:math:`T = T_f`, the breakpoints of a tabulated law and :math:`\\mathbf q_n = 0` are kinks: the
one-sided derivative of the branch taken is returned.

3x3 matrices are carried as row-major 9-tuples of floats (no arrays in the inner loop).
"""

from __future__ import annotations

import math

from tetherdyn._jit import njit
from tetherdyn.cable.rhs import (
    BED_DISTRIBUTED,
    BED_NODAL,
    I_BED,
    I_LAW,
    P_A1,
    P_A2,
    P_A3N,
    P_A3T,
    P_A4N,
    P_A4T,
    P_BA,
    P_BEDDEPTH,
    P_C1,
    P_C2,
    P_C3,
    P_CBED,
    P_EA,
    P_EMAX,
    P_KBED,
    P_M,
    P_MU,
    P_TANSLOPE,
    P_TFLOOR,
    P_VREF,
    P_W,
    damped_strain,
    damping_ramp,
    newmark_va,
    nodal_support,
    point_fluid,
    strain,
    table_segment,
)
from tetherdyn.current.profile import profile_speed
from tetherdyn.waves.field import (
    C_COS,
    C_EXP,
    C_SIN,
    C_SPEED,
    CURRENT_KIND,
    DEPTH,
    WAVE_KIND,
    fluid_kinematics,
)

#: Position step of those differences [m] (wave lengths are >= ~1 m: truncation ~1e-6
#: relative, round-off ~1e-10).
FLUID_FD_STEP = 1e-6

_Z9 = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)


@njit
def strain_slope(rp, ip, table, t):
    """Strain eps(T) [-] of the packed law and its derivative d eps/dT [1/N] at ``t >= 0`` [N].

    ELASTIC: 1/EA. POLYNOMIAL: 1/(c1 + 2 c2 eps + 3 c3 eps^2) (inverse-function rule), the
    slope at e_max beyond it. TABLE: the inverse slope of the segment that contains ``t`` (the
    last segment's beyond the table; the right-hand segment at a breakpoint).
    """
    eps = strain(rp, ip, table, t)
    law = ip[I_LAW]
    tt = max(t, 0.0)
    if law == 0:
        return eps, 1.0 / rp[P_EA]
    if law == 1:
        c1, c2, c3, em = rp[P_C1], rp[P_C2], rp[P_C3], rp[P_EMAX]
        e = min(eps, em)
        return eps, 1.0 / (c1 + 2.0 * c2 * e + 3.0 * c3 * e * e)
    lo, hi = table_segment(table, tt)
    return eps, (table[hi, 0] - table[lo, 0]) / (table[hi, 1] - table[lo, 1])


@njit
def _outer(s, ax, ay, az, bx, by, bz):
    """s a b^T as a 9-tuple."""
    return (s * ax * bx, s * ax * by, s * ax * bz,
            s * ay * bx, s * ay * by, s * ay * bz,
            s * az * bx, s * az * by, s * az * bz)


@njit
def _add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3], a[4] + b[4], a[5] + b[5],
            a[6] + b[6], a[7] + b[7], a[8] + b[8])


@njit
def _diag(a, s):
    """a + s I."""
    return (a[0] + s, a[1], a[2], a[3], a[4] + s, a[5], a[6], a[7], a[8] + s)


@njit
def _scale(a, s):
    return (a[0] * s, a[1] * s, a[2] * s, a[3] * s, a[4] * s, a[5] * s, a[6] * s, a[7] * s,
            a[8] * s)


@njit
def _mm(a, b):
    """Matrix product a b of two 9-tuples."""
    return (a[0] * b[0] + a[1] * b[3] + a[2] * b[6],
            a[0] * b[1] + a[1] * b[4] + a[2] * b[7],
            a[0] * b[2] + a[1] * b[5] + a[2] * b[8],
            a[3] * b[0] + a[4] * b[3] + a[5] * b[6],
            a[3] * b[1] + a[4] * b[4] + a[5] * b[7],
            a[3] * b[2] + a[4] * b[5] + a[5] * b[8],
            a[6] * b[0] + a[7] * b[3] + a[8] * b[6],
            a[6] * b[1] + a[7] * b[4] + a[8] * b[7],
            a[6] * b[2] + a[7] * b[5] + a[8] * b[8])


@njit
def _dry(u):
    """True if a fluid_kinematics result is the all-zero one of a point in air."""
    return (u[0] == 0.0 and u[1] == 0.0 and u[2] == 0.0 and u[3] == 0.0 and u[4] == 0.0
            and u[5] == 0.0)


@njit
def fluid_gradients(env, rx, ry, rz, t, u0, wave_grad):
    """Gradients of the fluid velocity and local acceleration w.r.t. the point position.

    Parameters
    ----------
    env : PackedEnv
        Packed environment (:mod:`tetherdyn.waves.field`).
    rx, ry, rz : float
        Position [m] (z is clipped to the seabed as in :func:`~.rhs.line_rhs`; below it the
        z-derivatives are zero).
    t : float
        Time [s].
    u0 : tuple of 6 float
        :func:`~tetherdyn.waves.field.fluid_kinematics` at the point (velocity [m/s], local
        acceleration [m/s^2]).
    wave_grad : bool
        Include the wave part (three extra wave-field evaluations); else only the current's.

    Returns
    -------
    (tuple, tuple, bool)
        :math:`\\partial u_i/\\partial x_j` [1/s] and :math:`\\partial \\dot u_i/\\partial x_j`
        [1/s^2] as row-major 9-tuples, and whether any entry is non-zero.
    """
    ipar, rpar = env.ipar, env.rpar
    depth = rpar[DEPTH]
    clipped = rz < -depth
    z = max(rz, -depth)
    if ipar[WAVE_KIND] == 0 or not wave_grad:
        kind = ipar[CURRENT_KIND]
        if kind == 0 or clipped or z > 0.0:
            return _Z9, _Z9, False
        _, du = profile_speed(kind, rpar[C_SPEED], rpar[C_EXP], depth, env.current, z)
        if du == 0.0:
            return _Z9, _Z9, False
        g = (0.0, 0.0, du * rpar[C_COS], 0.0, 0.0, du * rpar[C_SIN], 0.0, 0.0, 0.0)
        return g, _Z9, True
    d = FLUID_FD_STEP
    ux0, uy0, uz0, ax0, ay0, az0 = u0
    bx = fluid_kinematics(env, rx + d, ry, z, t)
    by = fluid_kinematics(env, rx, ry + d, z, t)
    if clipped:
        bz = u0
    else:
        bz = fluid_kinematics(env, rx, ry, z + d, t)
    # a difference across the free surface (one side dry: all zero) is not a gradient: the
    # column is dropped (one-sided derivative of the wet side is not available cheaply)
    dry0 = _dry(u0)
    gx = 0.0 if _dry(bx) != dry0 else 1.0 / d
    gy = 0.0 if _dry(by) != dry0 else 1.0 / d
    gz = 0.0 if _dry(bz) != dry0 else 1.0 / d
    g = ((bx[0] - ux0) * gx, (by[0] - ux0) * gy, (bz[0] - ux0) * gz,
         (bx[1] - uy0) * gx, (by[1] - uy0) * gy, (bz[1] - uy0) * gz,
         (bx[2] - uz0) * gx, (by[2] - uz0) * gy, (bz[2] - uz0) * gz)
    ga = ((bx[3] - ax0) * gx, (by[3] - ax0) * gy, (bz[3] - ax0) * gz,
          (bx[4] - ay0) * gx, (by[4] - ay0) * gy, (bz[4] - ay0) * gz,
          (bx[5] - az0) * gx, (by[5] - az0) * gy, (bz[5] - az0) * gz)
    return g, ga, True


@njit
def seabed_force_jacobian(rp, dyn, adt, rx, rz, vx, vy, vz, share):
    """:func:`~tetherdyn.cable.rhs.seabed_force` [N/m] and its total derivative with respect to
    the position, :math:`d\\mathbf b/d\\mathbf r` [N/m^2] (row-major 9-tuple), including the
    dependence through the Newmark velocity :math:`\\partial\\mathbf v/\\partial\\mathbf r =
    \\mathsf I/\\tau` in dynamics (``dyn``; ``adt`` = tau [s]); ``share`` as there (a fixed
    share has no derivative)."""
    tsl = rp[P_TANSLOPE]
    zb = -rp[P_BEDDEPTH] + tsl * rx
    if rz >= zb:
        return 0.0, 0.0, 0.0, _Z9
    cth = 1.0 / math.sqrt(1.0 + tsl * tsl)
    nx, nz = -tsl * cth, cth
    pen = (zb - rz) * cth
    vn = vx * nx + vz * nz
    if share < 0.0:
        rho, drho = damping_ramp(rp, pen)
    else:
        rho, drho = share, 0.0
    fn = rp[P_KBED] * pen - rp[P_CBED] * rho * vn
    if fn <= 0.0:
        return 0.0, 0.0, 0.0, _Z9
    kf = rp[P_KBED] - rp[P_CBED] * vn * drho + (rp[P_CBED] * rho / adt if dyn else 0.0)
    gfx, gfz = -kf * nx, -kf * nz  # grad f_n (y-component 0)
    bx, by, bz = fn * nx, 0.0, fn * nz
    dfb = _outer(1.0, nx, 0.0, nz, gfx, 0.0, gfz)
    mu = rp[P_MU]
    if mu > 0.0:
        sx, sy, sz = vx - vn * nx, vy, vz - vn * nz
        sv = math.sqrt(sx * sx + sy * sy + sz * sz)
        if sv > 0.0:
            vr = rp[P_VREF]
            th = math.tanh(sv / vr)
            gg = th / sv
            ff = mu * fn * gg
            bx -= ff * sx
            by -= ff * sy
            bz -= ff * sz
            if dyn:
                dg = ((1.0 - th * th) / vr - gg) / sv  # g'(sv)
                w2 = mu * fn * dg / (sv * adt)
                # grad phi = mu g grad fn + mu fn g' s/(sv adt)  (s is in-plane)
                gpx = mu * gg * gfx + w2 * sx
                gpy = w2 * sy
                gpz = mu * gg * gfz + w2 * sz
                fr = _outer(-1.0, sx, sy, sz, gpx, gpy, gpz)
                fr = _add(fr, _diag(_outer(ff / adt, nx, 0.0, nz, nx, 0.0, nz), -ff / adt))
            else:
                fr = _outer(-mu * gg, sx, sy, sz, gfx, 0.0, gfz)
            dfb = _add(dfb, fr)
    return bx, by, bz, dfb


# lint budget: the six unknowns come as scalars so the inner loop allocates nothing;
# one closed-form evaluation, term by term as the docstring's equations
@njit
def line_rhs_jacobian(rp, ip, table, env, hist, e, dynamic, adt, gam, t, rx, ry, rz, tx, ty,  # noqa: PLR0913, PLR0915
                      tz, jout, row0, wave_grad):
    """dy/ds of the cable ODE and its Jacobian at one evaluation point (module docstring).

    Parameters are those of :func:`tetherdyn.cable.rhs.line_rhs` (same units), plus

    jout : ndarray
        float64 (>= row0 + 6, 6): receives :math:`\\partial f_r/\\partial y_c` in
        ``jout[row0 + r, c]``, columns (rx, ry, rz [m], tx, ty, tz [N]); rows 0-2 are
        dimensionless/N, rows 3-5 N/m per m and 1/m.
    row0 : int
        First row of this point's block.
    wave_grad : bool
        Include the wave part of the fluid gradients (exact J; three extra wave-field
        evaluations) or neglect it (see the module docstring); where the sea is expanded it is
        always included.

    Returns
    -------
    tuple of 6 float
        dr/ds [-] and dT/ds [N/m], identical to :func:`~tetherdyn.cable.rhs.line_rhs`.
    """
    tm = math.sqrt(tx * tx + ty * ty + tz * tz)
    tf = rp[P_TFLOOR]
    den = max(tm, tf)
    dyn = dynamic != 0
    if dyn and rp[P_BA] > 0.0:
        eps, deps = damped_strain(rp, hist, e, adt, tm)
    else:
        eps, deps = strain_slope(rp, ip, table, tm)
    s1 = 1.0 + eps
    f1 = s1 / den
    if dyn:
        vx, vy, vz, ax, ay, az = newmark_va(hist, e, rx, ry, rz, adt, gam)
        qd = -1.0 / adt  # d q / d r (besides G)
        ad = 1.0 / (adt * adt)  # d a / d r
    else:
        vx = vy = vz = ax = ay = az = 0.0
        qd = ad = 0.0
    if tm > 0.0:
        ex, ey, ez = tx / tm, ty / tm, tz / tm
    else:
        ex = ey = ez = 0.0
    u0, gw, gaw, expanded = point_fluid(env, hist, e, rx, ry, rz, t)
    ux, uy, uz, dux, duy, duz = u0
    qx, qy, qz = ux - vx, uy - vy, uz - vz
    qt = qx * ex + qy * ey + qz * ez
    qnx, qny, qnz = qx - qt * ex, qy - qt * ey, qz - qt * ez
    qn = math.sqrt(qnx * qnx + qny * qny + qnz * qnz)
    dut = dux * ex + duy * ey + duz * ez
    at = ax * ex + ay * ey + az * ez
    c1, c2 = rp[P_A1], rp[P_A2]
    a1, a2 = c1 * qn, c2 * abs(qt)
    a3n, a4n, a3t, a4t = rp[P_A3N], rp[P_A4N], rp[P_A3T], rp[P_A4T]
    ftan = a2 * qt + a3t * dut - a4t * at
    fx = a1 * qnx + a3n * (dux - dut * ex) - a4n * (ax - at * ex) + ftan * ex
    fy = a1 * qny + a3n * (duy - dut * ey) - a4n * (ay - at * ey) + ftan * ey
    fz = a1 * qnz + a3n * (duz - dut * ez) - a4n * (az - at * ez) + ftan * ez
    m = rp[P_M]
    dtx = m * ax - s1 * fx
    dty = m * ay - s1 * fy
    dtz = m * az + rp[P_W] - s1 * fz
    # ---- tangent rows: d(f1 T)/dT = f1 I + tm (eps'/D - [tm > tf] s1/D^2) E
    ct = deps / den
    if tm > tf:
        ct -= s1 / (den * den)
    ct *= tm
    for r in range(3):
        for c in range(6):
            jout[row0 + r, c] = 0.0
    jout[row0 + 0, 3] = f1 + ct * ex * ex
    jout[row0 + 0, 4] = ct * ex * ey
    jout[row0 + 0, 5] = ct * ex * ez
    jout[row0 + 1, 3] = ct * ey * ex
    jout[row0 + 1, 4] = f1 + ct * ey * ey
    jout[row0 + 1, 5] = ct * ey * ez
    jout[row0 + 2, 3] = ct * ez * ex
    jout[row0 + 2, 4] = ct * ez * ey
    jout[row0 + 2, 5] = f1 + ct * ez * ez
    # ---- d f_h / d r
    ee = _outer(1.0, ex, ey, ez, ex, ey, ez)  # E
    pp = _diag(_scale(ee, -1.0), 1.0)  # P
    if qn > 0.0:
        nn = _add(_scale(pp, a1), _outer(c1 / qn, qnx, qny, qnz, qnx, qny, qnz))  # a1c N
    else:
        nn = _Z9
    m1 = _add(nn, _scale(ee, 2.0 * a2))  # a1c N + 2 a2c |qt| E
    m3 = _add(_scale(pp, a4n), _scale(ee, a4t))
    dfr = _add(_scale(m1, qd), _scale(m3, -ad))
    if expanded:  # the wave gradients come with the expansion: exact J at no cost
        g, ga, has_grad = fluid_gradients(env, rx, ry, rz, t, u0, False)
        g = _add(g, gw)
        ga = _add(ga, gaw)
        has_grad = True
    else:
        g, ga, has_grad = fluid_gradients(env, rx, ry, rz, t, u0, wave_grad)
    if has_grad:
        m2 = _add(_scale(pp, a3n), _scale(ee, a3t))
        dfr = _add(dfr, _add(_mm(m1, g), _mm(m2, ga)))
    # J_Tr = m ad I - s1 dfr - dfb/dr
    jtr = _diag(_scale(dfr, -s1), m * ad)
    # ---- d f_h / d e, then J_TT = -eps' f e^T - s1 (df/de) P / tm
    if tm > 0.0:
        if qn > 0.0:
            dn = _diag(_outer(c1 / qn, qnx, qny, qnz, qnx, qny, qnz), a1)
        else:
            dn = _Z9
        dfe = _scale(_mm(dn, _diag(_outer(1.0, ex, ey, ez, qx, qy, qz), qt)), -1.0)
        dfe = _add(dfe, _diag(_outer(2.0 * a2, ex, ey, ez, qx, qy, qz), a2 * qt))
        dfe = _add(dfe, _diag(_outer(a3t - a3n, ex, ey, ez, dux, duy, duz), (a3t - a3n) * dut))
        dfe = _add(dfe, _diag(_outer(a4n - a4t, ex, ey, ez, ax, ay, az), (a4n - a4t) * at))
        jtt = _add(_scale(_mm(dfe, pp), -s1 / tm), _outer(-deps, fx, fy, fz, ex, ey, ez))
    else:
        jtt = _Z9
    # ---- seabed foundation and friction
    if ip[I_BED] == BED_DISTRIBUTED:
        bx, by, bz, dfb = seabed_force_jacobian(rp, dyn, adt, rx, rz, vx, vy, vz, -1.0)
        dtx -= bx
        dty -= by
        dtz -= bz
        jtr = _add(jtr, _scale(dfb, -1.0))
    elif ip[I_BED] == BED_NODAL:
        sx, sz = nodal_support(rp, hist, e)
        dtx -= sx
        dtz -= sz
    for r in range(3):
        for c in range(3):
            jout[row0 + 3 + r, c] = jtr[3 * r + c]
            jout[row0 + 3 + r, 3 + c] = jtt[3 * r + c]
    return f1 * tx, f1 * ty, f1 * tz, dtx, dty, dtz
