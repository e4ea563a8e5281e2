"""``tetherdyn plot``: writes the three PNG figures of a result file."""

from __future__ import annotations

import importlib.util
from pathlib import Path

from tetherdyn.cli.main import main
from tetherdyn.io.netcdf import write_dataset
from tetherdyn.model.result import assemble

_spec = importlib.util.spec_from_file_location(
    "results_synthetic", Path(__file__).parents[1] / "io" / "test_results_synthetic.py")
S = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(S)

PNG = b"\x89PNG\r\n\x1a\n"


def test_plot_writes_png_files(tmp_path: Path) -> None:
    f = write_dataset(assemble(S.chunks(600), S.layout()), tmp_path / "run.nc")
    assert main(["plot", str(f), "-o", str(tmp_path / "figs")]) == 0
    for kind in ("time_histories", "line_shapes", "spectra"):
        p = tmp_path / "figs" / f"run_{kind}.png"
        assert p.read_bytes()[:8] == PNG, kind


def test_plot_missing_file_is_an_input_error(tmp_path: Path) -> None:
    assert main(["plot", str(tmp_path / "nope.nc")]) == 2
