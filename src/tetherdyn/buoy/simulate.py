"""Python API of a buoy-alone simulation with prescribed tether forces: :func:`simulate_buoy`.

The whole time loop runs compiled (:func:`tetherdyn.buoy.time_loop.run_buoy`); this module
validates inputs, packs the body and the tether-force table, and unpacks the result into a
:class:`BuoyRun` with orientation outputs (rotation vector, Tait-Bryan angles) and diagnostics.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tetherdyn.buoy import time_loop as tl
from tetherdyn.buoy.params import BuoyParams
from tetherdyn.buoy.rigid_body import I_P, I_R, I_V, I_W, N_STATE
from tetherdyn.errors import InputError
from tetherdyn.integrate.schemes import scheme_code
from tetherdyn.kinematics.orientation import rotation_vectors_into, tait_bryan_into

TetherForces = (
    Callable[[float], np.ndarray] | tuple[np.ndarray, np.ndarray] | None
)


@dataclass(frozen=True)
class RigidBodyProperties:
    """A rigid body without hydrodynamics (load models FREE or LINEAR of the time loop).

    Parameters
    ----------
    mass : float
        Mass M [kg].
    inertia : array_like (3, 3) or (3,)
        Inertia tensor about G in body axes [kg m^2] (a 3-vector means its diagonal).
    added_mass : array_like (6, 6), optional
        Constant added-mass matrix about G in body axes [kg, kg m, kg m^2].
    stiffness, damping : array_like (6, 6), optional
        Linear spring and damper about ``reference`` acting on ``(r, rotation vector)`` and
        ``(v, omega)`` in global axes [N/m, N, N m/rad ...; N s/m ...]. Either makes the load
        model LINEAR.
    reference : array_like (6,), optional
        Reference pose ``(r [m], rotation vector [rad])`` of the spring.
    attachment_points : array_like (n, 3), optional
        Body-frame offsets from G of the points where tether forces act [m].
    """

    mass: float
    inertia: Any
    added_mass: Any = None
    stiffness: Any = None
    damping: Any = None
    reference: Any = None
    attachment_points: Any = field(default=None)

    def packed(self) -> tuple[int, np.ndarray, np.ndarray]:
        """(load-model code, body array float64[N_BODY], attachment points (n, 3))."""
        if not (np.isfinite(self.mass) and self.mass > 0.0):
            raise InputError("body.mass", self.mass, "a finite mass > 0 [kg]")
        inertia = np.asarray(self.inertia, dtype=np.float64)
        if inertia.shape == (3,):
            inertia = np.diag(inertia)
        if inertia.shape != (3, 3) or not np.allclose(inertia, inertia.T):
            raise InputError("body.inertia", self.inertia, "a symmetric 3x3 tensor or 3 moments")
        if np.any(np.linalg.eigvalsh(inertia) <= 0.0):
            raise InputError("body.inertia", self.inertia, "positive definite [kg m^2]")
        body = np.zeros(tl.N_BODY)
        body[tl.B_MASS] = self.mass
        body[tl.B_INERTIA : tl.B_INERTIA + 9] = inertia.ravel()
        for name, off in (("added_mass", tl.B_ADDED), ("stiffness", tl.B_K), ("damping", tl.B_C)):
            val = getattr(self, name)
            if val is not None:
                m = np.asarray(val, dtype=np.float64)
                if m.shape != (6, 6):
                    raise InputError(f"body.{name}", val, "a 6x6 matrix")
                body[off : off + 36] = m.ravel()
        if self.reference is not None:
            body[tl.B_X0 : tl.B_X0 + 6] = np.asarray(self.reference, dtype=np.float64)
        mode = tl.LINEAR if (self.stiffness is not None or self.damping is not None) else tl.FREE
        pts = np.zeros((0, 3))
        if self.attachment_points is not None:
            pts = np.ascontiguousarray(self.attachment_points, dtype=np.float64).reshape(-1, 3)
        return mode, body, pts


@dataclass
class BuoyRun:
    """Result of :func:`simulate_buoy` (all arrays over output times, global axes unless noted).

    Attributes
    ----------
    time : (n,) [s]
    position : (n, 3) centre of gravity G [m]
    quaternion : (n, 4) Euler parameters (e0, e1, e2, e3) [-]
    velocity : (n, 3) of G [m/s]
    omega_body : (n, 3) angular velocity in body axes [rad/s]
    omega : (n, 3) angular velocity in global axes [rad/s]
    acceleration : (n, 3) of G [m/s^2]
    angular_acceleration_body : (n, 3) in body axes [rad/s^2]
    rotation_vector : (n, 3) n phi: roll, pitch, yaw in the thesis's sense (3.9-3.10) [rad]
    tait_bryan : (n, 3) roll, pitch, yaw with A = Rz(yaw) Ry(pitch) Rx(roll) [rad]
    corrector_iterations : (n-1,) corrector passes per output step (summed over sub-steps) [-]
    norm_drift : (n-1,) largest |p| - 1 before renormalization in each output step [-]
    n_unconverged : steps accepted with the corrector unconverged [-]
    status : 0 ok, 1 non-finite state, 2 singular mass matrix
    message : str
    """

    time: np.ndarray
    position: np.ndarray
    quaternion: np.ndarray
    velocity: np.ndarray
    omega_body: np.ndarray
    omega: np.ndarray
    acceleration: np.ndarray
    angular_acceleration_body: np.ndarray
    rotation_vector: np.ndarray
    tait_bryan: np.ndarray
    corrector_iterations: np.ndarray
    norm_drift: np.ndarray
    n_unconverged: int
    status: int
    message: str
    events: list[tuple[float, str]] = field(default_factory=list)

    @property
    def success(self) -> bool:
        """True if the run reached its end with finite values."""
        return self.status == tl.OK


def _force_table(
    tether_forces: TetherForces, n_points: int, t0: float, dt: float, n_out: int, substeps: int
) -> tuple[np.ndarray, np.ndarray]:
    if tether_forces is None:
        return np.zeros(0), np.zeros((0, n_points, 3))
    if callable(tether_forces):
        # sample at every sub-step and sub-step midpoint (RK4's stage times): a function of t
        # only, so pre-sampling is the same as calling it inside the loop (linear in between).
        times = t0 + np.arange(2 * n_out * substeps + 1) * (0.5 * dt / substeps)
        forces = np.array([np.asarray(tether_forces(float(t)), dtype=np.float64) for t in times])
        forces = forces.reshape(len(times), -1, 3)
    else:
        try:
            times, forces = tether_forces
        except (TypeError, ValueError) as exc:
            allowed = "a callable of t or a table (times [n_t], forces [n_t, n, 3])"
            raise InputError("tether_forces", tether_forces, allowed) from exc
        times = np.ascontiguousarray(times, dtype=np.float64)
        forces = np.ascontiguousarray(forces, dtype=np.float64).reshape(len(times), -1, 3)
        if times.ndim != 1 or np.any(np.diff(times) <= 0.0):
            raise InputError("tether_forces.times", times, "strictly increasing times [s]")
    if forces.shape[1] != n_points:
        raise InputError("tether_forces", forces.shape,
                         f"forces for the {n_points} attachment points of the body")
    return np.ascontiguousarray(times), np.ascontiguousarray(forces)


def _resolve(body: Any, env: Any) -> tuple[int, np.ndarray, Any, Any, np.ndarray]:
    """(mode, body array, bp, env, attachment points) of whatever the user passed as body."""
    from tetherdyn.waves.field import empty_env

    if isinstance(body, RigidBodyProperties):
        mode, arr, pts = body.packed()
        env = env if env is not None else empty_env(1.0, 1.0, 0.0)
        return mode, arr, _placeholder_bp(), env, pts
    if env is None:
        raise InputError("env", env, "an environment tuple (tetherdyn.waves.field) for a buoy")
    bp = packed_buoy(body)
    return tl.HYDRO, tl.body_array(bp), bp, env, np.ascontiguousarray(bp.attach, dtype=np.float64)


@functools.cache
def _placeholder_bp() -> BuoyParams:
    """A packed buoy of the right kernel types, unused by the FREE and LINEAR load models (one
    compiled specialization of the loop then serves every load model)."""
    from tetherdyn.buoy.params import pack_buoy
    from tetherdyn.buoy.shapes import Sphere
    from tetherdyn.buoy.spec import AddedMassSpec, BuoySpec

    spec = BuoySpec(mass=1.0, shape=Sphere(1.0), keel_z=-1.0, inertia_axial=1.0,
                    inertia_transverse=1.0,
                    added_mass=AddedMassSpec(source="user", C_A11=0.0, C_A22=0.0, C_A33=0.0,
                                             C_A26=0.0, C_A66=0.0))
    return pack_buoy(spec).bp


def packed_buoy(body: Any) -> BuoyParams:
    """The packed buoy tuple ``bp`` of a BuoySpec, a PackedBuoy or an already packed tuple."""
    from tetherdyn.buoy.params import PackedBuoy, pack_buoy
    from tetherdyn.buoy.spec import BuoySpec

    if isinstance(body, BuoySpec):
        return pack_buoy(body).bp
    if isinstance(body, PackedBuoy):
        return body.bp
    if isinstance(body, BuoyParams):
        return body
    if isinstance(body, tuple) and len(body) == len(BuoyParams._fields):
        return BuoyParams(*body)
    raise InputError("body", type(body).__name__,
                     "a BuoySpec, PackedBuoy, packed buoy tuple or RigidBodyProperties")


def simulate_buoy(
    body: Any,
    env: Any = None,
    *,
    dt: float,
    duration: float,
    scheme: str | int = "heun",
    substeps: int = 1,
    tether_forces: TetherForces = None,
    tol: float = 1e-3,
    max_corrector: int = 20,
    initial_state: np.ndarray | None = None,
    t0: float = 0.0,
    starter: str = "heun",
    length_scale: float = 1.0,
    time_scale: float = 1.0,
) -> BuoyRun:
    """Simulate a buoy (or a rigid body) alone with prescribed tether forces.

    Parameters
    ----------
    body : BuoySpec, packed buoy parameters, or RigidBodyProperties
        The buoy (hydrostatics, added mass and loads of :mod:`tetherdyn.buoy`), or a bare rigid
        body without hydrodynamics.
    env : PackedEnv, optional
        Packed environment (:mod:`tetherdyn.waves.field`); required for a buoy.
    dt : float
        Output step [s]; the buoy is integrated with ``dt / substeps``.
    duration : float
        Simulated time [s] (rounded to a whole number of output steps).
    scheme : {'heun', 'abm4', 'rk4'}
        Heun / modified Euler (3.47-3.48), Adams-Bashforth-Moulton 4 (3.53-3.54) or RK4.
    substeps : int
        Buoy steps per output step (the thesis used 20-50 per cable step).
    tether_forces : callable or (times, forces), optional
        Forces on the body at its attachment points, global axes [N]: a function of t [s]
        returning (n_points, 3), or a table ``(times (n_t,), forces (n_t, n_points, 3))``
        interpolated linearly (held constant outside).
    tol : float
        Corrector tolerance on the relative change (3.58) [-].
    max_corrector : int
        Maximum corrector passes per step; steps reaching it are counted in ``n_unconverged``.
    initial_state : float64[13], optional
        ``(r, p, v, omega')`` [m, -, m/s, rad/s]; default at rest at the origin, upright
        (:func:`tetherdyn.buoy.rigid_body.initial_state` builds one).
    t0 : float
        Initial time [s].
    starter : {'heun', 'rk4'}
        The first three steps of ABM4: Heun as in the thesis, or RK4 (keeps fourth order).
    length_scale, time_scale : float
        Scales of the relative change below which components count absolutely [m, s]:
        position ``length_scale``, velocity ``length_scale/time_scale``, angular velocity
        ``1/time_scale``, Euler parameters 1.

    Returns
    -------
    BuoyRun
    """
    code = scheme_code(scheme)
    for name, val in (("dt", dt), ("duration", duration), ("tol", tol),
                      ("length_scale", length_scale), ("time_scale", time_scale)):
        if not (np.isfinite(val) and val > 0.0):
            raise InputError(name, val, "a finite number > 0")
    if int(substeps) != substeps or substeps < 1:
        raise InputError("substeps", substeps, "an integer >= 1")
    if int(max_corrector) != max_corrector or max_corrector < 1:
        raise InputError("max_corrector", max_corrector, "an integer >= 1")
    if starter not in ("heun", "rk4"):
        raise InputError("starter", starter, "'heun' or 'rk4'")
    mode, arr, bp, env, pts = _resolve(body, env)
    n_out = max(1, round(duration / dt))
    tt, tf = _force_table(tether_forces, pts.shape[0], t0, dt, n_out, int(substeps))
    y0 = np.zeros(N_STATE)
    y0[I_P] = 1.0
    if hasattr(body, "initial_position") and hasattr(body, "initial_orientation"):
        y0[I_R : I_R + 3] = body.initial_position
        y0[I_P : I_P + 4] = body.initial_orientation
    if initial_state is not None:
        y0 = np.array(initial_state, dtype=np.float64)
        if y0.shape != (N_STATE,) or not np.all(np.isfinite(y0)):
            raise InputError("initial_state", initial_state, "13 finite numbers (r, p, v, w')")
    floor = np.ones(N_STATE)
    floor[I_R : I_R + 3] = length_scale
    floor[I_V : I_V + 3] = length_scale / time_scale
    floor[I_W : I_W + 3] = 1.0 / time_scale
    ys, accs, iters, drift, bad, t_bad, status, n_done = tl.run_buoy(
        y0, float(t0), float(dt), int(n_out), int(substeps), code, starter == "rk4", float(tol),
        int(max_corrector), floor, mode, arr, bp, env, pts, tt, tf,
    )
    return _pack_run(ys, accs, iters, drift, bad, t_bad, status, n_done, float(t0), float(dt))


def _pack_run(ys, accs, iters, drift, bad, t_bad, status, n_done, t0, dt) -> BuoyRun:
    from tetherdyn.kinematics.euler_parameters import rotate

    m = n_done + 1
    ys, accs = ys[:m], accs[:m]
    q = np.ascontiguousarray(ys[:, I_P : I_P + 4])
    rv = np.empty((m, 3))
    tb = np.empty((m, 3))
    rotation_vectors_into(q, rv)
    tait_bryan_into(q, tb)
    omega = np.array([rotate(q[i], *ys[i, I_W : I_W + 3]) for i in range(m)]).reshape(m, 3)
    events: list[tuple[float, str]] = []
    if bad:
        events.append((float(t_bad), f"corrector not converged ({bad} steps, first at this time)"))
    messages = {
        tl.OK: "completed",
        tl.NONFINITE: f"non-finite state after t = {t0 + n_done * dt:.6g} s",
        tl.SINGULAR: f"singular mass matrix after t = {t0 + n_done * dt:.6g} s",
    }
    if status != tl.OK:
        events.append((t0 + n_done * dt, messages[int(status)]))
    return BuoyRun(
        time=t0 + dt * np.arange(m),
        position=ys[:, I_R : I_R + 3].copy(),
        quaternion=q,
        velocity=ys[:, I_V : I_V + 3].copy(),
        omega_body=ys[:, I_W : I_W + 3].copy(),
        omega=omega,
        acceleration=accs[:, 0:3].copy(),
        angular_acceleration_body=accs[:, 3:6].copy(),
        rotation_vector=rv,
        tait_bryan=tb,
        corrector_iterations=iters[:n_done].copy(),
        norm_drift=drift[:n_done].copy(),
        n_unconverged=int(bad),
        status=int(status),
        message=messages[int(status)],
        events=events,
    )
