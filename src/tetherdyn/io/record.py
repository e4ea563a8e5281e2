"""Reading a measured surface-elevation record (CSV) for ``waves: {kind: record}``.

The file has a header row naming its columns (``time,elevation`` by default); lines starting with
``#`` are comments. Values are converted to SI with the record's ``units`` (time in s by default,
elevation in the case's length unit by default). A record is read within bounds
(:data:`MAX_RECORD_BYTES`, :data:`MAX_RECORD_SAMPLES`), row by row, so a huge or endless file
is an error naming it, not a run out of memory.
"""

from __future__ import annotations

import csv
from collections.abc import Iterator
from pathlib import Path
from typing import TextIO

import numpy as np

from tetherdyn.io.errors import CaseError, show
from tetherdyn.model.environment import RecordedSea

_FIELD = "environment.waves"

#: Most samples a record may hold. A day at 10 Hz is 864 000 samples, more than any record a
#: run reproduces needs (a wave-channel gauge: 100 s at 30 Hz, 3000; a Datawell buoy: 30 min
#: at 1.28 Hz, 2304). The sea rebuilt from a record has one component per two samples and
#: every evaluation of the sea sums them all, so 10^6 samples already cost 5e5 terms per
#: point and time.
MAX_RECORD_SAMPLES = 1_000_000
#: Largest record file [bytes]: 10^6 rows as :func:`write_record` writes them are 23 MB, of two
#: 12-digit numbers 27 MB; 64 MiB leaves room for longer numbers, extra columns and comments.
#: Reading 10^6 rows takes 2.2-2.7 s on a loaded 2-core machine (``read_record`` of a
#: ``write_record`` file of 10^6 samples).
MAX_RECORD_BYTES = 64 * 1024 * 1024


def _data_rows(fh: TextIO) -> Iterator[tuple[int, list[str]]]:
    """``(line number, cells)`` of the rows that are not comments or blank."""
    line_no = [0]

    def lines() -> Iterator[str]:
        for n, line in enumerate(fh, start=1):
            if not line.lstrip().startswith("#"):
                line_no[0] = n
                yield line

    for row in csv.reader(lines()):
        if row and any(c.strip() for c in row):
            yield line_no[0], row


def read_record(spec: RecordedSea, base_dir: str | Path | None) -> tuple[np.ndarray, np.ndarray]:
    """Time [s] and elevation [m] arrays of the record named by ``spec``.

    Raises
    ------
    CaseError
        Missing, unreadable or non-UTF-8 file; a file beyond :data:`MAX_RECORD_BYTES` or with
        more than :data:`MAX_RECORD_SAMPLES` samples; missing column, unreadable numbers, fewer
        than 8 samples, time not strictly increasing.
    """
    path = spec.path(base_dir)
    where = f"{_FIELD}.file: {show(spec.file)}"
    if not path.is_file():
        raise CaseError([f"{where}: file not found: {path}"])
    try:
        size = path.stat().st_size
        if size > MAX_RECORD_BYTES:
            raise CaseError([f"{where}: {size} bytes; a record file may have at most "
                             f"{MAX_RECORD_BYTES} bytes ({MAX_RECORD_SAMPLES} samples)"])
        with path.open(newline="", encoding="utf-8") as fh:
            return _read_rows(spec, path, _data_rows(fh))
    except UnicodeDecodeError as exc:
        raise CaseError([f"{where}: not a text file in UTF-8 (byte {exc.start}: "
                         f"{exc.reason})"]) from None
    except csv.Error as exc:
        raise CaseError([f"{where}: not a CSV file ({exc})"]) from None
    except OSError as exc:
        raise CaseError([f"{where}: cannot read {path}: {exc.strerror or exc}"]) from None


def _read_rows(spec: RecordedSea, path: Path, rows: Iterator[tuple[int, list[str]]]
               ) -> tuple[np.ndarray, np.ndarray]:
    """The record's arrays from its data rows (the first is the header)."""
    where = f"{_FIELD}.file: {show(spec.file)}"
    first = next(rows, None)
    if first is None:
        raise CaseError([f"{where}: the file has no header row"])
    header = [c.strip() for c in first[1]]
    errors = []
    idx = {}
    for key, name in (("time_column", spec.time_column), ("elevation_column",
                                                          spec.elevation_column)):
        if name not in header:
            errors.append(f"{_FIELD}.{key}: {show(name)}: no such column in {path.name} "
                          f"(columns: {', '.join(header)[:200]})")
        else:
            idx[key] = header.index(name)
    if errors:
        raise CaseError(errors)
    t_list: list[float] = []
    e_list: list[float] = []
    for n, row in rows:
        if len(t_list) == MAX_RECORD_SAMPLES:
            raise CaseError([f"{where}: more than {MAX_RECORD_SAMPLES} samples (line {n}); "
                             "a record may have at most that many: shorten it or resample"])
        try:
            t_list.append(float(row[idx["time_column"]]))
            e_list.append(float(row[idx["elevation_column"]]))
        except (ValueError, IndexError):
            raise CaseError([f"{where}: line {n} is not two numbers in the named columns: "
                             f"{','.join(row)[:80]}"]) from None
    t, eta = np.asarray(t_list), np.asarray(e_list)
    if t.size < 8:
        raise CaseError([f"{where}: {t.size} samples; at least 8 are needed"])
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(eta))):
        raise CaseError([f"{where}: non-finite values in the record"])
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
