"""Small CSV tables named in a case file (a tension-strain law, a tabulated end motion).

They are read when the case is validated, so that their problems are reported with the rest of
the case. The file has a header row naming its columns; lines starting with ``#`` are comments.
Bare numbers are read in the unit given for the column (``units:``), or else in the case's unit
system, and converted to SI.
"""

from __future__ import annotations

import csv

import numpy as np
from pydantic import ValidationInfo
from pydantic_core import PydanticCustomError

from tetherdyn.model.environment import file_exists, resolve_path
from tetherdyn.model.units import Dimension, to_si, ureg


def system_of(info: ValidationInfo) -> str:
    """Unit system of the case being validated (``"SI"`` outside a case)."""
    ctx = info.context if isinstance(info.context, dict) else {}
    return str(ctx.get("units", "SI"))


def unit_factor(unit: str | None, dim: Dimension, system: str) -> float:
    """SI value of one ``unit`` of ``dim`` (``None``: the bare unit of ``system``)."""
    if unit is None:
        return to_si(1.0, dim, system)
    import pint

    try:
        ureg().Quantity(1.0, unit)
    except (pint.PintError, AssertionError, ValueError, TypeError, AttributeError, SyntaxError):
        raise PydanticCustomError("unit_parse", "cannot read the unit {unit!r}",
                                  {"unit": unit}) from None
    return to_si(f"1 {unit}", dim, system)


def read_columns(file: str, info: ValidationInfo, columns: dict[str, Dimension | None],
                 units: dict[str, str] | None = None, min_rows: int = 1
                 ) -> dict[str, np.ndarray]:
    """Read the named columns of a CSV file as SI arrays.

    Parameters
    ----------
    file : str
        Path, relative to the case file's folder.
    info : ValidationInfo
        Pydantic validation info (base folder and unit system from its context).
    columns : dict
        Column name -> its dimension (``None``: dimensionless, read as is).
    units : dict, optional
        Column name -> unit of its bare numbers.
    min_rows : int
        Fewest data rows accepted.

    Raises
    ------
    pydantic_core.PydanticCustomError
        ``file_read`` with the path and the problem.
    """
    path = resolve_path(file, info.context)
    if not file_exists(path):
        raise PydanticCustomError("file_read", "file not found: {path}", {"path": str(path)})
    try:
        with path.open(newline="", encoding="utf-8") as fh:
            rows = [r for r in csv.reader(ln for ln in fh if not ln.lstrip().startswith("#"))
                    if r and any(c.strip() for c in r)]
    except (OSError, UnicodeDecodeError) as exc:
        raise PydanticCustomError("file_read", "cannot read {path}: {why}",
                                  {"path": str(path), "why": str(exc)}) from None
    if not rows:
        raise PydanticCustomError("file_read", "{path}: no header row", {"path": str(path)})
    header = [c.strip() for c in rows[0]]
    missing = [c for c in columns if c not in header]
    if missing:
        raise PydanticCustomError(
            "file_read", "{path}: no column {missing} (columns: {have})",
            {"path": path.name, "missing": ", ".join(repr(m) for m in missing),
             "have": ", ".join(header)})
    system = system_of(info)
    out: dict[str, np.ndarray] = {}
    for name, dim in columns.items():
        j = header.index(name)
        try:
            vals = np.array([float(r[j]) for r in rows[1:]])
        except (ValueError, IndexError):
            raise PydanticCustomError("file_read", "{path}: column {col!r} has a value that is "
                                      "not a number", {"path": path.name, "col": name}) from None
        if not np.all(np.isfinite(vals)):
            raise PydanticCustomError("file_read", "{path}: column {col!r} has non-finite values",
                                      {"path": path.name, "col": name})
        factor = 1.0 if dim is None else unit_factor((units or {}).get(name), dim, system)
        out[name] = vals * factor
    n = len(rows) - 1
    if n < min_rows:
        raise PydanticCustomError("file_read", "{path}: {n} data rows; at least {m} are needed",
                                  {"path": path.name, "n": n, "m": min_rows})
    return out


def file_columns(file: str, info: ValidationInfo, columns: dict[str, Dimension | None],
                 units: dict[str, str] | None = None) -> dict[str, np.ndarray]:
    """:func:`read_columns`, its problem reported as one of the section's ``file`` key (a
    ``cross_field`` error at the path ``file``)."""
    try:
        return read_columns(file, info, columns, units)
    except PydanticCustomError as exc:
        raise PydanticCustomError("cross_field", "{msg}",
                                  {"path": "file", "msg": exc.message()}) from None


def header_of(file: str, info: ValidationInfo) -> list[str]:
    """The column names of a CSV file's header row (empty if it cannot be read: then
    :func:`read_columns` reports why)."""
    path = resolve_path(file, info.context)
    if not file_exists(path):
        return []
    try:
        with path.open(newline="", encoding="utf-8") as fh:
            for row in csv.reader(ln for ln in fh if not ln.lstrip().startswith("#")):
                if row and any(c.strip() for c in row):
                    return [c.strip() for c in row]
    except (OSError, UnicodeDecodeError):
        return []
    return []
