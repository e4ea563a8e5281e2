"""A chain resting on the seabed, driven along a hard fairlead path: every dynamic step converges.

The line is leg_1 of the bundled example ``three_leg_buoy_jonswap_current`` (120 m of 22 mm
chain, 41 points, BDF2, dt 0.2 s, in that example's JONSWAP sea, sheared current and seabed),
its fairlead driven along the path that the coupled run gave it
(``data/three_leg_leg1_fairlead.csv``, 0-31 s). From 28.8 s the fairlead descends at about
0.44 m/s; the least tension, at the touchdown, falls from 1.55 to 0.88 kN and the anchor
tension from 1.7 to 1.0 kN within 0.8 s.

Without the tension trust region (``tetherdyn.cable.shooting.tension_trust``, the retry in
``tetherdyn.cable.step.line_step``) the shooting Newton fails there (29.2 s and 29.6-30.4 s):
its full steps take the resting chain's tension near the touchdown down to 100-200 N, where the
layout sized for half the static tension (about 2.7 kN) no longer resolves the foundation's boundary
layer, the collocation stage equations have no solution for part of the search direction, and
the line search stalls; 6 steps of 29.2-30.4 s fail (5 quasi-static restarts, which jolt
the fairlead tension from 7.2 to 2.2 kN and back within 0.4 s). This test fails on 27fab30,
which has no trust region, with exactly those steps.

Reference: the solver's own convergence criterion (Newton tolerance 1e-3, the thesis's), met
at every step without a retry at alpha = 1 or a restart (one such step is tolerated, see the
test). (The fairlead tension itself swings
by up to 3.2 kN from one step to the next at 30-31 s as the fairlead rises again, so a
smoothness bound on it cannot tell a restart from the dynamics here.)
"""

from __future__ import annotations

import numpy as np
import pytest

from tetherdyn.cable.ends import TabulatedMotion
from tetherdyn.cable.simulate import LineRunOptions, simulate_line
from tetherdyn.model.compile import compile_environment
from tetherdyn.model.compile_lines import compile_line, compile_seabed


@pytest.mark.slow
def test_chain_on_the_seabed_converges_every_step_while_the_fairlead_descends(three_leg_case,
                                                                              three_leg_fairlead):
    case = three_leg_case
    leg = compile_line(case, 0)
    data = three_leg_fairlead
    drive = TabulatedMotion(data[:, 0], data[:, 1:4])
    run = simulate_line(leg.line_type, leg.length, compile_environment(case), leg.start, drive, 0.2,
                        float(data[-1, 0]), seabed=compile_seabed(case),
                        options=LineRunOptions(n_points=leg.n_points, alpha=0.5, scheme="bdf2"))
    # every step converged at the requested scheme: no alpha = 1 retry (5), no restart (6).
    # Measured: none. One is tolerated because these steps sit by a fold of the stage
    # equations, where a 24 micrometre change decides solvability, so a CPU that rounds
    # differently (another SIMD width) may take another Newton path; 27fab30 fails 6.
    bad = np.nonzero(run.step_status != 0)[0]
    assert bad.size <= 1, run.time[bad]
    failed = [e for e in run.events if e.kind in ("quasi_static_restart", "damped_step",
                                                  "no_convergence", "non_finite",
                                                  "lumped_step")]
    assert len(failed) <= 1
    # the hard part happened: the anchor tension falls by over a third within 28.8-30 s
    t0 = run.tension_start_magnitude
    window = (run.time >= 28.8) & (run.time <= 30.0)
    assert t0[window].min() < 0.65 * t0[window].max()
    assert np.all(np.isfinite(run.tension_end_magnitude))
    assert np.all(np.isfinite(run.shape_position))
