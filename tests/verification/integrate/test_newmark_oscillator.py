"""Newmark-family relations on x'' + w^2 x = 0 against the closed forms of validation-refs 6.1."""

import math

import numpy as np
import pytest

from tetherdyn.integrate.newmark import newmark_acceleration, newmark_coefficients, newmark_velocity

W = 2 * math.pi  # T = 1 s


def run(alpha, dt, n):
    """Implicit step: a_{n+1} = -w^2 x_{n+1} with v, a from the Newmark relations (affine in x)."""
    x, v, a = 1.0, 0.0, -(W**2)
    xs = [x]
    for _ in range(n):
        cv, dv, ca, da = newmark_coefficients(x, v, a, alpha, dt)
        x_new = -da / (ca + W**2)
        v_new = newmark_velocity(x_new, x, v, alpha, dt)
        a_new = newmark_acceleration(v_new, v, a, alpha, dt)
        assert v_new == pytest.approx(cv * x_new + dv, rel=1e-12, abs=1e-12)
        assert a_new == pytest.approx(ca * x_new + da, rel=1e-12, abs=1e-9)
        x, v, a = x_new, v_new, a_new
        xs.append(x)
    return np.array(xs), x, v


def zero_crossing_period(xs, dt):
    idx = np.where((xs[:-1] > 0) & (xs[1:] <= 0))[0]
    tc = (idx + xs[idx] / (xs[idx] - xs[idx + 1])) * dt  # linear interpolation
    return (tc[-1] - tc[0]) / (len(tc) - 1)


@pytest.mark.parametrize("steps_per_period", [10, 20, 50, 100])
def test_trapezoidal_period_error(steps_per_period):
    dt = 1.0 / steps_per_period
    xs, x, v = run(0.5, dt, 200 * steps_per_period)
    wdt = W * dt
    expected = (wdt / 2) / math.atan(wdt / 2)  # validation-refs 6.1 closed form
    # 1e-5 on T/T: the tolerance validation-refs 6.1 gives for T/dt >= 10 (crossing interpolation)
    assert zero_crossing_period(xs, dt) == pytest.approx(expected, abs=1e-5)
    # |G| = 1: the energy x^2 + (v/w)^2 is conserved to 1e-8 (validation-refs 6.1)
    assert math.hypot(x, v / W) == pytest.approx(1.0, abs=1e-8)


@pytest.mark.parametrize("alpha, g_expected", [(0.5, 1.0), (0.6, 0.990423), (1.0, 0.954028)])
def test_generalized_trapezoid_amplification(alpha, g_expected):
    dt = 1.0 / 20
    _, x, v = run(alpha, dt, 40)
    g = math.hypot(x, v / W) ** (1 / 40)
    # validation-refs 6.1 prints 6 decimals of |G| at T/dt = 20
    assert g == pytest.approx(g_expected, abs=2e-6)
