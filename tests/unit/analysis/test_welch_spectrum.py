"""Welch elevation spectra (thesis 4.7: 8 blocks of 512 samples, Hann, 50 % overlap).

References: Parseval (the variance of a sine of amplitude a is a^2/2, so m0 = a^2/2 and
Hm0 = 4 sqrt(m0)), and scipy.signal.welch called directly with the thesis parameters.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.signal import welch

from tetherdyn.analysis.spectra import welch_block_size, welch_spectrum


def test_thesis_blocks_when_record_allows():
    n = 512 * 9 // 2  # exactly 8 half-overlapping blocks of 512
    assert welch_block_size(n) == 512
    x = np.random.default_rng(0).standard_normal(n)
    s = welch_spectrum(x, 0.033)
    assert (s.block_size, s.n_blocks) == (512, 8)
    f, p = welch(x, fs=1 / 0.033, window="hann", nperseg=512, noverlap=256)
    np.testing.assert_allclose(s.density, p, rtol=1e-12)  # same computation, float rounding
    np.testing.assert_allclose(s.frequency, f, rtol=1e-12)


def test_short_record_uses_shorter_blocks():
    assert welch_block_size(1000) == int(1000 / 4.5)  # 8 blocks still fit


def test_sine_variance_and_peak():
    dt, a, f0 = 0.05, 0.7, 0.25
    t = np.arange(8192) * dt
    s = welch_spectrum(a * np.cos(2 * np.pi * f0 * t), dt)
    # Hann leakage spreads but conserves power; 2 % covers the trapezoidal integration of a
    # peak a few bins wide and the partial-period ends of the blocks.
    assert s.moment(0) == pytest.approx(a**2 / 2, rel=0.02)
    assert s.hm0 == pytest.approx(4 * np.sqrt(a**2 / 2), rel=0.01)
    # peak within one frequency bin (1/(512 dt) = 0.039 Hz) of f0
    assert abs(1 / s.peak_period - f0) <= 1 / (512 * dt)
