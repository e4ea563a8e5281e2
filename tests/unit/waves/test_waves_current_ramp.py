"""Current profiles, their superposition on waves, the amplitude ramp, seabed and air."""

import math

import numpy as np
import pytest

from tetherdyn.current import CurrentProfile, current_speed
from tetherdyn.enums import CurrentKind, SpectrumKind, Stretching
from tetherdyn.errors import InputError
from tetherdyn.waves import AiryWave, SpectralSea, make_environment
from tetherdyn.waves.field import DEPTH, RHO, G, empty_env, fluid_kinematics

H = 50.0


def env_with(current, waves=None, **kw):
    return make_environment(depth=H, rho=1025.0, g=9.81, waves=waves, current=current, **kw)


def test_uniform_current_and_heading():
    # Closed form: u = U (cos b, sin b, 0); no local acceleration (steady); exact.
    b = math.radians(120)
    env = env_with(CurrentProfile(CurrentKind.UNIFORM, speed=1.2, heading=b))
    k = env.kinematics(3.0, -2.0, np.array([-H, -10.0, 0.0]), 7.0)
    assert np.allclose(k[:, 0], 1.2 * math.cos(b), rtol=1e-15)
    assert np.allclose(k[:, 1], 1.2 * math.sin(b), rtol=1e-15)
    assert np.all(k[:, 2:] == 0.0)
    assert np.all(env.kinematics(0.0, 0.0, 0.5, 0.0) == 0.0)  # above still water: air


def test_power_law_closed_form():
    # u(z) = U ((z+h)/h)^p, p = 1/7 default; 1e-14 relative (one pow).
    env = env_with(CurrentProfile(CurrentKind.POWER_LAW, speed=2.0))
    z = np.array([-H, -40.0, -10.0, -1.0, 0.0])
    ref = 2.0 * ((z + H) / H) ** (1 / 7)
    assert np.allclose(env.kinematics(0.0, 0.0, z, 0.0)[:, 0], ref, rtol=1e-14, atol=0)
    assert np.allclose(current_speed(env.current, z, H), ref, rtol=1e-14, atol=0)


def test_piecewise_linear_closed_form():
    # Linear interpolation of the table, constant beyond its ends: exact to round-off.
    prof = CurrentProfile(CurrentKind.PIECEWISE_LINEAR, speed=0.0, heading=0.0,
                          z=np.array([-40.0, -20.0, 0.0]), speeds=np.array([0.2, 0.6, 1.0]))
    env = env_with(prof)
    z = np.array([-H, -40.0, -30.0, -20.0, -5.0, 0.0])
    ref = np.array([0.2, 0.2, 0.4, 0.6, 0.9, 1.0])
    assert np.allclose(env.kinematics(0.0, 0.0, z, 0.0)[:, 0], ref, rtol=0, atol=1e-15)


def test_current_added_to_waves():
    # Waves + current = waves alone + the current velocity (closed form of the profile), below
    # the wave troughs; 1e-14 absolute (one addition).
    wave = AiryWave(height=2.0, period=8.0, heading=0.3)
    prof = CurrentProfile(CurrentKind.POWER_LAW, speed=1.0, heading=-1.0, exponent=0.2)
    a = env_with(None, wave)
    b = env_with(prof, wave)
    z = np.linspace(-H, -1.5, 9)
    u = 1.0 * ((z + H) / H) ** 0.2
    diff = b.kinematics(1.0, 2.0, z, 3.0) - a.kinematics(1.0, 2.0, z, 3.0)
    assert np.allclose(diff[:, 0], u * math.cos(-1.0), atol=1e-14)
    assert np.allclose(diff[:, 1], u * math.sin(-1.0), atol=1e-14)
    assert np.allclose(diff[:, 2:], 0.0, atol=1e-14)


@pytest.mark.parametrize("bad", [
    dict(kind=CurrentKind.UNIFORM, speed=-1.0),
    dict(kind=CurrentKind.POWER_LAW, speed=1.0, exponent=0.0),
    dict(kind=CurrentKind.PIECEWISE_LINEAR, speed=0.0),
    dict(kind=CurrentKind.PIECEWISE_LINEAR, speed=0.0, z=np.array([0.0, -1.0]),
         speeds=np.array([1.0, 1.0])),
    dict(kind=CurrentKind.PIECEWISE_LINEAR, speed=0.0, z=np.array([-1.0, 2.0]),
         speeds=np.array([1.0, 1.0])),
])
def test_bad_current(bad):
    with pytest.raises(InputError) as exc:
        CurrentProfile(**bad)
    assert exc.value.field.startswith("current.")


def test_table_below_seabed_refused():
    prof = CurrentProfile(CurrentKind.PIECEWISE_LINEAR, speed=0.0, z=np.array([-80.0, 0.0]),
                          speeds=np.array([0.1, 1.0]))
    with pytest.raises(InputError):
        env_with(prof)


def test_ramp():
    # Half-cosine ramp: R(0) = 0, R = 1 after the ramp; velocity scaled by R and the local
    # acceleration is d/dt of the returned velocity including dR/dt u (central difference,
    # step 1e-5 s: truncation ~1e-10 relative; tolerance 1e-7 of a w^2).
    wave = AiryWave(height=2.0, period=8.0)
    ramped = env_with(None, wave, ramp_duration=30.0)
    full = env_with(None, wave)
    assert ramped.elevation(0.0, 0.0, 0.0) == 0.0
    assert np.all(ramped.kinematics(0.0, 0.0, -5.0, 0.0) == 0.0)
    t = np.array([30.0, 31.7, 55.0])
    assert np.array_equal(ramped.elevation(2.0, 0.0, t), full.elevation(2.0, 0.0, t))
    tm = 12.0
    r = 0.5 * (1 - math.cos(math.pi * tm / 30.0))
    assert ramped.elevation(2.0, 0.0, tm) == pytest.approx(r * full.elevation(2.0, 0.0, tm),
                                                           rel=1e-14)
    w = 2 * math.pi / 8.0
    d = 1e-5
    for tt in (0.5, 7.3, 14.9, 29.99):
        k = ramped.kinematics(1.0, 0.0, -3.0, tt)
        fd = (ramped.kinematics(1.0, 0.0, -3.0, tt + d)
              - ramped.kinematics(1.0, 0.0, -3.0, tt - d))[:3] / (2 * d)
        assert np.allclose(k[3:], fd, rtol=0, atol=1e-7 * 1.0 * w * w)


def test_seabed_error_and_tolerance():
    # Below the seabed beyond the documented 1e-9 (1 + h) tolerance: ValueError; within it,
    # evaluated at the bed (w = 0 there).
    env = env_with(None, AiryWave(height=2.0, period=8.0), stretching=Stretching.NONE)
    with pytest.raises(ValueError):
        fluid_kinematics(env.kernel, 0.0, 0.0, -H - 1e-3, 0.0)
    with pytest.raises(ValueError):
        env.total_acceleration(0.0, 0.0, -H - 1e-3, 0.0)
    k = env.kinematics(0.0, 0.0, -H - 1e-12, 0.0)
    assert k[2] == 0.0


def test_empty_env_contract():
    env = empty_env(30.0, 1025.0, 9.81)
    assert env.rpar[DEPTH] == 30.0 and env.rpar[RHO] == 1025.0 and env.rpar[G] == 9.81
    assert fluid_kinematics(env, 0.0, 0.0, -3.0, 1.0) == (0.0,) * 6


@pytest.mark.parametrize("kw, field", [
    (dict(depth=0.0), "depth"), (dict(depth=10.0, ramp_duration=-1.0), "ramp_duration"),
    (dict(depth=10.0, waves=AiryWave(height=0.0, period=5.0)), "waves.height"),
    (dict(depth=10.0, waves=AiryWave(height=1.0, period=-5.0)), "waves.period"),
    (dict(depth=10.0, waves=SpectralSea(SpectrumKind.JONSWAP, hs=-1.0, tp=8.0)), "waves.hs"),
    (dict(depth=10.0, waves=SpectralSea(SpectrumKind.JONSWAP, hs=1.0, tp=0.0)), "waves.tp"),
    (dict(depth=10.0, waves=SpectralSea(SpectrumKind.JONSWAP, hs=1.0, tp=8.0, gamma=0.5)),
     "waves.gamma"),
    (dict(depth=10.0, waves=SpectralSea(SpectrumKind.JONSWAP, hs=1.0, tp=8.0,
                                        n_directions=5)), "waves.spreading_s"),
])
def test_environment_input_errors(kw, field):
    with pytest.raises(InputError) as exc:
        make_environment(rho=1025.0, g=9.81, **kw)
    assert exc.value.field == field
