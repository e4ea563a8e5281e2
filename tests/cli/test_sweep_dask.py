"""``tetherdyn sweep`` on a real Dask cluster: a ``dask scheduler`` and two ``dask worker``
processes on loopback (issue 28).

A 2 x 3 sweep equals the same six runs made one by one, bit for bit; running it again skips
the completed cases (and runs only the missing ones); a worker killed mid-sweep loses no
completed case and the sweep completes on the other worker.
"""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from tests._peers.dask_cluster import LoopbackCluster, start_cluster, worker_names

import tetherdyn
from tetherdyn.cli.main import main
from tetherdyn.io.case import example_path, read_case_data, validate_case

pytest.importorskip("distributed")

CASE = "osu_sphere_test5"
HEIGHTS = ("2 ft", "2.5 ft")
C_A26 = (-0.5, 0.0, 0.5)
VARY = ["--vary", f"environment.waves.height={','.join(HEIGHTS)}",
        "--vary", "buoy.added_mass.C_A26=-0.5:0.5:3"]
#: 30 steps of 0.066 s: a case runs in well under a second once a worker has its kernels.
DURATION = "1.98 s"


def _one_by_one(height: str, c_a26: float, duration: float) -> xr.Dataset:
    """The run of the case with these values, made alone (the case file edited by hand)."""
    path = example_path(CASE)
    data = read_case_data(path)
    data["environment"]["waves"]["height"] = height
    data["buoy"]["added_mass"]["C_A26"] = c_a26
    case = validate_case(data, base_dir=path.parent, source=str(path)).with_source(path)
    return tetherdyn.run(case, duration=duration).dataset


def _sweep(out: Path, address: str, *extra: str, duration: str = DURATION) -> int:
    return main(["sweep", CASE, *VARY, "--duration", duration, "-o", str(out),
                 "--scheduler", address, *extra])


def _same(a: np.ndarray, b: np.ndarray) -> bool:
    if b.dtype.kind in "USO":
        return bool((a.astype(str) == b.astype(str)).all())
    return bool(np.array_equal(a, b, equal_nan=True))


def test_grid_equals_the_six_runs_one_by_one(loopback_dask: LoopbackCluster, tmp_path: Path,
                                             capsys):
    out = tmp_path / "sweep.nc"
    assert _sweep(out, loopback_dask.address) == 0
    err = capsys.readouterr().err
    assert "[6/6]" in err and "6 complete" in err
    with xr.open_dataset(out) as ds:
        ds = ds.load()
    assert ds.attrs["status"] == "complete"
    h = ds["environment.waves.height"]
    assert h.dims == ("environment.waves.height",)
    assert h.attrs["units"] == "m"
    assert np.allclose(h.values, [0.6096, 0.762], rtol=0, atol=1e-12)  # 2 ft, 2.5 ft in m
    assert list(ds["buoy.added_mass.C_A26"].values) == list(C_A26)
    assert ds["buoy.added_mass.C_A26"].attrs["units"] == "1"
    assert (ds["case_status"].values == "complete").all()
    for i, height in enumerate(HEIGHTS):
        for j, c in enumerate(C_A26):
            alone = _one_by_one(height, c, 1.98)
            here = ds.isel({"environment.waves.height": i, "buoy.added_mass.C_A26": j})
            for name, var in alone.data_vars.items():
                got = here[name].values[tuple(slice(0, n) for n in var.shape)]
                assert _same(got, var.values), (height, c, name)
            own = tetherdyn.open_result(out.parent / str(here["case_file"].values))
            # the same numbers and attributes; the history says which process wrote each
            assert own.attrs.pop("history") and alone.attrs.pop("history")
            assert own.identical(alone), (height, c)
            std = float(here["heave_summary"].sel(statistic="std"))
            assert std == float(np.std(alone["heave"].values))


def test_a_second_run_skips_completed_cases(loopback_dask: LoopbackCluster, tmp_path: Path, capsys):
    out = tmp_path / "sweep.nc"
    assert _sweep(out, loopback_dask.address) == 0
    files = sorted((tmp_path / "sweep.nc.d").glob("case-*.nc"))
    assert len(files) == 6
    stamps = {f: f.stat().st_mtime_ns for f in files}
    capsys.readouterr()
    assert _sweep(out, loopback_dask.address) == 0
    err = capsys.readouterr().err
    assert err.count("(done before)") == 6
    assert {f: f.stat().st_mtime_ns for f in files} == stamps  # nothing ran again
    files[0].unlink()
    files[3].unlink()
    assert _sweep(out, loopback_dask.address) == 0
    err = capsys.readouterr().err
    assert err.count("(done before)") == 4
    assert err.count("(31 steps,") == 2  # the two missing cases ran again
    with xr.open_dataset(out) as ds:
        assert (ds["case_status"].values == "complete").all()
        assert np.isfinite(ds["heave"].values).all()


def test_a_failed_case_is_recorded_and_the_others_go_on(loopback_dask: LoopbackCluster,
                                                        tmp_path: Path):
    # a design table; its second row asks the initial statics for a tolerance below
    # round-off in two iterations: a valid case whose run fails at start-up (on the worker)
    table = tmp_path / "design.csv"
    table.write_text("solver.statics.tolerance,solver.statics.max_iterations\n"
                     "1e-10,100\n1e-16,2\n")
    seen = []
    ds = tetherdyn.sweep(CASE, design=table, output=tmp_path / "s.nc", duration=1.98,
                         scheduler=loopback_dask.address,
                         on_progress=lambda p, o: seen.append(o))
    with ds:
        assert ds["case_status"].dims == ("case",)
        assert list(ds["solver.statics.max_iterations"].values) == [100, 2]
        assert list(ds["case_status"].values) == ["complete", "failed"]
        assert "did not converge" in str(ds["case_message"].values[1])
        assert ds.attrs["status"] == "failed"
        assert np.isfinite(ds["heave"].values[0]).all()
        assert np.isnan(ds["heave"].values[1]).all()
        assert list(ds["case_n_steps"].values) == [31, 0]
    assert sorted(o.status for o in seen if o is not None) == ["complete", "failed"]


def _warm(client, addresses) -> None:
    """Run one step of the case on each worker, so that the sweep's cases find the compiled
    kernels loaded (a cold Numba cache compiles for minutes, on each worker at once)."""
    from tetherdyn.studies.tasks import CaseJob, run_case

    path = example_path(CASE)
    job = CaseJob(data=read_case_data(path), source=str(path), duration=0.066)
    futures = [client.submit(run_case, job, workers=[a], allow_other_workers=False, pure=False)
               for a in addresses]
    assert all(f.result()["status"] == "complete" for f in futures)
    for f in futures:
        f.release()


@pytest.mark.slow
def test_a_worker_killed_mid_sweep_loses_no_completed_case(tmp_path: Path):
    from distributed import Client

    c = start_cluster(tmp_path / "dask")
    try:
        out = tmp_path / "sweep.nc"
        folder = tmp_path / "sweep.nc.d"
        names = worker_names(c.address)
        victim = next(a for a, n in names.items() if n == "w1")
        log = tmp_path / "sweep.log"
        with Client(c.address, timeout=30) as client:
            _warm(client, list(names))
            # 120 steps a case (about a second each), so the kill lands while one runs
            with log.open("w") as err_file:
                proc = subprocess.Popen(
                    [sys.executable, "-m", "tetherdyn", "sweep", CASE, *VARY, "--duration",
                     "7.92 s", "-o", str(out), "--scheduler", c.address], stderr=err_file)
            before: dict[Path, bytes] = {}
            deadline = time.monotonic() + 300
            while time.monotonic() < deadline and proc.poll() is None:
                done = sorted(folder.glob("case-*.nc")) if folder.is_dir() else []
                if done and client.processing().get(victim):
                    before = {f: f.read_bytes() for f in done}
                    c.kill("w1")
                    break
                time.sleep(0.02)
        if not before:
            proc.kill()
            proc.wait()
            pytest.fail("the sweep ended before a worker could be killed mid-sweep: "
                        f"{log.read_text()}")
        assert len(before) < 6
        proc.wait(timeout=300)
        err = log.read_text()
        assert proc.returncode == 0, err
        with xr.open_dataset(out) as ds:
            assert (ds["case_status"].values == "complete").all(), err
            assert (ds["case_n_steps"].values == 121).all()
        for f, data in before.items():
            assert f.read_bytes() == data  # completed before the kill: kept as it was
        assert len(list(folder.glob("case-*.nc"))) == 6
    finally:
        c.stop()
