"""Right-hand side of the cable's spatial ODE at one point and time level (kernel).

For :math:`\\mathbf y = (\\mathbf r, \\mathbf T)` (position [m], internal tension vector [N],
pointing along increasing s) the direct-integration method integrates in the unstretched
arc length s (thesis 2.9-2.10, MODEL.md section 1):

.. math::

   \\frac{d\\mathbf r}{ds} &= (1 + \\varepsilon(T))\\, \\frac{\\mathbf T}{\\max(T, T_f)} \\\\
   \\frac{d\\mathbf T}{ds} &= m\\,\\mathbf a + w\\,\\mathbf e_z - (1+\\varepsilon)\\,\\mathbf f_h
        - \\mathbf f_b

with the hydrodynamic force per unit stretched length

.. math::

   \\mathbf f_h = a_1 |\\mathbf q_n| \\mathbf q_n + a_2 |q_t| \\mathbf q_t
      + a_{3n} \\dot{\\mathbf u}_n - a_{4n} \\mathbf a_n + a_{3t} \\dot{\\mathbf u}_t
      - a_{4t} \\mathbf a_t,

:math:`a_1 = \\tfrac12\\rho d C_{Dn}`, :math:`a_2 = \\tfrac12 \\rho\\pi d C_{Dt}`,
:math:`a_{3n} = \\rho A (1 + C_{An})`, :math:`a_{4n} = \\rho A C_{An}`,
:math:`a_{3t} = a_{4t} = \\rho A C_{At}` (the tangential Froude-Krylov term is neglected as in the
thesis; with :math:`C_{At} = 0` these are exactly the thesis's a1-a4),
:math:`\\mathbf q = \\mathbf u
- \\mathbf v` and the seabed foundation force :math:`\\mathbf f_b` per unit unstretched length
(:class:`~tetherdyn.cable.properties.Seabed`).

Velocity and acceleration are not states: at every evaluation point e (every collocation stage
point)
they follow from the position by the Newmark-like relations (thesis 2.15, MODEL.md), with
:math:`\\gamma = (1-\\alpha)/\\alpha` and the history :math:`(\\mathbf r^n, \\mathbf v^n,
\\mathbf a^n)` stored at that point:

.. math::

   \\mathbf v = \\frac{\\mathbf r - \\mathbf r^n}{\\alpha\\Delta t} - \\gamma \\mathbf v^n, \\qquad
   \\mathbf a = \\frac{\\mathbf v - \\mathbf v^n}{\\alpha\\Delta t} - \\gamma \\mathbf a^n.

Slack: the tangent uses :math:`\\max(T, T_f)` with a floor :math:`T_f` (a small fraction of the
line weight, ``rp[P_TFLOOR]``), so where :math:`T < T_f` the stretched length element
:math:`|d\\mathbf r/ds| = (1+\\varepsilon) T/T_f < 1`: a slack line may crumple but never carries
compression, and nothing divides by zero.

Fluid kinematics: :func:`point_fluid` -- a many-component sea through the per-point local
expansion of :mod:`tetherdyn.waves.local_expansion` (memo in the history row, columns from
``H_FLUID``), else :func:`~tetherdyn.waves.field.fluid_kinematics` exactly.

Packed line properties ``rp`` (float64) and ``ip`` (int64) use the index constants below;
:mod:`tetherdyn.cable.pack` fills them.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from tetherdyn._jit import njit
from tetherdyn.waves.field import DEPTH, X_RADIUS, fluid_kinematics
from tetherdyn.waves.local_expansion import MEMO_WIDTH, clear_memo, expanded_kinematics

# ---- float properties rp[...] -------------------------------------------------------------
P_L, P_M, P_W, P_D = 0, 1, 2, 3
P_A1, P_A2, P_A3N, P_A4N, P_A3T, P_A4T = 4, 5, 6, 7, 8, 9
P_EA, P_C1, P_C2, P_C3, P_EMAX = 10, 11, 12, 13, 14
P_KBED, P_CBED, P_MU, P_VREF, P_TANSLOPE, P_BEDDEPTH = 15, 16, 17, 18, 19, 20
P_TFLOOR, P_LREF, P_TREF, P_TSLACK, P_DAMPDEPTH = 21, 22, 23, 24, 25
#: Internal axial damping BA [N s] of the elastic law (:func:`damped_strain`; 0: none).
P_BA = 26
N_RP = 27
# ---- integer properties ip[...] -----------------------------------------------------------
I_LAW, I_NINT, I_NSUB, I_NSEG, I_BED = 0, 1, 2, 3, 4
I_SCHEME = 5
N_IP = 6
# ---- seabed contact models ip[I_BED] ------------------------------------------------------
#: No seabed; the foundation force distributed along the line (in dT/ds); the foundation
#: force lumped at the substep nodes (a jump of T there, :mod:`tetherdyn.cable.shooting`).
BED_NONE, BED_DISTRIBUTED, BED_NODAL = 0, 1, 2
# ---- Newmark history columns hist[e, ...] ----------------------------------------------------
#: r^n, v^n, a^n at columns 0, 3, 6; the step's predictors P, Q (:func:`set_predictors`); the
#: level before, r^(n-1), v^(n-1) (for BDF2); H_SUP the seabed's distributed support of the
#: nodal contact model at the point for the step [N/m] (:func:`nodal_support`); from H_FLUID
#: the point's memo of the local expansion of the sea (:mod:`tetherdyn.waves.local_expansion`).
#: With internal damping (``rp[P_BA] > 0``, :func:`damped_strain`): the strain eps^n, its rate
#: deps^n/dt [1/s], the strain of the level before eps^(n-1) and the step's strain predictor
#: P_eps (:func:`set_predictors`) at H_EPS, H_EPSD, H_EPSM, H_PE (zero without damping).
H_P, H_Q, H_RM, H_VM, H_SUP = 9, 12, 15, 18, 21
H_EPS, H_EPSD, H_EPSM, H_PE = 22, 23, 24, 25
H_FLUID = 26
N_HIST = H_FLUID + MEMO_WIDTH
_Z9 = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)


def new_history(n_eval: int, memo: bool = True) -> NDArray[np.float64]:
    """Newmark history of ``n_eval`` evaluation points, at rest.

    With ``memo`` (a sea that is expanded: ``env.rpar[X_RADIUS] > 0``) it has the empty fluid
    memos, ``N_HIST`` columns; without, only the Newmark levels (``H_FLUID`` columns: in still
    water or a regular wave the wider rows would only cost memory traffic, about 20 % of a
    still-water line's run time).
    """
    hist = np.zeros((n_eval, N_HIST if memo else H_FLUID))
    if memo:
        clear_memo(hist, H_FLUID)
    return hist


@njit
def copy_history(dst, src):
    """Copy the Newmark levels of a history (columns before ``H_FLUID``), not its fluid memo.

    A coupling iteration re-solves the same step from the saved history; the memo stays, since
    it is checked by time level and position (:mod:`tetherdyn.waves.local_expansion`), and the
    iterations come back to the same points.
    """
    for e in range(dst.shape[0]):
        for c in range(min(H_FLUID, dst.shape[1])):
            dst[e, c] = src[e, c]


@njit
def point_fluid(env, hist, e, rx, ry, rz, t):
    """Fluid velocity and local acceleration at evaluation point ``e``, and wave gradients.

    Through the memo of ``hist[e]`` when the history has one (``N_HIST`` columns) and the sea
    is expanded there (:func:`~tetherdyn.waves.local_expansion.expanded_kinematics`), else
    exactly (:func:`~tetherdyn.waves.field.fluid_kinematics`, z clipped to the seabed).

    Returns
    -------
    (tuple, tuple, tuple, bool)
        ``(ux, uy, uz, dux/dt, duy/dt, duz/dt)`` [m/s, m/s^2]; the wave parts of
        :math:`\\partial\\mathbf u/\\partial\\mathbf r` [1/s] and of the local
        acceleration's gradient [1/s^2] (row-major); and whether those gradients are given
        (False: exact evaluation, gradients not computed).
    """
    if env.rpar[X_RADIUS] > 0.0 and hist.shape[1] >= N_HIST:  # cheap test first: still water
        ok, u, g, ga = expanded_kinematics(env, hist, e, H_FLUID, rx, ry, rz, t)
        if ok:
            return u, g, ga, True
    depth = env.rpar[DEPTH]
    return fluid_kinematics(env, rx, ry, max(rz, -depth), t), _Z9, _Z9, False


@njit
def strain(rp, ip, table, t):
    """Strain eps(T) [-] of the packed law at tension magnitude ``t >= 0`` [N].

    ELASTIC: T/EA. POLYNOMIAL: the root of c1 e + c2 e^2 + c3 e^3 = T on [0, e_max] by
    safeguarded Newton (monotone law, checked on input), linear continuation beyond e_max.
    TABLE: inverse linear interpolation of ``table`` (rows (strain, tension)), continued with the
    last slope.
    """
    law = ip[I_LAW]
    if t <= 0.0:
        return 0.0
    if law == 0:
        return t / rp[P_EA]
    if law == 1:
        c1, c2, c3, em = rp[P_C1], rp[P_C2], rp[P_C3], rp[P_EMAX]
        tmax = c1 * em + c2 * em * em + c3 * em * em * em
        if t >= tmax:
            return em + (t - tmax) / (c1 + 2.0 * c2 * em + 3.0 * c3 * em * em)
        lo = 0.0
        hi = em
        e = min(t / c1, em)
        for _ in range(60):
            f = c1 * e + c2 * e * e + c3 * e * e * e - t
            if f > 0.0:
                hi = e
            else:
                lo = e
            df = c1 + 2.0 * c2 * e + 3.0 * c3 * e * e
            en = e - f / df
            if not (lo < en < hi):
                en = 0.5 * (lo + hi)
            if abs(en - e) <= 1e-15 * (1.0 + e):
                return en
            e = en
        return e
    lo, hi = table_segment(table, t)
    f = (t - table[lo, 1]) / (table[hi, 1] - table[lo, 1])
    return table[lo, 0] + f * (table[hi, 0] - table[lo, 0])


@njit
def damped_strain(rp, hist, e, adt, t):
    """Strain eps^(n+1) [-] at evaluation point ``e`` of the elastic law with internal damping
    (Kelvin-Voigt, MoorDyn's BA) at tension magnitude ``t`` [N], and its slope d eps/dT [1/N].

    The law :math:`T = EA\\,\\varepsilon + B_A\\,\\dot\\varepsilon` with the strain rate
    discretized as the velocities are (:func:`newmark_va`), :math:`\\dot\\varepsilon^{n+1} =
    (\\varepsilon^{n+1} - P_\\varepsilon)/\\tau` (predictor :math:`P_\\varepsilon` in
    ``hist[e, H_PE]``, :func:`set_predictors`; ``adt`` = tau [s]), stays linear in T:

    .. math:: \\varepsilon^{n+1} = \\frac{T + B_A P_\\varepsilon/\\tau}{EA + B_A/\\tau}.

    Dynamics only; statics has no rate (:func:`strain`). docs/theory/cable.md, section 15.
    """
    ba = rp[P_BA]
    keff = rp[P_EA] + ba / adt
    return (t + ba * hist[e, H_PE] / adt) / keff, 1.0 / keff


@njit
def point_strain(rp, ip, table, hist, e, dynamic, adt, t):
    """Strain [-] at evaluation point ``e``: :func:`damped_strain` in dynamics with internal
    damping, else the law's :func:`strain` at tension magnitude ``t`` [N]."""
    if dynamic != 0 and rp[P_BA] > 0.0:
        return damped_strain(rp, hist, e, adt, t)[0]
    return strain(rp, ip, table, t)


@njit
def commit_strain(rp, ip, table, hist, e, t, adt, mode):
    """Advance the strain history of point ``e`` (internal damping only) at tension magnitude
    ``t`` [N]: ``mode`` 1 a time step (:func:`damped_strain`; the strain rate from the step's
    relation, the level before kept for BDF2), 2 at rest (the law's static strain, rate 0)."""
    if mode == 1:
        eps = damped_strain(rp, hist, e, adt, t)[0]
        rate = (eps - hist[e, H_PE]) / adt
        hist[e, H_EPSM] = hist[e, H_EPS]
    else:
        eps = strain(rp, ip, table, t)
        rate = 0.0
        hist[e, H_EPSM] = eps
        hist[e, H_PE] = eps
    hist[e, H_EPS] = eps
    hist[e, H_EPSD] = rate


@njit
def table_segment(table, t):
    """Rows ``(lo, hi)`` of the (strain, tension) table segment that holds tension ``t`` [N]:
    bisection, the right-hand segment at a breakpoint, the last segment beyond the table (the
    law is continued with its slope there)."""
    n = table.shape[0]
    if t >= table[n - 1, 1]:
        return n - 2, n - 1
    lo = 0
    hi = n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if table[mid, 1] <= t:
            lo = mid
        else:
            hi = mid
    return lo, hi


@njit
def damping_ramp(rp, pen):
    """Share rho(p) [-] of the seabed damping felt at penetration ``pen`` [m] (``pen > 0``), and
    its slope d rho/dp [1/m].

    The smooth step :math:`\\rho = 3x^2 - 2x^3`, :math:`x = \\min(p/p_d, 1)`, over the ramp
    depth :math:`p_d` = ``rp[P_DAMPDEPTH]`` (:data:`tetherdyn.cable.pack.DAMPING_RAMP_FRACTION`
    of the line's resting penetration w/k; 0: no ramp), so the normal force
    :math:`k p - c\\,\\rho(p)\\,v_n` is continuous where a moving point crosses the seabed
    plane (without a ramp it jumps by :math:`c |v_n|` there) and its slope has no jump at either
    end of the ramp (rho' = 0 at p = 0 and p = p_d). The linear ramp min(p/p_d, 1) over half
    the resting depth, used before, put jumps of :math:`c v_n/p_d` in the slope at both ends,
    many times k for a point moving at a fraction of a metre per second; at those kinks of the
    step's residual the shooting Newton stalled (the thesis's chapter-5 two-leg mooring, 90
    degrees; docs/theory/cable.md has the counts). A line resting in the bed (p ~ w/k) feels
    the full damping.
    """
    pd = rp[P_DAMPDEPTH]
    if pd > 0.0 and pen < pd:
        x = pen / pd
        return x * x * (3.0 - 2.0 * x), 6.0 * x * (1.0 - x) / pd
    return 1.0, 0.0


@njit
def seabed_force(rp, rx, rz, vx, vy, vz, share):
    """Seabed reaction per unit unstretched length [N/m] on a point at (rx, ., rz) [m] moving at
    (vx, vy, vz) [m/s] (:class:`~tetherdyn.cable.properties.Seabed`).

    Normal force :math:`f_n = k p - c\\,\\rho(p)\\,v_n` along the outward normal
    :math:`\\mathbf n` where the point penetrates by :math:`p > 0` and :math:`f_n > 0` (the
    seabed never pulls), minus the regularized Coulomb friction
    :math:`\\mu f_n \\tanh(|\\mathbf v_s|/v_{ref})\\,\\mathbf v_s/|\\mathbf v_s|` against
    the velocity along the seabed :math:`\\mathbf v_s`. Zero vector out of contact. Pass v = 0
    in statics (no damping, no friction). ``share`` < 0: the damping share
    :math:`\\rho(p)` of :func:`damping_ramp` at this penetration; else that share, fixed (the
    nodal contact passes the share at the node's last time level, see
    :func:`tetherdyn.cable.shooting.nodal_contact`).
    """
    tsl = rp[P_TANSLOPE]
    zb = -rp[P_BEDDEPTH] + tsl * rx
    if rz >= zb:
        return 0.0, 0.0, 0.0
    c = 1.0 / math.sqrt(1.0 + tsl * tsl)
    nx, nz = -tsl * c, c  # outward seabed normal
    pen = (zb - rz) * c
    vn = vx * nx + vz * nz
    rho = damping_ramp(rp, pen)[0] if share < 0.0 else share
    fn = rp[P_KBED] * pen - rp[P_CBED] * rho * vn
    if fn <= 0.0:
        return 0.0, 0.0, 0.0
    bx, by, bz = fn * nx, 0.0, fn * nz
    mu = rp[P_MU]
    if mu > 0.0:
        sx, sy, sz = vx - vn * nx, vy, vz - vn * nz
        sv = math.sqrt(sx * sx + sy * sy + sz * sz)
        if sv > 0.0:
            ff = mu * fn * math.tanh(sv / rp[P_VREF]) / sv
            bx -= ff * sx
            by -= ff * sy
            bz -= ff * sz
    return bx, by, bz


@njit
def nodal_support(rp, hist, e):
    """Distributed support of the nodal seabed contact at evaluation point e, its (x, z)
    components [N/m] along the outward seabed normal: ``hist[e, H_SUP]`` (set per step from the
    nodes' contact states by :func:`tetherdyn.cable.shooting.set_support`).

    A constant of the step, independent of the point's position: it carries the weight of the
    line between grounded nodes without making the spatial problem stiff
    (docs/theory/cable.md, section 13).
    """
    sup = hist[e, H_SUP]
    if sup == 0.0:
        return 0.0, 0.0
    tsl = rp[P_TANSLOPE]
    c = 1.0 / math.sqrt(1.0 + tsl * tsl)
    return -tsl * c * sup, c * sup


@njit
def last_damping_share(rp, hist, e):
    """Damping share rho(p^n) [-] of :func:`damping_ramp` at evaluation point e's position at
    the last time level (0 above the seabed)."""
    tsl = rp[P_TANSLOPE]
    pen = (-rp[P_BEDDEPTH] + tsl * hist[e, 0] - hist[e, 2]) / math.sqrt(1.0 + tsl * tsl)
    return damping_ramp(rp, pen)[0] if pen > 0.0 else 0.0


@njit
def newmark_va(hist, e, rx, ry, rz, adt, gam):
    """Velocity and acceleration at evaluation point ``e`` from its position (thesis 2.15).

    Both time schemes are linear in the new position, ``v = (r - P)/tau``, ``a = (v - Q)/tau``,
    with the predictors P, Q of the step stored in ``hist[e, H_P:H_P+3]``,
    ``hist[e, H_Q:H_Q+3]`` by :func:`set_predictors`; ``adt`` = tau [s] (alpha dt, or 2 dt / 3
    for BDF2). ``gam`` is not used here (it is folded into the predictors). Returns
    ``(vx, vy, vz, ax, ay, az)``.
    """
    vx = (rx - hist[e, H_P]) / adt
    vy = (ry - hist[e, H_P + 1]) / adt
    vz = (rz - hist[e, H_P + 2]) / adt
    ax = (vx - hist[e, H_Q]) / adt
    ay = (vy - hist[e, H_Q + 1]) / adt
    az = (vz - hist[e, H_Q + 2]) / adt
    return vx, vy, vz, ax, ay, az


@njit
def set_predictors(hist, adt, gam, scheme):
    """Fill the predictors P, Q of every evaluation point for one step (see :func:`newmark_va`).

    ``scheme`` 0, the thesis's Newmark-like relations (2.15) with tau = alpha dt and
    gamma = (1 - alpha)/alpha:

    .. math:: \\mathbf v = \\frac{\\mathbf r - \\mathbf r^n}{\\alpha\\Delta t} - \\gamma
       \\mathbf v^n \\Rightarrow \\mathbf P = \\mathbf r^n + \\tau\\gamma\\mathbf v^n,\\quad
       \\mathbf Q = \\mathbf v^n + \\tau\\gamma\\mathbf a^n;

    ``scheme`` 1, the second-order backward difference (BDF2, tau = 2 dt / 3):
    :math:`\\mathbf v^{n+1} = (3\\mathbf r^{n+1} - 4\\mathbf r^n + \\mathbf r^{n-1})/(2\\Delta t)`
    and the same for a from v, so :math:`\\mathbf P = (4\\mathbf r^n - \\mathbf r^{n-1})/3`,
    :math:`\\mathbf Q = (4\\mathbf v^n - \\mathbf v^{n-1})/3`. BDF2 is second order and
    L-stable: it damps the modes the step does not resolve (spectral radius 0 at infinite
    frequency) where the trapezoidal rule (alpha = 1/2) keeps them undamped (Hairer & Wanner,
    *Solving ODEs II*, sec. V.1; for structural dynamics e.g. Dong, 2010).

    The strain predictor of internal damping (:func:`damped_strain`) follows the same rule as
    P: :math:`P_\\varepsilon = \\varepsilon^n + \\tau\\gamma\\dot\\varepsilon^n`, or
    :math:`(4\\varepsilon^n - \\varepsilon^{n-1})/3` for BDF2 (zero without damping).
    """
    for e in range(hist.shape[0]):
        for c in range(3):
            if scheme == 1:
                hist[e, H_P + c] = (4.0 * hist[e, c] - hist[e, H_RM + c]) / 3.0
                hist[e, H_Q + c] = (4.0 * hist[e, 3 + c] - hist[e, H_VM + c]) / 3.0
            else:
                hist[e, H_P + c] = hist[e, c] + adt * gam * hist[e, 3 + c]
                hist[e, H_Q + c] = hist[e, 3 + c] + adt * gam * hist[e, 6 + c]
        if scheme == 1:
            hist[e, H_PE] = (4.0 * hist[e, H_EPS] - hist[e, H_EPSM]) / 3.0
        else:
            hist[e, H_PE] = hist[e, H_EPS] + adt * gam * hist[e, H_EPSD]


@njit
def line_rhs(rp, ip, table, env, hist, e, dynamic, adt, gam, t, rx, ry, rz, tx, ty, tz):
    """dy/ds of the cable ODE (thesis 2.9-2.10, module docstring) at one evaluation point.

    Parameters
    ----------
    rp, ip, table : ndarray
        Packed line properties (:mod:`tetherdyn.cable.pack`).
    env : PackedEnv
        Packed environment (:mod:`tetherdyn.waves.field`).
    hist : ndarray
        Newmark history (n_eval, 9): r^n, v^n, a^n at every evaluation point [m, m/s, m/s^2].
    e : int
        Index of this evaluation point in ``hist``.
    dynamic : int
        0: statics (v = a = 0, fluid velocity at time ``t`` -- pass an environment without
        waves for a current-only statics), 1: dynamics.
    adt, gam : float
        alpha dt [s] and gamma = (1 - alpha)/alpha [-].
    t : float
        Time level t_{n+1} [s].
    rx, ry, rz, tx, ty, tz : float
        Position [m] and tension vector [N] at the point.

    Returns
    -------
    tuple of 6 float
        dr/ds [-] and dT/ds [N/m].
    """
    tm = math.sqrt(tx * tx + ty * ty + tz * tz)
    den = max(tm, rp[P_TFLOOR])
    eps = point_strain(rp, ip, table, hist, e, dynamic, adt, tm)
    s1 = 1.0 + eps
    f1 = s1 / den
    if dynamic != 0:
        vx, vy, vz, ax, ay, az = newmark_va(hist, e, rx, ry, rz, adt, gam)
    else:
        vx = vy = vz = ax = ay = az = 0.0
    # unit tangent for the load decomposition (zero vector if T == 0: isotropic loads)
    if tm > 0.0:
        ex, ey, ez = tx / tm, ty / tm, tz / tm
    else:
        ex = ey = ez = 0.0
    ux, uy, uz, dux, duy, duz = point_fluid(env, hist, e, rx, ry, rz, t)[0]
    qx, qy, qz = ux - vx, uy - vy, uz - vz
    qt = qx * ex + qy * ey + qz * ez
    qnx, qny, qnz = qx - qt * ex, qy - qt * ey, qz - qt * ez
    qn = math.sqrt(qnx * qnx + qny * qny + qnz * qnz)
    dut = dux * ex + duy * ey + duz * ez
    at = ax * ex + ay * ey + az * ez
    a1, a2 = rp[P_A1] * qn, rp[P_A2] * abs(qt)
    a3n, a4n, a3t, a4t = rp[P_A3N], rp[P_A4N], rp[P_A3T], rp[P_A4T]
    ftan = a2 * qt + a3t * dut - a4t * at  # tangential part, along e
    fx = a1 * qnx + a3n * (dux - dut * ex) - a4n * (ax - at * ex) + ftan * ex
    fy = a1 * qny + a3n * (duy - dut * ey) - a4n * (ay - at * ey) + ftan * ey
    fz = a1 * qnz + a3n * (duz - dut * ez) - a4n * (az - at * ez) + ftan * ez
    m = rp[P_M]
    dtx = m * ax - s1 * fx
    dty = m * ay - s1 * fy
    dtz = m * az + rp[P_W] - s1 * fz
    if ip[I_BED] == BED_DISTRIBUTED:
        bx, by, bz = seabed_force(rp, rx, rz, vx, vy, vz, -1.0)
        dtx -= bx
        dty -= by
        dtz -= bz
    elif ip[I_BED] == BED_NODAL:
        sx, sz = nodal_support(rp, hist, e)
        dtx -= sx
        dtz -= sz
    return f1 * tx, f1 * ty, f1 * tz, dtx, dty, dtz
