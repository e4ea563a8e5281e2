"""The case a result file carries, as a case file: written (:func:`case_text`) and read back
(:func:`case_from_text`, :func:`load_result_case`).

The global attribute ``case`` of a result is the resolved case as a case file: every default
filled in, every quantity a string with its SI unit (``depth: 3.4442399999999997 m``), the
``units:`` of the case kept (a bare number would be read in it; only dimensionless numbers,
counts, names and flags are bare). Read back by :func:`tetherdyn.io.case.validate_case`, it
gives the same SI floats bit for bit: the factors from these units to SI are 1, and
:func:`case_from_text` checks that the rebuilt case writes the same text. So a result file is
a case file too: ``tetherdyn run out.nc``, ``tetherdyn check out.nc`` and ``tetherdyn statics
out.nc`` read their case from it (:func:`tetherdyn.io.case.load_case`), and ``tetherdyn run
out.nc -o again.nc`` takes the time step and duration of ``out.nc``'s run (the attribute
``settings``, :func:`stored_window`), so ``again.nc`` holds the same numbers, bit for bit.
The file paths of the stored case (a wave record, a vessel or end table, the results file) are
absolute, resolved against the folder of the case file that was run: the result reads the
same files from any folder.

Files written before the ``case`` attribute was a case file carry the unit in the key
(``depth [m]: 3.44``, as ``tetherdyn check`` prints it); they are read too.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterator
from contextlib import ExitStack, contextmanager
from pathlib import Path
from typing import Any

from tetherdyn.io.errors import CaseError
from tetherdyn.io.netcdf_lock import netcdf_file
from tetherdyn.model.case import Case

__all__ = ["case_from_text", "case_text", "is_result_file", "load_result_case",
           "stored_window"]

#: A key of an older stored case with its SI unit: ``"depth [m]"``.
_ANNOTATED = re.compile(r"^(?P<name>[^\[\]]+) \[(?P<unit>[^\[\]]+)\]$")


def _dump(data: Any) -> str:
    import yaml

    return yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=100)


def case_text(case: Case, *, relative: bool = False) -> str:
    """The resolved case as a case file (YAML, every quantity with its SI unit, every file path
    absolute): the result file's ``case`` attribute. ``relative``: the file paths as the case
    gives them (how results written before the paths were made absolute hold them)."""
    return _dump(case.resolved_as_case_file(relative=relative))


def is_result_file(path: str | Path) -> bool:
    """Whether ``path`` is a NetCDF file (HDF5 superblock or classic header): a results file
    given where a case file is expected."""
    from tetherdyn.io.netcdf import has_netcdf_signature

    p = Path(path)
    try:
        return p.is_file() and has_netcdf_signature(p)
    except OSError:
        return False


def _with_units(value: Any, unit: str | None) -> Any:
    """A value of an older stored case as a case file writes it: numbers with their SI unit
    (``"3.4 m"``), lists element by element (a tuple of mixed units ``"m, rad"`` unit by
    unit)."""
    if isinstance(value, dict):
        return _unannotated(value, unit)
    if isinstance(value, list):
        units = [u.strip() for u in unit.split(",")] if unit and "," in unit else None
        return [_with_units(x, units[i] if units and i < len(units) else unit)
                for i, x in enumerate(value)]
    if (unit and unit != "-" and isinstance(value, int | float)
            and not isinstance(value, bool)):
        return f"{value!r} {unit}"
    return value


def _unannotated(data: dict[str, Any], unit: str | None = None) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in data.items():
        m = _ANNOTATED.match(str(key))
        if m:
            out[m.group("name")] = _with_units(value, m.group("unit"))
        else:
            out[key] = _with_units(value, unit)
    return out


def _has_annotated_keys(data: Any) -> bool:
    if isinstance(data, dict):
        return any(_ANNOTATED.match(str(k)) or _has_annotated_keys(v) for k, v in data.items())
    if isinstance(data, list):
        return any(_has_annotated_keys(x) for x in data)
    return False


def case_from_text(text: str, base_dir: str | Path | None = None,
                   source: str | None = None) -> Case:
    """The case whose stored text (:func:`case_text`, the ``case`` attribute of a result file)
    is ``text``.

    Raises
    ------
    CaseError
        The text is not a case, or the case it gives writes another text (a value that would
        not be read back bit for bit).
    """
    from tetherdyn.io.case import validate_case
    from tetherdyn.io.yaml_strict import parse_case_text

    data = parse_case_text(text, source=source)
    if not isinstance(data, dict):
        raise CaseError([f"{source or 'case'}: the stored case is not a mapping"])
    older = _has_annotated_keys(data)
    c = validate_case(_unannotated(data) if older else data, base_dir=base_dir, source=source)
    # the paths as the text gives them: absolute in results of this version, relative in
    # older ones
    again = _dump(c.resolved_with_units()) if older else case_text(c, relative=True)
    if again != text:
        raise CaseError([f"{source or 'case'}: the stored case cannot be rebuilt exactly; "
                         "give the case file as well (tetherdyn run CASE --resume FILE)"])
    return c


@contextmanager
def open_netcdf(path: Path) -> Iterator[Any]:
    """``path`` open for reading with netCDF4 in the ``with`` block, which holds the lock of
    every netCDF4 call (:func:`tetherdyn.io.netcdf_lock.netcdf_file`); a :class:`CaseError`
    naming it if it is not a NetCDF file."""
    with ExitStack() as stack:
        try:
            nc = stack.enter_context(netcdf_file(path, "r"))
        except OSError as exc:
            raise CaseError([f"{path}: not a tetherdyn result file (not a NetCDF file: "
                             f"{exc.strerror or exc})"]) from None
        yield nc


def _attributes(path: Path) -> dict[str, Any]:
    with open_netcdf(path) as nc:
        return {k: nc.getncattr(k) for k in nc.ncattrs()}


def load_result_case(path: str | Path) -> Case:
    """The case a result file was run with (its ``case`` attribute).

    Its file paths (a wave record, a table file) are absolute: the run wrote them resolved
    against its case file's folder, so the result reads the same files wherever it is moved
    to or run from, never one of the same name beside it. A relative path (a result written
    before the paths were made absolute) resolves against the result file's folder.

    Raises
    ------
    CaseError
        The file is not a tetherdyn result (no ``case`` attribute), or its case is not valid.
    """
    p = Path(path)
    attrs = _attributes(p)
    if "case" not in attrs:
        raise CaseError([f"{p}: a NetCDF file that is not a tetherdyn result (no global "
                         "attribute 'case'): give a case file"])
    c = case_from_text(str(attrs["case"]), base_dir=p.resolve().parent,
                       source=f"{p} (its case)")
    return c.with_source(p)


def stored_window(path: str | Path) -> tuple[float, float] | None:
    """The time step and the duration asked for [s] of the run that wrote result ``path``
    (its ``settings``), or ``None`` if ``path`` is not a result file."""
    p = Path(path)
    if not is_result_file(p):
        return None
    settings = json.loads(str(_attributes(p).get("settings", "{}")))
    if "time_step" not in settings:
        return None
    return (float(settings["time_step"]),
            float(settings.get("duration_requested", settings["duration"])))
