"""``tetherdyn sweep`` refuses bad input before anything runs (exit code 2, the key named, no
file written, no cluster started), and the sweep's command line and Python API agree."""

from __future__ import annotations

from pathlib import Path

import pytest

import tetherdyn
from tetherdyn.cli.main import main

CASE = "osu_sphere_test5"


@pytest.mark.parametrize(("vary", "expected"), [
    (["buoy.added_mas.C_A26=1,2"], "buoy.added_mas: unknown key; did you mean 'added_mass'?"),
    (["environment.waves.height=2 fz,3 ft"], "environment.waves.height: '2 fz': cannot read a "
                                              "length: unknown unit 'fz'"),
    (["lines[3].length=2,3"], r"lines[3].length: lines[3]: no such item (lines has 1)"),
    (["buoy.added_mass.C_A26=-0.5:0.5:x"], "the count 'x' must be a whole number"),
    (["buoy.added_mass.C_A26"], "write KEY=V1,V2,..."),
    (["environment.waves.height=2 ft", "environment.waves.height=3 ft"],
     "environment.waves.height: varied in two --vary options"),
    ([], "give at least one key to vary"),
])
def test_bad_vary_is_exit_2_before_anything_runs(vary: list[str], expected: str,
                                                 tmp_path: Path, capsys):
    out = tmp_path / "sweep.nc"
    args = [a for v in vary for a in ("--vary", v)]
    assert main(["sweep", CASE, *args, "--duration", "1.98 s", "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert expected in err
    assert "Traceback" not in err
    assert not out.exists() and not (tmp_path / "sweep.nc.d").exists()


def test_every_bad_case_is_listed_once_with_the_case_it_was_found_in(tmp_path: Path, capsys):
    code = main(["sweep", CASE, "--vary", "environment.waves.height=2 ft,-1 ft",
                 "--vary", "buoy.added_mass.C_A26=0,1,2", "-o", str(tmp_path / "s.nc")])
    assert code == 2
    err = capsys.readouterr().err
    assert err.count("environment.waves.height: '-1 ft': must be > 0") == 1
    assert "(case environment.waves.height=-1 ft, buoy.added_mass.C_A26=0 and 2 more cases)" \
        in err


def test_a_duration_that_is_no_whole_number_of_steps(tmp_path: Path, capsys):
    code = main(["sweep", CASE, "--vary", "buoy.added_mass.C_A26=0,1", "--duration", "2 s",
                 "-o", str(tmp_path / "s.nc")])
    assert code == 2
    assert "--duration: 2 s: not a whole number of time steps" in capsys.readouterr().err


def test_an_existing_file_that_is_not_a_sweep_is_kept(tmp_path: Path, capsys):
    out = tmp_path / "s.nc"
    out.write_text("not a sweep")
    assert main(["sweep", CASE, "--vary", "buoy.added_mass.C_A26=0,1", "--duration", "1.98 s",
                 "-o", str(out)]) == 2
    assert "the file exists and is not a sweep file; pass --force" in capsys.readouterr().err
    assert out.read_text() == "not a sweep"


def test_python_api_raises_the_same_errors(tmp_path: Path):
    with pytest.raises(tetherdyn.CaseError, match="buoy.added_mas: unknown key"):
        tetherdyn.sweep(CASE, ["buoy.added_mas.C_A26=1,2"], output=tmp_path / "s.nc")
    with pytest.raises(tetherdyn.CaseError, match="environment.waves.height: -1"):
        tetherdyn.sweep(CASE, {"environment.waves.height": ["2 ft", -1]},
                        output=tmp_path / "s.nc")
