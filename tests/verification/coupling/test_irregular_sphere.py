"""The bundled irregular sphere case (OSU test 65) in its full sea: every step converged and
the pitch bounded by what drives it.

Physical argument for the bound. The example's sphere has its centre of gravity at its centre
(MODEL.md section 6; the case file). Every pressure force on a sphere is normal to its surface,
so hydrostatics, Froude-Krylov and added-mass loads have no moment about G (the case's
C_A26 = C_A66 = 0 say the same for the added mass), and neither does pressure drag. What is
left is the tether, pulling at the keel one radius R below G: its moment R T sin(phi - theta)
turns the sphere's axis towards the tether's line, so the pitch theta follows the tether's
inclination phi at the keel through the pitch-on-tether oscillator of natural frequency
sqrt(R T (1 + R/L) / I) / 2 pi = 1.13 Hz (T = 6.79 lbf, L = 9.7 ft, I = 0.08 slug ft^2). The
case's sea ends at f_max = 1 Hz; the quasi-static amplification 1/(1 - (f/1.13)^2) is 1.2 at
the spectral peak (0.5 Hz) and 2 at 0.8 Hz, so the pitch stays within 3 times the largest
tether inclination, plus 2 degrees for what the strip model leaves over (its strip drag
has a spurious lever arm about the centre; its wave pressure moment about the centre is small
but not zero, see the report of issue 5). Before the fixes the pitch reached 33 degrees by
t = 15 s in waves under 0.3 ft, with the tether within 6 degrees of vertical (ratio 5.3).

The run is the bundled case with its 30 s ramp shortened (the case's own sea at full height
from t = 3 s) and 8 s simulated (marked slow: 153 s wall measured, compile included). With the
thesis's tuned C_A26 = -0.5, C_A66 = 0.044 and the full 5/Tp spectrum, the same run reached
28 degrees of pitch by t = 5 s (tether within 5 degrees) and a non-finite state at t = 9.3 s.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from tetherdyn.cli.main import main
from tetherdyn.io.case import example_path
from tetherdyn.io.netcdf import open_result

DURATION = "8 s"


@pytest.mark.slow
def test_irregular_sphere_converges_and_pitch_follows_tether(tmp_path: Path) -> None:
    text = example_path("osu_sphere_test65_irregular").read_text()
    # the case's premises of the bound: no rotational added mass given (closed-form zeros)
    assert "ramp: 30 s" in text and not re.search(r"^\s*C_A(26|66)\s*:", text, re.M)
    case = tmp_path / "sphere65.yaml"
    case.write_text(text.replace("ramp: 30 s", "ramp: 3 s"))
    out = tmp_path / "sphere65.nc"
    code = main(["run", str(case), "-o", str(out), "--duration", DURATION, "--no-progress",
                 "--no-summary"])
    assert code == 0
    ds = open_result(out)
    assert ds.attrs["status"] == "complete"
    # the buoy-line iteration converged on every step, every line solve succeeded (issue 5)
    assert int(ds["not_converged"].sum()) == 0
    assert int((ds["line_status"] != 0).sum()) == 0
    pitch = np.degrees(np.abs(ds["pitch"].values))
    tv = ds["tension_vector"].sel(end="terminal").isel(leg=0).values
    phi = np.degrees(np.arctan2(np.hypot(tv[:, 0], tv[:, 1]), np.abs(tv[:, 2])))
    eta = ds["wave_elevation"].values
    # the sea is on: a Hs = 1 ft (0.305 m) sea reaches crests of at least Hs/4 in 5 s at full height
    assert np.abs(eta).max() > 0.25 * 0.3048
    # the bound of the module docstring
    assert pitch.max() < 3.0 * phi.max() + 2.0, (pitch.max(), phi.max())
