"""Linear (Airy) kinematics: validation-refs 5.1 and 5.2, and the boundary-value problem."""

import math

import numpy as np
import pytest

from tetherdyn.current import CurrentProfile
from tetherdyn.enums import CurrentKind, Stretching
from tetherdyn.waves import AiryWave, make_environment

G, RHO = 9.81, 1025.0


def env_airy(a, stretching, heading=0.0, depth=100.0, period=10.0, **kw):
    return make_environment(depth=depth, rho=RHO, g=G, stretching=stretching,
                            waves=AiryWave(height=2 * a, period=period, heading=heading), **kw)


def test_table_5_1():
    # validation-refs 5.1: a = 1 m, T = 10 s, h = 100 m, x = 0, unstretched Airy formulas.
    # Tolerance: the table is printed to 6 decimals, so 5e-7 absolute (half a unit) is the
    # finest meaningful comparison.
    env = env_airy(1.0, Stretching.NONE)
    z = np.array([0.0, -10.0, -50.0])
    k0 = env.kinematics(0.0, 0.0, z, 0.0)
    assert k0[:, 0] == pytest.approx([0.628718, 0.420477, 0.085422], abs=5e-7)
    assert k0[:, 5] == pytest.approx([-0.394784, -0.263818, -0.051792], abs=5e-7)
    k1 = env.kinematics(0.0, 0.0, 0.0, 2.5)
    assert k1[2] == pytest.approx(-0.628319, abs=5e-7)
    assert k1[3] == pytest.approx(-0.395035, abs=5e-7)


def test_table_5_1_closed_form_and_heading():
    # Same formulas written out here, at arbitrary points/times and a 30 deg heading: 1e-12
    # relative to the velocity scale a*omega (round-off in cosh/sinh and the phase).
    a, T, h, beta = 1.3, 8.0, 35.0, math.radians(30)
    env = env_airy(a, Stretching.NONE, heading=beta, depth=h, period=T)
    w = 2 * math.pi / T
    k = env.wave_number
    rng = np.random.default_rng(1)
    x, y = rng.uniform(-50, 50, 40), rng.uniform(-50, 50, 40)
    t = rng.uniform(0, 30, 40)
    th = k * (x * math.cos(beta) + y * math.sin(beta)) - w * t
    eta = a * np.cos(th)
    z = -h + (eta + h) * rng.uniform(0, 1, 40)  # below the surface
    ch = np.cosh(k * (z + h)) / np.sinh(k * h)
    sh = np.sinh(k * (z + h)) / np.sinh(k * h)
    ref = np.column_stack([a * w * ch * np.cos(th) * math.cos(beta),
                           a * w * ch * np.cos(th) * math.sin(beta),
                           a * w * sh * np.sin(th),
                           a * w * w * ch * np.sin(th) * math.cos(beta),
                           a * w * w * ch * np.sin(th) * math.sin(beta),
                           -a * w * w * sh * np.cos(th)])
    got = env.kinematics(x, y, z, t)
    assert np.allclose(got, ref, rtol=0, atol=1e-12 * a * w * w)
    assert np.allclose(env.elevation(x, y, t), eta, rtol=0, atol=1e-12 * a)
    sl = env.slope(x, y, t)
    assert np.allclose(sl[:, 0], -a * k * np.sin(th) * math.cos(beta), atol=1e-13)


def test_table_5_2_wheeler():
    # validation-refs 5.2: a = 2 m, T = 10 s, h = 100 m under the crest (x = 0, t = 0).
    # Printed to 6 decimals -> 5e-7 absolute.
    env = env_airy(2.0, Stretching.WHEELER)
    u = env.kinematics(0.0, 0.0, np.array([2.0, 0.0, -10.0, -50.0]), 0.0)[:, 0]
    assert u == pytest.approx([1.257436, 1.162033, 0.783353, 0.164468], abs=5e-7)
    # Unstretched column, including the exponential "extrapolation" to z = 2 m (NONE).
    env = env_airy(2.0, Stretching.NONE)
    u = env.kinematics(0.0, 0.0, np.array([2.0, 0.0, -10.0, -50.0]), 0.0)[:, 0]
    assert u == pytest.approx([1.362832, 1.257436, 0.840954, 0.170845], abs=5e-7)


def test_linear_taylor_extrapolation():
    # EXTRAPOLATION: u(z) = u(0) + z du/dz(0) above z = 0; du/dz(0) = a w k under the crest
    # (d/dz of a w cosh k(z+h)/sinh kh at z = 0). Reference values from table 5.2
    # (u(0) = 1.257436) and the closed form.
    env = env_airy(2.0, Stretching.EXTRAPOLATION)
    k, w = env.wave_number, 2 * math.pi / 10.0
    dudz = 2.0 * w * k
    u = env.kinematics(0.0, 0.0, np.array([1.0, 2.0, -10.0]), 0.0)[:, 0]
    assert u[0] == pytest.approx(1.257436 + 1.0 * dudz, abs=5e-7)  # table precision
    assert u[1] == pytest.approx(1.257436 + 2.0 * dudz, abs=5e-7)
    assert u[2] == pytest.approx(0.840954, abs=5e-7)  # linear profile below z = 0
    assert np.all(env.kinematics(0.0, 0.0, 2.01, 0.0) == 0.0)  # above the crest: in air


def test_boundary_value_problem_by_finite_differences():
    # The field satisfies Laplace's equation (continuity), irrotationality, the bed condition,
    # and the linearized kinematic (eta_t = w) and dynamic (u_t + g eta_x = 0, the x-derivative
    # of phi_t + g eta = 0) free-surface conditions at z = 0. Central differences with step
    # d = 1e-4 m/s: truncation ~ (k d)^2 ~ 1e-11 relative, rounding ~ eps/d*L ~ 1e-10;
    # tolerance 1e-7 relative to the scale of each derivative.
    a, T, h = 0.05, 7.0, 30.0
    env = env_airy(a, Stretching.NONE, heading=0.4, depth=h, period=T)
    w, k = 2 * math.pi / T, env.wave_number
    d = 1e-4

    def u(x, y, z, t):
        return env.kinematics(x, y, z, t)[:3]

    rng = np.random.default_rng(7)
    for _ in range(8):
        x, y, t = rng.uniform(-40, 40), rng.uniform(-40, 40), rng.uniform(0, 20)
        z = rng.uniform(-h, -a)
        scale = a * w * k
        dux = (u(x + d, y, z, t)[0] - u(x - d, y, z, t)[0]) / (2 * d)
        duy = (u(x, y + d, z, t)[1] - u(x, y - d, z, t)[1]) / (2 * d)
        dwz = (u(x, y, z + d, t)[2] - u(x, y, z - d, t)[2]) / (2 * d)
        assert abs(dux + duy + dwz) < 1e-7 * scale
        dwx = (u(x + d, y, z, t)[2] - u(x - d, y, z, t)[2]) / (2 * d)
        duz = (u(x, y, z + d, t)[0] - u(x, y, z - d, t)[0]) / (2 * d)
        assert abs(dwx - duz) < 1e-7 * scale
        # bed
        assert abs(u(x, y, -h, t)[2]) < 1e-15
        # free surface at z = 0 (linearized, small amplitude)
        de = (env.elevation(x, y, t + d) - env.elevation(x, y, t - d)) / (2 * d)
        # the point z = 0 is in the fluid only under a crest; the linear conditions are on
        # the mean level, so evaluate with NONE stretching where eta > 0
        if env.elevation(x, y, t) >= 0.0:
            kin = env.kinematics(x, y, 0.0, t)
            assert abs(de - kin[2]) < 1e-7 * a * w
            dex = (env.elevation(x + d, y, t) - env.elevation(x - d, y, t)) / (2 * d)
            dey = (env.elevation(x, y + d, t) - env.elevation(x, y - d, t)) / (2 * d)
            assert abs(kin[3] + G * dex) < 1e-7 * a * w * w
            assert abs(kin[4] + G * dey) < 1e-7 * a * w * w


@pytest.mark.parametrize("stretching", list(Stretching))
def test_accelerations_match_finite_differences(stretching):
    # Local acceleration = d/dt of the returned velocity at a fixed point; material
    # acceleration = du/dt + (u.grad)u with the gradient taken numerically from the returned
    # field (current and heading included, points above z = 0 under crests included).
    # Central differences, step 1e-5 (s, m): truncation ~1e-10 relative; tolerance 1e-6 of
    # the acceleration scale a w^2 covers rounding (eps*|u|/step ~ 1e-11 * |u|).
    a, T, h = 1.5, 9.0, 40.0
    env = make_environment(
        depth=h, rho=RHO, g=G, stretching=stretching, ramp_duration=20.0,
        waves=AiryWave(height=2 * a, period=T, heading=0.7),
        current=CurrentProfile(CurrentKind.POWER_LAW, speed=0.8, heading=-0.3))
    w = 2 * math.pi / T
    scale = a * w * w
    d = 1e-5
    rng = np.random.default_rng(3)
    n = 0
    while n < 10:
        x, y, t = rng.uniform(-30, 30), rng.uniform(-30, 30), rng.uniform(5, 40)
        eta = env.elevation(x, y, t)
        z = rng.uniform(-h + 1, eta - 0.01)
        kin = env.kinematics(x, y, z, t)

        def vel(xx, yy, zz, tt):
            return env.kinematics(xx, yy, zz, tt)[:3]

        dudt = (vel(x, y, z, t + d) - vel(x, y, z, t - d)) / (2 * d)
        assert np.allclose(kin[3:], dudt, rtol=0, atol=1e-6 * scale)
        grad = np.column_stack([(vel(x + d, y, z, t) - vel(x - d, y, z, t)) / (2 * d),
                                (vel(x, y + d, z, t) - vel(x, y - d, z, t)) / (2 * d),
                                (vel(x, y, z + d, t) - vel(x, y, z - d, t)) / (2 * d)])
        total = dudt + grad @ kin[:3]
        assert np.allclose(env.total_acceleration(x, y, z, t), total, rtol=0,
                           atol=1e-6 * scale)
        n += 1


@pytest.mark.parametrize("k, h, zs", [
    (0.04, 50.0, -50.0), (0.04, 50.0, -20.0), (0.4, 50.0, 0.3), (1.0, 10.0, -3.0),
])
def test_depth_ratios_match_the_hyperbolic_functions(k, h, zs):
    # Reference: cosh k(zs+h)/sinh kh and sinh k(zs+h)/sinh kh evaluated directly (no overflow
    # at these kh). 1e-13: a few ulp of the two exponentials and one division.
    from tetherdyn.waves.linear_kernels import depth_ratios

    ch, sh = depth_ratios(k, zs, h)
    assert ch == pytest.approx(math.cosh(k * (zs + h)) / math.sinh(k * h), rel=1e-13)
    assert sh == pytest.approx(math.sinh(k * (zs + h)) / math.sinh(k * h), rel=1e-13,
                               abs=1e-15)


@pytest.mark.parametrize("k, h, zs", [(1.0, 2000.0, -600.0), (0.5, 5000.0, -1400.0)])
def test_depth_ratios_deep_points_do_not_overflow(k, h, zs):
    # kh = 2000-2500: cosh and sinh overflow. There both ratios are exp(k zs) (the other
    # exponential, exp(-k(zs + 2h)), is below 1e-300 of it), and exp(k zs) < 1e-250 takes the
    # ratios' second branch (the quotient exp(-2kh)/exp(k zs) would be 0/0).
    from tetherdyn.waves.linear_kernels import depth_ratios

    ch, sh = depth_ratios(k, zs, h)
    assert math.isfinite(ch) and math.isfinite(sh)
    assert ch == pytest.approx(math.exp(k * zs), rel=1e-13)
    assert sh == pytest.approx(math.exp(k * zs), rel=1e-13)
