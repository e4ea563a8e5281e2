"""A measured elevation record, analysed by FFT and resynthesized by the kernels."""

import math

import numpy as np
import pytest

from tetherdyn.errors import InputError
from tetherdyn.waves import RecordedSea, make_environment


def record(n, dt=0.1, t0=123.4, seed=0):
    # A "measured" record not produced by our code: red noise plus a swell and an offset.
    rng = np.random.default_rng(seed)
    t = t0 + dt * np.arange(n)
    e = 0.3 + 0.8 * np.sin(0.7 * t + 0.2) + np.cumsum(rng.normal(0, 0.05, n))
    return t, e


@pytest.mark.parametrize("n", [512, 301])  # even (Nyquist term) and odd sample counts
def test_resynthesis_reproduces_record(n):
    # Resynthesis at the sample times reproduces the record (minus its mean, which the model
    # removes: the still-water level is z = 0) to 1e-9 of its range, as required; the actual
    # error is FFT round-off, ~1e-14.
    t, e = record(n)
    env = make_environment(depth=30.0, rho=1025.0, g=9.81,
                           waves=RecordedSea(time=t, elevation=e, heading=0.5))
    assert env.record_mean == pytest.approx(np.mean(e), rel=1e-14)
    eta = env.elevation(0.0, 0.0, t)
    assert np.max(np.abs(eta - (e - e.mean()))) < 1e-9 * np.ptp(e)
    assert env.components.shape[0] <= n // 2
    # All components travel along the heading: the field depends on the along-heading
    # coordinate only, so a point 17 m across the heading sees the same record (1e-12 m:
    # round-off in the phase).
    across = np.array([-math.sin(0.5), math.cos(0.5)]) * 17.0
    assert np.allclose(env.elevation(across[0], across[1], t), eta, rtol=0, atol=1e-12)


def test_f_max_filters():
    t, e = record(512)
    env = make_environment(depth=30.0, rho=1025.0, g=9.81,
                           waves=RecordedSea(time=t, elevation=e, f_max=1.0))
    assert np.all(env.components[:, 1] <= 2 * math.pi * 1.0)


@pytest.mark.parametrize("make", [
    lambda t, e: RecordedSea(time=t[:5], elevation=e[:5]),                  # too short
    lambda t, e: RecordedSea(time=t, elevation=e[:-1]),                     # mismatch
    lambda t, e: RecordedSea(time=t + 0.01 * (np.arange(t.size) % 2), elevation=e),
    lambda t, e: RecordedSea(time=t[::-1], elevation=e),                    # decreasing
])
def test_bad_records(make):
    t, e = record(64)
    with pytest.raises(InputError):
        make_environment(depth=30.0, rho=1025.0, g=9.81, waves=make(t, e))
