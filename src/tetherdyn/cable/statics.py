"""Static equilibrium of one mooring line by the direct integration method.

The static problem is the time-step BVP of :mod:`tetherdyn.cable.shooting` with
:math:`\\mathbf v = \\mathbf a = 0` (thesis 2.9-2.10; waves switched off, the current kept):

.. math::

   \\frac{d\\mathbf r}{ds} = (1+\\varepsilon)\\,\\mathbf t, \\qquad
   \\frac{d\\mathbf T}{ds} = w\\,\\mathbf e_z - (1+\\varepsilon)\\,\\mathbf f_{drag}(\\mathbf u_c)
   - \\mathbf f_b,

with the seabed as an elastic foundation without damping or friction (frictionless statics, as
Irvine's C_B = 0). Three conditions at each end (position or force). Solved by multiple shooting
with a damped Newton method, started from Irvine's elastic catenary
(:func:`tetherdyn.cable.catenary.solve_catenary`, which handles seabed touchdown) or, with
``guess="straight"``, from a deliberately poor straight line with a uniform tension.

Layout refinement: the substep layout needs the growth rate
:math:`\\lambda = \\sqrt{k_b/T}` of the elastic foundation where the line rests on the seabed,
known only after solving. The solver therefore lays out from the guess, solves, re-derives the
layout from the solution and, if more substeps are needed, re-solves from the interpolated
solution (at most :data:`MAX_PASSES` passes). The layout's cost grows like
:math:`\\sqrt{k_b}`: every interval in contact gets :math:`\\lambda h / 2.5` substeps, and where
a slack line lies piled on the seabed (tension below the floor :math:`T_f`) :math:`\\lambda =
\\sqrt{k_b/T_f}` is large (a 100 m line with 40 m piled: about 8 000 substep nodes at
:math:`k_b` = 1e6 N/m/m, several seconds; 10 times more at 1e8).

Slack lines (H = 0). The closed form's slack regime (the line hangs vertically from the fairlead
and the rest is piled on the seabed at the anchor) is turned into a start guess consistent with
the solver's slack model (:func:`_slack_bed_part`); vertical and folded lines without seabed
(Irvine's H = 0 "vertical" limit) need no special treatment.

Stiff seabed. The stage Jacobians are forward differences with a position step of
``FD_REL`` (1e-7) times the position scale :math:`L_{ref}`; a step larger than the foundation's
static penetration :math:`w/k_b` straddles the contact kink and spoils the Jacobian (measured:
case B of validation-refs with :math:`k_b` = 1e8 N/m/m, penetration 1e-5 m against a 2.5e-5 m
step, stalled in the line search). The statics therefore lowers :math:`L_{ref}` so that the
step is at most :data:`LREF_PENETRATION` times :math:`w/k_b` (this changes only the scaling of
the Newton unknowns, not the equations).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from tetherdyn.cable.catenary import catenary_shape_3d, solve_catenary
from tetherdyn.cable.collocation import FD_REL
from tetherdyn.cable.ends import (
    End,
    ExternalEnd,
    FixedEnd,
    ForceEnd,
    SinusoidalMotion,
    TabulatedMotion,
)
from tetherdyn.cable.pack import (
    growth_rates,
    interval_stats,
    line_arrays,
    make_layout,
    pack,
    set_tension_scale,
)
from tetherdyn.cable.properties import LineType, Seabed
from tetherdyn.cable.results import LineStatics
from tetherdyn.cable.rhs import (
    BED_NODAL,
    H_SUP,
    I_BED,
    P_BEDDEPTH,
    P_EA,
    P_KBED,
    P_LREF,
    P_TANSLOPE,
    P_TFLOOR,
    P_W,
    new_history,
)
from tetherdyn.cable.shooting import (
    CONVERGED,
    flip_contact_modes,
    make_work,
    set_contact_modes,
    set_support,
    solve_bvp,
)
from tetherdyn.cable.state import LineProps
from tetherdyn.errors import InputError
from tetherdyn.waves.field import DEPTH, RHO, G, PackedEnv

__all__ = ["solve_line_statics"]

MAX_PASSES = 4
#: Active-set passes of the nodal seabed contact in statics (:func:`solve_on_layout`) [-].
MAX_CONTACT_PASSES = 12
#: ... settled when no state changes and the support moves by less than this fraction of the
#: weight per length [-] (a redistribution within tributary lengths: 1e-3 of it shifts the end
#: forces by far less than the solve's tolerance).
SUPPORT_TOL = 1e-3
#: Largest finite-difference step of the stage Jacobians in the positions, as a fraction of the
#: seabed foundation's penetration w/k under the line's weight [-] (see the module docstring).
LREF_PENETRATION = 0.1
#: Substeps of an output interval that holds a touchdown of the nodal seabed contact, and of its
#: neighbours, in a line's statics (:func:`touchdown_substeps`) [-].
TOUCHDOWN_SUBSTEPS = 16


def kernel_env(env: object) -> PackedEnv:
    """The packed environment of ``env`` (a :class:`PackedEnv`, its five arrays as a tuple, or
    an object with ``.kernel``: :class:`tetherdyn.waves.environment.Environment`)."""
    k = getattr(env, "kernel", env)
    if isinstance(k, PackedEnv):
        return k
    if isinstance(k, tuple) and len(k) == len(PackedEnv._fields):
        return PackedEnv(*k)
    raise InputError("env", env, "an Environment or a packed environment "
                     "(tetherdyn.waves.field.PackedEnv)")


def static_env(env: PackedEnv) -> PackedEnv:
    """Copy of the packed environment with the waves switched off (current kept)."""
    ipar = np.array(env.ipar, copy=True)
    ipar[0] = 0
    return env._replace(ipar=ipar)


def end_value(end: End, t: float) -> tuple[int, NDArray[np.float64]]:
    """(0, position) or (1, external force on the line end) of an end at time t."""
    if isinstance(end, ForceEnd):
        return 1, end.force_at(t)
    if isinstance(end, FixedEnd | SinusoidalMotion | TabulatedMotion | ExternalEnd):
        return 0, end.position_at(t)
    raise InputError("end", end, "a FixedEnd, SinusoidalMotion, TabulatedMotion, ForceEnd or "
                     "ExternalEnd")


def validate_line(
    line_type: LineType,
    length: float,
    env: PackedEnv,
    start: End,
    end: End,
    n_points: int,
    seabed: Seabed | None,
) -> None:
    """Checks shared by statics and dynamics (InputError naming the field)."""
    if not isinstance(line_type, LineType):
        raise InputError("line_type", line_type, "a LineType")
    if not (math.isfinite(float(length)) and float(length) > 0.0):
        raise InputError("length", length, "an unstretched length > 0 [m]")
    if not (isinstance(n_points, int | np.integer) and n_points >= 3):
        raise InputError("n_points", n_points, "an integer >= 3")
    if seabed is not None and not isinstance(seabed, Seabed):
        raise InputError("seabed", seabed, "a Seabed or None")
    depth = float(env.rpar[DEPTH])
    vals = []
    for name, e in (("start", start), ("end", end)):
        code, v = end_value(e, 0.0)
        vals.append((code, v))
        if code == 0:
            zb = (-depth if seabed is None else float(seabed.surface_z(v[0], depth)))
            if v[2] < zb - 1e-9 * max(1.0, abs(zb)):
                raise InputError(f"{name}.position", tuple(v),
                                 f"a point on or above the seabed (z >= {zb:.6g} m there)")
    if vals[0][0] == 1 and vals[1][0] == 1:
        raise InputError("start, end", (start, end), "at least one end with a prescribed "
                         "position (two force ends leave the line free to drift)")
    if vals[0][0] == 0 and vals[1][0] == 0:
        dist = float(np.linalg.norm(vals[1][1] - vals[0][1]))
        emax = line_type.law.max_strain
        if dist > length * (1.0 + emax):
            raise InputError("length", length, f"a length the ends {dist:.6g} m apart can be "
                             f"spanned with (distance <= L (1 + {emax:g}), the largest strain "
                             "the law allows)")


def _straight_guess(sub_s, p0, p1, length, rp):
    u = p1 - p0
    d = float(np.linalg.norm(u))
    u = u / d if d > 0 else np.array([0.0, 0.0, 1.0])
    t0 = max(rp[P_EA] * (d / length - 1.0), abs(rp[P_W]) * length, 1.0)
    y = np.zeros((sub_s.size, 6))
    y[:, 0:3] = p0 + np.outer(sub_s / length, p1 - p0)
    y[:, 3:6] = t0 * u
    return y


def _force_guess(sub_s, code0, v0, code1, v1, length, rp):
    """One end held, the other pulled by a known force: T from the weight, r integrated."""
    w = rp[P_W]
    y = np.zeros((sub_s.size, 6))
    ez = np.array([0.0, 0.0, 1.0])
    if code0 == 1:
        y[:, 3:6] = -v0 + w * np.outer(sub_s, ez)
    else:
        y[:, 3:6] = v1 - w * np.outer(length - sub_s, ez)
    tm = np.maximum(np.linalg.norm(y[:, 3:6], axis=1), rp[P_TFLOOR])
    drds = y[:, 3:6] / tm[:, None] * (1.0 + tm[:, None] / rp[P_EA])
    inc = np.zeros_like(drds)
    inc[1:] = 0.5 * (drds[1:] + drds[:-1]) * np.diff(sub_s)[:, None]
    r = np.cumsum(inc, axis=0)
    if code0 == 0:
        y[:, 0:3] = v0 + r
    else:
        y[:, 0:3] = v1 + r - r[-1]
    return y


def _slack_bed_part(pos, tv, s_c, sol, anchor, fair, rp, seabed_on):
    """Make the piled seabed part of a slack (H = 0) catenary guess consistent with the solver.

    The closed form leaves the part resting on the seabed with zero tension, spread straight
    from the anchor towards the fairlead. In the solver's slack model (:mod:`tetherdyn.cable.rhs`)
    a length element whose tension is below the floor T_f shrinks to |dr/ds| = T/T_f, so the
    spread x_F/L_B of the pile needs a horizontal tension T_f x_F/L_B there, and the elastic
    foundation holds the pile at the penetration p = w/k where it carries the weight. The part
    in the bed is set accordingly (in place); the hanging part is kept.
    """
    lb = sol.touchdown_length
    bed = s_c <= lb
    dx, dy = fair[0] - anchor[0], fair[1] - anchor[1]
    horiz = math.hypot(dx, dy)
    ex, ey = (dx / horiz, dy / horiz) if horiz > 0.0 else (1.0, 0.0)
    spread = min(sol.x_f / lb, 1.0)
    th = rp[P_TFLOOR] * spread
    tv[bed, 0] = ex * th
    tv[bed, 1] = ey * th
    tv[bed, 2] = 0.0
    if seabed_on and rp[P_KBED] > 0.0:
        pen = min(abs(rp[P_W]) / rp[P_KBED], 0.1 * lb)
        pos[bed, 2] = anchor[2] - pen * np.minimum(s_c[bed] / max(0.01 * lb, 1e-12), 1.0)


def _catenary_guess(sub_s, p0, p1, length, rp, seabed_on):
    w = rp[P_W]
    if w <= 0.0:
        return None
    if p0[2] <= p1[2]:
        anchor, fair, s_cat, sign = p0, p1, sub_s, 1.0
    else:
        anchor, fair, s_cat, sign = p1, p0, length - sub_s, -1.0
    x_f = math.hypot(fair[0] - anchor[0], fair[1] - anchor[1])
    z_f = fair[2] - anchor[2]
    on_bed = False
    if seabed_on:
        zb = -rp[P_BEDDEPTH] + rp[P_TANSLOPE] * anchor[0]
        on_bed = rp[P_TANSLOPE] == 0.0 and abs(anchor[2] - zb) <= 1e-6 * length
    try:
        sol = solve_catenary(length, w, rp[P_EA], x_f, z_f, seabed=on_bed)
    except InputError:
        return None
    if not sol.converged:
        return None
    s_c = np.clip(s_cat, 0.0, length)
    pos, tv = catenary_shape_3d(sol, s_c, anchor, fair)
    if sol.regime == "slack" and sol.touchdown_length > 0.0:
        _slack_bed_part(pos, tv, s_c, sol, anchor, fair, rp, seabed_on)
    y = np.empty((sub_s.size, 6))
    y[:, 0:3] = pos
    y[:, 3:6] = sign * tv
    if not np.all(np.isfinite(y)):
        return None
    return y


def initial_guess(
    sub_s: NDArray[np.float64],
    length: float,
    rp: NDArray[np.float64],
    code0: int,
    v0: NDArray[np.float64],
    code1: int,
    v1: NDArray[np.float64],
    seabed_on: bool,
    guess: str = "catenary",
) -> NDArray[np.float64]:
    """Start guess (S+1, 6) of the static solution at the substep nodes ``sub_s``."""
    if code0 == 1 or code1 == 1:
        return _force_guess(sub_s, code0, v0, code1, v1, length, rp)
    if guess == "catenary":
        y = _catenary_guess(sub_s, v0, v1, length, rp, seabed_on)
        if y is not None:
            return y
    return _straight_guess(sub_s, v0, v1, length, rp)


def solve_on_layout(
    props: LineProps,
    env_s: PackedEnv,
    ynode: NDArray[np.float64],
    code0: int,
    v0: NDArray[np.float64],
    code1: int,
    v1: NDArray[np.float64],
    tol: float,
    max_iter: int,
) -> tuple[NDArray[np.float64], int, int, float]:
    """Newton solve of the static BVP on a fixed layout from node guess ``ynode``.

    Returns ``(ynode_solution, status, iterations, residual)``.
    """
    from tetherdyn.cable.shooting import record_nodes

    seg = props.seg
    y = np.ascontiguousarray(ynode[seg].copy())
    if code0 == 0:
        y[0, 0:3] = v0
    else:
        y[0, 3:6] = -v0
    if code1 == 0:
        y[-1, 0:3] = v1
    else:
        y[-1, 3:6] = v1
    work = make_work(props)
    hist = new_history(3 * (props.sub_s.size - 1) + 1, memo=False)
    if props.ip[I_BED] == BED_NODAL:
        st, its, res = _solve_nodal(props, env_s, hist, ynode, y, work, code0, v0, code1, v1,
                                    tol, max_iter)
    else:
        st, its, res = solve_bvp(props, env_s, hist, 0, 1.0, 1.0, 0.0, int(code0), v0,
                                 int(code1), v1, y, work, tol, max_iter, 0.0, 0)
    out = np.zeros_like(ynode)
    record_nodes(props, env_s, hist, 0, 1.0, 1.0, 0.0, y, out, work, 0)
    return out, int(st), int(its), float(res)


def _solve_nodal(props, env_s, hist, ynode, y, work, code0, v0, code1, v1, tol, max_iter):
    """Static solve with the nodal seabed contact by a primal-dual active set: the nodes
    start in or out of contact as the guess ``ynode`` lies, the seabed supports the line
    between grounded nodes (:func:`tetherdyn.cable.shooting.set_support`), and after each
    converged solve the states are updated until consistent
    (:func:`tetherdyn.cable.shooting.flip_contact_modes`). If the states cycle, the
    unilateral law is solved at every node (mode 0) with the support of the last pass; if a
    pass fails, the unilateral law without support from the guess.
    Returns ``(status, iterations, residual)``."""
    y0 = y.copy()
    mode = work.contact_mode
    set_contact_modes(props, ynode, ynode, mode)
    set_support(props, hist, ynode, mode, 0)
    its = 0
    for _ in range(MAX_CONTACT_PASSES):
        st, it1, res = solve_bvp(props, env_s, hist, 0, 1.0, 1.0, 0.0, int(code0), v0,
                                 int(code1), v1, y, work, tol, max_iter, 0.0, 0)
        its += it1
        if st != CONVERGED:
            break
        changed = flip_contact_modes(props, env_s, hist, 0, 1.0, 1.0, 0.0, y, work)
        before = hist[:, H_SUP].copy()
        set_support(props, hist, work.node_scratch, mode, 0)
        moved = np.max(np.abs(hist[:, H_SUP] - before)) if before.size else 0.0
        if changed == 0 and moved <= SUPPORT_TOL * max(props.rp[P_W], 0.0):
            return st, its, res
    if st == CONVERGED:
        # the states cycle: the unilateral law at every node, with the support of the last pass
        y1 = y.copy()
        mode[:] = 0
        st, it1, res = solve_bvp(props, env_s, hist, 0, 1.0, 1.0, 0.0, int(code0), v0,
                                 int(code1), v1, y, work, tol, max_iter, 0.0, 0)
        its += it1
        if st == CONVERGED:
            return st, its, res
        y[:, :] = y1
    mode[:] = 0
    hist[:, :] = 0.0
    y[:, :] = y0
    st, it1, res = solve_bvp(props, env_s, hist, 0, 1.0, 1.0, 0.0, int(code0), v0, int(code1),
                             v1, y, work, tol, max_iter, 0.0, 0)
    return st, its + it1, res


def touchdown(props: LineProps, ynode: NDArray[np.float64], has_bed: bool) -> float:
    """First arc length where the clearance above the seabed changes sign [m] (nan if none)."""
    if not has_bed:
        return math.nan
    rp, sub_s = props.rp, props.sub_s
    clear = ynode[:, 2] - (-rp[P_BEDDEPTH] + rp[P_TANSLOPE] * ynode[:, 0])
    inside = clear <= 0.0
    idx = np.nonzero(inside[1:] != inside[:-1])[0]
    if idx.size == 0:
        return math.nan
    k = int(idx[0])
    c0, c1 = clear[k], clear[k + 1]
    f = c0 / (c0 - c1) if c0 != c1 else 0.5
    return float(sub_s[k] + f * (sub_s[k + 1] - sub_s[k]))


def touchdown_substeps(props: LineProps, ynode: NDArray[np.float64]) -> NDArray[np.int64]:
    """Fewest substeps per output interval for the statics of the nodal seabed contact:
    :data:`TOUCHDOWN_SUBSTEPS` in every interval whose substep nodes are partly in the seabed
    and partly above it (a touchdown) and in its neighbours, else 1.

    Why: the nodal contact places the touchdown at a substep node (docs/theory/cable.md
    section 13), an error first order in the substep length that is large where the grounded
    line is nearly slack (Irvine's case B: 1.8 % of H at 41 points with one substep an
    interval, 0.007 % with 8). Refining the touchdown's intervals alone costs a few dozen
    substeps; the dynamics keeps its own layout (:func:`tetherdyn.cable.simulate.prepare_line`
    solves its initial statics on it).
    """
    rp, outn = props.rp, props.outn
    pen = -rp[P_BEDDEPTH] + rp[P_TANSLOPE] * ynode[:, 0] - ynode[:, 2]
    n_int = outn.size - 1
    low = np.ones(n_int, dtype=np.int64)
    for i in range(n_int):
        inside = pen[outn[i]:outn[i + 1] + 1] > 0.0
        if inside.any() and not inside.all():
            low[max(i - 1, 0):i + 2] = TOUCHDOWN_SUBSTEPS
    return low


# lint budget: the layout loop takes the statics problem as the solver does
def _layout_passes(props, ip, table, env_s, ynode, n_sub, length, n_points, seabed, code0, v0,  # noqa: PLR0913
                   code1, v1, tol, max_iter, n_segments, status, refine_touchdown):
    """Solve / re-derive the layout / re-solve until the layout is stable (module docstring);
    with ``refine_touchdown`` and the nodal contact, the touchdown's intervals are refined
    (:func:`touchdown_substeps`)."""
    rp = props.rp
    total_it = 0
    res = math.inf
    for _ in range(MAX_PASSES):
        set_tension_scale(props.rp, max(float(np.max(np.linalg.norm(ynode[:, 3:6], axis=1))),
                                        abs(rp[P_W]) * length))
        tmin, contact = interval_stats(props, ynode, seabed, 1e-3 * length)
        nodal = seabed is not None and seabed.contact == "nodal"
        lam = growth_rates(props.rp, tmin, contact, None, 0.5, not nodal)
        lam_seg = growth_rates(props.rp, tmin, contact, None, 0.5)
        low = n_sub
        if refine_touchdown and nodal and status == CONVERGED:
            low = np.maximum(n_sub, touchdown_substeps(props, ynode))
        new_s, new_seg, new_outn, new_sub = make_layout(length, n_points, lam, n_segments,
                                                        min_substeps=low, lam_seg=lam_seg)
        if status == CONVERGED and np.array_equal(new_sub, n_sub):
            break
        if not np.array_equal(new_sub, n_sub) or status == -1:
            yi = np.column_stack([np.interp(new_s, props.sub_s, ynode[:, c]) for c in range(6)])
            props = pack(props.rp, ip, table, new_s, new_seg, new_outn)
            n_sub, ynode = new_sub, yi
        ynode, status, its, res = solve_on_layout(props, env_s, ynode, code0, v0, code1, v1,
                                                  tol, max_iter)
        total_it += its
        if status != CONVERGED:
            break
    return props, ynode, n_sub, status, total_it, res


def static_layout_solve(
    line_type: LineType,
    length: float,
    env: PackedEnv,
    code0: int,
    v0: NDArray[np.float64],
    code1: int,
    v1: NDArray[np.float64],
    n_points: int,
    seabed: Seabed | None,
    tol: float,
    max_iter: int,
    n_segments: int | None,
    guess: str,
    refine_touchdown: bool = True,
) -> tuple[LineProps, NDArray[np.float64], int, int, float]:
    """Statics with layout refinement; returns ``(props, ynode, status, iterations, residual)``.
    ``refine_touchdown``: refine the nodal contact's touchdown intervals
    (:func:`touchdown_substeps`; the dynamics' initial statics does not).

    On a stiff seabed the position scale ``rp[P_LREF]`` (Newton scaling and the finite-difference
    step of the stage Jacobians, :data:`tetherdyn.cable.collocation.FD_REL` times it) is reduced
    so that the difference step stays below :data:`LREF_PENETRATION` times the foundation's
    static penetration w/k (module docstring); the returned ``props`` carry the standard scale
    L again.
    """
    env_s = static_env(env)
    rho, g, depth = float(env.rpar[RHO]), float(env.rpar[G]), float(env.rpar[DEPTH])
    rp, ip, table = line_arrays(line_type, length, rho, g, depth, seabed, 0.0)
    if seabed is not None and rp[P_W] != 0.0:
        rp[P_LREF] = min(rp[P_LREF], LREF_PENETRATION * abs(rp[P_W]) / rp[P_KBED] / FD_REL)
    n_int = n_points - 1
    sub_s, seg, outn, n_sub = make_layout(length, n_points, np.zeros(n_int), n_segments)
    props0 = pack(rp, ip, table, sub_s, seg, outn)
    yg = initial_guess(sub_s, length, rp, code0, v0, code1, v1, seabed is not None, guess)
    props, ynode, _, status, total_it, res = _layout_passes(
        props0, ip, table, env_s, yg, n_sub, length, n_points, seabed, code0, v0, code1, v1,
        tol, max_iter, n_segments, -1, refine_touchdown)
    # hand back the standard position scale: callers (the dynamics) scale with it
    props.rp[P_LREF] = length
    return props, ynode, status, total_it, res


def solve_line_statics(
    line_type: LineType,
    length: float,
    env: object,
    start: End,
    end: End,
    n_points: int = 41,
    seabed: Seabed | None = None,
    tol: float = 1e-10,
    max_iter: int = 100,
    n_segments: int | None = None,
    guess: str = "catenary",
) -> LineStatics:
    """Static equilibrium of a mooring line (direct integration, multiple shooting).

    Solves thesis (2.9)-(2.10) with v = a = 0 (module docstring) between the end conditions at
    t = 0 (motion ends at their t = 0 position; force ends with their t = 0 force).

    Parameters
    ----------
    line_type : LineType
        Line properties.
    length : float
        Unstretched length L [m], > 0.
    env : PackedEnv or Environment
        Packed environment (:func:`tetherdyn.waves.field.empty_env`) or an object with
        ``.kernel``; waves are ignored, the current loads the line.
    start, end : End
        End conditions at s = 0 and s = L (:mod:`tetherdyn.cable.ends`); at least one positional.
    n_points : int, optional
        Output/integration points, >= 3 (thesis: 21-41); one collocation step per interval
        unless the seabed foundation needs substeps.
    seabed : Seabed or None, optional
        Seabed contact (elastic foundation); ``None``: no contact.
    tol : float, optional
        Scaled Newton tolerance on the change and on the residual [-].
    max_iter : int, optional
        Newton iteration limit per layout pass.
    n_segments : int or None, optional
        Number of shooting segments (1 = single shooting); default automatic.
    guess : {"catenary", "straight"}, optional
        Start guess: Irvine's elastic catenary (default) or a poor straight line.

    Returns
    -------
    LineStatics
        Shape, tensions, end forces [N] (+T(0) on the start attachment, -T(L) on the end one),
        touchdown arc length [m] and convergence information.

    Raises
    ------
    InputError
        Non-positive length, too few points, an end below the seabed, two force ends, or ends
        farther apart than the line can reach at the law's largest strain.
    """
    envk = kernel_env(env)
    validate_line(line_type, length, envk, start, end, n_points, seabed)
    if not (tol > 0.0 and math.isfinite(tol)):
        raise InputError("tol", tol, "a tolerance > 0")
    if not (isinstance(max_iter, int | np.integer) and max_iter >= 1):
        raise InputError("max_iter", max_iter, "an integer >= 1")
    if n_segments is not None and not (1 <= int(n_segments) <= n_points - 1):
        raise InputError("n_segments", n_segments, f"an integer in [1, {n_points - 1}] or None")
    if guess not in ("catenary", "straight"):
        raise InputError("guess", guess, "'catenary' or 'straight'")
    code0, v0 = end_value(start, 0.0)
    code1, v1 = end_value(end, 0.0)
    props, ynode, status, its, res = static_layout_solve(
        line_type, float(length), envk, code0, v0, code1, v1, int(n_points), seabed, tol,
        int(max_iter), n_segments, guess)
    return statics_result(props, ynode, status, its, res, seabed is not None)


def statics_result(props: LineProps, ynode: NDArray[np.float64], status: int, its: int, res: float,
                   has_bed: bool) -> LineStatics:
    """Package a node solution as :class:`LineStatics`."""
    sub_s, outn = props.sub_s, props.outn
    pos = ynode[outn, 0:3].copy()
    tv = ynode[outn, 3:6].copy()
    return LineStatics(
        s=sub_s[outn].copy(), position=pos, tension_vector=tv,
        tension=np.linalg.norm(tv, axis=1), touchdown_s=touchdown(props, ynode, has_bed),
        end_force_start=ynode[0, 3:6].copy(), end_force_end=-ynode[-1, 3:6].copy(),
        iterations=its, residual=res, converged=status == CONVERGED,
        node_s=sub_s.copy(), node_state=ynode.copy(),
    )
