"""Side by side with MoorDyn v2: a fully submerged sphere on one tether in a uniform current.

tetherdyn's coupled large-angle simulation (``simulate_coupled``, started from
``solve_equilibrium``'s pose in the current plus an offset) against MoorDyn-C v2 (PyPI
``moordyn``) with the buoy as a free POINT (mass, volume, CdA, Ca) on the line end and a fixed
anchor. The harness and the coefficient mapping (``CdA = C_D pi R^2``, ``Ca = C_A``) are in
``tests/_peers/coupled_peers.py``. Free decay in current (no waves: see ``coupled_peers``): the
buoy swings 2 m back downstream (drag-dominated creep towards its equilibrium 2.6 m downstream)
while ringing axially (tether spring, period ~1 s).

Compared after a 0.5 s settle period (the start, where both codes' tension jumps from the
static line's value as the buoy is released): buoy surge, heave and tension at the buoy, each
as max |tetherdyn - MoorDyn| / range(MoorDyn). Each code runs at two resolutions, which must
agree with each other, so the comparison is between converged answers.

**Drag case** (the tether with normal drag C_Dn 1.2, ``TETHER_DRAG``): MoorDyn's
initial-condition solve ignores the current (measured: its line comes out straight, tension
1364 N, where tetherdyn's leg starts in its static shape in the current, 1564 N), and a free
point cannot be held while the line settles. So MoorDyn runs the line with the sphere on its
COUPLED end (``run_moordyn_waves`` without waves: the harness integrates the sphere), the sphere
held for 2 s while the line settles in the current (tension then 1557 N), and MoorDyn's drag
coefficient converted to tetherdyn's per-stretched-length convention
(``moordyn_line_in_tetherdyn_convention``).
"""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("moordyn")

from tests._peers.coupled_peers import (
    TETHER,
    TETHER_DRAG,
    BuoyCase,
    moordyn_line_in_tetherdyn_convention,
    run_moordyn,
    run_moordyn_waves,
    run_tetherdyn,
)

DURATION = 10.0  # [s] about 2.5 creep time constants and 10 axial periods
SETTLE = 0.5  # [s]
OUT_DT = 0.02  # [s] MoorDyn output interval (the coarse tetherdyn step)


def _errors(test, ref):
    """Max |test - ref| / range(ref) of surge, heave and tension after SETTLE [-]."""
    m = ref.time >= SETTLE - 1e-9
    out = []
    for get in (lambda r: r.position[:, 0], lambda r: r.position[:, 2], lambda r: r.tension):
        y = np.interp(ref.time[m], test.time, get(test))
        out.append(float(np.max(np.abs(y - get(ref)[m])) / np.ptp(get(ref)[m])))
    return np.array(out)


@pytest.fixture(scope="module")
def runs():
    case = BuoyCase(TETHER)
    td_coarse = run_tetherdyn(case, 21, 0.02, DURATION)
    td_fine = run_tetherdyn(case, 41, 0.01, DURATION)
    start = td_fine.info["equilibrium"].position + np.asarray(case.offset)
    # dtM: a tenth of the period of the line's highest axial node mode (cable_peers'
    # moordyn_stable_dt rule: 2.2 ms at 20 segments)
    md_coarse = run_moordyn(case, start, 20, 2e-4, DURATION, OUT_DT)
    md_fine = run_moordyn(case, start, 40, 1e-4, DURATION, OUT_DT)
    return {"td": (td_coarse, td_fine), "md": (md_coarse, md_fine)}


@pytest.mark.peer
def test_both_codes_converged(runs):
    """Halving the segment length and the time step changes each code by < 0.5 % of the
    ranges (measured: tetherdyn <= 0.17 %, MoorDyn <= 0.02 %), so the side-by-side difference below
    is a difference of converged answers."""
    for name in ("td", "md"):
        coarse, fine = runs[name]
        assert fine.info.get("status", 0) == 0
        err = _errors(coarse, fine)
        # 0.5 %: a tenth of the 5 % side-by-side budget, so discretisation cannot explain it
        assert np.all(err < 0.005), (name, err)


@pytest.mark.peer
def test_buoy_motion_and_tension_match_moordyn(runs):
    """Surge, heave and tension at the buoy agree within 5 % of their ranges (issue #5)."""
    td, md = runs["td"][1], runs["md"][1]
    assert not [e for e in td.info["events"] if e.kind not in ("line_damped_step",)]
    err = _errors(td, md)
    # 5 %: the budget for two different discretisations (tetherdyn: continuous
    # line, implicit box scheme, buoy RK4 substeps; MoorDyn: lumped masses, explicit RK4) of
    # the same physics; measured 0.003 % (surge), 0.06 % (heave), 0.16 % (tension)
    assert np.all(err < 0.05), err


HOLD = 2.0  # [s] MoorDyn's line settles in the current (transverse drag decay rate ~80 1/s)


@pytest.fixture(scope="module")
def drag_runs():
    case = BuoyCase(TETHER_DRAG)
    td_coarse = run_tetherdyn(case, 21, 0.02, DURATION)
    td_fine = run_tetherdyn(case, 41, 0.01, DURATION)
    start = td_fine.info["equilibrium"].position + np.asarray(case.offset)
    md_case = moordyn_line_in_tetherdyn_convention(case)
    # dtM as above; coupling step (the harness's sphere step) 20 MoorDyn steps
    md_coarse = run_moordyn_waves(md_case, None, start, 20, 2e-4, DURATION, 0.004, OUT_DT,
                                  hold=HOLD)
    md_fine = run_moordyn_waves(md_case, None, start, 40, 1e-4, DURATION, 0.002, OUT_DT,
                                hold=HOLD)
    return {"td": (td_coarse, td_fine), "md": (md_coarse, md_fine)}


@pytest.mark.peer
def test_both_codes_converged_with_tether_drag(drag_runs):
    """As above with tether drag (measured: tetherdyn <= 0.02 %, MoorDyn <= 0.4 %, its tension
    at 20 segments)."""
    for name in ("td", "md"):
        coarse, fine = drag_runs[name]
        assert fine.info.get("status", 0) == 0
        err = _errors(coarse, fine)
        # 0.5 %: half the 1 % side-by-side budget below, so discretisation cannot explain it
        assert np.all(err < 0.005), (name, err)


@pytest.mark.peer
def test_motion_and_tension_with_tether_drag_match_moordyn(drag_runs):
    """With tether drag, surge, heave and tension agree within 1 % of their ranges."""
    td, md = drag_runs["td"][1], drag_runs["md"][1]
    assert not [e for e in td.info["events"] if e.kind not in ("line_damped_step",)]
    err = _errors(td, md)
    # 1 % (tighter than the 5 %): measured 0.26 % (surge), 0.18 % (heave), 0.28 %
    # (tension) once the two codes start from the same line shape and use the same drag
    # convention; the margin covers MoorDyn's own 0.4 % change from 20 to 40 segments and the
    # conversion being exact only at the static tension
    assert np.all(err < 0.01), err
