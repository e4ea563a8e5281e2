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
    """GOOD with the dotted ``path`` set to ``value`` (``...`` deletes the key)."""
    import copy

    data = copy.deepcopy(base)
    keys = path.split(".")
    node = data
    for k in keys[:-1]:
        node = node[k]
    if value is ...:
        del node[keys[-1]]
    else:
        node[keys[-1]] = value
    return data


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
    ("waves not a mapping", _with("environment.waves", 3), "environment.waves",
     "expected a mapping"),
    ("open section wrong type", _with("buoy", [1, 2]), "buoy", "expected a mapping"),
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
