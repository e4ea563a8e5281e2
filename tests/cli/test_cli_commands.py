"""The ``tetherdyn`` command line, driven through ``main(argv)``."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import jsonschema
import pytest
import yaml

from tetherdyn import __version__
from tetherdyn.cli.main import main
from tetherdyn.io.case import example_names, example_path

EXAMPLES = example_names()


def test_version(capsys):
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"tetherdyn {__version__}"


def test_bundled_examples_exist():
    assert {"osu_sphere_test5", "osu_sphere_test65_irregular", "record_example",
            "north_sea_jonswap_current", "chain_catenary"} <= set(EXAMPLES)


@pytest.mark.parametrize("name", EXAMPLES)
def test_check_every_example(name, capsys):
    assert main(["check", str(example_path(name))]) == 0
    out = capsys.readouterr().out
    resolved = yaml.safe_load(out)  # the output is YAML
    assert "depth [m]" in resolved["environment"]


def test_check_by_example_name(capsys):
    assert main(["check", "-q", "osu_sphere_test5"]) == 0


def test_check_bad_file_exits_2_without_traceback(tmp_path: Path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({"environment": {
        "depth": "3 s", "waves": {"kind": "airy", "height": -1, "period": 2, "hieght": 1}}}))
    assert main(["check", str(bad)]) == 2
    cap = capsys.readouterr()
    assert "Traceback" not in cap.err + cap.out
    assert "environment.depth: '3 s': expected a length" in cap.err
    assert "environment.waves.height: -1: must be > 0" in cap.err
    assert "did you mean 'height'?" in cap.err


def test_check_yaml_syntax_error_exits_2(tmp_path: Path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("environment: {depth: 1\n")
    assert main(["check", str(bad)]) == 2
    cap = capsys.readouterr()
    assert "YAML syntax error at line" in cap.err and "Traceback" not in cap.err


def test_check_missing_file_exits_2(tmp_path: Path, capsys):
    assert main(["check", str(tmp_path / "none.yaml")]) == 2
    assert "file not found" in capsys.readouterr().err


def test_waves_writes_png_and_csv(tmp_path: Path, capsys):
    png, out = tmp_path / "w.png", tmp_path / "w.csv"
    code = main(["waves", "osu_sphere_test5", "--at", "0,0,-1", "--duration", "40",
                 "--plot", str(png), "--csv", str(out)])
    assert code == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    rows = list(csv.reader(out.open()))
    assert rows[0][:2] == ["time [s]", "elevation [m]"]
    assert len(rows[0]) == 8
    # default dt = T/40 = 0.075 s over 40 s -> 534 samples (+ header)
    assert len(rows) == 1 + 534
    text = capsys.readouterr().out
    assert "Hs (4 sqrt(m0))" in text and "max eta" in text


def test_waves_bad_point_exits_2(capsys):
    assert main(["waves", "osu_sphere_test5", "--at", "0,0", "--duration", "10"]) == 2
    assert "--at" in capsys.readouterr().err


def test_waves_series_too_long_exits_2_before_allocating(capsys):
    # 1e12 s at the default step is 1.3e13 samples (97 TiB): refused by name, not a MemoryError
    assert main(["waves", "osu_sphere_test5", "--at", "0,0,-1", "--duration", "1e12 s"]) == 2
    err = capsys.readouterr().err
    assert "--duration" in err and "at most 1e+07" in err and "Traceback" not in err


def test_waves_step_that_underflows_exits_2(capsys):
    # 1e-400 is read as 0.0 by float(): the grammar refuses it with what was written
    assert main(["waves", "osu_sphere_test5", "--at", "0,0,-1", "--duration", "10 s",
                 "--dt", "1e-400 s"]) == 2
    err = capsys.readouterr().err
    assert "--dt" in err and "'1e-400" in err and "too small" in err


def test_schema_is_valid_json_schema_and_accepts_examples(tmp_path: Path):
    out = tmp_path / "case.schema.json"
    assert main(["schema", "-o", str(out)]) == 0
    schema = json.loads(out.read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    for name in EXAMPLES:
        data = yaml.safe_load(example_path(name).read_text())
        errors = list(validator.iter_errors(data))
        assert not errors, (name, [e.message for e in errors])
    # and rejects what tetherdyn rejects structurally
    assert list(validator.iter_errors({"environment": {"depth": 1, "waves": {"kind": "x"}}}))
    assert list(validator.iter_errors({"environment": {"depth": 1}, "colour": 1}))


def test_example_list_and_copy(tmp_path: Path, capsys):
    assert main(["example", "list"]) == 0
    listing = capsys.readouterr().out
    assert all(n in listing for n in EXAMPLES)
    assert main(["example", "record_example", str(tmp_path)]) == 0
    assert (tmp_path / "record_example.yaml").is_file()
    assert (tmp_path / "record_example.csv").is_file()  # the record travels with its case
    assert main(["check", "-q", str(tmp_path / "record_example.yaml")]) == 0
    assert main(["example", "record_example", str(tmp_path)]) == 2  # no silent overwrite


def test_unknown_example_name_suggests(capsys):
    # a near miss of a bundled name (one letter off) gets the closest name
    assert main(["check", "osu_sphere_tst5"]) == 2
    assert "did you mean 'osu_sphere_test5'?" in capsys.readouterr().err
