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
from coupling_cases import RHO, failures, submerged_sphere
from scipy.optimize import brentq

from tetherdyn.coupling import simulate_coupled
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


@pytest.fixture(scope="module")
def system_eq():
    s = submerged_sphere()
    return s, solve_equilibrium(s)


def test_heave_period_axial_end_mass(system_eq):
    s, eq = system_eq
    y0 = eq.buoy_state.copy()
    y0[2] += 0.01
    run = simulate_coupled(s, 0.025, 5.0, substeps=20, initial=y0, shape_interval=1.0,
                           force_interpolation="linear")
    assert run.success and run.n_unconverged == 0 and not failures(run)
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
    run = simulate_coupled(s, 0.2, 32.0, substeps=20, initial=y0, shape_interval=4.0)
    assert run.success and run.n_unconverged == 0 and not failures(run), run.message
    t_ref = 10.713040  # validation-refs 3 worked example (with I_c)
    # 2 % (brief); measured 0.09 %: the line's own mass (2 kg, ~0.15 %) and weight (4 N of
    # 3303 N, ~0.1 %) are not in the point-pendulum formula
    assert period(run.time, run.position[:, 0]) == pytest.approx(t_ref, rel=2e-2)
    assert period(run.time, run.position[:, 0]) == pytest.approx(t_ref, rel=5e-3)



def test_tangent_interpolation_heave_period(system_eq):
    # the default interpolation: the tether's step stiffness acts on the buoy at every
    # sub-step, so the buoy no longer sees the linear-acceleration error of the interpolant
    s, eq = system_eq
    y0 = eq.buoy_state.copy()
    y0[2] += 0.01
    run = simulate_coupled(s, 0.025, 5.0, substeps=20, initial=y0, shape_interval=1.0)
    assert run.success and run.n_unconverged == 0 and not failures(run)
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
    for interp in ("linear", "tangent"):
        run = simulate_coupled(s, 0.7, 28.0, substeps=20, initial=y0, shape_interval=7.0,
                               force_interpolation=interp)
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
        run = simulate_coupled(s, 0.2, 32.0, substeps=20, initial=y0, shape_interval=8.0,
                               force_interpolation=interp)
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
