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
