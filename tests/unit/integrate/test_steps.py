"""Step kernels: exactness on polynomials (the defining property of each formula)."""

import numpy as np
import pytest

from tetherdyn.enums import IntegrationScheme
from tetherdyn.errors import InputError
from tetherdyn.integrate import steps
from tetherdyn.integrate.schemes import AB4_PREDICTOR, AM4_CORRECTOR, RK4_B, scheme_code

H = 0.3
T0 = 1.7


def f(t):
    """A cubic in t: AB4 and AM4 integrate it exactly (both are interpolatory of degree 3)."""
    return 0.5 - 1.2 * t + 0.7 * t**2 + 0.25 * t**3


def big_f(t):
    return 0.5 * t - 0.6 * t**2 + 0.7 / 3 * t**3 + 0.25 / 4 * t**4


EXACT = big_f(T0 + H) - big_f(T0)


def test_coefficients_sum_to_one():
    # consistency: each formula integrates a constant exactly
    assert AB4_PREDICTOR.sum() == pytest.approx(1.0, abs=1e-15)
    assert AM4_CORRECTOR.sum() == pytest.approx(1.0, abs=1e-15)
    assert RK4_B.sum() == pytest.approx(1.0, abs=1e-15)


def test_ab4_exact_on_cubic():
    fh = np.array([[f(T0 - k * H)] for k in range(4)])
    out = np.empty(1)
    steps.ab4_predict(np.zeros(1), fh, H, out)
    assert out[0] == pytest.approx(EXACT, rel=1e-13)  # rounding only


def test_am4_exact_on_cubic():
    fh = np.array([[f(T0 - k * H)] for k in range(4)])
    out = np.empty(1)
    steps.am4_correct(np.zeros(1), np.array([f(T0 + H)]), fh, H, out)
    assert out[0] == pytest.approx(EXACT, rel=1e-13)  # rounding only


def test_heun_and_euler_on_linear_and_constant():
    out = np.empty(1)
    steps.euler_predict(np.array([2.0]), np.array([3.0]), H, out)
    assert out[0] == pytest.approx(2.0 + 3.0 * H, abs=1e-15)
    steps.heun_correct(np.array([0.0]), np.array([f(T0)]), np.array([f(T0 + H)]), H, out)
    # trapezoidal rule error of a cubic: -h^3/12 f''(xi); f'' = 1.4 + 1.5 t
    assert abs(out[0] - EXACT) < H**3 / 12 * (1.4 + 1.5 * (T0 + H)) * 1.0001


def test_rk4_exact_on_quartic_quadrature():
    # for y' = f(t), RK4 is Simpson's rule: exact for cubics
    stages = np.array([[f(T0)], [f(T0 + H / 2)], [f(T0 + H / 2)], [f(T0 + H)]])
    out = np.empty(1)
    steps.rk4_combine(np.zeros(1), stages, H, out)
    assert out[0] == pytest.approx(EXACT, rel=1e-13)


def test_rk4_stage_state():
    stages = np.array([[1.0], [2.0], [3.0], [4.0]])
    out = np.empty(1)
    steps.rk4_stage_state(np.array([1.0]), stages, 3, 0.5, out)
    assert out[0] == pytest.approx(1.0 + 0.5 * 3.0)  # c3 row of the tableau is (0, 0, 1)


def test_relative_change_uses_floor():
    # thesis 3.58 with a floor: zero components do not divide by zero
    e = steps.relative_change(np.array([0.0, 2.0]), np.array([1e-3, 1.0]), np.array([1.0, 1.0]))
    assert e == pytest.approx(np.sqrt((1e-6 + 0.25) / 2), rel=1e-14)


def test_push_history():
    fh = np.arange(8.0).reshape(4, 2)
    steps.push_history(fh, np.array([-1.0, -2.0]))
    np.testing.assert_array_equal(fh, [[-1, -2], [0, 1], [2, 3], [4, 5]])


def test_scheme_names():
    assert scheme_code("Heun") == IntegrationScheme.HEUN
    assert scheme_code("adams_moulton") == IntegrationScheme.ABM4
    with pytest.raises(InputError, match="scheme"):
        scheme_code("rk45")
