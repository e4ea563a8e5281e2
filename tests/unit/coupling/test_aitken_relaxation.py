"""Aitken relaxation of the buoy-line fixed point (tetherdyn.coupling.kernel.aitken_update).

Reference: the fixed point f* = (I - A)^-1 b of an affine map g(f) = A f + b, in closed form.
The plain iteration f <- g(f) diverges when the spectral radius of A exceeds 1 (a buoy mode
faster than the step); Aitken's factor is the secant method on the residual, exact for one
dominant mode after two updates.
"""

from __future__ import annotations

import numpy as np
import pytest

from tetherdyn.coupling.kernel import AITKEN_MIN, aitken_update


def _iterate(a, b, n_iter, relaxed):
    f = np.zeros((2, 3))
    rprev = np.zeros((2, 3))
    omega = 1.0
    for k in range(1, n_iter + 1):
        g = a * f + b
        if relaxed:
            omega = aitken_update(f, g, rprev, omega, k == 1, 2)
        else:
            f = g
    return f


@pytest.mark.parametrize("slope", [-15.0, -3.0, -0.5, 0.3])
def test_relaxed_iteration_finds_the_fixed_point(slope):
    b = np.array([[1.0, -2.0, 3.0], [0.5, 0.0, -1.0]])
    exact = b / (1.0 - slope)
    f = _iterate(slope, b, 6, relaxed=True)
    # one mode: the secant step is exact after the second update; 1e-12 of round-off.
    # (slope -15 needs omega = 1/16, 0.3 needs 1/0.7: both inside the clip range)
    assert 1.0 / (1.0 - slope) > AITKEN_MIN
    assert np.max(np.abs(f - exact)) < 1e-12 * np.max(np.abs(exact)) + 1e-14


def test_plain_iteration_diverges_where_relaxed_converges():
    b = np.ones((2, 3))
    plain = _iterate(-15.0, b, 6, relaxed=False)
    assert np.max(np.abs(plain)) > 1e5  # |slope|^5 growth: the thesis's iteration fails here


def test_two_modes_converge():
    # different slopes per component (two modes): no longer exact in two steps, but the
    # relaxed iteration still converges (secant on the dominant mode, then on the other)
    a = np.array([[-4.0, -4.0, -4.0], [0.3, 0.3, 0.3]])
    b = np.array([[1.0, 2.0, 3.0], [1.0, 1.0, 1.0]])
    exact = b / (1.0 - a)
    f = np.zeros((2, 3))
    rprev = np.zeros((2, 3))
    omega = 1.0
    for k in range(1, 60):
        g = a * f + b
        if np.max(np.abs(g - f)) < 1e-10:
            break
        omega = aitken_update(f, g, rprev, omega, k == 1, 2)
    # converged to the iteration's own stopping residual (1e-10) amplified by 1/(1 - a) <= 1.5
    assert np.max(np.abs(f - exact)) < 1e-9
