"""Checks that span sections of a case, run after the schema (every problem is collected).

* line names are unique;
* each line compiles (:func:`tetherdyn.model.compile_lines.compile_line`): its line type and
  buoy attachment point exist, its ends are on or above the seabed, it can reach between its
  ends, at least one end has a prescribed position.

Messages have the form ``key.path: value: what is allowed``, like the schema's; values from the
physics are in SI, marked ``(SI)``.
"""

from __future__ import annotations

from tetherdyn.errors import InputError
from tetherdyn.model.case import Case
from tetherdyn.model.compile_lines import compile_line
from tetherdyn.model.spec import show


def format_input_error(exc: InputError) -> str:
    """``field: value: allowed``; numeric values (from the physics, SI) are marked ``(SI)``."""
    v = exc.value
    si = "" if isinstance(v, str) else " (SI)"
    shown = show(list(v) if isinstance(v, tuple) else v)
    return f"{exc.field}: {shown}{si}: {exc.allowed}"


def case_problems(case: Case) -> list[str]:
    """Every cross-section problem of a schema-valid case (empty: none)."""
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
