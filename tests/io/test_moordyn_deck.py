"""MoorDyn input files: the parser (v1 and v2), the mapping onto a case, the v2 writer, the CLI.

The sample decks are inline below or in ``tests/data/moordyn/``: ``chain_catenary_v2.dat`` (a
v2 deck of the bundled ``chain_catenary`` geometry) and ``rm3_legs_v1.txt`` (a MoorDyn-C v1 deck
with the column order of v1: a clump weight and float joining two lines). The statics of a
converted deck side by side with MoorDyn and MoorPy are in
``tests/validation/cable/test_converted_deck_vs_peers.py``.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from tetherdyn.cli.main import main
from tetherdyn.io.case import example_path, load_case, validate_case
from tetherdyn.io.errors import CaseError
from tetherdyn.io.moordyn_case import deck_to_case
from tetherdyn.io.moordyn_deck import DeckError, is_moordyn_deck, parse_deck, read_deck
from tetherdyn.io.moordyn_writer import case_to_deck, format_deck

DATA = Path(__file__).resolve().parents[1] / "data" / "moordyn"
CHAIN_V2 = DATA / "chain_catenary_v2.dat"
RM3_V1 = DATA / "rm3_legs_v1.txt"

#: A v2 deck with what has no equivalent: a coupled body with a rotated pose and its points,
#: a free body, a rod, a float at a line's free end, an unknown option, a FAILURE section,
#: two line types of different diameters, EI and VIV lift.
FULL_V2 = """\
Test deck: every section
---------------------- LINE TYPES -----------------------------------
TypeName  Diam  Mass/m  EA  BA/-zeta  EI  Cd  Ca  CdAx  CaAx  Cl
(name)  (m)  (kg/m)  (N)  (N-s)  (N-m^2)  (-)  (-)  (-)  (-)  (-)
chain  0.1  150  8e8  0  0  2.4  1.0  1.15  0.5  0
poly   0.2  30   1e8  1e5  10  1.2  0.8  0.01  0.0  0.8
---------------------- ROD TYPES ------------------------------------
TypeName  Diam  Mass/m  Cd  Ca  CdEnd  CaEnd
(name)  (m)  (kg/m)  (-)  (-)  (-)  (-)
spar  2.0  500  0.6  1.0  0.6  1.0
---------------------- BODIES ---------------------------------------
ID  Attachment  X0  Y0  Z0  r0  p0  y0  Mass  CG*  I*  Volume  CdA*  Ca*
(#)  (-)  (m)  (m)  (m)  (deg)  (deg)  (deg)  (kg)  (m)  (kg-m^2)  (m^3)  (m^2)  (-)
1  Coupled  10  0  0  0  0  90  1e6  0  1e8  1e3  0  0
2  Free  50  50  -5  0  0  0  1e3  0|0|-0.5  1e3|1e3|1e2  2  1  1
---------------------- RODS -----------------------------------------
ID  RodType  Attachment  Xa  Ya  Za  Xb  Yb  Zb  NumSegs  RodOutputs
(#)  (name)  (#/key)  (m)  (m)  (m)  (m)  (m)  (m)  (-)  (-)
1  spar  Fixed  0  -100  -60  0  -100  -40  4  -
---------------------- POINTS ---------------------------------------
ID  Attachment  X  Y  Z  Mass  Volume  CdA  Ca
(#)  (-)  (m)  (m)  (m)  (kg)  (m^3)  (m^2)  (-)
1  Fixed  -300  0  -100  0  0  0  0
2  Body1  5  0  -10  0  0  0  0
3  Free  0  200  -60  100  2  0  0
4  Fixed  0  250  -100  0  0  0  0
5  Body2  1  0  0  0  0  0  0
6  Fixed  60  60  -100  0  0  0  0
7  Fixed  0  -150  -100  0  0  0  0
8  Fixed  999  999  -100  0  0  0  0
---------------------- LINES ----------------------------------------
ID  LineType  AttachA  AttachB  UnstrLen  NumSegs  LineOutputs
(#)  (name)  (#)  (#)  (m)  (-)  (-)
1  chain  1  2  320  30  p
2  poly   4  3  60  10  -
3  poly   6  5  120  10  -
4  chain  7  R1A  60  10  -
---------------------- FAILURE --------------------------------------
FailureID  Point  Line(s)  FailTime  FailTen
(#)  (#)  (#)  (s)  (N)
1  2  1  100  1e7
---------------------- OPTIONS --------------------------------------
100  WtrDpth
1025  rho
9.8  g
2e6  kBot
2e5  cBot
0.5  FrictionCoefficient
200  FricDamp
1  Currents
1  fancyOption
---------------------------------------------------------------------
"""


def _texts(findings: Any) -> list[str]:
    return [str(f) for f in findings]


def _has(findings: Any, *words: str) -> bool:
    return any(all(w in t for w in words) for t in _texts(findings))


def _approx_equal(a: Any, b: Any, path: str = "") -> None:
    """Nested equality with floats equal to 1e-12 relative (kBot d / d round off)."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and a.keys() == b.keys(), path
        for k in a:
            _approx_equal(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list | tuple):
        assert isinstance(b, list | tuple) and len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            _approx_equal(x, y, f"{path}[{i}]")
    elif isinstance(a, float) and not isinstance(b, str):
        assert b == pytest.approx(a, rel=1e-12, abs=1e-300), path
    else:
        assert a == b, path


# -- parser ----------------------------------------------------------------------------------


def test_v2_deck_is_read_by_position():
    deck = read_deck(CHAIN_V2)
    assert deck.version == 2
    (t,) = deck.line_types
    assert (t.name, t.diameter, t.mass_per_length, t.ea, t.ba, t.ei) == (
        "chain", 0.09, 108.46, 5e8, -1.0, 0.0)
    assert (t.cd, t.ca, t.cdax, t.caax) == (2.4, 1.0, 0.4, 0.5)
    p1, p2 = deck.points
    assert (p1.kind, p1.position, p2.kind, p2.position) == (
        "fixed", (-220.0, 0.0, -100.0), "coupled", (0.0, 0.0, -50.0))
    (ln,) = deck.lines
    assert (ln.line_type, ln.end_a, ln.end_b, ln.length, ln.n_segments) == (
        "chain", "1", "2", 250.0, 40)
    assert deck.option("wtrdpth").value == "100"  # keywords are case-insensitive
    assert deck.option("WtrDpth").line == 19
    assert deck.outputs == ("FairTen1", "AnchTen1")


def test_v1_deck_columns_are_reordered_into_v2():
    deck = read_deck(RM3_V1)
    assert deck.version == 1
    (t,) = deck.line_types
    # v1: Can Cat Cdn Cdt = 1.0 0.0 1.6 0.05 -> Cd 1.6, Ca 1.0, CdAx 0.05, CaAx 0.0; EI 0
    assert (t.cd, t.ca, t.cdax, t.caax, t.ei, t.ba) == (1.6, 1.0, 0.05, 0.0, 0.0, -0.8)
    assert t.ea == pytest.approx(583.376e6)
    vessel, anchor, clump = deck.points
    assert (vessel.kind, anchor.kind, clump.kind) == ("coupled", "fixed", "free")
    assert (clump.mass, clump.volume, clump.cda, clump.ca) == (16755.0, 33.51, 12.566, 1.0)
    # v1 LINE PROPERTIES: Line LineType UnstrLen NumSegs NodeAnch NodeFair
    l1, l2 = deck.lines
    assert (l1.end_a, l1.end_b, l1.length, l1.n_segments) == ("2", "3", 240.0, 15)
    assert (l2.end_a, l2.end_b, l2.length, l2.n_segments) == ("3", "1", 40.0, 5)
    assert deck.outputs == ("FairTen1", "FairTen2")


def test_fast_v8_deck_count_lines_and_banner_are_skipped():
    text = """\
----------- MoorDyn input file ----------------
Mooring system for a semi
TRUE           Echo           - Echo the input file data (flag)
---------------------- LINE TYPES ---------------------------
1        NTypes   - number of LineTypes
Name      Diam    MassDenInAir    EA        cIntDamp     Can     Cat    Cdn     Cdt
(-)       (m)       (kg/m)        (N)        (Pa-s)      (-)     (-)    (-)     (-)
main      0.09      77.7066     384.243E6    1.0E8       1.0     0.0    1.6     0.05
---------------------- CONNECTION PROPERTIES ----------------
2        NConnects   - number of connections including anchors and fairleads
Node      Type      X        Y         Z        M        V        FX       FY      FZ
(-)       (-)      (m)      (m)       (m)      (kg)     (m^3)    (kN)     (kN)    (kN)
1         Fixed      853.87    0        -320      0        0        0        0       0
2         Vessel   5.2       0.0      -14       0        0        0        0       0   # a comment
---------------------- LINE PROPERTIES ----------------------
1        NLines    - number of line objects
Line     LineType  UnstrLen  NumSegs   NodeAnch  NodeFair  Flags/Outputs
(-)      (-)       (m)         (-)       (-)       (-)       (-)
1        main     835.5         20        1         2        pos
---------------------- SOLVER OPTIONS-----------------------
0.001    DT           - time step to use in mooring integration
3.0e6    kbot           - bottom stiffness
320      WtrDpth      - water depth
------------------------ OUTPUTS ------------------------
FairTen1
END
--------------------- need this line ------------------
"""
    deck = parse_deck(text, source="semi.dat")
    assert deck.version == 1
    assert deck.title[1] == "Mooring system for a semi"
    assert [p.id for p in deck.points] == [1, 2]
    assert deck.line_types[0].ba == 1e8
    assert deck.lines[0].outputs == "pos"
    assert deck.other_sections == ()


def test_every_section_is_read():
    deck = parse_deck(FULL_V2, source="full.dat")
    assert [t.name for t in deck.line_types] == ["chain", "poly"]
    assert deck.line_types[1].viv == ("0.8",)
    assert deck.rod_types[0].name == "spar"
    assert [(b.id, b.kind) for b in deck.bodies] == [(1, "coupled"), (2, "free")]
    assert deck.bodies[0].angles == (0.0, 0.0, 90.0)
    assert deck.rods[0].end_a == (0.0, -100.0, -60.0)
    assert [(p.kind, p.body) for p in deck.points[:2]] == [("fixed", None), ("body", 1)]
    assert deck.lines[3].end_b == "R1A"
    assert [(s.title, s.n_rows) for s in deck.other_sections] == [("FAILURE", 1)]


@pytest.mark.parametrize("path", [CHAIN_V2, RM3_V1])
def test_formatted_deck_reads_back_the_same(path):
    deck = read_deck(path)
    again = parse_deck(format_deck(deck))
    # v1 comes out in v2 columns (its point forces FX FY FZ are zero here)
    assert again == dataclasses.replace(deck, version=2)


def test_full_deck_formats_and_reads_back():
    deck = parse_deck(FULL_V2)
    # FAILURE is kept as a row count only (no equivalent), so it is not written
    assert parse_deck(format_deck(deck)) == dataclasses.replace(deck, other_sections=())


def test_decks_are_told_from_case_files(tmp_path):
    assert is_moordyn_deck(CHAIN_V2) and is_moordyn_deck(RM3_V1)
    assert not is_moordyn_deck(example_path("chain_catenary"))
    yaml_named = tmp_path / "deck.yaml"
    yaml_named.write_text(CHAIN_V2.read_text())
    assert not is_moordyn_deck(yaml_named)  # a .yaml name is always a case file
    commented = tmp_path / "case.txt"
    commented.write_text("# ---- LINE TYPES ----\nenvironment: {depth: 10}\n")
    assert not is_moordyn_deck(commented)
    assert not is_moordyn_deck(tmp_path / "missing.dat")


# -- malformed decks: file, line, section, what was expected ----------------------------------


def _bad(text: str) -> list[str]:
    with pytest.raises(DeckError) as info:
        parse_deck(text, source="bad.dat")
    assert info.value.source == "bad.dat"
    return info.value.messages


def test_a_malformed_row_names_file_line_section_and_columns():
    text = CHAIN_V2.read_text().replace("2  Coupled  0  0  -50  0  0  0  0",
                                        "2  Coupled  0  0  -50  0  0  0")
    (msg,) = _bad(text)
    assert msg.startswith("bad.dat:10: POINTS: 8 fields in '2 Coupled 0 0 -50 0 0 0'; "
                          "expected 9: ID Attachment X Y Z Mass Volume CdA Ca")


def test_every_bad_row_is_listed_without_knock_on_errors():
    text = (CHAIN_V2.read_text().replace("chain  0.09  108.46", "chain  0.09  1O8.46")
            .replace("1  Fixed  -220", "1  Anchorage  -220"))
    msgs = _bad(text)
    assert msgs == [
        "bad.dat:5: LINE TYPES: Mass/m (field 3): '1O8.46' is not a number; expected TypeName "
        "Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx [Cl dF cF]",
        "bad.dat:9: POINTS: Attachment (field 2): 'Anchorage': unknown attachment (allowed: "
        "Fixed, Coupled, Free, BodyN, TurbineN); expected ID Attachment X Y Z Mass Volume CdA "
        "Ca"]


def test_references_that_do_not_exist_are_errors():
    text = CHAIN_V2.read_text().replace("1  chain  1  2  250", "1  chian  1  3  250")
    msgs = _bad(text)
    assert msgs == ["bad.dat:14: LINES: line 1: LineType 'chian' is not in LINE TYPES; did you "
                    "mean 'chain'? (defined: chain)",
                    "bad.dat:14: LINES: line 1: AttachB 3: no point has this ID"]


def test_v1_line_type_row_in_a_v2_deck_and_bad_option():
    text = (CHAIN_V2.read_text()
            .replace("chain  0.09  108.46  5.0e8  -1.0  0.0  2.4  1.0  0.4  0.5",
                     "chain  0.09  108.46  5.0e8  -1.0  0.0  2.4  1.0  0.4  0.5\n"
                     "wire  0.05  12  1e8  0  1  1  0.5  0")
            .replace("1025  rho          - water density (kg/m^3)", "1025rho"))
    msgs = _bad(text)
    assert msgs == [
        "bad.dat:6: LINE TYPES: 9 fields in 'wire 0.05 12 1e8 0 1 1 0.5 0'; expected 10 to 13: "
        "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx [Cl dF cF] (v2), or 9 in a v1 deck",
        "bad.dat:18: OPTIONS: '1025rho': expected 'value keyword [description]'"]


def test_a_deck_without_lines_or_depth():
    assert _bad("title\n---- LINE TYPES ----\na\nb\n---- OPTIONS ----\n") == [
        "bad.dat: LINE TYPES: no line types: a MoorDyn input file needs a LINE TYPES section "
        "with at least one row",
        "bad.dat: LINES: no lines: a MoorDyn input file needs a LINES section with at least one "
        "row"]
    text = "\n".join(ln for ln in CHAIN_V2.read_text().splitlines() if "WtrDpth" not in ln)
    with pytest.raises(DeckError, match="WtrDpth is missing"):
        deck_to_case(parse_deck(text, source="bad.dat"))


@pytest.mark.parametrize("command", ["check", "statics", "run", "convert"])
def test_cli_reports_a_malformed_deck_with_exit_code_2(tmp_path, capsys, command):
    bad = tmp_path / "bad.dat"
    bad.write_text(CHAIN_V2.read_text().replace("250  40  -", "250  forty  -"))
    argv = [command, str(bad)] + (["-o", str(tmp_path / "out.yaml")] if command == "convert"
                                  else [])
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    assert f"{bad}:14: LINES: NumSegs (field 6): 'forty' is not a whole number; expected ID " \
           "LineType AttachA AttachB UnstrLen NumSegs [LineOutputs]" in err


# -- mapping onto a case -------------------------------------------------------------------


def test_v2_chain_maps_onto_the_case_model():
    conv = deck_to_case(read_deck(CHAIN_V2), base_dir=DATA)
    data = conv.data
    env = data["environment"]
    assert (env["depth"], env["water_density"], env["gravity"]) == (100.0, 1025.0, 9.81)
    # kBot [Pa/m] and cBot [Pa s/m] act over d l: per unit length they are kBot d, cBot d
    assert env["seabed"] == {"stiffness": pytest.approx(3e6 * 0.09),
                             "damping": pytest.approx(3e5 * 0.09)}
    # BA -1: MoorDyn's damping ratio of its segments, BA = zeta (L/N) sqrt(EA m) [N s]
    ba = 1.0 * data["lines"][0]["length"] / 40 * math.sqrt(5e8 * 108.46)
    assert data["line_types"]["chain"] == {
        "diameter": 0.09, "mass_per_length": 108.46, "cdn": 2.4, "cdt": 0.4, "can": 1.0,
        "cat": 0.5, "law": {"kind": "elastic", "ea": 5e8}, "ba": pytest.approx(ba, rel=1e-14)}
    (ln,) = data["lines"]
    assert ln["n_points"] == 41  # NumSegs + 1 nodes
    assert ln["start"] == {"kind": "anchor", "position": [-220.0, 0.0, -100.0]}
    # the Coupled point 2: an end the host moves, named after the point's ID
    assert ln["end"] == {"kind": "coupled", "point": "point2", "position": [0.0, 0.0, -50.0]}
    assert _has(conv.findings, "note: BA = -1 of line type chain (a damping ratio",
                f"ba = {ba:.6g} N s")
    assert _has(conv.findings, "ignored: options dtM = 0.0005", "threshIC = 1e-5")
    assert _has(conv.findings, "ignored: OUTPUTS FairTen1, AnchTen1")
    assert _has(conv.findings, "note: point 2 (Coupled), coupled: ends of kind coupled")
    case = validate_case(data)
    assert case.environment.seabed.friction == 0.0


def test_v1_clump_weight_joining_two_lines_is_reported_and_held():
    conv = deck_to_case(read_deck(RM3_V1))
    env = conv.data["environment"]
    assert env["gravity"] == 9.80665  # MoorDyn-C's default, said so
    assert _has(conv.findings, "note: g is not given")
    assert env["seabed"]["stiffness"] == pytest.approx(3e6 * 0.144)  # kBot given, cBot too
    l1, l2 = conv.data["lines"]
    assert l1["end"] == l2["start"] == {"kind": "fixed", "position": [-40.0, 0.0, -10.0]}
    assert _has(conv.findings, "not supported: free point 3 (Connect, mass 16755 kg, volume "
                               "33.51 m^3) joining lines 1, 2")
    assert _has(conv.findings, "note: BA = -0.8 of line type chain (a damping ratio")
    assert _has(conv.findings, "ignored: LineOutputs 'tp' of lines 1, 2")
    validate_case(conv.data)


def test_everything_without_an_equivalent_is_named():
    conv = deck_to_case(parse_deck(FULL_V2, source="full.dat"))
    f = conv.findings
    lines = {ln["name"]: ln for ln in conv.data["lines"]}
    # body 1 is coupled, at (10, 0, 0) turned 90 deg in yaw: a vessel the host moves, in
    # MoorDyn's absolute pose, its point (5, 0, -10) at (10, 5, -10) at that pose
    assert lines["line1"]["end"] == {"kind": "vessel", "vessel": "body1",
                                     "position": [5.0, 0.0, -10.0]}
    assert conv.data["vessels"] == {"body1": {"reference_point": [0.0, 0.0, 0.0],
                                              "rotation": "xyz",
                                              "initial_pose": [10.0, 0.0, 0.0, 0.0, 0.0, 90.0]}}
    assert _has(f, "note: body 1 (Coupled): the vessel body1, moved by a host")
    assert _has(f, "not supported: the mass 1e+06 kg and volume 1e3 m^3 of coupled body 1")
    from tetherdyn.model.compile_lines import compile_line

    held = compile_line(validate_case(conv.data), 0).end
    assert held.position_at(0.0) == pytest.approx([10.0, 5.0, -10.0], abs=1e-12)
    # body 2, free, is the buoy: a sphere of its volume
    assert lines["line3"]["end"] == {"kind": "buoy", "point": "fairlead_3"}
    assert _has(f, "note: body 2 (Free) is the buoy: a sphere of its volume 2 m^3")
    # the float at the free end of line 2: (rho V - m) g = (1025 * 2 - 100) * 9.8 upwards
    assert lines["line2"]["end"] == {"kind": "force", "force": [0.0, 0.0,
                                                                pytest.approx(1950 * 9.8)]}
    assert _has(f, "note: point 3 (Free, mass 100 kg, volume 2 m^3), the free end of line 2")
    assert _has(f, "not supported: the inertia and drag of point 3")
    assert lines["line4"]["end"] == {"kind": "anchor", "position": [0.0, -100.0, -60.0]} or \
        lines["line4"]["end"] == {"kind": "fixed", "position": [0.0, -100.0, -60.0]}
    assert _has(f, "not supported: rod 1 (type spar, Fixed): rods have no equivalent; line 4 "
                   "end B on it: fixed at the rod's initial end position")
    assert conv.data["line_types"]["poly"]["ba"] == 1e5  # BA in N s, carried over
    assert not _has(f, "BA (internal damping)")
    assert _has(f, "not supported: EI (bending stiffness) of line type poly: 10")
    assert _has(f, "not supported: Cl (VIV lift) of line type poly: 0.8")
    assert not _has(f, "of line type chain")  # BA 0, EI 0, Cl 0: nothing to say
    assert _has(f, "not supported: option FricDamp = 200")
    assert _has(f, "not supported: option Currents = 1")
    assert _has(f, "not supported: option fancyOption = 1: not an option")
    assert _has(f, "not supported: the FAILURE section (1 row)")
    assert _has(f, "ignored: point 8: attached to no line")
    # one seabed for two diameters: the largest, said so
    assert conv.data["environment"]["seabed"] == {
        "stiffness": pytest.approx(2e6 * 0.2), "damping": pytest.approx(2e5 * 0.2),
        "friction": 0.5}
    assert _has(f, "note: kBot = 2e+06 Pa/m", "the largest diameter, 0.2 m, is used")
    assert _has(f, "note: FrictionCoefficient = 0.5")
    validate_case(conv.data)


def test_a_free_body_becomes_a_sphere_buoy():
    conv = deck_to_case(parse_deck(FULL_V2))
    buoy = conv.data["buoy"]
    r = (3 * 2.0 / (4 * math.pi)) ** (1 / 3)  # the sphere of the body's volume, 2 m^3
    assert buoy["shape"] == {"kind": "sphere", "diameter": pytest.approx(2 * r)}
    assert buoy["mass"] == 1000.0
    assert buoy["centre_of_gravity"] == pytest.approx(r - 0.5)  # G 0.5 m below the centre
    assert buoy["initial_position"] == pytest.approx([50.0, 50.0, -5.5])  # G, global
    assert buoy["inertia"] == {"axial": 100.0, "transverse": 1000.0}
    # CdA 1 m^2 on the sphere's cross-section pi r^2; Ca on rho V
    assert buoy["drag_axial"] == buoy["drag_transverse"] == pytest.approx(1 / (math.pi * r * r))
    assert buoy["added_mass"] == {"source": "user", "C_A11": 1.0, "C_A22": 1.0, "C_A33": 1.0,
                                  "C_A26": 0.0, "C_A66": 0.0}
    # the body point (1, 0, 0) is r above the keel, 1 m off the axis: outside the sphere
    assert buoy["attachment_points"] == {"fairlead_3": pytest.approx([1.0, 0.0, r])}
    assert buoy["hull_tolerance"] == pytest.approx(1.0 - r)
    f = conv.findings
    assert _has(f, "not supported: the rotational drag CdA of body 2")
    case = validate_case(conv.data)
    assert case.buoy is not None and case.lines[2].end.kind == "buoy"


def test_a_body_that_cannot_be_the_buoy_keeps_its_points_fixed():
    text = FULL_V2.replace("1  spar  Fixed  0  -100  -60  0  -100  -40  4  -",
                           "1  spar  Fixed  0  -100  -60  0  -100  -40  4  -\n"
                           "2  spar  Body2  0  0  -1  0  0  1  4  -")
    conv = deck_to_case(parse_deck(text))
    assert "buoy" not in conv.data
    lines = {ln["name"]: ln for ln in conv.data["lines"]}
    assert lines["line3"]["end"] == {"kind": "fixed", "position": [51.0, 50.0, -5.0]}
    assert _has(conv.findings, "not supported: body 2 (Free, mass 1000 kg): not a buoy, as rods "
                               "2 are attached to it (rods have no equivalent); its point 5 is a "
                               "fixed end at the body's initial pose")


def test_ea_curve_file_becomes_an_inline_table(tmp_path):
    (tmp_path / "poly_ea.txt").write_text("a polyester curve\nStrain Tension\n(-) (N)\n"
                                          "0.0 0.0\n0.01 1e6\n0.02 3e6\n")
    deck = tmp_path / "deck.dat"
    deck.write_text(CHAIN_V2.read_text().replace("0.09  108.46  5.0e8", "0.09  108.46  "
                                                 "poly_ea.txt"))
    conv = deck_to_case(read_deck(deck), base_dir=tmp_path)
    assert conv.data["line_types"]["chain"]["law"] == {
        "kind": "table", "strain": [0.0, 0.01, 0.02], "tension": [0.0, 1e6, 3e6]}
    (tmp_path / "poly_ea.txt").unlink()
    with pytest.raises(DeckError, match=r"deck.dat:5: LINE TYPES: EA 'poly_ea.txt' of line "
                                        r"type chain: not a number, and the curve file"):
        deck_to_case(read_deck(deck), base_dir=tmp_path)


def test_viscoelastic_ea_keeps_the_static_stiffness():
    deck = parse_deck(CHAIN_V2.read_text().replace("108.46  5.0e8", "108.46  5.0e8|7e8"))
    conv = deck_to_case(deck)
    assert conv.data["line_types"]["chain"]["law"] == {"kind": "elastic", "ea": 5e8}
    assert _has(conv.findings, "not supported: the dynamic stiffness of the viscoelastic EA "
                               "'5.0e8|7e8' of line type chain")


def test_no_seabed_stiffness_means_no_seabed():
    deck = parse_deck(CHAIN_V2.read_text().replace("3.0e6  kBot", "0  kBot")
                      .replace("3.0e5  cBot", "0  cBot"))
    assert "seabed" not in deck_to_case(deck).data["environment"]


# -- writer: round trips ----------------------------------------------------------------------


def _roundtrip(conv_data: dict[str, Any], tmp_path: Path, stem: str) -> dict[str, Any]:
    """case mapping -> validated case -> v2 deck file -> case mapping."""
    case = validate_case(conv_data)
    out = case_to_deck(case)
    folder = tmp_path / "again"
    folder.mkdir(exist_ok=True)
    for name, text in out.curves.items():
        (folder / name).write_text(text)
    path = folder / f"{stem}.dat"
    path.write_text(out.text())
    return deck_to_case(read_deck(path), base_dir=folder).data


def _coupled_by_order(data: dict) -> dict:
    """``data`` with its coupled points renamed c0, c1, ... and its vessels v0, v1, ... in the
    order they first appear.

    A deck's points and bodies are numbered, so a coupled point's or a vessel's name is its ID
    in the deck it was read from (``point<ID>``, ``body<ID>``), and the deck written numbers
    them anew: which ends share a point or a vessel is what a round trip keeps."""
    names: dict[str, str] = {}
    vessels: dict[str, str] = {}
    for ln in data["lines"]:
        for which in ("start", "end"):
            if ln[which]["kind"] == "coupled":
                name = names.setdefault(ln[which]["point"], f"c{len(names)}")
                ln[which] = {**ln[which], "point": name}
            if ln[which]["kind"] == "vessel":
                name = vessels.setdefault(ln[which]["vessel"], f"v{len(vessels)}")
                ln[which] = {**ln[which], "vessel": name}
    if "vessels" in data:
        data["vessels"] = {vessels[k]: v for k, v in data["vessels"].items()}
    return data


@pytest.mark.parametrize("path", [CHAIN_V2, RM3_V1])
def test_deck_case_deck_case_gives_the_same_case(tmp_path, path):
    first = deck_to_case(read_deck(path)).data
    second = _coupled_by_order(_roundtrip(first, tmp_path, path.stem))
    first = _coupled_by_order(first)
    second.pop("description")
    first.pop("description")
    _approx_equal(first, second)
    # and as validated cases, resolved in SI
    _approx_equal(validate_case(first).resolved(), validate_case(second).resolved())


def test_round_trip_with_force_ends_bodies_and_curves(tmp_path):
    (tmp_path / "poly_ea.txt").write_text("curve\nStrain Tension\n(-) (N)\n0 0\n0.01 1e6\n"
                                          "0.03 2.5e6\n")
    text = FULL_V2.replace("poly   0.2  30   1e8", "poly   0.2  30   poly_ea.txt")
    first = deck_to_case(parse_deck(text, source=str(tmp_path / "full.dat")),
                         base_dir=tmp_path).data
    second = _coupled_by_order(_roundtrip(first, tmp_path, "full"))
    first = _coupled_by_order(first)
    for d in (first, second):
        d.pop("description")
    _approx_equal(first, second)


def test_negative_ba_becomes_newton_seconds_per_line():
    # poly's lines 2 and 3 have segments of 6 m and 12 m: a damping ratio of MoorDyn's
    # segments, BA = zeta (L/N) sqrt(EA m), is a different BA for each, so each gets a type
    text = FULL_V2.replace("poly   0.2  30   1e8  1e5", "poly   0.2  30   1e8  -0.5")
    conv = deck_to_case(parse_deck(text, source="full.dat"))
    types, lines = conv.data["line_types"], {ln["name"]: ln for ln in conv.data["lines"]}
    assert "poly" not in types
    for name, seg in (("line2", 60.0 / 10), ("line3", 120.0 / 10)):
        t = types[lines[name]["line_type"]]
        assert t["ba"] == pytest.approx(0.5 * seg * math.sqrt(1e8 * 30.0), rel=1e-14)
    assert lines["line2"]["line_type"] == "poly_line2"
    assert _has(conv.findings, "note: BA = -0.5 of line type poly", "poly_line2, poly_line3")
    validate_case(conv.data)


def test_ba_with_a_curve_ea_is_reported(tmp_path):
    (tmp_path / "poly_ea.txt").write_text("curve\nStrain Tension\n(-) (N)\n0 0\n0.01 1e6\n")
    text = FULL_V2.replace("poly   0.2  30   1e8", "poly   0.2  30   poly_ea.txt")
    conv = deck_to_case(parse_deck(text, source=str(tmp_path / "full.dat")), base_dir=tmp_path)
    assert "ba" not in conv.data["line_types"]["poly"]
    assert _has(conv.findings, "not supported: BA (internal damping) of line type poly: "
                               "100000 N s; tetherdyn's internal damping is for the elastic law "
                               "only")


def test_ba_is_written_back_to_the_deck(tmp_path):
    conv = deck_to_case(read_deck(CHAIN_V2), base_dir=DATA)
    out = case_to_deck(validate_case(conv.data))
    (t,) = out.deck.line_types
    assert t.ba == pytest.approx(conv.data["line_types"]["chain"]["ba"], rel=1e-15)
    back = deck_to_case(parse_deck(out.text(), source="back.dat")).data
    assert back["line_types"]["chain"]["ba"] == t.ba


def test_case_to_deck_of_the_bundled_examples(tmp_path):
    case = load_case("chain_catenary")
    out = case_to_deck(case)
    f = out.findings
    assert _has(f, "not supported: weight_per_length of line type chain (1000 N/m): MoorDyn "
                   "computes w = (m - rho pi d^2/4) g = 1000.024 N/m")
    assert _has(f, "note: moving ends (chain end (sinusoidal)): Coupled points")
    assert _has(f, "note: MoorDyn numbers its lines: chain -> 1")
    deck = parse_deck(out.text())
    assert [p.attachment for p in deck.points] == ["Fixed", "Coupled"]
    assert deck.points[1].position == (0.0, 0.0, -50.0)
    assert deck.option("kBot").value == repr(1e6 / 0.09)
    assert float(deck.option("dtM").value) == pytest.approx(9.28e-4, rel=1e-2)
    back = validate_case(deck_to_case(deck).data)
    sb, sb0 = back.environment.seabed, case.environment.seabed
    assert (sb.stiffness, sb.damping) == (pytest.approx(sb0.stiffness), pytest.approx(sb0.damping))
    assert back.line_types["chain"].cdt == case.line_types["chain"].cdt == 1.15

    legs = case_to_deck(load_case("three_leg_buoy_jonswap_current"))
    assert _has(legs.findings, "not supported: the buoy (mass 2500 kg, cylinder): not written; "
                               "the line ends on it (leg_1 end (fairlead_1)")
    assert _has(legs.findings, "not supported: the waves (jonswap)")
    assert _has(legs.findings, "not supported: the current (power_law)")
    fair = parse_deck(legs.text()).points[1]
    assert (fair.attachment, fair.position) == ("Coupled", (1.2, 0.0, -0.6))

    tether = case_to_deck(load_case("osu_sphere_test5"))
    assert _has(tether.findings, "note: the polynomial law of line type rubber_tube: written as "
                                 "a table of 41 points")
    assert list(tether.curves) == ["rubber_tube_EA.dat"]
    assert _has(tether.findings, "note: no seabed: kBot = cBot = 0")


def test_force_end_becomes_a_free_point(tmp_path):
    data = deck_to_case(parse_deck(FULL_V2)).data
    case = validate_case(data)
    deck = case_to_deck(case).deck
    free = [p for p in deck.points if p.kind == "free"]
    assert len(free) == 1
    assert free[0].volume == pytest.approx(1950 * 9.8 / (1025 * 9.8))
    assert free[0].mass == 0.0


# -- loading a deck where a case is expected ----------------------------------------------------


def test_load_case_reads_a_deck_and_logs_its_findings(caplog):
    with caplog.at_level(logging.WARNING, logger="tetherdyn.moordyn"):
        case = load_case(CHAIN_V2)
    assert case.source == CHAIN_V2.resolve()
    assert case.name == "chain_catenary_v2"
    logged = [r.getMessage() for r in caplog.records if r.name == "tetherdyn.moordyn"]
    assert logged[0] == (f"{CHAIN_V2}: MoorDyn v2 input file: 1 line type, 1 line; 2 ignored, "
                         "2 notes")
    assert any(m.startswith(f"{CHAIN_V2}: note: BA = -1 of line type chain") for m in logged)


def test_a_converted_case_that_the_schema_refuses_names_the_deck(tmp_path):
    deck = tmp_path / "neg.dat"
    deck.write_text(CHAIN_V2.read_text().replace("2.4  1.0  0.4", "-2.4  1.0  0.4"))
    with pytest.raises(CaseError) as info:
        load_case(deck)
    assert info.value.source == str(deck)
    assert any(m.startswith("line_types.chain.cdn: -2.4") for m in info.value.messages)


def test_check_and_statics_accept_a_deck(capsys, caplog):
    with caplog.at_level(logging.WARNING, logger="tetherdyn.moordyn"):
        assert main(["check", str(CHAIN_V2)]) == 0
    out = capsys.readouterr().out
    assert "# tetherdyn check: chain_catenary_v2: OK" in out
    assert "stiffness [N/m^2]: 270000.0" in out
    # the findings go to the logger, which Python prints on stderr when nothing is configured
    assert any("note: BA = -1 of line type chain" in r.getMessage() for r in caplog.records)


def test_findings_are_printed_on_stderr_by_the_command_line(tmp_path):
    import subprocess
    import sys

    p = subprocess.run([sys.executable, "-m", "tetherdyn", "check", "-q", str(CHAIN_V2)],
                       capture_output=True, text=True, timeout=300, check=False)
    assert p.returncode == 0, p.stderr
    assert p.stdout == ""
    assert f"{CHAIN_V2}: note: BA = -1 of line type chain" in p.stderr


def test_convert_both_ways(tmp_path, capsys):
    yaml_out = tmp_path / "chain.yaml"
    assert main(["convert", str(CHAIN_V2), "-o", str(yaml_out)]) == 0
    out = capsys.readouterr()
    assert out.out.strip() == f"wrote {yaml_out}"
    assert "note: BA = -1 of line type chain" in out.err
    text = yaml_out.read_text()
    assert text.startswith("# Converted by `tetherdyn convert` from the MoorDyn v2 input file "
                           "chain_catenary_v2.dat.")
    assert "#   note: BA = -1 of line type chain" in text
    assert all(len(ln) <= 100 for ln in text.splitlines() if ln.startswith("#"))
    case = load_case(yaml_out)
    assert case.lines[0].n_points == 41

    deck_out = tmp_path / "chain.dat"
    assert main(["convert", str(yaml_out), "-o", str(deck_out)]) == 0
    again = deck_to_case(read_deck(deck_out)).data
    first = deck_to_case(read_deck(CHAIN_V2)).data
    for d in (first, again):
        d.pop("name"), d.pop("description")
    _approx_equal(first, again)

    # an existing output needs --force; the wrong kind of name is refused
    assert main(["convert", str(CHAIN_V2), "-o", str(yaml_out)]) == 2
    assert "the file exists; pass --force" in capsys.readouterr().err
    assert main(["convert", str(CHAIN_V2), "-o", str(yaml_out), "--force"]) == 0
    assert main(["convert", str(CHAIN_V2), "-o", str(tmp_path / "x.dat")]) == 2
    assert "give a name ending .yaml or .yml" in capsys.readouterr().err
    assert main(["convert", "chain_catenary", "-o", str(tmp_path / "x.yaml")]) == 2
    assert "give a name that does not end .yaml" in capsys.readouterr().err


def test_convert_writes_the_curve_file_beside_the_deck(tmp_path, capsys):
    assert main(["convert", "osu_sphere_test5", "-o", str(tmp_path / "osu.dat")]) == 0
    assert (tmp_path / "osu_rubber_tube_EA.dat").is_file()
    deck = read_deck(tmp_path / "osu.dat")
    assert deck.line_types[0].ea == "osu_rubber_tube_EA.dat"
    law = deck_to_case(deck, base_dir=tmp_path).data["line_types"]["rubber_tube"]["law"]
    assert law["kind"] == "table" and len(law["strain"]) == 41
    assert math.isclose(law["strain"][-1], 5.0)


def _two_legs_on_one_point(fairlead_b: list[float]) -> dict[str, Any]:
    ends = ([-220.0, 0.0, -100.0], [0.0, 0.0, -50.0]), ([220.0, 0.0, -100.0], fairlead_b)
    return {"units": "SI", "environment": {"depth": 100.0},
            "line_types": {"chain": {"diameter": 0.09, "mass_per_length": 77.7, "cdn": 1.2,
                                     "cdt": 0.4, "can": 1.0,
                                     "law": {"kind": "elastic", "ea": 3.84e8}}},
            "lines": [{"name": f"leg{i}", "line_type": "chain", "length": 250.0,
                       "start": {"kind": "anchor", "position": a},
                       "end": {"kind": "coupled", "point": "fairlead", "position": f}}
                      for i, (a, f) in enumerate(ends)]}


def test_lines_on_one_coupled_point_write_one_coupled_point(tmp_path):
    deck = case_to_deck(validate_case(_two_legs_on_one_point([0.0, 0.0, -50.0]))).deck
    coupled = [p for p in deck.points if p.attachment == "Coupled"]
    assert len(coupled) == 1 and len(deck.points) == 3
    assert [ln.end_b for ln in deck.lines] == [str(coupled[0].id)] * 2
    back = deck_to_case(deck).data["lines"]
    assert back[0]["end"] == back[1]["end"] == {
        "kind": "coupled", "point": f"point{coupled[0].id}", "position": [0.0, 0.0, -50.0]}


def test_one_coupled_point_at_two_positions_is_refused():
    with pytest.raises(CaseError, match=r"lines\[1\]\.end\.position: \[0, 0, -49\] \(SI\): the "
                                        r"position of coupled point 'fairlead' as "
                                        r"lines\[0\]\.end\.position gives it"):
        validate_case(_two_legs_on_one_point([0.0, 0.0, -49.0]))


#: A vessel the host moves in tetherdyn's own form (z-y-x rotations, a reference point off the
#: origin, a turned initial pose): two fairleads, one shared by two lines, one by a third.
_VESSEL_CASE = {
    "units": "SI", "environment": {"depth": 100.0, "water_density": 1025.0, "gravity": 9.81},
    "line_types": {"chain": {"diameter": 0.09, "mass_per_length": 77.7, "cdn": 1.2, "cdt": 0.4,
                             "can": 1.0, "law": {"kind": "elastic", "ea": 3.84e8}}},
    "vessels": {"ship": {"reference_point": [1.0, 2.0, -3.0],
                         "initial_pose": [4.0, -1.0, 0.5, 5.0, -8.0, 30.0]}},
    "lines": [{"name": f"line{i + 1}", "line_type": "chain", "length": 320.0, "n_points": 21,
               "start": {"kind": "anchor", "position": a},
               "end": {"kind": "vessel", "vessel": "ship", "position": f}}
              for i, (a, f) in enumerate([([300.0, 0.0, -100.0], [11.0, 2.0, -10.0]),
                                          ([-150.0, 260.0, -100.0], [11.0, 2.0, -10.0]),
                                          ([-150.0, -260.0, -100.0], [-9.0, 2.0, -10.0])])]}


def _fairleads(case) -> list:
    from tetherdyn.model.compile_lines import compile_lines, end_position0

    return [end_position0(cl.end) for cl in compile_lines(case)]


def test_a_vessel_the_host_moves_is_written_as_a_coupled_body(tmp_path):
    case = validate_case(_VESSEL_CASE)
    out = case_to_deck(case)
    deck = out.deck
    # one Coupled body at the reference point where the initial pose puts it, its two points
    # on it (no Coupled points): deck -> case -> deck keeps the body
    assert [(b.id, b.attachment) for b in deck.bodies] == [(1, "Coupled")]
    assert deck.bodies[0].position == (5.0, 1.0, -2.5)
    assert [p.attachment for p in deck.points] == ["Fixed", "Body1", "Fixed", "Fixed", "Body1"]
    assert [p.position for p in deck.points if p.body == 1] == [(10.0, 0.0, -7.0),
                                                                (-10.0, 0.0, -7.0)]
    assert [(ln.end_a, ln.end_b) for ln in deck.lines] == [("1", "2"), ("3", "2"), ("4", "5")]
    assert _has(out.findings, "note: the vessel ship: Coupled body 1, its pose MoorDyn's",
                "reference point (1, 2, -3)", "rotations x-y-z")
    first = deck_to_case(parse_deck(out.text())).data
    assert first["vessels"]["body1"]["rotation"] == "xyz"
    assert all(ln["end"]["vessel"] == "body1" for ln in first["lines"])
    # the same fairleads at the initial pose: the z-y-x angles re-expressed as x-y-z ones
    # (scipy's, to rounding: 1e-9 m on 10 m arms)
    for a, b in zip(_fairleads(case), _fairleads(validate_case(first)), strict=True):
        np.testing.assert_allclose(b, a, rtol=0, atol=1e-9)
    # and in MoorDyn's form the round trip case -> deck -> case is exact (but for the name
    # of the deck file read, and the title)
    second = _coupled_by_order(_roundtrip(first, tmp_path, "vessel"))
    first = _coupled_by_order(first)
    for d in (first, second):
        d.pop("description")
        d.pop("name", None)
    _approx_equal(first, second)


def test_a_vessel_with_a_motion_table_is_a_coupled_body_at_t0():
    data = {**_VESSEL_CASE, "vessels": {"ship": {
        "reference_point": [1.0, 2.0, -3.0],
        "table": [[-1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [1.0, 8.0, -2.0, 1.0, 0.0, 0.0, 0.0]]}}}
    out = case_to_deck(validate_case(data))
    # the table's pose at t = 0, halfway between its rows: displaced (4, -1, 0.5), not turned
    assert [(b.attachment, b.position, b.angles) for b in out.deck.bodies] == [
        ("Coupled", (5.0, 1.0, -2.5), (0.0, 0.0, 0.0))]
    assert _has(out.findings, "not supported: the motion table of vessel ship: not written")
    assert not _has(out.findings, "moving ends")


def test_moordyn_places_the_written_body_points_as_tetherdyn(tmp_path):
    moordyn = pytest.importorskip("moordyn")
    from tests._peers.cable_peers import _quiet

    case = validate_case(_VESSEL_CASE)
    out = case_to_deck(case)
    path = tmp_path / "vessel.dat"
    path.write_text(out.text())
    body = out.deck.bodies[0]
    dof = [*body.position, *(math.radians(a) for a in body.angles)]
    with _quiet():
        system = moordyn.Create(str(path))
        assert system is not None
        assert moordyn.Init(system, dof, [0.0] * 6) == 0
        placed = [moordyn.GetPointPos(moordyn.GetPoint(system, p.id))
                  for p in out.deck.points if p.body == 1]
        moordyn.Close(system)
    # MoorDyn's R_x R_y R_z of the written angles puts the points where tetherdyn's z-y-x
    # pose of the case puts the fairleads: rounding of the angle conversion, 1e-9 m
    expect = _fairleads(case)
    np.testing.assert_allclose(placed, [expect[0], expect[2]], rtol=0, atol=1e-9)
