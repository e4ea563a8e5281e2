"""A free MoorDyn body as a tetherdyn buoy: :func:`body_buoy`.

A MoorDyn body is a rigid body with a mass, a centre of gravity, a diagonal inertia, a displaced
volume V whose buoyancy rho g V acts at its reference point, a drag area CdA and an added-mass
coefficient Ca on rho V; it has no hull shape. A tetherdyn buoy needs one, so the body becomes a
**sphere of its volume** (diameter (6 V / pi)^(1/3)) centred on its reference point, said in a
finding. Submerged, the sphere has the body's buoyancy, and its drag and added mass are the
body's: drag coefficients CdA / (pi r^2) on the sphere's cross-section, added-mass coefficients
Ca on rho V (the rotational ones 0, as MoorDyn's body has none). Near the surface they differ:
the sphere's buoyancy follows its immersion, the body's does not (a finding says so).

The hull frame has its origin at the keel, r below the reference point along the body's z axis,
so a body point (x, y, z) is the attachment point (x, y, z + r). MoorDyn places a body's points
anywhere; a point farther outside the sphere than the buoy's default hull tolerance (5 % of
its size) raises ``buoy.hull_tolerance`` to take it, with a finding. Orientation: MoorDyn's
R = R_x(r0) R_y(p0) R_z(y0) is re-expressed as tetherdyn's R_z(yaw) R_y(pitch) R_x(roll).

A body maps onto the buoy when it is the deck's only free body, carries no rods (their hull
would be lost), has a mass and a volume, and its centre of gravity lies on its z axis; else
:func:`body_buoy` says why not and the caller keeps its points as fixed ends.
"""

from __future__ import annotations

import math
from typing import Any, Literal

from tetherdyn.io.moordyn_deck import Body, Deck, number

__all__ = ["BodyFindingKind", "body_buoy", "buoy_blockers", "vector_text"]

BodyFindingKind = Literal["not supported", "note"]


def vector_text(v: Any) -> str:
    """``(1, 0, -50)``: a vector for messages."""
    return "(" + ", ".join(f"{float(x) + 0.0:g}" for x in v) + ")"


def _values(text: str, counts: tuple[int, ...]) -> list[float] | None:
    """``a|b|c`` as numbers when there are as many as one of ``counts``, else ``None``."""
    parts = [number(t) for t in text.split("|")]
    if len(parts) not in counts or any(p is None for p in parts):
        return None
    return [float(p) for p in parts if p is not None]


def buoy_blockers(deck: Deck, body: Body) -> list[str]:
    """Why the free ``body`` of ``deck`` cannot be the buoy (empty: it can)."""
    why = []
    free = [b.id for b in deck.bodies if b.kind == "free"]
    if len(free) > 1:
        why.append(f"the deck has {len(free)} free bodies (bodies {', '.join(map(str, free))}) "
                   "and a case one buoy")
    rods = [r.id for r in deck.rods if r.body == body.id]
    if rods:
        why.append(f"rods {', '.join(map(str, rods))} are attached to it (rods have no "
                   "equivalent)")
    cg, inertia, volume, cda, ca = body.rest
    v = number(volume)
    if body.mass <= 0.0 or v is None or v <= 0.0:
        why.append("a buoy needs a mass and a displaced volume")
    g = _values(cg, (1, 3))
    if g is None or (len(g) == 3 and (g[0] != 0.0 or g[1] != 0.0)):
        why.append(f"its CG {cg!r} is not on its z axis (a buoy's G lies on its axis)")
    elif v is not None and v > 0.0 and abs(g[-1]) >= (3.0 * v / (4.0 * math.pi)) ** (1 / 3):
        why.append(f"its CG {cg!r} lies outside the sphere of its volume (the buoy's hull)")
    for name, text, counts in (("I", inertia, (1, 3)), ("CdA", cda, (1, 2, 3, 6)),
                               ("Ca", ca, (1, 3))):
        if _values(text, counts) is None:
            why.append(f"its {name} {text!r} is not 1{', 2' if name == 'CdA' else ''} or 3"
                       f"{' or 6' if name == 'CdA' else ''} numbers")
    return why


def _orientation(angles: tuple[float, float, float]) -> dict[str, float]:
    """tetherdyn's roll, pitch, yaw [deg] (R_z R_y R_x) of MoorDyn's R_x R_y R_z angles."""
    if not any(angles):
        return {"roll": 0.0, "pitch": 0.0, "yaw": 0.0}
    from scipy.spatial.transform import Rotation

    yaw, pitch, roll = Rotation.from_euler("XYZ", angles, degrees=True).as_euler(
        "ZYX", degrees=True)
    return {"roll": float(roll), "pitch": float(pitch), "yaw": float(yaw)}


def body_buoy(body: Body, points: dict[str, tuple[float, float, float]],
              findings: list[tuple[BodyFindingKind, str]]) -> dict[str, Any]:
    """The ``buoy:`` section (SI) of the free ``body`` (see :func:`buoy_blockers` first).

    ``points`` maps attachment-point names to the body-frame positions of the points on it;
    ``findings`` receives ``(kind, text)`` pairs for what is assumed or not carried over.
    """
    cg_text, i_text, v_text, cda_text, ca_text = body.rest
    volume = float(number(v_text) or 0.0)
    r = (3.0 * volume / (4.0 * math.pi)) ** (1.0 / 3.0)
    g = _values(cg_text, (1, 3)) or [0.0]
    zg = g[-1]
    inertia = _values(i_text, (1, 3)) or [0.0]
    ixx, iyy, izz = inertia * 3 if len(inertia) == 1 else inertia
    cda = _values(cda_text, (1, 2, 3, 6)) or [0.0]
    ca = _values(ca_text, (1, 3)) or [0.0]
    area = math.pi * r * r
    # MoorDyn: one value for all six DOFs; two: translation|rotation; three: both, per axis
    if len(cda) <= 2:
        trans, rot = [cda[0]] * 3, [cda[-1]] * 3
    else:
        trans, rot = cda[:3], cda[3:] if len(cda) == 6 else cda
    ca3 = ca * 3 if len(ca) == 1 else ca
    findings.append(("note", f"body {body.id} (Free) is the buoy: a sphere of its volume "
                             f"{volume:g} m^3 (diameter {2 * r:.6g} m) centred on its reference "
                             f"point {vector_text(body.position)}, as a MoorDyn body has no hull "
                             f"shape; mass {body.mass:g} kg, G {zg:g} m above the centre"))
    if body.position[2] + r > 0.0:
        findings.append(("not supported", f"the constant buoyancy of body {body.id}: the "
                                          "sphere reaches above the still-water level "
                                          f"(top at z = {body.position[2] + r:.4g} m), where "
                                          "its buoyancy follows its immersion"))
    if trans[0] != trans[1] or ca3[0] != ca3[1] or ixx != iyy:
        findings.append(("not supported", f"the different x and y values of body {body.id} "
                                          f"(CdA {cda_text}, Ca {ca_text}, I {i_text}): a buoy "
                                          "is axisymmetric; the x values are used"))
    if any(rot):
        findings.append(("not supported", f"the rotational drag CdA of body {body.id}: a buoy's "
                                          "drag acts on its translation"))
    if min(ixx, izz) > 0.0:
        inertia_section = {"axial": izz, "transverse": ixx}
    else:
        solid = 0.4 * body.mass * r * r
        inertia_section = {"axial": solid, "transverse": solid}
        findings.append(("note", f"I of body {body.id} is {i_text!r}: the inertia of a solid "
                                 f"sphere, 0.4 m r^2 = {solid:.6g} kg m^2, is used"))
    hull = {name: [p[0], p[1], p[2] + r] for name, p in points.items()}
    outside = max((math.sqrt(p[0]**2 + p[1]**2 + (p[2] - r) ** 2) - r for p in hull.values()),
                  default=0.0)
    section: dict[str, Any] = {
        "mass": body.mass,
        "shape": {"kind": "sphere", "diameter": 2.0 * r},
        "centre_of_gravity": r + zg,
        "inertia": inertia_section,
        "attachment_points": hull,
        "drag_axial": trans[2] / area,
        "drag_transverse": trans[0] / area,
        "added_mass": {"source": "user", "C_A11": ca3[2], "C_A22": ca3[0], "C_A33": ca3[0],
                       "C_A26": 0.0, "C_A66": 0.0},
        "initial_position": body.to_global((0.0, 0.0, zg)),  # G
        "initial_orientation": _orientation(body.angles),
    }
    if outside > 0.1 * r:  # the default hull tolerance is 5 % of the diameter
        section["hull_tolerance"] = outside * (1.0 + 1e-9)
        findings.append(("note", f"the points of body {body.id} lie up to {outside:.4g} m "
                                 "outside the sphere: buoy.hull_tolerance takes them"))
    return section
