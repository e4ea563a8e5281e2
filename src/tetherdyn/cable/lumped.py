"""Fallback time step of a line as an implicit lumped-mass chain of tension-only links (kernel).

The direct integration method integrates the cable ODE in arc length with the tangent
:math:`\\mathbf T/T`; where the tension falls to zero the tangent is undefined and the shooting
Newton fails (MODEL.md section 1: slack "must be detected and handled"). A chain whose touchdown
goes slack as the fairlead drops fast (the three-leg example at 38.6-40 s) is the case.
When a dynamic step fails, or a line stays slack after such a step
(:func:`tetherdyn.cable.step.line_step`), the same time step is taken instead on the same
substep nodes, with the same time scheme, loads and history, by a finite-difference
(lumped-mass) discretization in s that needs no tangent:

.. math::

   T_{k+1/2}\\,\\mathbf e_{k+1/2} - T_{k-1/2}\\,\\mathbf e_{k-1/2} = \\bar h_k\\,
   \\mathbf g(\\mathbf r_k), \\qquad
   \\mathbf e_{k+1/2} = \\frac{\\mathbf r_{k+1} - \\mathbf r_k}{l_{k+1/2}},
   \\quad l_{k+1/2} = |\\mathbf r_{k+1} - \\mathbf r_k|,

for every node k (:math:`\\bar h_k` the mean of the two adjacent substep lengths), with
:math:`\\mathbf g = d\\mathbf T/ds` of :func:`tetherdyn.cable.rhs.line_rhs` at the node: inertia
through the step's velocity and acceleration relations (thesis 2.15 or BDF2, from the node's own
history row), weight, Morison drag and added mass, seabed foundation and friction; their
tangential/normal split uses the chord of the node's neighbours. It is the discrete form of the
same equation (2.10) with (2.9) replaced by the links' constitutive law, second order in the
substep length. Each link is **slack or stretched by the law**, a complementarity

.. math::

   T \\ge 0, \\quad b = \\Big(1 + \\varepsilon(T) - \\frac{l}{h}\\Big)\\frac{EA_0}{T_{ref}} \\ge 0,
   \\quad T\\,b = 0,

written as :math:`\\phi(a, b) = a + b - \\sqrt{a^2 + b^2 + 2\\mu^2} = 0` with
:math:`a = T/T_{ref}` (the Fischer-Burmeister function, smoothed by :data:`MU_FB`;
:math:`\\varepsilon(T)` the line's strain law, :math:`EA_0` its slope at zero; with
internal damping BA the damped law of :func:`tetherdyn.cable.rhs.damped_strain`, linear in T,
with the mean strain predictor of the link's two stage points: the fallback keeps the
damping). Ends: a position
condition fixes the end node; a force condition balances the end half-link. The unknowns are the
node positions and the link tensions, ordered r_0, T_0, r_1, ..., r_S (half band width 6, solved
by :mod:`tetherdyn.cable.banded`); Newton's matrix is exact except for the loads' dependence on
the chord (left out of the matrix, not out of the residual), and each trial's tensions are
projected onto :math:`T \\ge 0` (a projected semismooth Newton; Fischer 1992,
*Optimization* 24, 269-284, https://doi.org/10.1080/02331939208843795; Facchinei & Pang 2003,
*Finite-Dimensional Variational Inequalities and Complementarity Problems*, Springer, ch. 9).
Why tensions as unknowns: solved for positions only, with the tension zero below zero strain,
the Newton stalled at the kink where stiff links (EA/h = 7e7 N/m on the example's chain) sit
at strains of 1e-6 (docs/theory/cable.md section 9).

On convergence the step is committed like a shooting step: node positions and tensions
(interior nodes: the mean of the two links; ends: the link's force less the end half-link's
load), the stage points' positions interpolated linearly between their substep's nodes, and the
history advanced by the scheme's relations. This is how peer codes treat slack lines (MoorDyn's
tension-only segments, peer-tools.md), applied here only to the steps the direct method cannot
take.
"""

from __future__ import annotations

import math

from tetherdyn._jit import njit
from tetherdyn.cable.banded import KL, W, band_solve
from tetherdyn.cable.collocation import SQ3_6
from tetherdyn.cable.rhs import (
    BED_NODAL,
    H_PE,
    I_BED,
    P_BA,
    P_EA,
    P_LREF,
    P_TFLOOR,
    P_TREF,
    commit_strain,
    last_damping_share,
    line_rhs,
    newmark_va,
    seabed_force,
)
from tetherdyn.cable.rhs_jacobian import line_rhs_jacobian, seabed_force_jacobian, strain_slope
from tetherdyn.cable.shooting import ARMIJO, MAX_HALVINGS, commit_row

#: Newton iteration limit of the lumped step.
LUMPED_MAX_ITER = 200
#: smoothing of the Fischer-Burmeister function [-] (keeps its derivative defined at a = b = 0):
#: at the solution a b = MU_FB^2, so a link exactly at its unstretched length carries at most
#: MU_FB T_ref
MU_FB = 1e-10
C1, C2 = 0.5 - SQ3_6, 0.5 + SQ3_6


@njit
def _links(r, tl, fseg, kseg):
    """Link force vectors fseg (S, 3) = T_k e_k [N] from the link tensions tl (S,) [N] and
    the links' geometric stiffness kseg (S, 3, 3) = T_k / l_k (I - e_k e_k^T) [N/m]."""
    for k in range(r.shape[0] - 1):
        dx, dy, dz = r[k + 1, 0] - r[k, 0], r[k + 1, 1] - r[k, 1], r[k + 1, 2] - r[k, 2]
        ln = math.sqrt(dx * dx + dy * dy + dz * dz)
        ex, ey, ez = (dx / ln, dy / ln, dz / ln) if ln > 0.0 else (0.0, 0.0, 0.0)
        t = tl[k]
        fseg[k, 0], fseg[k, 1], fseg[k, 2] = t * ex, t * ey, t * ez
        kg = t / ln if ln > 0.0 else 0.0
        e = (ex, ey, ez)
        for i in range(3):
            for j in range(3):
                kseg[k, i, j] = kg * ((1.0 if i == j else 0.0) - e[i] * e[j])


@njit
def _node_tension(fseg, r, k, floor, out):
    """Tension vector used for a node's loads: the magnitude of the mean of its links (at
    least the floor), along the chord of its neighbours. The chord, not the links' mean
    force, gives the direction so that the loads' tangential/normal decomposition stays
    continuous in the positions when links go slack (MoorDyn's node tangent likewise)."""
    ns = fseg.shape[0]
    lo, hi = max(k - 1, 0), min(k, ns - 1)
    mx = 0.5 * (fseg[lo, 0] + fseg[hi, 0])
    my = 0.5 * (fseg[lo, 1] + fseg[hi, 1])
    mz = 0.5 * (fseg[lo, 2] + fseg[hi, 2])
    tm = max(math.sqrt(mx * mx + my * my + mz * mz), floor)
    a, b = max(k - 1, 0), min(k + 1, ns)
    cx, cy, cz = r[b, 0] - r[a, 0], r[b, 1] - r[a, 1], r[b, 2] - r[a, 2]
    cl = math.sqrt(cx * cx + cy * cy + cz * cz)
    if cl > 0.0:
        out[0], out[1], out[2] = tm * cx / cl, tm * cy / cl, tm * cz / cl
    else:
        out[0], out[1], out[2] = mx, my, mz


@njit
def _link_strain(rp, ip, table, hist, adt, k, t):
    """Strain [-] of link k at tension ``t`` >= 0 [N] and its slope d eps/dT [1/N]: the law's,
    or with internal damping the damped law of :func:`tetherdyn.cable.rhs.damped_strain` with
    the mean strain predictor of the substep's two stage points (the link spans the substep)."""
    ba = rp[P_BA]
    if ba > 0.0:
        keff = rp[P_EA] + ba / adt
        pe = 0.5 * (hist[2 * k, H_PE] + hist[2 * k + 1, H_PE])
        return (t + ba * pe / adt) / keff, 1.0 / keff
    return strain_slope(rp, ip, table, t)


@njit
def _link_row(rp, ip, table, hist, adt, r, tl, k, h, ks, tref, smooth):
    """Complementarity residual of link k (``smooth``: Fischer-Burmeister, else min(a, b)) and
    its derivatives: (phi, dphi/dT T_ref, c, e_k) with dphi/dr_{k+1} = -c e_k = -dphi/dr_k."""
    dx, dy, dz = r[k + 1, 0] - r[k, 0], r[k + 1, 1] - r[k, 1], r[k + 1, 2] - r[k, 2]
    ln = math.sqrt(dx * dx + dy * dy + dz * dz)
    e = (dx / ln, dy / ln, dz / ln) if ln > 0.0 else (0.0, 0.0, 0.0)
    eps, deps = _link_strain(rp, ip, table, hist, adt, k, tl[k])  # tl >= 0: projected
    a = tl[k] / tref
    b = (1.0 + eps - ln / h) * ks
    if not smooth:
        # min(a, b): piecewise linear, exact on the current slack/taut pattern
        if a <= b:
            return a, 1.0, 0.0, e
        return b, deps * ks * tref, ks / h, e
    rho = math.sqrt(a * a + b * b + 2.0 * MU_FB * MU_FB)
    pa, pb = 1.0 - a / rho, 1.0 - b / rho
    return a + b - rho, pa + pb * deps * ks * tref, pb * ks / h, e


# lint budget: compiled kernel: arrays and scalars passed flat as the inner loop uses them
@njit
def _assemble(props, env, hist, adt, gam, t, bc0, v0, bc1, v1, r, tl, f, a, jac, lw,  # noqa: PLR0913
              smooth):
    """Scaled residual f (4 S + 3) and with ``jac`` the banded matrix a of the lumped step at
    node positions r (S+1, 3) and link tensions tl (S,); returns the merit 0.5 |f|^2 (inf if
    not finite; ``smooth``: the links' complementarity function, see :func:`_link_row`).
    Unknown (and row) order: r_0, T_0, r_1, T_1, ..., r_S; node rows are the
    force balance / T_ref, link rows the Fischer-Burmeister function; columns are scaled by
    l_ref (positions) and T_ref (tensions). ``lw`` is the lumped work tuple."""
    rp, ip, table, sub_s = props.rp, props.ip, props.table, props.sub_s
    fseg, kseg, g, gj = lw.link_force, lw.link_stiffness, lw.node_load, lw.load_jac
    tv, jout = lw.node_tension, lw.block
    ns = r.shape[0] - 1
    n = 4 * ns + 3
    lref, tref = rp[P_LREF], rp[P_TREF]
    floor = rp[P_TFLOOR]
    if jac:
        for i in range(n):
            for c in range(W):
                a[i, c] = 0.0
    _links(r, tl, fseg, kseg)
    e0 = 2 * ns
    nodal = ip[I_BED] == BED_NODAL
    for k in range(ns + 1):
        _node_tension(fseg, r, k, floor, tv)
        if jac:
            out = line_rhs_jacobian(rp, ip, table, env, hist, e0 + k, 1, adt, gam, t, r[k, 0],
                                    r[k, 1], r[k, 2], tv[0], tv[1], tv[2], jout, 0, False)
            for i in range(3):
                for j in range(3):
                    gj[k, i, j] = jout[3 + i, j]
        else:
            out = line_rhs(rp, ip, table, env, hist, e0 + k, 1, adt, gam, t, r[k, 0], r[k, 1],
                           r[k, 2], tv[0], tv[1], tv[2])
        g[k, 0], g[k, 1], g[k, 2] = out[3], out[4], out[5]
        if nodal:
            _nodal_bed(rp, hist, e0 + k, adt, gam, r, k, g, gj, jac)
    for k in range(ns + 1):
        hl = sub_s[k] - sub_s[k - 1] if k > 0 else 0.0
        hr = sub_s[k + 1] - sub_s[k] if k < ns else 0.0
        hb = 0.5 * (hl + hr)
        fixed = (k == 0 and bc0 == 0) or (k == ns and bc1 == 0)
        for i in range(3):
            row = 4 * k + i
            if fixed:
                val = v0[i] if k == 0 else v1[i]
                f[row] = (r[k, i] - val) / lref
                if jac:
                    a[row, KL] = 1.0
                continue
            acc = -hb * g[k, i]
            if k < ns:
                acc += fseg[k, i]
            else:
                acc += v1[i]  # F_{S-1/2} + (h/2) g = T(L) = v1
            if k > 0:
                acc -= fseg[k - 1, i]
            else:
                acc += v0[i]  # F_{1/2} - (h/2) g = T(0) = -v0
            f[row] = acc / tref
            if jac:
                _node_jacobian(a, row, k, i, ns, hb, kseg, gj, r, lref, tref)
    ks = 1.0 / (strain_slope(rp, ip, table, 0.0)[1] * tref)
    for k in range(ns):
        row = 4 * k + 3
        phi, dt, cr, e = _link_row(rp, ip, table, hist, adt, r, tl, k, sub_s[k + 1] - sub_s[k],
                                   ks, tref, smooth)
        f[row] = phi
        if jac:
            a[row, KL] = dt
            for j in range(3):
                a[row, 4 * k + j - row + KL] = cr * e[j] * lref
                a[row, 4 * (k + 1) + j - row + KL] = -cr * e[j] * lref
    acc = 0.0
    for i in range(n):
        acc += f[i] * f[i]
    if not math.isfinite(acc):
        return math.inf
    return 0.5 * acc


@njit
def _nodal_bed(rp, hist, e, adt, gam, r, k, g, gj, jac):
    """Add the seabed reaction of the nodal contact model to node k's load g[k] (and its
    derivative to gj[k]): the shooting step lumps it at the nodes
    (:func:`tetherdyn.cable.shooting.nodal_contact`), and here every load is lumped anyway."""
    vx, vy, vz = newmark_va(hist, e, r[k, 0], r[k, 1], r[k, 2], adt, gam)[:3]
    share = last_damping_share(rp, hist, e)
    if jac:
        bx, by, bz, dfb = seabed_force_jacobian(rp, True, adt, r[k, 0], r[k, 2], vx, vy, vz,
                                                share)
        for i in range(3):
            for j in range(3):
                gj[k, i, j] -= dfb[3 * i + j]
    else:
        bx, by, bz = seabed_force(rp, r[k, 0], r[k, 2], vx, vy, vz, share)
    g[k, 0] -= bx
    g[k, 1] -= by
    g[k, 2] -= bz


@njit
def _node_jacobian(a, row, k, i, ns, hb, kseg, gj, r, lref, tref):
    """Row ``row`` (node k, component i) of the lumped step's banded matrix."""
    for j in range(3):
        d = -hb * gj[k, i, j]
        if k < ns:
            d -= kseg[k, i, j]
            a[row, 4 * (k + 1) + j - row + KL] += kseg[k, i, j] * lref / tref
        if k > 0:
            d -= kseg[k - 1, i, j]
            a[row, 4 * (k - 1) + j - row + KL] += kseg[k - 1, i, j] * lref / tref
        a[row, 4 * k + j - row + KL] += d * lref / tref
    # d(T_k e_k)/dT_k = e_k, scaled by T_ref / T_ref
    if k < ns:
        a[row, 4 * k + 3 - row + KL] = _unit(r, k, i)
    if k > 0:
        a[row, 4 * k - 1 - row + KL] = -_unit(r, k - 1, i)


@njit
def _unit(r, k, i):
    """Component i of the unit vector of link k."""
    dx, dy, dz = r[k + 1, 0] - r[k, 0], r[k + 1, 1] - r[k, 1], r[k + 1, 2] - r[k, 2]
    ln = math.sqrt(dx * dx + dy * dy + dz * dz)
    return (dx, dy, dz)[i] / ln if ln > 0.0 else 0.0


@njit
def lumped_step(props, env, state, work, t, adt, gam, bc0, v0, bc1, v1, tol):
    """Take the step to t [s] as the lumped-mass chain (module docstring), from the extrapolated
    node positions and the last link tensions; on convergence commit it to ``state`` like a
    shooting step.

    The Newton is tried with the Fischer-Burmeister complementarity and, if it fails, again
    from the same start with min(a, b): the same equations, two globalizations. Neither wins
    on every step (docs/theory/cable.md section 9: on the three-leg example's slack steps
    min(a, b) took 20-41 iterations where Fischer-Burmeister took 31-63, but failed a step
    that Fischer-Burmeister took).

    The predictors of the step must already be in the history (``set_predictors``). Returns
    ``(converged, iterations, largest scaled residual)``; on failure the state is untouched.
    """
    ok, its, res = _newton(props, env, state, work, t, adt, gam, bc0, v0, bc1, v1, tol, True)
    if ok:
        return ok, its, res
    ok, its2, res = _newton(props, env, state, work, t, adt, gam, bc0, v0, bc1, v1, tol, False)
    return ok, its + its2, res


# lint budget: the projected Newton with its line search and fallbacks in one place
@njit
def _newton(props, env, state, work, t, adt, gam, bc0, v0, bc1, v1, tol, smooth):  # noqa: C901
    """The lumped step's projected Newton with the complementarity ``smooth``
    (:func:`_link_row`); commits on convergence."""
    hist, ynode, yprev, yseg = state.hist, state.ynode, state.yprev, state.y
    lw = work.lumped
    r, rt, f, ft, dz, a = lw.pos, lw.pos_trial, lw.resid, lw.resid_trial, lw.dz, lw.band
    piv, tl, tlt = lw.pivots, lw.link_tension, lw.link_tension_trial
    rp = props.rp
    lref, tref = rp[P_LREF], rp[P_TREF]
    ns = ynode.shape[0] - 1
    n = 4 * ns + 3
    for k in range(ns + 1):
        for c in range(3):
            r[k, c] = 2.0 * ynode[k, c] - yprev[k, c]
    for k in range(ns):
        tl[k] = 0.5 * (math.sqrt(ynode[k, 3] ** 2 + ynode[k, 4] ** 2 + ynode[k, 5] ** 2)
                       + math.sqrt(ynode[k + 1, 3] ** 2 + ynode[k + 1, 4] ** 2
                                   + ynode[k + 1, 5] ** 2))
    for c in range(3):
        if bc0 == 0:
            r[0, c] = v0[c]
        if bc1 == 0:
            r[ns, c] = v1[c]
    merit = _assemble(props, env, hist, adt, gam, t, bc0, v0, bc1, v1, r, tl, f, a, True, lw,
                      smooth)
    if not math.isfinite(merit):
        return False, 0, math.inf
    res = 0.0
    for i in range(n):
        res = max(res, abs(f[i]))
    done = False
    its = 0
    for it in range(1, LUMPED_MAX_ITER + 1):
        its = it
        for i in range(n):
            dz[i] = -f[i]
        if not band_solve(a, dz, n, piv):
            return False, it, math.inf
        change = 0.0
        for i in range(n):
            change = max(change, abs(dz[i]))
        lam = 1.0
        accepted = False
        mt = math.inf
        for _ in range(MAX_HALVINGS):
            for k in range(ns + 1):
                for c in range(3):
                    rt[k, c] = r[k, c] + lam * dz[4 * k + c] * lref
                if k < ns:
                    # projected onto T >= 0: a link cannot push (projected semismooth Newton)
                    tlt[k] = max(tl[k] + lam * dz[4 * k + 3] * tref, 0.0)
            mt = _assemble(props, env, hist, adt, gam, t, bc0, v0, bc1, v1, rt, tlt, ft, a,
                           False, lw, smooth)
            if mt <= (1.0 - 2.0 * ARMIJO * lam) * merit:
                accepted = True
                break
            lam *= 0.5
        if not accepted:
            # no decrease: converged if already at round-off level, else failed
            done = res <= tol
            break
        for k in range(ns + 1):
            for c in range(3):
                r[k, c] = rt[k, c]
            if k < ns:
                tl[k] = tlt[k]
        res = 0.0
        for i in range(n):
            res = max(res, abs(ft[i]))
        if lam * change <= tol and res <= tol:
            done = True
            break
        merit = _assemble(props, env, hist, adt, gam, t, bc0, v0, bc1, v1, r, tl, f, a, True,
                          lw, smooth)
        if not math.isfinite(merit):
            return False, it, math.inf
    if not done:
        return False, its, res
    for k in range(ns):
        tl[k] = max(tl[k], 0.0)
    _commit(props, env, hist, adt, gam, t, bc0, v0, bc1, v1, r, tl, ynode, yprev, yseg, work,
            lw)
    return True, its, res


# lint budget: compiled kernel: arrays and scalars passed flat as the inner loop uses them
@njit
def _commit(props, env, hist, adt, gam, t, bc0, v0, bc1, v1, r, tl, ynode, yprev, yseg, work,  # noqa: PLR0913
            lw):
    """Advance the state to the converged lumped step: nodes, stage points, history, guesses."""
    sub_s, seg, rp = props.sub_s, props.seg, props.rp
    fseg, g = lw.link_force, lw.node_load
    ns = ynode.shape[0] - 1
    _assemble(props, env, hist, adt, gam, t, bc0, v0, bc1, v1, r, tl, lw.resid, lw.band, False, lw,
              True)
    for k in range(ns + 1):
        for c in range(6):
            yprev[k, c] = ynode[k, c]
    for k in range(ns + 1):
        for c in range(3):
            ynode[k, c] = r[k, c]
            if k == 0:
                tk = fseg[0, c] - 0.5 * (sub_s[1] - sub_s[0]) * g[0, c]
            elif k == ns:
                tk = fseg[ns - 1, c] + 0.5 * (sub_s[ns] - sub_s[ns - 1]) * g[ns, c]
            else:
                tk = 0.5 * (fseg[k - 1, c] + fseg[k, c])
            ynode[k, 3 + c] = tk
    slopes = work.slopes
    for k in range(ns):
        h = sub_s[k + 1] - sub_s[k]
        p = (r[k, 0] + C1 * (r[k + 1, 0] - r[k, 0]), r[k, 1] + C1 * (r[k + 1, 1] - r[k, 1]),
             r[k, 2] + C1 * (r[k + 1, 2] - r[k, 2]))
        q = (r[k, 0] + C2 * (r[k + 1, 0] - r[k, 0]), r[k, 1] + C2 * (r[k + 1, 1] - r[k, 1]),
             r[k, 2] + C2 * (r[k + 1, 2] - r[k, 2]))
        commit_row(hist, 2 * k, p[0], p[1], p[2], adt, gam, 1)
        commit_row(hist, 2 * k + 1, q[0], q[1], q[2], adt, gam, 1)
        if rp[P_BA] > 0.0:
            commit_strain(rp, props.ip, props.table, hist, 2 * k, tl[k], adt, 1)
            commit_strain(rp, props.ip, props.table, hist, 2 * k + 1, tl[k], adt, 1)
        for c in range(6):
            sl = (ynode[k + 1, c] - ynode[k, c]) / h
            slopes[k, c] = sl
            slopes[k, 6 + c] = sl
    for k in range(ns + 1):
        commit_row(hist, 2 * ns + k, r[k, 0], r[k, 1], r[k, 2], adt, gam, 1)
        if rp[P_BA] > 0.0:
            tk = math.sqrt(ynode[k, 3] ** 2 + ynode[k, 4] ** 2 + ynode[k, 5] ** 2)
            commit_strain(rp, props.ip, props.table, hist, 2 * ns + k, tk, adt, 1)
    for j in range(yseg.shape[0]):
        for c in range(6):
            yseg[j, c] = ynode[seg[j], c]
    lw.flag[0] = 1.0


