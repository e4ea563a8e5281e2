"""The ``buoy:`` section of a case file: a rigid axisymmetric buoy.

Frames
------
* **Hull frame** -- every buoy point in the case file (attachment points, load points, the
  added-mass reference) is given in it: origin at the **keel** (the lowest point of the upright
  hull), z' up along the axis of symmetry, x' and y' the body's transverse axes. The hull spans
  z' = 0 ... H. Points therefore do not move when an assumed centre of gravity is changed.
* **Body frame** (the physics', :mod:`tetherdyn.buoy.spec`) -- the same axes with the origin at
  the centre of gravity G, which is ``centre_of_gravity`` above the keel on the axis:
  ``body = hull - (0, 0, centre_of_gravity)``.
* ``initial_position`` is the global position of G; ``initial_orientation`` gives roll, pitch
  and yaw in degrees, applied as A = R_z(yaw) R_y(pitch) R_x(roll) (body -> global; intrinsic
  z-y'-x'' sequence: yaw first about z, then pitch about the new y', then roll about the new
  x''), converted to Euler parameters.

:func:`tetherdyn.model.compile_buoy.compile_buoy` turns the validated section into a
:class:`tetherdyn.buoy.BuoySpec`. The physics checks of that class (centre of gravity inside
the hull, attachment points on the hull, positive-definite inertia, added-mass sources) are
made by compiling it, once the section satisfies the schema
(:func:`tetherdyn.model.checks.buoy_problems`, run when a case is validated); they are
reported with their key path.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator
from pydantic_core import PydanticCustomError

from tetherdyn.model.spec import PositiveInt, Spec, StrictInt
from tetherdyn.model.units import (
    Area,
    Coefficient,
    Density,
    Force,
    Force3,
    Length,
    Mass,
    MomentOfInertia,
    NonNegative,
    Point3,
    Positive,
    SignedCoefficient,
    Time,
    TurnAngle,
    Velocity3,
    Volume,
)

# -- shapes ----------------------------------------------------------------------------------------


class SphereShape(Spec):
    """Sphere."""

    kind: Literal["sphere"]
    diameter: Positive[Length] = Field(description="Diameter (H = diameter).")


class SpheroidShape(Spec):
    """Spheroid: oblate (a disc buoy) when diameter > height, prolate (a spar) when smaller."""

    kind: Literal["spheroid"]
    diameter: Positive[Length] = Field(description="Horizontal diameter 2a.")
    height: Positive[Length] = Field(description="Axial length 2b (H).")


class CylinderShape(Spec):
    """Vertical circular cylinder with flat ends."""

    kind: Literal["cylinder"]
    diameter: Positive[Length] = Field(description="Diameter.")
    height: Positive[Length] = Field(description="Axial length H.")


class ProfileShape(Spec):
    """General axisymmetric hull: a table of [z, radius], cone frustums in between.

    Open ends (radius > 0 at the first or last point) are closed by flat discs.
    """

    kind: Literal["profile"]
    points: list[tuple[Length, NonNegative[Length]]] = Field(
        min_length=2, description="Rows [z, radius], z non-decreasing along the axis (an equal "
                                  "pair is a step in radius). The first row is the keel: z may "
                                  "be in any datum, the profile is shifted so that it starts "
                                  "at z' = 0 of the hull frame.")


ShapeSpec = Annotated[SphereShape | SpheroidShape | CylinderShape | ProfileShape,
                      Field(discriminator="kind")]
SHAPE_KINDS: tuple[str, ...] = ("sphere", "spheroid", "cylinder", "profile")

# -- mass properties -------------------------------------------------------------------------------


class InertiaSpec(Spec):
    """Moments of inertia about G in body axes: ``axial`` and ``transverse``, or ``tensor``."""

    axial: Positive[MomentOfInertia] | None = Field(None, description="About the axis z'.")
    transverse: Positive[MomentOfInertia] | None = Field(
        None, description="About x' and y' (through G).")
    tensor: list[tuple[MomentOfInertia, MomentOfInertia, MomentOfInertia]] | None = Field(
        None, min_length=3, max_length=3,
        description="Full symmetric 3x3 tensor about G in body axes (instead of axial and "
                    "transverse); must be positive definite.")

    @model_validator(mode="after")
    def _one_form(self) -> InertiaSpec:
        pair = self.axial is not None or self.transverse is not None
        if self.tensor is not None and pair:
            raise PydanticCustomError("cross_field", "{msg}", {
                "path": "tensor", "msg": "give either axial and transverse, or tensor, not both"})
        if self.tensor is None and (self.axial is None or self.transverse is None):
            raise PydanticCustomError("cross_field", "{msg}", {
                "path": "axial" if self.axial is None else "transverse",
                "msg": "required (or give the full tensor)"})
        return self


class OrientationSpec(Spec):
    """Roll, pitch and yaw, applied as A = R_z(yaw) R_y(pitch) R_x(roll) (bare numbers: deg)."""

    roll: TurnAngle = Field(0.0, description="Rotation about x (applied last).")
    pitch: TurnAngle = Field(0.0, description="Rotation about y.")
    yaw: TurnAngle = Field(0.0, description="Rotation about z (applied first).")


# -- added mass --------------------------------------------------------------------------------


class AddedMassSection(Spec):
    """Frequency-independent added-mass coefficients (thesis 2.6, A.3-A.5).

    C_A11 axial (heave), C_A22 = C_A33 transverse (surge, sway), C_A26 coupled surge-pitch
    (per maximum radius r_w), C_A66 rotational (per r_w^2), all per rho V (V the wetted volume).
    Values given always override computed ones.
    """

    source: Literal["user", "lamb_spheroid", "hulme_hemisphere", "capytaine"] = Field(
        description="`user`: all five coefficients given; `lamb_spheroid`: Lamb's closed forms "
                    "(sphere or spheroid; deeply submerged, or half-immersed with the missing "
                    "ones given); `hulme_hemisphere`: half-immersed sphere (Hulme 1982); "
                    "`capytaine`: boundary-element computation at `draft`.")
    C_A11: Coefficient | None = Field(None, description="Axial (heave) coefficient.")
    C_A22: Coefficient | None = Field(None, description="Transverse (surge) coefficient.")
    C_A33: Coefficient | None = Field(None, description="Transverse (sway) coefficient.")
    C_A26: SignedCoefficient | None = Field(
        None, description="Coupled surge-pitch coefficient, per r_w (the thesis's C_A62).")
    C_A66: Coefficient | None = Field(None, description="Rotational coefficient, per r_w^2.")
    reference_z: Length | None = Field(
        None, description="Hull-frame height (above the keel) of the point `user` coefficients "
                          "refer to (thesis/Bai values: the waterline). Default: G.")
    frequency: Literal["zero", "infinite"] = Field(
        "zero", description="Frequency limit of the floating closed forms and of capytaine.")
    submerged: bool = Field(False, description="Lamb spheroid in unbounded fluid (a deeply "
                                               "submerged buoy).")
    scaling: Literal["wetted", "constant"] = Field(
        "wetted", description="`wetted`: scales with the instantaneous wetted volume (thesis "
                              "A.3); `constant`: fixed at reference_volume.")
    reference_volume: Positive[Volume] | None = Field(
        None, description="Volume for `constant` scaling (default: the volume the coefficients "
                          "were normalised with).")
    draft: Positive[Length] | None = Field(None, description="Immersion from the keel at which "
                                                             "capytaine computes (required "
                                                             "for capytaine).")
    cache_file: str | None = Field(None, description="capytaine results cache (.npz), relative "
                                                     "to the case file.")

    @model_validator(mode="after")
    def _draft(self) -> AddedMassSection:
        if self.source == "capytaine" and self.draft is None:
            raise PydanticCustomError("cross_field", "{msg}", {
                "path": "draft", "msg": "required for source 'capytaine'"})
        return self


# -- loads ---------------------------------------------------------------------------------------

LoadFrameName = Literal["global", "body"]
_FRAME_DOC = ("`global`: the force keeps its direction in space; `body`: it turns with the "
              "buoy (components in body axes).")


class ConstantLoad(Spec):
    """A constant point force on the buoy."""

    kind: Literal["constant"]
    point: Point3 = Field(description="Application point (hull frame).")
    force: Force3 = Field(description="Force (Fx, Fy, Fz).")
    frame: LoadFrameName = Field("global", description=_FRAME_DOC)


class SinusoidalLoad(Spec):
    """A point force force + amplitude * sin(2 pi t / period + phase)."""

    kind: Literal["sinusoidal"]
    point: Point3 = Field(description="Application point (hull frame).")
    force: Force3 = Field((0.0, 0.0, 0.0), description="Mean force.")
    amplitude: Force3 = Field(description="Amplitude vector of the oscillating part.")
    period: Positive[Time] = Field(description="Period.")
    phase: TurnAngle = Field(0.0, description="Phase (bare number: degrees).")
    frame: LoadFrameName = Field("global", description=_FRAME_DOC)


class TableLoad(Spec):
    """A point force interpolated linearly in time from a table (held outside it)."""

    kind: Literal["table"]
    point: Point3 = Field(description="Application point (hull frame).")
    table: list[tuple[Time, Force, Force, Force]] = Field(
        min_length=1, description="Rows [t, Fx, Fy, Fz], t strictly increasing.")
    frame: LoadFrameName = Field("global", description=_FRAME_DOC)


LoadSpec = Annotated[ConstantLoad | SinusoidalLoad | TableLoad, Field(discriminator="kind")]


class WindLoadSpec(Spec):
    """Wind drag 1/2 rho_air C_D A |U - v| (U - v) at a point while it is above the water."""

    point: Point3 = Field(description="Centre of wind pressure (hull frame).")
    velocity: Velocity3 = Field(description="Wind velocity (global).")
    area: NonNegative[Area] = Field(description="Projected area A.")
    drag_coefficient: Coefficient = Field(1.0, description="Drag coefficient C_D.")
    air_density: Positive[Density] = Field(1.225, description="Air density (default 1.225 "
                                                              "kg/m^3).")


# -- the section -----------------------------------------------------------------------------------


class BuoySection(Spec):
    """A rigid axisymmetric buoy; points in the hull frame (origin at the keel, z' up the axis)."""

    mass: Positive[Mass] = Field(description="Dry mass (with ballast).")
    shape: ShapeSpec = Field(description="Hull shape, by `kind`.")
    centre_of_gravity: NonNegative[Length] = Field(
        description="Height of G above the keel along the axis (G lies on the axis, inside the "
                    "hull).")
    inertia: InertiaSpec = Field(description="Moments of inertia about G.")
    attachment_points: dict[str, Point3] = Field(
        default_factory=dict, description="Named tether attachment points (hull frame), "
                                          "referred to by lines' `buoy` ends.")
    drag_axial: Coefficient = Field(description="Drag coefficient along the axis (thesis: first "
                                                "value, along x1).")
    drag_transverse: Coefficient = Field(description="Drag coefficient across the axis.")
    drag_integration: Literal["point", "strips"] = Field(
        "strips", description="Drag at the centre of buoyancy (`point`, thesis A.6) or "
                              "integrated in strips over the wetted length (`strips`).")
    inertia_integration: Literal["point", "strips"] = Field(
        "strips", description="Fluid inertia (Froude-Krylov and added-mass) loads, likewise.")
    n_strips: Annotated[PositiveInt, Field(le=10_000)] = Field(
        50, description="Number of strips for `strips` integration.")
    hydrostatics: Literal["axial", "exact"] = Field(
        "axial", description="`axial`: thesis axial immersion plus waterplane moment; `exact`: "
                             "exact inclined immersed volume.")
    n_slices: Annotated[StrictInt, Field(ge=4, le=10_000)] = Field(
        64, description="Slices of the `exact` immersed-volume quadrature.")
    added_mass: AddedMassSection = Field(description="Added-mass coefficients and their source.")
    concentrated_loads: list[LoadSpec] = Field(
        default_factory=list, description="Point forces, each by `kind`.")
    wind_loads: list[WindLoadSpec] = Field(default_factory=list, description="Wind drag loads.")
    initial_position: Point3 = Field(description="Global position of G at t = 0 (and for "
                                                 "statics).")
    initial_orientation: OrientationSpec = Field(
        default_factory=lambda: OrientationSpec.model_validate({}),
        description="Roll, pitch, yaw at t = 0 in degrees (default upright).")
    hull_tolerance: NonNegative[Length] | None = Field(
        None, description="How far a point may lie outside the hull (default 5 % of the hull "
                          "size).")
