"""A measured record of a buoy's motions and tensions (CSV), for calibration: :func:`read_measured`.

The file is laid out as ``tetherdyn run --csv`` writes a result's series (so a run's CSV is a
valid record): a header row, then one row per sample; lines starting with ``#`` are comments.
The first column is the time, ``time (s)``, on the run's clock (t = 0 at the start of the
simulation); each other column is one series named as the result names it, with its unit in
parentheses: ``heave (m)``, ``pitch (deg)``, ``tension[tether,terminal] (lbf)``. A column
without a unit is in SI. Values are converted to SI (radians for angles).

A **target** (:func:`parse_target`) names the series a fit compares: a time series of the
result (``heave``, ``pitch``, ``surge`` ...; ``docs/outputs.md``), or one component of an array
series, its labels in brackets (``tension[tether,terminal]``, ``position[z]``). ``tension`` alone
is the tension at the buoy (terminal end) of the case's only line.
"""

from __future__ import annotations

import csv
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from tetherdyn.io.errors import CaseError
from tetherdyn.model.result import VARIABLES

__all__ = ["MAX_SAMPLES", "MeasuredRecord", "Target", "parse_target", "read_measured",
           "target_variable"]

#: Most samples a measured record may hold (a day at 10 Hz is 864 000).
MAX_SAMPLES = 1_000_000
_HEADER = re.compile(r"^\s*([^()]+?)\s*(?:\(([^()]*)\))?\s*$")
_TARGET = re.compile(r"^([a-z_]+)(?:\[([^\]]*)\])?$")


@dataclass(frozen=True)
class Target:
    """A series a fit compares.

    Attributes
    ----------
    text : str
        Its full name (``heave``, ``tension[tether,terminal]``): a column of the record.
    variable : str
        The result variable (``tension``).
    labels : tuple of str
        Its labels along the variable's dimensions after ``time`` (``("tether",
        "terminal")``).
    units : str
        Its SI unit (UDUNITS).
    """

    text: str
    variable: str
    labels: tuple[str, ...]
    units: str


def _series_names() -> list[str]:
    return sorted(k for k, v in VARIABLES.items() if v.dims[:1] == ("time",) and k != "time"
                  and v.dtype == "f8")


def parse_target(text: str, legs: Sequence[str], option: str = "--target") -> Target:
    """The target ``text`` of a case whose lines are ``legs``.

    Raises
    ------
    CaseError
        Not a time series of the result, wrong labels, or ``tension`` with several lines.
    """
    from tetherdyn.model.spec import did_you_mean

    t = text.strip()
    m = _TARGET.fullmatch(t)
    name = m.group(1) if m else t
    spec = VARIABLES.get(name)
    names = _series_names()
    if m is None or spec is None or name not in names:
        hint = did_you_mean(name, names)
        raise CaseError([f"{option}: {t!r}: not a time series of a result{hint} (heave, pitch, "
                         "tension, position[z], ...; docs/outputs.md)"])
    dims = spec.dims[1:]
    labels = tuple(x.strip() for x in m.group(2).split(",")) if m.group(2) else ()
    if name == "tension" and not labels:
        if len(legs) != 1:
            raise CaseError([f"{option}: tension: the case has {len(legs)} lines; name one: "
                             f"tension[{legs[0] if legs else 'LINE'},terminal]"])
        labels = (legs[0], "terminal")
    allowed = {"leg": tuple(legs), "end": ("start", "terminal"),
               "component": ("x", "y", "z"), "euler_parameter": ("e0", "e1", "e2", "e3")}
    if len(labels) != len(dims) or any(lab not in allowed.get(d, ()) for lab, d in
                                       zip(labels, dims, strict=False)):
        want = ",".join("|".join(allowed.get(d, (d,))) for d in dims)
        raise CaseError([f"{option}: {t!r}: give {name}[{want}]" if dims else
                         f"{option}: {t!r}: {name} has no labels"])
    full = f"{name}[{','.join(labels)}]" if labels else name
    return Target(full, name, labels, spec.units)


def target_variable(ds: Any, target: str) -> tuple[str, dict[str, int]]:
    """The variable of ``target`` (a :attr:`Target.text`) in a result and the positions of its
    labels (``("tension", {"leg": 0, "end": 1})``)."""
    m = _TARGET.fullmatch(target)
    if m is None or m.group(1) not in ds:
        raise KeyError(target)
    name = m.group(1)
    labels = m.group(2).split(",") if m.group(2) else []
    dims = ds[name].dims[1:]
    sel = {d: [str(x) for x in ds[d].values].index(lab)
           for d, lab in zip(dims, labels, strict=True)}
    return name, sel


def _pint_unit(udunits: str) -> str:
    """A UDUNITS unit (``m s-2``, ``1``) in pint's syntax (``m*s**-2``, ``dimensionless``)."""
    if udunits == "1":
        return "dimensionless"
    terms = []
    for token in udunits.split():
        m = re.fullmatch(r"([A-Za-z]+)(-?[0-9]+)?", token)
        name, power = (m.group(1), m.group(2)) if m else (token, None)
        terms.append(f"{name}**{power}" if power else name)
    return "*".join(terms)


def _si_factor(unit: str, target: Target, column: str) -> float:
    """The factor from ``unit`` to the target's SI unit."""
    if not unit:
        return 1.0
    import pint

    from tetherdyn.model.units import ureg

    try:
        return float(ureg().Quantity(1.0, unit).to(_pint_unit(target.units)).magnitude)
    except (pint.PintError, ValueError, TypeError, AttributeError) as exc:
        raise CaseError([f"--measured: column {column!r}: cannot read {unit!r} as a unit of "
                         f"{target.text} ({target.units}): {exc}"]) from None


@dataclass(frozen=True)
class MeasuredRecord:
    """The measured series of a fit, in SI, over its window.

    Attributes
    ----------
    time : ndarray (n,)
        [s], strictly increasing.
    series : dict of str to ndarray (n,)
        Per target (:attr:`Target.text`), in SI.
    path : Path
    """

    time: np.ndarray
    series: dict[str, np.ndarray]
    path: Path


def _columns(path: Path) -> tuple[list[str], list[list[str]]]:
    try:
        with path.open(newline="", encoding="utf-8") as f:
            rows = [r for r in csv.reader(line for line in f if not line.lstrip().startswith("#"))
                    if r and any(c.strip() for c in r)]
    except (OSError, UnicodeDecodeError) as exc:
        raise CaseError([f"--measured: {path}: cannot read: {exc}"]) from None
    if len(rows) < 2:
        raise CaseError([f"--measured: {path}: a header row and samples below it"])
    if len(rows) - 1 > MAX_SAMPLES:
        raise CaseError([f"--measured: {path}: {len(rows) - 1} samples; at most {MAX_SAMPLES}"])
    return rows[0], rows[1:]


def read_measured(path: str | Path, targets: Sequence[Target],
                  window: tuple[float | None, float | None] = (None, None)) -> MeasuredRecord:
    """The time and the ``targets``' series of a measured record, in SI, within ``window``
    (``(t0, t1)`` [s], either end ``None`` for the record's).

    Raises
    ------
    CaseError
        A missing file or column, a unit that is not the target's, a value that is not a
        finite number, time not strictly increasing, or fewer than 3 samples in the window.
    """
    p = Path(path)
    if not p.is_file():
        raise CaseError([f"--measured: {p}: file not found"])
    header, rows = _columns(p)
    parsed = [_HEADER.match(h) for h in header]
    names = [m.group(1).strip() if m else h.strip() for m, h in zip(parsed, header, strict=True)]
    units = [(m.group(2) or "").strip() if m else "" for m in parsed]
    if names[0] != "time":
        raise CaseError([f"--measured: {p}: the first column must be the time, 'time (s)' "
                         f"(found {header[0]!r})"])
    cols = {}
    for t in (None, *targets):
        name = "time" if t is None else t.text
        if name not in names:
            raise CaseError([f"--measured: {p}: no column {name!r} (columns: "
                             f"{', '.join(names)})"])
        i = names.index(name)
        try:
            values = np.array([float(r[i]) for r in rows], dtype=np.float64)
        except (ValueError, IndexError):
            raise CaseError([f"--measured: {p}: column {header[i]!r}: a row has no number "
                             "there"]) from None
        if not np.isfinite(values).all():
            raise CaseError([f"--measured: {p}: column {header[i]!r}: not every value is a "
                             "finite number"])
        if t is None:
            from tetherdyn.model.units import TIME, to_si

            factor = to_si(f"1 {units[i]}", TIME) if units[i] else 1.0
        else:
            factor = _si_factor(units[i], t, header[i])
        cols[name] = values * factor
    time = cols.pop("time")
    if np.any(np.diff(time) <= 0.0):
        raise CaseError([f"--measured: {p}: the time is not strictly increasing"])
    t0 = -math.inf if window[0] is None else window[0]
    t1 = math.inf if window[1] is None else window[1]
    keep = (time >= t0 - 1e-9 * max(1.0, abs(t0))) & (time <= t1 + 1e-9 * max(1.0, abs(t1)))
    if keep.sum() < 3:
        raise CaseError([f"--window: {window[0]}:{window[1]} s: {int(keep.sum())} samples of "
                         f"{p} in it (the record spans {time[0]:g} to {time[-1]:g} s); give a "
                         "window with at least 3"])
    return MeasuredRecord(time[keep], {k: v[keep] for k, v in cols.items()}, p)
