"""The cases of a study: factors (a key and its values, or a table of keys) and their product.

A **factor** is one dimension of a study. ``--vary KEY=V1,V2,...`` (:func:`parse_vary`) is a
grid factor: the dimension is named after the key and each value is one level. Values are read
as the case file reads them (YAML 1.2 scalars: ``2.5`` and ``21`` are numbers, ``2 ft`` and
``wheeler`` are text that the schema reads with its units), so ``environment.waves.height=2
ft,2.5 ft`` means what ``height: 2 ft`` means in the file; a bare number is in the case's unit
system. ``KEY=START:STOP:COUNT`` is ``COUNT`` evenly spaced values from ``START`` to ``STOP``
(``1 ft:3 ft:5``; one unit for both ends, or none; each value rounded to 12 significant
digits). A design table (:func:`read_table`: CSV with the keys as header, or YAML, a list of
mappings) is one factor of dimension ``case`` whose
levels set several keys at once (non-grid designs: Latin hypercubes, measured sea states).
The study is the cross product of its factors (:class:`Design`), in C order: the last factor
varies fastest.
"""

from __future__ import annotations

import csv
import itertools
import json
import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tetherdyn.io.errors import CaseError
from tetherdyn.studies.keys import KeyPath, parse_key

__all__ = ["TABLE_DIM", "Design", "Factor", "parse_vary", "read_table"]

#: Dimension of a design table's rows.
TABLE_DIM = "case"
#: Most levels a range may have.
MAX_RANGE_COUNT = 100_000


@dataclass(frozen=True)
class Factor:
    """One dimension of a study.

    Attributes
    ----------
    dim : str
        Dimension name: the key path of a grid factor, :data:`TABLE_DIM` for a table.
    keys : tuple of KeyPath
        The keys each level sets.
    levels : tuple of tuple
        Per level, the value of each key as the case file would hold it (a number, or text
        with units).
    given : tuple of str
        Per level, how it was written (for messages and the result's attributes).
    """

    dim: str
    keys: tuple[KeyPath, ...]
    levels: tuple[tuple[Any, ...], ...]
    given: tuple[str, ...]

    @property
    def size(self) -> int:
        """Number of levels."""
        return len(self.levels)

    def describe(self, level: int) -> str:
        """``key=value`` of every key at ``level`` (``environment.waves.height=2 ft``)."""
        if self.dim != TABLE_DIM:
            return f"{self.dim}={self.given[level]}"
        values = self.levels[level]
        return ", ".join(f"{k.text}={_text(v)}" for k, v in zip(self.keys, values, strict=True))


def _text(value: Any) -> str:
    """A value as a user would write it."""
    return value if isinstance(value, str) else json.dumps(value)


@dataclass(frozen=True)
class Design:
    """The cases of a study: the cross product of its factors (last factor fastest).

    Attributes
    ----------
    factors : tuple of Factor
    """

    factors: tuple[Factor, ...]

    def __post_init__(self) -> None:
        seen: dict[str, str] = {}
        for f in self.factors:
            for k in f.keys:
                if k.text in seen:
                    where = ("in two --vary options" if TABLE_DIM not in (seen[k.text], f.dim)
                             else "in --vary and in the design table")
                    raise CaseError([f"{k.text}: varied {where}; give each key once"])
                seen[k.text] = f.dim
        dims = [f.dim for f in self.factors]
        if dims.count(TABLE_DIM) > 1:
            raise CaseError(["--design: one design table per study"])
        for f in self.factors:
            if not f.levels:
                raise CaseError([f"{f.dim}: no values to take"])
        if not self.factors:
            raise CaseError(["--vary: give at least one key to vary (--vary KEY=V1,V2 or "
                             "--design TABLE)"])

    @property
    def dims(self) -> tuple[str, ...]:
        """The study's dimensions, in order."""
        return tuple(f.dim for f in self.factors)

    @property
    def shape(self) -> tuple[int, ...]:
        """Levels per dimension."""
        return tuple(f.size for f in self.factors)

    @property
    def size(self) -> int:
        """Number of cases."""
        return math.prod(self.shape)

    def indices(self) -> Iterator[tuple[int, ...]]:
        """Every case's level per dimension, last dimension fastest."""
        return itertools.product(*(range(n) for n in self.shape))

    def values(self, index: Sequence[int]) -> list[tuple[KeyPath, Any]]:
        """``(key, value)`` of every varied key in the case at ``index``."""
        out: list[tuple[KeyPath, Any]] = []
        for f, i in zip(self.factors, index, strict=True):
            out.extend(zip(f.keys, f.levels[i], strict=True))
        return out

    def describe(self, index: Sequence[int]) -> str:
        """The case at ``index`` in words (``environment.waves.height=2 ft, ...``)."""
        return ", ".join(f.describe(i) for f, i in zip(self.factors, index, strict=True))

    def to_json(self) -> str:
        """The design as JSON (the sweep file's ``design`` attribute)."""
        return json.dumps([{"dim": f.dim, "keys": [k.text for k in f.keys],
                            "levels": [list(lv) for lv in f.levels]} for f in self.factors])


def _scalar(text: str, option: str) -> Any:
    """A value as the case file reads it (YAML 1.2 scalar): a number, or text."""
    from tetherdyn.io.yaml_strict import parse_case_text

    t = text.strip()
    if not t:
        raise CaseError([f"{option}: an empty value"])
    value = parse_case_text(t, source=None)
    if isinstance(value, dict | list) or value is None:
        return t  # '[...]', 'a: b', '~': text for the schema to judge
    return value


def _range(key: str, text: str, option: str) -> tuple[list[Any], list[str]]:
    """``START:STOP:COUNT`` -> the values (with the unit) and how each is written."""
    from tetherdyn.model.units import QuantitySyntaxError, parse_quantity

    start_t, stop_t, count_t = (p.strip() for p in text.split(":"))
    where = f"{option} {key}={text}"
    try:
        count = int(count_t)
    except ValueError:
        count = -1
    if not count_t.isdigit() or not 1 <= count <= MAX_RANGE_COUNT:
        raise CaseError([f"{where}: the count {count_t!r} must be a whole number from 1 to "
                         f"{MAX_RANGE_COUNT} (START:STOP:COUNT)"])
    try:
        start, stop = parse_quantity(start_t), parse_quantity(stop_t)
    except QuantitySyntaxError as exc:
        raise CaseError([f"{where}: {exc.reason} (START:STOP:COUNT, e.g. 1 ft:3 ft:5)"]) from None
    units = {u for u in (start.unit, stop.unit) if u}
    if len(units) > 1:
        raise CaseError([f"{where}: give both ends in one unit ({start.unit!r} and "
                         f"{stop.unit!r})"])
    unit = units.pop() if units else ""
    a, b = float(start.magnitude), float(stop.magnitude)
    whole = ("." not in start_t + stop_t and "e" not in (start_t + stop_t).lower()
             and (count == 1 or (b - a) % (count - 1) == 0))
    values: list[Any] = []
    given: list[str] = []
    for i in range(count):
        x = a if count == 1 else a + (b - a) * i / (count - 1)
        if i == count - 1 and count > 1:
            x = b  # the end exactly as written
        # 12 significant digits: the value as written (-0.2, not -0.19999999999999996), the
        # same case as a file holding it
        number: Any = int(round(x)) if whole else float(f"{x:.12g}")
        values.append(f"{number!r} {unit}" if unit else number)
        given.append(f"{number:.12g} {unit}".rstrip())
    return values, given


def parse_vary(text: str, option: str = "--vary") -> Factor:
    """The grid factor of ``KEY=V1,V2,...`` or ``KEY=START:STOP:COUNT``.

    Raises
    ------
    CaseError
        No ``=``, a bad key path, an empty value or a malformed range (naming ``option``).
    """
    key_t, eq, rest = text.partition("=")
    if not eq or not key_t.strip():
        raise CaseError([f"{option}: {text!r}: write KEY=V1,V2,... or KEY=START:STOP:COUNT "
                         "(e.g. environment.waves.height=2 ft,2.5 ft)"])
    key = parse_key(key_t.strip(), option)
    if rest.count(":") == 2 and "," not in rest:
        values, given = _range(key.text, rest, option)
    else:
        parts = [p.strip() for p in rest.split(",")]
        values = [_scalar(p, f"{option} {key.text}") for p in parts]
        given = parts
    return Factor(key.text, (key,), tuple((v,) for v in values), tuple(given))


def _header_key(name: str, option: str) -> tuple[KeyPath, str]:
    """A table header ``key`` or ``key [unit]`` -> the key and the unit of bare numbers."""
    text = name.strip()
    unit = ""
    if text.endswith("]") and " [" in text:
        text, _, unit = text.rpartition(" [")
        unit = unit[:-1].strip()
    return parse_key(text.strip(), option), unit


def _with_unit(value: Any, unit: str) -> Any:
    """A bare number of a column with a unit in its header, as text with that unit."""
    if unit and isinstance(value, int | float) and not isinstance(value, bool):
        return f"{value!r} {unit}"
    return value


def _csv_rows(path: Path, option: str) -> tuple[list[str], list[list[str]]]:
    with path.open(newline="", encoding="utf-8") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].lstrip().startswith("#")]
    if len(rows) < 2:
        raise CaseError([f"{option}: {path}: a header row of keys and at least one case"])
    return rows[0], rows[1:]


def _yaml_rows(path: Path, option: str) -> list[dict[str, Any]]:
    from tetherdyn.io.case import read_case_data

    data = read_case_data(path)
    rows = data.get("cases") if isinstance(data, dict) else data
    if not isinstance(rows, list) or not rows or not all(isinstance(r, dict) for r in rows):
        raise CaseError([f"{option}: {path}: a list of cases (mappings of key paths to "
                         "values), or a mapping with such a list under 'cases'"])
    return rows


def read_table(path: str | Path, option: str = "--design") -> Factor:
    """The table factor of a design file: CSV (a header of key paths, optionally ``key
    [unit]`` for the unit of bare numbers, then one row per case) or YAML (a list of mappings
    of key paths to values, or that list under ``cases:``).

    Raises
    ------
    CaseError
        The file cannot be read, has no case, a bad key, a row of another length or other
        keys, or an empty cell.
    """
    p = Path(path)
    if not p.is_file():
        raise CaseError([f"{option}: {p}: file not found"])
    try:
        if p.suffix.lower() in (".yaml", ".yml"):
            rows = _yaml_rows(p, option)
            header = list(rows[0])
            keys = [(parse_key(str(h), option), "") for h in header]
            levels = []
            for i, r in enumerate(rows):
                if list(r) != header:
                    raise CaseError([f"{option}: {p}: case {i}: keys {sorted(r)}; every case "
                                     f"gives the same keys as the first ({header})"])
                levels.append(tuple(r[h] for h in header))
        else:
            names, cells = _csv_rows(p, option)
            keys = [_header_key(h, option) for h in names]
            levels = []
            for i, row in enumerate(cells):
                if len(row) != len(names):
                    raise CaseError([f"{option}: {p}: row {i + 2}: {len(row)} cells; the header "
                                     f"has {len(names)}"])
                levels.append(tuple(_with_unit(_scalar(c, f"{option} {p}: row {i + 2}"), u)
                                    for c, (_, u) in zip(row, keys, strict=True)))
    except (OSError, UnicodeDecodeError) as exc:
        raise CaseError([f"{option}: {p}: cannot read: {exc}"]) from None
    key_paths = tuple(k for k, _ in keys)
    given = tuple(", ".join(_text(v) for v in lv) for lv in levels)
    return Factor(TABLE_DIM, key_paths, tuple(levels), given)
