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
