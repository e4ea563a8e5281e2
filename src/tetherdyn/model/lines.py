"""The ``line_types:`` and ``lines:`` sections of a case file: mooring-line properties and lines.

``line_types`` is a mapping from a name to a :class:`LineTypeSpec` (diameter, mass, drag and
added-mass coefficients, tension-strain law); each entry of ``lines`` names its line type, its
unstretched length and its two ends (:data:`EndSpec`, by ``kind``). Values are SI once
validated; :func:`tetherdyn.model.compile_lines.compile_lines` turns them into the physics objects
of :mod:`tetherdyn.cable`.

A line's arc length s runs from ``start`` (s = 0) to ``end`` (s = L). The physics checks of the
laws (monotone tables, increasing polynomials) run when the case is validated and are reported
with the key path (``line_types.rubber.law.tension: ...``).
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

import numpy as np
from pydantic import Field, PrivateAttr, ValidationInfo, model_validator
from pydantic_core import PydanticCustomError

from tetherdyn.errors import InputError
from tetherdyn.model.spec import Spec, StrictInt, physics_error
from tetherdyn.model.tables import file_columns
from tetherdyn.model.units import (
    FORCE,
    LENGTH,
    TIME,
    AxialDamping,
    Coefficient,
    Dimensionless,
    Force,
    ForcePerLength,
    Length,
    MassPerLength,
    Point3,
    Positive,
    Range,
    Time,
    TurnAngle,
    bounded,
    vector3,
)

#: The bounds of ``ba``, as messages say them.
BA_RANGE = ("must be >= 0 (N s; MoorDyn's negative BA is a damping ratio of its segments: "
            "`tetherdyn convert` turns a deck's into N s)")

# -- tension-strain laws -----------------------------------------------------------------


class ElasticLawSpec(Spec):
    """Linear elastic law T = EA eps."""

    kind: Literal["elastic"]
    ea: Positive[Force] = Field(description="Axial stiffness EA.")


class PolynomialLawSpec(Spec):
    """Cubic law T = c1 eps + c2 eps^2 + c3 eps^3 (the thesis's rubber tether), eps = strain."""

    kind: Literal["polynomial"]
    coefficients: list[Force] = Field(
        min_length=1, max_length=3,
        description="[c1, c2, c3] (each a force; fewer are padded with zeros). c1 > 0 and the "
                    "tension must increase with strain up to max_strain.")
    max_strain: bounded(Dimensionless, Range(gt=0.0, le=20.0)) = Field(  # type: ignore[valid-type]
        1.0, description="Largest strain of the polynomial's valid range (beyond it the law is "
                         "continued linearly); also the largest strain the ends may impose.")

    @model_validator(mode="after")
    def _physics(self) -> PolynomialLawSpec:
        from tetherdyn.cable import PolynomialLaw

        try:
            PolynomialLaw(tuple(self.coefficients), max_strain=self.max_strain)
        except InputError as exc:
            sub = "max_strain" if exc.field.endswith("max_strain") else "coefficients"
            raise physics_error(sub, exc) from None
        return self


class TableLawSpec(Spec):
    """Piecewise-linear (strain, tension) table, inline or from a CSV file.

    Give either ``strain`` and ``tension`` lists, or ``file`` (columns named by
    ``strain_column`` and ``tension_column``). Both columns strictly increasing; the origin is
    prepended when missing; beyond the last point the law continues with the last slope.
    """

    kind: Literal["table"]
    strain: list[Dimensionless] | None = Field(None, description="Strains (inline table).")
    tension: list[Force] | None = Field(None, description="Tensions at those strains (inline "
                                                          "table).")
    file: str | None = Field(None, description="CSV file with a header row (instead of the "
                                               "inline lists), relative to the case file.")
    strain_column: str = Field("strain", description="Name of the strain column of `file`.")
    tension_column: str = Field("tension", description="Name of the tension column of `file`.")
    units: dict[str, str] | None = Field(
        None, description="Unit of the tension column, e.g. {tension: kN}; default: the case's "
                          "force unit (N or lbf).")
    _arrays: tuple[np.ndarray, np.ndarray] | None = PrivateAttr(None)

    @model_validator(mode="after")
    def _read_and_check(self, info: ValidationInfo) -> TableLawSpec:
        from tetherdyn.cable import TableLaw

        inline = self.strain is not None or self.tension is not None
        if inline and self.file is not None:
            raise PydanticCustomError("cross_field", "{msg}", {
                "path": "file", "msg": "give either the inline strain/tension lists or a file, "
                                       "not both"})
        if not inline and self.file is None:
            raise PydanticCustomError("cross_field", "{msg}", {
                "path": "strain", "msg": "required: inline strain and tension lists, or a file"})
        if inline:
            if self.strain is None or self.tension is None or len(self.strain) != len(
                    self.tension):
                raise PydanticCustomError("cross_field", "{msg}", {
                    "path": "tension", "msg": "strain and tension must be lists of the same "
                                              "length"})
            e, t = np.array(self.strain, dtype=float), np.array(self.tension, dtype=float)
        else:
            assert self.file is not None
            unit = (self.units or {}).get("tension")
            cols = file_columns(self.file, info, {self.strain_column: None,
                                                  self.tension_column: FORCE},
                                {self.tension_column: unit} if unit else None)
            e, t = cols[self.strain_column], cols[self.tension_column]
        try:
            TableLaw(e, t)
        except InputError as exc:
            if inline:
                sub = "tension" if exc.field.endswith("tension") else "strain"
            else:
                sub = "file"
            raise physics_error(sub, exc) from None
        self._arrays = (e, t)
        return self

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """Strain [-] and tension [N] of the table (read from the file if there is one)."""
        assert self._arrays is not None
        return self._arrays


LawSpec = Annotated[ElasticLawSpec | PolynomialLawSpec | TableLawSpec,
                    Field(discriminator="kind")]
LAW_KINDS: tuple[str, ...] = ("elastic", "polynomial", "table")


class LineTypeSpec(Spec):
    """Structural and hydrodynamic properties of a line, per unit unstretched length."""

    diameter: Positive[Length] = Field(
        description="Hydrodynamic (volume-equivalent) diameter: drag, added mass and buoyancy.")
    mass_per_length: Positive[MassPerLength] = Field(description="Mass per unit length.")
    weight_per_length: ForcePerLength | None = Field(
        None, description="Submerged weight per unit length (may be <= 0 for a buoyant line). "
                          "Default: computed as (mass_per_length - water_density * pi "
                          "diameter^2/4) * gravity.")
    cdn: Coefficient = Field(description="Normal drag coefficient (on the diameter).")
    cdt: Coefficient = Field(description="Tangential drag coefficient (on the circumference "
                                         "pi d).")
    can: Coefficient = Field(description="Normal added-mass coefficient.")
    cat: Coefficient = Field(0.0, description="Tangential added-mass coefficient (the thesis "
                                              "used 0).")
    law: LawSpec = Field(description="Tension-strain law, by `kind`.")
    ba: bounded(AxialDamping, Range(ge=0.0, text=BA_RANGE)) = Field(  # type: ignore[valid-type]
        0.0, description="Internal (structural) axial damping BA (MoorDyn's BA): in dynamics "
                         "the tension is EA eps + BA d(eps)/dt (Kelvin-Voigt); statics has no "
                         "rate. Elastic law only. 0: none.")

    @model_validator(mode="after")
    def _damping_law(self) -> LineTypeSpec:
        if self.ba > 0.0 and not isinstance(self.law, ElasticLawSpec):
            raise PydanticCustomError("cross_field", "{msg}", {
                "path": "ba", "msg": f"must be 0 with a {self.law.kind} law: internal damping "
                                     "is implemented for the elastic law only"})
        return self


# -- line ends ---------------------------------------------------------------------------


class AnchorEnd(Spec):
    """Fixed point on or above the seabed (an anchor)."""

    kind: Literal["anchor"]
    position: Point3 = Field(description="Position (x, y, z), z up from the still-water level.")


class FixedEnd(Spec):
    """Fixed point anywhere in the water (a fixed fairlead, a support)."""

    kind: Literal["fixed"]
    position: Point3 = Field(description="Position (x, y, z).")


class SinusoidalEnd(Spec):
    """Prescribed harmonic motion center + R(t) amplitude sin(2 pi t / period + phase), with
    the start ramp R = (1 - cos(pi t / ramp)) / 2 for t < ramp, else 1
    (:class:`tetherdyn.cable.SinusoidalMotion`)."""

    kind: Literal["sinusoidal"]
    center: Point3 = Field(description="Mean position (x, y, z).")
    amplitude: Point3 = Field(description="Amplitude vector (any direction).")
    period: Positive[Time] = Field(description="Period of the motion.")
    phase: TurnAngle = Field(
        0.0, description="Phase (bare number: degrees); at t = 0 the end is at "
                         "center + amplitude sin(phase) without a ramp (at center with one), "
                         "which statics uses.")
    ramp: Time = Field(
        0.0, ge=0.0, description="Duration of the half-cosine start ramp of the amplitude; 0: "
                                 "none (the motion starts at full speed). With phase 0 the "
                                 "position, velocity and acceleration of a ramped end are "
                                 "continuous at t = 0 (a start from rest).")


class TabulatedEnd(Spec):
    """Prescribed positions at given times, linear in between (held outside the table).

    Give either ``table`` (rows [t, x, y, z]) or ``file`` (CSV with columns t, x, y, z).
    """

    kind: Literal["tabulated"]
    table: list[tuple[Time, Length, Length, Length]] | None = Field(
        None, description="Rows [t, x, y, z], t strictly increasing.")
    file: str | None = Field(None, description="CSV file with a header row t,x,y,z (instead of "
                                               "`table`), relative to the case file.")
    units: dict[str, str] | None = Field(
        None, description="Units of the file's columns, e.g. {t: s, x: ft, y: ft, z: ft}; "
                          "default: the case's unit system.")
    _arrays: tuple[np.ndarray, np.ndarray] | None = PrivateAttr(None)

    @model_validator(mode="after")
    def _read_and_check(self, info: ValidationInfo) -> TabulatedEnd:
        if (self.table is None) == (self.file is None):
            raise PydanticCustomError("cross_field", "{msg}", {
                "path": "table", "msg": "give exactly one of table or file"})
        if self.table is not None:
            arr = np.array(self.table, dtype=float).reshape(-1, 4)
            t, pos = arr[:, 0], arr[:, 1:4]
            where = "table"
        else:
            assert self.file is not None
            dims = {"t": TIME, "x": LENGTH, "y": LENGTH, "z": LENGTH}
            cols = file_columns(self.file, info, dims, self.units)  # type: ignore[arg-type]
            t, pos = cols["t"], np.column_stack([cols["x"], cols["y"], cols["z"]])
            where = "file"
        if t.size < 1 or np.any(np.diff(t) <= 0.0):
            raise PydanticCustomError("cross_field", "{msg}", {
                "path": where, "msg": "times must be strictly increasing"})
        self._arrays = (t, pos)
        return self

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """Times [s] (n,) and positions [m] (n, 3)."""
        assert self._arrays is not None
        return self._arrays


class ForceEndSpec(Spec):
    """Prescribed external force applied to the line end by what it is attached to."""

    kind: Literal["force"]
    force: tuple[Force, Force, Force] = Field(description="Force (Fx, Fy, Fz) on the line end.")


class BuoyEnd(Spec):
    """End attached to a named attachment point of the buoy (moves with it).

    For statics the point is placed where the buoy's initial position and orientation put it.
    """

    kind: Literal["buoy"]
    point: str = Field(description="Name of the attachment point in buoy.attachment_points.")


class CoupledEnd(Spec):
    """End moved by a host program through the coupling API (``tetherdyn.Mooring``).

    The host gives the point's position at every step and receives the force the lines exert
    on it; ends that name the same ``point`` (the fairleads of lines meeting at one point of a
    vessel) move together and their forces are summed. A MoorDyn deck's Coupled points read as
    these ends. Statics and runs without a host (``tetherdyn statics``, ``run``) hold the end at
    ``position``.
    """

    kind: Literal["coupled"]
    point: str = Field(
        description="Name of the coupled point; ends with the same name are one point (their "
                    "positions must agree).")
    position: Point3 = Field(description="Initial position (x, y, z), z up from the still-water "
                                         "level: where statics and runs without a host hold "
                                         "it.")


class VesselEnd(Spec):
    """End on a vessel whose motion a table prescribes (``vessels.<name>``): it moves with the
    vessel as a point of a rigid body."""

    kind: Literal["vessel"]
    vessel: str = Field(description="Name of the vessel in `vessels`.")
    position: Point3 = Field(description="Position (x, y, z) of the end when the vessel rests "
                                         "(zero pose).")


EndSpec = Annotated[
    AnchorEnd | FixedEnd | SinusoidalEnd | TabulatedEnd | ForceEndSpec | BuoyEnd | CoupledEnd
    | VesselEnd,
    Field(discriminator="kind"),
]
END_KINDS: tuple[str, ...] = ("anchor", "fixed", "sinusoidal", "tabulated", "force", "buoy",
                              "coupled", "vessel")


class LineSpec(Spec):
    """One mooring line between two ends; s = 0 at ``start``, s = L at ``end``."""

    name: str = Field(description="Name of the line (unique), used in outputs.")
    line_type: str = Field(description="Name of its entry in `line_types`.")
    length: Positive[Length] = Field(description="Unstretched length L.")
    n_points: Annotated[StrictInt, Field(ge=3, le=10_000)] = Field(
        41, description="Number of output/integration points along the line (thesis: 21-41).")
    start: EndSpec = Field(description="End at s = 0, by `kind`.")
    end: EndSpec = Field(description="End at s = L, by `kind`.")


def points_to_check(end: Any) -> list[tuple[str, tuple[float, float, float]]]:
    """Positions an end takes that must be on or above the seabed: ``[(key, (x, y, z))]`` [m].

    The seabed is a plane and positions move linearly between these points, so checking them
    checks the whole motion: the point of a fixed end, both extremes of a sinusoid, every row of
    a table.
    """
    if isinstance(end, AnchorEnd | FixedEnd | CoupledEnd):
        return [("position", vector3(end.position))]
    if isinstance(end, SinusoidalEnd):
        c = np.array(end.center, dtype=float)
        a = np.array(end.amplitude, dtype=float)
        hi, lo = c + a, c - a
        return [("center", (float(hi[0]), float(hi[1]), float(hi[2]))),
                ("center", (float(lo[0]), float(lo[1]), float(lo[2])))]
    if isinstance(end, TabulatedEnd):
        _, pos = end.arrays()
        key = "table" if end.table is not None else "file"
        return [(key, (float(p[0]), float(p[1]), float(p[2]))) for p in pos]
    return []


__all__ = ["AnchorEnd", "BuoyEnd", "CoupledEnd", "ElasticLawSpec", "EndSpec", "FixedEnd",
           "ForceEndSpec", "LineSpec", "LineTypeSpec", "PolynomialLawSpec", "SinusoidalEnd",
           "TableLawSpec", "TabulatedEnd", "VesselEnd", "END_KINDS", "LAW_KINDS", "points_to_check"]
