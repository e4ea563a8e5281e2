"""Observed convergence order of the dynamic line solver in the number of integration points.

Reference (not our code): the theory of two-stage Gauss-Legendre collocation (Hairer, Norsett &
Wanner, *Solving ODEs I*, sec. II.7; validation-refs 6.1): order 2s = 4 at the step nodes for a
smooth spatial ODE, stage order s = 2 (local s + 1 = 3) inside a step. Each time step of the
solver is such a spatial BVP, at fixed dt, whose right-hand side also depends on the Newmark
history stored at the stage points (rhs.py), so the nodes' order 4 may drop towards 3. The
quadratic drag |q_n| q_n is only once continuously differentiable where the relative velocity
changes sign along the line, which limits the smoothness of the solution and the order further.

Setup: the 250 m chain of MODEL.md with a ramped 5 m, 10 s fairlead surge (smooth start), fixed
dt = 0.2 s and alpha = 1/2, state at t = 6 s. The spatial layout is forced (4 collocation
substeps per interval, ``substeps=4``) so that the substep length h = L / (4 (n - 1)) halves with
each doubling of ``n_points`` = 11, 21, 41, 81. Richardson estimate
order = log2(|e(h) - e(h/2)| / |e(h/2) - e(h/4)|) on the fairlead tension and on the mid-line
position (s = L/2 is an output point for every n). The time-discretization error is the same for
every n (fixed dt) and cancels in the differences. The energy balance asked for in the same issue
is test_energy_balance_without_damping in test_cable_dynamics_checks.py.
"""

from __future__ import annotations

import math

import numpy as np

from tetherdyn.cable import (
    ElasticLaw,
    FixedEnd,
    LineRunOptions,
    LineType,
    SinusoidalMotion,
    simulate_line,
)
from tetherdyn.waves.field import empty_env

ENV = empty_env(300.0, 1025.0, 9.81)
ANCHOR = FixedEnd([0.0, 0.0, -150.0])
DRIVE = SinusoidalMotion([180.0, 0.0, 0.0], [5.0, 0.0, 0.0], 10.0, ramp=5.0)


def _chain(cdn: float, cdt: float) -> LineType:
    return LineType(0.09, 77.7, cdn, cdt, 1.0, law=ElasticLaw(384e6))


def _runs(line_type: LineType, points: tuple[int, ...]) -> tuple[list, list]:
    tension, mid = [], []
    for n in points:
        run = simulate_line(line_type, 250.0, ENV, ANCHOR, DRIVE, dt=0.2, duration=6.0,
                            options=LineRunOptions(n_points=n, substeps=4, tol=1e-10))
        assert run.status == 0, run.message
        assert not any(e.kind in ("no_convergence", "damped_step", "non_finite")
                       for e in run.events)
        assert math.isclose(float(run.shape_s[(n - 1) // 2]), 125.0)
        tension.append(run.tension_end_magnitude[-1])
        mid.append(run.shape_position[-1, (n - 1) // 2, :])
    return tension, mid


def _orders(values) -> np.ndarray:
    v = np.asarray(values, dtype=float).reshape(len(values), -1)
    d = np.linalg.norm(np.diff(v, axis=0), axis=1)
    return np.log2(d[:-1] / d[1:])


def test_observed_order_in_points_without_drag():
    tension, mid = _runs(_chain(0.0, 0.0), (11, 21, 41, 81))
    o_t, o_x = _orders(tension), _orders(mid)
    # measured: tension 3.54, 3.26; mid-line position 3.62, 3.94 (and 3.71 / ~3.9 with 161
    # points, not run here). Between the stage order 3 and the node order 4 of the collocation
    # (module docstring); the bounds leave +-0.3 of pre-asymptotic scatter on either side
    assert np.all((o_t > 2.9) & (o_t < 4.3)), o_t
    assert np.all((o_x > 3.2) & (o_x < 4.3)), o_x
    # and the errors are small in absolute terms: the 41-point fairlead tension is within
    # 1e-6 relative of the 81-point one (the measured difference is 7e-8)
    assert abs(tension[2] / tension[3] - 1.0) < 1e-6


def test_observed_order_in_points_with_drag():
    # drag on (C_Dn 1.2, C_Dt 0.02): |q_n| q_n is C^1 only, so the asymptotic order falls; at 11
    # points this layout does not converge in this version (see the report), so 21/41/81/161
    # would be the sequence; 21/41/81 are run (161 costs 5 s more)
    tension, mid = _runs(_chain(1.2, 0.02), (21, 41, 81))
    o_t, o_x = _orders(tension), _orders(mid)
    # measured: tension 1.80, mid-line position 3.17. The tension is the more sensitive output
    # (it differentiates the shape); at least first-order convergence is required of both, with
    # an upper bound of 4.3 (the collocation's order plus scatter) so a stalled or accidental
    # cancellation also fails
    assert 1.3 < o_t[0] < 4.3, o_t
    assert 2.5 < o_x[0] < 4.3, o_x
