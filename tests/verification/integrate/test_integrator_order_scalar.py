"""Observed order of Heun, ABM4 and RK4 on y' = -y + cos t (validation-refs 6.2)."""

import math

import numpy as np
import pytest

from tetherdyn._jit import njit
from tetherdyn.integrate.driver import integrate_fixed

T_END = 10.0


@njit
def rhs(t, y, args, out):
    out[0] = -y[0] + math.cos(t)


def exact(t):
    return 0.5 * (math.cos(t) + math.sin(t)) + 0.5 * math.exp(-t)


def error(scheme, n, max_iter=1, tol=0.0, rk4_start=True):
    ys, iters, bad = integrate_fixed(rhs, 0, np.array([1.0]), 0.0, T_END / n, n, scheme, tol,
                                     max_iter, np.ones(1), rk4_start)
    return abs(ys[-1, 0] - exact(T_END)), iters, bad


def test_heun_pec_matches_reference_table():
    # validation-refs 6.2 prints 4 significant digits of the single-correction Heun error
    ref = {40: 6.934e-3, 80: 1.674e-3, 160: 4.106e-4, 320: 1.016e-4}
    errs = []
    for n, e_ref in ref.items():
        e, _, _ = error(0, n)
        assert e == pytest.approx(e_ref, rel=1e-3)
        errs.append(e)
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(np.abs(orders - 2.0) < 0.1)  # reference: 2.05, 2.03, 2.01


def test_abm4_pece_rk4_start_matches_reference_table():
    # validation-refs 6.2: ABM4 PECE with an RK4 start, 4 printed digits
    ref = {40: 1.215e-4, 80: 4.943e-6, 160: 2.351e-7, 320: 1.256e-8}
    errs = []
    for n, e_ref in ref.items():
        e, _, _ = error(1, n)
        assert e == pytest.approx(e_ref, rel=2e-3)
        errs.append(e)
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(np.abs(orders - 4.0) < 0.7)  # reference 4.62 -> 4.39 -> 4.23 (pre-asymptotic)
    assert abs(orders[-1] - 4.0) < 0.3  # validation-refs tolerance in the asymptotic range


def test_value_at_h_01():
    # validation-refs 6.2: y(10) = -0.691 525 445 with h = 0.1 (ABM4 PECE, RK4 start)
    ys, _, _ = integrate_fixed(rhs, 0, np.array([1.0]), 0.0, 0.1, 100, 1, 0.0, 1, np.ones(1),
                               True)
    assert ys[-1, 0] == pytest.approx(-0.691525445, abs=2e-9)  # 9 printed decimals


@pytest.mark.parametrize("scheme, order", [(0, 2), (1, 4), (2, 4)])
def test_iterated_correctors_observed_order(scheme, order):
    """Correctors repeated to tolerance (the thesis's way): Heun becomes the trapezoidal rule."""
    errs = [error(scheme, n, max_iter=50, tol=1e-14)[0] for n in (80, 160, 320, 640)]
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    # validation-refs 6.2: observed order within +-0.3 once asymptotic
    assert abs(orders[-1] - order) < 0.3


@njit
def oscillator(t, y, args, out):
    out[0] = y[1]
    out[1] = -y[0]


def test_abm4_with_heun_start_is_limited_by_the_start():
    """The thesis starts ABM4 with three Heun steps: on an undamped oscillator their O(h^3)
    local error is never forgotten, so the observed order tends to 3, not 4 (the reason for the
    ``rk4`` starter). On the damped problem above the start error decays as e^-t and hides."""
    errs = []
    for n in (250, 500, 1000, 2000):
        ys, _, _ = integrate_fixed(oscillator, 0, np.array([1.0, 0.0]), 0.0, 10.0 / n, n, 1,
                                   1e-14, 50, np.ones(2), False)
        errs.append(math.hypot(ys[-1, 0] - math.cos(10.0), ys[-1, 1] + math.sin(10.0)))
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    # start error 3 h^3/12 vs ABM4's 19/720 h^4 x 10 s: order 3 dominates once h < ~1
    assert abs(orders[-1] - 3.0) < 0.3
