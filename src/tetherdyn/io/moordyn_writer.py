"""Writing MoorDyn v2 input files: a parsed deck (:func:`format_deck`), a case's lines
(:func:`case_to_deck`).

:func:`case_to_deck` is the inverse of :func:`tetherdyn.io.moordyn_case.deck_to_case` for what
a deck can hold: the line types (their internal damping ``ba`` as BA in N s), the lines, their
ends as points, the water depth, density, gravity and the seabed. Reading the deck back gives
the same case (the round trip of ``tests/io/test_moordyn_deck.py``) but for the line names (a
deck numbers its lines) and what the findings name: a buoy, waves, a current, moving ends'
motion, a submerged weight that is not MoorDyn's (m - rho pi d^2/4) g, the horizontal part of a
force end, a seabed slope.

Ends become points one each: anchors and fixed ends ``Fixed``; moving ends and buoy ends
``Coupled`` at their t = 0 positions (a MoorDyn driver moves them); a force end a ``Free``
point whose mass (or volume) gives the vertical force, started at a guess. A vessel (moved by
the host, or by a motion table that is not written) becomes a ``Coupled`` body at its pose at
t = 0 with its ends' points attached (``Body<N>``), in MoorDyn's form: the body's origin at the
vessel's reference point, the points relative to it, the angles x-y-z (a vessel's z-y-x angles
re-expressed), as :mod:`tetherdyn.io.moordyn_case` reads it back. The seabed's
stiffness and damping per unit length become ``kBot = stiffness / d`` and ``cBot = damping /
d`` with d the largest line diameter, as the reader multiplies them back. ``dtM`` is a tenth
of the shortest node period (:func:`moordyn_time_step`), since MoorDyn-C's default step from
its CFL rule can be too long for a stiff seabed.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from tetherdyn.io.moordyn_body import vector_text
from tetherdyn.io.moordyn_case import Finding, summarize
from tetherdyn.io.moordyn_deck import Body, Deck, LineType, Option, Point, Value
from tetherdyn.io.moordyn_deck import Line as DeckLine

if TYPE_CHECKING:  # pragma: no cover
    from tetherdyn.model.case import Case

__all__ = ["CaseDeck", "case_to_deck", "format_deck", "format_number", "moordyn_time_step"]

#: Points of the table a polynomial law is written as [-].
N_POLYNOMIAL_TABLE = 41

_RULE = "-" * 22


def format_number(x: float) -> str:
    """``x`` as text MoorDyn reads back exactly (the shortest round-trip form)."""
    v = float(x) + 0.0  # no -0.0
    return str(int(v)) if v.is_integer() and abs(v) < 1e15 else repr(v)


def _val(x: Value) -> str:
    return x if isinstance(x, str) else format_number(x)


def _table(title: str, names: str, units: str, rows: list[list[str]]) -> list[str]:
    out = [f"{_RULE} {title} {_RULE}", names, units]
    widths = [max(len(r[i]) for r in rows) if rows else 0 for i in range(max(map(len, rows),
                                                                                default=0))]
    out += ["  ".join(c.ljust(widths[i]) for i, c in enumerate(r)).rstrip() for r in rows]
    return out


def format_deck(deck: Deck) -> str:
    """``deck`` as the text of a MoorDyn v2 input file (every section it has, in v2's order).

    v1 decks come out in v2 columns (v1's point forces FX FY FZ have no v2 column and are left
    out: :mod:`tetherdyn.io.moordyn_case` reports them). Sections kept only as row counts
    (FAILURE, CONTROL, ...) are not written.
    """
    num = format_number
    out = list(deck.title) or ["MoorDyn v2 input file"]
    out += _table("LINE TYPES", "TypeName  Diam  Mass/m  EA  BA/-zeta  EI  Cd  Ca  CdAx  CaAx",
                  "(name)  (m)  (kg/m)  (N)  (N-s)  (N-m^2)  (-)  (-)  (-)  (-)",
                  [[t.name, num(t.diameter), num(t.mass_per_length), _val(t.ea), _val(t.ba),
                    _val(t.ei), num(t.cd), num(t.ca), num(t.cdax), num(t.caax), *t.viv]
                   for t in deck.line_types])
    if deck.rod_types:
        out += _table("ROD TYPES", "TypeName  Diam  Mass/m  Cd  Ca  CdEnd  CaEnd",
                      "(name)  (m)  (kg/m)  (-)  (-)  (-)  (-)",
                      [[t.name, *t.fields] for t in deck.rod_types])
    if deck.bodies:
        out += _table("BODIES", "ID  Attachment  X0  Y0  Z0  r0  p0  y0  Mass  CG*  I*  Volume"
                      "  CdA*  Ca*", "(#)  (-)  (m)  (m)  (m)  (deg)  (deg)  (deg)  (kg)  (m)  "
                      "(kg-m^2)  (m^3)  (m^2)  (-)",
                      [[str(b.id), b.attachment, *map(num, b.position), *map(num, b.angles),
                        num(b.mass), *b.rest] for b in deck.bodies])
    if deck.rods:
        out += _table("RODS", "ID  RodType  Attachment  Xa  Ya  Za  Xb  Yb  Zb  NumSegs  "
                      "RodOutputs", "(#)  (name)  (#/key)  (m)  (m)  (m)  (m)  (m)  (m)  (-)  (-)",
                      [[str(r.id), r.rod_type, r.attachment, *map(num, r.end_a),
                        *map(num, r.end_b), str(r.n_segments), r.outputs] for r in deck.rods])
    out += _table("POINTS", "ID  Attachment  X  Y  Z  Mass  Volume  CdA  Ca",
                  "(#)  (-)  (m)  (m)  (m)  (kg)  (m^3)  (m^2)  (-)",
                  [[str(p.id), p.attachment, *map(num, p.position), num(p.mass),
                    num(p.volume), num(p.cda), num(p.ca)] for p in deck.points])
    out += _table("LINES", "ID  LineType  AttachA  AttachB  UnstrLen  NumSegs  LineOutputs",
                  "(#)  (name)  (#)  (#)  (m)  (-)  (-)",
                  [[str(ln.id), ln.line_type, ln.end_a, ln.end_b, num(ln.length),
                    str(ln.n_segments), ln.outputs] for ln in deck.lines])
    out.append(f"{_RULE} OPTIONS {_RULE}")
    out += [f"{o.value}  {o.key}" for o in deck.options]
    if deck.outputs:
        out.append(f"{_RULE} OUTPUTS {_RULE}")
        out += list(deck.outputs)
        out.append("END")
    out.append("-" * 70)
    return "\n".join(out) + "\n"


@dataclass(frozen=True)
class CaseDeck:
    """The lines of a case as a v2 deck: the deck, the EA curve files it names, findings."""

    deck: Deck
    curves: dict[str, str]  #: file name (next to the deck) -> its text
    findings: tuple[Finding, ...]

    def text(self) -> str:
        """The deck as the text of a MoorDyn v2 input file."""
        return format_deck(self.deck)

    def summary(self) -> str:
        """``MoorDyn v2 input file: 1 line type, 3 lines; 1 not supported``."""
        nt, nl = len(self.deck.line_types), len(self.deck.lines)
        return (f"MoorDyn v2 input file: {nt} line type{'s' * (nt != 1)}, {nl} "
                f"line{'s' * (nl != 1)}; {summarize(self.findings)}")


def _token(name: str) -> str:
    """``name`` as one MoorDyn token (no blanks or ``#``)."""
    return re.sub(r"[\s#]+", "_", name) or "_"


def _curve_text(name: str, strain: list[float], tension: list[float]) -> str:
    rows = [f"tension-strain table of line type {name} (tetherdyn convert)", "Strain  Tension",
            "(-)  (N)"]
    num = format_number
    rows += [f"{num(e)}  {num(t)}" for e, t in zip(strain, tension, strict=True)]
    return "\n".join(rows) + "\n"


def _deck_law(name: str, spec: Any, curve_name: Callable[[str], str], curves: dict[str, str],
              findings: list[Finding]) -> float | str:
    from tetherdyn.model.lines import ElasticLawSpec, PolynomialLawSpec

    if isinstance(spec, ElasticLawSpec):
        return float(spec.ea)
    if isinstance(spec, PolynomialLawSpec):
        c1, c2, c3 = (list(spec.coefficients) + [0.0, 0.0])[:3]
        strain = [spec.max_strain * i / (N_POLYNOMIAL_TABLE - 1)
                  for i in range(N_POLYNOMIAL_TABLE)]
        tension = [c1 * e + c2 * e**2 + c3 * e**3 for e in strain]
        findings.append(Finding("note", f"the polynomial law of line type {name}: written as a "
                                        f"table of {N_POLYNOMIAL_TABLE} points up to strain "
                                        f"{spec.max_strain:g}"))
    else:
        e, t = spec.arrays()
        strain, tension = [float(x) for x in e], [float(x) for x in t]
    fname = curve_name(_token(name))
    curves[fname] = _curve_text(name, strain, tension)
    return fname


def case_to_deck(case: Case, curve_name: Callable[[str], str] | None = None) -> CaseDeck:
    """The lines of ``case`` as a MoorDyn v2 deck, and what it cannot hold.

    Line types, their lines, every end as its own point (anchors and fixed ends ``Fixed``;
    coupled ends one ``Coupled`` point per coupled point; moving ends and buoy ends
    ``Coupled`` at their t = 0 positions; a force end a ``Free``
    point whose mass or volume gives the vertical force; vessel ends points of the vessel's
    ``Coupled`` body, one per point of the vessel), and the options WtrDpth, rho, g,
    kBot = stiffness / d, cBot = damping / d (d the largest diameter of the line types, as
    :func:`deck_to_case` reads them back) and FrictionCoefficient. ``curve_name(type)`` names
    the EA curve file of a table or polynomial law (default ``<type>_EA.dat``).
    """
    from tetherdyn.model.compile import compile_lines
    from tetherdyn.model.compile_lines import end_position0
    from tetherdyn.model.lines import (
        BuoyEnd,
        CoupledEnd,
        ForceEndSpec,
        SinusoidalEnd,
        TabulatedEnd,
        VesselEnd,
    )

    name_of = curve_name or (lambda t: f"{_token(t)}_EA.dat")
    env = case.environment
    rho, g, depth = env.water_density, env.gravity, env.depth
    findings: list[Finding] = []
    curves: dict[str, str] = {}
    types = []
    for name, t in case.line_types.items():
        w_mdyn = (t.mass_per_length - rho * math.pi * t.diameter**2 / 4.0) * g
        if t.weight_per_length is not None and not math.isclose(t.weight_per_length, w_mdyn,
                                                                rel_tol=1e-9):
            findings.append(Finding("not supported", f"weight_per_length of line type {name} "
                                    f"({t.weight_per_length:g} N/m): MoorDyn computes w = (m - "
                                    f"rho pi d^2/4) g = {w_mdyn:.7g} N/m"))
        ea = _deck_law(name, t.law, name_of, curves, findings)
        types.append(LineType(_token(name), t.diameter, t.mass_per_length, ea, float(t.ba), 0.0,
                              cd=t.cdn, ca=t.can, cdax=t.cdt, caax=t.cat))
    compiled = compile_lines(case)
    body = _buoy_body(case, findings)
    radius = 0.0 if case.buoy is None else 0.5 * getattr(case.buoy.shape, "diameter", 0.0)
    body_points: dict[str, str] = {}  # attachment point -> its point's ID
    coupled_points: dict[str, str] = {}  # coupled point -> its point's ID
    vessels: dict[str, Body] = {}  # a vessel the host moves, in MoorDyn's form -> its body
    vessel_points: dict[tuple[str, tuple[float, float, float]], str] = {}  # (vessel, point): ID
    points: list[Point] = []
    rows: list[DeckLine] = []
    moving: list[str] = []
    on_buoy: list[str] = []
    for i, (spec, cl) in enumerate(zip(case.lines, compiled, strict=True)):
        ids = []
        for which, end, phys, other in (("start", spec.start, cl.start, cl.end),
                                        ("end", spec.end, cl.end, cl.start)):
            pid = len(points) + 1
            ids.append(str(pid))
            if isinstance(end, ForceEndSpec):
                points.append(_free_point(pid, end.force, other, cl.length, rho, g, depth,
                                          spec.name, findings))
                continue
            p0 = end_position0(phys)
            assert p0 is not None  # not a force end
            pos = (float(p0[0]), float(p0[1]), float(p0[2]))
            kind = "Fixed"
            if isinstance(end, VesselEnd):  # a point of the vessel's Coupled body
                ids[-1] = _vessel_point(case, end, vessels, vessel_points,
                                        1 if body is None else 2, points, findings)
                continue
            if isinstance(end, CoupledEnd):
                if end.point in coupled_points:  # one point per coupled point
                    ids[-1] = coupled_points[end.point]
                    continue
                coupled_points[end.point] = str(pid)
                kind = "Coupled"
            elif isinstance(end, SinusoidalEnd | TabulatedEnd):
                kind = "Coupled"
                moving.append(f"{spec.name} {which} ({end.kind})")
            elif isinstance(end, BuoyEnd) and body is not None:
                if end.point in body_points:  # one point per attachment point
                    ids[-1] = body_points[end.point]
                    continue
                body_points[end.point] = str(pid)
                hull = case.buoy.attachment_points[end.point]  # type: ignore[union-attr]
                points.append(Point(pid, "Body1", "body", 1, (hull[0], hull[1], hull[2] - radius),
                                    0.0, 0.0, 0.0, 0.0))
                continue
            elif isinstance(end, BuoyEnd):
                kind = "Coupled"
                on_buoy.append(f"{spec.name} {which} ({end.point})")
            points.append(Point(pid, kind, kind.lower(), None, pos, 0.0, 0.0, 0.0, 0.0))
        rows.append(DeckLine(i + 1, _token(spec.line_type), ids[0], ids[1], spec.length,
                             spec.n_points - 1))
    findings += _case_only_findings(case, moving, on_buoy, body is not None)
    num = format_number
    options = [Option("WtrDpth", num(depth)), Option("rho", num(rho)), Option("g", num(g))]
    sb = env.seabed
    dtm = moordyn_time_step(case, compiled)
    options.insert(0, Option("dtM", f"{dtm:.3g}"))
    findings.append(Finding("note", f"dtM = {dtm:.3g} s: a tenth of the shortest period of a "
                                    "node on its segments (axial) or on the seabed, for "
                                    "MoorDyn's explicit time scheme"))
    d = max((t.diameter for t in case.line_types.values()), default=1.0)
    if sb is None:
        options += [Option("kBot", "0"), Option("cBot", "0")]
        findings.append(Finding("note", "no seabed: kBot = cBot = 0 (MoorDyn then has no "
                                        "seabed contact)"))
    else:
        options += [Option("kBot", num(sb.stiffness / d)), Option("cBot", num(sb.damping / d)),
                    Option("FrictionCoefficient", num(sb.friction))]
        if len({t.diameter for t in case.line_types.values()}) > 1:
            findings.append(Finding("note", f"kBot and cBot are the seabed's stiffness and "
                                            f"damping per unit length divided by the largest "
                                            f"diameter, {d:g} m (MoorDyn multiplies them by each "
                                            "line's own diameter)"))
        if sb.slope != 0.0:
            findings.append(Finding("not supported", f"the seabed slope "
                                    f"({math.degrees(sb.slope):g} deg): a MoorDyn deck's seabed "
                                    "is flat (or a bathymetry file)"))
    title = " ".join((case.description or case.name or "tetherdyn case").split())
    deck = Deck(version=2, title=(title.replace("---", "--"),), line_types=tuple(types),
                bodies=(() if body is None else (body,)) + tuple(vessels.values()),
                points=tuple(points),
                lines=tuple(rows), options=tuple(options))
    return CaseDeck(deck, curves, tuple(findings))


def moordyn_time_step(case: Case, compiled: list[Any], fraction: float = 0.1) -> float:
    """A MoorDyn time step dtM for the lines of ``case``: ``fraction`` of the shortest node
    period [s].

    A node of a segment l between two springs EA/l, of mass (m + rho A C_at) l, has
    omega = 2 sqrt(EA / (l^2 (m + rho A C_at))); on the seabed, omega = sqrt(k / (m + rho A
    C_an)) with k the foundation stiffness per unit length; the seabed damping c per unit
    length asks for dt below (m + rho A C_an) / c. EA is the law's largest slope.
    """
    env = case.environment
    dt = math.inf
    for spec, cl in zip(case.lines, compiled, strict=True):
        t = case.line_types[spec.line_type]
        area = math.pi * t.diameter**2 / 4.0
        seg = cl.length / max(1, cl.n_points - 1)
        ea = _largest_slope(t.law)
        m_ax = t.mass_per_length + env.water_density * area * t.cat
        dt = min(dt, fraction * math.pi / math.sqrt(ea / (seg**2 * m_ax)))
        m_n = t.mass_per_length + env.water_density * area * t.can
        if env.seabed is not None:
            dt = min(dt, fraction * 2.0 * math.pi / math.sqrt(env.seabed.stiffness / m_n))
            if env.seabed.damping > 0.0:
                dt = min(dt, 10.0 * fraction * m_n / env.seabed.damping)
    return dt


def _largest_slope(law: Any) -> float:
    """The largest dT/d(strain) of a law spec [N] (its EA when elastic)."""
    import numpy as np

    from tetherdyn.model.lines import ElasticLawSpec, PolynomialLawSpec

    if isinstance(law, ElasticLawSpec):
        return float(law.ea)
    if isinstance(law, PolynomialLawSpec):
        c1, c2, c3 = (list(law.coefficients) + [0.0, 0.0])[:3]
        e = np.linspace(0.0, law.max_strain, 201)
        return float(np.max(c1 + 2.0 * c2 * e + 3.0 * c3 * e**2))
    e, t = law.arrays()
    if e[0] > 0.0:  # the table law prepends the origin
        e, t = np.concatenate(([0.0], e)), np.concatenate(([0.0], t))
    return float(np.max(np.diff(t) / np.diff(e)))


def _free_point(pid: int, force: tuple[float, float, float], other: Any, length: float,
                rho: float, g: float, depth: float, line: str,
                findings: list[Finding]) -> Point:
    """A force end as a Free point whose mass (or volume) gives its vertical force."""
    fx, fy, fz = (float(f) for f in force)
    if fx or fy:
        findings.append(Finding("not supported", f"the horizontal force ({fx:g}, {fy:g}) N of "
                                                 f"the force end of line {line}: a MoorDyn v2 "
                                                 "point has no external force"))
    mass, volume = (0.0, fz / (rho * g)) if fz > 0 else (-fz / g, 0.0)
    from tetherdyn.model.compile_lines import end_position0

    anchor = end_position0(other)
    assert anchor is not None  # a line has an end with a position
    z = min(0.0, max(-depth, float(anchor[2]) + (length if fz > 0 else -length)))
    pos = (float(anchor[0]), float(anchor[1]), z)
    findings.append(Finding("note", f"the force end of line {line}: a Free point of mass "
                                    f"{mass:g} kg and volume {volume:g} m^3 (its weight or "
                                    f"buoyancy is the force), starting at {vector_text(pos)}"))
    return Point(pid, "Free", "free", None, pos, mass, volume, 0.0, 0.0)


def _vessel_frame(case: Case, name: str) -> tuple[tuple[float, float, float],
                                                  tuple[float, float, float], bool]:
    """The Coupled body of vessel ``name`` at t = 0 (its initial pose; with a motion table, the
    table's pose at t = 0): MoorDyn's body origin, the reference point where that pose puts it
    [m], its angles r0, p0, y0 [deg] (R = R_x R_y R_z), and whether the vessel is already in
    MoorDyn's form (reference point at the origin, rotations x-y-z: written as it is)."""
    import numpy as np

    from tetherdyn.kinematics.rigid_path import pose_at, rotation_matrices

    v = case.vessels[name]
    times, poses = v.arrays()
    q = pose_at(times, poses, np.array([0.0]))[0]
    c = v.reference_point
    origin = (float(c[0] + q[0]), float(c[1] + q[1]), float(c[2] + q[2]))
    as_is = v.rotation == "xyz" and all(x == 0.0 for x in c)
    if v.rotation == "xyz":
        angles = (math.degrees(q[3]), math.degrees(q[4]), math.degrees(q[5]))
    elif not any(q[3:6]):
        angles = (0.0, 0.0, 0.0)
    else:
        from scipy.spatial.transform import Rotation

        a0 = rotation_matrices(q[3:6], v.rotation)[0]
        rx, ry, rz = Rotation.from_matrix(a0).as_euler("XYZ", degrees=True)
        angles = (float(rx), float(ry), float(rz))
    return origin, angles, as_is


def _vessel_point(case: Case, end: Any, vessels: dict[str, Body],
                  vessel_points: dict[tuple[str, tuple[float, float, float]], str],
                  first_body: int, points: list[Point], findings: list[Finding]) -> str:
    """The ID of the point of the vessel end ``end`` on its Coupled body, both made on first
    use (one point per point of the vessel; the body numbered from ``first_body``). The
    point's body-frame position is its position at rest less the vessel's reference point."""
    b = vessels.get(end.vessel)
    if b is None:
        b = vessels[end.vessel] = _coupled_body(case, end.vessel, first_body + len(vessels),
                                                findings)
    c = case.vessels[end.vessel].reference_point
    pos = (float(end.position[0]) - c[0], float(end.position[1]) - c[1],
           float(end.position[2]) - c[2])
    key = (end.vessel, pos)
    if key not in vessel_points:
        vessel_points[key] = str(len(points) + 1)
        points.append(Point(len(points) + 1, f"Body{b.id}", "body", b.id, pos, 0.0, 0.0, 0.0,
                            0.0))
    return vessel_points[key]


def _coupled_body(case: Case, name: str, body_id: int, findings: list[Finding]) -> Body:
    """The Coupled body of vessel ``name`` at t = 0 (:func:`_vessel_frame`): no mass or volume
    of its own (a vessel has none). A vessel not in MoorDyn's form, or with a motion table, is
    said in a finding: what a host then passes, and that the table is not written."""
    v = case.vessels[name]
    origin, angles, as_is = _vessel_frame(case, name)
    if not as_is:
        parts = []
        if any(x != 0.0 for x in v.reference_point):
            parts.append(f"the body's origin at the reference point "
                         f"{vector_text(v.reference_point)}, its points relative to it")
        if v.rotation != "xyz":
            parts.append(f"rotations x-y-z, R_x(r0) R_y(p0) R_z(y0), where the vessel's are "
                         f"z-y-x (at t = 0: r0, p0, y0 = "
                         f"{', '.join(f'{a + 0.0:.6g}' for a in angles)} deg)")
        findings.append(Finding("note", f"the vessel {name}: Coupled body {body_id}, its pose "
                                        f"MoorDyn's (absolute; {'; '.join(parts)}): a host "
                                        "passes the body's pose so"))
    if not v.hosted:
        findings.append(Finding("not supported", f"the motion table of vessel {name}: not "
                                                 f"written; Coupled body {body_id} at its pose "
                                                 "at t = 0 (the motion is the coupling "
                                                 "program's)"))
    return Body(body_id, "Coupled", "coupled", origin, angles, 0.0, ("0", "0", "0", "0", "0"))


def _buoy_body(case: Case, findings: list[Finding]) -> Body | None:
    """A submerged sphere buoy as a free MoorDyn body (the inverse of
    :func:`tetherdyn.io.moordyn_body.body_buoy`), else ``None`` (its ends become Coupled
    points): a body's buoyancy is constant, a surface buoy's is not."""
    from tetherdyn.model.compile_buoy import orientation_quaternion

    b = case.buoy
    if b is None or b.shape.kind != "sphere":
        return None
    r = 0.5 * b.shape.diameter
    q = orientation_quaternion(b)  # (e0, e1, e2, e3), A = R_z(yaw) R_y(pitch) R_x(roll)
    angles = _moordyn_angles(q)
    zg = b.centre_of_gravity - r  # G above the centre
    probe = Body(1, "Free", "free", (0.0, 0.0, 0.0), angles, b.mass, ())
    dg = probe.to_global((0.0, 0.0, zg))
    centre = tuple(float(b.initial_position[k]) - dg[k] for k in range(3))
    if centre[2] + r > 0.0:
        return None
    it = b.inertia
    if it.tensor is not None:
        diag = [it.tensor[k][k] for k in range(3)]
        if any(it.tensor[i][j] for i in range(3) for j in range(3) if i != j):
            findings.append(Finding("not supported", "the products of inertia of the buoy: a "
                                                     "MoorDyn body has a diagonal inertia"))
    else:
        diag = [it.transverse, it.transverse, it.axial]
    am = b.added_mass
    if (am.C_A26 or 0.0) or (am.C_A66 or 0.0) or am.source != "user":
        findings.append(Finding("not supported", f"the buoy's added mass beyond C_A11, C_A22, "
                                                 f"C_A33 (source {am.source}, C_A26, C_A66): "
                                                 "a MoorDyn body's is translational"))
    if b.concentrated_loads or b.wind_loads:
        findings.append(Finding("not supported", "the buoy's concentrated and wind loads"))
    area = math.pi * r * r
    num = format_number
    cda = "|".join(num(x) for x in (b.drag_transverse * area, b.drag_transverse * area,
                                     b.drag_axial * area, 0.0, 0.0, 0.0))
    ca = "|".join(num(x or 0.0) for x in (am.C_A22, am.C_A33, am.C_A11))
    findings.append(Finding("note", "the buoy (a sphere, submerged) is body 1, Free: its "
                                    "buoyancy is that of its full volume, as while it stays "
                                    "submerged"))
    return Body(1, "Free", "free", centre, angles, b.mass,  # type: ignore[arg-type]
                (num(zg), "|".join(num(x) for x in diag), num(4.0 / 3.0 * math.pi * r**3),
                 cda, ca))


def _moordyn_angles(q: Any) -> tuple[float, float, float]:
    """MoorDyn's r0, p0, y0 [deg] (R = R_x R_y R_z) of a unit quaternion (scalar first)."""
    if abs(float(q[0])) == 1.0:
        return (0.0, 0.0, 0.0)
    from scipy.spatial.transform import Rotation

    rx, ry, rz = Rotation.from_quat([q[1], q[2], q[3], q[0]]).as_euler("XYZ", degrees=True)
    return (float(rx), float(ry), float(rz))


def _case_only_findings(case: Case, moving: list[str], on_buoy: list[str],
                        as_body: bool) -> list[Finding]:
    """What of the case besides the lines the deck does not hold."""
    from tetherdyn.model.solver import OutputSpec, SolverSpec

    out = []
    if moving:
        out.append(Finding("note", f"moving ends ({', '.join(moving)}): Coupled points at their "
                                   "t = 0 positions; the motion is the coupling program's"))
    if case.buoy is not None and not as_body:
        ends = f"; the line ends on it ({', '.join(on_buoy)}) are Coupled points at its " \
               "initial attachment points" if on_buoy else ""
        out.append(Finding("not supported", f"the buoy (mass {case.buoy.mass:g} kg, "
                                            f"{case.buoy.shape.kind}): not written{ends}"))
    env = case.environment
    if env.waves.kind != "none":
        out.append(Finding("not supported", f"the waves ({env.waves.kind}): not written"))
    if env.current.kind != "none":
        out.append(Finding("not supported", f"the current ({env.current.kind}): not written"))
    renamed = [f"{ln.name} -> {i + 1}" for i, ln in enumerate(case.lines)
               if ln.name != f"line{i + 1}"]
    if renamed:
        out.append(Finding("note", f"MoorDyn numbers its lines: {', '.join(renamed)}"))
    if (case.solver.model_dump() != SolverSpec.model_validate({}).model_dump()
            or case.output.model_dump() != OutputSpec.model_validate({}).model_dump()):
        out.append(Finding("ignored", "the solver and output sections (MoorDyn's settings are "
                                      "its own)"))
    return out

