"""MoorDyn input files mapped onto tetherdyn cases: :func:`deck_to_case`, :func:`load_deck_case`.

* :func:`deck_to_case` maps a parsed deck (:mod:`tetherdyn.io.moordyn_deck`) onto a case
  mapping, validated afterwards by the case schema like any case file; :func:`load_deck_case`
  reads, maps and validates a deck file (``tetherdyn check``, ``statics`` and ``run`` accept
  one through :func:`tetherdyn.io.case.load_case`).
* :func:`tetherdyn.io.moordyn_writer.case_to_deck` is the other direction: a case's lines as a
  v2 deck (``tetherdyn convert``).

Both directions list what has no equivalent, by name, as :class:`Finding` objects: ``not
supported`` (physics the other side cannot express: bending stiffness EI, rods, bodies that
are not buoys, a buoy, waves), ``ignored`` (the other program's numerical and output
settings) and ``note`` (a mapping that is a choice, e.g. a coupled point made a
fixed end). Nothing is dropped without a finding. :func:`load_deck_case` gives each one to the
logger ``tetherdyn.moordyn`` (level WARNING, so that Python prints it on stderr when no logging
is configured, as the case checks' warnings are).

Conventions, MoorDyn -> tetherdyn (the table of ``docs/user-guide.md``, "MoorDyn input files"):
MoorDyn's diameter is the volume-equivalent one, as tetherdyn's; ``Cd`` acts on the diameter
and ``CdAx`` on the circumference pi d (MoorDyn-C's line model), as ``cdn`` and ``cdt`` do;
``Ca``, ``CaAx`` are ``can``, ``cat``; ``BA`` is ``ba`` [N s] (elastic law only), and a negative
BA, MoorDyn's damping ratio of its segments' axial modes, becomes the N s it means for each line
(:func:`ratio_damping`). The seabed: MoorDyn's ``kBot`` and ``cBot`` act per unit
area (on d times the segment length), tetherdyn's ``seabed.stiffness`` and ``damping`` per unit
length, so ``stiffness = kBot d`` and ``damping = cBot d`` (one seabed serves all the lines:
with several diameters the largest is used, and said). Defaults are MoorDyn-C's: g = 9.80665
m/s^2, rho = 1025 kg/m^3, kBot = 3e6 Pa/m, cBot = 3e5 Pa s/m.

Ends: a Fixed point is an ``anchor`` on the seabed, else ``fixed``; a Coupled point is a
``coupled`` end named ``point<ID>`` (the host moves it through :class:`tetherdyn.Mooring`); a
point on a Coupled body a ``vessel`` end on the vessel ``body<ID>`` the host moves (MoorDyn's
absolute pose: reference point at the origin, rotations x-y-z); a point on a fixed body, or a
rod end, is ``fixed`` at its initial position; a free
point at one line's end is a ``force`` end, its buoyancy less its weight; a free point joining
lines is held ``fixed`` at its initial position (a case's lines do not join), said so. The
deck's only free body becomes the buoy when it can (:mod:`tetherdyn.io.moordyn_body`), its
points ``buoy`` ends, each line turned to run from its anchor to the buoy.
"""

from __future__ import annotations

import logging
import re
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

from tetherdyn.io.moordyn_body import BodyFindingKind, body_buoy, buoy_blockers, vector_text
from tetherdyn.io.moordyn_deck import (
    Body,
    Deck,
    DeckError,
    LineType,
    Point,
    number,
    read_deck,
)
from tetherdyn.io.moordyn_deck import Line as DeckLine

if TYPE_CHECKING:  # pragma: no cover
    from tetherdyn.model.case import Case

__all__ = ["DeckConversion", "Finding", "coupled_point_name", "coupled_point_order",
           "deck_to_case", "load_deck_case"]

logger = logging.getLogger("tetherdyn.moordyn")

#: MoorDyn-C's defaults: gravity [m/s^2] (the weight moordyn 2.7.2 gives a node of a deck
#: without ``g``), water density [kg/m^3], seabed stiffness [Pa/m] and damping [Pa s/m].
G_MOORDYN, RHO_MOORDYN, KBOT_MOORDYN, CBOT_MOORDYN = 9.80665, 1025.0, 3.0e6, 3.0e5

FindingKind = Literal["not supported", "ignored", "note"]


@dataclass(frozen=True)
class Finding:
    """One thing a conversion could not carry over, or carried over by a choice."""

    kind: FindingKind
    text: str

    def __str__(self) -> str:
        return f"{self.kind}: {self.text}"


def summarize(findings: tuple[Finding, ...]) -> str:
    """``2 not supported, 4 ignored, 1 note``: the findings counted by kind."""
    counts = [(k, sum(f.kind == k for f in findings)) for k in ("not supported", "ignored")]
    notes = sum(f.kind == "note" for f in findings)
    parts = [f"{n} {k}" for k, n in counts if n] + ([f"{notes} note{'s' * (notes != 1)}"]
                                                    if notes else [])
    return ", ".join(parts) if parts else "everything has an equivalent"


@dataclass(frozen=True)
class DeckConversion:
    """A deck mapped onto a case: ``data`` (the case mapping, SI) and the findings."""

    deck: Deck
    data: dict[str, Any]
    findings: tuple[Finding, ...]

    def summary(self) -> str:
        """``MoorDyn v2 input file: 1 line type, 3 lines; 2 not supported, 4 ignored``."""
        nt, nl = len(self.data["line_types"]), len(self.data["lines"])
        return (f"MoorDyn v{self.deck.version} input file: {nt} line type{'s' * (nt != 1)}, "
                f"{nl} line{'s' * (nl != 1)}; {summarize(self.findings)}")


def _plural(word: str, items: list[Any]) -> str:
    return f"{word}{'s' if len(items) != 1 else ''} {', '.join(str(i) for i in items)}"


# -- options -------------------------------------------------------------------------------------

_MAPPED = {"wtrdpth": "depth", "depth": "depth", "rho": "rho", "wtrdnsty": "rho", "rhow": "rho",
           "g": "g", "gravity": "g", "kbot": "kbot", "kb": "kbot", "cbot": "cbot", "cb": "cbot",
           "frictioncoefficient": "mu"}
#: MoorDyn's own numerical, initial-condition and output settings: no meaning for tetherdyn.
_IGNORED = {"dtm", "dt", "cfl", "tscheme", "dtic", "icdt", "tmaxic", "ictmax", "cdscaleic",
            "icdfac", "threshic", "icthresh", "icgendynamic", "dtout", "writeunits", "writelog",
            "disableoutput", "disableouttime", "echo", "outswitch", "unifycurrentgrid",
            "dtwave", "inertialf", "inertialf_rampt"}
#: Physics options with no equivalent, and why.
_UNSUPPORTED = {
    "wavekin": "MoorDyn's own wave kinematics (give environment.waves)",
    "currents": "MoorDyn's own current input (give environment.current)",
    "waterkin": "MoorDyn-F's water-kinematics file (give environment.waves and current)",
    "seafloorfile": "a bathymetry grid (tetherdyn's seabed is a plane, optionally sloped)",
    "fileic": "a saved initial state (tetherdyn solves the static state)",
    "icfile": "a saved initial state (tetherdyn solves the static state)",
    "fricdamp": "MoorDyn's friction ramp (tetherdyn regularizes Coulomb friction below "
                "seabed.friction_velocity)",
    "statdynfricscale": "MoorDyn's static-to-dynamic friction ratio (tetherdyn's friction "
                        "has one coefficient)",
    "mu_kt": "MoorDyn-F's friction model", "mu_ka": "MoorDyn-F's friction model",
    "cv": "MoorDyn-F's friction model", "mc": "MoorDyn-F's friction model",
}


class _FromDeck:
    """The state of one deck -> case mapping: findings and hard problems so far."""

    def __init__(self, deck: Deck, base_dir: Path) -> None:
        self.deck, self.base = deck, base_dir
        self.src = deck.source or "(deck)"
        self.findings: list[Finding] = []
        self.problems: list[str] = []

    def add(self, kind: FindingKind, text: str) -> None:
        self.findings.append(Finding(kind, text))

    def problem(self, line: int, section: str, text: str) -> None:
        self.problems.append(f"{self.src}:{line}: {section}: {text}")

    # options
    def options(self) -> dict[str, float]:
        values: dict[str, float] = {}
        ignored: list[str] = []
        for opt in self.deck.options:
            key = opt.key.lower()
            if key in _MAPPED:
                v = number(opt.value)
                if v is None:
                    what = ("a bathymetry file has no equivalent: give the depth as a number"
                            if _MAPPED[key] == "depth" else "expected a number")
                    self.problem(opt.line, "OPTIONS", f"{opt.key} {opt.value!r}: {what}")
                    continue
                values[_MAPPED[key]] = v
                if key == "rhow":
                    self.add("note", f"option rhoW = {opt.value} (MoorDyn-F's keyword) is read "
                                     "as the water density; MoorDyn-C does not read it (it reads "
                                     "rho or WtrDnsty) and would use 1025 kg/m^3")
            elif key in _IGNORED:
                ignored.append(f"{opt.key} = {opt.value}")
            elif key in ("wavekin", "currents") and number(opt.value) == 0.0:
                continue  # none: as tetherdyn's default
            elif key in _UNSUPPORTED:
                self.add("not supported", f"option {opt.key} = {opt.value}: {_UNSUPPORTED[key]}")
            else:
                self.add("not supported", f"option {opt.key} = {opt.value}: not an option "
                                          "tetherdyn's reader knows")
        if ignored:
            self.add("ignored", f"{_plural('option', ignored)}: MoorDyn's numerical, "
                                "initial-condition and output settings (tetherdyn's are in the "
                                "solver and output sections)")
        if "depth" not in values:
            self.problems.append(f"{self.src}: OPTIONS: WtrDpth is missing: the water depth is "
                                 "needed (the seabed is at z = -WtrDpth)")
        if "g" not in values:
            self.add("note", f"g is not given: MoorDyn-C's default {G_MOORDYN} m/s^2 is used "
                             "(MoorPy's is 9.81)")
        return values

    # line types
    def line_type(self, t: LineType) -> dict[str, Any] | None:
        law = self.law(t)
        if law is None:
            return None
        out: dict[str, Any] = {}
        if isinstance(t.ba, float) and t.ba > 0.0 and law["kind"] == "elastic":
            out["ba"] = t.ba
        elif not (isinstance(t.ba, float) and (t.ba == 0.0 or (t.ba < 0.0
                                                              and law["kind"] == "elastic"))):
            what = (f"{t.ba:g} N s" if isinstance(t.ba, float) and t.ba > 0.0 else
                    f"{t.ba:g} (a damping ratio)" if isinstance(t.ba, float) else repr(t.ba))
            why = ("tetherdyn's internal damping is for the elastic law only"
                   if isinstance(t.ba, float) else "a damping curve has no equivalent")
            self.add("not supported", f"BA (internal damping) of line type {t.name}: {what}; "
                                      f"{why}: the line type has none")
        if not (isinstance(t.ei, float) and t.ei == 0.0):
            self.add("not supported", f"EI (bending stiffness) of line type {t.name}: "
                                      f"{t.ei if isinstance(t.ei, str) else f'{t.ei:g}'}; "
                                      "tetherdyn's lines are perfectly flexible")
        if t.viv and number(t.viv[0]) != 0.0:
            self.add("not supported", f"Cl (VIV lift) of line type {t.name}: "
                                      f"{' '.join(t.viv)}")
        return {"diameter": t.diameter, "mass_per_length": t.mass_per_length, "cdn": t.cd,
                "cdt": t.cdax, "can": t.ca, "cat": t.caax, "law": law, **out}

    def law(self, t: LineType) -> dict[str, Any] | None:
        if isinstance(t.ea, float):
            return {"kind": "elastic", "ea": t.ea}
        if "|" in t.ea:
            parts = t.ea.split("|")
            if parts[0].upper().startswith("SYROPE:"):
                self.add("not supported", f"EA {t.ea!r} (the Syrope model) of line type "
                                          f"{t.name}: its lines are not converted")
                return None
            static = number(parts[0])
            if static is None:
                self.problem(t.line, "LINE TYPES", f"EA {t.ea!r} of line type {t.name}: "
                                                   "expected EA_s|EA_d with numbers")
                return None
            self.add("not supported", f"the dynamic stiffness of the viscoelastic EA {t.ea!r} "
                                      f"of line type {t.name}: its static EA_s = {static:g} N "
                                      "is used")
            return {"kind": "elastic", "ea": static}
        strain, tension = self.curve(t, t.ea)
        if not strain:
            return None
        self.add("note", f"EA of line type {t.name}: the tension-strain table {t.ea} "
                         f"({len(strain)} points) is written inline")
        return {"kind": "table", "strain": strain, "tension": tension}

    def curve(self, t: LineType, name: str) -> tuple[list[float], list[float]]:
        """MoorDyn's curve file ``name``: 3 header lines, then ``strain tension`` rows."""
        path = Path(name)
        path = path if path.is_absolute() else self.base / path
        try:
            text = path.read_text(encoding="utf-8", errors="replace")
        except OSError as exc:
            self.problem(t.line, "LINE TYPES", f"EA {t.ea!r} of line type {t.name}: not a "
                                               f"number, and the curve file {path} cannot be "
                                               f"read: {exc.strerror or exc}")
            return [], []
        strain, tension = [], []
        for i, row in enumerate(text.splitlines()[3:], start=4):
            tokens = row.split("#", 1)[0].split()
            if not tokens:
                continue
            e = number(tokens[0]) if tokens else None
            f = number(tokens[1]) if len(tokens) > 1 else None
            if e is None or f is None:
                self.problems.append(f"{path}:{i}: {row.strip()!r}: expected 'strain tension' "
                                     f"(the EA curve of line type {t.name}, after 3 header "
                                     "lines)")
                return [], []
            strain.append(e)
            tension.append(f)
        return strain, tension


# -- ends ------------------------------------------------------------------------------------


class _Ends(_FromDeck):
    """Line ends from points, bodies and rods."""

    def __init__(self, deck: Deck, base_dir: Path) -> None:
        super().__init__(deck, base_dir)
        self.depth = 0.0
        self.rho = RHO_MOORDYN
        self.g = G_MOORDYN
        self.uses: dict[str, list[tuple[int, str]]] = {}  # end text -> [(line id, A/B)]
        self.coupled: list[str] = []
        self.bodies: dict[int, list[str]] = {}  # body -> points used
        self.rods: dict[int, list[str]] = {}  # rod -> "line 3 end A"
        self.seen: set[int] = set()  # free points reported
        self.buoy: Body | None = None  # the free body that is the buoy
        self.buoy_points: dict[str, tuple[float, float, float]] = {}
        self.blocked: dict[int, list[str]] = {}  # free body -> why it is not the buoy
        self.vessels: dict[str, dict[str, Any]] = {}  # coupled bodies, as vessels

    def choose_buoy(self) -> None:
        """The deck's free body becomes the buoy if it can (:mod:`tetherdyn.io.moordyn_body`)."""
        for b in self.deck.bodies:
            if b.kind == "free":
                why = buoy_blockers(self.deck, b)
                if why:
                    self.blocked[b.id] = why
                elif self.buoy is None:
                    self.buoy = b

    def attach(self, lines: tuple[DeckLine, ...]) -> None:
        for ln in lines:
            self.uses.setdefault(ln.end_a, []).append((ln.id, "A"))
            self.uses.setdefault(ln.end_b, []).append((ln.id, "B"))

    def fixed(self, pos: list[float] | tuple[float, ...]) -> dict[str, Any]:
        on_bed = pos[2] <= -self.depth + 1e-9 * max(1.0, self.depth)
        return {"kind": "anchor" if on_bed else "fixed", "position": [float(x) for x in pos]}

    def end(self, text: str) -> dict[str, Any]:
        if not text.isdigit():
            return self.rod_end(text)
        p = self.deck.point(int(text))
        assert p is not None  # the parser checks references
        if p.kind != "free" and (p.mass or p.volume or p.cda) and p.id not in self.seen:
            self.seen.add(p.id)
            self.add("not supported", f"the mass {p.mass:g} kg, volume {p.volume:g} m^3 and "
                                      f"drag area {p.cda:g} m^2 of point {p.id} "
                                      f"({p.attachment}): a fixed end, or a point on a body, "
                                      "carries no load of its own")
        if p.kind == "fixed":
            return self.fixed(p.position)
        if p.kind in ("coupled", "turbine"):
            label = f"{p.id} ({p.attachment})"
            if label not in self.coupled:
                self.coupled.append(label)
            return {"kind": "coupled", "point": coupled_point_name(p.id),
                    "position": [float(x) for x in p.position]}
        if p.kind == "body":
            assert p.body is not None
            b = self.deck.body(p.body)
            assert b is not None
            if b is self.buoy:  # named after the first line on it: the fairlead of line N
                name = f"fairlead_{self.uses[str(p.id)][0][0]}"
                self.buoy_points[name] = p.position
                return {"kind": "buoy", "point": name}
            self.bodies.setdefault(b.id, [])
            if str(p.id) not in self.bodies[b.id]:
                self.bodies[b.id].append(str(p.id))
            if b.kind == "coupled":  # a vessel the host moves, in MoorDyn's absolute pose
                name = coupled_body_name(b.id)
                self.vessels[name] = {"reference_point": [0.0, 0.0, 0.0], "rotation": "xyz",
                                      "initial_pose": [*map(float, b.position),
                                                       *map(float, b.angles)]}
                return {"kind": "vessel", "vessel": name,
                        "position": [float(x) for x in p.position]}
            return self.fixed(b.to_global(p.position))
        return self.free_end(p)

    def free_end(self, p: Point) -> dict[str, Any]:
        uses = self.uses.get(str(p.id), [])
        first = p.id not in self.seen
        self.seen.add(p.id)
        if any(f != 0.0 for f in p.force) and first:
            self.add("not supported", f"the force (FX, FY, FZ) = {vector_text(p.force)} of point "
                                      f"{p.id} (v1 columns, headed kN, documented as N)")
        if len(uses) > 1:
            if first:
                lines = sorted({u[0] for u in uses})
                self.add("not supported", f"free point {p.id} ({p.attachment}, mass "
                                          f"{p.mass:g} kg, volume {p.volume:g} m^3) joining "
                                          f"{_plural('line', lines)}: tetherdyn's lines do not "
                                          "join at free points; these lines end fixed at its "
                                          f"initial position {vector_text(p.position)}")
            return self.fixed(p.position)
        fz = (self.rho * p.volume - p.mass) * self.g
        line = uses[0][0]
        if p.mass or p.volume:
            self.add("note", f"point {p.id} ({p.attachment}, mass {p.mass:g} kg, volume "
                             f"{p.volume:g} m^3), the free end of line {line}: a force end with "
                             f"its buoyancy less its weight, (0, 0, {fz:.7g}) N")
        if p.mass or p.cda or (p.ca and p.volume):
            self.add("not supported", f"the inertia and drag of point {p.id} (mass {p.mass:g} "
                                      f"kg, CdA {p.cda:g} m^2, Ca {p.ca:g}): a force end is "
                                      "massless and has no drag")
        return {"kind": "force", "force": [0.0, 0.0, fz]}

    def rod_end(self, text: str) -> dict[str, Any]:
        r = self.deck.rod(int(text[1:-1]))
        assert r is not None
        local = r.end_a if text.endswith("A") else r.end_b
        for ln, which in self.uses.get(text, []):
            label = f"line {ln} end {which}"
            if label not in self.rods.setdefault(r.id, []):
                self.rods[r.id].append(label)
        b = self.deck.body(r.body) if r.body is not None else None
        return self.fixed(b.to_global(local) if b is not None else list(local))

    def report_objects(self) -> None:
        if self.coupled:
            self.add("note", f"{_plural('point', self.coupled)}, coupled: ends of kind coupled "
                             "(point<ID>), moved by a host program through tetherdyn.Mooring; "
                             "statics and runs without a host hold them at the initial position")
        for b in self.deck.bodies:
            if b is self.buoy:
                continue
            pts = self.bodies.get(b.id)
            on = (f"its {_plural('point', pts)} {'are' if len(pts) > 1 else 'is a'} fixed "
                  f"end{'s' * (len(pts) > 1)} at the body's initial pose"
                  if pts else "no line is attached to it")
            if b.kind == "free":
                self.add("not supported", f"body {b.id} (Free, mass {b.mass:g} kg): not a buoy, "
                                          f"as {'; '.join(self.blocked.get(b.id, []))}; {on} "
                                          "(where `tetherdyn statics` would hold a buoy)")
            elif coupled_body_name(b.id) in self.vessels:
                self.add("note", f"body {b.id} ({b.attachment}): the vessel "
                                 f"{coupled_body_name(b.id)}, moved by a host through "
                                 "tetherdyn.Mooring (its pose as MoorDyn's: absolute, rotations "
                                 "x-y-z); its points are ends of kind vessel, held at its initial "
                                 "pose by statics and runs without a host")
                volume = number(b.rest[2]) if len(b.rest) > 2 else 0.0
                if b.mass or volume:
                    self.add("not supported", f"the mass {b.mass:g} kg and volume "
                                              f"{b.rest[2] if len(b.rest) > 2 else 0} m^3 of "
                                              f"coupled body {b.id}: MoorDyn adds its weight "
                                              "and buoyancy to the coupled force; "
                                              "tetherdyn's body forces are the lines' only")
            else:
                self.add("note", f"body {b.id} ({b.attachment}): not a buoy (its motion is a "
                                 f"coupling program's); {on}")
        for r in self.deck.rods:
            used = self.rods.get(r.id)
            on = (f"{', '.join(used)} on it: fixed at the rod's initial end position"
                  if used else "not converted")
            self.add("not supported", f"rod {r.id} (type {r.rod_type}, {r.attachment}): rods "
                                      f"have no equivalent; {on}")
        used_types = {r.rod_type for r in self.deck.rods}
        spare = [t.name for t in self.deck.rod_types if t.name not in used_types]
        if spare:
            self.add("ignored", f"rod {_plural('type', spare)}: used by no rod")
        unused = [str(p.id) for p in self.deck.points if str(p.id) not in self.uses]
        if unused:
            self.add("ignored", f"{_plural('point', unused)}: attached to no line")


def coupled_point_name(point_id: int) -> str:
    """The name of the coupled point a deck's Coupled point ``point_id`` becomes."""
    return f"point{point_id}"


def coupled_body_name(body_id: int) -> str:
    """The name of the vessel a deck's Coupled body ``body_id`` becomes."""
    return f"body{body_id}"


def coupled_point_order(deck: Deck) -> list[str]:
    """The names (:func:`coupled_point_name`) of the deck's Coupled points in MoorDyn's order of
    coupled degrees of freedom: the order of the POINTS section."""
    return [coupled_point_name(p.id) for p in deck.points if p.kind in ("coupled", "turbine")]


def deck_to_case(deck: Deck, base_dir: str | Path | None = None,
                 name: str | None = None) -> DeckConversion:
    """The case mapping (SI) of a parsed MoorDyn deck, and what has no equivalent.

    Parameters
    ----------
    deck : Deck
        From :func:`~tetherdyn.io.moordyn_deck.read_deck` or
        :func:`~tetherdyn.io.moordyn_deck.parse_deck`.
    base_dir : path, optional
        Folder of the deck, against which EA curve files resolve (default: the current one).
    name : str, optional
        The case's name (default: the deck file's stem).

    Raises
    ------
    DeckError
        A value the mapping needs is missing or unreadable (WtrDpth, an EA curve file).
    """
    m = _Ends(deck, Path(base_dir) if base_dir is not None else Path.cwd())
    opts = m.options()
    m.depth = opts.get("depth", 0.0)
    m.rho, m.g = opts.get("rho", RHO_MOORDYN), opts.get("g", G_MOORDYN)
    m.attach(deck.lines)
    m.choose_buoy()
    types: dict[str, dict[str, Any] | None] = {t.name: m.line_type(t) for t in deck.line_types}
    line_type_of = _damping_ratios(m, deck, types)
    lines: list[dict[str, Any]] = []
    outputs: dict[str, list[str]] = {}
    for ln in deck.lines:
        if types.get(line_type_of.get(ln.id, ln.line_type)) is None:
            m.add("not supported", f"line {ln.id}: its line type {ln.line_type} is not "
                                   "converted, so neither is the line")
            continue
        start, end = m.end(ln.end_a), m.end(ln.end_b)
        if start["kind"] == end["kind"] == "force":
            m.add("not supported", f"line {ln.id}: both its ends are free points ({ln.end_a}, "
                                   f"{ln.end_b}); a tetherdyn line needs an end with a "
                                   "prescribed position: not converted")
            continue
        if start["kind"] == "buoy" and end["kind"] != "buoy":
            start, end = end, start
            m.add("note", f"line {ln.id}: its end A is on the buoy: start and end are swapped (a "
                          "case's line runs from its anchor, s = 0, to the buoy)")
        n_points = min(10_000, max(3, ln.n_segments + 1))
        if n_points != ln.n_segments + 1:
            m.add("note", f"line {ln.id}: NumSegs {ln.n_segments} -> n_points {n_points} "
                          "(tetherdyn: 3 to 10000 points)")
        if ln.outputs not in ("-", ""):
            outputs.setdefault(ln.outputs, []).append(str(ln.id))
        lines.append({"name": f"line{ln.id}", "line_type": line_type_of.get(ln.id, ln.line_type),
                      "length": ln.length,
                      "n_points": n_points, "start": start, "end": end})
    m.report_objects()
    for flags, ids in outputs.items():
        m.add("ignored", f"LineOutputs {flags!r} of {_plural('line', ids)} (tetherdyn's outputs "
                         "are chosen in the output section)")
    if deck.outputs:
        m.add("ignored", f"OUTPUTS {', '.join(deck.outputs)} (tetherdyn's results hold the end "
                         "forces and shapes of every line)")
    for sec in deck.other_sections:
        m.add("not supported", f"the {sec.title} section ({sec.n_rows} "
                               f"row{'s' * (sec.n_rows != 1)})")
    if m.problems:
        raise DeckError(m.problems, source=deck.source)
    env: dict[str, Any] = {"depth": m.depth, "water_density": m.rho, "gravity": m.g}
    seabed = _seabed(m, opts, deck, {ln["line_type"] for ln in lines}, types)
    if seabed is not None:
        env["seabed"] = seabed
    data: dict[str, Any] = {"units": "SI"}
    stem = name or (Path(deck.source).stem if deck.source else None)
    if stem:
        data["name"] = stem
    title = " ".join(t for t in (re.sub(r"\s+", " ", ln.strip("- ")) for ln in deck.title) if t)
    if title:
        data["description"] = title[:1000]
    data.update({"environment": env, "line_types": {k: v for k, v in types.items() if v},
                 "lines": lines})
    if m.vessels:
        data["vessels"] = m.vessels
    if m.buoy is not None:
        pairs: list[tuple[BodyFindingKind, str]] = []
        data["buoy"] = body_buoy(m.buoy, m.buoy_points, pairs)
        m.findings += [Finding(k, t) for k, t in pairs]
    return DeckConversion(deck, data, tuple(m.findings))


def ratio_damping(zeta: float, length: float, n_segments: int, ea: float,
                  mass_per_length: float) -> float:
    """MoorDyn's BA [N s] of a negative BA input, ``-zeta`` (a fraction of the critical damping
    of one segment's axial mode): :math:`B_A = \\zeta\\,(L/N)\\sqrt{EA\\,m}` (MoorDyn-C's
    ``Line::initialize``, with its material damping c = B_A/A), for a line of unstretched
    length L [m], N segments, axial stiffness EA [N] and mass m [kg/m]."""
    return zeta * length / n_segments * (ea * mass_per_length) ** 0.5


def _damping_ratios(m: _FromDeck, deck: Deck,
                    types: dict[str, dict[str, Any] | None]) -> dict[int, str]:
    """Give the elastic line types with a negative BA (a damping ratio) their BA in N s
    (:func:`ratio_damping`), per line: it depends on the line's segment length. A type whose
    lines all get the same BA keeps its name; otherwise each line gets its own type,
    ``<type>_line<ID>``, added to ``types``. Returns the line IDs whose type is renamed."""
    renamed: dict[int, str] = {}
    for t in deck.line_types:
        spec = types.get(t.name)
        if (spec is None or spec["law"]["kind"] != "elastic"
                or not (isinstance(t.ba, float) and t.ba < 0.0)):
            continue  # (BA with another law is reported by _FromDeck.line_type)
        used = [ln for ln in deck.lines if ln.line_type == t.name]
        ea, mass = spec["law"]["ea"], spec["mass_per_length"]
        values = {ln.id: ratio_damping(-t.ba, ln.length, ln.n_segments, ea, mass) for ln in used}
        distinct = sorted(set(values.values()))
        if not used:
            continue
        if len(distinct) == 1:
            spec["ba"] = distinct[0]
            m.add("note", f"BA = {t.ba:g} of line type {t.name} (a damping ratio of MoorDyn's "
                          f"segments): ba = {spec['ba']:.6g} N s from its lines' segment length")
            continue
        del types[t.name]
        for ln in used:
            name = f"{t.name}_line{ln.id}"
            types[name] = {**spec, "ba": values[ln.id]}
            renamed[ln.id] = name
        m.add("note", f"BA = {t.ba:g} of line type {t.name} (a damping ratio of MoorDyn's "
                      f"segments) gives its lines different BA: each has its own line type "
                      f"({', '.join(renamed[ln.id] for ln in used)})")
    return renamed


def _seabed(m: _FromDeck, opts: dict[str, float], deck: Deck, used: set[str],
            types: dict[str, dict[str, Any] | None]) -> dict[str, Any] | None:
    kbot, cbot = opts.get("kbot", KBOT_MOORDYN), opts.get("cbot", CBOT_MOORDYN)
    mu = opts.get("mu", 0.0)
    missing = [f"{k} = {v:g} {u}" for k, v, u, key in (
        ("kBot", KBOT_MOORDYN, "Pa/m", "kbot"), ("cBot", CBOT_MOORDYN, "Pa s/m", "cbot"))
        if key not in opts]
    if missing:
        m.add("note", f"not given, MoorDyn's default: {', '.join(missing)}")
    if kbot == 0.0:
        if cbot != 0.0 or mu != 0.0:
            m.add("not supported", f"seabed damping cBot = {cbot:g} and friction {mu:g} "
                                   "without stiffness (kBot = 0): no seabed is modelled")
        return None
    diam = {n: t["diameter"] for n, t in types.items() if t is not None and (n in used or not used)}
    d = max(diam.values(), default=1.0)
    if len(set(diam.values())) > 1:
        listed = ", ".join(f"{n} {v:g} m" for n, v in diam.items())
        m.add("note", f"kBot = {kbot:g} Pa/m, cBot = {cbot:g} Pa s/m act on each line's "
                      f"diameter in MoorDyn ({listed}); tetherdyn's seabed has one stiffness per "
                      f"unit length for all lines: the largest diameter, {d:g} m, is used")
    out: dict[str, Any] = {"stiffness": kbot * d, "damping": cbot * d}
    if mu:
        out["friction"] = mu
        m.add("note", f"FrictionCoefficient = {mu:g}: Coulomb friction regularized below "
                      "seabed.friction_velocity (MoorDyn ramps it with FricDamp); statics is "
                      "frictionless in both programs")
    return out


def load_deck_case(path: str | Path) -> Case:
    """Read, map and validate the MoorDyn input file ``path`` as a case.

    The findings (what has no equivalent) go to the logger ``tetherdyn.moordyn`` at level
    WARNING, one message each, ``<file>: <kind>: <text>``, after one summary line.

    Raises
    ------
    CaseError
        A malformed deck (:class:`~tetherdyn.io.moordyn_deck.DeckError`, with file and line),
        or a case the schema or checks refuse (with the case's key paths).
    """
    from tetherdyn.io.case import validate_case

    p = Path(path)
    conv = deck_to_case(read_deck(p), base_dir=p.resolve().parent)
    logger.warning("%s: %s", p, conv.summary())
    for f in conv.findings:
        logger.warning("%s: %s", p, f)
    case = validate_case(conv.data, base_dir=p.resolve().parent, source=str(p))
    return case.with_source(p)
