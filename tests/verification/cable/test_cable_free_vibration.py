"""Small-amplitude free vibration of cables from time-domain runs vs closed forms.

References (validation-refs.md section 2): heavy hanging chain (Bernoulli/Rayleigh, Bessel zeros),
taut string, shallow sagging cable (Irvine & Caughey 1974). The line is excited by a short
tabulated pulse of one end, which then stays fixed; frequencies are fitted to a displacement
record (variable-projection least squares started from FFT peaks). alpha = 0.5 (no numerical
damping), no fluid (rho = 0).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq, least_squares

from tetherdyn.cable import (
    ElasticLaw,
    FixedEnd,
    ForceEnd,
    LineRunOptions,
    LineType,
    TabulatedMotion,
    simulate_line,
)
from tetherdyn.waves.field import empty_env

G = 9.81


def _fit_frequencies(t: np.ndarray, x: np.ndarray, n: int, guesses=None) -> np.ndarray:
    """Angular frequencies of the n strongest sinusoids in x(t) [rad/s]."""
    x = x - x.mean()
    x = x / np.max(np.abs(x))  # normalized: the fit must not stop on a tiny signal
    if guesses is None:
        nfft = 64 * t.size
        spec = np.abs(np.fft.rfft(x * np.hanning(t.size), nfft))
        om = 2 * np.pi * np.fft.rfftfreq(nfft, t[1] - t[0])
        peaks = [
            i for i in range(1, spec.size - 1) if spec[i] > spec[i - 1] and spec[i] >= spec[i + 1]
        ]
        # the n lowest-frequency peaks that stand out (> 5 % of the largest)
        peaks = [i for i in peaks if spec[i] > 0.05 * spec.max()][:n]
        guesses = om[peaks]

    def resid(w):
        basis = np.column_stack(
            [np.ones_like(t)] + [f(wi * t) for wi in w for f in (np.cos, np.sin)]
        )
        coef, *_ = np.linalg.lstsq(basis, x, rcond=None)
        return basis @ coef - x

    sol = least_squares(
        resid, np.asarray(guesses, dtype=float), x_scale=0.01, xtol=1e-14, ftol=1e-14
    )
    return np.sort(sol.x)


def _trapezoidal(w: np.ndarray, dt: float) -> np.ndarray:
    """Frequency the trapezoidal rule (alpha = 1/2) gives for an oscillator of frequency w:
    T_dt/T = (w dt/2)/arctan(w dt/2) (validation-refs 6.1, closed form)."""
    return 2.0 / dt * np.arctan(np.asarray(w) * dt / 2.0)


def _pulse(p0, direction, amp, t_end):
    """End held at p0 except a smooth bump of amplitude amp along direction for t in [0, t_end]."""
    ts = np.linspace(0.0, t_end, 41)
    bump = amp * np.sin(np.pi * ts / t_end) ** 2
    pos = np.asarray(p0)[None, :] + bump[:, None] * np.asarray(direction)[None, :]
    return TabulatedMotion(ts, pos)


@pytest.mark.slow
def test_taut_string_frequencies():
    # validation-refs 2(b): T = 1000 N, m = 2 kg/m, L = 50 m
    # -> f_n = 0.223607, 0.447214, 0.670820 Hz
    # EA = 1e6: the static strain 1e-3 shifts f by 1/sqrt(1 + eps) ~ 5e-4; a stiffer line would
    # turn the pulse's geometric stretch into a large tension change (nonlinear string)
    t0, m, length, ea = 1000.0, 2.0, 50.0, 1e6
    lt = LineType(0.01, m, 0.0, 0.0, 0.0, law=ElasticLaw(ea), weight_per_length=0.0)
    env = empty_env(100.0, 0.0, G)
    p0 = np.array([0.0, 0.0, -10.0])
    p1 = np.array([length * (1 + t0 / ea), 0.0, -10.0])
    # pulse off-centre (at the end) so that modes 1-3 are all excited
    run = simulate_line(lt, length, env, FixedEnd(p0), _pulse(p1, [0, 1, 0], 1e-3, 0.5), dt=0.04,
                        duration=25.0, options=LineRunOptions(n_points=41, tol=1e-10))
    assert run.status == 0
    sel = run.shape_time > 1.0
    y = run.shape_position[sel, 7, 1]  # s = 8.75 m, no node of modes 1-3
    w = _fit_frequencies(run.shape_time[sel], y, 3)
    ref = _trapezoidal(2 * np.pi * np.array([0.223607, 0.447214, 0.670820]), 0.04)
    # 1 %: the brief's tolerance, against the closed form corrected for the trapezoidal rule's
    # period elongation; remaining known bias: stretch 1/sqrt(1+eps) ~ 5e-4
    np.testing.assert_allclose(w, ref, rtol=1e-2)


@pytest.mark.slow
def test_hanging_chain_frequencies():
    # validation-refs 2(a): L = 10 m -> w = 1.190935, 2.733693, 4.285562 rad/s (free lower end)
    length, m = 10.0, 1.0
    lt = LineType(0.01, m, 0.0, 0.0, 0.0, law=ElasticLaw(1e8))
    env = empty_env(100.0, 0.0, G)
    # the free end needs T > 0: a tip force f = 1e-3 m g L. It acts like a massless extension
    # x0 = f/(m g) = 1e-3 L, shifting w by at most x0/(2L) = 5e-4 (w ~ L^-1/2)
    f_tip = 1e-3 * m * G * length
    top = np.array([0.0, 0.0, -1.0])
    run = simulate_line(lt, length, env, ForceEnd([0.0, 0.0, -f_tip]),
                        _pulse(top, [1, 0, 0], 1e-3, 0.6), dt=0.04, duration=30.0,
                        options=LineRunOptions(n_points=41, tol=1e-10))
    assert run.status == 0
    sel = run.shape_time > 1.0
    x = run.shape_position[sel, 0, 0]  # the free tip
    w = _fit_frequencies(run.shape_time[sel], x, 3)
    ref = _trapezoidal(np.array([1.190935, 2.733693, 4.285562]), 0.04)
    # 1 %: brief's tolerance, against the closed form with the trapezoidal elongation applied;
    # expected bias: tip force <= 5e-4
    np.testing.assert_allclose(w, ref, rtol=1e-2)


def _level_span_length(span: float, h: float, w: float, ea: float) -> float:
    """Unstretched length of a level elastic catenary with horizontal tension h (Irvine 1981)."""
    return brentq(
        lambda ell: 2 * h / w * math.asinh(w * ell / (2 * h)) + h * ell / ea - span,
        0.5 * span,
        2.0 * span,
        xtol=1e-13,
    )


def _irvine_caughey(span, m, h, ea):
    """(lambda^2, symmetric w1, antisymmetric w1, out-of-plane w1) of Irvine & Caughey (1974)."""
    d = m * G * span**2 / (8 * h)
    le = span * (1 + 8 * (d / span) ** 2)
    lam2 = (m * G * span / h) ** 2 * span / (h * le / ea)
    c = math.sqrt(h / m) / span
    wb = brentq(
        lambda x: math.tan(x / 2) - x / 2 + 4 / lam2 * (x / 2) ** 3,
        1.0001 * math.pi,
        2.9999 * math.pi,
    )
    return lam2, wb * c, 2 * math.pi * c, math.pi * c


@pytest.mark.slow
@pytest.mark.parametrize(
    ("sag_ratio", "lam2", "wbar_sym_table"),
    [(0.02, 400.0, 8.877715), (0.015, 2 * math.pi**2, 5.036995)],
)
def test_sagging_cable_frequencies(sag_ratio, lam2, wbar_sym_table):
    # validation-refs 2(c), table of roots: lambda^2 = 400 (above 4 pi^2: the symmetric mode
    # lies above the first antisymmetric one) and 2 pi^2 (below: symmetric below antisymmetric).
    # Span 100 m, m = 10 kg/m; H from the sag ratio d/L, EA from lambda^2. Small sag ratios:
    # the theory is a shallow-sag linearization (at d/L = 0.061, the printed dimensional
    # example, the in-plane modes came out 2.3 % low, within its "few per cent" caveat).
    span, m = 100.0, 10.0
    w = m * G
    h = w * span**2 / (8 * sag_ratio * span)
    le = span * (1 + 8 * sag_ratio**2)
    ea = lam2 * h * le / ((w * span / h) ** 2 * span)
    lam2_c, w_sym, w_anti, w_out = _irvine_caughey(span, m, h, ea)
    assert lam2_c == pytest.approx(lam2, rel=1e-9)
    # our root finder reproduces the published table (6 decimals)
    assert w_sym / (math.sqrt(h / m) / span) == pytest.approx(wbar_sym_table, abs=2e-6)
    length = _level_span_length(span, h, w, ea)
    lt = LineType(0.01, m, 0.0, 0.0, 0.0, law=ElasticLaw(ea))
    env = empty_env(200.0, 0.0, G)
    p0 = np.array([0.0, 0.0, -10.0])
    p1 = np.array([span, 0.0, -10.0])
    # tiny pulse: the symmetric mode stretches the cable (that is what lambda^2 measures), so
    # the response must stay small against H/EA for the linear theory to apply
    pulse = _pulse(p1, [0.0, 0.3, 1.0], 1e-4, 0.4)
    run = simulate_line(lt, length, env, FixedEnd(p0), pulse, dt=0.04, duration=25.0,
                        options=LineRunOptions(n_points=41, tol=1e-10))
    assert run.status == 0
    # static horizontal tension is the H of the closed form (same catenary)
    assert abs(run.tension_start[0, 0]) == pytest.approx(h, rel=1e-6)
    sel = run.shape_time > 1.0
    t = run.shape_time[sel]
    z = run.shape_position[sel, 10, 2]
    y = run.shape_position[sel, 10, 1]
    ref_in = _trapezoidal(sorted([w_sym, w_anti]), 0.04)
    ref_out = _trapezoidal([w_out], 0.04)
    w_in = _fit_frequencies(t, z, 2, guesses=1.03 * ref_in)  # seeds off the answer
    w_o = _fit_frequencies(t, y, 1, guesses=0.97 * ref_out)
    # 1 %: brief's tolerance, with the trapezoidal elongation applied to the closed form; the
    # remaining difference is the shallow-sag approximation of the theory (~(d/L)^2 scale)
    np.testing.assert_allclose(w_in, ref_in, rtol=1e-2)
    np.testing.assert_allclose(w_o, ref_out, rtol=1e-2)
