"""``tetherdyn export``: writes the VTK and MoorDyn-style files of a result; bad input is an
input error (exit code 2) naming the path, with no traceback and no file written."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest
from tests._peers.short_result import short_result

from tetherdyn.cli.main import main
from tetherdyn.io.netcdf import open_result


@pytest.fixture(scope="module")
def result(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return short_result(tmp_path_factory)


def _no_traceback(capsys: pytest.CaptureFixture[str]) -> str:
    cap = capsys.readouterr()
    assert "Traceback" not in cap.out + cap.err
    return cap.err


def test_export_writes_both_kinds(result: Path, tmp_path: Path, capsys) -> None:
    vtk_dir, md_dir = tmp_path / "vtk", tmp_path / "md" / "deeper"
    assert main(["export", str(result), "--vtk", str(vtk_dir), "--moordyn", str(md_dir)]) == 0
    stem = result.stem
    n = open_result(result).sizes["shape_time"]
    assert sorted(p.name for p in vtk_dir.iterdir()) == sorted(
        [f"{stem}.pvd"] + [f"{stem}_{k:04d}.vtp" for k in range(n)])
    assert sorted(p.name for p in md_dir.iterdir()) == sorted(
        [f"{stem}.out", f"{stem}_Line1.out", f"{stem}_Line2.out"])
    out = capsys.readouterr().out
    assert f"{vtk_dir / stem}.pvd ({n} .vtp files" in out
    assert f"{md_dir / stem}_Line2.out (line leg_2)" in out


def test_either_option_alone_and_a_prefix(result: Path, tmp_path: Path) -> None:
    assert main(["export", str(result), "--moordyn", str(tmp_path), "--prefix", "buoy"]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "buoy.out", "buoy_Line1.out", "buoy_Line2.out"]
    table = np.loadtxt(tmp_path / "buoy.out", skiprows=2)
    assert table.shape[0] == open_result(result).sizes["time"]


def test_no_export_asked_is_an_input_error(result: Path, capsys) -> None:
    assert main(["export", str(result)]) == 2
    assert "give --vtk DIR, --moordyn DIR or both" in _no_traceback(capsys)


def test_missing_result(tmp_path: Path, capsys) -> None:
    missing = tmp_path / "nope.nc"
    assert main(["export", str(missing), "--vtk", str(tmp_path / "v")]) == 2
    assert f"{missing}: file not found" in _no_traceback(capsys)
    assert not (tmp_path / "v").exists()


def test_a_file_that_is_not_netcdf(tmp_path: Path, capsys) -> None:
    bad = tmp_path / "notes.nc"
    bad.write_text("not a result\n")
    assert main(["export", str(bad), "--vtk", str(tmp_path / "v")]) == 2
    assert f"{bad}: not a NetCDF file" in _no_traceback(capsys)
    assert not (tmp_path / "v").exists()


def test_a_netcdf_file_that_is_not_a_tetherdyn_result(tmp_path: Path, capsys) -> None:
    import xarray as xr

    other = tmp_path / "other.nc"
    xr.Dataset({"a": ("t", np.arange(3.0))}).to_netcdf(other)
    assert main(["export", str(other), "--moordyn", str(tmp_path / "m")]) == 2
    err = _no_traceback(capsys)
    assert f"{other}: not a tetherdyn result file" in err
    assert "did not complete" not in err  # no warning about a file that is no result at all
    assert not (tmp_path / "m").exists()


def test_a_folder_that_cannot_be_created(result: Path, tmp_path: Path, capsys) -> None:
    blocker = tmp_path / "plain_file"
    blocker.write_text("")
    target = blocker / "vtk"
    assert main(["export", str(result), "--moordyn", str(tmp_path / "m"),
                 "--vtk", str(target)]) == 2
    err = _no_traceback(capsys)
    assert "--vtk:" in err and f"cannot create the folder {target}" in err
    assert not (tmp_path / "m").exists()  # checked before anything is written


def test_the_result_is_never_replaced(result: Path, tmp_path: Path, capsys) -> None:
    copy = tmp_path / "run.out"  # a result named like the system file of its own export
    shutil.copyfile(result, copy)
    before = copy.read_bytes()
    assert main(["export", str(copy), "--moordyn", str(tmp_path)]) == 2
    assert "is the result file" in _no_traceback(capsys)
    assert copy.read_bytes() == before


def test_a_prefix_with_a_folder_part_is_refused(result: Path, tmp_path: Path, capsys) -> None:
    assert main(["export", str(result), "--vtk", str(tmp_path), "--prefix", "../x"]) == 2
    assert "--prefix: '../x'" in _no_traceback(capsys)
