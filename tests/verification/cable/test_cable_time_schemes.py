"""The line's BDF2 time scheme and the recovery of failed steps.

References (none from our code): BDF2 is second order and L-stable (Hairer & Wanner, *Solving
ODEs II*, V.1), so its observed order in dt is 2 and the modes the step does not resolve are
damped; the mean tension of a small periodic motion about the static position equals the
static tension to second order in the amplitude; the axial impedance argument of
test_cable_robustness.py for the size of a snap load.

The rope is the light synthetic leg of ``two_leg_disc`` (80 m, 2 kg/m, EA 2e6 N): its axial
period 2 L / sqrt(EA/m) = 0.16 s is shorter than the time steps used here.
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
from tetherdyn.errors import InputError
from tetherdyn.waves.environment import make_environment
from tetherdyn.waves.field import empty_env

ROPE = LineType(diameter=0.04, mass_per_length=2.0, cdn=1.2, cdt=0.02, can=1.0,
                law=ElasticLaw(2e6))
ANCHOR = FixedEnd((0.0, 60.0, -40.0))
SNAP = SinusoidalMotion(center=(0.0, 0.9, -0.3), amplitude=(0.0, 0.5, 0.4), period=6.0)
CHAIN = LineType(0.09, 77.7, 1.2, 0.02, 1.0, law=ElasticLaw(384e6))  # MODEL.md's 250 m chain


def _env():
    return make_environment(depth=50.0, rho=1025.0, g=9.81, waves=None, ramp_duration=5.0)


def _failed(run):
    return [e for e in run.events
            if e.kind in ("no_convergence", "non_finite", "quasi_static_restart", "lumped_step")]


def _order(values):
    v = np.asarray(values).reshape(len(values), -1)
    d = np.linalg.norm(np.diff(v, axis=0), axis=-1)
    return math.log2(d[-2] / d[-1])


def test_bdf2_observed_order_in_dt_is_two():
    # the same ramped chain surge as the trapezoidal order test (test_cable_dynamics_checks):
    # fixed layout (substeps=4), mid-line position at t = 6 s, dt = 0.1 / 0.05 / 0.025
    drive = SinusoidalMotion([180.0, 0.0, 0.0], [5.0, 0.0, 0.0], 10.0, ramp=5.0)
    env = empty_env(300.0, 1025.0, 9.81)
    vals = []
    for dt in (0.1, 0.05, 0.025):
        run = simulate_line(CHAIN, 250.0, env, FixedEnd([0.0, 0.0, -150.0]), drive, dt=dt,
                            duration=6.0, options=LineRunOptions(n_points=21, substeps=4,
                                                                 tol=1e-9, scheme="bdf2"))
        assert run.status == 0
        vals.append(run.shape_position[-1, 10, :])
    # second order, approached from below: measured 1.56 at dt 0.2/0.1/0.05 and 1.79 here
    # (BDF2's error constant, 2/9, is larger than the trapezoidal rule's 1/12, so it is
    # pre-asymptotic longer); first order (alpha = 1) would give ~1
    assert 1.65 < _order(vals) < 2.3


@pytest.mark.parametrize("dt", [0.2, 0.5, 1.0])
def test_bdf2_unramped_snap_at_large_step_has_no_failed_step(dt):
    # the snap that the trapezoidal rule cannot follow at dt > axial period
    run = simulate_line(ROPE, 80.0, _env(), start=ANCHOR, end=SNAP, dt=dt, duration=24.0,
                        options=LineRunOptions(n_points=21, scheme="bdf2"))
    assert not _failed(run)
    t = run.tension_end_magnitude
    assert np.all(np.isfinite(t)) and np.all(np.isfinite(run.shape_position))
    # mean over the last two periods equals the statics to second order in the amplitude
    # ((0.64 m / 71 m chord)^2 ~ 1e-4) plus drag rectification; 2 %
    last = t[-int(round(12.0 / dt)):]
    assert abs(last.mean() - t[0]) < 0.02 * t[0]
    # the first step carries at most the full axial snap sqrt(EA m) |v . e| above the statics
    # (the damped scheme smears it over the step; 10 % for the catenary's compliance)
    tangent = run.tension_end[0] / t[0]
    v_jump = 2.0 * math.pi / 6.0 * np.array([0.0, 0.5, 0.4])
    bound = t[0] + math.sqrt(2e6 * 2.0) * abs(float(v_jump @ tangent))
    assert t.max() < 1.1 * bound


def test_trapezoidal_snap_failure_is_recovered_and_reported():
    # alpha = 1/2 at dt = 0.2 s: the shooting cannot take some steps (the undamped unresolved
    # axial modes, the line going slack); each is reported with its time and taken by a fallback
    # -- the alpha = 1 retry, the lumped-mass step or a quasi-static restart -- instead of
    # freezing (a non-converged iterate accepted as the step gives non_finite on every later
    # step). Which fallback varies with the solver: with predicted stage slopes
    # (cable.shooting.shoot_segment) no step needs a restart (12 lumped steps, 2 alpha = 1
    # retries; without them 47 lumped, 1 restart).
    run = simulate_line(ROPE, 80.0, _env(), start=ANCHOR, end=SNAP, dt=0.2, duration=24.0,
                        options=LineRunOptions(n_points=21, alpha=0.5))
    taken = [e for e in run.events
             if e.kind in ("quasi_static_restart", "lumped_step", "damped_step")]
    assert taken and all(0.0 < e.time <= 24.0 for e in taken)
    assert not [e for e in run.events if e.kind == "non_finite"]
    t = run.tension_end_magnitude
    assert np.all(np.isfinite(t)) and np.all(np.isfinite(run.shape_position))
    # the line keeps following its fairlead: the mean tension of the second half is the
    # static one to the 2 % of the test above, plus 3 % for the restarts' lost dynamics
    last = t[-60:]
    assert abs(last.mean() - t[0]) < 0.05 * t[0]
    assert "lumped-mass fallback" in run.message or "quasi-static" in run.message


def test_unknown_scheme_is_an_input_error():
    with pytest.raises(InputError, match="scheme"):
        simulate_line(ROPE, 80.0, _env(), start=ANCHOR, end=SNAP, dt=0.2, duration=1.0,
                      options=LineRunOptions(n_points=21, scheme="leapfrog"))
