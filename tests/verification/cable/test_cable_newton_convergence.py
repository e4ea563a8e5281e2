"""A converged dynamic step is converged in what the next step inherits: its accelerations.

The shooting Newton of a time step (:func:`tetherdyn.cable.shooting.solve_bvp`) stops at the
thesis's tolerance 0.001 on the scaled change and residual. The history the next step starts
from holds the step's velocities and accelerations, dr / tau and dr / tau^2 of its positions,
so at small time steps a position error the test lets through is amplified 1 / tau^2; the
alpha = 1/2 rule damps none of it. Judged against the line length alone (the code of 3a68fb7),
the 250 m chain of the benchmark (``tests/_peers/cable_peers.py``, 180 m on
the seabed, surging 2 m in 15 s) at dt = 0.025 s left steps with accelerations 0.12 m/s^2 and
tensions 257 N away from the fully converged step, and its fairlead tension drifted 0.8 % of
the range above the converged solution in 30 s (2.6 % at dt = 0.0125 s; docs/theory/cable.md
section 10). The reference here is the same step solved to 1e-10, from the same state: a
verification of the solver's stopping rule, not of the physics.
"""

from __future__ import annotations

import math

import numpy as np

from tetherdyn.cable import ElasticLaw, FixedEnd, LineType, Seabed, SinusoidalMotion
from tetherdyn.cable.shooting import ACCEL_REF
from tetherdyn.cable.simulate import prepare_line
from tetherdyn.cable.statics import kernel_env
from tetherdyn.cable.step import line_step
from tetherdyn.waves.field import empty_env

DT = 0.025  # [s]
TOL = 1e-3  # the thesis's Newton tolerance, the default


def _copy(x):
    if isinstance(x, tuple):  # a named tuple of the kernels keeps its type
        items = [_copy(v) for v in x]
        return x._make(items) if hasattr(x, "_make") else tuple(items)
    return x.copy()


def test_converged_step_accelerations_are_within_the_tolerance():
    chain = LineType(0.09, 77.7, 1.2, 0.4, 1.0, 0.0, law=ElasticLaw(3.84e8))
    bed = Seabed(3e4 * 0.09, 3e3 * 0.09)
    anchor = np.array([0.0, 0.0, -50.0])
    env = empty_env(50.0, 1025.0, 9.81)
    drive = SinusoidalMotion((232.0, 0.0, -5.0), (2.0, 0.0, 0.0), 15.0, -math.pi / 2)
    prep = prepare_line(chain, 250.0, env, FixedEnd(anchor), drive, DT, n_points=41, seabed=bed)
    props, state, work = prep.props, prep.state, prep.work
    envk = kernel_env(env)
    worst_a = worst_t = 0.0
    for k in range(1, 61):
        t = k * DT
        fair = np.array([232.0 - 2.0 * math.cos(2.0 * math.pi * t / 15.0), 0.0, -5.0])
        tight, tight_work = _copy(state), _copy(work)
        st, _, _ = line_step(props, envk, state, work, t, DT, 0.5, 0, anchor, 0, fair, TOL, 50)
        st2, _, _ = line_step(props, envk, tight, tight_work, t, DT, 0.5, 0, anchor, 0, fair,
                              1e-10, 200)
        assert st == 0 and st2 == 0, t
        worst_a = max(worst_a, float(np.max(np.abs(state.hist[:, 6:9] - tight.hist[:, 6:9]))))
        worst_t = max(worst_t, float(np.max(np.abs(state.ynode[:, 3:6] - tight.ynode[:, 3:6]))))
        state, work = tight, tight_work  # go on from the tightly converged step
    # the stopping rule bounds the last Newton change to tol ACCEL_REF in acceleration (9.8e-3
    # m/s^2); the error left after it is smaller still (measured 8e-4 m/s^2; 0.12 with position
    # changes judged against the line length)
    assert worst_a < TOL * ACCEL_REF, worst_a
    # tensions: within 10 N of the tight solve, 0.06 % of the 16 kN tension range of the run
    # (measured 0.1 N; 257 N with that rule)
    assert worst_t < 10.0, worst_t
