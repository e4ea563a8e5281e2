"""``tetherdyn run``: end to end on the bundled OSU sphere case, and a SIGKILL mid-run."""

from __future__ import annotations

import csv
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from tetherdyn.cli.main import main
from tetherdyn.io.netcdf import InterruptedResultWarning, open_result

coupling = pytest.importorskip("tetherdyn.coupling")
if not hasattr(coupling, "simulate_coupled"):  # pragma: no cover
    pytest.skip("tetherdyn.coupling has no simulate_coupled yet", allow_module_level=True)

CASE = "osu_sphere_test5"
DT = 0.066  # the case's time step [s]


def test_run_writes_a_complete_result_and_csv(tmp_path: Path, capsys) -> None:
    out, csv_out = tmp_path / "osu.nc", tmp_path / "osu.csv"
    code = main(["run", CASE, "-o", str(out), "--duration", "0.66 s", "--csv", str(csv_out),
                 "--no-progress"])
    assert code == 0
    ds = open_result(out)
    assert ds.attrs["status"] == "complete"
    assert ds.sizes["time"] == 11  # t = 0 and 10 steps of dt
    np.testing.assert_allclose(ds["time"], DT * np.arange(11), rtol=1e-12)
    assert list(ds["leg"].values) == ["tether"]
    for name, var in ds.variables.items():
        assert var.attrs.get("units"), name
    assert "osu_sphere_test5" in ds.attrs["case"] and ds.attrs["case_name"] == CASE
    # the tether holds the buoy: at rest at t = 0 the tension is the same at both ends up to
    # the tether's own (tiny) weight and buoyancy, and positive
    t0 = ds["tension"].isel(time=0)
    assert float(t0.min()) > 0.0
    with csv_out.open() as f:
        head = next(csv.reader(f))
    # the case is in US units: so is its CSV (tests/cli/test_run_units.py)
    assert "heave (ft)" in head and "tension[tether,terminal] (lbf)" in head
    printed = capsys.readouterr().out
    assert "solver health" in printed and "tether.terminal" in printed


def _wait_for_growth(path: Path, proc: subprocess.Popen, timeout: float) -> None:
    """Until the file exists and has grown twice after creation (chunks are being written)."""
    t_end = time.monotonic() + timeout
    sizes: list[int] = []
    while time.monotonic() < t_end and proc.poll() is None:
        if path.exists():
            n = path.stat().st_size
            if not sizes or n > sizes[-1]:
                sizes.append(n)
            if len(sizes) >= 3:
                return
        time.sleep(0.05)
    raise AssertionError(f"the run did not write chunks in {timeout} s (sizes {sizes})")


@pytest.mark.slow
def test_sigkill_mid_run_leaves_a_readable_file(tmp_path: Path) -> None:
    out = tmp_path / "killed.nc"
    proc = subprocess.Popen(
        [sys.executable, "-m", "tetherdyn.cli.main", "run", CASE, "-o", str(out),
         "--duration", "60 s", "--no-progress", "--no-summary"],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        _wait_for_growth(out, proc, timeout=120.0)
        time.sleep(0.3)
        assert proc.poll() is None, "the run ended before it could be killed"
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
    with pytest.warns(InterruptedResultWarning, match="steps available"):
        ds = open_result(out)
    assert ds.attrs["status"] == "interrupted"
    n = ds.sizes["time"]
    assert 1 <= n < int(60 / DT)
    np.testing.assert_allclose(ds["time"], DT * np.arange(n), rtol=1e-12)
    assert np.all(np.isfinite(ds["heave"])) and np.all(np.isfinite(ds["tension"]))
