"""Typed description of a buoy in SI units (physics layer; the YAML schema maps onto these names).

Frames and datums
-----------------
* **Body frame**: origin at the centre of gravity G, axis z' along the hull's axis of symmetry,
  up when the buoy floats upright (MODEL.md section 0). Every body-frame point (attachment
  points, load points) is given in it [m].
* **Where the hull sits**: ``keel_z`` is the body-frame axial position z' of the keel (the lowest
  point of the upright hull) [m]; usually negative, since G is above the keel. A point at axial
  distance :math:`\\zeta` from the keel has :math:`z' = z'_K + \\zeta`. G must lie inside the hull
  (:math:`-H \\le z'_K \\le 0`). For a hull whose geometric centre is at z'_c, use
  :func:`keel_z_from_centre`.
* **Inertia**: about G in body axes; ``inertia_axial`` (about z') and ``inertia_transverse``
  (about x' and y'), or a full 3x3 ``inertia_tensor`` that overrides them.
* **Initial state**: ``initial_position`` of G in the global frame [m] and ``initial_orientation``
  as Euler parameters (e0, e1, e2, e3) (body -> global; (1, 0, 0, 0) = upright).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from tetherdyn.buoy.shapes import Shape
from tetherdyn.errors import InputError

AddedMassSource = Literal["user", "lamb_spheroid", "hulme_hemisphere", "capytaine"]


@dataclass
class AddedMassSpec:
    """Frequency-independent added-mass coefficients (thesis 2.6, A.3-A.5).

    Coefficients follow the thesis's convention (thesis x1 = body axis z'): ``C_A11`` axial
    (heave), ``C_A22`` and ``C_A33`` transverse (surge along x', sway along y'), ``C_A26`` the
    coupled surge-pitch coefficient made dimensionless by the maximum radius r_w, ``C_A66`` the
    rotational (pitch = roll) coefficient made dimensionless by r_w^2. Dimensional values are
    :math:`\\rho V C_{A11}`, :math:`\\rho V r_w C_{A26}`, :math:`\\rho V r_w^2 C_{A66}`
    (V the wetted volume, or ``reference_volume`` with ``scaling='constant'``).

    Attributes
    ----------
    source : {"user", "lamb_spheroid", "hulme_hemisphere", "capytaine"}
        Where the coefficients come from. ``user``: all five given. ``lamb_spheroid``: Lamb's
        closed forms for a spheroid (or sphere) hull, either deeply ``submerged`` (all from
        Lamb) or floating half-immersed (centre at the waterline): at ``frequency='zero'``
        surge/sway come from Lamb (rigid-wall image rule) and heave, pitch and coupling must be
        given; at ``'infinite'`` heave and pitch come from Lamb and surge and coupling must be
        given. ``hulme_hemisphere``: half-immersed sphere (Hulme 1982). ``capytaine``: BEM.
        Values given explicitly always override computed ones; the source of each coefficient
        is recorded in :attr:`tetherdyn.buoy.params.PackedBuoy.added_mass_sources`.
    reference_z : float or None
        Body-frame z' [m] of the point the coefficients refer to (``user`` source); ``None`` =
        G. Thesis/Bai coefficients refer to the waterline. Closed forms use the hull centre.
    frequency : {"zero", "infinite"}
        Limit used by the floating closed forms and by ``capytaine``.
    submerged : bool
        Lamb spheroid in unbounded fluid (deeply submerged buoy).
    scaling : {"wetted", "constant"}
        ``wetted`` (thesis A.3): the matrix scales with the instantaneous wetted volume;
        ``constant``: fixed at its value for ``reference_volume``.
    reference_volume : float or None
        Volume [m^3] for ``constant`` scaling; ``None`` = the volume the coefficients were
        normalised with (closed forms: the immersed hull; ``user``: required).
    draft : float or None
        Immersion h [m] (axial draft from the keel) at which ``capytaine`` computes.
    cache_path : str or None
        ``capytaine`` results are cached in this ``.npz`` file (next to the case file).
    """

    source: AddedMassSource = "user"
    C_A11: float | None = None
    C_A22: float | None = None
    C_A33: float | None = None
    C_A26: float | None = None
    C_A66: float | None = None
    reference_z: float | None = None
    frequency: Literal["zero", "infinite"] = "zero"
    submerged: bool = False
    scaling: Literal["wetted", "constant"] = "wetted"
    reference_volume: float | None = None
    draft: float | None = None
    cache_path: str | None = None


@dataclass
class ConcentratedLoad:
    """A point force on the buoy, constant, sinusoidal or tabulated in time (thesis 2.2.4).

    :math:`F(t) = F_0` (constant), :math:`F_0 + F_1 \\sin(\\omega t + \\varphi)` (sinusoidal) or
    linear interpolation of ``table`` rows ``(t, Fx, Fy, Fz)`` (held at the end values outside).

    Attributes
    ----------
    point : (3,) body-frame application point [m]
    frame : "global" (direction fixed in space) or "body" (turns with the buoy)
    time : "constant" | "sinusoidal" | "table"
    force : (3,) F_0 [N];  amplitude : (3,) F_1 [N];  omega [rad/s];  phase [rad]
    table : (n, 4) array of t [s], Fx, Fy, Fz [N], t increasing
    """

    point: tuple[float, float, float]
    force: tuple[float, float, float] = (0.0, 0.0, 0.0)
    frame: Literal["global", "body"] = "global"
    time: Literal["constant", "sinusoidal", "table"] = "constant"
    amplitude: tuple[float, float, float] = (0.0, 0.0, 0.0)
    omega: float = 0.0
    phase: float = 0.0
    table: np.ndarray | None = None


@dataclass
class WindLoad:
    """Wind drag on the above-water part: :math:`\\tfrac12\\rho_a C_D A |U - v|(U - v)`.

    Applied at ``point`` (body frame, the centre of wind pressure) while that point is above
    the local free surface; ``velocity`` is the global wind velocity [m/s], ``v`` the point's
    velocity, ``drag_coefficient * area`` [m^2] the drag area, ``air_density`` [kg/m^3].
    """

    point: tuple[float, float, float]
    velocity: tuple[float, float, float]
    area: float
    drag_coefficient: float = 1.0
    air_density: float = 1.225


@dataclass
class BuoySpec:
    """A rigid axisymmetric buoy (MODEL.md section 2), SI units. See the module docstring."""

    mass: float
    shape: Shape
    keel_z: float
    inertia_axial: float = 0.0
    inertia_transverse: float = 0.0
    inertia_tensor: np.ndarray | None = None
    attachment_points: list[tuple[float, float, float]] = field(default_factory=list)
    drag_axial: float = 0.0
    drag_transverse: float = 0.0
    drag_integration: Literal["point", "strips"] = "strips"
    inertia_integration: Literal["point", "strips"] = "strips"
    n_strips: int = 50
    hydrostatics: Literal["axial", "exact"] = "axial"
    n_slices: int = 64
    added_mass: AddedMassSpec = field(default_factory=AddedMassSpec)
    concentrated_loads: list[ConcentratedLoad] = field(default_factory=list)
    wind_loads: list[WindLoad] = field(default_factory=list)
    initial_position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    initial_orientation: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)
    hull_tolerance: float | None = None

    def __post_init__(self) -> None:
        self.validate()

    # ------------------------------------------------------------------ derived quantities
    @property
    def inertia(self) -> np.ndarray:
        """Inertia tensor about G in body axes [kg m^2], (3, 3)."""
        if self.inertia_tensor is not None:
            return np.asarray(self.inertia_tensor, dtype=float).reshape(3, 3)
        it, ia = float(self.inertia_transverse), float(self.inertia_axial)
        return np.diag([it, it, ia])

    @property
    def tolerance(self) -> float:
        """Distance [m] a body point may lie outside the hull (default 5 % of its size)."""
        if self.hull_tolerance is not None:
            return float(self.hull_tolerance)
        return 0.05 * max(self.shape.height, 2.0 * self.shape.max_radius)

    def hull_distance(self, point) -> float:
        """Distance [m] of a body-frame point outside the hull (0 inside), approximately.

        Axial excess beyond the keel/top, or radial excess beyond r(zeta).
        """
        p = np.asarray(point, dtype=float)
        zeta = p[2] - self.keel_z
        hgt = self.shape.height
        rho = math.hypot(p[0], p[1])
        if zeta < 0.0:
            return max(-zeta, rho - self.shape.radius_at(0.0), 0.0)
        if zeta > hgt:
            return max(zeta - hgt, rho - self.shape.radius_at(hgt), 0.0)
        return max(rho - self.shape.radius_at(zeta), 0.0)

    # ------------------------------------------------------------------ validation
    # lint budget: one check per field of the buoy specification, in file order
    def validate(self) -> None:  # noqa: C901
        """Raise :class:`~tetherdyn.errors.InputError` naming the first invalid field."""
        if not (math.isfinite(self.mass) and self.mass > 0.0):
            raise InputError("buoy.mass", self.mass, "a mass > 0 [kg]")
        if not isinstance(self.shape, Shape):
            raise InputError(
                "buoy.shape", self.shape, "a Sphere, Spheroid, VerticalCylinder or Profile"
            )
        hgt = self.shape.height
        if not (-hgt <= self.keel_z <= 0.0):
            raise InputError(
                "buoy.keel_z",
                self.keel_z,
                f"centre of gravity inside the hull: -{hgt:.6g} <= keel_z <= 0 [m]",
            )
        if self.inertia_tensor is not None:
            it = np.asarray(self.inertia_tensor, dtype=float)
            if it.shape != (3, 3) or not np.all(np.isfinite(it)):
                raise InputError("buoy.inertia_tensor", it.tolist(), "a finite 3x3 matrix [kg m^2]")
            if not np.allclose(it, it.T, rtol=1e-10, atol=1e-12 * np.abs(it).max()):
                raise InputError("buoy.inertia_tensor", it.tolist(), "a symmetric matrix")
            ev = np.linalg.eigvalsh(it)
            if ev[0] <= 0.0:
                raise InputError("buoy.inertia_tensor", it.tolist(), "positive definite")
            if ev[0] + ev[1] < ev[2] * (1.0 - 1e-12):
                raise InputError(
                    "buoy.inertia_tensor", it.tolist(), "principal moments obeying I1 + I2 >= I3"
                )
        else:
            for name in ("inertia_axial", "inertia_transverse"):
                val = getattr(self, name)
                if not (math.isfinite(val) and val > 0.0):
                    raise InputError(f"buoy.{name}", val, "a moment of inertia > 0 [kg m^2]")
        tol = self.tolerance
        for j, p in enumerate(self.attachment_points):
            if np.shape(p) != (3,):
                raise InputError(
                    f"buoy.attachment_points[{j}]", p, "a body-frame point (x, y, z) [m]"
                )
            d = self.hull_distance(p)
            if d > tol:
                raise InputError(
                    f"buoy.attachment_points[{j}]",
                    tuple(float(x) for x in p),
                    f"a point on or within {tol:.4g} m of the hull (it is {d:.4g} m outside)",
                )
        for name in ("drag_axial", "drag_transverse"):
            val = getattr(self, name)
            if not (math.isfinite(val) and val >= 0.0):
                raise InputError(f"buoy.{name}", val, "a drag coefficient >= 0")
        if self.drag_integration not in ("point", "strips"):
            raise InputError("buoy.drag_integration", self.drag_integration, "'point' or 'strips'")
        if self.inertia_integration not in ("point", "strips"):
            raise InputError(
                "buoy.inertia_integration", self.inertia_integration, "'point' or 'strips'"
            )
        if self.hydrostatics not in ("axial", "exact"):
            raise InputError("buoy.hydrostatics", self.hydrostatics, "'axial' or 'exact'")
        if int(self.n_strips) < 1:
            raise InputError("buoy.n_strips", self.n_strips, "an integer >= 1")
        if int(self.n_slices) < 4:
            raise InputError("buoy.n_slices", self.n_slices, "an integer >= 4")
        q = np.asarray(self.initial_orientation, dtype=float)
        if q.shape != (4,) or not math.isclose(float(q @ q), 1.0, rel_tol=1e-6):
            raise InputError(
                "buoy.initial_orientation",
                self.initial_orientation,
                "unit Euler parameters (e0, e1, e2, e3)",
            )
        for j, cl in enumerate(self.concentrated_loads):
            if cl.time not in ("constant", "sinusoidal", "table"):
                raise InputError(
                    f"buoy.concentrated_loads[{j}].time", cl.time, "constant|sinusoidal|table"
                )
            if cl.frame not in ("global", "body"):
                raise InputError(f"buoy.concentrated_loads[{j}].frame", cl.frame, "global|body")
            if cl.time == "table":
                tab = (
                    np.asarray(cl.table, dtype=float) if cl.table is not None else np.zeros((0, 4))
                )
                if tab.ndim != 2 or tab.shape[1] != 4 or tab.shape[0] < 1:
                    raise InputError(
                        f"buoy.concentrated_loads[{j}].table", cl.table, "rows (t, Fx, Fy, Fz)"
                    )
                if np.any(np.diff(tab[:, 0]) <= 0.0):
                    raise InputError(
                        f"buoy.concentrated_loads[{j}].table", "times", "strictly increasing"
                    )
        for j, w in enumerate(self.wind_loads):
            if not (w.area >= 0.0 and w.drag_coefficient >= 0.0 and w.air_density > 0.0):
                raise InputError(f"buoy.wind_loads[{j}]", w, "area >= 0, C_D >= 0, air density > 0")


def keel_z_from_centre(shape: Shape, centre_z: float) -> float:
    """Keel position z'_K [m] of a hull whose geometric centre (mid-height) is at ``centre_z``."""
    return float(centre_z) - 0.5 * shape.height
