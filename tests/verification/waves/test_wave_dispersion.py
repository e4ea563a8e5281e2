"""Linear dispersion relation against validation-refs 5.1 and closed-form limits."""

import math

import numpy as np
import pytest

from tetherdyn.waves import group_velocity, phase_velocity, wave_length, wave_number

G = 9.81


def test_check_case_t10_h100():
    # validation-refs 5.1 [closed form, brentq]: k = 0.0402686311 1/m, L = 156.031758 m,
    # c = 15.603176 m/s. Tolerance 1e-8 relative as stated there (the printed digits carry
    # 9-10 significant figures).
    k = wave_number(2 * math.pi / 10.0, 100.0, G)
    assert k == pytest.approx(0.0402686311, rel=1e-8)
    assert wave_length(10.0, 100.0, G) == pytest.approx(156.031758, rel=1e-8)
    assert phase_velocity(2 * math.pi / 10.0, 100.0, G) == pytest.approx(15.603176, rel=1e-7)
    # c printed to 8 significant digits: 1e-7 is the printed precision.


@pytest.mark.parametrize("period, depth, length", [(10, 20, 121.236907), (5, 10, 36.593368),
                                                   (15, 50, 282.647455)])
def test_table_lengths(period, depth, length):
    # validation-refs 5.1 table, printed to 6 decimals: half a unit of the last printed digit
    # (5e-7 m, i.e. 1.4e-8 relative at L = 36.6 m) is the finest meaningful tolerance.
    assert wave_length(period, depth, G) == pytest.approx(length, abs=5e-7)


def test_vectorized_and_residual():
    # The dispersion relation itself, over 7 decades of kh: residual at round-off level
    # (1e-13 relative allows for tanh/multiplication rounding).
    omega = np.logspace(-3, 1.5, 400)
    for h in (0.5, 10.0, 1000.0, 1e5):
        k = wave_number(omega, h, G)
        assert np.allclose(omega**2, G * k * np.tanh(k * h), rtol=1e-13, atol=0)


def test_deep_and_shallow_limits():
    # Deep water (kh >> 1): k = omega^2/g; at kh ~ 40 tanh differs from 1 by 1e-35, so the
    # agreement is to round-off (1e-14).
    w = 2 * math.pi / 3.0
    assert wave_number(w, 1000.0, G) == pytest.approx(w * w / G, rel=1e-14)
    assert wave_number(w, math.inf, G) == pytest.approx(w * w / G, rel=1e-15)
    # Shallow water: c -> sqrt(gh) with relative correction (kh)^2/6; at kh ~ 1e-3 that is
    # 2e-7, so 1e-6 is the truncation of the limit, not a fudge.
    h = 1.0
    w = 1e-3 * math.sqrt(G / h)  # kh ~ 1e-3
    assert phase_velocity(w, h, G) == pytest.approx(math.sqrt(G * h), rel=1e-6)
    assert group_velocity(w, h, G) == pytest.approx(math.sqrt(G * h), rel=1e-6)
    # Deep-water group velocity is half the phase velocity: 2kh/sinh(2kh) ~ 1e-300 at kh=400.
    w = 2 * math.pi / 5.0
    assert group_velocity(w, 1e4, G) == pytest.approx(0.5 * G / w, rel=1e-14)


def test_group_velocity_closed_form():
    # c_g = d omega / d k: compare with a central finite difference of omega(k) from the
    # dispersion relation written out here (step 1e-6 k: truncation ~1e-12, rounding ~1e-10).
    h = 20.0
    k = 0.05
    dk = 1e-6 * k

    def om(kk):
        return math.sqrt(G * kk * math.tanh(kk * h))

    cg_fd = (om(k + dk) - om(k - dk)) / (2 * dk)
    assert group_velocity(om(k), h, G) == pytest.approx(cg_fd, rel=1e-8)


def test_rejects_nonpositive_frequency():
    with pytest.raises(ValueError):
        wave_number(np.array([1.0, 0.0]), 10.0, G)
