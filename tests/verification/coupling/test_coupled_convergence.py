"""Convergence of the multiple-time-step loop (thesis 3.7) on the thesis's sphere case.

Thesis settings: dt 0.066 s, N = 50 buoy sub-steps, alpha 0.5, tolerance 0.001, at most 50
iterations. Doubling N must change the response by less than 1 % (brief), and the buoy-line
iteration must converge on every step.
"""

import numpy as np
import pytest
from tests._peers.coupling_cases import failures, thesis_sphere

from tetherdyn.coupling import CoupledOptions, simulate_coupled
from tetherdyn.statics import solve_equilibrium


@pytest.mark.slow
def test_substep_doubling_changes_less_than_one_percent():
    s = thesis_sphere()
    eq = solve_equilibrium(s)
    assert eq.converged
    runs = [simulate_coupled(s, 0.066, 4.62, initial=eq,
                             options=CoupledOptions(substeps=n, shape_interval=0.66))
            for n in (50, 100)]
    for run in runs:
        assert run.success and run.n_unconverged == 0 and not failures(run), run.message
        assert np.all(run.coupling_iterations[1:] >= 1)
    a, b = runs
    for key in ("position", "velocity"):
        xa, xb = getattr(a, key), getattr(b, key)
        # 1 % of the motion's range (brief)
        assert np.max(np.abs(xa - xb)) < 0.01 * np.max(np.ptp(xa, axis=0))
    ta, tb = a.tension_magnitude[:, 0, 1], b.tension_magnitude[:, 0, 1]
    assert np.max(np.abs(ta - tb)) < 0.01 * np.max(ta)


@pytest.fixture(scope="module")
def sphere_at_rest():
    """The thesis's sphere and its static equilibrium."""
    s = thesis_sphere()
    eq = solve_equilibrium(s)
    assert eq.converged
    return s, eq


def _position(sphere_at_rest, n, scheme, starter):
    """The buoy's position over 70 steps with ``n`` sub-steps of ``scheme`` (every step
    converged)."""
    s, eq = sphere_at_rest
    run = simulate_coupled(s, 0.066, 4.62, initial=eq,
                           options=CoupledOptions(substeps=n, scheme=scheme, starter=starter))
    assert run.success and run.n_unconverged == 0, run.message
    return run.position


#: (scheme, starter, formal order in the sub-step h): Heun (the trapezoidal rule) is second
#: order; ABM4 is fourth order, but restarted at every cable step by three Heun steps (local
#: error O(h^3), three per step at a fixed dt) it is third order.
SUBSTEP_ORDERS = [("heun", "heun", 2.0), ("abm4", "heun", 3.0)]


@pytest.mark.parametrize(("scheme", "starter", "order"), SUBSTEP_ORDERS,
                         ids=[s for s, _, _ in SUBSTEP_ORDERS])
def test_buoy_substeps_converge_at_the_schemes_order(sphere_at_rest, scheme, starter, order):
    # The thesis's sphere over 70 steps: the buoy's position at N = 5, 10, 20, 40 sub-steps
    # against N = 160, largest difference over the run in units of the motion's range. The
    # tether force over a step is a profile with a kink at each time level; a multistep
    # history across the kinks made ABM4 second order (errors falling by 4.0 per halving).
    # Measured: Heun 2.01, 2.02, 2.07; ABM4 3.02, 3.02, 3.03. The reference's own error
    # (160 sub-steps) lowers the finest error by at most (1/4)^2 of it, raising the last order
    # by less than 0.1: 0.25 bounds that and the coupling's tolerance.
    ref = _position(sphere_at_rest, 160, scheme, starter)
    span = np.max(np.ptp(ref, axis=0))
    errs = [np.max(np.abs(_position(sphere_at_rest, n, scheme, starter) - ref)) / span
            for n in (5, 10, 20, 40)]
    orders = [float(np.log2(errs[i] / errs[i + 1])) for i in range(len(errs) - 1)]
    assert all(abs(p - order) < 0.25 for p in orders), (errs, orders)


def test_abm4_with_the_rk4_start_is_more_accurate_than_with_heun(sphere_at_rest):
    # Started by RK4 (local error O(h^5)) ABM4 keeps its own accuracy: at 10 sub-steps the
    # error against 160 is 5e-8 of the range, against 6.6e-6 with the Heun start (measured);
    # 1/10 bounds it with a margin for the coupling tolerance that floors it.
    ref = _position(sphere_at_rest, 160, "abm4", "rk4")
    span = np.max(np.ptp(ref, axis=0))
    err_heun = np.max(np.abs(_position(sphere_at_rest, 10, "abm4", "heun") - ref)) / span
    err_rk4 = np.max(np.abs(_position(sphere_at_rest, 10, "abm4", "rk4") - ref)) / span
    assert err_rk4 < 0.1 * err_heun, (err_rk4, err_heun)
