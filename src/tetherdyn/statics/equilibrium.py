"""Static equilibrium of a moored buoy: the buoy's 6 DOF with every leg's statics (MODEL.md 5).

Unknowns: the buoy pose ``x = (r_G, theta)`` (position [m] and a rotation-vector increment
[rad] applied to the start orientation, :math:`p = q(\\theta) \\otimes p_0`). Residual: the
net static load on the buoy (global axes, moments about G),

.. math::

   \\mathbf R(x) = \\mathbf F_{hydro+weight}(x) + \\sum_j -\\mathbf T_j(L_j; x)

where every leg j is solved statically (:func:`tetherdyn.cable.solve_line_statics`, waves off,
current kept) between its anchor and its attachment point at pose x. Newton's method with a
forward-difference Jacobian; the update is the minimum-norm least-squares solution, so a degree
of freedom without stiffness (the yaw of an axisymmetric buoy on legs through its axis, the
horizontal position of a free-floating buoy) keeps its start value instead of making the
system singular. The system and the unknowns are scaled by the buoy's buoyancy
:math:`\\rho g V_{hull}` and size.

Guards that fail fast instead of iterating for minutes: a buoy that sinks (net force down
fully submerged and no leg to hang from, :func:`check_floats`) is refused before the first
iteration; an iterate that takes the buoy below the seabed stops the solve.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from tetherdyn.buoy.geometry import wetted_volume
from tetherdyn.buoy.loads import total_loads
from tetherdyn.buoy.params import BuoyParams, pack_buoy
from tetherdyn.buoy.rigid_body import I_P, I_R, N_STATE
from tetherdyn.buoy.spec import BuoySpec
from tetherdyn.cable.ends import FixedEnd
from tetherdyn.cable.results import LineStatics
from tetherdyn.cable.statics import solve_line_statics, static_env
from tetherdyn.errors import ConvergenceError, InputError
from tetherdyn.kinematics.euler_parameters import multiply, rotation_matrix
from tetherdyn.kinematics.orientation import quaternion_from_rotation_vector
from tetherdyn.statics.protocols import MooredBuoy
from tetherdyn.waves.field import DEPTH, RHO, G, PackedEnv

__all__ = ["SystemEquilibrium", "check_floats", "solve_equilibrium"]


@dataclass
class SystemEquilibrium:
    """Static equilibrium of a buoy and all its legs.

    Attributes
    ----------
    position : (3,) centre of gravity G [m]
    quaternion : (4,) Euler parameters [-]
    buoy_state : (13,) the buoy state at rest (r, p, v = 0, omega' = 0), for
        :func:`tetherdyn.coupling.simulate_coupled` ``initial=``
    draft : axial immersion from the keel [m]
    legs : list of LineStatics, one per leg (anchor = start, buoy = end)
    fairlead_tension : (n_legs,) |T| at the buoy end of each leg [N]
    anchor_tension : (n_legs,) |T| at the anchor [N]
    residual : (6,) net force [N] and moment [N m] on the buoy at the solution
    converged : bool
    iterations : int
    message : str
    warnings : list of str
    """

    position: NDArray[np.float64]
    quaternion: NDArray[np.float64]
    buoy_state: NDArray[np.float64]
    draft: float
    legs: list[LineStatics]
    fairlead_tension: NDArray[np.float64]
    anchor_tension: NDArray[np.float64]
    residual: NDArray[np.float64]
    converged: bool
    iterations: int
    message: str
    warnings: list[str] = field(default_factory=list)


def _pose(x: NDArray[np.float64], p0: NDArray[np.float64]) -> tuple[NDArray, NDArray]:
    q = np.asarray(multiply(quaternion_from_rotation_vector(x[3:6]), p0))
    return x[0:3].copy(), q / np.linalg.norm(q)


def leg_statics(system: MooredBuoy, r: NDArray, q: NDArray, tol: float = 1e-10
                ) -> list[LineStatics]:
    """Statics of every leg of ``system`` for the buoy pose (r [m], q [-])."""
    from tetherdyn.cable.ends import ExternalEnd

    pts = system.attachment_global(r, q)
    out = []
    for i, lg in enumerate(system.legs):
        st = solve_line_statics(lg.line_type, lg.length, system.kernel_env, FixedEnd(lg.anchor),
                                ExternalEnd(pts[i]), n_points=int(lg.n_points),
                                seabed=system.seabed, tol=tol)
        if not st.converged:
            raise ConvergenceError(f"statics of leg {i} did not converge (residual "
                                   f"{st.residual:.3g}) for buoy position {r.tolist()}")
        out.append(st)
    return out


def net_load(system: MooredBuoy, bp: BuoyParams, env_s: PackedEnv, r: NDArray, q: NDArray
             ) -> tuple[NDArray[np.float64], list[LineStatics]]:
    """Net static load on the buoy (6,) [N, N m] and the legs' statics at pose (r, q)."""
    legs = leg_statics(system, r, q)
    forces = np.zeros((bp.attach.shape[0], 3))
    for lg, st in zip(system.legs, legs, strict=True):
        forces[lg.attachment] += st.end_force_end
    f, m = total_loads(bp, env_s, np.asarray(r, dtype=np.float64), rotation_matrix(q),
                       np.zeros(3), np.zeros(3), 0.0, forces)
    return np.r_[f, m], legs


def _seabed_z(system: MooredBuoy, env_s: PackedEnv, x: float) -> float:
    """Height of the seabed (or of the bottom z = -depth without a seabed) at x [m]."""
    depth = float(env_s.rpar[DEPTH])
    slope = 0.0 if system.seabed is None else float(system.seabed.slope)
    return -depth + x * math.tan(slope)


def check_floats(system: MooredBuoy, bp: BuoyParams, env_s: PackedEnv, r0: NDArray, p0: NDArray
                 ) -> None:
    """Refuse, at once, a buoy that sinks: no static equilibrium exists.

    The rule: the net vertical static force on the buoy fully submerged (G two hull sizes below
    the still-water level, at rest, the start orientation, every load but the legs' at t = 0:
    buoyancy, weight, concentrated loads, current drag) points down, and no leg can hold the
    buoy up: a leg holds it only when the buoy hanging below its anchor on the unstretched leg
    stays above the seabed (``z_anchor - L > z_seabed`` there). Newton's method would otherwise
    step the buoy down for every iteration, solving every leg's statics on the way.

    Raises
    ------
    tetherdyn.errors.InputError
        ``buoy.mass``, with the weight and the net force.
    """
    spec = system.buoy
    size = max(float(spec.shape.height), 2.0 * float(spec.shape.max_radius))
    deep = np.array([float(r0[0]), float(r0[1]), -2.0 * size])
    n_att = max(int(bp.attach.shape[0]), 1)
    f, _ = total_loads(bp, env_s, deep, rotation_matrix(p0), np.zeros(3), np.zeros(3), 0.0,
                       np.zeros((n_att, 3)))
    fz = float(f[2])
    if fz >= 0.0 or not math.isfinite(fz):
        return
    for lg in system.legs:
        a = np.asarray(lg.anchor, dtype=float)
        if a[2] - float(lg.length) > _seabed_z(system, env_s, float(a[0])):
            return
    g = float(env_s.rpar[G])
    raise InputError(
        "buoy.mass", float(spec.mass),
        f"a buoy that floats: fully submerged, its buoyancy and loads leave a net vertical "
        f"force of {fz:.6g} N (down; its weight is {float(spec.mass) * g:.6g} N) and no leg "
        "can hold it up (none has its anchor more than its length above the seabed): it sinks, "
        "and no static equilibrium exists")


def axial_draft(spec: BuoySpec, r: NDArray, q: NDArray) -> float:
    """Immersion of the keel below the still-water level along the body axis [m]."""
    e = rotation_matrix(q)[:, 2]
    zk = r[2] + spec.keel_z * e[2]
    return float(-zk / e[2]) if abs(e[2]) > 1e-12 else math.nan


def solve_equilibrium(
    system: MooredBuoy,
    *,
    tol: float = 1e-9,
    max_iter: int = 40,
    start: NDArray[np.float64] | None = None,
) -> SystemEquilibrium:
    """Static equilibrium of a buoy and all its legs (Newton on the buoy's 6 DOF).

    Parameters
    ----------
    system : MooredBuoy
        Buoy, legs, environment (waves ignored, current kept), seabed: a
        :class:`tetherdyn.coupling.CoupledSystem` (:class:`~tetherdyn.statics.protocols.
        MooredBuoy` names what is read).
    tol : float, optional
        Convergence tolerance on the scaled residual and on the scaled update [-].
    max_iter : int, optional
        Newton iterations.
    start : (13,) or (7,) array, optional
        Start pose (r, p, ...); default the BuoySpec's initial pose.

    Returns
    -------
    SystemEquilibrium
        Pose, draft, every leg's statics and the remaining residual; ``converged`` False (with
        a message) if Newton did not reach ``tol``.

    Raises
    ------
    tetherdyn.errors.InputError
        Before any iteration, when the buoy sinks (:func:`check_floats`).
    tetherdyn.errors.ConvergenceError
        When an iteration takes the centre of gravity more than a hull size below the seabed
        (no equilibrium is there), or a leg's statics does not converge.
    """
    env = system.kernel_env
    env_s = static_env(env)
    spec = system.buoy
    bp = pack_buoy(spec).bp
    rho, g = float(env.rpar[RHO]), float(env.rpar[G])
    size = max(float(spec.shape.height), 2.0 * float(spec.shape.max_radius))
    fsc = rho * g * max(wetted_volume(spec.shape, spec.shape.height), 1e-300)
    scale_f = np.array([fsc] * 3 + [fsc * size] * 3)
    scale_x = np.array([size] * 3 + [1.0] * 3)
    if start is None:
        r0 = np.asarray(spec.initial_position, dtype=np.float64)
        p0 = np.asarray(spec.initial_orientation, dtype=np.float64)
    else:
        s = np.asarray(start, dtype=np.float64).ravel()
        if s.size < 7:
            raise InputError("start", start, "a pose (r (3), p (4), ...)")
        r0, p0 = s[I_R:I_R + 3], s[I_P:I_P + 4]
    p0 = p0 / np.linalg.norm(p0)
    check_floats(system, bp, env_s, r0, p0)
    x = np.r_[r0, 0.0, 0.0, 0.0]
    res, legs = net_load(system, bp, env_s, *_pose(x, p0))
    converged = False
    it = 0
    for it in range(1, max_iter + 1):
        fr = res / scale_f
        jac = np.empty((6, 6))
        for j in range(6):
            dx = np.zeros(6)
            dx[j] = 1e-6 * scale_x[j]
            rj, _ = net_load(system, bp, env_s, *_pose(x + dx, p0))
            jac[:, j] = (rj - res) / scale_f / dx[j] * scale_x[j]
        step = np.linalg.lstsq(jac, -fr, rcond=1e-9)[0] * scale_x
        # damp large steps (a tenth of the buoy size, 0.2 rad)
        big = max(np.max(np.abs(step[0:3])) / (0.1 * size), np.max(np.abs(step[3:6])) / 0.2)
        if big > 1.0:
            step /= big
        # back-tracking on the scaled residual norm
        lam = 1.0
        r_old = float(np.linalg.norm(fr))
        for _ in range(20):
            res_t, legs_t = net_load(system, bp, env_s, *_pose(x + lam * step, p0))
            if np.linalg.norm(res_t / scale_f) <= r_old or lam < 1e-4:
                break
            lam *= 0.5
        x = x + lam * step
        res, legs = res_t, legs_t
        # fold the rotation increment into p0 to keep theta small
        r_cur, p_cur = _pose(x, p0)
        p0 = p_cur
        x = np.r_[r_cur, 0.0, 0.0, 0.0]
        zb = _seabed_z(system, env_s, float(r_cur[0]))
        if r_cur[2] < zb - size:
            raise ConvergenceError(
                f"the buoy sank below the seabed in the static solve (G at z = "
                f"{float(r_cur[2]):.6g} m after {it} iterations, the seabed at {zb:.6g} m): "
                "its legs do not hold it up; check its mass against its buoyancy and the legs' "
                "lengths")
        # only the DOFs with stiffness can be balanced (min-norm update leaves the others)
        bal = np.linalg.norm(jac, axis=0) > 1e-9
        rows = np.linalg.norm(jac, axis=1) > 1e-9
        if (np.max(np.abs(res[rows] / scale_f[rows]), initial=0.0) < tol
                and np.max(np.abs(lam * step[bal] / scale_x[bal]), initial=0.0) < 1e3 * tol):
            converged = True
            break
    r, q = x[0:3], p0
    y = np.zeros(N_STATE)
    y[I_R:I_R + 3] = r
    y[I_P:I_P + 4] = q
    warnings = []
    if np.max(np.abs(res / scale_f)) > 1e3 * tol:
        warnings.append("part of the load is not balanced (a degree of freedom without "
                        f"restoring stiffness): residual {res.tolist()}")
    return SystemEquilibrium(
        position=r.copy(), quaternion=q.copy(), buoy_state=y, draft=axial_draft(spec, r, q),
        legs=legs, fairlead_tension=np.array([np.linalg.norm(s.tension_vector[-1]) for s in legs]),
        anchor_tension=np.array([np.linalg.norm(s.tension_vector[0]) for s in legs]),
        residual=res, converged=converged, iterations=it,
        message="converged" if converged else f"not converged after {it} iterations",
        warnings=warnings)
