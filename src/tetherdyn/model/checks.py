"""Checks the schema cannot make: they compile parts of a validated case.

* the buoy compiles (:func:`tetherdyn.model.compile_buoy.build_buoy_spec`, with its added-mass
  coefficients resolved): centre of gravity inside the hull, attachment points on the hull,
  positive-definite inertia, the coefficients the added-mass source needs;
* line names are unique; the ends naming one coupled point (``kind: coupled``) are at one
  position (:func:`coupled_point_problems`);
* each line compiles (:func:`tetherdyn.model.compile_lines.compile_line`): its line type and
  buoy attachment point exist, its ends are on or above the seabed, it can reach between its
  ends (:func:`~tetherdyn.model.compile_lines.line_reach`), at least one end has a prescribed
  position;
* physical plausibility (:func:`plausibility_problems`), each an **error** where no result can
  be right or a **warning** where a result is suspect:

  ============================================ ======== ====================================
  rule                                         severity key path
  ============================================ ======== ====================================
  a value is NaN or infinite (loads, points,   error    the value's own key
  tables, files read by the schema)
  an anchor above the still-water level        error    ``lines[i].start.position``
  (z > 1e-9 max(1, depth))
  the buoy sinks: weight > fully submerged     error    ``buoy.mass``
  buoyancy plus upward loads, and no line can
  hold it up (see :func:`sinking_problems`)
  heavier than its buoyancy, held by a line    warning  ``buoy.mass``
  buoy mass below :data:`MIN_BUOY_MASS`        warning  ``buoy.mass``
  axial stiffness above :data:`MAX_AXIAL_      warning  ``line_types.<t>.law.ea`` (or
  STIFFNESS`                                            ``.coefficients``, ``.tension``)
  time step above a quarter of the shortest    warning  ``solver.time_step``
  forcing period (waves, moving ends, loads)
  a line stretched at t = 0 beyond the strain  warning  ``lines[i].length``
  of the largest static pull on it
  ============================================ ======== ====================================

  The other plausibility errors are the compile checks above (an end below the seabed, a line
  too short to reach its ends even at the strain of 10 times the largest pull on it), the
  breaking limit of a stream-function wave (:func:`tetherdyn.model.environment.
  breaking_height`, a schema check) and a wave record's samples
  (:func:`tetherdyn.model.compile.record_problems`, when the record is read).

:func:`case_problems` collects every **error** (a problem of the buoy is reported alone, the
lines' checks are made once the buoy passes) and gives each **warning** to the logger
``tetherdyn.checks`` (level WARNING, text ``warning: <message>``): with no logging configured,
Python prints it on stderr, so ``tetherdyn check`` and ``tetherdyn run`` show it before their
own output. :func:`check_case` returns both as :class:`Problem` objects with a severity;
:func:`case_warnings` the warnings' messages.

The buoy check needs the buoy section only: :func:`with_section_problems` makes it on a case
whose schema fails elsewhere, so that its problem is reported with the schema's.

Messages have the form ``key.path: value: what is allowed``, like the schema's; values from the
physics are in SI, marked ``(SI)``.
"""

from __future__ import annotations

import logging
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
from pydantic import BaseModel, ValidationError

from tetherdyn.errors import InputError
from tetherdyn.model.buoy import BuoySection, ConstantLoad, SinusoidalLoad, TableLoad
from tetherdyn.model.case import Case, validation_context
from tetherdyn.model.compile_buoy import build_buoy_spec, hull_dimensions
from tetherdyn.model.compile_lines import (
    CompiledLine,
    compile_law,
    compile_line,
    end_position0,
    line_reach,
    seabed_z,
)
from tetherdyn.model.environment import (
    AiryWaves,
    JonswapSea,
    PiersonMoskowitzSea,
    RecordedSea,
    Stokes5Waves,
    StreamFunctionWaves,
)
from tetherdyn.model.lines import (
    AnchorEnd,
    BuoyEnd,
    CoupledEnd,
    ElasticLawSpec,
    FixedEnd,
    ForceEndSpec,
    PolynomialLawSpec,
    SinusoidalEnd,
    TabulatedEnd,
)
from tetherdyn.model.spec import physics_message, show
from tetherdyn.model.units import vector3

__all__ = ["MAX_AXIAL_STIFFNESS", "MIN_BUOY_MASS", "Problem", "TIME_STEP_FRACTION",
           "buoy_problems", "case_problems", "case_warnings", "check_case", "format_input_error",
           "plausibility_problems", "sinking_problems", "with_section_problems"]

#: Where warnings go (see the module docstring).
logger = logging.getLogger("tetherdyn.checks")

#: Largest plausible axial stiffness of a line [N]: 40 times a steel tendon of 1 m diameter and
#: 40 mm wall (EA = 2.1e11 Pa x 0.126 m^2 = 2.6e10 N), the stiffest tether in service.
MAX_AXIAL_STIFFNESS = 1e12
#: Smallest plausible buoy mass [kg] (a 12 mm hollow plastic ball is about 1 g).
MIN_BUOY_MASS = 1e-3
#: A time step longer than this fraction of the shortest forcing period is suspect [-].
TIME_STEP_FRACTION = 0.25

Severity = Literal["error", "warning"]


@dataclass(frozen=True)
class Problem:
    """One problem of a case.

    Attributes
    ----------
    severity : {"error", "warning"}
        ``error``: no result can be right, the case is refused; ``warning``: a result is
        suspect, the case runs.
    key : str
        Key path of the value (``lines[0].start.position``).
    message : str
        ``key: value: what is allowed`` (values from the physics in SI, marked ``(SI)``).
    """

    severity: Severity
    key: str
    message: str

    def __str__(self) -> str:
        return self.message


def _plain(value: Any) -> Any:
    """A value with numpy arrays and scalars as Python lists and floats (for messages)."""
    if hasattr(value, "tolist"):
        value = value.tolist()
    if isinstance(value, tuple | list):
        return [_plain(v) for v in value]
    return value


def _shown(value: Any) -> str:
    """A value for a message: numbers as ``%g`` (``nan``, ``inf``), lists of them in brackets."""
    if isinstance(value, list) and value and all(_is_number(x) for x in value):
        return "[" + ", ".join(f"{float(x):g}" for x in value) + "]"
    return show(value)


def format_input_error(exc: InputError) -> str:
    """``field: value: allowed``; numeric values (from the physics, SI) are marked ``(SI)``."""
    v = _plain(exc.value)
    si = "" if isinstance(v, str) else " (SI)"
    return f"{exc.field}: {_shown(v)}{si}: {exc.allowed}"


def _problem(severity: Severity, key: str, value: Any, allowed: str) -> Problem:
    return Problem(severity, key, format_input_error(InputError(key, value, allowed)))


def buoy_problems(section: BuoySection | None, base_dir: str | Path | None = None) -> list[str]:
    """The physics problem of a schema-valid buoy section (empty: none, or no buoy).

    ``base_dir`` is the folder of the case file (a relative capytaine cache resolves against
    it). The message is ``buoy.<key path>: <value> (SI): <what is allowed>``. Non-finite values
    (:func:`nonfinite_problems`) are reported instead of the physics' view of them.
    """
    if section is None:
        return []
    bad = nonfinite_problems(section, "buoy")
    if bad:
        return [p.message for p in bad]
    try:
        build_buoy_spec(section, base_dir, resolve_added_mass=True)
    except InputError as exc:
        return [f"{exc.field}: {physics_message(exc)}"]
    return []


def check_case(case: Case) -> list[Problem]:
    """Every problem of a schema-valid case that the schema cannot see, errors and warnings.

    A problem of the buoy is reported alone: the lines' checks are made once the buoy passes;
    non-finite values are reported alone too (every other check would see them).
    """
    bad = nonfinite_problems(case)
    if bad:
        return bad
    buoy = buoy_problems(case.buoy, case.base_dir)
    if buoy:
        # the lines' buoy ends are placed by the buoy: their checks would repeat its problem
        return [Problem("error", _key_of(m), m) for m in buoy]
    out: list[Problem] = []
    seen: dict[str, int] = {}
    compiled: dict[int, CompiledLine] = {}
    for i, line in enumerate(case.lines):
        if line.name in seen:
            out.append(Problem("error", f"lines[{i}].name",
                               f"lines[{i}].name: {show(line.name)}: duplicate name (also "
                               f"lines[{seen[line.name]}]); line names must be unique"))
        seen.setdefault(line.name, i)
        try:
            compiled[i] = compile_line(case, i)
        except InputError as exc:
            out.append(Problem("error", exc.field, format_input_error(exc)))
    return out + coupled_point_problems(case) + plausibility_problems(case, compiled)


def coupled_point_problems(case: Case) -> list[Problem]:
    """An error for every ``kind: coupled`` end whose point another end names at another
    position: the ends of one coupled point are one point (tolerance 1e-9 max(1, depth) m)."""
    tol = 1e-9 * max(1.0, case.environment.depth)
    first: dict[str, tuple[str, tuple[float, float, float]]] = {}
    out = []
    for i, line in enumerate(case.lines):
        for which, end in (("start", line.start), ("end", line.end)):
            if not isinstance(end, CoupledEnd):
                continue
            key, pos = f"lines[{i}].{which}", vector3(end.position)
            if end.point not in first:
                first[end.point] = (key, pos)
            elif max(abs(a - b) for a, b in zip(pos, first[end.point][1], strict=True)) > tol:
                k0, p0 = first[end.point]
                out.append(_problem(
                    "error", f"{key}.position", list(pos),
                    f"the position of coupled point {end.point!r} as {k0}.position gives it, "
                    f"{list(p0)}: ends naming one point are one point"))
    return out


def case_problems(case: Case) -> list[str]:
    """Every error of a schema-valid case that the schema cannot see (empty: none).

    The warnings of :func:`check_case` go to :data:`logger` (see the module docstring); a
    problem of the buoy is reported alone: the lines' checks are made once the buoy passes.
    """
    problems = check_case(case)
    for p in problems:
        if p.severity == "warning":
            logger.warning("warning: %s", p.message)
    return [p.message for p in problems if p.severity == "error"]


def case_warnings(case: Case) -> list[str]:
    """The warnings of :func:`check_case` (messages), without logging them."""
    return [p.message for p in check_case(case) if p.severity == "warning"]


# -- plausibility -----------------------------------------------------------------------------

def _is_number(x: Any) -> bool:
    return isinstance(x, int | float | np.floating | np.integer) and not isinstance(x, bool)


def nonfinite_problems(obj: Any, path: str = "") -> list[Problem]:
    """An error for every NaN or infinite number in a validated section, at its key path.

    A list of numbers (a point, a force, a table row) is reported whole, at its own key; the
    tables a section read from a file (``lines[i].start.file``) at the file's key.
    """
    if isinstance(obj, BaseModel):
        out: list[Problem] = []
        for name in type(obj).model_fields:
            out += nonfinite_problems(getattr(obj, name), f"{path}.{name}" if path else name)
        if isinstance(obj, TabulatedEnd) and obj.file is not None:
            t, pos = obj.arrays()
            if not (np.all(np.isfinite(t)) and np.all(np.isfinite(pos))):
                out.append(_problem("error", f"{path}.file", obj.file,
                                    "the file has NaN or infinite values; every time and "
                                    "position must be a finite number"))
        return out
    if isinstance(obj, dict):
        return [p for k, v in obj.items() for p in nonfinite_problems(v, f"{path}.{k}")]
    if isinstance(obj, list | tuple):
        if obj and all(_is_number(x) for x in obj):
            if all(math.isfinite(float(x)) for x in obj):
                return []
            return [_problem("error", path, list(obj),
                             "must be finite numbers (no NaN or infinity)")]
        return [p for i, v in enumerate(obj) for p in nonfinite_problems(v, f"{path}[{i}]")]
    if _is_number(obj) and not math.isfinite(float(obj)):
        return [_problem("error", path, float(obj), "must be a finite number (no NaN or "
                                                    "infinity)")]
    return []


def plausibility_problems(case: Case, compiled: dict[int, CompiledLine] | None = None
                          ) -> list[Problem]:
    """The plausibility errors and warnings of a case whose lines and buoy compile.

    ``compiled`` holds the lines that compile (by index), as :func:`check_case` found them;
    ``None``: they are compiled here, and those that do not compile are skipped (their error is
    :func:`check_case`'s).
    """
    if compiled is None:
        compiled = {}
        for i in range(len(case.lines)):
            try:
                compiled[i] = compile_line(case, i)
            except InputError:
                pass
    out = _anchor_problems(case)
    out += _stiffness_problems(case)
    out += _stretch_problems(case, compiled)
    if case.buoy is not None:
        out += sinking_problems(case)
        if case.buoy.mass < MIN_BUOY_MASS:
            out.append(_problem(
                "warning", "buoy.mass", case.buoy.mass,
                f"a buoy lighter than {MIN_BUOY_MASS:g} kg (a 12 mm hollow ball): check the "
                "unit of the mass (slug under units: US); a near-massless body makes the "
                "buoy's equations stiff"))
    out += _time_step_problems(case)
    return out


def _anchor_problems(case: Case) -> list[Problem]:
    """An anchor above the still-water level is an error (the seabed side: compile_end)."""
    tol = 1e-9 * max(1.0, case.environment.depth)
    out = []
    for i, line in enumerate(case.lines):
        for which, end in (("start", line.start), ("end", line.end)):
            if isinstance(end, AnchorEnd) and end.position[2] > tol:
                out.append(_problem(
                    "error", f"lines[{i}].{which}.position", list(end.position),
                    f"an anchor above the still-water level (z = {end.position[2]:.6g} m > 0): "
                    "an anchor must be in the water, z <= 0 (a support above the water is "
                    "kind: fixed)"))
    return out


def _stiffness_problems(case: Case) -> list[Problem]:
    """A line type stiffer than :data:`MAX_AXIAL_STIFFNESS` is suspect."""
    out = []
    for name, lt in case.line_types.items():
        law = lt.law
        if isinstance(law, ElasticLawSpec):
            key, ea = "ea", law.ea
        elif isinstance(law, PolynomialLawSpec):
            key, ea = "coefficients", float(law.coefficients[0])
        else:
            key, ea = "tension", float(compile_law(law).tangent_stiffness())
        if ea > MAX_AXIAL_STIFFNESS:
            out.append(_problem(
                "warning", f"line_types.{name}.law.{key}", ea,
                f"an axial stiffness EA of {ea:.3g} N, above {MAX_AXIAL_STIFFNESS:g} N: stiffer "
                "than any mooring line or tendon (a steel tendon 1 m across with a 40 mm wall "
                "has 2.6e10 N); check the unit (EA is a force: N, kN, lbf), and expect the "
                "line's axial waves to need tiny time steps"))
    return out


def _stretch_problems(case: Case, compiled: dict[int, CompiledLine]) -> list[Problem]:
    """A line that must stretch at t = 0 beyond the strain of the largest static pull on it.

    It can reach (:func:`~tetherdyn.model.compile_lines.line_reach` refuses the lines that
    cannot), but only by a tension no static load gives: a warning.
    """
    out = []
    for i, line in sorted(compiled.items()):
        p0, p1 = end_position0(line.start), end_position0(line.end)
        if p0 is None or p1 is None:
            continue
        reach = line_reach(case, i, line.line_type, p0, p1)
        if reach.scale is None or reach.strain <= 0.0 or reach.tension <= reach.scale:
            continue
        out.append(_problem(
            "warning", f"lines[{i}].length", line.length,
            f"the ends are {reach.distance:.6g} m apart at t = 0: the line must stretch by "
            f"{100.0 * reach.strain:.3g} % to reach, a tension of {reach.tension:.3g} N, more "
            f"than the largest static pull on it ({reach.scale:.3g} N: the line's weight, the "
            "buoy's buoyancy and weight, its loads and drag); check the length and the units "
            "of the law"))
    return out


def _upward_capacity(section: BuoySection) -> float:
    """The largest upward force the buoy's concentrated loads can give [N] (any time)."""
    up = 0.0
    for ld in section.concentrated_loads:
        body = ld.frame == "body"
        if isinstance(ld, ConstantLoad):
            f = vector3(ld.force)
            up += float(np.linalg.norm(f)) if body else max(f[2], 0.0)
        elif isinstance(ld, SinusoidalLoad):
            f, a = vector3(ld.force), vector3(ld.amplitude)
            if body:
                up += float(np.linalg.norm(f)) + float(np.linalg.norm(a))
            else:
                up += max(f[2] + abs(a[2]), 0.0)
        elif isinstance(ld, TableLoad):
            rows = np.asarray(ld.table, dtype=float)
            up += float(np.max(np.linalg.norm(rows[:, 1:4], axis=1)) if body
                        else max(float(np.max(rows[:, 3])), 0.0))
    return up


def _holds_up(case: Case, end: Any, length: float) -> tuple[bool, float]:
    """Whether the far end of a line on the buoy can hold the buoy up: ``(holds, lift)``.

    A positioned end (anchor, fixed, moving) holds it when the buoy, hanging below it on the
    unstretched line, stays above the seabed: ``z_end - L > z_seabed``. A force end lifts it by
    its upward component.
    """
    if isinstance(end, ForceEndSpec):
        return False, max(vector3(end.force)[2], 0.0)
    if isinstance(end, AnchorEnd | FixedEnd | CoupledEnd):
        x, _, z = vector3(end.position)
    elif isinstance(end, SinusoidalEnd):
        x, _, z = vector3(end.center)
        z += abs(vector3(end.amplitude)[2])
    elif isinstance(end, TabulatedEnd):
        _, pos = end.arrays()
        x, _, z = vector3(pos[int(np.argmax(pos[:, 2]))])
    else:
        return False, 0.0
    return z - length > seabed_z(case, x), 0.0


def sinking_problems(case: Case) -> list[Problem]:
    """The buoy heavier than it can float (the rule of the ``buoy.mass`` error and warning).

    Weight m g against the fully submerged buoyancy rho g V of the hull plus the largest upward
    force of the concentrated loads and of force ends on lines to the buoy. Heavier, the buoy
    **sinks** (an error: no static equilibrium exists, the statics would iterate it down
    forever) unless a line to it has its other end high enough to hold it hanging above the
    seabed (:func:`_holds_up`): then it is a warning.
    """
    b = case.buoy
    if b is None:
        return []
    env = case.environment
    g = env.gravity
    weight = b.mass * g
    buoyancy = env.water_density * g * hull_dimensions(b.shape)[0]
    lift = _upward_capacity(b)
    holders = []
    for i, line in enumerate(case.lines):
        for here, there in ((line.start, line.end), (line.end, line.start)):
            if isinstance(here, BuoyEnd) and not isinstance(there, BuoyEnd):
                holds, up = _holds_up(case, there, line.length)
                lift += up
                if holds:
                    holders.append(f"lines[{i}]")
    if weight <= buoyancy + lift:
        return []
    what = (f"its weight {weight:.4g} N is more than its fully submerged buoyancy "
            f"{buoyancy:.4g} N" + (f" plus the upward loads {lift:.4g} N" if lift else ""))
    if holders:
        return [_problem("warning", "buoy.mass", b.mass,
                         f"{what}: the buoy hangs from {', '.join(holders)} (check the mass "
                         "and its unit, slug under units: US)")]
    return [_problem("error", "buoy.mass", b.mass,
                     f"the buoy sinks: {what}, and no line can hold it up (no line to the buoy "
                     "has its other end more than a line length above the seabed): no static "
                     "equilibrium exists; check the mass and its unit (slug under units: US) "
                     "and the hull's size")]


def _forcing_periods(case: Case) -> list[tuple[float, str]]:
    """``(period [s], key path)`` of every periodic forcing of the case."""
    out: list[tuple[float, str]] = []
    w = case.environment.waves
    if isinstance(w, AiryWaves | StreamFunctionWaves | Stokes5Waves):
        out.append((w.period, "environment.waves.period"))
    elif isinstance(w, JonswapSea | PiersonMoskowitzSea):
        if w.f_max is not None:
            out.append((1.0 / w.f_max, "environment.waves.f_max"))
        else:
            out.append((w.tp / 5.0, "environment.waves.tp (the shortest component, "
                                    "f_max = 5/tp)"))
    elif isinstance(w, RecordedSea) and w.f_max is not None:
        out.append((1.0 / w.f_max, "environment.waves.f_max"))
    for i, line in enumerate(case.lines):
        for which, end in (("start", line.start), ("end", line.end)):
            if isinstance(end, SinusoidalEnd):
                out.append((end.period, f"lines[{i}].{which}.period"))
    if case.buoy is not None:
        for j, ld in enumerate(case.buoy.concentrated_loads):
            if isinstance(ld, SinusoidalLoad):
                out.append((ld.period, f"buoy.concentrated_loads[{j}].period"))
    return out


def _time_step_problems(case: Case) -> list[Problem]:
    """A time step longer than :data:`TIME_STEP_FRACTION` of the shortest forcing period.

    The buoy's natural periods are not known before the statics; they are not checked.
    """
    dt = case.solver.time_step
    periods = _forcing_periods(case)
    if dt is None or not periods:
        return []
    period, key = min(periods)
    if dt <= TIME_STEP_FRACTION * period:
        return []
    return [_problem("warning", "solver.time_step", dt,
                     f"longer than a quarter of the shortest forcing period, {period:.4g} s "
                     f"({key}): {period / dt:.3g} steps a period cannot follow it (20 or more "
                     "are usual)")]


# -- one section on its own -------------------------------------------------------------------

def with_section_problems(messages: list[str], data: Any,
                          context: dict[str, Any] | None = None) -> list[str]:
    """The schema's ``messages`` on a case mapping, with the problems of the checks above that
    need one section only, each at its section's place in the file order.

    The buoy section is validated on its own (in the case's unit system); when it is valid,
    :func:`buoy_problems` checks it and its message goes before those of the sections after
    it (``solver``, ``output``). A section the schema rejects adds nothing (the schema's
    messages report it).

    Parameters
    ----------
    messages : list of str
        The schema's messages (:func:`tetherdyn.io.errors.format_validation_error`).
    data : dict
        The case as parsed from YAML.
    context : dict, optional
        The validation context (``base_dir``), as given to :meth:`Case.model_validate`.
    """
    raw = data.get("buoy") if isinstance(data, dict) else None
    if not isinstance(raw, dict):
        return list(messages)
    ctx = validation_context(data, context)
    try:
        section = BuoySection.model_validate(raw, context=ctx)
    except ValidationError:
        return list(messages)
    found = buoy_problems(section, ctx.get("base_dir"))
    fields = list(Case.model_fields)
    after = set(fields[fields.index("buoy") + 1:])
    at = next((i for i, m in enumerate(messages) if _section_of(m) in after), len(messages))
    return [*messages[:at], *found, *messages[at:]]


def _section_of(message: str) -> str:
    """The top-level key a message's key path starts with (``lines`` for ``lines[0].name``)."""
    m = re.match(r"[A-Za-z_]\w*", message)
    return m.group(0) if m else ""


def _key_of(message: str) -> str:
    """The key path a message starts with (``buoy.mass`` for ``buoy.mass: 1 (SI): ...``)."""
    return message.split(": ", 1)[0]
