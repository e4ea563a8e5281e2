"""A case written in US units is reported in US units (issue 24, part 6): the summary of
``tetherdyn run``, its CSV and the figures of ``tetherdyn plot``; ``--units SI`` on the same case
gives SI; the NetCDF file is SI either way.

Reference: the exact definitions of the units, 1 ft = 0.3048 m and 1 lbf = 0.45359237 kg *
9.80665 m/s^2 = 4.4482216152605 N (1 slug = 1 lbf s^2/ft), applied to the SI values of the
NetCDF file.
"""

from __future__ import annotations

import contextlib
import csv
import io
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from tetherdyn.cli.main import main
from tetherdyn.io.netcdf import open_result

CASE = "osu_sphere_test5"  # units: US
FT, LBF = 0.3048, 4.4482216152605  # [m], [N], exact
QUIET = ["--no-progress"]


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """The US case run with its own units (``us``) and with ``--units SI`` (``si``): the
    NetCDF file, the CSV and the summary printed of each."""
    d = tmp_path_factory.mktemp("units")
    out: dict[str, Any] = {}
    for key, extra in (("us", []), ("si", ["--units", "SI"])):
        nc, table = d / f"{key}.nc", d / f"{key}.csv"
        printed = io.StringIO()
        with contextlib.redirect_stdout(printed):
            code = main(["run", CASE, "--duration", "0.66 s", "-o", str(nc), "--csv",
                         str(table), *QUIET, *extra])
        assert code == 0
        out[key] = {"nc": nc, "csv": table, "summary": printed.getvalue()}
    return out


def _row(summary: str, name: str) -> list[str]:
    """The cells of the summary table's row ``name``."""
    for line in summary.splitlines():
        cells = [c.strip() for c in re.split(r"[│┃]", line)[1:-1]]
        if cells and cells[0] == name:
            return cells
    raise AssertionError(f"no row {name!r} in the summary:\n{summary}")


def _csv(path: Path) -> dict[str, np.ndarray]:
    with path.open(newline="") as fh:
        rows = list(csv.reader(fh))
    return {h: np.array([float(r[i]) for r in rows[1:]]) for i, h in enumerate(rows[0])}


@pytest.mark.parametrize(("key", "length", "force"), [("us", "ft", "lbf"), ("si", "m", "N")])
def test_the_summary_is_in_the_case_units_or_the_option(runs, key: str, length: str,
                                                        force: str) -> None:
    ds = open_result(runs[key]["nc"])
    f_len, f_force = (FT, LBF) if key == "us" else (1.0, 1.0)
    s = runs[key]["summary"]
    heave = _row(s, "heave")
    assert heave[1] == length and _row(s, "surge")[1] == length
    assert _row(s, "pitch")[1] == "rad"  # angles are the same in both systems
    # min and max of the converted series are the converted min and max, printed to 4 digits
    assert heave[5] == f"{float(ds['heave'].max()) / f_len:.4g}"
    tension = _row(s, "tether.terminal")
    t_si = ds["tension"].sel(leg="tether", end="terminal")
    assert tension[1] == force and tension[5] == f"{float(t_si.max()) / f_force:.4g}"
    assert tension[4] == f"{float(t_si.min()) / f_force:.4g}"


@pytest.mark.parametrize(("key", "length", "force"), [("us", "ft", "lbf"), ("si", "m", "N")])
def test_the_csv_is_in_the_case_units_or_the_option(runs, key: str, length: str,
                                                    force: str) -> None:
    ds = open_result(runs[key]["nc"])
    assert ds["heave"].attrs["units"] == "m" and ds["tension"].attrs["units"] == "N"  # SI
    f_len, f_force = (FT, LBF) if key == "us" else (1.0, 1.0)
    cols = _csv(runs[key]["csv"])
    # the CSV has 12 significant digits: 1e-11 of the value
    for header, values in ((f"heave ({length})", ds["heave"].values / f_len),
                           (f"position[z] ({length})",
                            ds["position"].sel(component="z").values / f_len),
                           (f"surge_velocity ({length} s-1)",
                            ds["surge_velocity"].values / f_len),
                           (f"tension[tether,terminal] ({force})",
                            ds["tension"].sel(leg="tether", end="terminal").values / f_force),
                           ("pitch (rad)", ds["pitch"].values),
                           ("time (s)", ds["time"].values)):
        np.testing.assert_allclose(cols[header], values, rtol=1e-11, atol=1e-300,
                                   err_msg=header)


def _figures(monkeypatch: pytest.MonkeyPatch, argv: list[str]) -> dict[str, Any]:
    """The figures ``tetherdyn plot`` saves, by file name."""
    from matplotlib.figure import Figure

    saved: dict[str, Any] = {}
    real = Figure.savefig

    def keep(fig: Any, path: Any, *args: Any, **kw: Any) -> None:
        saved[Path(path).name] = fig
        real(fig, path, *args, **kw)

    monkeypatch.setattr(Figure, "savefig", keep)
    assert main(["plot", *argv]) == 0
    return saved


@pytest.mark.parametrize(("option", "length", "force"),
                         [([], "ft", "lbf"), (["--units", "SI"], "m", "N"),
                          (["--units", "us"], "ft", "lbf")])
def test_the_figures_are_in_the_case_units_or_the_option(runs, tmp_path: Path, monkeypatch,
                                                         option: list[str], length: str,
                                                         force: str) -> None:
    nc = runs["us"]["nc"]
    ds = open_result(nc)
    figs = _figures(monkeypatch, [str(nc), "-o", str(tmp_path), *option])
    f_len, f_force = (FT, LBF) if length == "ft" else (1.0, 1.0)
    axes = figs["us_time_histories.png"].axes
    labels = [ax.get_ylabel() for ax in axes]
    assert labels == ["heave [" + length + "]", "surge [" + length + "]", "pitch [deg]",
                      f"tension at terminal (buoy) [{force}]",
                      f"tension at start (anchor) [{force}]"]
    # the plotted values are the SI ones over the factor (one rounding)
    np.testing.assert_allclose(axes[0].lines[0].get_ydata(), ds["heave"].values / f_len,
                               rtol=1e-15, atol=0)
    np.testing.assert_allclose(axes[3].lines[0].get_ydata(),
                               ds["tension"].sel(leg="tether", end="terminal").values
                               / f_force, rtol=1e-15, atol=0)
    shapes = figs["us_line_shapes.png"].axes[0]
    assert shapes.get_xlabel() == f"x [{length}]"
    assert shapes.get_ylabel().startswith(f"z [{length}]")
    z = shapes.lines[0].get_ydata()
    np.testing.assert_allclose(z, ds["shape_position"].isel(shape_time=0, leg=0).values[:, 2]
                               / f_len, rtol=1e-15, atol=0)
    spectra = [ax.get_ylabel() for ax in figs["us_spectra.png"].axes]
    assert spectra[0] == f"S [{length}²/Hz]" and spectra[-1] == f"S [{force}²/Hz]"


@pytest.mark.parametrize("command", [["run", CASE, "--no-progress"], ["plot", "out.nc"]])
def test_an_unknown_unit_system_is_refused(command: list[str], capsys) -> None:
    assert main([*command, "--units", "metric"]) == 2
    err = capsys.readouterr().err
    assert "--units: 'metric': not a unit system; allowed: SI, US" in err


def test_masses_are_in_slug() -> None:
    import xarray as xr

    from tetherdyn.io.result_units import in_units

    ds = xr.Dataset({"m": ("t", np.array([1.0, 14.59390293720637]), {"units": "kg"}),
                     "n": ("t", np.array([1, 2]), {"units": "1"})})
    us = in_units(ds, "US")
    assert us["m"].attrs["units"] == "slug" and ds["m"].attrs["units"] == "kg"
    # 1 slug = 1 lbf s^2 / ft = 4.4482216152605 / 0.3048 kg (one rounding of each division)
    np.testing.assert_allclose(us["m"].values, ds["m"].values / (LBF / FT), rtol=2e-16)
    assert us["n"].equals(ds["n"])
