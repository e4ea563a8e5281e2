"""The step stiffness of a line's terminal end (cable.step.end_stiffness), which the coupled
large-angle loop uses to correct the interpolated tether forces over a step.

Reference: central finite differences of the converged time step itself -- the same step
solved again (to 1e-10) from the same history with the terminal position moved by +-0.1 mm.
The closed-form side: for a straight taut line in air the step stiffness along the line is at
least the elastic EA/L (the line's inertia only adds to it over a step).
"""

from __future__ import annotations

import numpy as np
import pytest

from tetherdyn.cable import ElasticLaw, FixedEnd, LineType
from tetherdyn.cable.ends import ExternalEnd
from tetherdyn.cable.properties import Seabed
from tetherdyn.cable.simulate import prepare_line
from tetherdyn.cable.statics import kernel_env
from tetherdyn.cable.step import end_stiffness, line_step
from tetherdyn.waves.environment import make_environment
from tetherdyn.waves.specs import AiryWave

CHAIN = LineType(diameter=0.09, mass_per_length=77.7, cdn=1.2, cdt=0.4, can=1.0,
                 law=ElasticLaw(3.84e8))
ANCHOR = np.array([0.0, 0.0, -50.0])
X0 = np.array([200.0, 0.0, -10.0])


def _stepper(scheme: str, dt: float, contact: str = "distributed"):
    env = make_environment(depth=50.0, rho=1025.0, g=9.81, waves=AiryWave(2.0, 8.0))
    envk = kernel_env(env)
    pl = prepare_line(CHAIN, 250.0, env, FixedEnd(ANCHOR), ExternalEnd(X0), dt, n_points=21,
                      seabed=Seabed(3e4, 3e3, contact=contact), scheme=scheme)
    saved = tuple(a.copy() for a in pl.state)

    def solve(x):
        for a, b in zip(pl.state, saved, strict=True):
            a[...] = b
        st, _, _ = line_step(pl.props, envk, pl.state, pl.work, dt, dt, 0.5, 0, ANCHOR, 0,
                             np.asarray(x, float), 1e-10, 50)
        return st, -pl.state.ynode[-1, 3:6].copy()

    return pl, envk, solve


@pytest.mark.parametrize("contact", ["distributed", "nodal"])
@pytest.mark.parametrize("scheme", ["newmark", "bdf2"])
def test_step_stiffness_matches_finite_differences(scheme, contact):
    dt = 0.2
    pl, envk, solve = _stepper(scheme, dt, contact)
    x1 = X0 + np.array([0.3, 0.1, 0.2])  # the fairlead moved over the step, in waves
    st, _ = solve(x1)
    assert st == 0
    k = np.zeros((3, 3))
    assert end_stiffness(pl.props, envk, pl.state, pl.work, dt, dt, 0.5, st, 0, ANCHOR, 0, x1,
                         k)
    kfd = np.zeros((3, 3))
    h = 1e-4  # m: the forces are smooth on this scale (no touchdown node crosses the bed)
    for j in range(3):
        e = np.zeros(3)
        e[j] = h
        kfd[:, j] = (solve(x1 + e)[1] - solve(x1 - e)[1]) / (2 * h)
    # central-difference truncation ~ h^2 f... / 6 and the 1e-10 solves: measured 3e-10 /
    # 1.4e-9 of the largest entry; 1e-6 leaves room and still sees any missing term
    assert np.abs(k - kfd).max() < 1e-6 * np.abs(kfd).max()
    # a restoring stiffness: the force on the buoy opposes the displacement
    assert np.all(np.linalg.eigvalsh(0.5 * (k + k.T)) < 0.0)


def _taut_rope():
    rope = LineType(diameter=0.05, mass_per_length=2.0, cdn=0.0, cdt=0.0, can=0.0,
                    law=ElasticLaw(2e6))
    env = make_environment(depth=200.0, rho=1.225, g=9.81)  # air
    a = np.array([0.0, 0.0, -100.0])
    x = np.array([0.0, 0.0, -100.0 + 50.0 * 1.01])  # vertical, 1 % strain
    pl = prepare_line(rope, 50.0, env, FixedEnd(a), ExternalEnd(x), 0.1, n_points=21)
    return pl, kernel_env(env), a, x


def test_failed_or_force_end_gives_zero_stiffness():
    pl, envk, a, x = _taut_rope()
    line_step(pl.props, envk, pl.state, pl.work, 0.1, 0.1, 0.5, 0, a, 0, x, 1e-12, 50)
    k = np.ones((3, 3))
    # status 6: the step was a quasi-static restart, not a converged dynamic step
    assert not end_stiffness(pl.props, envk, pl.state, pl.work, 0.1, 0.1, 0.5, 6, 0, a, 0, x, k)
    assert np.all(k == 0.0)
    k[:] = 1.0
    # a force condition at the terminal end: no position to differentiate by
    assert not end_stiffness(pl.props, envk, pl.state, pl.work, 0.1, 0.1, 0.5, 0, 0, a, 1, x, k)
    assert np.all(k == 0.0)


def test_taut_line_step_stiffness_at_least_elastic():
    pl, envk, a, x = _taut_rope()
    st, _, _ = line_step(pl.props, envk, pl.state, pl.work, 0.1, 0.1, 0.5, 0, a, 0, x, 1e-12,
                         50)
    k = np.zeros((3, 3))
    assert end_stiffness(pl.props, envk, pl.state, pl.work, 0.1, 0.1, 0.5, st, 0, a, 0, x, k)
    ea_l = 2e6 / 50.0
    # along the line: elastic EA/L in series with nothing, plus the line's inertia over the
    # step (m L / (alpha dt)^2 / 3 for the linear axial mode shape ~ 1.3e4 N/m): > EA/L
    assert -k[2, 2] > ea_l
    assert -k[2, 2] < 1.5 * ea_l
