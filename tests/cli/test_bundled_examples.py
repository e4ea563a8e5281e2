"""Every bundled example case: listed by ``tetherdyn example list``, written by ``tetherdyn
example NAME DIR`` byte for byte, accepted by ``tetherdyn check``; the coupled examples added for
issue 5 run a few seconds with every step converged; and the thesis's chapter-5 two-leg mooring
shows the symmetry the thesis reports (section 5.3): waves at 0 degrees (across the legs' plane)
load both legs alike."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tetherdyn.cli.main import main
from tetherdyn.io.case import example_path
from tetherdyn.io.netcdf import open_result

FT = 0.3048  # m per ft (exact)
EXAMPLES_DIR = Path(example_path("osu_sphere_test5")).parent
# the reference list: the examples issue 5 asks for (thesis chapters 4 and 5, and the SI ones)
BUNDLED = sorted([
    "chain_catenary", "north_sea_jonswap_current", "record_example",
    "osu_sphere_test5", "osu_sphere_test65_irregular", "osu_spar_test44",
    "osu_spar_test48_irregular", "osu_disc_test59",
    "two_leg_disc_0deg", "two_leg_disc_45deg", "two_leg_disc_90deg",
    "three_leg_buoy_jonswap_current",
    # the rest of the thesis's regular tests (issue 26), and the variants with the added-mass
    # coefficients of the thesis's first runs (table 4.2, or computed for the sphere)
    "osu_disc_test60", "osu_disc_test61", "osu_sphere_test6", "osu_sphere_test70",
    "osu_spar_test45", "osu_spar_test50",
    "osu_disc_test60_table42", "osu_disc_test61_table42", "osu_sphere_test5_computed",
    "osu_sphere_test6_computed", "osu_spar_test44_table42", "osu_spar_test50_table42",
])

# the coupled cases added for issue 5, and the simulated time of their short runs [s]
# (a few wave periods' worth of ramp-up; short enough to keep this file near a minute warm)
NEW_COUPLED = {
    "osu_spar_test48_irregular": "2 s",
    "two_leg_disc_0deg": "8 s",
    "two_leg_disc_45deg": "8 s",
    "two_leg_disc_90deg": "8 s",
    "three_leg_buoy_jonswap_current": "4 s",
    # issue 26's new tests, one per buoy: 30 steps of 0.066 s (their full 99 s runs, every step
    # converged, are in docs/validation/thesis-cases.md)
    "osu_disc_test61": "1.98 s",
    "osu_sphere_test70": "1.98 s",
    "osu_spar_test50": "1.98 s",
}

# The full 100 s of the 45- and 90-degree chapter-5 cases, every step converged and no failed
# line solve, are slow tests in tests/verification/coupling/test_thesis_examples.py. Known
# problem (docs/examples.md, CHANGELOG): the three-leg case has failed leg solves (quasi-static
# restarts) from about 20 s; its run here stops at 4 s.


def test_every_example_is_shipped_and_listed(capsys) -> None:
    # shipped: a YAML file in the package data (pyproject.toml: examples/*.yaml)
    assert set(BUNDLED) <= {p.stem for p in EXAMPLES_DIR.glob("*.yaml")}
    assert main(["example", "list"]) == 0
    listed = {line.split()[0] for line in capsys.readouterr().out.splitlines() if line.strip()}
    assert set(BUNDLED) <= listed


@pytest.mark.parametrize("name", BUNDLED)
def test_example_is_written_and_passes_check(name: str, tmp_path: Path, capsys) -> None:
    assert main(["example", name, str(tmp_path)]) == 0
    written = tmp_path / f"{name}.yaml"
    assert written.read_bytes() == (EXAMPLES_DIR / f"{name}.yaml").read_bytes()
    if name == "record_example":  # its elevation record travels with it
        csv = "record_example.csv"
        assert (tmp_path / csv).read_bytes() == (EXAMPLES_DIR / csv).read_bytes()
    capsys.readouterr()
    assert main(["check", str(written)]) == 0
    assert "OK" in capsys.readouterr().out


def _run(name: str, tmp_path: Path):
    out = tmp_path / f"{name}.nc"
    code = main(["run", name, "-o", str(out), "--duration", NEW_COUPLED[name], "--no-progress",
                 "--no-summary"])
    assert code == 0
    return open_result(out)


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> dict:
    tmp = tmp_path_factory.mktemp("bundled_runs")
    return {name: _run(name, tmp) for name in NEW_COUPLED}


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(NEW_COUPLED))
def test_new_coupled_example_runs_without_failed_steps(name: str, runs: dict) -> None:
    ds = runs[name]
    assert ds.attrs["status"] == "complete"
    # solver health: every buoy-line iteration converged and every line solve converged
    assert int(ds["not_converged"].sum()) == 0
    assert int((ds["line_status"] != 0).sum()) == 0
    kinds = [str(k) for k in np.atleast_1d(ds["event_kind"].values)] if "event_kind" in ds else []
    assert not [k for k in kinds if k not in ("line_damped_step", "slack_start", "slack_end")]
    for var in ("position", "quaternion", "tension"):
        assert np.isfinite(ds[var].values).all(), var


@pytest.mark.slow
def test_two_leg_0deg_legs_are_mirror_images(runs: dict) -> None:
    ds = runs["two_leg_disc_0deg"]
    t = ds["tension_vector"].sel(end="terminal").values          # (time, leg, component)
    legs = list(ds["leg"].values)
    t1, t2 = t[:, legs.index("leg_1")], t[:, legs.index("leg_2")]
    scale = float(np.max(np.abs(t)))
    # mirror y -> -y maps leg_1 onto leg_2 exactly (closed-form property of the symmetric layout
    # under waves travelling in the mirror plane; thesis 5.3: "both mooring tether show
    # identical responses"). Numerically the mirror holds to the solver tolerance, not to
    # round-off: each leg's Newton iteration and the buoy-line iteration stop at the case's
    # tolerance 1e-3, but the two legs' solves are mirror images operation by operation, so
    # their errors are too, up to round-off (measured over 40 s: 3e-9 N of 5e3 N). 1e-7 of the
    # largest tension leaves room for round-off growth and still fails for any physical
    # asymmetry (the 45-degree legs differ by more than 1e-2, below)
    np.testing.assert_allclose(t1, t2 * np.array([1.0, -1.0, 1.0]), rtol=0.0, atol=1e-7 * scale)
    # and the buoy neither rolls nor yaws (measured 1e-13 rad); it pitches
    assert float(np.max(np.abs(ds["roll"].values))) < 1e-9
    assert float(np.max(np.abs(ds["yaw"].values))) < 1e-9
    assert float(np.max(np.abs(ds["pitch"].values))) > 1e-3
    # the waves did load the legs (the comparison is not trivial)
    assert float(np.ptp(ds["tension"].sel(end="terminal").values[:, 0])) > 1e-2 * scale


@pytest.mark.slow
def test_two_leg_90deg_moves_only_in_the_legs_plane(runs: dict) -> None:
    # waves along +y, in the legs' plane: the layout is symmetric under x -> -x, so the buoy
    # neither pitches (about y) nor yaws (thesis 5.3, figures 5.7-5.11); it rolls in the plane.
    # 1e-9 rad: round-off carried through the buoy's moment balance (measured 0 over 40 s)
    ds = runs["two_leg_disc_90deg"]
    assert float(np.max(np.abs(ds["pitch"].values))) < 1e-9
    assert float(np.max(np.abs(ds["yaw"].values))) < 1e-9
    assert float(np.max(np.abs(ds["roll"].values))) > 1e-3


@pytest.mark.slow
def test_two_leg_45deg_rolls_and_yaws(runs: dict) -> None:
    # oblique waves break both mirrors: all six modes, with roll and yaw (thesis 5.3, figures
    # 5.12-5.16). Qualitative like the thesis's statement: a roll and a yaw far above
    # round-off (1e-9 rad in the mirror cases; measured 0.25x and 0.31x the pitch at 8 s), and
    # the legs' tensions differ (measured by 1.0 % of the largest component; 0 in the mirror
    # case). With the tangent interpolation these were 0.55x and ~10 %, inflated by the
    # growing step-to-step alternation of that run (docs/theory/coupling.md).
    ds = runs["two_leg_disc_45deg"]
    pitch = float(np.max(np.abs(ds["pitch"].values)))
    assert pitch > 1e-3
    assert float(np.max(np.abs(ds["roll"].values))) > 0.1 * pitch
    assert float(np.max(np.abs(ds["yaw"].values))) > 0.1 * pitch
    t = ds["tension_vector"].sel(end="terminal").values
    legs = list(ds["leg"].values)
    d = t[:, legs.index("leg_1")] - t[:, legs.index("leg_2")] * np.array([1.0, -1.0, 1.0])
    assert float(np.max(np.abs(d))) > 2e-3 * float(np.max(np.abs(t)))
