"""Physical quantities in case files: numbers or strings with units, converted to SI.

A value in a case file is either a bare number, read in the case's unit system
(``units: SI`` -> m, kg, s, N; ``units: US`` -> ft, slug, s, lbf), or a string with explicit
units (``"2.42 ft"``, ``"1.99 slug/ft^3"``, ``"30 deg"``, ``"0.5 knot"``), which overrides the
system. Angles are degrees in **both** systems (a bare heading ``30`` means 30 degrees) and
frequencies are Hz in both. Every value is converted to an SI ``float`` at validation time
(angles to radians), so the specs that :mod:`tetherdyn.model.compile` hands to the physics hold
SI floats only.

How to declare a field
----------------------
Use the ready-made ``Annotated`` types with a range wrapper; pydantic does the rest::

    from pydantic import Field
    from tetherdyn.model.spec import Spec, PositiveInt
    from tetherdyn.model.units import (Dimensionless, ForcePerLength, Length, Positive,
                                       Range)

    class LineTypeSpec(Spec):
        diameter: Positive[Length] = Field(description="Hydrodynamic diameter.")
        weight: ForcePerLength = Field(description="Submerged weight per unit length.")
        cdn: Annotated[Dimensionless, Range(ge=0.0, le=10.0)] = Field(
            1.2, description="Normal drag coefficient.")
        n_points: PositiveInt = 21      # integers: strict, no units

    Defaults are written in SI (they are not converted). Give every field a ``description``:
    ``docs/input-reference.md`` is generated from them (``python -m tetherdyn.io.docgen``),
    and the message formatting of :mod:`tetherdyn.io.errors` and the resolved output of
    :mod:`tetherdyn.model.resolve` work for any model built this way.

* ``Positive[X]`` (> 0) and ``NonNegative[X]`` (>= 0) work for any quantity type ``X``;
  ``Range(gt=, ge=, lt=, le=, text=)`` takes bounds **in SI** (radians for angles) and an
  optional ``text`` that says them in user terms (``"between -360 deg and 360 deg"``).
* A new dimension is one :class:`Dimension` entry and one line ``Name = quantity(DIM)``.
* The unit system comes from the pydantic validation context (``context={"units": "US"}``);
  :meth:`tetherdyn.model.case.Case.model_validate` sets it from the file's ``units:`` key, so
  a sub-model validated on its own is read in SI unless a context is given.

Errors are pydantic errors of type ``unit_dimension`` / ``unit_parse`` / ``out_of_range``;
:mod:`tetherdyn.io.errors` turns them into ``environment.depth: '3 s': expected a length
(e.g. '10 m', '32 ft')``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING, Annotated, Any, Literal, TypeVar

from pydantic import BeforeValidator, GetCoreSchemaHandler, ValidationInfo, WithJsonSchema
from pydantic_core import PydanticCustomError, core_schema

if TYPE_CHECKING:  # pragma: no cover
    import pint

UnitSystem = Literal["SI", "US"]
UNIT_SYSTEMS: tuple[str, ...] = ("SI", "US")

#: Units whose presence makes a string an angle (pint counts angles as dimensionless).
_ANGLE_UNITS = frozenset({"degree", "radian", "arcminute", "arcsecond", "turn", "revolution",
                          "grade", "gon", "milliradian", "revolutions_per_minute"})


@lru_cache(maxsize=1)
def ureg() -> pint.UnitRegistry:
    """The single, lazily created pint registry of tetherdyn."""
    import pint

    return pint.UnitRegistry()


@dataclass(frozen=True)
class Dimension:
    """A physical dimension a field may have, with its unit in each system.

    Parameters
    ----------
    name : str
        Name used in messages ("length").
    si : str
        SI unit (pint syntax); values are stored in it.
    us : str
        Unit of a bare number under ``units: US``.
    examples : str
        Example strings for error messages.
    display : str
        How the SI unit is written in docs and resolved output.
    """

    name: str
    si: str
    us: str
    examples: str
    display: str

    def bare_unit(self, system: str) -> str:
        """Unit of a bare number in ``system``."""
        return self.us if system == "US" else self.si

    def bare_display(self, system: str) -> str:
        """Display form of the unit of a bare number in ``system``."""
        return self.us.replace("**", "^") if system == "US" else self.display


LENGTH = Dimension("length", "m", "ft", "'10 m', '32 ft'", "m")
MASS = Dimension("mass", "kg", "slug", "'5 kg', '0.53 slug'", "kg")
TIME = Dimension("time", "s", "s", "'3 s', '0.5 min'", "s")
FREQUENCY = Dimension("frequency (Hz)", "Hz", "Hz", "'0.05 Hz', '1.5 1/s'", "Hz")
DENSITY = Dimension("density", "kg/m**3", "slug/ft**3", "'1025 kg/m^3', '1.99 slug/ft^3'",
                    "kg/m^3")
VELOCITY = Dimension("velocity", "m/s", "ft/s", "'1.2 m/s', '0.5 knot', '2 ft/s'", "m/s")
ACCELERATION = Dimension("acceleration", "m/s**2", "ft/s**2", "'9.81 m/s^2', '32.2 ft/s^2'",
                         "m/s^2")
FORCE = Dimension("force", "N", "lbf", "'10 kN', '3 lbf'", "N")
FORCE_PER_LENGTH = Dimension("force per length", "N/m", "lbf/ft", "'50 N/m', '0.00072 lbf/ft'",
                             "N/m")
MASS_PER_LENGTH = Dimension("mass per length", "kg/m", "slug/ft", "'80 kg/m', '0.1 slug/ft'",
                            "kg/m")
AREA = Dimension("area", "m**2", "ft**2", "'0.01 m^2', '6.57e-5 ft^2'", "m^2")
VOLUME = Dimension("volume", "m**3", "ft**3", "'1 m^3', '0.75 ft^3'", "m^3")
MOMENT_OF_INERTIA = Dimension("moment of inertia", "kg*m**2", "slug*ft**2",
                              "'1e4 kg*m^2', '0.2 slug*ft^2'", "kg*m^2")
STIFFNESS = Dimension("stiffness (force per length)", "N/m", "lbf/ft", "'1e5 N/m', '20 lbf/ft'",
                      "N/m")
PRESSURE = Dimension("pressure (or modulus)", "Pa", "lbf/ft**2", "'200 GPa', '150 psi'", "Pa")
FOUNDATION_STIFFNESS = Dimension(
    "foundation stiffness (force per length of line per metre of penetration)", "N/m**2",
    "lbf/ft**2", "'1e6 N/m^2', '20000 lbf/ft^2'", "N/m^2")
FOUNDATION_DAMPING = Dimension(
    "foundation damping (force per length of line per unit velocity)", "N*s/m**2",
    "lbf*s/ft**2", "'1e4 N*s/m^2', '200 lbf*s/ft^2'", "N*s/m^2")
ANGLE = Dimension("angle", "rad", "deg", "'30 deg', '0.5 rad'", "rad")
DIMENSIONLESS = Dimension("dimensionless number", "", "", "'1.2', '5 %'", "-")

# Angles: a bare number means degrees in both systems.
_BARE_OVERRIDE = {"angle": "deg"}


def _is_number(value: object) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _system(info: ValidationInfo | None) -> str:
    ctx = info.context if info is not None else None
    if isinstance(ctx, dict):
        system = ctx.get("units", "SI")
        if system in UNIT_SYSTEMS:
            return str(system)
    return "SI"


def to_si(value: object, dim: Dimension, system: str = "SI") -> float:
    """Convert a case-file value (number or unit string) of dimension ``dim`` to SI.

    Parameters
    ----------
    value : float or str
        Bare number (read in ``system``) or string with units.
    dim : Dimension
        Expected dimension.
    system : {"SI", "US"}
        Meaning of bare numbers.

    Returns
    -------
    float
        Value in the SI unit of ``dim`` (radians for angles, Hz for frequencies).

    Raises
    ------
    pydantic_core.PydanticCustomError
        ``unit_type``, ``unit_parse`` or ``unit_dimension``.
    """
    reg = ureg()
    bare = _BARE_OVERRIDE.get(dim.name, dim.bare_unit(system))
    if _is_number(value):
        mag = float(value)  # type: ignore[arg-type]
        return float(reg.Quantity(mag, bare).to(dim.si).magnitude) if bare != dim.si else mag
    if not isinstance(value, str):
        raise PydanticCustomError(
            "unit_type", "expected a number or a string with units (e.g. {examples})",
            {"examples": dim.examples})
    import pint

    try:
        q: Any = reg.Quantity(value.strip())
    except (pint.PintError, AssertionError, ValueError, TypeError, SyntaxError, AttributeError):
        raise PydanticCustomError(
            "unit_parse", "cannot read a {dimension} from this (e.g. {examples})",
            {"dimension": dim.name, "examples": dim.examples}) from None
    if not isinstance(q, pint.Quantity) or not _is_number(q.magnitude):
        raise PydanticCustomError(
            "unit_parse", "cannot read a {dimension} from this (e.g. {examples})",
            {"dimension": dim.name, "examples": dim.examples})
    names = {name for name, _ in q.unit_items()}
    if not names:  # a number written as a string: same as a bare number
        return to_si(float(q.magnitude), dim, system)
    has_angle = bool(names & _ANGLE_UNITS)
    if dim is ANGLE and not has_angle or dim is not ANGLE and has_angle:
        raise PydanticCustomError(
            "unit_dimension", "expected a{n} {dimension} (e.g. {examples})",
            {"n": "n" if dim.name[0] in "aeiou" else "", "dimension": dim.name,
             "examples": dim.examples})
    try:
        return float(q.to(dim.si if dim.si else "dimensionless").magnitude)
    except pint.DimensionalityError:
        raise PydanticCustomError(
            "unit_dimension", "expected a{n} {dimension} (e.g. {examples})",
            {"n": "n" if dim.name[0] in "aeiou" else "", "dimension": dim.name,
             "examples": dim.examples}) from None


class _Converter:
    """BeforeValidator body: case-file value -> SI float, unit system from the context."""

    def __init__(self, dim: Dimension) -> None:
        self.dim = dim

    def __call__(self, value: Any, info: ValidationInfo) -> float:
        return to_si(value, self.dim, _system(info))


def _json_schema(dim: Dimension) -> dict[str, Any]:
    bare = "degrees" if dim is ANGLE else (
        f"{dim.display} (SI) or {dim.bare_display('US')} (US)" if dim.si != dim.us else dim.display)
    return {
        "anyOf": [{"type": "number"}, {"type": "string"}],
        "description": f"{dim.name}; a bare number is in {bare}, a string carries its unit "
                       f"(e.g. {dim.examples})",
        "x-dimension": dim.name,
    }


def quantity(dim: Dimension) -> Any:
    """The ``Annotated`` type of a field holding a quantity of dimension ``dim``."""
    return Annotated[float, BeforeValidator(_Converter(dim)), WithJsonSchema(_json_schema(dim)),
                     dim]


Length = quantity(LENGTH)
Mass = quantity(MASS)
Time = quantity(TIME)
Frequency = quantity(FREQUENCY)
Density = quantity(DENSITY)
Velocity = quantity(VELOCITY)
Acceleration = quantity(ACCELERATION)
Force = quantity(FORCE)
ForcePerLength = quantity(FORCE_PER_LENGTH)
MassPerLength = quantity(MASS_PER_LENGTH)
Area = quantity(AREA)
Volume = quantity(VOLUME)
MomentOfInertia = quantity(MOMENT_OF_INERTIA)
Stiffness = quantity(STIFFNESS)
Pressure = quantity(PRESSURE)
FoundationStiffness = quantity(FOUNDATION_STIFFNESS)
FoundationDamping = quantity(FOUNDATION_DAMPING)
Angle = quantity(ANGLE)
Dimensionless = quantity(DIMENSIONLESS)


def _fmt(x: float) -> str:
    return f"{x:g}"


@dataclass(frozen=True)
class Range:
    """Bounds on a field, in SI (radians for angles), checked after conversion.

    ``text`` says the bounds in user terms for messages and docs; by default it is built from
    the bounds themselves (right for zero bounds and dimensionless numbers).
    """

    gt: float | None = None
    ge: float | None = None
    lt: float | None = None
    le: float | None = None
    text: str | None = None

    def describe(self) -> str:
        """Human-readable statement of the bounds (``"must be > 0"``)."""
        if self.text:
            return self.text
        parts = []
        if self.gt is not None:
            parts.append(f"> {_fmt(self.gt)}")
        if self.ge is not None:
            parts.append(f">= {_fmt(self.ge)}")
        if self.lt is not None:
            parts.append(f"< {_fmt(self.lt)}")
        if self.le is not None:
            parts.append(f"<= {_fmt(self.le)}")
        if len(parts) == 2 and self.ge is not None and self.le is not None:
            return f"must be in [{_fmt(self.ge)}, {_fmt(self.le)}]"
        return "must be " + " and ".join(parts)

    def __get_pydantic_core_schema__(self, source: Any, handler: GetCoreSchemaHandler
                                     ) -> core_schema.CoreSchema:
        # Used as ``Annotated[X, Range(...)]`` metadata: check after X's own validation.
        return core_schema.no_info_after_validator_function(self, handler(source))

    def __call__(self, value: float) -> float:
        ok = math.isfinite(value) if isinstance(value, float) else True
        if self.gt is not None and not value > self.gt:
            ok = False
        if self.ge is not None and not value >= self.ge:
            ok = False
        if self.lt is not None and not value < self.lt:
            ok = False
        if self.le is not None and not value <= self.le:
            ok = False
        if not ok:
            raise PydanticCustomError("out_of_range", "{allowed}", {"allowed": self.describe()})
        return value


def bounded(tp: Any, rng: Range) -> Any:
    """``tp`` with the bounds ``rng``: the same as ``Annotated[tp, rng]``."""
    return Annotated[tp, rng]


T = TypeVar("T")
#: ``Positive[Length]``: a length > 0.
Positive = Annotated[T, Range(gt=0.0)]
#: ``NonNegative[Time]``: a time >= 0.
NonNegative = Annotated[T, Range(ge=0.0)]

#: A heading (direction of travel, counter-clockwise from +x): degrees, within one turn each way.
Heading = bounded(Angle, Range(ge=-2.0 * math.pi, le=2.0 * math.pi,
                               text="must be between -360 deg and 360 deg"))


#: A point or displacement (x, y, z), each a length.
Point3 = tuple[Length, Length, Length]  # type: ignore[valid-type]
#: A force vector (Fx, Fy, Fz).
Force3 = tuple[Force, Force, Force]  # type: ignore[valid-type]
#: A velocity vector (ux, uy, uz).
Velocity3 = tuple[Velocity, Velocity, Velocity]  # type: ignore[valid-type]
#: A dimensionless coefficient in [0, 100] (drag, added mass).
Coefficient = bounded(Dimensionless, Range(ge=0.0, le=100.0))
#: A coefficient of either sign in [-100, 100] (coupled added mass).
SignedCoefficient = bounded(Dimensionless, Range(ge=-100.0, le=100.0))
#: An angle within one turn each way (phases, roll/pitch/yaw); bare numbers in degrees.
TurnAngle = bounded(Angle, Range(ge=-2.0 * math.pi, le=2.0 * math.pi,
                                 text="must be between -360 deg and 360 deg"))


def vector3(v: Any) -> tuple[float, float, float]:
    """A validated 3-vector of SI floats (a case field's list of three quantities) as a tuple."""
    return (float(v[0]), float(v[1]), float(v[2]))


def dimension_of(metadata: list[Any]) -> Dimension | None:
    """The :class:`Dimension` in a field's metadata, if it is a quantity."""
    for m in metadata:
        if isinstance(m, Dimension):
            return m
    return None


def range_of(metadata: list[Any]) -> Range | None:
    """The :class:`Range` in a field's metadata, if any."""
    for m in metadata:
        if isinstance(m, Range):
            return m
    return None
