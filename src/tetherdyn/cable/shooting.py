"""Multiple shooting for the cable's two-point boundary-value problem (kernels).

At each time level (or in statics) the cable ODE :math:`\\mathbf y' = \\mathbf f(s, \\mathbf y)`,
:math:`\\mathbf y = (\\mathbf r, \\mathbf T) \\in \\mathbb R^6` (:mod:`tetherdyn.cable.rhs`) is a
nonlinear two-point BVP with three conditions at each end. The thesis solves it by single
shooting: guess the three unknown start values, integrate to the other end, correct by Newton with
the homogeneous solutions :math:`\\partial \\mathbf y(L)/\\partial \\mathbf T_0` (thesis
2.16-2.17). Single shooting amplifies errors by :math:`e^{\\lambda L}`; at small time steps the
linearized problem has modes :math:`\\lambda \\approx 1/(c\\,\\alpha\\Delta t)` and it fails
(MODEL.md, "beyond the thesis").

**Multiple shooting.** The substep nodes of the line are grouped into M segments with boundary
nodes :math:`s_0 = 0 < s_1 < \\dots < s_M = L`. The unknowns are
:math:`\\mathbf Y_j = \\mathbf y(s_j)`, j = 0..M (6(M+1) values), and the equations are

.. math::

   \\mathbf b_0(\\mathbf Y_0) = 0 \\;(3), \\qquad
   \\boldsymbol\\Phi_j(\\mathbf Y_j) - \\mathbf Y_{j+1} = 0 \\;(6, j = 0..M-1), \\qquad
   \\mathbf b_L(\\mathbf Y_M) = 0 \\;(3),

where :math:`\\boldsymbol\\Phi_j` is the fixed-step RK4 map over segment j. Single shooting is
M = 1. Newton's matrix is block bidiagonal with the segment Jacobians
:math:`\\mathbf G_j = \\partial\\boldsymbol\\Phi_j/\\partial\\mathbf Y_j` (the 6 homogeneous
solutions of the thesis, one per unknown) and :math:`-\\mathbf I`; ordered as above it is banded
with bandwidth 8 and solved by banded LU with row pivoting (:mod:`tetherdyn.cable.banded`), O(M).

The :math:`\\mathbf G_j` are forward differences of the discrete RK4 map, one extra integration
per column with perturbation :math:`\\delta_k = 10^{-7}` times the column's scale (the line length
for positions, the reference tension for tensions): this is exactly the derivative of the discrete
map (to ~1e-7 relative, plenty for Newton) including every dependence of the loads on the position
through the Newmark velocity and acceleration, drag, seabed contact and the strain law, which
hand-written variational equations would have to reproduce term by term.

**Scaling and globalization.** Unknowns and equations are scaled: positions by :math:`L_{ref}`
(the line length) and tensions by :math:`T_{ref}` (a reference tension, about the largest
expected). Newton steps are damped by a backtracking (Armijo) line search on the merit
:math:`\\phi = \\tfrac12 \\sum_i (F_i/\\sigma_i)^2` with the residuals scaled per kind; unscaled,
the tension rows dominate and the search stalls (MODEL.md). Convergence: the scaled Newton
change :math:`\\max_i |\\Delta Y_i|/\\sigma_i` and the scaled residual are both below ``tol``
(the thesis's "relative change", default 0.001 in dynamics).

Storage: ``props = (rp, ip, table, sub_s, seg, outn)`` (:mod:`tetherdyn.cable.pack`);
``work = (A, F, Ft, dz, Yt)`` from :func:`make_work`. Evaluation point e = 4 k + stage of
substep k (stages at s_k, s_k + h/2 (twice), s_k + h) carries the Newmark history ``hist[e]``;
``hist`` has 4 S + 1 rows, the last one for the terminal node (output velocities only).
"""

from __future__ import annotations

import math

import numpy as np

from tetherdyn._jit import njit
from tetherdyn.cable.banded import KL, W, band_solve
from tetherdyn.cable.rhs import I_NSEG, P_LREF, P_TREF, line_rhs, newmark_va

#: Relative finite-difference perturbation of the segment Jacobians [-].
FD_REL = 1e-7
#: Line-search: Armijo constant and maximum number of halvings.
ARMIJO = 1e-4
MAX_HALVINGS = 30

# status codes of solve_bvp
CONVERGED, MAX_ITER, LINE_SEARCH, SINGULAR, NON_FINITE = 0, 1, 2, 3, 4


def make_work(props: tuple) -> tuple:
    """Scratch arrays of the Newton solver for a packed line (allocated once per line)."""
    m = int(props[1][I_NSEG])
    n = 6 * (m + 1)
    return (np.zeros((n, W)), np.zeros(n), np.zeros(n), np.zeros(n), np.zeros((m + 1, 6)))


@njit
def rk4_substep(props, env, hist, k, dyn, adt, gam, t, y0, y1, y2, y3, y4, y5):
    """One classical RK4 step over substep k (stage histories hist[4k..4k+3])."""
    rp, ip, table, sub_s = props[0], props[1], props[2], props[3]
    h = sub_s[k + 1] - sub_s[k]
    hh = 0.5 * h
    e = 4 * k
    a0, a1, a2, a3, a4, a5 = line_rhs(rp, ip, table, env, hist, e, dyn, adt, gam, t,
                                      y0, y1, y2, y3, y4, y5)
    b0, b1, b2, b3, b4, b5 = line_rhs(rp, ip, table, env, hist, e + 1, dyn, adt, gam, t,
                                      y0 + hh * a0, y1 + hh * a1, y2 + hh * a2,
                                      y3 + hh * a3, y4 + hh * a4, y5 + hh * a5)
    c0, c1, c2, c3, c4, c5 = line_rhs(rp, ip, table, env, hist, e + 2, dyn, adt, gam, t,
                                      y0 + hh * b0, y1 + hh * b1, y2 + hh * b2,
                                      y3 + hh * b3, y4 + hh * b4, y5 + hh * b5)
    d0, d1, d2, d3, d4, d5 = line_rhs(rp, ip, table, env, hist, e + 3, dyn, adt, gam, t,
                                      y0 + h * c0, y1 + h * c1, y2 + h * c2,
                                      y3 + h * c3, y4 + h * c4, y5 + h * c5)
    h6 = h / 6.0
    return (y0 + h6 * (a0 + 2.0 * (b0 + c0) + d0), y1 + h6 * (a1 + 2.0 * (b1 + c1) + d1),
            y2 + h6 * (a2 + 2.0 * (b2 + c2) + d2), y3 + h6 * (a3 + 2.0 * (b3 + c3) + d3),
            y4 + h6 * (a4 + 2.0 * (b4 + c4) + d4), y5 + h6 * (a5 + 2.0 * (b5 + c5) + d5))


@njit
def shoot_segment(props, env, hist, j, dyn, adt, gam, t, y0, y1, y2, y3, y4, y5, rec, ynode):
    """RK4 map over segment j from y; with ``rec`` the substep nodes are written to ynode."""
    seg = props[4]
    for k in range(seg[j], seg[j + 1]):
        if rec:
            ynode[k, 0], ynode[k, 1], ynode[k, 2] = y0, y1, y2
            ynode[k, 3], ynode[k, 4], ynode[k, 5] = y3, y4, y5
        y0, y1, y2, y3, y4, y5 = rk4_substep(props, env, hist, k, dyn, adt, gam, t,
                                             y0, y1, y2, y3, y4, y5)
    return y0, y1, y2, y3, y4, y5


@njit
def assemble(props, env, hist, dyn, adt, gam, t, bc0, v0, bc1, v1, y, f, a, jac):
    """Scaled residual F (and with ``jac`` the banded Jacobian A) at unknowns y (M+1, 6).

    ``bc0``/``bc1``: 0 position [m] or 1 external force on the line end [N] with value v0/v1
    (start: T(0) = -F; end: T(L) = +F). Returns the merit 0.5 |F|^2 (inf if not finite).
    """
    rp = props[0]
    m = y.shape[0] - 1
    n = 6 * (m + 1)
    lref = rp[P_LREF]
    tref = rp[P_TREF]
    if jac:
        for i in range(n):
            for c in range(W):
                a[i, c] = 0.0
    # start boundary rows 0..2
    for i in range(3):
        if bc0 == 0:
            f[i] = (y[0, i] - v0[i]) / lref
            col = i
        else:
            f[i] = (y[0, 3 + i] + v0[i]) / tref
            col = 3 + i
        if jac:
            a[i, col - i + KL] = 1.0
    # end boundary rows n-3..n-1
    for i in range(3):
        r = n - 3 + i
        if bc1 == 0:
            f[r] = (y[m, i] - v1[i]) / lref
            col = 6 * m + i
        else:
            f[r] = (y[m, 3 + i] - v1[i]) / tref
            col = 6 * m + 3 + i
        if jac:
            a[r, col - r + KL] = 1.0
    dummy = y  # not recorded
    for j in range(m):
        p0, p1, p2, p3, p4, p5 = shoot_segment(props, env, hist, j, dyn, adt, gam, t,
                                               y[j, 0], y[j, 1], y[j, 2], y[j, 3], y[j, 4],
                                               y[j, 5], False, dummy)
        r0 = 3 + 6 * j
        f[r0 + 0] = (p0 - y[j + 1, 0]) / lref
        f[r0 + 1] = (p1 - y[j + 1, 1]) / lref
        f[r0 + 2] = (p2 - y[j + 1, 2]) / lref
        f[r0 + 3] = (p3 - y[j + 1, 3]) / tref
        f[r0 + 4] = (p4 - y[j + 1, 4]) / tref
        f[r0 + 5] = (p5 - y[j + 1, 5]) / tref
        if jac:
            for i in range(6):
                r = r0 + i
                col = 6 * (j + 1) + i
                a[r, col - r + KL] = -1.0
            for kcol in range(6):
                sc = lref if kcol < 3 else tref
                d = FD_REL * sc
                q0, q1, q2, q3, q4, q5 = y[j, 0], y[j, 1], y[j, 2], y[j, 3], y[j, 4], y[j, 5]
                if kcol == 0:
                    q0 += d
                elif kcol == 1:
                    q1 += d
                elif kcol == 2:
                    q2 += d
                elif kcol == 3:
                    q3 += d
                elif kcol == 4:
                    q4 += d
                else:
                    q5 += d
                g0, g1, g2, g3, g4, g5 = shoot_segment(props, env, hist, j, dyn, adt, gam, t,
                                                       q0, q1, q2, q3, q4, q5, False, dummy)
                # scaled column: dPhi_i/dY_k * sc_k / sc_i = (g_i - p_i)/d * sc/sc_i
                col = 6 * j + kcol
                a[r0 + 0, col - r0 + KL] = (g0 - p0) / d * sc / lref
                a[r0 + 1, col - r0 - 1 + KL] = (g1 - p1) / d * sc / lref
                a[r0 + 2, col - r0 - 2 + KL] = (g2 - p2) / d * sc / lref
                a[r0 + 3, col - r0 - 3 + KL] = (g3 - p3) / d * sc / tref
                a[r0 + 4, col - r0 - 4 + KL] = (g4 - p4) / d * sc / tref
                a[r0 + 5, col - r0 - 5 + KL] = (g5 - p5) / d * sc / tref
    acc = 0.0
    for i in range(n):
        acc += f[i] * f[i]
    if not math.isfinite(acc):
        return math.inf
    if jac:
        for i in range(n):
            for c in range(W):
                if not math.isfinite(a[i, c]):
                    return math.inf
    return 0.5 * acc


@njit
def _maxabs(v, n):
    m = 0.0
    for i in range(n):
        x = abs(v[i])
        if x > m:
            m = x
    return m


@njit
def solve_bvp(props, env, hist, dyn, adt, gam, t, bc0, v0, bc1, v1, y, work, tol, max_iter):
    """Damped Newton on the multiple-shooting system; ``y`` (M+1, 6) in: guess, out: solution.

    Returns ``(status, iterations, residual)``: status 0 converged, 1 iteration limit,
    2 line search failed, 3 singular matrix, 4 non-finite at the start guess; ``residual`` is the
    largest scaled residual. On failure ``y`` holds the best (lowest-merit) iterate, which is
    always finite unless status is 4.
    """
    a, f, ft, dz, yt = work[0], work[1], work[2], work[3], work[4]
    rp = props[0]
    m = y.shape[0] - 1
    n = 6 * (m + 1)
    lref = rp[P_LREF]
    tref = rp[P_TREF]
    merit = assemble(props, env, hist, dyn, adt, gam, t, bc0, v0, bc1, v1, y, f, a, True)
    if not math.isfinite(merit):
        return NON_FINITE, 0, math.inf
    res = _maxabs(f, n)
    for it in range(1, max_iter + 1):
        for i in range(n):
            dz[i] = -f[i]
        if not band_solve(a, dz, n):
            return SINGULAR, it, res
        change = _maxabs(dz, n)
        lam = 1.0
        accepted = False
        mt = math.inf
        for _ in range(MAX_HALVINGS):
            for j in range(m + 1):
                for c in range(6):
                    sc = lref if c < 3 else tref
                    yt[j, c] = y[j, c] + lam * dz[6 * j + c] * sc
            mt = assemble(props, env, hist, dyn, adt, gam, t, bc0, v0, bc1, v1, yt, ft, a,
                          False)
            if mt <= (1.0 - 2.0 * ARMIJO * lam) * merit:
                accepted = True
                break
            lam *= 0.5
        if not accepted:
            # no decrease: converged if already at round-off level, else failed
            if res <= tol:
                return CONVERGED, it, res
            return LINE_SEARCH, it, res
        for j in range(m + 1):
            for c in range(6):
                y[j, c] = yt[j, c]
        merit = mt
        res = _maxabs(ft, n)
        if lam * change <= tol and res <= tol:
            return CONVERGED, it, res
        if it < max_iter:
            merit = assemble(props, env, hist, dyn, adt, gam, t, bc0, v0, bc1, v1, y, f, a, True)
            if not math.isfinite(merit):
                return NON_FINITE, it, res
    return MAX_ITER, max_iter, res


@njit
def record_nodes(props, env, hist, dyn, adt, gam, t, y, ynode):
    """Write the solution at every substep node into ynode (S+1, 6) from the segment values y."""
    seg = props[4]
    m = y.shape[0] - 1
    for j in range(m):
        shoot_segment(props, env, hist, j, dyn, adt, gam, t, y[j, 0], y[j, 1], y[j, 2],
                      y[j, 3], y[j, 4], y[j, 5], True, ynode)
    last = seg[m]
    for c in range(6):
        ynode[last, c] = y[m, c]


@njit
def commit_history(props, env, hist, adt, gam, t, ynode):
    """Advance the Newmark history to the new time level at every RK4 evaluation point.

    The stage positions are recomputed from the node values exactly as the solver's RK4 saw
    them; v and a follow from the Newmark relations with the old history, which each stage then
    overwrites (each stage's history is read only by that stage).
    """
    rp, ip, table, sub_s = props[0], props[1], props[2], props[3]
    ns = sub_s.shape[0] - 1
    for k in range(ns):
        h = sub_s[k + 1] - sub_s[k]
        hh = 0.5 * h
        y0, y1, y2, y3, y4, y5 = (ynode[k, 0], ynode[k, 1], ynode[k, 2], ynode[k, 3],
                                  ynode[k, 4], ynode[k, 5])
        k0 = k1 = k2 = k3 = k4 = k5 = 0.0
        for st in range(4):
            e = 4 * k + st
            if st == 0:
                q0, q1, q2, q3, q4, q5 = y0, y1, y2, y3, y4, y5
            elif st == 3:
                q0, q1, q2, q3, q4, q5 = (y0 + h * k0, y1 + h * k1, y2 + h * k2, y3 + h * k3,
                                          y4 + h * k4, y5 + h * k5)
            else:
                q0, q1, q2, q3, q4, q5 = (y0 + hh * k0, y1 + hh * k1, y2 + hh * k2,
                                          y3 + hh * k3, y4 + hh * k4, y5 + hh * k5)
            if st < 3:
                k0, k1, k2, k3, k4, k5 = line_rhs(rp, ip, table, env, hist, e, 1, adt, gam, t,
                                                  q0, q1, q2, q3, q4, q5)
            vx, vy, vz, ax, ay, az = newmark_va(hist, e, q0, q1, q2, adt, gam)
            hist[e, 0], hist[e, 1], hist[e, 2] = q0, q1, q2
            hist[e, 3], hist[e, 4], hist[e, 5] = vx, vy, vz
            hist[e, 6], hist[e, 7], hist[e, 8] = ax, ay, az
    # extra row 4 S: the terminal node itself (for output velocities)
    e = 4 * ns
    vx, vy, vz, ax, ay, az = newmark_va(hist, e, ynode[ns, 0], ynode[ns, 1], ynode[ns, 2],
                                        adt, gam)
    hist[e, 0], hist[e, 1], hist[e, 2] = ynode[ns, 0], ynode[ns, 1], ynode[ns, 2]
    hist[e, 3], hist[e, 4], hist[e, 5] = vx, vy, vz
    hist[e, 6], hist[e, 7], hist[e, 8] = ax, ay, az


@njit
def init_history_static(props, env, ynode, hist):
    """History of a line at rest in the state ynode: stage positions, v = a = 0."""
    rp, ip, table, sub_s = props[0], props[1], props[2], props[3]
    ns = sub_s.shape[0] - 1
    for k in range(ns):
        h = sub_s[k + 1] - sub_s[k]
        hh = 0.5 * h
        y0, y1, y2, y3, y4, y5 = (ynode[k, 0], ynode[k, 1], ynode[k, 2], ynode[k, 3],
                                  ynode[k, 4], ynode[k, 5])
        k0 = k1 = k2 = k3 = k4 = k5 = 0.0
        for st in range(4):
            e = 4 * k + st
            if st == 0:
                q0, q1, q2, q3, q4, q5 = y0, y1, y2, y3, y4, y5
            elif st == 3:
                q0, q1, q2, q3, q4, q5 = (y0 + h * k0, y1 + h * k1, y2 + h * k2, y3 + h * k3,
                                          y4 + h * k4, y5 + h * k5)
            else:
                q0, q1, q2, q3, q4, q5 = (y0 + hh * k0, y1 + hh * k1, y2 + hh * k2,
                                          y3 + hh * k3, y4 + hh * k4, y5 + hh * k5)
            if st < 3:
                k0, k1, k2, k3, k4, k5 = line_rhs(rp, ip, table, env, hist, e, 0, 1.0, 1.0, 0.0,
                                                  q0, q1, q2, q3, q4, q5)
            hist[e, 0], hist[e, 1], hist[e, 2] = q0, q1, q2
            for c in range(3, 9):
                hist[e, c] = 0.0
    e = 4 * ns
    hist[e, 0], hist[e, 1], hist[e, 2] = ynode[ns, 0], ynode[ns, 1], ynode[ns, 2]
    for c in range(3, 9):
        hist[e, c] = 0.0
