"""Static floating equilibrium of a buoy and its initial (metacentric) stability.

Equilibrium: the buoy at rest in still water (or the environment's current, waves frozen at
t = 0) with constant tether forces at its attachment points. The heave balance

.. math:: \\rho g V(h) - M g + F_{T,z} = 0

is solved first for the upright buoy by Brent's method on the immersion h (the Archimedes
draft when there is no tether); then, if the tether forces have a moment, Newton's method on
``(z, roll, pitch)`` balances the vertical force and the two tilting moments of the full load
model (:func:`tetherdyn.buoy.loads.total_loads`). A free-floating buoy has no horizontal
restoring force: a horizontal residual is reported, not balanced.

Stability (small angles, hull alone; validation-refs section 3):

.. math:: GM = KB + BM - KG, \\qquad BM = I_{wp}/V, \\qquad C_{55} = \\rho g V\\, GM

with K the keel, B the centre of buoyancy, G the centre of gravity; GM <= 0 is reported
unstable (e.g. a spar with its centre of gravity above the metacentre).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.optimize import brentq

from tetherdyn.buoy.geometry import centre_of_buoyancy, waterplane_inertia, wetted_volume
from tetherdyn.buoy.loads import total_loads
from tetherdyn.buoy.params import R_KEEL, R_MASS, pack_buoy
from tetherdyn.errors import InputError
from tetherdyn.kinematics.euler_parameters import rotation_matrix
from tetherdyn.kinematics.orientation import quaternion_from_rotation_vector
from tetherdyn.waves.field import RHO, G


@dataclass
class Equilibrium:
    """Static equilibrium of a buoy (:func:`static_equilibrium`).

    Attributes
    ----------
    position : (3,) centre of gravity G [m]
    quaternion : (4,) Euler parameters of the orientation [-]
    draft : immersion h along the axis from the keel [m]
    converged : bool
    residual : (6,) remaining force [N] and moment about G [N m], global axes
    displaced_volume : V [m^3]
    kb, bm, kg, gm : keel-to-buoyancy, metacentric radius I_wp/V, keel-to-gravity and
        metacentric height [m] (upright hull)
    pitch_stiffness : rho g V GM [N m/rad]
    stable : bool, GM > 0 (GM = 0 to rounding, e.g. a sphere with G at its centre, is
        reported neutral, not stable)
    message : str
    """

    position: np.ndarray
    quaternion: np.ndarray
    draft: float
    converged: bool
    residual: np.ndarray
    displaced_volume: float
    kb: float
    bm: float
    kg: float
    gm: float
    pitch_stiffness: float
    stable: bool
    message: str
    iterations: int = 0
    warnings: list[str] = field(default_factory=list)


def _loads(bp, env, r, q, forces) -> np.ndarray:
    f, m = total_loads(bp, env, np.asarray(r, dtype=np.float64), rotation_matrix(q),
                       np.zeros(3), np.zeros(3), 0.0, forces)
    return np.r_[f, m]


def static_equilibrium(
    spec: Any,
    env: Any,
    tether_forces: np.ndarray | None = None,
    *,
    xtol: float = 1e-13,
    max_iter: int = 50,
) -> Equilibrium:
    """Floating equilibrium and metacentric stability of a buoy.

    Parameters
    ----------
    spec : BuoySpec
        The buoy.
    env : PackedEnv
        Packed environment (:mod:`tetherdyn.waves.field`) with density and gravity.
    tether_forces : array_like (n_points, 3), optional
        Constant forces on the buoy at its attachment points, global axes [N].
    xtol : float
        Tolerance on the draft [m] and on the Newton update (scaled by the buoy's size).
    max_iter : int
        Newton iterations for the tilted equilibrium.

    Returns
    -------
    Equilibrium
    """
    bp = pack_buoy(spec).bp
    rho, g = float(env.rpar[RHO]), float(env.rpar[G])
    n_att = bp.attach.shape[0]
    if tether_forces is None:
        forces = np.zeros((n_att, 3))
    else:
        forces = np.ascontiguousarray(tether_forces, dtype=np.float64).reshape(-1, 3)
        if forces.shape[0] != n_att:
            raise InputError("tether_forces", forces.shape,
                             f"one force per attachment point ({n_att}, 3) [N]")
    keel = float(bp.rpar[R_KEEL])
    mass = float(bp.rpar[R_MASS])
    hgt = float(spec.shape.height)
    q0 = np.array([1.0, 0.0, 0.0, 0.0])
    size = max(hgt, 2.0 * float(spec.shape.max_radius))

    def fz(h: float) -> float:
        return float(_loads(bp, env, [0.0, 0.0, -h - keel], q0, forces)[2])

    lo, hi = fz(0.0), fz(hgt)
    warnings: list[str] = []
    if lo > 0.0:
        return _result(spec, rho, g, keel, mass, 0.0, np.array([0.0, 0.0, -keel]), q0, False,
                       _loads(bp, env, [0.0, 0.0, -keel], q0, forces), 0,
                       "the buoy is lifted out of the water (net upward force at zero draft)",
                       warnings)
    if hi < 0.0:
        return _result(spec, rho, g, keel, mass, hgt, np.array([0.0, 0.0, -hgt - keel]), q0,
                       False, _loads(bp, env, [0.0, 0.0, -hgt - keel], q0, forces), 0,
                       "the buoy sinks (weight exceeds the buoyancy of the whole hull)", warnings)
    h = float(brentq(fz, 0.0, hgt, xtol=xtol * size, rtol=4 * np.finfo(float).eps, maxiter=200))
    r = np.array([0.0, 0.0, -h - keel])
    res = _loads(bp, env, r, q0, forces)
    it = 0
    scale_f = rho * g * max(wetted_volume(spec.shape, hgt), 1e-300)
    if np.any(forces) and max(abs(res[3]), abs(res[4])) > 1e-10 * scale_f * size:
        # tilted equilibrium: Newton on x = (z, rx, ry) for (Fz, Mx, My), FD Jacobian
        x = np.array([r[2], 0.0, 0.0])

        def resid(x: np.ndarray) -> np.ndarray:
            q = quaternion_from_rotation_vector([x[1], x[2], 0.0])
            return _loads(bp, env, [0.0, 0.0, x[0]], q, forces)

        ok = False
        for it in range(1, max_iter + 1):  # noqa: B007 - reported
            f6 = resid(x)
            f3 = f6[[2, 3, 4]]
            jac = np.empty((3, 3))
            for j, d in enumerate((1e-6 * size, 1e-6, 1e-6)):
                e = np.zeros(3)
                e[j] = d
                jac[:, j] = (resid(x + e)[[2, 3, 4]] - resid(x - e)[[2, 3, 4]]) / (2 * d)
            try:
                dx = np.linalg.solve(jac, -f3)
            except np.linalg.LinAlgError:
                break
            x = x + dx
            if abs(dx[0]) < xtol * size * 1e3 and max(abs(dx[1]), abs(dx[2])) < 1e-12:
                ok = True
                break
        q = quaternion_from_rotation_vector([x[1], x[2], 0.0])
        r = np.array([0.0, 0.0, x[0]])
        res = _loads(bp, env, r, q, forces)
        if not ok:
            return _result(spec, rho, g, keel, mass, h, r, q, False, res, it,
                           "tilted equilibrium did not converge", warnings)
        e_axis = rotation_matrix(q)[:, 2]
        h = float((0.0 - (r[2] + keel * e_axis[2])) / e_axis[2])  # axial immersion
    else:
        q = q0
    if math.hypot(res[0], res[1]) > 1e-9 * scale_f:
        warnings.append(
            "horizontal force not balanced: a free-floating buoy has no horizontal restoring"
        )
    return _result(spec, rho, g, keel, mass, h, r, q, True, res, it, "converged", warnings)


def _result(spec, rho, g, keel, mass, h, r, q, converged, res, it, message, warnings):
    shape = spec.shape
    vol = wetted_volume(shape, h)
    kb = centre_of_buoyancy(shape, h) if vol > 0.0 else 0.0
    bm = waterplane_inertia(shape, h) / vol if vol > 0.0 else 0.0
    kg = -keel
    gm = kb + bm - kg
    neutral = abs(gm) <= 1e-9 * max(shape.height, 2.0 * shape.max_radius)
    stable = bool(converged and gm > 0.0 and not neutral)
    if converged and neutral:
        message = f"{message}; NEUTRAL: metacentric height GM = 0 (metacentre at G)"
    elif converged and gm <= 0.0:
        message = (f"{message}; UNSTABLE: metacentric height GM = {gm:.6g} m <= 0 (centre of "
                   f"gravity {kg:.6g} m above the keel is above the metacentre "
                   f"{kb + bm:.6g} m): the upright buoy capsizes")
    return Equilibrium(
        position=np.asarray(r, dtype=np.float64), quaternion=np.asarray(q, dtype=np.float64),
        draft=float(h), converged=bool(converged), residual=np.asarray(res),
        displaced_volume=float(vol), kb=float(kb), bm=float(bm), kg=float(kg), gm=float(gm),
        pitch_stiffness=float(rho * g * vol * gm), stable=stable, message=message,
        iterations=int(it), warnings=warnings,
    )
