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


@pytest.fixture(scope="module")
def system_eq():
    s = submerged_sphere()
    return s, solve_equilibrium(s)


def test_heave_period_axial_end_mass(system_eq):
    s, eq = system_eq
    y0 = eq.buoy_state.copy()
    y0[2] += 0.01
    run = simulate_coupled(s, 0.025, 5.0, substeps=20, initial=y0, shape_interval=1.0)
    assert run.success and run.n_unconverged == 0 and not failures(run)
    lg = s.legs[0]
    ea, m = lg.line_type.law.ea, lg.line_type.mass_per_length
    mt = 200.0 + 0.5 * RHO * 4 / 3 * math.pi * 0.5**3
    bl = brentq(lambda b: b * math.tan(b) - m * lg.length / mt, 1e-9, 1.5)
    t_ref = 2 * math.pi / (bl / lg.length * math.sqrt(ea / m))
    # 2 % (brief); measured 3e-6: trapezoidal cable + Heun buoy phase errors at 40 steps per
    # period, the axial model is linear, so 1e-3 is ample
    assert period(run.time, run.position[:, 2]) == pytest.approx(t_ref, rel=2e-2)
    assert period(run.time, run.position[:, 2]) == pytest.approx(t_ref, rel=1e-3)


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

