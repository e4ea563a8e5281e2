"""Line types, lines and the seabed compiled into the physics objects of :mod:`tetherdyn.cable`.

The only place where the names of the ``line_types:`` / ``lines:`` sections (``kind: anchor``,
``kind: polynomial``, a line type's name, a buoy attachment point's name) become
:class:`~tetherdyn.cable.LineType`, the laws and the end classes. Checks that need more than
one section (the named line type and attachment point exist, ends above the seabed, a line
that can reach between its ends) raise :class:`~tetherdyn.errors.InputError` with the case key
path (``lines[1].line_type``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from tetherdyn.cable import (
    ElasticLaw,
    ExternalEnd,
    FixedEnd,
    ForceEnd,
    LineType,
    PolynomialLaw,
    Seabed,
    SinusoidalMotion,
    TableLaw,
    TabulatedMotion,
)
from tetherdyn.errors import InputError
from tetherdyn.model.compile_buoy import initial_attachment_positions
from tetherdyn.model.lines import (
    AnchorEnd,
    BuoyEnd,
    ElasticLawSpec,
    ForceEndSpec,
    LineTypeSpec,
    PolynomialLawSpec,
    SinusoidalEnd,
    TableLawSpec,
    TabulatedEnd,
    points_to_check,
)
from tetherdyn.model.lines import FixedEnd as FixedEndSpec
from tetherdyn.model.spec import did_you_mean

if TYPE_CHECKING:  # pragma: no cover
    from tetherdyn.cable.ends import End
    from tetherdyn.model.case import Case


@dataclass(frozen=True, eq=False)
class BuoyAttachedEnd(ExternalEnd):
    """A line end on a buoy attachment point: an :class:`~tetherdyn.cable.ExternalEnd` placed at
    the point's initial position, which records which point it is (for the coupling layer).

    Attributes
    ----------
    position : ndarray
        Initial global position of the attachment point [m], (3,).
    attachment : int
        Index of the point in :attr:`tetherdyn.buoy.BuoySpec.attachment_points`.
    point : str
        Its name in the case file.
    """

    attachment: int = 0
    point: str = ""


class CompiledLine(NamedTuple):
    """One line ready for :func:`tetherdyn.cable.solve_line_statics` (SI)."""

    name: str
    line_type: LineType
    length: float
    start: End
    end: End
    n_points: int


def compile_law(spec: Any) -> ElasticLaw | PolynomialLaw | TableLaw:
    """The physics constitutive law of a law spec."""
    if isinstance(spec, ElasticLawSpec):
        return ElasticLaw(spec.ea)
    if isinstance(spec, PolynomialLawSpec):
        return PolynomialLaw(tuple(spec.coefficients), max_strain=spec.max_strain)
    if isinstance(spec, TableLawSpec):
        e, t = spec.arrays()
        return TableLaw(e, t)
    raise TypeError(f"not a law spec: {type(spec).__name__}")  # pragma: no cover


def compile_line_type(spec: LineTypeSpec, name: str = "") -> LineType:
    """The physics :class:`~tetherdyn.cable.LineType` of ``line_types.<name>``."""
    try:
        return LineType(diameter=spec.diameter, mass_per_length=spec.mass_per_length,
                        cdn=spec.cdn, cdt=spec.cdt, can=spec.can, cat=spec.cat,
                        law=compile_law(spec.law), weight_per_length=spec.weight_per_length)
    except InputError as exc:
        sub = exc.field.removeprefix("line_type.")
        raise InputError(f"line_types.{name}.{sub}", exc.value, exc.allowed) from None


def compile_seabed(case: Case) -> Seabed | None:
    """The physics :class:`~tetherdyn.cable.Seabed` (``None``: no seabed contact)."""
    sb = case.environment.seabed
    if sb is None:
        return None
    return Seabed(stiffness=sb.stiffness, damping=sb.damping, friction=sb.friction,
                  friction_velocity=sb.friction_velocity, slope=sb.slope, contact=sb.contact)


def seabed_z(case: Case, x: float) -> float:
    """Height of the seabed (or of the bottom, without seabed contact) at x [m]."""
    sb = case.environment.seabed
    depth = case.environment.depth
    return -depth if sb is None else sb.z_at(x, depth)


def _buoy_end(spec: BuoyEnd, case: Case, field: str) -> BuoyAttachedEnd:
    if case.buoy is None:
        raise InputError(f"{field}.kind", "buoy", "an end of kind 'buoy' needs a buoy section")
    names = list(case.buoy.attachment_points)
    if spec.point not in names:
        listed = ", ".join(names) if names else "none defined"
        raise InputError(f"{field}.point", spec.point,
                         f"unknown attachment point{did_you_mean(spec.point, names)} "
                         f"(buoy.attachment_points: {listed})")
    pos = initial_attachment_positions(case.buoy)[spec.point]
    return BuoyAttachedEnd(pos, attachment=names.index(spec.point), point=spec.point)


def compile_end(spec: Any, case: Case, field: str) -> End:
    """The physics end of an end spec; ``field`` is its key path (``lines[0].start``)."""
    for key, p in points_to_check(spec):
        zb = seabed_z(case, p[0])
        if p[2] < zb - 1e-9 * max(1.0, abs(zb)):
            what = "seabed" if case.environment.seabed is not None else "bottom (z = -depth)"
            moves = "" if isinstance(spec, AnchorEnd | FixedEndSpec) else "the end moves to "
            raise InputError(f"{field}.{key}", tuple(float(v) for v in p),
                             f"{moves}a point below the {what}: positions must have "
                             f"z >= {zb:.6g} m there")
    if isinstance(spec, AnchorEnd | FixedEndSpec):
        return FixedEnd(spec.position)
    if isinstance(spec, SinusoidalEnd):
        return SinusoidalMotion(spec.center, spec.amplitude, spec.period, phase=spec.phase)
    if isinstance(spec, TabulatedEnd):
        t, pos = spec.arrays()
        return TabulatedMotion(t, pos)
    if isinstance(spec, ForceEndSpec):
        return ForceEnd(spec.force)
    if isinstance(spec, BuoyEnd):
        return _buoy_end(spec, case, field)
    raise TypeError(f"not an end spec: {type(spec).__name__}")  # pragma: no cover


def _position0(end: End) -> np.ndarray | None:
    if isinstance(end, ForceEnd):
        return None
    return np.asarray(end.position_at(0.0), dtype=float)


def compile_line(case: Case, index: int) -> CompiledLine:
    """Line ``lines[index]`` of the case, compiled (SI).

    Raises
    ------
    tetherdyn.errors.InputError
        With the case key path: unknown line type (with a suggestion), end below the seabed,
        unknown buoy attachment point, two force ends, or ends farther apart than the line can
        reach at its law's largest strain.
    """
    spec = case.lines[index]
    field = f"lines[{index}]"
    types = list(case.line_types)
    if spec.line_type not in case.line_types:
        listed = ", ".join(types) if types else "none defined"
        raise InputError(f"{field}.line_type", spec.line_type,
                         f"unknown line type{did_you_mean(spec.line_type, types)} "
                         f"(line_types: {listed})")
    lt = compile_line_type(case.line_types[spec.line_type], spec.line_type)
    start = compile_end(spec.start, case, f"{field}.start")
    end = compile_end(spec.end, case, f"{field}.end")
    p0, p1 = _position0(start), _position0(end)
    if p0 is None and p1 is None:
        raise InputError(f"{field}.end.kind", "force", "at least one end with a prescribed "
                         "position (two force ends leave the line free to drift)")
    if p0 is not None and p1 is not None:
        dist = float(np.linalg.norm(p1 - p0))
        emax = lt.law.max_strain
        if dist > spec.length * (1.0 + emax) or not math.isfinite(dist):
            raise InputError(f"{field}.length", spec.length,
                             f"too short: the ends are {dist:.6g} m apart at t = 0, more than "
                             f"L (1 + {emax:g}) with the largest strain of line type "
                             f"'{spec.line_type}'")
    return CompiledLine(spec.name, lt, spec.length, start, end, spec.n_points)


def compile_lines(case: Case) -> list[CompiledLine]:
    """Every line of the case: ``[(name, LineType, length, start, end, n_points), ...]``."""
    return [compile_line(case, i) for i in range(len(case.lines))]
