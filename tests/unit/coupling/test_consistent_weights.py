"""The consistent tether-force profile's coefficients (coupling.kernel.consistent_weights).

Reference: the legs' time relations themselves (thesis 2.15). Over a step of the thesis's
Newmark-like scheme, r_n+1 = r_n + dt v_n + dt^2 [alpha (1 - alpha) a_n + alpha^2 a_n+1] and
v_n+1 = v_n + dt [(1 - alpha) a_n + alpha a_n+1]. A body that integrates the force profile
w0(u) F_n + w1(u) F_n+1 exactly gains dt int_0^1 w du of velocity and dt^2 int_0^1 (1 - u) w du
of position per unit F/m, so those two integrals of each weight must equal the scheme's
coefficients. The integrals are taken here by Gauss-Legendre quadrature, not from the formula.
"""

import numpy as np
import pytest

from tetherdyn.coupling.kernel import consistent_weights

U, W = np.polynomial.legendre.leggauss(4)
U, W = 0.5 * (U + 1.0), 0.5 * W  # on [0, 1]


def _moments(p, q):
    w = p + q * U
    return float(np.sum(W * w)), float(np.sum(W * (1.0 - U) * w))


@pytest.mark.parametrize("alpha", [0.5, 0.55, 0.6, 2.0 / 3.0, 1.0])
def test_moments_are_the_legs_relations(alpha):
    p0, q0, p1, q1 = consistent_weights("newmark", alpha)
    # 1e-14: quadrature of a linear function is exact; round-off only
    assert _moments(p0, q0) == pytest.approx((1.0 - alpha, alpha * (1.0 - alpha)), abs=1e-14)
    assert _moments(p1, q1) == pytest.approx((alpha, alpha * alpha), abs=1e-14)


def test_trapezoidal_and_bdf2_legs_get_the_constant_mean():
    # alpha = 1/2 is the trapezoidal rule: the profile is (F_n + F_n+1)/2 over the whole step;
    # BDF2 legs (no one-step moments) take the same second-order profile
    for scheme, alpha in (("newmark", 0.5), ("bdf2", 0.5), ("bdf2", 0.9)):
        assert consistent_weights(scheme, alpha) == pytest.approx((0.5, 0.0, 0.5, 0.0),
                                                                  abs=1e-15)
