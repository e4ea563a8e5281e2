"""The local first-order expansion of a many-component sea (tetherdyn.waves.local_expansion).

The reference everywhere is the exact linear sum (``fluid_kinematics``, itself verified against
Airy theory in tests/verification/waves) and Taylor's remainder bound, computed here from the
component table.
"""

import math

import numpy as np
import pytest

from tetherdyn.current import CurrentProfile
from tetherdyn.enums import CurrentKind, SpectrumKind, Stretching
from tetherdyn.waves import AiryWave, SpectralSea, StreamFunctionWave, make_environment
from tetherdyn.waves.field import X_RADIUS, fluid_kinematics
from tetherdyn.waves.local_expansion import (
    EXPANSION_TOL,
    M_R,
    M_T,
    MEMO_WIDTH,
    SLOT_WIDTH,
    clear_memo,
    expanded_kinematics,
)

H = 50.0
T = 100.0  # s, a time level past the ramp


def sea(stretching=Stretching.WHEELER):
    return make_environment(
        depth=H, rho=1025.0, g=9.81, stretching=stretching, ramp_duration=20.0,
        waves=SpectralSea(SpectrumKind.JONSWAP, hs=3.0, tp=9.0, gamma=3.3, heading=0.5,
                          seed=2024, n_components=200, f_min=0.04, f_max=0.5),
        current=CurrentProfile(CurrentKind.POWER_LAW, speed=1.0, heading=1.0))


def bounds(env):
    """Largest wave velocity and acceleration the sea can produce (sums of amplitudes)."""
    c = env.kernel.comp
    a, w, k = np.abs(c[:, 0]), c[:, 1], c[:, 2]
    coth = 1.0 / np.tanh(k * H)
    return float(np.sum(a * w * coth)), float(np.sum(a * w * w * coth))


def memo():
    m = np.zeros((1, MEMO_WIDTH))
    clear_memo(m, 0)
    return m


def anchor_of(m):
    """(time level, anchor) of the slot anchored last."""
    b = 1 + int(m[0, 0]) * SLOT_WIDTH
    return m[0, b + M_T], m[0, b + M_R:b + M_R + 3].tolist()


def exact(env, p, t=T):
    return np.array(fluid_kinematics(env.kernel, p[0], p[1], max(p[2], -H), t))


def expanded(env, m, p, t=T):
    ok, u, g, ga = expanded_kinematics(env.kernel, m, 0, 0, p[0], p[1], p[2], t)
    return ok, np.array(u), np.array(g), np.array(ga)


@pytest.mark.parametrize("stretching", [Stretching.WHEELER, Stretching.EXTRAPOLATION])
@pytest.mark.parametrize("z0", [-45.0, -20.0, -8.0])
def test_within_its_radius_the_expansion_meets_taylors_bound(z0, stretching):
    # |u - u_T| <= eps V at |r - r0| <= R by the choice of R (module docstring); the bound sums
    # every amplitude, so the error seen is far below it. Halving the distance must divide the
    # error by about 4 (first-order expansion: remainder ~ d^2; 2.5-6 allows for the
    # forward-difference gradient's own O(k d_fd) error and for round-off).
    env = sea(stretching)
    rad = env.kernel.rpar[X_RADIUS]
    v_max, a_max = bounds(env)
    assert 0.01 < rad < 0.1  # 3.1 cm for this sea (docstring): it is on
    rng = np.random.default_rng(7)
    r0 = np.array([12.0, -30.0, z0])
    m = memo()
    ok, u0, _, _ = expanded(env, m, r0)
    assert ok
    assert np.allclose(u0, exact(env, r0), rtol=0, atol=1e-13)  # at the anchor: exact
    errs = {}
    for frac in (0.99, 0.495):  # just inside R (a point at R exactly may round outside)
        worst = np.zeros(2)
        for _ in range(40):
            d = rng.normal(size=3)
            p = r0 + frac * rad * d / np.linalg.norm(d)
            ok, u, _, _ = expanded(env, m, p)
            assert ok and anchor_of(m)[1] == r0.tolist()  # no re-anchoring within R
            e = np.abs(u - exact(env, p))
            worst = np.maximum(worst, [e[:3].max(), e[3:].max()])
        errs[frac] = worst
    assert errs[0.99][0] <= EXPANSION_TOL * v_max
    assert errs[0.99][1] <= EXPANSION_TOL * a_max
    assert errs[0.99][0] > 0.0  # the expansion is in use, not a pass-through
    ratio = errs[0.99] / errs[0.495]
    assert np.all((ratio > 2.5) & (ratio < 6.0)), ratio


def test_gradients_are_the_fields_own():
    # G and G_a against central differences of the exact field, step 1e-3 m. Both differences
    # are good to ~1e-6 of the largest entry (truncation k d_fd / 2 = 5e-7 for the expansion's
    # forward step 1e-6 m, (k h)^2 / 6 = 2e-7 for this one, at k <= 1/m; round-off ~1e-10):
    # tolerance 1e-5 of the largest entry.
    env = sea()
    r0 = np.array([5.0, 4.0, -12.0])
    ok, _, g, ga = expanded(env, memo(), r0)
    assert ok
    h = 1e-3
    cols = []
    for j in range(3):
        dp = np.zeros(3)
        dp[j] = h
        cols.append((exact(env, r0 + dp) - exact(env, r0 - dp)) / (2 * h))
    ref = np.array(cols).T  # (6, 3): rows u_i then a_i, column j = d/dx_j
    # the current's gradient is not part of the expansion's (wave) gradients
    from tetherdyn.current.profile import profile_speed
    cur = env.kernel
    _, du = profile_speed(int(cur[0][2]), cur[1][12], cur[1][13], H, cur[4], r0[2])
    ref[0, 2] -= du * cur[1][10]
    ref[1, 2] -= du * cur[1][11]
    scale = np.abs(ref[:3]).max(), np.abs(ref[3:]).max()
    assert np.allclose(g.reshape(3, 3), ref[:3], rtol=0, atol=1e-5 * scale[0])
    assert np.allclose(ga.reshape(3, 3), ref[3:], rtol=0, atol=1e-5 * scale[1])


def test_beyond_the_radius_or_at_another_time_it_re_anchors():
    # A fresh anchor is an exact evaluation (1e-13 m/s: the same sum, another call order).
    env = sea()
    rad = env.kernel.rpar[X_RADIUS]
    m = memo()
    r0 = np.array([0.0, 0.0, -25.0])
    expanded(env, m, r0)
    p = r0 + np.array([1.5 * rad, 0.0, 0.0])
    ok, u, _, _ = expanded(env, m, p)
    assert ok and anchor_of(m)[1] == p.tolist()
    assert np.allclose(u, exact(env, p), rtol=0, atol=1e-13)
    ok, u, _, _ = expanded(env, m, p, t=T + 0.2)
    assert ok and anchor_of(m)[0] == T + 0.2
    assert np.allclose(u, exact(env, p, T + 0.2), rtol=0, atol=1e-13)


def test_near_the_surface_and_in_air_the_field_is_evaluated_exactly():
    # Within R (1 + S) of the free surface a point within R of the anchor could be in air:
    # the expansion declines (ok False) and the caller evaluates the field exactly.
    env = sea()
    rad = env.kernel.rpar[X_RADIUS]
    x, y = 3.0, 7.0
    eta = float(env.elevation(x, y, T))
    for z in (eta - 0.5 * rad, eta + 0.1):
        ok, _, _, _ = expanded(env, memo(), (x, y, z))
        assert not ok
    ok, _, _, _ = expanded(env, memo(), (x, y, eta - 2.0))
    assert ok


def test_below_the_seabed_it_is_the_clipped_field():
    # The field below the seabed is the field at it (fluid_kinematics' convention), and the
    # clipped field does not depend on z: zero z column of the gradients.
    env = sea()
    m = memo()
    ok, u, g, ga = expanded(env, m, (1.0, 2.0, -H - 0.004))
    assert ok
    assert np.allclose(u, exact(env, (1.0, 2.0, -H)), rtol=0, atol=1e-13)
    assert np.all(g.reshape(3, 3)[:, 2] == 0.0) and np.all(ga.reshape(3, 3)[:, 2] == 0.0)


def test_regular_and_fourier_waves_are_never_expanded():
    # One component (Airy) or a Fourier wave: the bookkeeping would cost what it saves.
    airy = make_environment(depth=H, rho=1025.0, g=9.81, waves=AiryWave(height=2.0, period=8.0))
    assert airy.kernel.rpar[X_RADIUS] == 0.0
    sf = make_environment(depth=H, rho=1025.0, g=9.81,
                          waves=StreamFunctionWave(height=4.0, period=9.0, order=12))
    for env in (airy, sf):
        ok, _, _, _ = expanded(env, memo(), (0.0, 0.0, -20.0))
        assert not ok
    assert math.isfinite(sea().kernel.rpar[X_RADIUS])


def test_two_places_in_turn_keep_both_expansions():
    # A step's iterations alternate between two places (a start guess and the line of the
    # iteration before): both stay anchored, so coming back to the first re-uses its expansion.
    env = sea()
    rad = env.kernel.rpar[X_RADIUS]
    m = memo()
    a = np.array([2.0, 1.0, -30.0])
    b = a + np.array([0.0, 5.0 * rad, 0.0])
    expanded(env, m, a)
    expanded(env, m, b)
    before = m.copy()
    ok, u, _, _ = expanded(env, m, a + 0.5 * rad)
    assert ok and np.array_equal(m, before, equal_nan=True)  # no new anchor
    v_max, _ = bounds(env)
    assert np.max(np.abs(u - exact(env, a + 0.5 * rad))[:3]) <= EXPANSION_TOL * v_max
