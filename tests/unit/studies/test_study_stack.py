"""The sweep file (``tetherdyn.studies.stack.SweepWriter``), fed synthetic results with closed
forms (``tests._peers.results_synthetic``): each case's variables land in its slice unchanged,
shorter cases and cases with fewer events are padded, cases not run stay pending, summary
statistics are those of the case's series, and a case whose time axis does not fit the shared
one is recorded as failed, with the reason."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import xarray as xr
from tests._peers.results_synthetic import chunks, layout

from tetherdyn.io.netcdf import ResultWriter, open_result
from tetherdyn.studies.design import Design, parse_vary
from tetherdyn.studies.plan import BaseCase, Coordinate, StudyPlan
from tetherdyn.studies.stack import SweepWriter


def _result(folder: Path, name: str, n_steps: int, dt: float = 0.05) -> xr.Dataset:
    path = folder / f"{name}.nc"
    with ResultWriter(path, layout()) as w:
        for ch in chunks(n_steps, dt=dt):
            w.append(ch)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return open_result(path)


def _plan(windows: set) -> StudyPlan:
    design = Design((parse_vary("a.x=1 m,2 m"), parse_vary("a.y=10,20,30")))
    coords = [Coordinate("a.x", "a.x", [1.0, 2.0], "m"), Coordinate("a.y", "a.y", [10, 20, 30])]
    return StudyPlan(design, BaseCase({}, Path("case.yaml")), [""] * 6, coords, windows)


def test_cases_are_stacked_padded_and_summarized(tmp_path: Path):
    long, short = _result(tmp_path, "long", 120), _result(tmp_path, "short", 40)
    out = tmp_path / "sweep.nc"
    w = SweepWriter(out, _plan({(0.05, 120, 0.5)}))
    assert w.add((0, 0), long, "complete", "done", 121) == "complete"
    assert w.add((1, 2), short, "failed", "stopped", 41) == "failed"
    w.close("failed")
    with xr.open_dataset(out, decode_times=False) as ds:
        ds = ds.load()
    assert ds["a.x"].attrs["units"] == "m" and ds["a.x"].attrs["given"] == '["1 m", "2 m"]'
    assert ds["a.y"].dtype == np.int64 and "units" not in ds["a.y"].attrs
    assert ds.sizes["time"] == long.sizes["time"]
    np.testing.assert_array_equal(ds["time"].values, long["time"].values)
    for name, var in long.data_vars.items():
        got = ds[name].isel({"a.x": 0, "a.y": 0}).values
        if var.dtype.kind in "USO":
            assert (got[tuple(slice(0, n) for n in var.shape)] == var.values).all(), name
        else:
            np.testing.assert_array_equal(got[tuple(slice(0, n) for n in var.shape)],
                                          var.values, err_msg=name)
    heave = ds["heave"].isel({"a.x": 1, "a.y": 2}).values
    n = short.sizes["time"]
    np.testing.assert_array_equal(heave[:n], short["heave"].values)
    assert np.isnan(heave[n:]).all()  # padded past the short case's steps
    assert np.isnan(ds["line_iterations"].isel({"a.x": 1, "a.y": 2}).values[n:]).all()
    assert list(ds["case_status"].values.ravel()) == ["complete", "pending", "pending",
                                                      "pending", "pending", "failed"]
    assert list(ds["case_n_steps"].values.ravel()) == [121, 0, 0, 0, 0, 41]
    s = ds["heave_summary"].isel({"a.x": 0, "a.y": 0})
    x = long["heave"].values
    np.testing.assert_array_equal(s.sel(statistic=["mean", "std", "min", "max"]).values,
                                  [np.mean(x), np.std(x), np.min(x), np.max(x)])
    assert float(s.sel(statistic="significant")) == 4 * np.std(x)
    assert np.isnan(ds["heave_summary"].isel({"a.x": 0, "a.y": 1})).all()
    t = ds["tension_summary"].isel({"a.x": 0, "a.y": 0}).sel(leg="tether", end="terminal")
    assert float(t.sel(statistic="max")) == float(long["tension"].sel(
        leg="tether", end="terminal").max())
    assert ds.attrs["status"] == "failed"
    assert ds.attrs["case_counts"] == '{"complete": 1, "failed": 1, "pending": 4}'


def test_a_case_off_the_shared_time_axis_is_failed(tmp_path: Path):
    w = SweepWriter(tmp_path / "s.nc", _plan({(0.05, 60, 0.5)}))
    w.add((0, 0), _result(tmp_path, "a", 60), "complete", "", 61)
    status = w.add((0, 1), _result(tmp_path, "b", 60, dt=0.04), "complete", "", 61)
    w.close("failed")
    assert status == "failed"
    with xr.open_dataset(tmp_path / "s.nc", decode_times=False) as ds:
        assert "its time coordinate differs" in str(ds["case_message"].values[0, 1])
        assert np.isnan(ds["heave"].values[0, 1]).all()


def test_time_axes_of_their_own_when_the_cases_differ(tmp_path: Path):
    w = SweepWriter(tmp_path / "s.nc", _plan({(0.05, 60, 0.5), (0.04, 60, 0.4)}))
    a, b = _result(tmp_path, "a", 60), _result(tmp_path, "b", 75, dt=0.04)
    w.add((0, 0), a, "complete", "", 61)
    w.add((0, 1), b, "complete", "", 76)
    w.close("complete")
    with xr.open_dataset(tmp_path / "s.nc", decode_times=False) as ds:
        assert "time" not in ds.coords
        assert ds["case_time"].dims == ("a.x", "a.y", "time")
        np.testing.assert_array_equal(ds["case_time"].values[0, 1], b["time"].values)
        n = a.sizes["time"]
        np.testing.assert_array_equal(ds["case_time"].values[0, 0, :n], a["time"].values)
        assert np.isnan(ds["case_time"].values[0, 0, n:]).all()
