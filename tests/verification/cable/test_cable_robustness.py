"""Robustness of the cable step on a light synthetic rope under dynamic loading.

The line is a leg of ``two_leg_disc`` (tests/_peers/coupling_cases.py): 80 m,
d 0.04 m, 2 kg/m, EA 2e6 N, C_Dn 1.2, C_Dt 0.02, C_A 1, anchor (0, 60, -40) m, fairlead
(0, 0.9, -0.3) m, depth 50 m. The fairlead starts a 6 s sinusoidal motion without a ramp, so its
velocity jumps at t = 0 (a physical snap load).

References (not from our code): the axial impedance of an elastic bar, a velocity jump v_t
along the line at its end raises the tension by sqrt(EA m) v_t at the wave front (d'Alembert;
validation-refs 2 for the wave speed sqrt(EA/m)); and the mean tension of a small periodic
motion about the static position equals the static tension to second order in the amplitude.

Known open problem (see the xfail test): at alpha = 1/2 the unramped start still has failed
steps, recovered by quasi-static restarts; alpha = 0.6 and the L-stable BDF2 scheme run it
clean (tests/verification/cable/test_cable_time_schemes.py).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tetherdyn.cable import (
    ElasticLaw,
    FixedEnd,
    LineRunOptions,
    LineType,
    SinusoidalMotion,
    simulate_line,
)
from tetherdyn.waves.environment import make_environment

ROPE = LineType(diameter=0.04, mass_per_length=2.0, cdn=1.2, cdt=0.02, can=1.0,
                law=ElasticLaw(2e6))
ANCHOR = FixedEnd((0.0, 60.0, -40.0))
AMP = np.array([0.0, 0.5, 0.4])
PERIOD = 6.0


def _env():
    return make_environment(depth=50.0, rho=1025.0, g=9.81, waves=None, ramp_duration=5.0)


def _run(dt, alpha, duration, amp=AMP):
    drive = SinusoidalMotion(center=(0.0, 0.9, -0.3), amplitude=tuple(amp), period=PERIOD)
    return simulate_line(ROPE, 80.0, _env(), start=ANCHOR, end=drive, dt=dt, duration=duration,
                         options=LineRunOptions(n_points=21, alpha=alpha))


def _failed(run):
    # a quasi-static restart or a lumped-mass fallback step is a failed step of the direct
    # method, handled (test_cable_time_schemes.py, test_cable_lumped_step.py)
    return [e for e in run.events
            if e.kind in ("no_convergence", "non_finite", "quasi_static_restart", "lumped_step")]


def test_snap_load_matches_axial_impedance():
    # alpha = 1, dt = 0.05 s (axial wave period 2 L / sqrt(EA/m) = 0.16 s, about 3 steps):
    # the first step after the velocity jump carries the wave front (c dt = 50 m < L).
    run = _run(0.05, 1.0, 12.0)
    assert not _failed(run)
    t = run.tension_end_magnitude
    assert np.all(np.isfinite(t))
    tangent = run.tension_end[0] / t[0]
    v_jump = 2.0 * math.pi / PERIOD * AMP  # fairlead velocity at t = 0+
    estimate = t[0] + math.sqrt(2e6 * 2.0) * abs(float(v_jump @ tangent))
    # 10 %: backward Euler smears the front over one step and the catenary's geometric
    # compliance relieves part of the axial jump (measured 6 % of the increment below)
    assert abs(t[1] - estimate) < 0.10 * (estimate - t[0])
    # the mean over two periods equals the statics to second order in the amplitude:
    # (0.64 m / 71 m chord)^2 ~ 1e-4 relative, plus drag rectification; 2 % (measured 0.5 %)
    assert abs(t.mean() - t[0]) < 0.02 * t[0]


def test_damped_run_at_large_step_has_no_failed_step():
    # alpha = 0.6 damps the unresolved axial modes (period 0.16 s < dt = 0.2 s). It needs the
    # line search to start its trials' stage equations from the iterate's roots
    # (cable.shooting.solve_bvp); started from a rejected trial's roots it fails steps
    run = _run(0.2, 0.6, 40.0)
    assert not _failed(run)
    assert np.all(np.isfinite(run.tension_end_magnitude))
    assert np.all(np.isfinite(run.shape_position))


@pytest.mark.xfail(strict=True, reason="open: the alpha = 1/2 unramped snap at dt > axial period "
                   "has failed steps of the direct method (taken by the lumped-mass step "
                   "through slack, or by a quasi-static restart); bdf2 runs it clean")
def test_unramped_snap_at_trapezoidal_has_no_failed_step():
    run = _run(0.2, 0.5, 12.0)
    assert not _failed(run)
    assert np.all(np.isfinite(run.tension_end_magnitude))


@pytest.mark.slow
def test_two_leg_disc_in_waves_has_no_failed_line_solve():
    # without the globalized stage Newton (tetherdyn.cable.collocation) the legs' solves fail
    # from 4-8 s
    from tests._peers.coupling_cases import two_leg_disc

    from tetherdyn.coupling import CoupledOptions, simulate_coupled
    from tetherdyn.statics import solve_equilibrium

    s = two_leg_disc(heading=0.0)
    eq = solve_equilibrium(s)
    run = simulate_coupled(s, 0.2, 10.0, initial=eq,
                           options=CoupledOptions(substeps=20, shape_interval=1.0, alpha=0.5))
    bad = [e for e in run.events if e.kind in ("line_non_finite", "line_no_convergence",
                                               "line_quasi_static_restart", "line_lumped_step")]
    assert not bad
    assert np.all(np.isfinite(run.tension))
