"""Linear regular wave side by side with raschii's AiryWave (peer program)."""

import numpy as np
import pytest
import raschii

from tetherdyn.enums import Stretching
from tetherdyn.waves import AiryWave, make_environment


@pytest.mark.peer
def test_airy_against_raschii():
    # Same wave (H = 2 m, T = 9 s, h = 25 m): raschii solves the dispersion relation itself,
    # so agreement also checks our wave number. Tolerance 1e-6 relative to a*omega: raschii's
    # period-to-length conversion stops at its own (looser) tolerance.
    h, H, T = 25.0, 2.0, 9.0
    env = make_environment(depth=h, rho=1025.0, g=9.81, stretching=Stretching.NONE,
                           waves=AiryWave(height=H, period=T))
    w = raschii.AiryWave(height=H, depth=h, period=T, g=9.81)
    assert w.length == pytest.approx(env.wave_length, rel=1e-6)
    rng = np.random.default_rng(2)
    x = rng.uniform(0, 200, 50)
    t = rng.uniform(0, 30, 50)
    z = rng.uniform(-h, -H / 2, 50)
    vel = np.array([w.velocity(a, b + h, c, all_points_wet=True)
                    for a, b, c in zip(x, z, t, strict=True)])
    kin = env.kinematics(x, 0.0, z, t)
    assert np.allclose(kin[:, [0, 2]], vel, rtol=0, atol=1e-6 * np.abs(vel).max())
    eta = np.array([w.surface_elevation(a, c) for a, c in zip(x, t, strict=True)]) - h
    assert np.allclose(env.elevation(x, 0.0, t), eta, rtol=0, atol=1e-6 * H)
