"""Moored free decay: a fully submerged sphere on a vertical taut tether (validation-refs 2d, 3).

Heave: the axial end-mass problem of validation-refs 2(d) with k = 0 (a fully submerged buoy has
no waterplane): beta L tan(beta L) = m L / M_t, omega = beta sqrt(EA/m), M_t = M + A33.
Surge: the taut-tethered inverted pendulum of validation-refs 3, worked example R 0.5 m,
M 200 kg, l 20.5 m, A11 = rho V / 2, T0 = 3302.917 N: T = 10.713 040 s.
Both start from the coupled static equilibrium with the buoy displaced (legs re-solved statically
at the displaced pose), no drag, so the motion is undamped.
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq
from tests._peers.coupling_cases import RHO, failures, submerged_sphere

from tetherdyn.coupling import CoupledOptions, simulate_coupled
from tetherdyn.statics import solve_equilibrium


def period(t, x):
    x = x - x.mean()
    idx = np.where((x[:-1] > 0) & (x[1:] <= 0))[0]
    tc = t[idx] + x[idx] / (x[idx] - x[idx + 1]) * (t[1] - t[0])
    return (tc[-1] - tc[0]) / (len(tc) - 1)


def heave_period(s):
    """Closed-form heave period [s] of the sphere on its tether (validation-refs 2d, k = 0)."""
    lg = s.legs[0]
    ea, m = lg.line_type.law.ea, lg.line_type.mass_per_length
    mt = 200.0 + 0.5 * RHO * 4 / 3 * math.pi * 0.5**3
    bl = brentq(lambda b: b * math.tan(b) - m * lg.length / mt, 1e-9, 1.5)
    return 2 * math.pi / (bl / lg.length * math.sqrt(ea / m))


def trapezoidal_period(t_ref, dt):
    """Period [s] the trapezoidal rule gives a mode of period t_ref at step dt:
    omega_h dt = 2 atan(omega dt / 2) (Hughes, *The Finite Element Method*, 1987, sec. 9.3)."""
    wdt = 2 * math.pi / t_ref * dt
    return t_ref * wdt / (2.0 * math.atan(wdt / 2.0))


def heave_decay(s, eq, interp, dt=0.025, duration=5.0):
    """Undamped heave decay from the equilibrium raised by 1 cm; every step must converge."""
    y0 = eq.buoy_state.copy()
    y0[2] += 0.01
    run = simulate_coupled(s, dt, duration, initial=y0,
                           options=CoupledOptions(substeps=20, shape_interval=1.0,
                                                  force_interpolation=interp))
    assert run.success and run.n_unconverged == 0 and not failures(run), run.message
    return run


@pytest.fixture(scope="module")
def system_eq():
    s = submerged_sphere()
    return s, solve_equilibrium(s)


def test_heave_period_axial_end_mass(system_eq):
    s, eq = system_eq
    run = heave_decay(s, eq, "linear")
    t_ref = heave_period(s)
    # 2 % (brief)
    assert period(run.time, run.position[:, 2]) == pytest.approx(t_ref, rel=2e-2)
    # with the tether force linear over each step and the step converged, the buoy sees the
    # Newmark linear-acceleration method (beta = 1/6, gamma = 1/2), whose period elongation is
    # (omega dt)^2 / 24 (Newmark 1959; Bathe & Wilson 1973): 1.03e-3 here; measured within
    # 1e-5 of it, 1e-4 leaves room for the cable's own trapezoidal phase error (~1e-5)
    wdt = 2 * math.pi / t_ref * 0.025
    assert period(run.time, run.position[:, 2]) == pytest.approx(t_ref * (1 + wdt**2 / 24),
                                                                 rel=1e-4)


def test_surge_period_inverted_pendulum(system_eq):
    s, eq = system_eq
    y0 = eq.buoy_state.copy()
    y0[0] += 0.2  # 0.56 degrees: amplitude correction theta^2/16 ~ 6e-6
    run = simulate_coupled(s, 0.2, 32.0, initial=y0,
                           options=CoupledOptions(substeps=20, shape_interval=4.0))
    assert run.success and run.n_unconverged == 0 and not failures(run), run.message
    t_ref = 10.713040  # validation-refs 3 worked example (with I_c)
    # 2 % (brief); measured 0.09 %: the line's own mass (2 kg, ~0.15 %) and weight (4 N of
    # 3303 N, ~0.1 %) are not in the point-pendulum formula
    assert period(run.time, run.position[:, 0]) == pytest.approx(t_ref, rel=2e-2)
    assert period(run.time, run.position[:, 0]) == pytest.approx(t_ref, rel=5e-3)



def test_tangent_interpolation_heave_period(system_eq):
    # the tether's step stiffness acts on the buoy at every sub-step, so the buoy no longer
    # sees the linear-acceleration error of the interpolant
    s, eq = system_eq
    run = heave_decay(s, eq, "tangent")
    t_ref = heave_period(s)
    wdt = 2 * math.pi / t_ref * 0.025
    err = abs(period(run.time, run.position[:, 2]) / t_ref - 1.0)
    # below a quarter of the linear interpolant's (omega dt)^2 / 24 = 1.03e-3: what is left is
    # the cable's own trapezoidal phase error, (omega dt)^2 / 12 of the tether's share of the
    # inertia (its mass is 1.6 % of M_t here) and the sub-steps' (omega dt / 20)^2 / 24
    assert err < 0.25 * wdt**2 / 24, err


def test_linear_interpolation_unstable_beyond_its_limit_tangent_stable(system_eq):
    # Newmark's linear-acceleration method, which the linear interpolant gives the buoy, is
    # stable only for omega dt < 2 sqrt(3) = 3.46 (Newmark 1959; Bathe & Wilson 1973). At
    # dt = 0.7 s the buoy-on-tether axial mode (omega ~ 6 rad/s) has omega dt ~ 4.2, beyond
    # it: the tension modulation must grow without bound, while the undamped physics conserves
    # energy. The tangent interpolation integrates the tether's stiffness at the sub-step
    # (omega dt / N = 0.2) and stays bounded.
    s, eq = system_eq
    y0 = eq.buoy_state.copy()
    y0[2] += 0.01
    dev = {}
    runs = {}
    for interp in ("linear", "tangent", "consistent"):
        run = simulate_coupled(s, 0.7, 28.0, initial=y0,
                               options=CoupledOptions(substeps=20, shape_interval=7.0,
                                                      force_interpolation=interp))
        t = np.linalg.norm(run.tension[:, 0, 1, :], axis=-1)
        dev[interp] = np.abs(t - t[0])
        runs[interp] = run
    # linear: the modulation grows step by step until the tether goes slack (measured: 19x the
    # first steps' modulation within 9 steps, then slack and unconverged steps); 5x is far
    # beyond what the undamped physics allows (the modulation of a free decay cannot grow)
    d = dev["linear"]
    assert d.max() > 5.0 * d[1:4].max()
    # tangent: bounded, every step converged; 1.5x allows the beating of the heave and surge
    # modulations (measured 1.2x)
    d = dev["tangent"]
    assert runs["tangent"].n_unconverged == 0 and not failures(runs["tangent"])
    assert d.max() < 1.5 * d[1:4].max()
    # consistent: the trapezoidal rule for the buoy-tether pair, unconditionally stable; the
    # same 1.5x
    d = dev["consistent"]
    assert runs["consistent"].n_unconverged == 0 and not failures(runs["consistent"])
    assert d.max() < 1.5 * d[1:4].max()


def test_consistent_profile_heave_period_is_trapezoidal(system_eq):
    # the consistent profile with trapezoidal legs: buoy and tether advance as one trapezoidal
    # scheme, period elongation omega dt / (2 atan(omega dt / 2)) - 1 = (omega dt)^2 / 12 to
    # leading order (trapezoidal_period): 2.05e-3 here
    s, eq = system_eq
    run = heave_decay(s, eq, "consistent")
    t_ref = heave_period(s)
    t_trap = trapezoidal_period(t_ref, 0.025)
    # 2 % (brief)
    assert period(run.time, run.position[:, 2]) == pytest.approx(t_ref, rel=2e-2)
    # 2e-4, a tenth of the elongation: the tether's 21-point axial discretization (its mass is
    # 1.6 % of the inertia) and the zero-crossing estimate
    assert period(run.time, run.position[:, 2]) == pytest.approx(t_trap, rel=2e-4)


def test_force_interpolation_linear_is_stable_parabolic_grows(system_eq):
    # Undamped (no drag) surge/axial decay at dt 0.2 s: the buoy-on-tether axial mode
    # (omega ~ 6 rad/s, omega dt ~ 1.2) carries the tension modulation. For x'' = -omega^2 x
    # with the force interpolated over each step and the step converged, the amplification
    # per step is exactly 1 for the linear interpolant (the trapezoidal-like neutral scheme) and
    # 1.03 for the thesis's parabola through t_n-1, t_n, t_n+1 at omega dt = 1.2 (eigenvalues
    # of the 3x3 step matrix; docs/theory/coupling.md), i.e. e^4 over 140 steps. Reference:
    # energy conservation of the undamped physics, so the envelope cannot grow.
    s, eq = system_eq
    y0 = eq.buoy_state.copy()
    y0[0] += 0.2
    env = {}
    for interp in ("linear", "parabolic"):
        run = simulate_coupled(s, 0.2, 32.0, initial=y0,
                               options=CoupledOptions(substeps=20, shape_interval=8.0,
                                                      force_interpolation=interp))
        t = np.linalg.norm(run.tension[:, 0, 1, :], axis=-1)
        dev = np.abs(t - t[0])
        n8 = int(round(8.0 / 0.2))
        env[interp] = (dev[:n8].max(), dev[-n8:].max())
    first, last = env["linear"]
    # linear: no growth; 1.5 allows the beating of the surge and axial modulations
    # (measured 40 N both)
    assert last < 1.5 * first
    first_p, last_p = env["parabolic"]
    # parabolic: the predicted growth (measured 40 N -> ~3000 N)
    assert last_p > 10.0 * first_p


# --- a tether heavier than the buoy (the added-mass instability of the partitioned step) ---
#: 46 kg/m over 19.8 m: mu = m L / M_t = 1.95 against the sphere's mass plus added mass
#: (468 kg); neutrally buoyant (no submerged weight), so the static state is the light case's.
HEAVY_M = 46.0


@pytest.fixture(scope="module")
def heavy_eq():
    s = submerged_sphere(m=HEAVY_M, weight=0.0)
    eq = solve_equilibrium(s)
    y0 = eq.buoy_state.copy()
    y0[2] += 0.01
    return s, y0


def _heave_envelopes(run, quarter):
    z = run.position[:, 2]
    return np.ptp(z[:quarter]), np.ptp(z[-quarter:])


def test_heavy_tether_linear_and_tangent_grow_consistent_bounded(heavy_eq):
    # At dt 0.025 s the heave mode (omega 4.8 rad/s) has omega dt = 0.12, far inside every
    # single-mode stability limit, and the physics is undamped (no drag), so the heave envelope
    # cannot grow. With the tether's inertia at the fairlead twice the buoy's, the linear and
    # tangent interpolants still let it grow (measured 4.0x and 3.7x in 5 s with the
    # trapezoidal legs): the buoy and the legs integrate the same point's motion with different
    # discrete relations (docs/theory/coupling.md). The consistent profile gives both the legs'
    # relations and stays bounded (measured 0.97x).
    s, y0 = heavy_eq
    growth = {}
    for interp in ("linear", "tangent", "consistent"):
        run = simulate_coupled(s, 0.025, 5.0, initial=y0,
                               options=CoupledOptions(substeps=20, shape_interval=5.0,
                                                      force_interpolation=interp))
        assert run.success and not failures(run), (interp, run.message)
        first, last = _heave_envelopes(run, len(run.time) // 4)
        growth[interp] = last / first
    # 2x: far above what the beating of heave with the tether's axial modes gives a bounded
    # run, far below the measured growth
    assert growth["linear"] > 2.0 and growth["tangent"] > 2.0, growth
    # 1.1: the same beating, no growth
    assert growth["consistent"] < 1.1, growth


def test_heavy_tether_consistent_is_the_trapezoidal_rule(heavy_eq):
    # With the consistent profile and the step converged, buoy and trapezoidal legs (alpha 1/2)
    # advance as one trapezoidal scheme, whose period for a mode omega is that of
    # omega_h dt = 2 atan(omega dt / 2) (trapezoidal_period). At dt 0.25 s (omega dt 1.21)
    # the predicted elongation is 11.3 %, so the check is sharp.
    s, y0 = heavy_eq
    dt = 0.25
    run = simulate_coupled(s, dt, 20.0, initial=y0,
                           options=CoupledOptions(substeps=20, shape_interval=20.0,
                                                  force_interpolation="consistent"))
    assert run.success and run.n_unconverged == 0 and not failures(run), run.message
    t_trap = trapezoidal_period(heave_period(s), dt)
    # 3e-3: the tether's 21-point axial discretization (its wave speed, ~1e-3) and the
    # zero-crossing estimate over 13 periods sampled at dt (measured 6.5e-4)
    assert period(run.time, run.position[:, 2]) == pytest.approx(t_trap, rel=3e-3)
    # undamped physics, neutral scheme: the envelope neither grows nor decays; 10 % allows the
    # beating with the tether's axial modes (measured 0.99x)
    first, last = _heave_envelopes(run, len(run.time) // 4)
    assert 0.9 < last / first < 1.1


def test_heavy_tether_consistent_with_abm4_buoy(heavy_eq):
    # The consistent profile jumps at every step start, so ABM4 restarts its history there
    # (its first three sub-steps use the starter). This heave has no buoy load but the
    # tether's affine profile and constant buoyancy, which Heun and ABM4 both integrate
    # exactly, so the two runs must agree to round-off (measured 1.4e-12 of the amplitude;
    # 1e-9 allows its growth over 40 steps). An ABM4 history straddling the jump would
    # extrapolate the previous step's profile into the first sub-steps, an O(h) error.
    s, y0 = heavy_eq
    runs = {}
    for scheme in ("heun", "abm4"):
        run = simulate_coupled(s, 0.25, 10.0, initial=y0,
                               options=CoupledOptions(substeps=20, shape_interval=10.0,
                                                      force_interpolation="consistent",
                                                      scheme=scheme))
        assert run.success and run.n_unconverged == 0 and not failures(run), run.message
        runs[scheme] = run.position[:, 2]
    amp = np.ptp(runs["heun"])
    assert np.max(np.abs(runs["abm4"] - runs["heun"])) < 1e-9 * amp
