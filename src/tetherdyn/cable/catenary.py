"""Irvine's elastic catenary: closed-form statics of a single line in still water.

A line of unstretched length :math:`L`, submerged weight :math:`w` per unit unstretched length
and axial stiffness :math:`EA` hangs between an anchor A at :math:`(0, 0)` and a fairlead F at
:math:`(x_F, z_F)` of its vertical plane. Two configurations are solved:

* **fully suspended** (no seabed contact, :math:`V_A = V_F - wL` may have either sign)

  .. math::

     x_F &= \\frac{H}{w}\\left[\\operatorname{asinh}\\frac{V_F}{H}
             - \\operatorname{asinh}\\frac{V_A}{H}\\right] + \\frac{HL}{EA} \\\\
     z_F &= \\frac{H}{w}\\left[\\sqrt{1+(V_F/H)^2} - \\sqrt{1+(V_A/H)^2}\\right]
             + \\frac{V_F L - wL^2/2}{EA}

* **resting on a flat seabed through the anchor**, with :math:`L_B = L - V_F/w` on the seabed and
  Coulomb seabed friction coefficient :math:`C_B`

  .. math::

     x_F &= L_B + \\frac{H}{w}\\operatorname{asinh}\\frac{V_F}{H} + \\frac{HL}{EA}
            + \\frac{C_B w}{2EA}\\left[-L_B^2 + \\left(L_B - \\frac{H}{C_B w}\\right)
              \\max\\left(L_B - \\frac{H}{C_B w}, 0\\right)\\right] \\\\
     z_F &= \\frac{H}{w}\\left[\\sqrt{1+(V_F/H)^2} - 1\\right] + \\frac{V_F^2}{2EAw}

  and the anchor tension is :math:`\\max(H - C_B w L_B, 0)`.

The unknowns :math:`(H, V_F)` are found by a damped 2-D Newton iteration with the analytic Jacobian
(Jonkman 2007, eqs. 4-5 to 4-8), started from the Peyrot & Goulois (1979) guess used by MAP++,
with a nested-bisection fallback (span is monotone in :math:`H`; at fixed :math:`H` the rise is
monotone in :math:`V_F`). The regime (suspended or touching down) is decided beforehand in closed
form from the line that touches down exactly at the anchor (:math:`V_F = wL`), so the iteration
never has to switch branches.

The module is a physics-layer building block: the direct-integration solver uses it as a start
guess and the tests use it as a reference. Everything is SI.

References
----------
.. [1] H. M. Irvine, *Cable Structures*, MIT Press, 1981 (Dover, 1992), ch. 2.
.. [2] J. M. Jonkman, "Dynamics modeling and loads analysis of an offshore floating wind turbine",
   NREL/TP-500-41958, 2007, sec. 4.2. https://doi.org/10.2172/921803
.. [3] A. H. Peyrot and A. M. Goulois, "Analysis of cable structures", *Computers & Structures*
   10 (1979) 805-813. https://doi.org/10.1016/0045-7949(79)90044-0
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tetherdyn._jit import njit
from tetherdyn.errors import InputError

__all__ = [
    "CatenarySolution",
    "catenary_shape",
    "catenary_shape_3d",
    "solve_catenary",
]

SUSPENDED = 0  #: regime code: no seabed contact
SEABED = 1  #: regime code: part of the line rests on the seabed through the anchor
SLACK = 2  #: regime code: H = 0, the line hangs vertically from the fairlead (rest piled)
VERTICAL = 3  #: regime code: x_F = 0 and no seabed, H = 0 (vertical, possibly folded)

_REGIME_NAMES = {SUSPENDED: "suspended", SEABED: "seabed", SLACK: "slack", VERTICAL: "vertical"}


# --------------------------------------------------------------------------------------------
# kernels (scalars only; valid as plain Python under NUMBA_DISABLE_JIT=1)
# --------------------------------------------------------------------------------------------


@njit
def _asinh_diff(a, b):
    """asinh(a) - asinh(b) without cancellation when a and b are close and of one sign."""
    sa = math.sqrt(1.0 + a * a)
    sb = math.sqrt(1.0 + b * b)
    if a * b > 0.0:
        d = (a - b) * (a + b) / (a * sb + b * sa)
    else:
        d = a * sb - b * sa
    return math.asinh(d)


@njit
def _residual(h, v, length, w, inv_ea, cb, mode, x_f, z_f):
    """Span and rise residuals and their Jacobian for regime ``mode``.

    Returns ``(rx, rz, dxdh, dxdv, dzdh, dzdv)`` [m, m, m/N ...].
    """
    if mode == SUSPENDED:
        va = v - w * length
        rf = math.sqrt(h * h + v * v)
        ra = math.sqrt(h * h + va * va)
        ash = _asinh_diff(v / h, va / h)
        x = h / w * ash + h * length * inv_ea
        z = length * (v + va) / (rf + ra) + (v * length - 0.5 * w * length * length) * inv_ea
        dxdh = ash / w - (v / rf - va / ra) / w + length * inv_ea
        dxdv = (h / rf - h / ra) / w
        dzdh = dxdv
        dzdv = (v / rf - va / ra) / w + length * inv_ea
        return x - x_f, z - z_f, dxdh, dxdv, dzdh, dzdv
    # SEABED
    lb = length - v / w
    rf = math.sqrt(h * h + v * v)
    ash = math.asinh(v / h)
    x = lb + h / w * ash + h * length * inv_ea
    dxdh = ash / w - v / (w * rf) + length * inv_ea
    dxdv = -1.0 / w + h / (w * rf)
    if cb > 0.0:
        a = lb - h / (cb * w)
        if a > 0.0:
            x += 0.5 * cb * w * inv_ea * (a * a - lb * lb)
            dxdh += -a * inv_ea
            dxdv += h / w * inv_ea
        else:
            x += -0.5 * cb * w * inv_ea * lb * lb
            dxdv += cb * lb * inv_ea
    z = v * v / (w * (rf + h)) + 0.5 * v * v / w * inv_ea
    dzdh = (h / rf - 1.0) / w
    dzdv = v / (w * rf) + v / w * inv_ea
    return x - x_f, z - z_f, dxdh, dxdv, dzdh, dzdv


@njit
def _rise_vertical(v, length, w, inv_ea):
    """Rise of a line with H = 0 and fairlead vertical tension v (limit of the suspended form)."""
    va = v - w * length
    return (abs(v) - abs(va)) / w + (v * length - 0.5 * w * length * length) * inv_ea


@njit
def _solve_vertical(length, w, inv_ea, z_f, tol):
    """V_F of an H = 0 line reaching rise z_f (bisection; the rise is monotone in V_F)."""
    lo = -w * length
    hi = 2.0 * w * length
    while _rise_vertical(lo, length, w, inv_ea) > z_f:
        lo = 2.0 * lo
    while _rise_vertical(hi, length, w, inv_ea) < z_f:
        hi = 2.0 * hi
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if _rise_vertical(mid, length, w, inv_ea) < z_f:
            lo = mid
        else:
            hi = mid
        if hi - lo <= tol * w * length:
            break
    return 0.5 * (lo + hi)


@njit
def _v_at_h(h, length, w, inv_ea, cb, mode, x_f, z_f, tol):
    """Solve the rise equation for V_F at fixed H (bisection, monotone in V_F)."""
    wl = w * length
    if mode == SEABED:
        lo = 0.0
        hi = wl
    else:
        lo = -wl
        hi = 2.0 * wl
        while _residual(h, lo, length, w, inv_ea, cb, mode, x_f, z_f)[1] > 0.0:
            lo = 2.0 * lo - wl
        while _residual(h, hi, length, w, inv_ea, cb, mode, x_f, z_f)[1] < 0.0:
            hi = 2.0 * hi + wl
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if _residual(h, mid, length, w, inv_ea, cb, mode, x_f, z_f)[1] < 0.0:
            lo = mid
        else:
            hi = mid
        if hi - lo <= tol * (abs(mid) + wl):
            break
    return 0.5 * (lo + hi)


@njit
def _bisect(length, w, inv_ea, cb, mode, x_f, z_f, h_lo, h_hi, tol):
    """Nested bisection fallback: outer on H (span monotone in H), inner on V_F.

    ``h_hi <= 0`` means no known upper bound (it is then found by doubling).
    """
    if h_hi <= 0.0:
        h_hi = max(2.0 * h_lo, w * length)
        for _ in range(200):
            v = _v_at_h(h_hi, length, w, inv_ea, cb, mode, x_f, z_f, tol)
            if _residual(h_hi, v, length, w, inv_ea, cb, mode, x_f, z_f)[0] > 0.0:
                break
            h_lo = h_hi
            h_hi = 4.0 * h_hi
    h_lo = max(h_lo, 1e-300)
    for _ in range(400):
        # geometric mean while the bracket spans decades, arithmetic mean afterwards
        if h_hi > 4.0 * h_lo:
            mid = math.sqrt(h_lo * h_hi)
        else:
            mid = 0.5 * (h_lo + h_hi)
        v = _v_at_h(mid, length, w, inv_ea, cb, mode, x_f, z_f, tol)
        if _residual(mid, v, length, w, inv_ea, cb, mode, x_f, z_f)[0] < 0.0:
            h_lo = mid
        else:
            h_hi = mid
        if h_hi - h_lo <= tol * h_hi:
            break
    h = 0.5 * (h_lo + h_hi)
    return h, _v_at_h(h, length, w, inv_ea, cb, mode, x_f, z_f, tol)


@njit
def _newton(h, v, length, w, inv_ea, cb, mode, x_f, z_f, h_max, tol, max_iter):
    """Damped Newton on (H, V_F): steps keep H in (0, h_max] and, on the seabed, 0 < V_F <= wL.

    Returns ``(H, V_F, converged, iterations, |residual|)``.
    """
    wl = w * length
    scale = max(length, math.hypot(x_f, z_f))
    rx, rz, a11, a12, a21, a22 = _residual(h, v, length, w, inv_ea, cb, mode, x_f, z_f)
    res = math.hypot(rx, rz)
    for it in range(1, max_iter + 1):
        det = a11 * a22 - a12 * a21
        if det == 0.0 or not math.isfinite(det):
            return h, v, False, it, res
        dh = -(a22 * rx - a12 * rz) / det
        dv = -(-a21 * rx + a11 * rz) / det
        t = 1.0
        accepted = False
        for _ in range(60):
            hn = h + t * dh
            vn = v + t * dv
            ok = hn > 0.0 and (h_max <= 0.0 or hn <= h_max)
            if mode == SEABED:
                ok = ok and vn > 0.0 and vn <= wl
            if ok:
                rxn, rzn, b11, b12, b21, b22 = _residual(hn, vn, length, w, inv_ea, cb, mode,
                                                         x_f, z_f)
                resn = math.hypot(rxn, rzn)
                if math.isfinite(resn) and resn < (1.0 - 1e-4 * t) * res + 1e-15 * scale:
                    accepted = True
                    break
            t *= 0.5
        if not accepted:
            return h, v, res <= tol * scale, it, res
        step = max(abs(hn - h) / hn, abs(vn - v) / (abs(vn) + wl))
        h, v, res = hn, vn, resn
        rx, rz, a11, a12, a21, a22 = rxn, rzn, b11, b12, b21, b22
        if res <= tol * scale or (step < 1e-15 and res <= 1e3 * tol * scale):
            return h, v, True, it, res
    return h, v, res <= tol * scale, max_iter, res


@njit
def solve_catenary_kernel(length, w, ea, x_f, z_f, cb, seabed, tol, max_iter):
    """Compiled core of :func:`solve_catenary` (inputs already validated).

    Returns ``(H [N], V_F [N], regime code, converged, iterations, residual [m])``.
    """
    inv_ea = 1.0 / ea
    wl = w * length
    # line that touches down exactly at the anchor (V_F = wL): H* in closed form from the rise
    c = z_f - 0.5 * w * length * length * inv_ea
    if not seabed:
        if x_f == 0.0:
            return 0.0, _solve_vertical(length, w, inv_ea, z_f, tol), VERTICAL, True, 0, 0.0
        mode = SUSPENDED
        h_lo, h_hi = 0.0, 0.0
    elif c >= length:
        # (nearly) vertical taut line: V_A > 0 for every H, never touches the seabed
        if x_f == 0.0:
            return 0.0, _solve_vertical(length, w, inv_ea, z_f, tol), VERTICAL, True, 0, 0.0
        mode = SUSPENDED
        h_lo, h_hi = 0.0, 0.0
    else:
        # slack limit H -> 0: vertical suspended length l_s, the rest lies (piled) on the seabed
        l_s = 2.0 * z_f / (1.0 + math.sqrt(1.0 + 2.0 * w * z_f * inv_ea))
        if x_f <= length - l_s:
            return 0.0, w * l_s, SLACK, True, 0, 0.0
        if z_f == 0.0:
            # stretched flat on the seabed (V_F = 0): span L + (1/EA) int T, T = max(H - C_B w
            # (L - s), 0), solved for H in closed form (linear, or quadratic when part is slack)
            h = (x_f - length) / (length * inv_ea) + 0.5 * cb * wl
            if cb > 0.0 and h < cb * wl:
                h = math.sqrt(2.0 * cb * w * (x_f - length) / inv_ea)
            return h, 0.0, SEABED, True, 0, 0.0
        if c <= 0.0:
            mode = SEABED
            h_lo, h_hi = 0.0, 0.0
        else:
            h_star = w * (length * length - c * c) / (2.0 * c)
            x_star = _residual(h_star, wl, length, w, inv_ea, cb, SUSPENDED, x_f, z_f)[0] + x_f
            if x_f >= x_star:
                mode = SUSPENDED
                h_lo, h_hi = h_star, 0.0
            else:
                mode = SEABED
                h_lo, h_hi = 0.0, h_star
    # Peyrot & Goulois (1979) initial guess, as in MAP++
    d2 = x_f * x_f + z_f * z_f
    if d2 >= length * length:
        lam = 0.2
    elif x_f * x_f == 0.0:
        # (nearly) vertical chord that reaches this branch (only at the taut/slack boundary):
        # the guess's limit x_F -> 0 (no division by zero)
        lam = 1e6
    else:
        lam = math.sqrt(3.0 * ((length * length - z_f * z_f) / (x_f * x_f) - 1.0))
    h0 = max(abs(0.5 * w * x_f / lam), 1e-6 * wl)
    v0 = 0.5 * w * (z_f / math.tanh(lam) + length)
    if d2 >= length * length:
        # taut: the guess ignores stretch; add the tension that the stretch needs
        stretch = math.sqrt(d2) / length - 1.0
        if stretch > 0.0 and inv_ea > 0.0:
            t_el = stretch / inv_ea
            h0 = max(h0, t_el * x_f / math.sqrt(d2))
            v0 = max(v0, t_el * z_f / math.sqrt(d2) + 0.5 * wl)
    if h_lo > 0.0:
        h0 = max(h0, 1.01 * h_lo)
    if h_hi > 0.0:
        h0 = min(h0, 0.99 * h_hi)
    if mode == SEABED:
        v0 = min(max(v0, 1e-3 * wl), 0.999 * wl)
    h, v, conv, it, res = _newton(h0, v0, length, w, inv_ea, cb, mode, x_f, z_f, h_hi, tol,
                                  max_iter)
    if not conv:
        hb, vb = _bisect(length, w, inv_ea, cb, mode, x_f, z_f, h_lo, h_hi, 1e-15)
        h, v, conv, it2, res = _newton(hb, vb, length, w, inv_ea, cb, mode, x_f, z_f, h_hi,
                                       tol, max_iter)
        it += it2 + 1000  # +1000 marks that the bisection fallback was used
    return h, v, mode, conv, it, res


# --------------------------------------------------------------------------------------------
# Python API
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class CatenarySolution:
    """Static equilibrium of one elastic catenary (all forces are magnitudes acting on the ends).

    Attributes
    ----------
    horizontal_tension : float
        H, horizontal tension in the suspended part and at the fairlead [N].
    vertical_tension_fairlead : float
        V_F, vertical force the line pulls the fairlead down with [N].
    vertical_tension_anchor : float
        V_A = V_F - w L for a suspended line (negative: the line leaves the anchor downward);
        0 when part of the line rests on the seabed [N].
    anchor_tension : float
        Tension at the anchor: sqrt(H^2 + V_A^2) suspended, max(H - C_B w L_B, 0) on the seabed [N].
    fairlead_tension : float
        sqrt(H^2 + V_F^2) [N].
    touchdown_length : float
        L_B, unstretched length resting on the seabed (0 when suspended) [m].
    regime : str
        ``"suspended"``, ``"seabed"``, ``"slack"`` (H = 0: the line hangs vertically from the
        fairlead and the rest is piled on the seabed at the anchor) or ``"vertical"``
        (x_F = 0 without seabed, H = 0).
    converged : bool
        Whether the residual fell below the tolerance.
    iterations : int
        Newton iterations (+1000 if the bisection fallback was needed).
    residual : float
        Euclidean norm of the span and rise residuals at the solution [m].
    length, weight, ea, cb, x_f, z_f : float
        The inputs [m, N/m, N, -, m, m].
    """

    horizontal_tension: float
    vertical_tension_fairlead: float
    vertical_tension_anchor: float
    anchor_tension: float
    fairlead_tension: float
    touchdown_length: float
    regime: str
    converged: bool
    iterations: int
    residual: float
    length: float
    weight: float
    ea: float
    cb: float
    x_f: float
    z_f: float


def _check_positive(field: str, value: float, allow_inf: bool = False) -> float:
    v = float(value)
    if not (v > 0.0) or (math.isinf(v) and not allow_inf) or math.isnan(v):
        allowed = "a positive number (inf allowed)" if allow_inf else "a positive finite number"
        raise InputError(field, value, allowed)
    return v


def solve_catenary(
    length: float,
    w: float,
    ea: float,
    x_f: float,
    z_f: float,
    cb: float = 0.0,
    seabed: bool = True,
    tol: float = 1e-12,
    max_iter: int = 100,
) -> CatenarySolution:
    """Solve Irvine's elastic catenary for the end forces of one line.

    Anchor at (0, 0), fairlead at (x_F, z_F) in the vertical plane of the line; with
    ``seabed=True`` a flat seabed passes through the anchor and the line may rest on it (the
    equations of the module docstring; Irvine 1981 ch. 2, Jonkman 2007 eqs. 4-1 to 4-4).

    Parameters
    ----------
    length : float
        Unstretched length L [m], > 0.
    w : float
        Submerged weight per unit unstretched length [N/m], > 0.
    ea : float
        Axial stiffness EA [N], > 0; ``inf`` for an inextensible line.
    x_f : float
        Horizontal distance from the anchor to the fairlead [m], >= 0.
    z_f : float
        Height of the fairlead above the anchor [m]; >= 0 when ``seabed`` is true.
    cb : float, optional
        Seabed (Coulomb) friction coefficient C_B [-], >= 0. Only used with ``seabed``.
    seabed : bool, optional
        Whether a flat seabed through the anchor supports the line (default) or the line hangs
        freely (it may then sag below the anchor).
    tol : float, optional
        Residual tolerance relative to max(L, |AF|) [-].
    max_iter : int, optional
        Newton iteration limit before the bisection fallback.

    Returns
    -------
    CatenarySolution
        H, V_F, V_A, anchor and fairlead tensions [N], touchdown length L_B [m], regime and
        convergence information.

    Raises
    ------
    InputError
        For a non-positive length, weight or stiffness, a negative span, a fairlead below a
        seabed anchor, a negative friction coefficient, or an inextensible line shorter than
        the anchor-fairlead distance.

    Notes
    -----
    The touchdown case assumes the anchor lies on the seabed and the seabed is horizontal and
    rigid. With friction, H is the fairlead (suspended-part) horizontal tension; the tension on
    the seabed falls linearly towards the anchor, ``T(s) = max(H - C_B w (L_B - s), 0)``.
    When the span is shorter than the line can lie (x_F <= L - l_s, with l_s the vertical
    suspended length) the solution is the slack limit H = 0.
    """
    length = _check_positive("length", length)
    w = _check_positive("w", w)
    ea = _check_positive("ea", ea, allow_inf=True)
    x_f = float(x_f)
    z_f = float(z_f)
    cb = float(cb)
    if not (math.isfinite(x_f) and x_f >= 0.0):
        raise InputError("x_f", x_f, "a finite horizontal distance >= 0 [m]")
    if not math.isfinite(z_f):
        raise InputError("z_f", z_f, "a finite height [m]")
    if seabed and z_f < 0.0:
        raise InputError("z_f", z_f, "a height >= 0 [m]: the fairlead cannot be below a seabed "
                         "anchor (use seabed=False for a free-hanging line)")
    if not (math.isfinite(cb) and cb >= 0.0):
        raise InputError("cb", cb, "a finite seabed friction coefficient >= 0")
    if math.isinf(ea) and math.hypot(x_f, z_f) >= length:
        raise InputError("x_f, z_f", (x_f, z_f), f"an anchor-fairlead distance < length = "
                         f"{length} m for an inextensible line (ea = inf)")
    if not (tol > 0.0 and max_iter >= 1):
        raise InputError("tol, max_iter", (tol, max_iter), "tol > 0 and max_iter >= 1")
    h, v, mode, conv, it, res = solve_catenary_kernel(length, w, ea, x_f, z_f, cb,
                                                      bool(seabed), tol, int(max_iter))
    mode = int(mode)
    if mode in (SEABED, SLACK):
        lb = length - v / w
        va = 0.0
        t_anchor = max(h - cb * w * lb, 0.0)
    else:
        lb = 0.0
        va = v - w * length
        t_anchor = math.hypot(h, va)
    return CatenarySolution(
        horizontal_tension=float(h), vertical_tension_fairlead=float(v),
        vertical_tension_anchor=float(va), anchor_tension=float(t_anchor),
        fairlead_tension=float(math.hypot(h, v)), touchdown_length=float(lb),
        regime=_REGIME_NAMES[mode], converged=bool(conv), iterations=int(it),
        residual=float(res), length=length, weight=w, ea=ea, cb=cb, x_f=x_f, z_f=z_f,
    )


def catenary_shape(
    sol: CatenarySolution, s: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Position and tension along the line at unstretched arc lengths ``s`` from the anchor.

    Suspended part (s measured from the anchor, or from the touchdown point with V_A = 0):

    .. math::

       x(s) &= \\frac{H}{w}\\left[\\operatorname{asinh}\\frac{V_A + ws}{H}
               - \\operatorname{asinh}\\frac{V_A}{H}\\right] + \\frac{Hs}{EA} \\\\
       z(s) &= \\frac{H}{w}\\left[\\sqrt{1 + \\left(\\frac{V_A + ws}{H}\\right)^2}
               - \\sqrt{1 + \\left(\\frac{V_A}{H}\\right)^2}\\right]
               + \\frac{V_A s + ws^2/2}{EA} \\\\
       T(s) &= \\sqrt{H^2 + (V_A + ws)^2}

    On the seabed (s <= L_B): z = 0, T(s) = max(H - C_B w (L_B - s), 0) and
    x(s) = s + (1/EA) int_0^s T ds' (Irvine 1981 ch. 2; Jonkman 2007 eqs. 4-9 to 4-12).

    Parameters
    ----------
    sol : CatenarySolution
        Result of :func:`solve_catenary`.
    s : array_like
        Unstretched arc lengths from the anchor, 0 <= s <= L [m].

    Returns
    -------
    x, z, T : ndarray
        Horizontal distance from the anchor [m], height above the anchor [m], tension [N].

    Notes
    -----
    In the ``"slack"`` regime the seabed part is drawn straight from the anchor to below the
    fairlead although it is really piled up (its unstretched length exceeds that distance).
    """
    s_arr = np.atleast_1d(np.asarray(s, dtype=np.float64))
    if np.any(s_arr < 0.0) or np.any(s_arr > sol.length * (1.0 + 1e-12)) or np.any(
        ~np.isfinite(s_arr)
    ):
        raise InputError("s", s, f"arc lengths in [0, {sol.length}] [m]")
    h = sol.horizontal_tension
    w = sol.weight
    inv_ea = 1.0 / sol.ea
    cb = sol.cb
    lb = sol.touchdown_length
    if sol.regime in ("suspended", "vertical"):
        va = sol.vertical_tension_anchor
        s_susp = s_arr
        x0 = np.zeros_like(s_arr)
        on_bed = np.zeros(s_arr.shape, dtype=bool)
    else:
        va = 0.0
        on_bed = s_arr <= lb
        s_susp = np.maximum(s_arr - lb, 0.0)
        # stretch of the laid part: (1/EA) int_0^min(s, L_B) T ds', T = max(H + C_B w (s'-L_B), 0)
        sb = np.minimum(s_arr, lb)
        if cb > 0.0 and h > 0.0:
            s0 = max(lb - h / (cb * w), 0.0)
            se = np.maximum(sb, s0)
            integral = h * (se - s0) + 0.5 * cb * w * ((se - lb) ** 2 - (s0 - lb) ** 2)
        else:
            integral = h * sb
        if sol.regime == "slack" and lb > 0.0:
            x0 = sb * (sol.x_f / lb)
        else:
            x0 = sb + integral * inv_ea
    v = va + w * s_susp
    if h > 0.0:
        ash = np.arcsinh(v / h) - math.asinh(va / h)
        x = x0 + h / w * ash + h * s_susp * inv_ea
        z = (np.hypot(h, v) - math.hypot(h, va)) / w + (va * s_susp + 0.5 * w * s_susp**2) * inv_ea
        t = np.hypot(h, v)
    else:
        x = x0.copy()
        z = (np.abs(v) - abs(va)) / w + (va * s_susp + 0.5 * w * s_susp**2) * inv_ea
        t = np.abs(v)
    if sol.regime not in ("suspended", "vertical"):
        if cb > 0.0:
            t = np.where(on_bed, np.maximum(h - cb * w * (lb - s_arr), 0.0), t)
        else:
            t = np.where(on_bed, h, t)
        z = np.where(on_bed, 0.0, z)
    return x, z, t


def catenary_shape_3d(
    sol: CatenarySolution, s: ArrayLike, anchor: ArrayLike, fairlead: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Positions and tension vectors along a catenary placed between two points in 3-D.

    The vertical plane through ``anchor`` and ``fairlead`` holds the line (z up); ``sol`` must
    have been solved for x_F = horizontal distance and z_F = height difference of the points.

    Parameters
    ----------
    sol : CatenarySolution
        Result of :func:`solve_catenary`.
    s : array_like
        Unstretched arc lengths from the anchor [m], shape (n,).
    anchor, fairlead : array_like
        End positions [m], shape (3,).

    Returns
    -------
    position : ndarray
        Node positions [m], shape (n, 3).
    tension_vector : ndarray
        Tension vectors T = T t [N], shape (n, 3), along the tangent pointing from the anchor
        towards the fairlead (on the seabed: horizontal; in the ``"vertical"`` regime ±z).
    """
    a = np.asarray(anchor, dtype=np.float64).reshape(3)
    f = np.asarray(fairlead, dtype=np.float64).reshape(3)
    dx, dy = f[0] - a[0], f[1] - a[1]
    horiz = math.hypot(dx, dy)
    ex, ey = (dx / horiz, dy / horiz) if horiz > 0.0 else (1.0, 0.0)
    x, z, t = catenary_shape(sol, s)
    s_arr = np.atleast_1d(np.asarray(s, dtype=np.float64))
    pos = np.empty((x.size, 3))
    pos[:, 0] = a[0] + ex * x
    pos[:, 1] = a[1] + ey * x
    pos[:, 2] = a[2] + z
    # tangent components: horizontal H, vertical V(s) = V_A + w (s - L_B)^+ (0 on the seabed)
    h = sol.horizontal_tension
    if sol.regime in ("suspended", "vertical"):
        vz = sol.vertical_tension_anchor + sol.weight * s_arr
    else:
        vz = sol.weight * np.maximum(s_arr - sol.touchdown_length, 0.0)
    th = np.full(t.shape, h)
    if sol.regime not in ("suspended", "vertical"):
        th = np.where(s_arr <= sol.touchdown_length, t, th)
    tvec = np.empty((x.size, 3))
    tvec[:, 0] = ex * th
    tvec[:, 1] = ey * th
    tvec[:, 2] = vz if h > 0.0 else np.sign(vz) * t
    return pos, tvec
