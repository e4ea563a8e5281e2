"""``tetherdyn plot``: writes the three PNG figures of a result file."""

from __future__ import annotations

from pathlib import Path

from tests._peers import results_synthetic as S

from tetherdyn.cli.main import main
from tetherdyn.io.netcdf import write_dataset
from tetherdyn.model.result import assemble

PNG = b"\x89PNG\r\n\x1a\n"


def test_plot_writes_png_files(tmp_path: Path) -> None:
    f = write_dataset(assemble(S.chunks(600), S.layout()), tmp_path / "run.nc")
    assert main(["plot", str(f), "-o", str(tmp_path / "figs")]) == 0
    for kind in ("time_histories", "line_shapes", "spectra"):
        p = tmp_path / "figs" / f"run_{kind}.png"
        assert p.read_bytes()[:8] == PNG, kind


def test_plot_missing_file_is_an_input_error(tmp_path: Path) -> None:
    assert main(["plot", str(tmp_path / "nope.nc")]) == 2


def test_plot_of_a_file_that_is_not_netcdf_says_so(tmp_path: Path, capsys) -> None:
    # a text file with a .nc name is not "being written": it is not a NetCDF file at all
    f = tmp_path / "notes.nc"
    f.write_text("results are in the other folder\n")
    assert main(["plot", str(f)]) == 2
    err = capsys.readouterr().err
    assert "not a NetCDF file" in err and "being written" not in err
