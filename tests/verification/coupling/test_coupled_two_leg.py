"""Two-leg, two-point symmetric mooring (after thesis chapter 5, figures 5.2-5.16).

Legs in the y-z plane, mirror images under y -> -y. Waves travelling along x (the mirror plane)
load both legs alike: the thesis reports identical responses of both tethers. The mirror maps
every operation of one leg's solve onto the other's with exact sign flips, so the tensions must
agree to round-off. Waves at 45 degrees break the mirror: the legs see different phases and the
buoy rolls and yaws (thesis figures 5.12-5.16), while at 0 degrees roll and yaw stay zero.
"""

import math

import numpy as np
import pytest
from tests._peers.coupling_cases import failures, two_leg_disc

from tetherdyn.coupling import CoupledOptions, simulate_coupled
from tetherdyn.statics import solve_equilibrium


def _run(heading, tol=1e-3, duration=4.0):
    s = two_leg_disc(heading=heading, height=0.4, ramp=3.0)
    eq = solve_equilibrium(s)
    assert eq.converged
    run = simulate_coupled(s, 0.2, duration, initial=eq,
                           options=CoupledOptions(substeps=20, shape_interval=1.0, tol=tol))
    assert run.success and run.n_unconverged == 0 and not failures(run), run.message
    return run


@pytest.fixture(scope="module")
def runs():
    # 45 degrees over two wave periods (12 s). With the tangent interpolation one step missed
    # coupling convergence at 7.4 s (measured); with the consistent profile every step
    # converges (docs/theory/coupling.md)
    return _run(0.0, tol=1e-7), _run(math.pi / 4, duration=12.0)


def test_waves_along_symmetry_plane_identical_legs(runs):
    run = runs[0]
    mirror = run.tension[:, 1] * np.array([1.0, -1.0, 1.0])
    scale = np.max(np.abs(run.tension))
    # the solves are mirror images except for round-off in their arithmetic; with the Newton
    # and coupling tolerances at 1e-7 each leg is solved to ~1e-7 of its tension (measured
    # mirror error 9e-8 of the largest tension): 5e-7 allows both legs' iteration errors and
    # their growth over 20 steps. (At tol 1e-9 one leg takes the documented alpha = 1 retry
    # at t = 4 s and the other does not, which breaks the mirror at the 1e-7 level.)
    np.testing.assert_allclose(run.tension[:, 0], mirror, rtol=0, atol=5e-7 * scale)
    # no roll, no yaw: 1e-7 rad, the same tolerance carried through the buoy's moment balance
    assert np.max(np.abs(run.rotation_vector[:, [0, 2]])) < 1e-7
    # the waves did load the legs (the comparison is not trivial)
    assert np.ptp(np.linalg.norm(run.tension[:, 0, 1], axis=1)) > 0.01 * scale


def test_oblique_waves_excite_roll_and_yaw(runs):
    run0, run45 = runs
    pitch = np.max(np.abs(run45.rotation_vector[:, 1]))
    roll = np.max(np.abs(run45.rotation_vector[:, 0]))
    yaw = np.max(np.abs(run45.rotation_vector[:, 2]))
    # qualitative (thesis 5.3): roll of the order of pitch (waves at 45 degrees load both axes
    # alike), a yaw well above round-off; the legs' tensions differ
    assert roll > 0.3 * pitch and pitch > 1e-3
    assert yaw > 1e-6
    d = np.max(np.abs(run45.tension[:, 0] - run45.tension[:, 1] * [1.0, -1.0, 1.0]))
    assert d > 1e-3 * np.max(np.abs(run45.tension))
