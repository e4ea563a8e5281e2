"""The peer harness's smooth start (``cable_peers.smooth_start``, used by ``bench_cable.py``).

Both codes of the benchmark must see the same fairlead motion, and MoorDyn's fairlead force is
corrected by its end-node mass times the harness's analytic acceleration. References: tetherdyn's
own prescribed-motion end (the motion the line solver is given) and central second differences
of the harness's positions.
"""

from __future__ import annotations

import numpy as np
import pytest
from tests._peers.cable_peers import chain_case, smooth_start, taut_case

from tetherdyn.cable import SinusoidalMotion

TIMES = (0.0, 0.5, 3.0, 7.0, 10.0, 14.9, 15.0, 16.0, 22.0)


@pytest.mark.parametrize("make", [chain_case, taut_case])
def test_smooth_start_is_the_motion_tetherdyn_is_given(make):
    case = smooth_start(make())
    end = SinusoidalMotion(case.centers[0], case.amplitude, case.period, case.phase, case.ramp)
    for t in TIMES:
        # the same formula evaluated twice: round-off only
        np.testing.assert_allclose(case.fairlead(t)[0], end.position_at(t), rtol=0, atol=1e-12)


@pytest.mark.parametrize("make", [chain_case, taut_case])
def test_smooth_start_acceleration_is_the_second_derivative(make):
    case = smooth_start(make())
    h = 1e-3  # [s]
    for t in (0.5, 3.0, 7.0, 14.9, 16.0, 22.0):  # not within h of the ramp's end (below)
        fd = (case.fairlead(t + h) - 2.0 * case.fairlead(t) + case.fairlead(t - h))[0] / h**2
        # central differences: truncation h^2/12 |x''''| < 1e-8 m/s^2 (A <= 2 m, w and pi / T_r
        # <= 0.63 rad/s) and round-off 4 eps |x| / h^2 ~ 2e-7 m/s^2 at |x| ~ 232 m; bound 1e-6
        # m/s^2 against accelerations of 0.01-0.4 m/s^2
        np.testing.assert_allclose(case.fairlead_acceleration(t), fd, rtol=0, atol=1e-6)
    # the start is smooth: at rest at the mean position with zero acceleration ...
    np.testing.assert_allclose(case.fairlead_acceleration(0.0), 0.0, atol=1e-15)
    np.testing.assert_allclose(case.fairlead(0.0), case.centers, atol=1e-15)
    # ... and the acceleration is continuous where the ramp ends (only the jerk jumps there);
    # 1e-9 s before it the acceleration differs by at most the jerk (< 0.1 m/s^3) times 1e-9 s
    tr = case.ramp
    np.testing.assert_allclose(case.fairlead_acceleration(tr - 1e-9),
                               case.fairlead_acceleration(tr), rtol=0, atol=1e-9)
