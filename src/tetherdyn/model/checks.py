"""Checks the schema cannot make: they compile parts of a validated case.

* the buoy compiles (:func:`tetherdyn.model.compile_buoy.build_buoy_spec`, with its added-mass
  coefficients resolved): centre of gravity inside the hull, attachment points on the hull,
  positive-definite inertia, the coefficients the added-mass source needs;
* line names are unique;
* each line compiles (:func:`tetherdyn.model.compile_lines.compile_line`): its line type and
  buoy attachment point exist, its ends are on or above the seabed, it can reach between its
  ends, at least one end has a prescribed position.

:func:`case_problems` collects every problem of the lines, once the buoy passes.
The buoy check needs the buoy section only: :func:`with_section_problems` makes it on a case
whose schema fails elsewhere, so that its problem is reported with the schema's.

Messages have the form ``key.path: value: what is allowed``, like the schema's; values from the
physics are in SI, marked ``(SI)``.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from tetherdyn.errors import InputError
from tetherdyn.model.buoy import BuoySection
from tetherdyn.model.case import Case, validation_context
from tetherdyn.model.compile_buoy import build_buoy_spec
from tetherdyn.model.compile_lines import compile_line
from tetherdyn.model.spec import physics_message, show


def format_input_error(exc: InputError) -> str:
    """``field: value: allowed``; numeric values (from the physics, SI) are marked ``(SI)``."""
    v = exc.value
    si = "" if isinstance(v, str) else " (SI)"
    shown = show(list(v) if isinstance(v, tuple) else v)
    return f"{exc.field}: {shown}{si}: {exc.allowed}"


def buoy_problems(section: BuoySection | None, base_dir: str | Path | None = None) -> list[str]:
    """The physics problem of a schema-valid buoy section (empty: none, or no buoy).

    ``base_dir`` is the folder of the case file (a relative capytaine cache resolves against
    it). The message is ``buoy.<key path>: <value> (SI): <what is allowed>``.
    """
    if section is None:
        return []
    try:
        build_buoy_spec(section, base_dir, resolve_added_mass=True)
    except InputError as exc:
        return [f"{exc.field}: {physics_message(exc)}"]
    return []


def case_problems(case: Case) -> list[str]:
    """Every problem of a schema-valid case that the schema cannot see (empty: none).

    A problem of the buoy is reported alone: the lines' checks are made once the buoy passes.
    """
    buoy = buoy_problems(case.buoy, case.base_dir)
    if buoy:
        # the lines' buoy ends are placed by the buoy: their checks would repeat its problem
        return buoy
    out: list[str] = []
    seen: dict[str, int] = {}
    for i, line in enumerate(case.lines):
        if line.name in seen:
            out.append(f"lines[{i}].name: {show(line.name)}: duplicate name (also "
                       f"lines[{seen[line.name]}]); line names must be unique")
        seen.setdefault(line.name, i)
        try:
            compile_line(case, i)
        except InputError as exc:
            out.append(format_input_error(exc))
    return out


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
