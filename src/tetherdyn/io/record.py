"""Reading a measured surface-elevation record (CSV) for ``waves: {kind: record}``.

The file has a header row naming its columns (``time,elevation`` by default); lines starting with
``#`` are comments. Values are converted to SI with the record's ``units`` (time in s by default,
elevation in the case's length unit by default).
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from tetherdyn.io.errors import CaseError, show
from tetherdyn.model.environment import RecordedSea

_FIELD = "environment.waves"


def read_record(spec: RecordedSea, base_dir: str | Path | None) -> tuple[np.ndarray, np.ndarray]:
    """Time [s] and elevation [m] arrays of the record named by ``spec``.

    Raises
    ------
    CaseError
        Missing file or column, unreadable numbers, fewer than 8 samples, time not strictly
        increasing.
    """
    path = spec.path(base_dir)
    if not path.is_file():
        raise CaseError([f"{_FIELD}.file: {show(spec.file)}: file not found: {path}"])
    with path.open(newline="", encoding="utf-8") as fh:
        rows = [r for r in csv.reader(line for line in fh if not line.lstrip().startswith("#"))
                if r and any(c.strip() for c in r)]
    if not rows:
        raise CaseError([f"{_FIELD}.file: {show(spec.file)}: the file has no header row"])
    header = [c.strip() for c in rows[0]]
    errors = []
    idx = {}
    for key, name in (("time_column", spec.time_column), ("elevation_column",
                                                          spec.elevation_column)):
        if name not in header:
            errors.append(f"{_FIELD}.{key}: {show(name)}: no such column in {path.name} "
                          f"(columns: {', '.join(header)})")
        else:
            idx[key] = header.index(name)
    if errors:
        raise CaseError(errors)
    t_list, e_list = [], []
    for n, row in enumerate(rows[1:], start=2):
        try:
            t_list.append(float(row[idx["time_column"]]))
            e_list.append(float(row[idx["elevation_column"]]))
        except (ValueError, IndexError):
            raise CaseError([f"{_FIELD}.file: {show(spec.file)}: data row {n} is not two "
                             f"numbers in the named columns: {','.join(row)}"]) from None
    t, eta = np.asarray(t_list), np.asarray(e_list)
    if t.size < 8:
        raise CaseError([f"{_FIELD}.file: {show(spec.file)}: {t.size} samples; at least 8 "
                         "are needed"])
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(eta))):
        raise CaseError([f"{_FIELD}.file: {show(spec.file)}: non-finite values in the record"])
    if not np.all(np.diff(t) > 0.0):
        raise CaseError([f"{_FIELD}.time_column: {show(spec.time_column)}: time must be "
                         "strictly increasing"])
    ft, fe = spec.units.factors(spec.system)
    return t * ft, eta * fe


def write_record(path: str | Path, time: np.ndarray, elevation: np.ndarray,
                 comment: str = "") -> None:
    """Write a record in the format :func:`read_record` reads (SI: time [s], elevation [m])."""
    with Path(path).open("w", newline="", encoding="utf-8") as fh:
        for line in comment.splitlines():
            fh.write(f"# {line}\n")
        w = csv.writer(fh)
        w.writerow(["time", "elevation"])
        for a, b in zip(time, elevation, strict=True):
            w.writerow([f"{a:.6f}", f"{b:.6f}"])
