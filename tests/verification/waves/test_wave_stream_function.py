"""Stream-function and Stokes-5 waves: FOURIER reference values (validation-refs 5.3), raschii
side by side, breaking-limit refusal."""

import math

import numpy as np
import pytest
import raschii

from tetherdyn.errors import InputError
from tetherdyn.waves import Stokes5Wave, StreamFunctionWave, make_environment


def fourier_case(depth, g, order=20, heading=0.0):
    # FOURIER's shipped test wave: H/d = 0.3, T sqrt(g/d) = 10, zero Eulerian current.
    period = 10.0 * math.sqrt(depth / g)
    return make_environment(depth=depth, rho=1025.0, g=g,
                            waves=StreamFunctionWave(height=0.3 * depth, period=period,
                                                     heading=heading, order=order))


@pytest.fixture(scope="module")
def dimensional():
    return fourier_case(1.0, 9.81)


@pytest.mark.parametrize("depth, g, order", [(1.0, 9.81, 20), (1.0, 1.0, 16), (50.0, 9.81, 20)])
def test_fourier_reference_values(depth, g, order):
    # validation-refs 5.3 [published FOURIER output, N = 20]; the program prints 4 decimals,
    # so +-1e-4 on the non-dimensional quantities (with N >= 16), as stated there. Run
    # dimensionally (d = 1 m and d = 50 m with g = 9.81) and non-dimensionally (d = g = 1):
    # Froude similarity makes the non-dimensional answers identical.
    env = fourier_case(depth, g, order)
    sq = math.sqrt(g * depth)
    assert env.wave_length / depth == pytest.approx(9.6897, abs=1e-4)
    assert env.celerity / sq == pytest.approx(0.9690, abs=1e-4)
    assert env.wave_number * depth == pytest.approx(0.6484, abs=1e-4)
    assert env.crest_height / depth == pytest.approx(0.1961, abs=1e-4)
    assert env.trough_depth / depth == pytest.approx(-0.1039, abs=1e-4)
    # also from the elevation kernel itself, at the crest (x=0, t=0) and trough (x = L/2)
    assert env.elevation(0.0, 0.0, 0.0) / depth == pytest.approx(0.1961, abs=1e-4)
    assert env.elevation(env.wave_length / 2, 0.0, 0.0) / depth == pytest.approx(-0.1039,
                                                                                  abs=1e-4)
    eta_c = env.elevation(0.0, 0.0, 0.0)
    eta_t = env.elevation(env.wave_length / 2, 0.0, 0.0)
    crest = env.kinematics(0.0, 0.0, np.array([-depth, eta_c]), 0.0)[:, 0] / sq
    trough = env.kinematics(env.wave_length / 2, 0.0, np.array([-depth, eta_t]), 0.0)[:, 0] / sq
    assert crest == pytest.approx([0.1424, 0.2247], abs=1e-4)
    assert trough == pytest.approx([-0.0974, -0.1052], abs=1e-4)
    assert 2 * math.pi / env.fourier.omega == pytest.approx(10.0 * math.sqrt(depth / g),
                                                            rel=1e-10)  # secant tolerance


def test_against_raschii_fields(dimensional):
    # Our kernels evaluate the same Fourier series as raschii's own FentonWave (built here
    # independently at our wave length): agreement to round-off; 1e-8 relative to the
    # velocity (acceleration) scale as required, at many points and phases.
    env = dimensional
    w = raschii.FentonWave(height=0.3, depth=1.0, length=env.wave_length, N=20, g=9.81)
    rng = np.random.default_rng(11)
    n = 300
    x = rng.uniform(-2 * env.wave_length, 2 * env.wave_length, n)
    t = rng.uniform(0.0, 5 * env.period, n)
    eta_r = np.array([w.surface_elevation(xi, ti) for xi, ti in zip(x, t, strict=True)]) - 1.0
    eta = env.elevation(x, 0.0, t)
    assert np.allclose(eta, eta_r, rtol=0, atol=1e-12)
    z = -1.0 + (eta + 1.0) * rng.uniform(0.0, 0.999, n)
    kin = env.kinematics(x, 0.0, z, t)
    vel = np.array([w.velocity(xi, zi + 1.0, ti, all_points_wet=True)
                    for xi, zi, ti in zip(x, z, t, strict=True)])
    acc = np.array([w.acceleration(xi, zi + 1.0, ti, all_points_wet=True)
                    for xi, zi, ti in zip(x, z, t, strict=True)])
    vs, as_ = np.abs(vel).max(), np.abs(acc).max()
    assert np.allclose(kin[:, [0, 2]], vel, rtol=0, atol=1e-8 * vs)
    assert np.allclose(kin[:, [3, 5]], acc, rtol=0, atol=1e-8 * as_)
    assert np.all(kin[:, [1, 4]] == 0.0)


def test_heading_rotates_the_field(dimensional):
    # A heading beta rotates the horizontal plane: the field at R(beta)p equals R(beta) times
    # the field at p of the beta = 0 wave (exact up to round-off in the rotated phase, 1e-12).
    beta = 1.1
    env = fourier_case(1.0, 9.81, heading=beta)
    x0, z0, t0 = 2.3, -0.4, 0.7
    ref = dimensional.kinematics(x0, 0.0, z0, t0)
    got = env.kinematics(x0 * math.cos(beta), x0 * math.sin(beta), z0, t0)
    assert got[0] == pytest.approx(ref[0] * math.cos(beta), abs=1e-12)
    assert got[1] == pytest.approx(ref[0] * math.sin(beta), abs=1e-12)
    assert got[2] == pytest.approx(ref[2], abs=1e-12)
    assert got[3] == pytest.approx(ref[3] * math.cos(beta), abs=1e-12)


def test_total_acceleration_is_material_derivative(dimensional):
    # Du/Dt of the exact steady wave: for a wave of permanent form u(x - ct, z), so
    # Du/Dt = (u - c) du/dx + w du/dz; check against central differences of the returned
    # velocity (step 1e-6 m: truncation 1e-12 k^2, rounding 1e-10): 1e-6 of g.
    env = dimensional
    c = env.celerity
    d = 1e-6
    for x, z in [(0.1, -0.5), (2.0, -0.05), (4.0, -0.9), (7.5, 0.0)]:
        u = env.kinematics(x, 0.0, z, 0.0)
        ux = (env.kinematics(x + d, 0.0, z, 0.0) - env.kinematics(x - d, 0.0, z, 0.0)) / (2 * d)
        uz = (env.kinematics(x, 0.0, z + d, 0.0) - env.kinematics(x, 0.0, z - d, 0.0)) / (2 * d)
        ref_x = (u[0] - c) * ux[0] + u[2] * uz[0]
        ref_z = (u[0] - c) * ux[2] + u[2] * uz[2]
        a = env.total_acceleration(x, 0.0, z, 0.0)
        assert a[0] == pytest.approx(ref_x, abs=1e-6 * 9.81)
        assert a[2] == pytest.approx(ref_z, abs=1e-6 * 9.81)


def test_zero_above_surface(dimensional):
    env = dimensional
    eta = env.elevation(0.0, 0.0, 0.0)
    assert np.all(env.kinematics(0.0, 0.0, eta + 1e-9, 0.0) == 0.0)
    assert np.all(env.total_acceleration(0.0, 0.0, eta + 1e-9, 0.0) == 0.0)


def test_breaking_limit_refused():
    # Fenton's (1990) fit gives H_max/d = 0.706 at L/d = 9.69 (validation-refs 5.3), so H/d =
    # 0.75 at the same period is beyond the limit. In deep water the highest wave has
    # H/L = 0.141 with L = 1.092 L_linear, i.e. H = 0.154 L_linear: H = 0.17 L_linear is
    # beyond it whatever the nonlinear length.
    with pytest.raises(InputError) as exc:
        make_environment(depth=1.0, rho=1025.0, g=9.81,
                         waves=StreamFunctionWave(height=0.75, period=10 / math.sqrt(9.81)))
    assert exc.value.field == "waves.height"
    with pytest.raises(InputError) as exc:
        make_environment(depth=200.0, rho=1025.0, g=9.81,
                         waves=StreamFunctionWave(height=0.17 * 9.81 * 36 / (2 * math.pi),
                                                  period=6.0))
    assert exc.value.field == "waves.height"
    with pytest.raises(InputError):
        make_environment(depth=1.0, rho=1025.0, g=9.81,
                         waves=Stokes5Wave(height=0.75, period=10 / math.sqrt(9.81)))


@pytest.mark.parametrize("bad", [dict(height=-1.0, period=5.0), dict(height=1.0, period=0.0),
                                 dict(height=1.0, period=5.0, order=1)])
def test_invalid_regular_inputs(bad):
    with pytest.raises(InputError):
        make_environment(depth=20.0, rho=1025.0, g=9.81, waves=StreamFunctionWave(**bad))


def test_stokes5_against_raschii():
    # Stokes 5 (Fenton 1985) through raschii's coefficients, evaluated by our Fourier kernel:
    # velocities and elevation against raschii.StokesWave at the same length, 1e-8 relative;
    # local acceleration (raschii has none) against a central difference of raschii's
    # velocity in time (step 1e-5 s: truncation ~ (omega dt)^2 ~ 1e-10).
    h, H, T = 30.0, 4.0, 9.0
    env = make_environment(depth=h, rho=1025.0, g=9.81, waves=Stokes5Wave(height=H, period=T))
    w = raschii.StokesWave(height=H, depth=h, length=env.wave_length, N=5, g=9.81)
    assert env.period == pytest.approx(T, rel=1e-10)
    rng = np.random.default_rng(5)
    x = rng.uniform(0, 2 * env.wave_length, 60)
    t = rng.uniform(0, 3 * T, 60)
    eta = env.elevation(x, 0.0, t)
    eta_r = np.array([w.surface_elevation(a, b) for a, b in zip(x, t, strict=True)]) - h
    assert np.allclose(eta, eta_r, rtol=0, atol=1e-10 * H)
    z = -h + (eta + h) * rng.uniform(0, 0.999, 60)
    kin = env.kinematics(x, 0.0, z, t)
    vel = np.array([w.velocity(a, b + h, c, all_points_wet=True)
                    for a, b, c in zip(x, z, t, strict=True)])
    assert np.allclose(kin[:, [0, 2]], vel, rtol=0, atol=1e-8 * np.abs(vel).max())
    dt = 1e-5
    acc = np.array([(w.velocity(a, b + h, c + dt, all_points_wet=True)
                     - w.velocity(a, b + h, c - dt, all_points_wet=True)) / (2 * dt)
                    for a, b, c in zip(x, z, t, strict=True)])
    assert np.allclose(kin[:, [3, 5]], acc, rtol=0, atol=1e-7 * np.abs(acc).max())


def test_default_order_converges(dimensional):
    # order=None picks N from the steepness; the result must agree with the N = 20 solution
    # to FOURIER's printed precision (1e-4 non-dimensional).
    env = fourier_case(1.0, 9.81, order=None)
    assert env.fourier.order >= 16
    assert env.celerity == pytest.approx(dimensional.celerity, rel=1e-4)
    assert env.crest_height == pytest.approx(dimensional.crest_height, abs=1e-4)
