"""``tetherdyn calibrate`` on a real Dask cluster (a ``dask scheduler`` and two ``dask worker``
processes on loopback, issue 28): a coefficient is recovered from a synthetic "measured" record
made by tetherdyn with a known value and noise, within the confidence interval it reports; a
coefficient the targets do not show is refused by name.

The record: ``osu_sphere_test5`` run for 60 steps (3.96 s, the start of its 30 s wave ramp, so
the motions are small and the fit close to linear) with C_A26 = -0.4 instead of the file's
-0.5, its pitch and heave with white noise of 5 % of their standard deviation, written in
degrees and feet (the fit reads the units from the header).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import tetherdyn
from tetherdyn.cli.main import main
from tetherdyn.io.case import example_path
from tetherdyn.studies.objective import NotIdentifiableError

pytest.importorskip("distributed")

CASE = "osu_sphere_test5"
TRUE_C_A26 = -0.4
NOISE = 0.05  # of each series' standard deviation
DURATION = 3.96


@pytest.fixture(scope="module")
def measured(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("record")
    text = example_path(CASE).read_text()
    assert "C_A26: -0.5 " in text
    truth = folder / "truth.yaml"
    truth.write_text(text.replace("C_A26: -0.5 ", f"C_A26: {TRUE_C_A26} "))
    ds = tetherdyn.run(tetherdyn.load_case(truth), duration=DURATION).dataset
    rng = np.random.default_rng(28)
    cols = {"time (s)": ds["time"].values}
    for name, unit, scale in (("pitch", "deg", 180.0 / np.pi), ("heave", "ft", 1 / 0.3048)):
        x = ds[name].values
        cols[f"{name} ({unit})"] = (x + NOISE * x.std() * rng.standard_normal(x.size)) * scale
    path = folder / "measured.csv"
    rows = [",".join(cols)] + [",".join(f"{c[i]:.12g}" for c in cols.values())
                               for i in range(ds.sizes["time"])]
    path.write_text("\n".join(rows) + "\n")
    return path


def test_recovers_a_known_coefficient_within_its_interval(loopback_dask, measured: Path,
                                                           tmp_path: Path, capsys):
    out = tmp_path / "fit.nc"
    code = main(["calibrate", CASE, "--measured", str(measured),
                 "--fit", "buoy.added_mass.C_A26=-0.6:0", "--window", "1:3.96",
                 "--target", "pitch", "-o", str(out), "--scheduler", loopback_dask.address])
    captured = capsys.readouterr()
    assert code == 0, captured.err
    assert "fitted values" in captured.out
    with xr.open_dataset(out) as ds:
        value = float(ds["value"].sel(parameter="buoy.added_mass.C_A26"))
        lo, hi = float(ds["ci_lower"][0]), float(ds["ci_upper"][0])
        nrms = float(ds["normalized_rms_residual"].sel(target="pitch"))
        assert float(ds["initial"][0]) == -0.5  # the case file's value
        assert ds.attrs["n_runs"] == 2 * ds.attrs["n_evaluations"]  # point + neighbour
    # the criterion: the known value lies in the 95 % interval the fit reports
    assert lo <= TRUE_C_A26 <= hi, (value, lo, hi)
    # and the interval is tight: with 5 % noise on 45 samples and pitch moving by about 4.7
    # of its std per unit of C_A26, the standard error is 0.05 / (4.7 sqrt(45)) = 0.0016, a
    # 95 % half-width of 0.0032; 0.01 leaves a factor 3
    assert hi - lo < 2 * 0.01
    # the residual left is the noise: 5 % of the std (45 samples: +-11 % on the RMS)
    assert 0.8 * NOISE < nrms < 1.2 * NOISE
    assert (tmp_path / "fit.png").stat().st_size > 10_000


def test_a_coefficient_the_targets_do_not_show_is_refused(loopback_dask, measured: Path,
                                                          tmp_path: Path, capsys):
    # the tangential added mass of the 4 mm tether does not show in the buoy's motions
    with pytest.raises(NotIdentifiableError,
                       match=r"line_types.rubber_tube.cat: not identifiable from these targets"):
        tetherdyn.calibrate(CASE, measured, ["line_types.rubber_tube.cat=0:1"],
                            targets=["heave", "pitch"], window=(1.0, DURATION),
                            scheduler=loopback_dask.address)
    out = tmp_path / "fit.nc"
    code = main(["calibrate", CASE, "--measured", str(measured),
                 "--fit", "line_types.rubber_tube.cat=0:1", "--target", "heave,pitch",
                 "-o", str(out), "--scheduler", loopback_dask.address])
    assert code == 1
    assert "not identifiable" in capsys.readouterr().err
    assert not out.exists()


def test_bad_input_is_exit_2_before_any_run(measured: Path, tmp_path: Path, capsys):
    base = ["calibrate", CASE, "--measured", str(measured), "-o", str(tmp_path / "f.nc")]
    for extra, expected in (
            (["--fit", "buoy.added_mas.C_A26=-1:0"], "buoy.added_mas: unknown key"),
            (["--fit", "buoy.added_mass.C_A26=0:-1"], "the lower bound must be below"),
            (["--fit", "buoy.added_mass.C_A26=-1:0", "--target", "pich"],
             "'pich': not a time series of a result; did you mean 'pitch'?"),
            (["--fit", "buoy.added_mass.C_A26=-1:0", "--target", "tension"],
             "no column 'tension[tether,terminal]'"),
            (["--fit", "buoy.added_mass.C_A26=-1:0", "--target", "pitch", "--window", "5:9"],
             "0 samples")):
        assert main([*base, *extra]) == 2
        assert expected in capsys.readouterr().err
