"""``solver.error_estimate: true``: a run also made at twice its step, the differences in the
file's attributes and its message (the estimate's accuracy against a closed form is tested in
tests/verification/coupling/test_error_estimate.py; here, that the file carries what the pair
of runs gives)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from tetherdyn import Mooring
from tetherdyn.cli.main import main
from tetherdyn.coupling import simulate_coupled
from tetherdyn.io.case import example_path, load_case
from tetherdyn.io.netcdf import open_result
from tetherdyn.model.simulation import prepare_run


def _with_estimate(name: str, folder: Path) -> Path:
    """The bundled case ``name`` with ``solver.error_estimate: true``, written into ``folder``."""
    data = yaml.safe_load(example_path(name).read_text())
    data["solver"]["error_estimate"] = True
    case = folder / f"{name}.yaml"
    case.write_text(yaml.safe_dump(data, sort_keys=False))
    return case


def test_error_estimate_is_written_and_is_the_pairs(tmp_path: Path, capsys) -> None:
    case = _with_estimate("osu_sphere_test5", tmp_path)
    out = tmp_path / "s5.nc"
    assert main(["run", str(case), "-o", str(out), "--duration", "1.32 s", "--no-progress"]) \
        == 0
    cap = capsys.readouterr()
    printed = " ".join((cap.out + cap.err).split())  # the status line; the summary wraps
    assert "error estimate (Richardson pair at dt = 0.132 s" in printed
    ds = open_result(out)
    assert "error estimate" in ds.attrs["status_message"]
    # the same pair made by hand through the API: the coarse run at 2 dt over the same time
    prep = prepare_run(load_case(case))
    coarse = simulate_coupled(prep.system, 0.132, 1.32, prep.options, initial=prep.initial)
    fine_z = ds["position"].values[::2]
    expected = float(np.max(np.linalg.norm(fine_z - coarse.position, axis=1)))
    assert ds.attrs["error_estimate_position"] == pytest.approx(expected, rel=1e-12)
    assert ds.attrs["error_estimate_coarse_step"] == pytest.approx(0.132)
    assert 0.0 < ds.attrs["error_estimate_tension_relative"] < 1.0


def test_a_run_of_lines_alone_has_the_tensions_estimate(tmp_path: Path, capsys) -> None:
    case = _with_estimate("chain_catenary", tmp_path)
    out = tmp_path / "chain.nc"
    assert main(["run", str(case), "-o", str(out), "--duration", "2 s", "--no-progress",
                 "--no-summary"]) == 0
    printed = " ".join(capsys.readouterr().err.split())
    assert "error estimate (Richardson pair at dt = 0.2 s, up to t = 2 s): end tension" in printed
    ds = open_result(out)
    assert "error_estimate_position" not in ds.attrs  # no buoy
    # the same pair by hand through the coupling API: the lines at 2 dt over the same time
    m = Mooring.from_file(str(case), dt=0.2, on_failure="record")
    m.init(m.case_points())
    coarse = m.run(2.0).tension
    fine = ds["tension"].values[::2]
    # rel 1e-12: the same numbers reduced in another order (norms of the file's vectors)
    assert ds.attrs["error_estimate_tension"] == pytest.approx(
        float(np.max(np.abs(fine - coarse))), rel=1e-12)
    assert ds.attrs["error_estimate_tension_relative"] == pytest.approx(
        ds.attrs["error_estimate_tension"] / float(ds["tension"].max()), rel=1e-12)
