"""Two-stage Gauss-Legendre collocation step in s (4th order, A-stable, symplectic) (kernel).

One substep of length h from node k maps :math:`\\mathbf y_k` to

.. math::

   \\mathbf K_i = \\mathbf f\\Big(s_k + c_i h,\\;
       \\mathbf y_k + h \\sum_j a_{ij} \\mathbf K_j\\Big),
   \\qquad \\mathbf y_{k+1} = \\mathbf y_k + \\tfrac h2 (\\mathbf K_1 + \\mathbf K_2),

:math:`c_{1,2} = \\tfrac12 \\mp \\tfrac{\\sqrt3}{6}`,
:math:`A = \\begin{pmatrix} 1/4 & 1/4 - \\sqrt3/6 \\\\ 1/4 + \\sqrt3/6 & 1/4 \\end{pmatrix}`,
:math:`b = (1/2, 1/2)` (Hairer, Norsett & Wanner, *Solving ODEs I*, sec. II.7; Butcher 1964).

**Why not RK4.** The thesis integrates with a fixed-step explicit scheme and the Newmark history
is stored at every stage point. Tried first here with classical RK4, this *is unstable in time*
at alpha = 1/2: the spatial discretization of a non-symplectic explicit scheme turns the
neutrally stable trapezoidal rule into one with growing modes (on the 250 m chain of MODEL.md,
dt = 0.1 s, the fairlead tension grew from 0.2 MN to 9 MN in 5 s with every step converged to
1e-8; alpha = 0.6 damped it away). Gauss-Legendre collocation is symplectic, the spatial
counterpart of the trapezoidal/midpoint rule in time, and keeps the discrete problem neutrally
stable; being A-stable it also stays bounded for stiff boundary layers (large
:math:`\\lambda h`), and it is superconvergent, order 4 at the nodes, like RK4 (statics match
Irvine to ~1e-8 at 41 points).

The stage equations (12 unknowns) are solved by a chord-Newton method with the stage Jacobians
:math:`\\mathbf J_i = \\partial \\mathbf f/\\partial \\mathbf y`, analytic
(:mod:`tetherdyn.cable.rhs_jacobian`; or, with :data:`ANALYTIC_JACOBIAN` off, by forward
differences, relative step :data:`FD_REL` of the column scale: the line length for positions,
the reference tension for tensions), refreshed every :data:`REFRESH` iterations, warm-started
from the substep's previous slopes, to :data:`INNER_TOL` (far below any outer tolerance). The
sensitivity of the
step follows from the implicit-function theorem with the same factorization:
:math:`(\\mathbf I - h[a_{ij}\\mathbf J_i])\\, \\partial \\mathbf K/\\partial \\mathbf y_k =
[\\mathbf J_1; \\mathbf J_2]` and :math:`\\partial\\mathbf y_{k+1}/\\partial\\mathbf y_k =
\\mathbf I + \\tfrac h2 (\\partial\\mathbf K_1 + \\partial\\mathbf K_2)/\\partial\\mathbf y_k`
-- the
thesis's homogeneous solutions of the discrete map.

Newmark history rows: stage i of substep k is evaluation point ``e = 2 k + i``.
"""

from __future__ import annotations

import math

from tetherdyn._jit import njit
from tetherdyn.cable.rhs import P_LREF, P_TREF, line_rhs
from tetherdyn.cable.rhs_jacobian import line_rhs_jacobian

SQ3_6 = math.sqrt(3.0) / 6.0
A11, A12, A21, A22 = 0.25, 0.25 - SQ3_6, 0.25 + SQ3_6, 0.25
#: Stage Jacobians from :mod:`tetherdyn.cable.rhs_jacobian` (True) or by forward differences.
ANALYTIC_JACOBIAN = True
#: Include the wave part of the fluid-velocity gradient in the analytic stage Jacobian of the
#: stage Newton (chord iterations converge either way; neglecting it saves three wave-field
#: evaluations per refresh) and of the step sensitivity (the shooting Newton's Jacobian).
WAVE_GRADIENT_NEWTON = False
WAVE_GRADIENT_SENS = True
#: Relative finite-difference step of the forward-difference stage Jacobians [-].
FD_REL = 1e-7
#: Inner Newton: iteration limit and tolerance on h |dK| / scale.
MAX_INNER = 30
INNER_TOL = 1e-13
#: Chord-Newton: refresh the stage Jacobian every this many iterations.
REFRESH = 4
#: Inner Newton: largest number of step halvings (globalization).
MAX_HALVE = 20


@njit
def _lu(m, piv, n):
    """In-place LU factorization with partial pivoting (row swaps recorded in piv)."""
    for k in range(n):
        p = k
        best = abs(m[k, k])
        for r in range(k + 1, n):
            if abs(m[r, k]) > best:
                best = abs(m[r, k])
                p = r
        if not (best > 0.0) or not math.isfinite(best):
            return False
        piv[k] = p
        if p != k:
            for c in range(n):
                tmp = m[k, c]
                m[k, c] = m[p, c]
                m[p, c] = tmp
        inv = 1.0 / m[k, k]
        for r in range(k + 1, n):
            f = m[r, k] * inv
            m[r, k] = f
            if f != 0.0:
                for c in range(k + 1, n):
                    m[r, c] -= f * m[k, c]
    return True


@njit
def _lu_solve(m, piv, b, col, n):
    """Solve with the factors of :func:`_lu` for column ``col`` of b, in place."""
    for k in range(n):
        p = piv[k]
        if p != k:
            tmp = b[k, col]
            b[k, col] = b[p, col]
            b[p, col] = tmp
    for k in range(n):
        acc = b[k, col]
        for q in range(k):
            acc -= m[k, q] * b[q, col]
        b[k, col] = acc
    for k in range(n - 1, -1, -1):
        acc = b[k, col]
        for q in range(k + 1, n):
            acc -= m[k, q] * b[q, col]
        b[k, col] = acc / m[k, k]


@njit
def _stage_values(y, kk, h, st):
    for c in range(6):
        st[0, c] = y[c] + h * (A11 * kk[c] + A12 * kk[6 + c])
        st[1, c] = y[c] + h * (A21 * kk[c] + A22 * kk[6 + c])


@njit
def stage_jacobian_fd(props, env, hist, k, dyn, adt, gam, t, st, jj, fst):
    """Forward-difference stage Jacobians of substep k into jj (12, 6) (reference for tests).

    Column steps :data:`FD_REL` times the line length (positions) or the reference tension
    (tensions); ``fst`` (2, 6) holds f at the stage values ``st`` (2, 6).
    """
    rp, ip, table = props.rp, props.ip, props.table
    lref, tref = rp[P_LREF], rp[P_TREF]
    for i in range(2):
        e = 2 * k + i
        for col in range(6):
            d = FD_REL * (lref if col < 3 else tref)
            q0, q1, q2, q3, q4, q5 = st[i, 0], st[i, 1], st[i, 2], st[i, 3], st[i, 4], st[i, 5]
            if col == 0:
                q0 += d
            elif col == 1:
                q1 += d
            elif col == 2:
                q2 += d
            elif col == 3:
                q3 += d
            elif col == 4:
                q4 += d
            else:
                q5 += d
            g0, g1, g2, g3, g4, g5 = line_rhs(rp, ip, table, env, hist, e, dyn, adt, gam, t,
                                              q0, q1, q2, q3, q4, q5)
            jj[6 * i + 0, col] = (g0 - fst[i, 0]) / d
            jj[6 * i + 1, col] = (g1 - fst[i, 1]) / d
            jj[6 * i + 2, col] = (g2 - fst[i, 2]) / d
            jj[6 * i + 3, col] = (g3 - fst[i, 3]) / d
            jj[6 * i + 4, col] = (g4 - fst[i, 4]) / d
            jj[6 * i + 5, col] = (g5 - fst[i, 5]) / d


@njit
def _stage_jacobian(props, env, hist, k, dyn, adt, gam, t, h, st, jj, mm, piv, fst, sens):
    """Stage Jacobians into jj (12, 6), then M = I - h [a_ij J_i] factorized in mm.

    Analytic (:func:`~tetherdyn.cable.rhs_jacobian.line_rhs_jacobian`) unless
    :data:`ANALYTIC_JACOBIAN` is False (then :func:`stage_jacobian_fd`); the wave part of the
    fluid-velocity gradient is included for the step sensitivity (``sens``) if
    :data:`WAVE_GRADIENT_SENS`, for the stage Newton if :data:`WAVE_GRADIENT_NEWTON`.
    """
    if ANALYTIC_JACOBIAN:
        rp, ip, table = props.rp, props.ip, props.table
        for i in range(2):
            line_rhs_jacobian(rp, ip, table, env, hist, 2 * k + i, dyn, adt, gam, t,
                              st[i, 0], st[i, 1], st[i, 2], st[i, 3], st[i, 4], st[i, 5],
                              jj, 6 * i, WAVE_GRADIENT_SENS if sens else WAVE_GRADIENT_NEWTON)
    else:
        stage_jacobian_fd(props, env, hist, k, dyn, adt, gam, t, st, jj, fst)
    for i in range(2):
        for j in range(2):
            if i == 0:
                aij = A11 if j == 0 else A12
            else:
                aij = A21 if j == 0 else A22
            for r in range(6):
                for c in range(6):
                    v = -h * aij * jj[6 * i + r, c]
                    if i == j and r == c:
                        v += 1.0
                    mm[6 * i + r, 6 * j + c] = v
    return _lu(mm, piv, 12)


@njit
def _stage_rhs(props, env, hist, k, dyn, adt, gam, t, st, fst):
    rp, ip, table = props.rp, props.ip, props.table
    for i in range(2):
        f0, f1, f2, f3, f4, f5 = line_rhs(rp, ip, table, env, hist, 2 * k + i, dyn, adt, gam, t,
                                          st[i, 0], st[i, 1], st[i, 2], st[i, 3], st[i, 4],
                                          st[i, 5])
        fst[i, 0], fst[i, 1], fst[i, 2] = f0, f1, f2
        fst[i, 3], fst[i, 4], fst[i, 5] = f3, f4, f5


@njit
def _residual(props, env, hist, k, dyn, adt, gam, t, y, kk, h, st, fst, bb):
    """Stage residual f(stages) - K into bb[:, 0]; returns its largest scaled entry (inf if not
    finite)."""
    rp = props.rp
    lref, tref = rp[P_LREF], rp[P_TREF]
    _stage_values(y, kk, h, st)
    _stage_rhs(props, env, hist, k, dyn, adt, gam, t, st, fst)
    res = 0.0
    for i in range(2):
        for c in range(6):
            r = fst[i, c] - kk[6 * i + c]
            bb[6 * i + c, 0] = r
            x = abs(r) * h / (lref if c < 3 else tref)
            if not (x <= 1e300):
                return math.inf
            if x > res:
                res = x
    return res


@njit
def _inner(props, env, hist, k, dyn, adt, gam, t, y, kk, cw, jac):
    """Globalized chord-Newton on the stage slopes kk (12,) of substep k.

    The factorized iteration matrix of each substep is kept (``cw.lu[k]``, ``cw.pivots[k]``) and
    reused by later sweeps; it is refreshed when missing, every :data:`REFRESH` iterations, and
    -- with ``jac`` -- at the solution, where dK/dy is left in cw.B[:, 1:7]. A warm start that
    already satisfies the stage equations costs two right-hand-side evaluations.

    Globalization: a step that does not decrease the largest scaled stage residual is taken
    back; with a reused (chord) matrix the matrix is first refreshed at the last accepted
    iterate, with a fresh one the step is halved (at most :data:`MAX_HALVE` times). Without
    this, a matrix kept from an earlier time level or a strongly nonlinear stage (low tension,
    large drag velocities after a snap) made the iteration diverge.
    """
    rp = props.rp
    bb, jj, st, fst, valid = cw.b, cw.j, cw.stages, cw.rhs, cw.lu_valid
    kold, dk = cw.last_slopes, cw.step
    mm = cw.lu[k]
    piv = cw.pivots[k]
    h = props.sub_s[k + 1] - props.sub_s[k]
    lref, tref = rp[P_LREF], rp[P_TREF]
    ok = False
    fresh = False
    lam = 1.0
    halvings = 0
    since = 0
    res_old = math.inf
    for _ in range(MAX_INNER + MAX_HALVE):
        res = _residual(props, env, hist, k, dyn, adt, gam, t, y, kk, h, st, fst, bb)
        if res <= INNER_TOL:
            ok = True
            break
        if not (res < res_old):
            if res_old == math.inf:
                valid[k] = 0
                return False
            # take the step back
            if not fresh:
                for r in range(12):
                    kk[r] = kold[r]
                res = _residual(props, env, hist, k, dyn, adt, gam, t, y, kk, h, st, fst, bb)
                valid[k] = 0
            else:
                halvings += 1
                if halvings > MAX_HALVE:
                    break
                lam *= 0.5
                for r in range(12):
                    kk[r] = kold[r] + lam * dk[r]
                continue
        # accepted iterate: new Newton (or chord) step from here
        res_old = res
        for r in range(12):
            kold[r] = kk[r]
        if valid[k] == 0 or since >= REFRESH:
            if not _stage_jacobian(props, env, hist, k, dyn, adt, gam, t, h, st, jj, mm, piv,
                                   fst, False):
                valid[k] = 0
                return False
            valid[k] = 1
            fresh = True
            since = 0
        else:
            fresh = False
        since += 1
        _lu_solve(mm, piv, bb, 0, 12)
        conv = 0.0
        for r in range(12):
            dk[r] = bb[r, 0]
            x = abs(bb[r, 0]) * h / (lref if (r % 6) < 3 else tref)
            if x > conv:
                conv = x
        if not (conv <= 1e300):
            valid[k] = 0
            return False
        lam = 1.0
        for r in range(12):
            kk[r] = kold[r] + dk[r]
        if conv <= INNER_TOL:
            ok = True
            break
    if not ok:
        res = _residual(props, env, hist, k, dyn, adt, gam, t, y, kk, h, st, fst, bb)
        if not (res <= 1e3 * INNER_TOL):
            valid[k] = 0
            return False
    if jac:
        _stage_values(y, kk, h, st)
        _stage_rhs(props, env, hist, k, dyn, adt, gam, t, st, fst)
        if not _stage_jacobian(props, env, hist, k, dyn, adt, gam, t, h, st, jj, mm, piv, fst,
                               True):
            valid[k] = 0
            return False
        valid[k] = 1
        for r in range(12):
            for c in range(6):
                bb[r, 1 + c] = jj[r, c]
        for c in range(6):
            _lu_solve(mm, piv, bb, 1 + c, 12)
    return True


@njit
def gauss_substep(props, env, hist, k, dyn, adt, gam, t, y, yout, cw, jac, dphi):
    """One collocation substep from y (6,) into yout (6,); with ``jac`` dy_out/dy into dphi.

    ``cw = (LU (S,12,12), B (12,7), J (12,6), stages (2,6), slopes (S,12), pivots (S,12),
    stage rhs (2,6), LU valid flags (S,), last slopes (12,), step (12,))``. Returns False if
    the stage equations could not be solved.
    """
    kk = cw.slopes[k]
    ok = _inner(props, env, hist, k, dyn, adt, gam, t, y, kk, cw, jac)
    if not ok:
        # restart from the explicit slopes at the node
        rp, ip, table = props.rp, props.ip, props.table
        f0, f1, f2, f3, f4, f5 = line_rhs(rp, ip, table, env, hist, 2 * k, dyn, adt, gam, t,
                                          y[0], y[1], y[2], y[3], y[4], y[5])
        for i in range(2):
            kk[6 * i + 0], kk[6 * i + 1], kk[6 * i + 2] = f0, f1, f2
            kk[6 * i + 3], kk[6 * i + 4], kk[6 * i + 5] = f3, f4, f5
        ok = _inner(props, env, hist, k, dyn, adt, gam, t, y, kk, cw, jac)
        if not ok:
            return False
    h = props.sub_s[k + 1] - props.sub_s[k]
    for c in range(6):
        yout[c] = y[c] + 0.5 * h * (kk[c] + kk[6 + c])
    if jac:
        bb = cw.b
        for r in range(6):
            for c in range(6):
                v = 0.5 * h * (bb[r, 1 + c] + bb[6 + r, 1 + c])
                if r == c:
                    v += 1.0
                dphi[r, c] = v
    return True


@njit
def stage_positions(props, k, y, kk):
    """Positions of the two stage points of substep k (for the Newmark history)."""
    h = props.sub_s[k + 1] - props.sub_s[k]
    p1x = y[0] + h * (A11 * kk[0] + A12 * kk[6])
    p1y = y[1] + h * (A11 * kk[1] + A12 * kk[7])
    p1z = y[2] + h * (A11 * kk[2] + A12 * kk[8])
    p2x = y[0] + h * (A21 * kk[0] + A22 * kk[6])
    p2y = y[1] + h * (A21 * kk[1] + A22 * kk[7])
    p2z = y[2] + h * (A21 * kk[2] + A22 * kk[8])
    return p1x, p1y, p1z, p2x, p2y, p2z


@njit
def stage_tensions(props, k, y, kk):
    """Tension magnitudes [N] at the two stage points of substep k (for the strain history of
    internal damping, :func:`tetherdyn.cable.rhs.commit_strain`)."""
    h = props.sub_s[k + 1] - props.sub_s[k]
    t1 = 0.0
    t2 = 0.0
    for c in range(3, 6):
        a = y[c] + h * (A11 * kk[c] + A12 * kk[6 + c])
        b = y[c] + h * (A21 * kk[c] + A22 * kk[6 + c])
        t1 += a * a
        t2 += b * b
    return math.sqrt(t1), math.sqrt(t2)
