"""Side by side with MoorDyn v2: a fully submerged sphere on one tether in current and waves.

The case of ``test_coupled_vs_moordyn.py`` (sphere R 0.5 m, 200 kg, C_A 0.5, C_D 0.6 on one
light taut tether, uniform current 1.2 m/s, depth 60 m), started at rest from tetherdyn's static
equilibrium in the current, in regular Airy waves along +x: H 1 m, T 5 s (kh = 9.7, deep water;
steepness H/L = 0.026, ka = 0.08), ramped up over 5 s. The sphere's centre is 5.4 m down.

tetherdyn: ``simulate_coupled`` (large-angle, RK4 buoy substeps) with the buoy's Morison loads
at its centre. MoorDyn-C v2 (PyPI ``moordyn``): its lumped-mass tether with external wave
kinematics (WaveKin 1) plus its tabulated current, and the sphere integrated by the harness
(``coupled_peers.run_moordyn_waves``) as a 3-DOF Morison body on MoorDyn's COUPLED end point,
because MoorDyn's own free point (and body) takes no fluid-acceleration load in waves (see
``run_moordyn_waves``). The wave kinematics fed to MoorDyn are the closed-form Airy field
(``coupled_peers.airy_kinematics``); tetherdyn uses its own wave module (no stretching).

Compared over the whole 15 s (ramp plus two periods): buoy surge, heave and the tension at the
buoy, each as max |tetherdyn - MoorDyn| / range(MoorDyn). Each code runs at two resolutions,
which must agree, so the comparison is between converged answers.
"""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("moordyn")

from tests._peers.coupled_peers import TETHER, BuoyCase, WaveCase, run_moordyn_waves, run_tetherdyn

DURATION = 15.0  # [s] the 5 s ramp plus two wave periods
OUT_DT = 0.02  # [s] MoorDyn output interval (the coarse tetherdyn step)
CASE = BuoyCase(TETHER, offset=(0.0, 0.0, 0.0))
WAVE = WaveCase(height=1.0, period=5.0, ramp=5.0)


def _errors(test, ref):
    """Max |test - ref| / range(ref) of surge, heave and tension [-]."""
    out = []
    for get in (lambda r: r.position[:, 0], lambda r: r.position[:, 2], lambda r: r.tension):
        y = np.interp(ref.time, test.time, get(test))
        out.append(float(np.max(np.abs(y - get(ref))) / np.ptp(get(ref))))
    return np.array(out)


@pytest.fixture(scope="module")
def runs():
    td_coarse = run_tetherdyn(CASE, 21, 0.02, DURATION, wave=WAVE)
    td_fine = run_tetherdyn(CASE, 41, 0.01, DURATION, wave=WAVE)
    start = np.asarray(td_fine.info["equilibrium"].position)
    # dtM: a tenth of cable_peers.moordyn_stable_dt's rule (2.2 ms at 20 segments), as in
    # test_coupled_vs_moordyn; coupling step (buoy step of the harness) 20 MoorDyn steps
    md_coarse = run_moordyn_waves(CASE, WAVE, start, 20, 2e-4, DURATION, 0.004, OUT_DT)
    md_fine = run_moordyn_waves(CASE, WAVE, start, 40, 1e-4, DURATION, 0.002, OUT_DT)
    return {"td": (td_coarse, td_fine), "md": (md_coarse, md_fine)}


@pytest.mark.peer
def test_waves_drive_the_buoy(runs):
    """The case exercises the waves: the ranges are set by the wave loads, not by noise."""
    md = runs["md"][1]
    # wave orbit at the centre: a e^{kz} = 0.5 e^{-0.87} = 0.21 m; the taut-moored sphere
    # surges more (measured 0.70 m) and its tension swings by ~ 2 rho V (1 + C_A) |du/dt|
    # = 2 * 1025 * 0.524 * 1.5 * 0.33 = 530 N (measured 580 N); these bounds are a factor
    # ~2 below, enough to show that the 5 % comparison below is of the wave response
    assert np.ptp(md.position[:, 0]) > 0.3
    assert np.ptp(md.tension) > 250.0


@pytest.mark.peer
def test_both_codes_converged_in_waves(runs):
    """Halving the segment length and the time steps changes each code by < 0.5 % of the
    ranges (measured: tetherdyn <= 0.006 %, MoorDyn <= 0.007 %), so the side-by-side difference
    below is a difference of converged answers."""
    for name in ("td", "md"):
        coarse, fine = runs[name]
        assert fine.info.get("status", 0) == 0
        err = _errors(coarse, fine)
        # 0.5 %: a tenth of the 5 % side-by-side budget, so discretisation cannot explain it
        assert np.all(err < 0.005), (name, err)


@pytest.mark.peer
def test_buoy_motion_and_tension_in_waves_match_moordyn(runs):
    """Surge, heave and tension at the buoy agree within 5 % of their ranges (issue #5)."""
    td, md = runs["td"][1], runs["md"][1]
    assert not [e for e in td.info["events"] if e.kind not in ("line_damped_step",)]
    err = _errors(td, md)
    # 5 %: the budget for two different discretisations (tetherdyn: continuous line,
    # implicit box scheme, buoy RK4 substeps; MoorDyn: lumped masses, explicit RK4, explicit
    # staggered coupling to the harness's sphere) of the same physics; measured 0.066 %
    # (surge), 0.062 % (heave), 0.033 % (tension)
    assert np.all(err < 0.05), err
