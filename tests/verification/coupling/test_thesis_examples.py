"""The bundled OSU spar (test 44) and disc (test 59) examples: a short piece of each, run with
both coupled formulations (thesis 4.4, 4.6), stays converged and finite, and starts from the
Archimedes balance of the floating cylinder (buoyancy = weight + tether pull)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from tetherdyn.cli.main import main
from tetherdyn.io.case import example_path
from tetherdyn.io.netcdf import open_result

FT = 0.3048            # m per ft (exact)
SLUG = 14.59390294     # kg per slug
RHO = 1.99 * SLUG / FT**3   # the cases' water density [kg/m^3]
G = 32.2 * FT               # the cases' gravity [m/s^2]

# name: (diameter [ft], mass [slug], height of G above the keel [ft]), from the case files
CASES = {
    "osu_spar_test44": (6.35 / 12.0, 1.407, 1.5),
    "osu_disc_test59": (22.0 / 12.0, 0.644, 0.25),
}


def _run(name: str, formulation: str, tmp_path: Path) -> Path:
    text = example_path(name).read_text()
    assert "formulation: large_angle" in text
    case = tmp_path / f"{name}_{formulation}.yaml"
    case.write_text(text.replace("formulation: large_angle", f"formulation: {formulation}"))
    out = tmp_path / f"{name}_{formulation}.nc"
    code = main(["run", str(case), "-o", str(out), "--duration", "10 s", "--no-progress",
                 "--no-summary"])
    assert code == 0
    return out


@pytest.mark.parametrize("formulation", ["large_angle", "small_angle"])
@pytest.mark.parametrize("name", sorted(CASES))
def test_thesis_example_short_run(name: str, formulation: str, tmp_path: Path) -> None:
    ds = open_result(_run(name, formulation, tmp_path))
    assert ds.attrs["status"] == "complete"
    # every step's buoy-line iteration converged and no line solve failed (solver health)
    assert int(ds["not_converged"].sum()) == 0
    assert int((ds["line_status"] != 0).sum()) == 0
    for var in ("surge", "heave", "pitch", "tension", "position"):
        assert np.isfinite(ds[var].values).all(), var
    # t = 0 is the static state: the vertical cylinder's buoyancy rho g (pi D^2/4) draft equals
    # its weight plus the tether's pull at the keel (Archimedes; the waves ramp up from zero)
    d, m, kg = CASES[name]
    area = math.pi * (d * FT) ** 2 / 4.0
    draft = kg * FT - float(ds["position"].isel(time=0).sel(component="z"))
    pull = float(ds["tension"].isel(time=0, leg=0).sel(end="terminal"))
    buoyancy = RHO * G * area * draft
    # 1e-8 relative: the static equilibrium is solved to a 1e-10 residual (solver.statics);
    # the balance is exact for the upright cylinder (no inclined-waterplane terms at rest)
    assert buoyancy == pytest.approx(m * SLUG * G + pull, rel=1e-8)


def _wave_slope(height_ft: float, period: float, depth_ft: float) -> float:
    """Linear-wave maximum slope k H / 2 from the dispersion relation w^2 = g k tanh(k h)."""
    from scipy.optimize import brentq

    w = 2.0 * math.pi / period
    k = brentq(lambda k: G * k * math.tanh(k * depth_ft * FT) - w * w, 1e-6, 10.0)
    return k * height_ft * FT / 2.0


def _full_thesis_run(name: str, tmp_path: Path):
    """The shipped chapter-5 case ``name`` over the thesis's full 100 s (200 steps); every
    step converged and no failed line solve."""
    out = tmp_path / f"{name}.nc"
    code = main(["run", str(example_path(name)), "-o", str(out), "--no-progress",
                 "--no-summary"])
    assert code == 0
    ds = open_result(out)
    assert ds.attrs["status"] == "complete" and float(ds["time"][-1]) == pytest.approx(100.0)
    assert int(ds["not_converged"].sum()) == 0
    assert int((ds["line_status"] != 0).sum()) == 0
    return ds


@pytest.mark.slow
def test_chapter5_oblique_waves_full_thesis_run(tmp_path: Path) -> None:
    # The shipped 45-degree two-leg case over 100 s. Its legs are heavier than the disc; with
    # the tangent interpolation this run had 46 failed line solves and the roll reached
    # 0.59 rad, the yaw 1.2 rad (docs/examples.md). With the consistent profile (default) every
    # step must converge with no failed line solve.
    ds = _full_thesis_run("two_leg_disc_45deg", tmp_path)
    # The disc (8 ft, 1/41 of the 330 ft wave length) pitches and rolls well below resonance
    # (natural period ~1.2 s against the wave's 8 s), so it follows the wave slope k H / 2 =
    # 0.038 rad quasi-statically, with the legs' moments on top: 1.5 k H / 2 bounds that
    # (measured roll 0.021, pitch 0.031 rad) and is 15 times below the tangent run's roll.
    # Yaw has no wave moment on an axisymmetric hull; it comes only from the legs' unequal
    # pulls (measured 0.015 rad), bounded by the same figure.
    slope = _wave_slope(4.0, 8.0, 100.0)
    for var in ("roll", "pitch", "yaw"):
        assert float(np.abs(ds[var]).max()) < 1.5 * slope, var


@pytest.mark.slow
def test_chapter5_waves_in_the_legs_plane_full_thesis_run(tmp_path: Path) -> None:
    # The shipped 90-degree case over 100 s: waves along +y, in the legs' plane, where the
    # touchdown of the down-wave leg moves most. With a linear seabed-damping ramp instead of
    # the smooth step (cable.rhs.damping_ramp) leg 2 had 6 failed solves here (5 quasi-static
    # restarts from 26.5 s) and the fairlead tensions then alternated step to step by ~1000 N
    # (docs/examples.md).
    ds = _full_thesis_run("two_leg_disc_90deg", tmp_path)
    # The disc rotates in the legs' plane (about x: "roll") and follows the wave slope k H / 2
    # quasi-statically, as at 45 degrees (measured 0.028 rad); bound 1.5 k H / 2.
    slope = _wave_slope(4.0, 8.0, 100.0)
    assert float(np.abs(ds["roll"]).max()) < 1.5 * slope
    # Mirror symmetry x -> -x of hull, legs and wave: no pitch or yaw. The bound is round-off
    # accumulated over 200 steps (measured ~1e-16 rad), far below any physical response.
    for var in ("pitch", "yaw"):
        assert float(np.abs(ds[var]).max()) < 1e-9, var
    # No step-to-step alternation. A sinusoid at the 8 s wave period, sampled at dt 0.5 s, has
    # second differences of (omega dt)^2 = 0.15 times its amplitude, 0.08 times its range; the
    # tension's response has higher harmonics (measured 0.18 and 0.15 of the range with the
    # tolerance at 1e-6). At the case's tolerance, 1e-3, the tensions also carry the Newton's
    # stopping error, which depends on the Newton's path: two paths that part at 35 s (with and
    # without the predicted stage slopes of cable.shooting.shoot_segment; both runs converged at
    # every step) end 0.6 % and 4.2 % of the range from the 1e-6 run, and the second differences
    # of such an error reach 4 times it (0.17). So the bound is 0.4 of the range. The alternation
    # with the linear ramp had second differences of 1.1 and 1.5 times the range.
    ten = ds["tension"].sel(end="terminal").values[100:]  # t >= 50 s, full wave height
    d2 = np.abs(np.diff(ten, n=2, axis=0)).max(axis=0)
    rng = ten.max(axis=0) - ten.min(axis=0)
    assert np.all(d2 < 0.4 * rng), (d2, rng)
