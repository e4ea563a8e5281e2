"""Time-domain checks of the cable solver: convergence orders, energy, robustness, slack,
reversed line. References: Newmark/trapezoidal theory (validation-refs 6.1: second order at
alpha = 1/2, first order otherwise), conservation of mechanical energy, symmetry of the physics
under reversing s.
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
from tetherdyn.waves.field import empty_env

CHAIN = LineType(0.09, 77.7, 1.2, 0.02, 1.0, law=ElasticLaw(384e6))  # MODEL.md's 250 m chain
ENV = empty_env(300.0, 1025.0, 9.81)
ANCHOR = FixedEnd([0.0, 0.0, -150.0])
# 5 m, 10 s fairlead surge starting at rest from the static position (phase -pi/2)
SURGE = SinusoidalMotion([185.0, 0.0, 0.0], [5.0, 0.0, 0.0], 10.0, phase=-math.pi / 2)


def _order(values):
    v = np.asarray(values).reshape(len(values), -1)
    d = np.linalg.norm(np.atleast_2d(np.diff(v, axis=0)), axis=-1)
    return math.log2(d[-2] / d[-1])


def test_observed_order_in_dt_trapezoidal():
    # alpha = 1/2 (trapezoidal): second order (validation-refs 6.1). The drive starts from rest
    # with zero velocity and acceleration (half-cosine ramp): an inconsistent start (a(0) != 0)
    # rings undamped in the acceleration and spoils the order. Fixed spatial layout
    # (substeps=4); Richardson estimate on the mid-line position at t = 6 s, dt = 0.2/0.1/0.05
    drive = SinusoidalMotion([180.0, 0.0, 0.0], [5.0, 0.0, 0.0], 10.0, ramp=5.0)
    vals = []
    for dt in (0.2, 0.1, 0.05):
        run = simulate_line(CHAIN, 250.0, ENV, ANCHOR, drive, dt=dt, duration=6.0,
                            options=LineRunOptions(n_points=21, substeps=4, tol=1e-9))
        assert run.status == 0
        vals.append(run.shape_position[-1, 10, :])
    # 2 +- 0.3: pre-asymptotic at these dt (measured 1.93)
    assert 1.7 < _order(vals) < 2.3


def test_observed_order_in_dt_backward_euler():
    # alpha = 1 (backward Euler): first order. A taut wire with drag, ramped sinusoidal end
    # motion; mid-point position at t = 2 s for dt = 0.04/0.02/0.01 (measured 1.11)
    lt = LineType(0.01, 2.0, 1.2, 0.0, 0.0, law=ElasticLaw(1e6), weight_per_length=0.0)
    p1 = np.array([50.05, 0.0, -10.0])
    drive = SinusoidalMotion(p1, [0.0, 0.01, 0.0], 2.0, ramp=1.0)
    vals = []
    for dt in (0.04, 0.02, 0.01):
        run = simulate_line(lt, 50.0, ENV, FixedEnd([0.0, 0.0, -10.0]), drive, dt=dt, duration=2.0,
                            options=LineRunOptions(n_points=21, alpha=1.0, substeps=8, tol=1e-10))
        assert run.status == 0
        vals.append(run.shape_position[-1, 10, 1])
    # 1 +- 0.25: pre-asymptotic
    assert 0.75 < _order(vals) < 1.25


@pytest.mark.slow
@pytest.mark.parametrize(("rho", "ca"), [(0.0, 0.0), (1025.0, 1.0)], ids=["air", "water"])
def test_energy_balance_without_damping(rho, ca):
    # drag off, alpha = 1/2. A sagging cable is shaken at one end (ramped sinusoid, smooth
    # start); the mechanical energy
    # E = int ((m + m_a) |v|^2/2 + EA eps^2/2 + w z) ds must change by exactly the work done by
    # the moving attachment on the line, W = int T(L) . v_end dt (the force on the line end is
    # +T(L)). "air": no fluid (rho = 0: no added mass, w = m g). "water": still water, added
    # mass rho A C_a in both directions (can = cat: the inertia is isotropic, so its kinetic
    # energy is (m + m_a) |v|^2/2 exactly), weight reduced by the buoyancy, w = (m - rho A) g.
    m, ea, length, g, d = 10.0, 1e7, 110.0, 9.81, 0.05
    lt = LineType(d, m, 0.0, 0.0, ca, cat=ca, law=ElasticLaw(ea))
    m_a = rho * np.pi * d**2 / 4 * ca
    w = (m - rho * np.pi * d**2 / 4) * g
    env = empty_env(200.0, rho, g)
    p1 = np.array([100.0, 0.0, -10.0])
    amp, period, ramp = np.array([0.0, 0.3, 0.4]), 4.0, 2.0
    drive = SinusoidalMotion(p1, amp, period, ramp=ramp)
    dt = 0.01
    run = simulate_line(lt, length, env, FixedEnd([0.0, 0.0, -10.0]), drive, dt=dt, duration=4.0,
                        options=LineRunOptions(n_points=81, tol=1e-9))
    assert run.status == 0
    s = run.shape_s
    ke = 0.5 * (m + m_a) * np.trapezoid(np.sum(run.shape_velocity**2, axis=2), s, axis=1)
    se = np.trapezoid(0.5 * ea * (run.shape_tension / ea) ** 2, s, axis=1)
    pe = w * np.trapezoid(run.shape_position[:, :, 2], s, axis=1)
    e = ke + se + pe
    # closed-form end velocity of the prescribed motion
    t = run.time
    om = 2 * np.pi / period
    r = np.where(t < ramp, 0.5 * (1 - np.cos(np.pi * t / ramp)), 1.0)
    dr = np.where(t < ramp, 0.5 * np.pi / ramp * np.sin(np.pi * t / ramp), 0.0)
    v_end = (dr * np.sin(om * t) + r * om * np.cos(om * t))[:, None] * amp[None, :]
    power = np.sum(run.tension_end * v_end, axis=1)
    work = np.concatenate(([0.0], np.cumsum(0.5 * dt * (power[1:] + power[:-1]))))
    imbalance = np.abs(e - e[0] - work)
    # 2e-4 of the energy put in (measured: 2.7e-5 in air, 3.6e-5 in water over 6 s): the
    # trapezoidal rule is exactly conservative only for linear systems, and E (trapezoidal
    # quadrature over the 81 output points) and the work (trapezoidal in time) are O(h^2)
    # approximations
    assert np.abs(work).max() > 0.0
    assert imbalance.max() < 2e-4 * np.abs(work).max()


@pytest.mark.parametrize(("dt", "duration"), [(1e-3, 0.004), (1e-2, 0.2), (0.1, 3.0), (1.0, 30.0)])
def test_chain_runs_at_any_time_step(dt, duration):
    # MODEL.md: with multiple shooting every step converged at dt = 0.001 ... 2 s in 3-7
    # iterations. Here: no failed step and a small iteration budget at every dt
    run = simulate_line(CHAIN, 250.0, ENV, ANCHOR, SURGE, dt=dt, duration=duration)
    assert run.status == 0, run.message
    assert not any(e.kind in ("no_convergence", "damped_step", "non_finite") for e in run.events)
    assert run.iterations[1:].max() <= 10  # budget: Newton iterations per step
    assert np.all(np.isfinite(run.tension_end))


def test_reversed_line_same_dynamics():
    # swapping start and end must give the same physics; the discretizations are mirror images,
    # so the fairlead tensions agree to the spatial error (4th order, ~1e-6 relative at 41 pts)
    fwd = simulate_line(CHAIN, 250.0, ENV, ANCHOR, SURGE, dt=0.5, duration=10.0,
                        options=LineRunOptions(tol=1e-10))
    rev = simulate_line(CHAIN, 250.0, ENV, SURGE, ANCHOR, dt=0.5, duration=10.0,
                        options=LineRunOptions(tol=1e-10))
    np.testing.assert_allclose(
        rev.end_force_start,
        fwd.end_force_end,
        rtol=1e-4,
        atol=1e-4 * np.abs(fwd.end_force_end).max(),
    )
    np.testing.assert_allclose(
        rev.end_force_end,
        fwd.end_force_start,
        rtol=1e-4,
        atol=1e-4 * np.abs(fwd.end_force_start).max(),
    )


def test_slack_line_reports_event_and_stays_finite():
    # a hanging chain whose top is thrown down faster than free fall (a_max = 4 pi^2 0.5 =
    # 20 m/s^2 > g) goes slack: the event is recorded with time and place, output stays finite
    lt = LineType(0.02, 1.0, 0.0, 0.0, 0.0, law=ElasticLaw(1e6))
    env = empty_env(100.0, 0.0, 9.81)
    top = SinusoidalMotion([0.0, 0.0, -1.0], [0.0, 0.0, -0.5], 1.0)
    bottom = FixedEnd([0.0, 0.0, -11.002])  # taut at rest (stretch 2e-4: about 200 N)
    run = simulate_line(lt, 10.0, env, bottom, top, dt=0.01, duration=1.0,
                        options=LineRunOptions(n_points=21))
    kinds = [e.kind for e in run.events]
    assert "slack_start" in kinds
    ev = run.events[kinds.index("slack_start")]
    assert 0.0 < ev.time <= 1.0 and 0.0 <= ev.s <= 10.0
    assert run.tension_end_magnitude[0] > 100.0  # it started taut
    assert np.all(np.isfinite(run.tension_end)) and np.all(np.isfinite(run.shape_position))
