"""Small-angle coupled formulation (thesis 2.4-2.7): Jacobians, free decay, agreement with the
large-angle loop in small waves, growth of the difference with wave height, spike handling.

References: closed forms of validation-refs 2(d) (axial end mass) and 3 (taut-tethered inverted
pendulum), the trapezoidal rule's period elongation (omega dt)^2 / 12, finite differences of the
residual (for the analytic Jacobian), and the independent large-angle algorithm (Euler
parameters, predictor-corrector sub-steps, kinematic coupling) run side by side.
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq
from tests._peers.coupling_cases import RHO, submerged_sphere, thesis_sphere, two_leg_disc

from tetherdyn.coupling import (
    CoupledOptions,
    SmallAngleOptions,
    simulate_coupled,
    simulate_small_angle,
    small_angle_jacobians,
)
from tetherdyn.statics import solve_equilibrium


def period(t, x):
    x = x - x.mean()
    idx = np.where((x[:-1] > 0) & (x[1:] <= 0))[0]
    tc = t[idx] + x[idx] / (x[idx] - x[idx + 1]) * (t[1] - t[0])
    return (tc[-1] - tc[0]) / (len(tc) - 1)


@pytest.fixture(scope="module")
def sphere_eq():
    s = submerged_sphere()
    return s, solve_equilibrium(s)


@pytest.mark.parametrize("case, dt", [("thesis_sphere", 0.066), ("thesis_sphere", 0.5),
                                      ("two_leg_disc", 0.5)])
def test_jacobian_analytic_matches_finite_differences(case, dt):
    s = thesis_sphere(height=0.3) if case == "thesis_sphere" else two_leg_disc()
    eq = solve_equilibrium(s)
    # an offset from the predictor gives velocities of order 0.3 m/s (drag damping non-zero),
    # rotations of 1-2 degrees and a stretched tether
    ja, jf, _ = small_angle_jacobians(s, dt, initial=eq,
                                      offset=[0.01, 0.005, -0.01, 0.01, -0.02, 0.005])
    rel = np.linalg.norm(ja - jf) / np.linalg.norm(jf)
    d = np.sqrt(np.abs(np.diag(jf)))
    worst = np.max(np.abs(ja - jf) / np.outer(d, d))
    # measured 6e-4 .. 5e-3 (Frobenius) and 2e-4 .. 1.8e-2 (entries scaled by the diagonal):
    # the analytic Jacobian leaves out the gradients of the wave kinematics (Froude-Krylov,
    # drag), of the added mass with immersion and the rotation of the drag axes, all of order
    # (buoy size / wave length) or theta relative to the kept terms; the finite differences
    # themselves are accurate to ~1e-5 (step 1e-6, line re-solves to 1e-9)
    assert rel < 1e-2
    assert worst < 3e-2


def test_heave_period_axial_end_mass(sphere_eq):
    s, eq = sphere_eq
    y0 = eq.buoy_state.copy()
    y0[2] += 0.01
    dt = 0.025
    run = simulate_small_angle(s, dt, 5.0, initial=y0,
                               options=SmallAngleOptions(shape_interval=1.0))
    assert run.success and run.n_unconverged == 0 and not run.events
    lg = s.legs[0]
    ea, m = lg.line_type.law.ea, lg.line_type.mass_per_length
    mt = 200.0 + 0.5 * RHO * 4 / 3 * math.pi * 0.5**3
    bl = brentq(lambda b: b * math.tan(b) - m * lg.length / mt, 1e-9, 1.5)
    t_ref = 2 * math.pi / (bl / lg.length * math.sqrt(ea / m))
    t_num = period(run.time, run.position[:, 2])
    # 2 % (brief)
    assert t_num == pytest.approx(t_ref, rel=2e-2)
    # one Newmark step for buoy and line (trapezoidal, alpha = 1/2) lengthens the period by
    # (omega dt)^2 / 12 = 0.207 % here; measured 0.207 %. 15 % of that elongation covers the
    # zero-crossing estimate over 5 periods and the line's distributed mass (not a point spring)
    elong = (2 * math.pi * dt / t_ref) ** 2 / 12.0
    assert t_num / t_ref - 1.0 == pytest.approx(elong, rel=0.15)


def test_surge_period_inverted_pendulum(sphere_eq):
    s, eq = sphere_eq
    y0 = eq.buoy_state.copy()
    y0[0] += 0.2
    run = simulate_small_angle(s, 0.2, 32.0, initial=y0,
                               options=SmallAngleOptions(shape_interval=4.0))
    assert run.success and run.n_unconverged == 0
    t_ref = 10.713040  # validation-refs 3 worked example
    # 2 % (brief); measured 0.21 %: trapezoidal elongation (omega dt)^2/12 = 0.12 % at dt 0.2 s
    # plus the line's own mass and weight (~0.1 %, see the large-angle test)
    assert period(run.time, run.position[:, 0]) == pytest.approx(t_ref, rel=5e-3)


def _pair(height, duration, tight):
    s = thesis_sphere(height=height, period=4.0, ramp=3.0)
    eq = solve_equilibrium(s)
    kw = {"tol": 1e-5, "coupling_tol": 1e-5} if tight else {}
    sa = simulate_small_angle(s, 0.066, duration, SmallAngleOptions(shape_interval=2.0, **kw),
                              initial=eq)
    la = simulate_coupled(s, 0.066, duration,
                          CoupledOptions(shape_interval=2.0, substeps=40 if tight else 20, **kw),
                          initial=eq)
    assert sa.success and la.success and sa.n_unconverged == 0
    return sa, la


def _series(run):
    return {"heave": run.position[:, 2], "surge": run.position[:, 0],
            "pitch": run.rotation_vector[:, 1],
            "tension": np.linalg.norm(run.tension[:, 0, 1], axis=1)}


def test_small_waves_agree_with_large_angle():
    # H 0.1 m, T 4 s on 3.44 m depth: k = 0.31 1/m, wave slope k H / 2 = 0.9 degrees
    sa, la = _pair(0.1, 16.0, tight=True)
    n = len(sa.time) // 2  # after the ramp and most of the start transient
    a, b = _series(sa), _series(la)
    for key in a:
        rng = np.ptp(b[key][n:])
        diff = np.max(np.abs(a[key][n:] - b[key][n:])) / rng
        # 2 % of the range (brief); measured heave 0.53 %, surge 0.21 %, pitch 1.26 %, tension
        # 0.57 % (second order in theta: linearized arms, no gyroscopic term); both
        # tolerances at 1e-5 so that neither loop's iteration error shows (the large-angle's
        # own pitch moves by 3 % of its range between 1e-3 and 1e-5)
        assert diff < 2e-2, key


def test_difference_grows_with_wave_height():
    diffs = []
    for h in (0.5, 0.8, 1.2):  # wave slopes 4.4, 7.1, 10.7 degrees
        sa, la = _pair(h, 8.0, tight=False)
        n = len(sa.time) // 2
        p_sa, p_la = sa.rotation_vector[n:, 1], la.rotation_vector[n:, 1]
        diffs.append(np.max(np.abs(p_sa - p_la)) / np.ptp(p_la))
    # the linearized kinematics (2.19) and the neglected gyroscopic/added-mass rotation terms
    # are second order in theta, so the relative pitch difference grows with the amplitude;
    # measured 1.32 %, 2.03 %, 3.25 % (pitch amplitudes 6.1, 7.9, 9.6 degrees), since the
    # small-angle mass matrix turns with theta; below ~6 degrees the difference (1.4 % at
    # 3.2 degrees) is set by the time step and tolerance, not by the angle, so it is not used
    assert diffs[0] < diffs[1] < diffs[2]


def test_spikes_are_counted_and_the_series_stays_continuous():
    s = thesis_sphere(height=0.5, period=4.0, ramp=2.0)
    eq = solve_equilibrium(s)
    ref = simulate_small_angle(s, 0.066, 4.0, initial=eq,
                               options=SmallAngleOptions(shape_interval=2.0))
    assert ref.success and ref.n_unconverged == 0
    # an unreachable coupling tolerance with one iteration: every step is retried (damped
    # Newton, 2 iterations) and then accepted at its best iterate
    bad = simulate_small_angle(s, 0.066, 4.0, initial=eq,
                               options=SmallAngleOptions(shape_interval=2.0, coupling_tol=1e-14,
                                                         coupling_max_iter=1))
    n_steps = len(bad.time) - 1
    kinds = [e.kind for e in bad.events]
    assert bad.success and bad.n_unconverged == n_steps
    assert kinds.count("coupling_not_converged") == n_steps
    assert kinds.count("coupling_step_retried") == n_steps
    assert np.all(bad.buoy_unconverged_substeps[1:] == 1)
    assert "without convergence" in bad.message
    for key, x in _series(bad).items():
        y = _series(ref)[key]
        assert np.all(np.isfinite(x))
        # the best iterate after 3 Newton iterations is as good as the reference, which is
        # itself converged only to 1e-3 (scaled residual): measured 0.01-0.04 % of the range
        # (heave, surge, tension), 0.9 % (pitch, the least constrained); 2 % bounds both
        assert np.max(np.abs(x - y)) < 2e-2 * np.ptp(y), key
        # continuity: no step-to-step jump beyond the converged run's largest one (+10 %);
        # measured ratios 0.999-1.000
        assert np.max(np.abs(np.diff(x))) <= 1.1 * np.max(np.abs(np.diff(y))), key
