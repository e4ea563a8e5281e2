"""The time-step error estimate of a coupled run (tetherdyn.coupling.error_estimate) against the
true error of a run whose exact motion is known in closed form: the undamped heave of the
submerged sphere on its elastic tether, z(t) = z_eq + a cos(2 pi t / T) with T from the axial
end-mass frequency equation (validation-refs 2d)."""

import math

import numpy as np
import pytest
from tests._peers.coupling_cases import submerged_sphere
from tests.verification.coupling.test_coupled_free_decay import heave_period

from tetherdyn.coupling import CoupledOptions, simulate_coupled
from tetherdyn.coupling.error_estimate import estimate_error
from tetherdyn.statics import solve_equilibrium

A = 0.01  # heave offset [m]


@pytest.mark.parametrize("dt", [0.05, 0.025])
def test_pair_difference_bounds_the_true_error(dt):
    s = submerged_sphere()
    eq = solve_equilibrium(s)
    y0 = eq.buoy_state.copy()
    y0[2] += A
    opt = CoupledOptions(substeps=20, shape_interval=1.0, force_interpolation="linear")
    fine = simulate_coupled(s, dt, 5.0, opt, initial=y0)
    est = estimate_error(simulate_coupled, fine, s, dt, opt, initial=y0)
    exact = eq.buoy_state[2] + A * np.cos(2 * math.pi * fine.time / heave_period(s))
    true = float(np.max(np.abs(fine.position[:, 2] - exact)))
    # A second-order pair differs by about 3 times the fine run's error (Richardson:
    # (2^2 - 1) e); measured 2.25, 2.75, 3.05, 3.02 at dt 0.1, 0.05, 0.025, 0.0125 s (the
    # tether's axial discretization, which the pair cannot see, is negligible here). So the
    # difference must hold the true error twice over, and not overstate it by more than 4.
    assert 2.0 * true <= est.position <= 4.0 * true, (est.position, true)
    # halving dt divides the estimate by about 4 (second order; 3.2-4.8 allows the shared
    # spatial part and the phase error's growth over the 5 s)
    if dt == 0.025:
        coarse = simulate_coupled(s, 0.05, 5.0, opt, initial=y0)
        est2 = estimate_error(simulate_coupled, coarse, s, 0.05, opt, initial=y0)
        assert 3.2 <= est2.position / est.position <= 4.8
    assert est.coarse_step == pytest.approx(2 * dt) and est.compared_until == pytest.approx(5.0)
    assert est.tension > 0.0 and 0.0 < est.tension_relative < 1.0
