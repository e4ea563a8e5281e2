"""``tetherdyn run --resume out.nc`` (issue 25, defect 2): a run interrupted (status
``interrupted``) or killed (``running``) continues in its file from its last committed block,
and the file ends as the uninterrupted run's, bit for bit; a complete file has nothing to
resume, a file that is not a tetherdyn result or was written with another case is refused with
exit code 2, leaving it untouched."""

from __future__ import annotations

import shutil
from pathlib import Path

import netCDF4
import numpy as np
import pytest
import xarray as xr

import tetherdyn
from tetherdyn.cli.main import main
from tetherdyn.io.case import example_names, example_path, load_case
from tetherdyn.io.netcdf import InterruptedResultWarning, open_result
from tetherdyn.io.resume import case_from_text
from tetherdyn.io.runner import case_text, run

CASE = "osu_sphere_test5"
#: 300 steps of 0.066 s: blocks of 5 steps, then at most ten times the last (at most 100, then
#: the rest), so the runs below stop after two blocks with steps left to compute.
DURATION = "19.8 s"
QUIET = ["--no-progress", "--no-summary"]


class _Stop(Exception):
    """Ends a run after a given block (what a kill does, with the file left as it was)."""


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """``full``: the uninterrupted run; ``killed``: a copy of its file taken after its second
    block was committed (status running, what a SIGKILL leaves); ``interrupted``: a run stopped
    by Ctrl-C after its second block."""
    d = tmp_path_factory.mktemp("resume")
    full, killed, part = d / "full.nc", d / "killed.nc", d / "interrupted.nc"
    blocks = {"full": 0, "part": 0}

    def copy_after_two(chunk: dict) -> None:
        blocks["full"] += 1
        if blocks["full"] == 2:
            shutil.copyfile(full, killed)  # both flushes of the block are done

    def stop_after_two(chunk: dict) -> None:
        blocks["part"] += 1
        if blocks["part"] == 2:
            raise KeyboardInterrupt

    assert run(CASE, duration=DURATION, output=full, on_chunk=copy_after_two).status == \
        "complete"
    stopped = run(CASE, duration=DURATION, output=part, on_chunk=stop_after_two)
    # blocks are sized by wall time: the second ends somewhere before the last step
    assert stopped.status == "interrupted" and 6 < stopped.n_steps < 301
    return {"full": full, "killed": killed, "interrupted": part}


def _copy(files: dict[str, Path], name: str, tmp_path: Path) -> Path:
    out = tmp_path / f"{name}.nc"
    shutil.copyfile(files[name], out)
    return out


def _same_as_full(path: Path, files: dict[str, Path]) -> None:
    ds, ref = open_result(path), open_result(files["full"])
    assert ds.attrs["status"] == "complete" and ds.sizes["time"] == 301
    # the history (CF 2.6.2) has the interrupted run's line and the resume's, oldest first
    history = ds.attrs.pop("history").splitlines()
    ref.attrs.pop("history")
    assert len(history) == 2
    assert ": tetherdyn run " in history[1] and "--resume" in history[1]
    # every variable and attribute as the uninterrupted run wrote them (identical: bit for bit)
    xr.testing.assert_identical(ds, ref)


def test_an_interrupted_run_resumes_to_the_uninterrupted_file(files, tmp_path: Path,
                                                              capsys) -> None:
    out = _copy(files, "interrupted", tmp_path)
    assert main(["run", "--resume", str(out), *QUIET]) == 0
    _same_as_full(out, files)
    err = capsys.readouterr().err
    assert f"resuming {out} (interrupted)" in err and "complete, 301 steps" in err


def test_a_killed_run_resumes_with_its_case_given(files, tmp_path: Path) -> None:
    out = _copy(files, "killed", tmp_path)
    with netCDF4.Dataset(out) as nc:
        assert nc.getncattr("status") == "running"
    assert main(["run", CASE, "--resume", str(out), *QUIET]) == 0
    _same_as_full(out, files)


def test_python_resume_says_where_it_started(files, tmp_path: Path) -> None:
    out = _copy(files, "interrupted", tmp_path)
    with pytest.warns(InterruptedResultWarning, match="steps available"):
        before = open_result(out).sizes["time"]
    result = tetherdyn.resume(out)
    assert result.status == "complete" and result.resumed_from == before
    assert result.n_steps == 301 and not result.nothing_to_do


def test_a_complete_file_has_nothing_to_resume(files, tmp_path: Path, capsys) -> None:
    out = _copy(files, "full", tmp_path)
    assert main(["run", "--resume", str(out), *QUIET]) == 0
    assert "nothing to resume" in capsys.readouterr().err
    assert tetherdyn.resume(out).nothing_to_do


@pytest.mark.parametrize("content", ["text", "netcdf"])
def test_a_file_that_is_not_a_result_is_refused(tmp_path: Path, capsys, content: str) -> None:
    out = tmp_path / "other.nc"
    if content == "text":
        out.write_text("not a result\n")
    else:
        xr.Dataset({"x": ("t", np.arange(3.0))}).to_netcdf(out)
    assert main(["run", "--resume", str(out), *QUIET]) == 2
    err = capsys.readouterr().err
    assert f"{out}: not a tetherdyn result file" in err and "Traceback" not in err


def test_a_missing_file_is_refused(tmp_path: Path, capsys) -> None:
    assert main(["run", "--resume", str(tmp_path / "none.nc"), *QUIET]) == 2
    assert f"{tmp_path / 'none.nc'}: file not found" in capsys.readouterr().err


def test_another_case_is_refused_and_the_file_kept(files, tmp_path: Path, capsys) -> None:
    out = _copy(files, "interrupted", tmp_path)
    before = out.read_bytes()
    assert main(["run", "osu_sphere_test65_irregular", "--resume", str(out), *QUIET]) == 2
    err = capsys.readouterr().err
    assert "differs from the case" in err and str(out) in err
    assert out.read_bytes() == before


def test_options_that_change_the_run_are_refused(files, tmp_path: Path, capsys) -> None:
    out = _copy(files, "interrupted", tmp_path)
    assert main(["run", "--resume", str(out), "--duration", "30 s", *QUIET]) == 2
    assert "--duration: 30 s: not with --resume" in capsys.readouterr().err
    assert main(["run", "--resume", str(out), "-o", str(tmp_path / "x.nc"), *QUIET]) == 2
    assert "not with --resume" in capsys.readouterr().err


def test_a_checkpoint_of_another_run_is_refused(files, tmp_path: Path, capsys) -> None:
    out = _copy(files, "interrupted", tmp_path)
    with netCDF4.Dataset(out, "a") as nc:
        nc.groups["checkpoint"].setncattr("digest", "0" * 64)
    before = out.read_bytes()
    assert main(["run", "--resume", str(out), *QUIET]) == 2
    assert "checkpoint" in capsys.readouterr().err
    assert out.read_bytes() == before


def test_a_failed_run_is_not_resumed(files, tmp_path: Path, capsys) -> None:
    out = _copy(files, "interrupted", tmp_path)
    with netCDF4.Dataset(out, "a") as nc:
        nc.setncattr("status", "failed")
    assert main(["run", "--resume", str(out), *QUIET]) == 2
    assert "the run failed" in capsys.readouterr().err


def test_case_is_required_without_resume(capsys) -> None:
    assert main(["run", *QUIET]) == 2
    assert "CASE: required" in capsys.readouterr().err


@pytest.mark.parametrize("name", example_names())
def test_every_bundled_case_is_rebuilt_from_its_stored_text(name: str) -> None:
    # the resume's case when none is given: the file's `case` attribute, resolved again to
    # the same text (so to the same SI values, bit for bit)
    case = load_case(name)
    text = case_text(case)
    assert case_text(case_from_text(text, base_dir=example_path(name).parent)) == text
