"""Schema errors: each bad input gives a message with the user's key path, the value and what
is allowed; all problems of a file are reported together.

The reference here is the specification of the case-file format (issue #2): key paths as the
user wrote them, ranges of the physical quantities, and the allowed names of each kind.
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest
import yaml

from tetherdyn.io.case import CaseError, load_case, validate_case

GOOD = {
    "units": "SI",
    "environment": {
        "depth": 20.0,
        "waves": {"kind": "airy", "height": 1.0, "period": 6.0},
        "current": {"kind": "uniform", "speed": 0.5},
    },
}


def _with(path: str, value, base=GOOD):
    """``base`` with the dotted ``path`` set to ``value`` (``...`` deletes the key).

    Numeric parts index lists: ``lines.1.line_type``.
    """
    import copy

    data = copy.deepcopy(base)
    keys = [int(k) if k.isdigit() else k for k in path.split(".")]
    node = data
    for k in keys[:-1]:
        node = node[k]
    if value is ...:
        del node[keys[-1]]
    else:
        node[keys[-1]] = value
    return data


# A valid moored case: a chain on the seabed and a buoy on a second line.
MOORED = {
    "units": "SI",
    "environment": {"depth": 100.0, "seabed": {"stiffness": 1e6}},
    "line_types": {"chain": {"diameter": 0.09, "mass_per_length": 108.46, "cdn": 2.4,
                             "cdt": 1.15, "can": 1.0, "law": {"kind": "elastic", "ea": 5e8}}},
    "lines": [
        {"name": "a", "line_type": "chain", "length": 250.0,
         "start": {"kind": "anchor", "position": [-220, 0, -100]},
         "end": {"kind": "fixed", "position": [0, 0, -50]}},
        {"name": "b", "line_type": "chain", "length": 99.0,
         "start": {"kind": "anchor", "position": [0, 0, -100]},
         "end": {"kind": "buoy", "point": "keel"}},
    ],
    "buoy": {"mass": 1000.0, "shape": {"kind": "cylinder", "diameter": 2.0, "height": 3.0},
             "centre_of_gravity": 1.0, "inertia": {"axial": 500.0, "transverse": 800.0},
             "attachment_points": {"keel": [0, 0, 0]}, "drag_axial": 1.0,
             "drag_transverse": 1.0,
             "added_mass": {"source": "user", "C_A11": 0.5, "C_A22": 1.0, "C_A33": 1.0,
                            "C_A26": 0.0, "C_A66": 0.1},
             "initial_position": [0, 0, -0.5]},
    "solver": {"time_step": 0.1, "duration": 10},
}


def _m(path: str, value):
    return _with(path, value, base=MOORED)


def _env(waves=None, current=None, **env):
    e = {"depth": 20.0, **env}
    if waves is not None:
        e["waves"] = waves
    if current is not None:
        e["current"] = current
    return {"environment": e}


JON = {"kind": "jonswap", "hs": 2.0, "tp": 8.0}

CASES = [
    # (id, data, key path, fragment of the message after "path: ")
    ("negative height", _with("environment.waves.height", -1), "environment.waves.height",
     "-1: must be > 0"),
    ("negative height with unit", _with("environment.waves.height", "-1 m"),
     "environment.waves.height", "'-1 m': must be > 0"),
    ("zero period", _with("environment.waves.period", 0), "environment.waves.period",
     "0: must be > 0"),
    ("negative depth", _with("environment.depth", -5), "environment.depth", "-5: must be > 0"),
    ("unknown key, did you mean", _with("environment.waves.hieght", 1.0),
     "environment.waves.hieght", "did you mean 'height'?"),
    ("unknown top-level key", _with("enviroment", {}), "enviroment",
     "did you mean 'environment'?"),
    ("unknown wave kind", _with("environment.waves", {"kind": "jonswop", "hs": 1, "tp": 5}),
     "environment.waves.kind", "'jonswop': unknown kind; did you mean 'jonswap'?"),
    ("wave kind missing", _with("environment.waves", {"height": 1, "period": 5}),
     "environment.waves.kind", "allowed: none, airy, stream_function"),
    ("unknown current kind", _with("environment.current", {"kind": "uniformm", "speed": 1}),
     "environment.current.kind", "did you mean 'uniform'?"),
    ("wrong dimension", _with("environment.depth", "3 s"), "environment.depth",
     "'3 s': expected a length (e.g. '10 m', '32 ft')"),
    ("unparseable unit", _with("environment.waves.height", "2 fleet"),
     "environment.waves.height", "cannot read a length"),
    ("heading wrong dimension", _with("environment.waves.heading", "30 m"),
     "environment.waves.heading", "expected an angle"),
    ("heading out of range", _with("environment.waves.heading", 400),
     "environment.waves.heading", "between -360 deg and 360 deg"),
    ("gamma out of range", _env({**JON, "gamma": 12}), "environment.waves.gamma",
     "12: must be in [1, 10]"),
    ("missing required field", _with("environment.waves.period", ...),
     "environment.waves.period", "required key is missing"),
    ("missing depth", _with("environment.depth", ...), "environment.depth",
     "required key is missing"),
    ("string where number expected", _with("environment.waves.height", "tall"),
     "environment.waves.height", "'tall': cannot read a length"),
    ("bool where number expected", _with("environment.depth", True), "environment.depth",
     "expected a number or a string with units"),
    ("bad units system", _with("units", "imperial"), "units", "must be one of SI, US"),
    ("units system case", _with("units", "us"), "units", "did you mean 'US'?"),
    ("n_components zero", _env({**JON, "n_components": 0}), "environment.waves.n_components",
     "0: must be >= 1"),
    ("seed negative", _env({**JON, "seed": -1}), "environment.waves.seed", "-1: must be >= 0"),
    ("seed float", _env({**JON, "seed": 1.5}), "environment.waves.seed",
     "1.5: expected an integer"),
    ("f_max below f_min", _env({**JON, "f_min": 0.5, "f_max": "0.2 Hz"}),
     "environment.waves.f_max", "must be > f_min"),
    ("frequency in rad/s", _env({**JON, "f_max": "3 rad/s"}), "environment.waves.f_max",
     "expected a frequency (Hz)"),
    ("spreading s zero", _env({**JON, "spreading": {"s": 0}}), "environment.waves.spreading.s",
     "0: must be > 0"),
    ("current profile not sorted",
     _env(current={"kind": "piecewise_linear", "profile": [[0, 1], [-10, 0.5], [-5, 0]]}),
     "environment.current.profile", "strictly increasing or strictly decreasing"),
    ("current profile below seabed",
     _env(current={"kind": "piecewise_linear", "profile": [[0, 1], [-30, 0]]}),
     "environment.current.profile", "outside the water column"),
    ("current profile item dimension",
     _env(current={"kind": "piecewise_linear", "profile": [[0, 1], ["-5 s", 0]]}),
     "environment.current.profile[1][0]", "expected a length"),
    ("negative current speed", _with("environment.current.speed", -0.1),
     "environment.current.speed", "-0.1: must be >= 0"),
    ("stretching name", _with("environment.waves.stretching", "wheler"),
     "environment.waves.stretching", "did you mean 'wheeler'?"),
    ("record file missing",
     _env({"kind": "record", "file": "no_such_record.csv"}), "environment.waves.file",
     "file not found"),
    # a name longer than the file system allows (255 bytes a component on Linux): the check
    # itself raises OSError, which must become the field's error, not a traceback
    ("record file name too long",
     _env({"kind": "record", "file": "r" * 300 + ".csv"}), "environment.waves.file",
     "cannot read"),
    ("table law file name too long",
     _m("line_types.chain.law", {"kind": "table", "file": "t" * 300 + ".csv"}),
     "line_types.chain.law.file", "cannot read"),
    ("waves not a mapping", _with("environment.waves", 3), "environment.waves",
     "expected a mapping"),
    ("buoy section wrong type", _with("buoy", [1, 2]), "buoy", "expected a mapping"),
    # -- line_types, lines, buoy, solver (issue #5) ------------------------------------------
    ("unknown line type, did you mean", _m("lines.1.line_type", "chian"),
     "lines[1].line_type", "'chian': unknown line type; did you mean 'chain'?"),
    ("negative line length", _m("lines.0.length", -5), "lines[0].length", "-5: must be > 0"),
    ("zero diameter", _m("line_types.chain.diameter", 0), "line_types.chain.diameter",
     "0: must be > 0"),
    ("non-monotone tension table",
     _m("line_types.chain.law", {"kind": "table", "strain": [0.01, 0.02, 0.03],
                                 "tension": [1e5, 3e5, 2e5]}),
     "line_types.chain.law.tension", "strictly increasing tensions"),
    ("table lists of different lengths",
     _m("line_types.chain.law", {"kind": "table", "strain": [0.01, 0.02], "tension": [1e5]}),
     "line_types.chain.law.tension", "same length"),
    ("decreasing polynomial",
     _m("line_types.chain.law", {"kind": "polynomial", "coefficients": [1e5, -1e6]}),
     "line_types.chain.law.coefficients", "strictly increasing with strain"),
    ("unknown law kind", _m("line_types.chain.law", {"kind": "elastc", "ea": 1e8}),
     "line_types.chain.law.kind", "did you mean 'elastic'?"),
    ("unknown line-type key", _m("line_types.chain.cdN", 1.0), "line_types.chain.cdN",
     "did you mean 'cdn'?"),
    ("anchor below seabed", _m("lines.0.start.position", [-220, 0, -101]),
     "lines[0].start.position", "below the seabed"),
    ("sloped seabed: anchor below it", _m("environment.seabed", {"stiffness": 1e6,
                                                               "slope": -5}),
     "lines[0].start.position", "below the seabed"),
    ("seabed slope out of range", _m("environment.seabed", {"stiffness": 1e6, "slope": 95}),
     "environment.seabed.slope", "between -90 deg and 90 deg"),
    ("line too short for its ends", _m("lines.0.length", 100), "lines[0].length",
     "too short"),
    ("n_points too small", _m("lines.0.n_points", 2), "lines[0].n_points", "2: must be >= 3"),
    ("alpha below 0.5", _m("solver.alpha", 0.3), "solver.alpha", "0.3: must be in [0.5, 1]"),
    ("buoy scheme name", _m("solver.buoy_scheme", "huen"), "solver.buoy_scheme",
     "did you mean 'heun'?"),
    ("line scheme name", _m("solver.line_scheme", "bdf3"), "solver.line_scheme", "bdf3"),
    ("force interpolation name", _m("solver.force_interpolation", "cubic"),
     "solver.force_interpolation", "cubic"),
    ("unknown end kind", _m("lines.0.start", {"kind": "anchr", "position": [0, 0, -100]}),
     "lines[0].start.kind", "'anchr': unknown kind; did you mean 'anchor'?"),
    ("end position not a 3-vector", _m("lines.0.end.position", [0, -50]),
     "lines[0].end.position", "[0, -50]: expected a list of 3 values"),
    ("buoy mass zero", _m("buoy.mass", 0), "buoy.mass", "0: must be > 0"),
    ("inertia negative", _m("buoy.inertia.axial", -1), "buoy.inertia.axial", "-1: must be > 0"),
    ("inertia tensor not positive definite",
     _m("buoy.inertia", {"tensor": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}), "buoy.inertia.tensor",
     "positive definite"),
    ("inertia given twice", _m("buoy.inertia", {"axial": 1, "transverse": 1, "tensor": [
        [1, 0, 0], [0, 1, 0], [0, 0, 1]]}), "buoy.inertia.tensor", "not both"),
    ("profile radius negative",
     _m("buoy.shape", {"kind": "profile", "points": [[0, 0], [1, -0.5], [2, 0]]}),
     "buoy.shape.points[1][1]", "-0.5: must be >= 0"),
    ("profile z decreasing (physics)",
     _m("buoy.shape", {"kind": "profile", "points": [[0, 0], [2, 1], [1, 1], [3, 0]]}),
     "buoy.shape.points[2][0]", "non-decreasing axial positions"),
    ("centre of gravity outside the hull (physics)", _m("buoy.centre_of_gravity", 5),
     "buoy.centre_of_gravity", "centre of gravity inside the hull"),
    ("attachment point off the hull (physics)", _m("buoy.attachment_points.keel", [5, 0, 0]),
     "buoy.attachment_points.keel", "outside"),
    ("missing added-mass coefficient (physics)", _m("buoy.added_mass.C_A66", ...),
     "buoy.added_mass.C_A66", "needs all five coefficients"),
    ("closed form on a cylinder (physics)", _m("buoy.added_mass", {"source": "lamb_spheroid"}),
     "buoy.added_mass.source", "sphere or spheroid"),
    ("capytaine without draft", _m("buoy.added_mass", {"source": "capytaine"}),
     "buoy.added_mass.draft", "required for source 'capytaine'"),
    ("unknown attachment point name", _m("lines.1.end.point", "keal"), "lines[1].end.point",
     "'keal': unknown attachment point; did you mean 'keel'?"),
    ("buoy end without a buoy", _m("buoy", ...), "lines[1].end.kind",
     "needs a buoy section"),
    ("orientation angle out of range", _m("buoy.initial_orientation", {"pitch": 400}),
     "buoy.initial_orientation.pitch", "between -360 deg and 360 deg"),
    ("duplicate line names", _m("lines.1.name", "a"), "lines[1].name", "duplicate name"),
    ("two force ends", _m("lines.0", {**MOORED["lines"][0],
                                      "start": {"kind": "force", "force": [0, 0, 0]},
                                      "end": {"kind": "force", "force": [1, 0, 0]}}),
     "lines[0].end.kind", "at least one end with a prescribed position"),
    ("tabulated end times not increasing",
     _m("lines.0.end", {"kind": "tabulated", "table": [[0, 0, 0, -50], [0, 1, 0, -50]]}),
     "lines[0].end.table", "strictly increasing"),
    ("sinusoidal end dips below the seabed",
     _m("lines.0.end", {"kind": "sinusoidal", "center": [0, 0, -97], "amplitude": [0, 0, 5],
                        "period": 10}),
     "lines[0].end.center", "the end moves to a point below the seabed"),
]


@pytest.mark.parametrize(("data", "path", "fragment"), [c[1:] for c in CASES],
                         ids=[c[0] for c in CASES])
def test_bad_input_is_reported_with_key_path(data, path, fragment, tmp_path):
    with pytest.raises(CaseError) as info:
        validate_case(data, base_dir=tmp_path)
    msgs = info.value.messages
    mine = [m for m in msgs if m.startswith(path + ": ")]
    assert mine, f"no message for {path!r} in {msgs}"
    assert any(fragment in m for m in mine), f"{fragment!r} not in {mine}"


def test_all_errors_reported_together():
    data = _env({"kind": "airy", "height": -1, "period": 0, "heading": "1 m", "colour": "blue"})
    with pytest.raises(CaseError) as info:
        validate_case(data)
    paths = {m.split(": ")[0] for m in info.value.messages}
    assert {"environment.waves.height", "environment.waves.period",
            "environment.waves.heading", "environment.waves.colour"} <= paths


def test_list_paths_use_brackets():
    data = {**GOOD, "environment": {**GOOD["environment"], "current": {
        "kind": "piecewise_linear", "profile": [[0, 1], [-5, "fast"]]}}}
    with pytest.raises(CaseError) as info:
        validate_case(data)
    assert any(m.startswith("environment.current.profile[1][1]: 'fast': ")
               for m in info.value.messages)


def test_yaml_syntax_error_has_line_and_column(tmp_path: Path):
    p = tmp_path / "bad.yaml"
    p.write_text(textwrap.dedent("""\
        environment:
          depth: 10
          waves: {kind: airy, height: 1
        """))
    with pytest.raises(CaseError) as info:
        load_case(p)
    (msg,) = info.value.messages
    assert "YAML syntax error at line 4" in msg or "YAML syntax error at line 3" in msg
    assert "column" in msg


def test_missing_file_is_clear(tmp_path: Path):
    with pytest.raises(CaseError) as info:
        load_case(tmp_path / "nope.yaml")
    assert info.value.messages == [f"{tmp_path / 'nope.yaml'}: file not found"]


def test_top_level_must_be_mapping(tmp_path: Path):
    p = tmp_path / "list.yaml"
    p.write_text(yaml.safe_dump([1, 2]))
    with pytest.raises(CaseError) as info:
        load_case(p)
    assert "must be a mapping" in info.value.messages[0]


def test_record_file_resolves_relative_to_case(tmp_path: Path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "rec.csv").write_text("time,elevation\n" + "".join(
        f"{0.1 * i},{0.0}\n" for i in range(10)))
    case = tmp_path / "sub" / "case.yaml"
    case.write_text(yaml.safe_dump(_env({"kind": "record", "file": "rec.csv"})))
    assert load_case(case).environment.waves.kind == "record"


def test_moored_base_case_is_valid():
    # the table above changes one thing at a time in MOORED; MOORED itself must pass
    case = validate_case(MOORED)
    assert [ln.name for ln in case.lines] == ["a", "b"]


def test_all_cross_section_problems_reported_together():
    data = _with("lines.1.end.point", "keal", base=_m("lines.0.line_type", "chian"))
    with pytest.raises(CaseError) as info:
        validate_case(data)
    paths = {m.split(": ")[0] for m in info.value.messages}
    assert {"lines[0].line_type", "lines[1].end.point"} <= paths


def test_table_law_from_csv_non_monotone_names_the_file(tmp_path: Path):
    (tmp_path / "law.csv").write_text("# rope\nstrain,tension\n0.01,1e5\n0.02,3e5\n0.03,2e5\n")
    data = _m("line_types.chain.law", {"kind": "table", "file": "law.csv"})
    with pytest.raises(CaseError) as info:
        validate_case(data, base_dir=tmp_path)
    assert any(m.startswith("line_types.chain.law.file: ") and "strictly increasing" in m
               for m in info.value.messages), info.value.messages


def test_table_law_csv_missing_column(tmp_path: Path):
    (tmp_path / "law.csv").write_text("eps,T\n0.01,1e5\n")
    data = _m("line_types.chain.law", {"kind": "table", "file": "law.csv"})
    with pytest.raises(CaseError) as info:
        validate_case(data, base_dir=tmp_path)
    assert any(m.startswith("line_types.chain.law.file: ") and "no column 'strain'" in m
               for m in info.value.messages), info.value.messages
