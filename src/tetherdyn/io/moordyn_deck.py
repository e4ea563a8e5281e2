"""MoorDyn input files (v1 and v2), read into typed rows and written as v2: :func:`read_deck`.

A MoorDyn input file ("deck") is a title block, then sections, each opened by a header line
that contains ``---`` and a key phrase (``---- LINE TYPES ----``). Every section but OPTIONS and
OUTPUTS is a table whose first two lines name the columns and give their units; MoorDyn reads
the values **by position** and ignores those two lines, and so does :func:`parse_deck`. Header
phrases and column orders are those MoorDyn-C and MoorDyn-F accept
(``docs/user-guide.md``, "MoorDyn input files", maps them onto a case):

========================================= ==========================================================
section (accepted header phrases)         columns
========================================= ==========================================================
LINE TYPES, LINE DICTIONARY               v2: TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx
                                          [Cl dF cF]; v1: LineType Diam MassDenInAir EA BA/-zeta Can
                                          Cat Cdn Cdt
ROD TYPES, ROD DICTIONARY                 TypeName Diam Mass/m Cd Ca CdEnd CaEnd
BODIES, BODY LIST, BODY PROPERTIES        ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG I Volume CdA Ca
RODS, ROD LIST, ROD PROPERTIES            ID RodType Attachment Xa Ya Za Xb Yb Zb NumSegs Outputs
POINTS, POINT LIST, POINT PROPERTIES,     v2: ID Attachment X Y Z Mass Volume CdA Ca; v1: Node Type
CONNECTION PROPERTIES, NODE PROPERTIES    X Y Z M V FX FY FZ [CdA CA]
LINES, LINE LIST, LINE PROPERTIES         v2: ID LineType AttachA AttachB UnstrLen NumSegs Outputs;
                                          v1: Line LineType UnstrLen NumSegs NodeAnch NodeFair Flags
OPTIONS                                   ``value keyword [description]``, one a line
OUTPUTS                                   channel names, up to ``END`` or the next ``---`` line
SYROPE IC, FAILURE, CONTROL,              kept as row counts (no equivalent in tetherdyn)
EXTERNAL LOADS
========================================= ==========================================================

The version is read from the line-type rows: 9 fields is v1, 10 to 13 is v2. A v1 deck of
FAST v8's MoorDyn-F has a count line (``1 NTypes``) before each table's column names; it is
skipped. ``#`` starts a comment. Values are SI, angles in degrees, as MoorDyn has them.

:func:`parse_deck` gives a :class:`Deck` of frozen dataclasses (the line numbers they come from
do not take part in comparisons); :func:`tetherdyn.io.moordyn_writer.format_deck` writes a
:class:`Deck` as a v2 deck. A
malformed deck raises :class:`DeckError` listing every bad row as ``file:line: SECTION: what
was found; expected ...``. What the rows *mean* for a tetherdyn case is
:mod:`tetherdyn.io.moordyn_case`.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TypeVar

from tetherdyn.io.errors import CaseError, did_you_mean

__all__ = ["Body", "Deck", "DeckError", "Line", "LineType", "Option", "Point", "Rod",
           "RodType", "Section", "is_moordyn_deck", "number", "parse_deck", "read_deck"]

#: Largest deck read, in bytes (a deck of a thousand lines is about 100 kB).
MAX_BYTES = 4 * 1_048_576


class DeckError(CaseError):
    """A MoorDyn input file is malformed; :attr:`messages` has one ``file:line: ...`` each."""


# -- the typed rows -------------------------------------------------------------------------

_T = TypeVar("_T")
Vec3 = tuple[float, float, float]
#: A field that is a number or, where MoorDyn allows it, text (a file name, ``a|b``).
Value = float | str


@dataclass(frozen=True)
class LineType:
    """A row of LINE TYPES (v1 columns reordered into v2's)."""

    name: str
    diameter: float  #: volume-equivalent diameter d [m]
    mass_per_length: float  #: mass per length in air [kg/m]
    ea: Value  #: axial stiffness [N], or a curve file, or ``EA_s|EA_d`` (viscoelastic)
    ba: Value  #: internal damping [N s], negative: minus the fraction of critical damping
    ei: Value  #: bending stiffness [N m^2] (0 in v1)
    cd: float  #: normal drag coefficient, on d [-]
    ca: float  #: normal added-mass coefficient [-]
    cdax: float  #: axial drag coefficient, on pi d [-]
    caax: float  #: axial added-mass coefficient [-]
    viv: tuple[str, ...] = ()  #: optional Cl, dF, cF (VIV lift), as written
    line: int = field(default=0, compare=False)  #: line number in the file


@dataclass(frozen=True)
class RodType:
    """A row of ROD TYPES (kept as written: rods have no equivalent in tetherdyn)."""

    name: str
    fields: tuple[str, ...]
    line: int = field(default=0, compare=False)


@dataclass(frozen=True)
class Body:
    """A row of BODIES; ``kind`` is free, fixed, coupled, coupled_pinned or turbine."""

    id: int
    attachment: str  #: as written (``Coupled``, ``Vessel``, ``Free``, ...)
    kind: str
    position: Vec3  #: reference point, global [m]
    angles: Vec3  #: roll, pitch, yaw [deg] (R = R_x R_y R_z)
    mass: float  #: [kg]
    rest: tuple[str, ...]  #: CG, I, Volume, CdA, Ca as written (``a|b|c`` allowed)
    line: int = field(default=0, compare=False)

    def to_global(self, p: tuple[float, float, float]) -> list[float]:
        """The global position [m] of the body-frame point ``p`` at the body's initial pose:
        ``position + R p``, MoorDyn-C's R = R_x(roll) R_y(pitch) R_z(yaw)."""
        r, q, y = (math.radians(a) for a in self.angles)
        x0, y0, z0 = p
        x1, y1 = x0 * math.cos(y) - y0 * math.sin(y), x0 * math.sin(y) + y0 * math.cos(y)
        x2, z2 = x1 * math.cos(q) + z0 * math.sin(q), -x1 * math.sin(q) + z0 * math.cos(q)
        y3, z3 = y1 * math.cos(r) - z2 * math.sin(r), y1 * math.sin(r) + z2 * math.cos(r)
        return [self.position[0] + x2, self.position[1] + y3, self.position[2] + z3]


@dataclass(frozen=True)
class Rod:
    """A row of RODS; end positions are in the frame of what it is attached to."""

    id: int
    rod_type: str
    attachment: str
    end_a: Vec3
    end_b: Vec3
    n_segments: int
    outputs: str
    line: int = field(default=0, compare=False)

    @property
    def body(self) -> int | None:
        """The body it is attached to (``Body2``, ``Body2Pinned``), else ``None``."""
        m = re.fullmatch(r"BODY(\d+)(PINNED)?", self.attachment.upper())
        return int(m.group(1)) if m else None


@dataclass(frozen=True)
class Point:
    """A row of POINTS (v1: NODE or CONNECTION PROPERTIES).

    ``kind`` is fixed, coupled, free, body or turbine; ``body`` the N of ``BodyN``/``TurbineN``.
    ``force`` is v1's FX FY FZ (headed kN in files, documented as N; zero in v2).
    """

    id: int
    attachment: str
    kind: str
    body: int | None
    position: Vec3  #: global [m], or in the body's frame for ``BodyN``
    mass: float  #: [kg]
    volume: float  #: [m^3]
    cda: float  #: drag area [m^2]
    ca: float  #: added-mass coefficient [-]
    force: Vec3 = (0.0, 0.0, 0.0)
    line: int = field(default=0, compare=False)


@dataclass(frozen=True)
class Line:
    """A row of LINES; ends are point IDs as text, or rod ends ``R1A``/``R1B`` (v2)."""

    id: int
    line_type: str
    end_a: str  #: node 0 (v1: NodeAnch)
    end_b: str  #: node NumSegs (v1: NodeFair)
    length: float  #: unstretched [m]
    n_segments: int
    outputs: str = "-"
    line: int = field(default=0, compare=False)


@dataclass(frozen=True)
class Option:
    """A line of OPTIONS: ``value keyword``; ``key`` as written."""

    key: str
    value: str
    line: int = field(default=0, compare=False)


@dataclass(frozen=True)
class Section:
    """A section with no equivalent (FAILURE, CONTROL, ...): its title and number of rows."""

    title: str
    n_rows: int
    line: int = field(default=0, compare=False)


@dataclass(frozen=True)
class Deck:
    """A parsed MoorDyn input file."""

    version: int  #: 1 or 2
    title: tuple[str, ...] = ()
    line_types: tuple[LineType, ...] = ()
    rod_types: tuple[RodType, ...] = ()
    bodies: tuple[Body, ...] = ()
    rods: tuple[Rod, ...] = ()
    points: tuple[Point, ...] = ()
    lines: tuple[Line, ...] = ()
    options: tuple[Option, ...] = ()
    outputs: tuple[str, ...] = ()
    other_sections: tuple[Section, ...] = ()
    source: str | None = field(default=None, compare=False)  #: the file, for messages

    def option(self, *names: str) -> Option | None:
        """The last option given under any of ``names`` (case-insensitive), else ``None``."""
        wanted = {n.lower() for n in names}
        found = [o for o in self.options if o.key.lower() in wanted]
        return found[-1] if found else None

    def line_type(self, name: str) -> LineType | None:
        """The line type called ``name``."""
        return next((t for t in self.line_types if t.name == name), None)

    def point(self, pid: int) -> Point | None:
        """The point with ID ``pid``."""
        return next((p for p in self.points if p.id == pid), None)

    def body(self, bid: int) -> Body | None:
        """The body with ID ``bid``."""
        return next((b for b in self.bodies if b.id == bid), None)

    def rod(self, rid: int) -> Rod | None:
        """The rod with ID ``rid``."""
        return next((r for r in self.rods if r.id == rid), None)


# -- sections ---------------------------------------------------------------------------------

#: (section, header pattern), in the order they are tried on a header line.
_HEADERS: tuple[tuple[str, re.Pattern[str]], ...] = tuple(
    (name, re.compile(pattern)) for name, pattern in (
        ("line_types", r"\bLINE\s+(TYPES|DICTIONARY)\b"),
        ("rod_types", r"\bROD\s+(TYPES|DICTIONARY)\b"),
        ("bodies", r"\b(BODIES|BODY\s+(LIST|PROPERTIES))\b"),
        ("rods", r"\b(RODS|ROD\s+(LIST|PROPERTIES))\b"),
        ("points", r"\b(POINTS|POINT\s+(LIST|PROPERTIES)|CONNECTION\s+PROPERTIES|"
                   r"NODE\s+PROPERTIES|CONNECTIONS)\b"),
        ("lines", r"\b(LINES|LINE\s+(LIST|PROPERTIES))\b"),
        ("syrope_ic", r"\bSYROPE\s+IC\b"),
        ("failure", r"\bFAILURES?\b"),
        ("control", r"\bCONTROL\b"),
        ("external_loads", r"\bEXTERNAL\s+LOADS\b"),
        ("options", r"\bOPTIONS\b"),
        ("outputs", r"\bOUTPUTS?\b"),
    ))
_TABLES = ("line_types", "rod_types", "bodies", "rods", "points", "lines", "syrope_ic",
           "failure", "control", "external_loads")
#: FAST v8 MoorDyn-F's count line before a table's column names (``1  NTypes  - ...``).
_COUNT_LINE = re.compile(r"\s*\d+\s+N[A-Za-z]+\b")
_NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eEdD][+-]?\d+)?")

#: Column names of each table, for messages.
COLUMNS = {
    "line_types_2": "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx [Cl dF cF]",
    "line_types_1": "LineType Diam MassDenInAir EA BA/-zeta Can Cat Cdn Cdt",
    "rod_types": "TypeName Diam Mass/m Cd Ca CdEnd CaEnd",
    "bodies": "ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG I Volume CdA Ca",
    "rods": "ID RodType Attachment Xa Ya Za Xb Yb Zb NumSegs RodOutputs",
    "points_2": "ID Attachment X Y Z Mass Volume CdA Ca",
    "points_1": "Node Type X Y Z M V FX FY FZ [CdA CA]",
    "lines_2": "ID LineType AttachA AttachB UnstrLen NumSegs [LineOutputs]",
    "lines_1": "Line LineType UnstrLen NumSegs NodeAnch NodeFair [Flags/Outputs]",
}

_POINT_KINDS = {"ANCHOR": "fixed", "FIXED": "fixed", "FIX": "fixed",
                "FAIRLEAD": "coupled", "VESSEL": "coupled", "VES": "coupled",
                "COUPLED": "coupled", "CPLD": "coupled",
                "CONNECT": "free", "CON": "free", "FREE": "free", "POINT": "free"}
_BODY_KINDS = {"FREE": "free", "FIXED": "fixed", "FIX": "fixed", "ANCHOR": "fixed",
               "COUPLED": "coupled", "VESSEL": "coupled", "VES": "coupled", "CPLD": "coupled",
               "COUPLEDPINNED": "coupled_pinned", "VESSELPINNED": "coupled_pinned",
               "VESPIN": "coupled_pinned", "CPLDPIN": "coupled_pinned"}


@dataclass
class _Row:
    """One data row of a section: its tokens, line number and section title."""

    tokens: list[str]
    line: int
    title: str


@dataclass
class _Raw:
    """The rows of each section before they are interpreted."""

    title: list[str] = field(default_factory=list)
    tables: dict[str, list[_Row]] = field(default_factory=dict)
    titles: dict[str, tuple[str, int]] = field(default_factory=dict)
    options: list[_Row] = field(default_factory=list)
    outputs: list[str] = field(default_factory=list)
    unknown: list[Section] = field(default_factory=list)


def _strip(text: str) -> str:
    return text.split("#", 1)[0].strip()


def _section_of(line: str) -> str | None:
    upper = line.upper()
    for name, pattern in _HEADERS:
        if pattern.search(upper):
            return name
    return None


def _header_title(line: str) -> str:
    return re.sub(r"\s+", " ", line.strip().strip("-").strip()) or "---"


def _split_sections(text: str) -> _Raw:
    """Sort the lines of a deck into its sections (no interpretation yet)."""
    raw = _Raw()
    lines = text.splitlines()
    current: str | None = None  # None: the title block
    skip = 0
    unknown: Section | None = None
    for i, line in enumerate(lines, start=1):
        if "---" in line:
            name = _section_of(line)
            if unknown is not None:
                raw.unknown.append(unknown)
                unknown = None
            if name is None:
                if current is None:
                    raw.title.append(line.strip())  # a banner line of the title block
                    continue
                current = "ended"
                title = _header_title(line)
                unknown = Section(title, 0, i)
                continue
            current = name
            raw.titles.setdefault(name, (_header_title(line), i))
            if name in _TABLES:
                raw.tables.setdefault(name, [])
                skip = -2  # a count line may come first, then the two preset lines
            continue
        if current is None:
            if line.strip():
                raw.title.append(line.strip())
            continue
        if current == "ended":
            if _strip(line) and unknown is not None:
                unknown = Section(unknown.title, unknown.n_rows + 1, unknown.line)
            continue
        if current in _TABLES:
            if skip == -2:
                skip = 2
                if _COUNT_LINE.match(line):
                    continue
            if skip > 0:
                skip -= 1
                continue
            body = _strip(line)
            if body:
                raw.tables[current].append(_Row(body.split(), i, raw.titles[current][0]))
        elif current == "options":
            body = _strip(line)
            if body:
                raw.options.append(_Row(body.split(), i, raw.titles[current][0]))
        elif current == "outputs":
            body = _strip(line)
            if body.upper() == "END":
                current = "ended"
                unknown = None
                continue
            raw.outputs += [t.strip("\"',") for t in re.split(r"[\s,]+", body) if t.strip("\"',")]
    if unknown is not None:
        raw.unknown.append(unknown)
    return raw


# -- interpreting rows -------------------------------------------------------------------------


class _Problems:
    """Problems found so far, as ``file:line: SECTION: ...`` messages."""

    def __init__(self, source: str | None) -> None:
        self.source = source or "(deck)"
        self.messages: list[str] = []

    def add(self, row: _Row | None, text: str, title: str | None = None) -> None:
        where = f"{self.source}:{row.line}" if row is not None else self.source
        sec = row.title if row is not None else (title or "")
        self.messages.append(f"{where}: {sec}: {text}" if sec else f"{where}: {text}")


class _Bad(Exception):
    """A row could not be read (its problem is already recorded)."""


def number(text: str) -> float | None:
    """``text`` as MoorDyn reads a number (``1e8``, ``384.243E6``, Fortran's ``1.0D8``), else
    ``None``."""
    if not _NUMBER.fullmatch(text):
        return None
    return float(text.replace("d", "e").replace("D", "E"))


class _Fields:
    """Typed access to the fields of one row; a bad field records its problem and raises."""

    def __init__(self, row: _Row, columns: str, problems: _Problems) -> None:
        self.row, self.columns, self.problems = row, columns, problems
        self.names = columns.replace("[", "").replace("]", "").split()

    def fail(self, text: str) -> _Bad:
        self.problems.add(self.row, f"{text}; expected {self.columns}")
        return _Bad()

    def _name(self, i: int) -> str:
        return f"{self.names[i]} (field {i + 1})" if i < len(self.names) else f"field {i + 1}"

    def number(self, i: int) -> float:
        v = number(self.row.tokens[i])
        if v is None:
            raise self.fail(f"{self._name(i)}: {self.row.tokens[i]!r} is not a number")
        return v

    def integer(self, i: int) -> int:
        text = self.row.tokens[i]
        if not re.fullmatch(r"[+-]?\d+", text):
            raise self.fail(f"{self._name(i)}: {text!r} is not a whole number")
        return int(text)

    def value(self, i: int) -> Value:
        text = self.row.tokens[i]
        v = number(text)
        return text if v is None else v

    def vec(self, i: int) -> Vec3:
        return (self.number(i), self.number(i + 1), self.number(i + 2))


def _count(row: _Row, problems: _Problems, allowed: tuple[int, ...], columns: str) -> None:
    n = len(row.tokens)
    if n not in allowed:
        want = (f"{allowed[0]} to {allowed[-1]}" if len(allowed) > 2
                else " or ".join(str(a) for a in allowed))
        problems.add(row, f"{n} field{'s' if n != 1 else ''} in {' '.join(row.tokens)!r}; "
                          f"expected {want}: {columns}")
        raise _Bad()


def _version(raw: _Raw, problems: _Problems) -> int:
    rows = raw.tables.get("line_types", [])
    if not rows:
        problems.add(None, "no line types: a MoorDyn input file needs a LINE TYPES section "
                           "with at least one row", "LINE TYPES")
        return 2
    return 1 if len(rows[0].tokens) == 9 else 2


def _line_type(row: _Row, version: int, problems: _Problems) -> LineType:
    if version == 1:
        cols = COLUMNS["line_types_1"]
        _count(row, problems, (9,), cols + " (a v1 deck: its first line type has 9 fields)")
        f = _Fields(row, cols, problems)
        # v1: Can Cat Cdn Cdt -> v2: Cd = Cdn, Ca = Can, CdAx = Cdt, CaAx = Cat
        return LineType(row.tokens[0], f.number(1), f.number(2), f.value(3), f.value(4), 0.0,
                        cd=f.number(7), ca=f.number(5), cdax=f.number(8), caax=f.number(6),
                        line=row.line)
    cols = COLUMNS["line_types_2"]
    _count(row, problems, (10, 11, 12, 13), cols + " (v2), or 9 in a v1 deck")
    f = _Fields(row, cols, problems)
    return LineType(row.tokens[0], f.number(1), f.number(2), f.value(3), f.value(4),
                    f.value(5), cd=f.number(6), ca=f.number(7), cdax=f.number(8),
                    caax=f.number(9), viv=tuple(row.tokens[10:]), line=row.line)


def _kind(f: _Fields, i: int, kinds: dict[str, str], numbered: tuple[str, ...],
          allowed: str) -> tuple[str, int | None]:
    text = f.row.tokens[i].upper()
    if text in kinds:
        return kinds[text], None
    for prefix in numbered:
        m = re.fullmatch(prefix + r"(\d+)", text)
        if m:
            return prefix.lower(), int(m.group(1))
    raise f.fail(f"{f._name(i)}: {f.row.tokens[i]!r}: unknown attachment (allowed: {allowed})")


def _point(row: _Row, version: int, problems: _Problems) -> Point:
    if version == 1:
        cols = COLUMNS["points_1"]
        _count(row, problems, (10, 12), cols)
        f = _Fields(row, cols, problems)
        kind, body = _kind(f, 1, _POINT_KINDS, (), "Fixed, Vessel, Connect")
        cda, ca = (f.number(10), f.number(11)) if len(row.tokens) == 12 else (0.0, 0.0)
        return Point(f.integer(0), row.tokens[1], kind, body, f.vec(2), f.number(5),
                     f.number(6), cda, ca, force=f.vec(7), line=row.line)
    cols = COLUMNS["points_2"]
    _count(row, problems, (9,), cols)
    f = _Fields(row, cols, problems)
    kind, body = _kind(f, 1, _POINT_KINDS, ("BODY", "TURBINE"),
                       "Fixed, Coupled, Free, BodyN, TurbineN")
    return Point(f.integer(0), row.tokens[1], kind, body, f.vec(2), f.number(5), f.number(6),
                 f.number(7), f.number(8), line=row.line)


def _line(row: _Row, version: int, problems: _Problems) -> Line:
    cols = COLUMNS[f"lines_{version}"]
    _count(row, problems, (6, 7), cols)
    f = _Fields(row, cols, problems)
    outputs = row.tokens[6] if len(row.tokens) == 7 else "-"
    if version == 1:
        return Line(f.integer(0), row.tokens[1], str(f.integer(4)), str(f.integer(5)),
                    f.number(2), f.integer(3), outputs, line=row.line)
    ends = []
    for i in (2, 3):
        text = row.tokens[i].upper()
        if not re.fullmatch(r"\d+|R\d+[AB]", text):
            raise f.fail(f"{f._name(i)}: {row.tokens[i]!r}: expected a point ID or a rod end "
                         "(R1A, R1B)")
        ends.append(str(int(text)) if text.isdigit() else text)
    return Line(f.integer(0), row.tokens[1], ends[0], ends[1], f.number(4), f.integer(5),
                outputs, line=row.line)


def _body(row: _Row, problems: _Problems) -> Body:
    cols = COLUMNS["bodies"]
    _count(row, problems, (14,), cols)
    f = _Fields(row, cols, problems)
    kind, _ = _kind(f, 1, _BODY_KINDS, ("TURBINE",), "Free, Fixed, Coupled, CoupledPinned, "
                                                    "TurbineN")
    return Body(f.integer(0), row.tokens[1], kind, f.vec(2), f.vec(5), f.number(8),
                tuple(row.tokens[9:14]), line=row.line)


def _rod(row: _Row, problems: _Problems) -> Rod:
    cols = COLUMNS["rods"]
    _count(row, problems, (10, 11), cols)
    f = _Fields(row, cols, problems)
    att = row.tokens[2].upper()
    if not (att in _POINT_KINDS or att in ("PINNED", "PIN", "COUPLEDPINNED", "VESSELPINNED",
                                           "VESPIN", "CPLDPIN")
            or re.fullmatch(r"(BODY\d+(PINNED)?|TURBINE\d+)", att)):
        raise f.fail(f"{f._name(2)}: {row.tokens[2]!r}: unknown attachment (allowed: Fixed, "
                     "Pinned, BodyN, BodyNPinned, Coupled, CoupledPinned, Free)")
    return Rod(f.integer(0), row.tokens[1], row.tokens[2], f.vec(3), f.vec(6), f.integer(9),
               row.tokens[10] if len(row.tokens) == 11 else "-", line=row.line)


def _rows(raw: _Raw, name: str, read: Callable[[_Row], _T]) -> list[_T]:
    out = []
    for row in raw.tables.get(name, []):
        try:
            out.append(read(row))
        except _Bad:
            continue
    return out


_SECTION_OF_KIND = {"point": "points", "line": "lines", "body": "bodies", "rod": "rods"}


def _check_references(deck: Deck, raw: _Raw, problems: _Problems) -> None:
    """IDs unique; every line's type and ends, every point's body, exist (in a row of the
    file: one that could not be read has its own message)."""
    titles = {k: v[0] for k, v in raw.titles.items()}

    def written(section: str) -> set[str]:
        first = (r.tokens[0] for r in raw.tables.get(section, []))
        return {str(int(t)) if t.isdigit() else t for t in first}

    def row(kind: str, line: int) -> _Row:
        sec = _SECTION_OF_KIND[kind]
        return _Row([], line, titles.get(sec, sec.upper()))

    for kind, items in (("point", deck.points), ("line", deck.lines), ("body", deck.bodies),
                        ("rod", deck.rods)):
        seen: dict[int, int] = {}
        for it in items:
            if it.id in seen:
                problems.add(row(kind, it.line),
                             f"{kind} ID {it.id} is given twice (first on line {seen[it.id]})")
            seen.setdefault(it.id, it.line)
    names = [t.name for t in deck.line_types]
    for ln in deck.lines:
        r = row("line", ln.line)
        if ln.line_type not in written("line_types"):
            problems.add(r, f"line {ln.id}: LineType {ln.line_type!r} is not in LINE TYPES"
                            f"{did_you_mean(ln.line_type, names)} (defined: "
                            f"{', '.join(names) or 'none'})")
        for label, end in (("AttachA", ln.end_a), ("AttachB", ln.end_b)):
            if end.isdigit():
                if end not in written("points"):
                    problems.add(r, f"line {ln.id}: {label} {end}: no point has this ID")
            elif end[1:-1] not in written("rods"):
                problems.add(r, f"line {ln.id}: {label} {end}: no rod has this ID")
    for p in deck.points:
        if p.kind == "body" and str(p.body) not in written("bodies"):
            problems.add(row("point", p.line),
                         f"point {p.id}: {p.attachment}: no body has this ID")


def parse_deck(text: str, source: str | None = None) -> Deck:
    """Parse the text of a MoorDyn v1 or v2 input file.

    Parameters
    ----------
    text : str
        The file's contents.
    source : str, optional
        The file's name, for messages.

    Raises
    ------
    DeckError
        Every malformed row (wrong number of fields, a field that is not a number, an unknown
        attachment), duplicate IDs and references to line types, points, bodies or rods that
        do not exist, each as ``file:line: SECTION: what; expected ...``.
    """
    raw = _split_sections(text)
    problems = _Problems(source)
    version = _version(raw, problems)

    def opt(row: _Row) -> Option:
        if len(row.tokens) < 2:
            problems.add(row, f"{' '.join(row.tokens)!r}: expected 'value keyword "
                              "[description]'")
            raise _Bad()
        return Option(row.tokens[1], row.tokens[0], line=row.line)

    deck = Deck(
        version=version,
        title=tuple(raw.title),
        line_types=tuple(_rows(raw, "line_types",
                               lambda r: _line_type(r, version, problems))),
        rod_types=tuple(RodType(r.tokens[0], tuple(r.tokens[1:]), line=r.line)
                        for r in raw.tables.get("rod_types", [])),
        bodies=tuple(_rows(raw, "bodies", lambda r: _body(r, problems))),
        rods=tuple(_rows(raw, "rods", lambda r: _rod(r, problems))),
        points=tuple(_rows(raw, "points", lambda r: _point(r, version, problems))),
        lines=tuple(_rows(raw, "lines", lambda r: _line(r, version, problems))),
        options=tuple(o for o in (_try(opt, r) for r in raw.options) if o is not None),
        outputs=tuple(raw.outputs),
        other_sections=tuple(
            [Section(raw.titles[n][0], len(raw.tables[n]), raw.titles[n][1])
             for n in ("syrope_ic", "failure", "control", "external_loads") if n in raw.titles]
            + [s for s in raw.unknown if s.n_rows]),
        source=source,
    )
    if not raw.tables.get("lines"):
        problems.add(None, "no lines: a MoorDyn input file needs a LINES section with at "
                           "least one row", "LINES")
    _check_references(deck, raw, problems)
    if problems.messages:
        raise DeckError(problems.messages, source=source)
    return deck


def _try(read: Callable[[_Row], Option], row: _Row) -> Option | None:
    try:
        return read(row)
    except _Bad:
        return None


def read_deck(path: str | Path) -> Deck:
    """Read and parse the MoorDyn input file ``path`` (see :func:`parse_deck`)."""
    p = Path(path)
    if not p.is_file():
        what = "is a directory, not a MoorDyn input file" if p.is_dir() else "file not found"
        raise DeckError([f"{p}: {what}"], source=str(p))
    try:
        size = p.stat().st_size
        if size > MAX_BYTES:
            raise DeckError([f"{p}: {size} bytes; a MoorDyn input file may have at most "
                             f"{MAX_BYTES} bytes"], source=str(p))
        text = p.read_text(encoding="utf-8", errors="strict")
    except UnicodeDecodeError:
        text = p.read_text(encoding="latin-1")  # decks written on Windows
    except OSError as exc:
        raise DeckError([f"{p}: cannot read: {exc.strerror or exc}"], source=str(p)) from None
    return parse_deck(text, source=str(p))


def is_moordyn_deck(path: str | Path) -> bool:
    """Whether ``path`` is a MoorDyn input file: a line with ``---`` and LINE TYPES (or LINE
    DICTIONARY), and no YAML name. Missing or unreadable files are not decks."""
    p = Path(path)
    if p.suffix.lower() in (".yaml", ".yml") or not p.is_file():
        return False
    try:
        with p.open("rb") as fh:
            head = fh.read(MAX_BYTES).decode("latin-1")
    except OSError:
        return False
    pattern = _HEADERS[0][1]
    return any("---" in ln and pattern.search(ln.upper()) and not ln.lstrip().startswith("#")
               for ln in head.splitlines())
