"""Internal axial damping (BA, Kelvin-Voigt) of a line against closed forms.

A straight, weightless taut line without fluid loads between two fixed ends is a Kelvin-Voigt
rod: in the unstretched arc length s, :math:`m u_{tt} = (EA\\,u_s + B_A\\,u_{st})_s` exactly
(the line stays straight, so the strain is :math:`u_s`). Its axial mode n,
:math:`u = q(t)\\sin(k_n s)`, :math:`k_n = n\\pi/L`, obeys :math:`m\\ddot q + B_A k_n^2 \\dot q
+ EA k_n^2 q = 0`: the eigenvalue :math:`\\lambda_n = -\\zeta_n\\omega_n \\pm i\\omega_n
\\sqrt{1-\\zeta_n^2}` with :math:`\\omega_n = k_n\\sqrt{EA/m}` and :math:`\\zeta_n = B_A
\\omega_n/(2 EA)` (the mass-spring :math:`\\zeta = c/(2\\sqrt{k M})` with :math:`k = EA/L`,
:math:`c = B_A/L` is the same law for one lumped mode). The time scheme maps
:math:`\\lambda` to a discrete one in closed form: the trapezoidal rule (alpha = 1/2) to
:math:`\\ln[(1 + h\\lambda/2)/(1 - h\\lambda/2)]/h`, BDF2 to the log of the principal root of
:math:`(3 - 2h\\lambda) z^2 - 4z + 1 = 0`, over h (the line's velocities, accelerations and
strain rates all follow the same rule, so the whole discrete system is the scheme applied to
the rod). The run: one end moved axially by 0.1 m in a half-cosine ramp, then held; the decay
of the modes is fitted to the tension at the other end (three damped modes and a constant,
variable-projection least squares).

Why not a heavy mass on a light line: a line run alone has no end mass (its ends are
positions or forces); the rod's modes need no quasi-static approximation.
"""

from __future__ import annotations

import cmath
import math

import numpy as np
import pytest
from scipy.optimize import least_squares

from tetherdyn.cable import (
    ElasticLaw,
    FixedEnd,
    LineRunOptions,
    LineType,
    PolynomialLaw,
    TableLaw,
    TabulatedMotion,
    simulate_line,
)
from tetherdyn.cable.lumped import lumped_step
from tetherdyn.cable.rhs import set_predictors
from tetherdyn.cable.simulate import prepare_line
from tetherdyn.cable.step import step_constants
from tetherdyn.errors import InputError
from tetherdyn.waves.field import empty_env

L, EA, M = 100.0, 1.0e6, 10.0  # [m], [N], [kg/m]
OMEGA1 = math.pi / L * math.sqrt(EA / M)  # 9.93 rad/s
T1 = 2.0 * math.pi / OMEGA1
ZETA1 = 0.05  # mode 1: mode n has n times this
BA = 2.0 * ZETA1 * EA / OMEGA1  # [N s]
PRE = 1.0  # pretension stretch of the 100 m line [m] (strain 1 %)
STEP = 0.1  # axial end displacement [m]


def rod_eigenvalue(n: int, ba: float = BA) -> complex:
    """lambda_n of the Kelvin-Voigt rod's mode n [1/s] (module docstring)."""
    k = n * math.pi / L
    om = k * math.sqrt(EA / M)
    zeta = ba * om / (2.0 * EA)
    return complex(-zeta * om, om * math.sqrt(1.0 - zeta * zeta))


def discrete_eigenvalue(lam: complex, h: float, scheme: str) -> complex:
    """The continuous-time eigenvalue the time scheme's step of length h reproduces [1/s]."""
    if scheme == "newmark":  # alpha = 1/2: the trapezoidal rule
        z = (1.0 + 0.5 * h * lam) / (1.0 - 0.5 * h * lam)
    else:  # BDF2's principal root
        a, b, c = 3.0 - 2.0 * h * lam, -4.0, 1.0
        disc = cmath.sqrt(b * b - 4.0 * a * c)
        z = max(((-b + disc) / (2 * a), (-b - disc) / (2 * a)), key=lambda r: abs(r))
    return cmath.log(z) / h


def rod_run(ba: float, scheme: str, dt: float, duration: float, law=None):
    """The rod of the module docstring: (time [s], tension at the fixed start end [N], run)."""
    lt = LineType(0.1, M, 0.0, 0.0, 0.0, 0.0, law=law or ElasticLaw(EA),
                  weight_per_length=0.0, ba=ba)
    env = empty_env(200.0, 1025.0, 9.81)
    t_ramp = np.linspace(0.0, T1, 41)
    x = L + PRE + STEP * 0.5 * (1.0 - np.cos(np.pi * t_ramp / T1))
    times = np.append(t_ramp, 2.0 * T1 + 10.0 * duration)
    xs = np.append(x, x[-1])
    table = np.column_stack((xs, np.zeros_like(xs), np.full_like(xs, -50.0)))
    run = simulate_line(lt, L, env, FixedEnd([0.0, 0.0, -50.0]), TabulatedMotion(times, table),
                        dt=dt, duration=duration,
                        options=LineRunOptions(n_points=21, scheme=scheme, alpha=0.5))
    return run.time, np.linalg.norm(run.end_force_start, axis=1), run


def fit_modes(t: np.ndarray, x: np.ndarray, guesses: list[complex]) -> list[complex]:
    """Eigenvalues (sigma + i omega) of a sum of damped sinusoids and a constant fitted to
    x(t) (variable projection: linear amplitudes solved inside the residual)."""
    t = t - t[0]
    x = (x - x.mean()) / np.ptp(x)

    def basis(p):
        cols = [np.ones_like(t)]
        for s, w in zip(p[0::2], p[1::2], strict=True):
            env = np.exp(s * t)
            cols += [env * np.cos(w * t), env * np.sin(w * t)]
        return np.column_stack(cols)

    def resid(p):
        b = basis(p)
        coef, *_ = np.linalg.lstsq(b, x, rcond=None)
        return b @ coef - x

    p0 = np.array([v for g in guesses for v in (g.real, g.imag)])
    sol = least_squares(resid, p0, x_scale=np.abs(p0) * 0.1, xtol=1e-14, ftol=1e-14)
    assert np.sqrt(np.mean(sol.fun**2)) < 1e-3  # the modes and a constant explain it
    return [complex(s, w) for s, w in zip(sol.x[0::2], sol.x[1::2], strict=True)]


@pytest.mark.parametrize("scheme", ["newmark", "bdf2"])
def test_axial_modes_decay_as_the_kelvin_voigt_rod(scheme):
    dt = T1 / 50.0
    t, ten, run = rod_run(BA, scheme, dt, 9.0 * T1)
    assert run.status == 0 and np.all(run.step_status[1:] == 0), run.message
    keep = t >= 2.0 * T1  # after the ramp and one period: modes 4+ decayed to < e^-9
    guesses = [rod_eigenvalue(1), rod_eigenvalue(2), rod_eigenvalue(3)]
    lam1, lam2, _ = fit_modes(t[keep], ten[keep], guesses)
    for n, lam in ((1, lam1), (2, lam2)):
        exact = rod_eigenvalue(n)
        scheme_lam = discrete_eigenvalue(exact, dt, scheme)
        # against the scheme's closed form: 0.1 % of mode 1's decay rate and 0.02 % of its
        # frequency bound the spatial error (collocation order 4 on 20+ substeps: < 1e-5)
        # and the fit's on 7 periods sampled 50 times each (measured 3e-6 and 1e-5 for the
        # two schemes); mode 2, which has decayed to 1/300 of its start by the end of the
        # record and is fitted beside mode 3, 1 % (measured 4e-4 and 1.5e-3)
        tol = 0.001 if n == 1 else 0.01
        assert lam.real == pytest.approx(scheme_lam.real, rel=tol)
        assert lam.imag == pytest.approx(scheme_lam.imag, rel=tol / 5)
        # against the continuum: the scheme's own error, from its closed form, plus the same
        # bound (trapezoidal: 0.13 % of mode 1's decay rate, 0.5 % of mode 2's, at
        # omega h = 2 pi/50 and 4 pi/50; BDF2's numerical damping: 0.5 % and 2 %)
        scheme_err = abs(scheme_lam.real / exact.real - 1.0)
        assert lam.real == pytest.approx(exact.real, rel=tol + scheme_err)
    # the damping ratio of mode 1, zeta = -sigma/|lambda|, and the logarithmic decrement
    # delta = 2 pi zeta / sqrt(1 - zeta^2) it implies (the mass-spring's c / (2 sqrt(k M)))
    zeta = -lam1.real / abs(lam1)
    zeta_scheme = -discrete_eigenvalue(rod_eigenvalue(1), dt, scheme).real / abs(
        discrete_eigenvalue(rod_eigenvalue(1), dt, scheme))
    assert zeta == pytest.approx(zeta_scheme, rel=0.001)  # as the decay rate above


def test_statics_does_not_see_the_damping():
    """Statics has no strain rate: the initial tension is EA (D/L - 1) with or without BA."""
    for ba in (0.0, BA):
        _, ten, _ = rod_run(ba, "newmark", T1 / 50.0, T1 / 50.0)
        # the exact statics of a weightless straight line; 1e-9 of the Newton's tolerance
        assert ten[0] == pytest.approx(EA * PRE / L, rel=1e-9)


@pytest.mark.parametrize(("ba", "law", "words"), [
    (-0.5, None, "damping ratio"),
    (math.nan, None, ">= 0"),
    (math.inf, None, ">= 0"),
    (1e4, PolynomialLaw((1e6, 1e7)), "elastic law only"),
    (1e4, TableLaw(np.array([0.01, 0.02]), np.array([1e4, 3e4])), "elastic law only"),
])
def test_bad_ba_is_refused_by_name(ba, law, words):
    with pytest.raises(InputError) as info:
        LineType(0.1, M, 0.0, 0.0, 0.0, law=law or ElasticLaw(EA), ba=ba)
    assert info.value.field == "line_type.ba"
    assert words in str(info.value)


def test_lumped_fallback_keeps_the_damping():
    """The lumped-mass fallback step (:mod:`tetherdyn.cable.lumped`) with BA: on the rod, a
    chain of S equal links with node masses m h, its modes are the chain's,
    :math:`\\omega_n^h = (2/h)\\sqrt{EA/m}\\sin(n\\pi h/2L)`, with the same proportional
    damping, :math:`\\zeta_n = B_A\\omega_n^h/(2 EA)` (its damping matrix is B_A/EA times its
    stiffness matrix), mapped by the trapezoidal rule as above. Every step is taken by the
    lumped step, driven directly."""
    dt = T1 / 50.0
    lt = LineType(0.1, M, 0.0, 0.0, 0.0, 0.0, law=ElasticLaw(EA), weight_per_length=0.0, ba=BA)
    env = empty_env(200.0, 1025.0, 9.81)
    anchor = np.array([0.0, 0.0, -50.0])
    prep = prepare_line(lt, L, env, FixedEnd(anchor), FixedEnd([L + PRE, 0.0, -50.0]), dt, 21,
                        0.5, scheme="newmark")
    h = np.diff(prep.props.sub_s)
    assert np.ptp(h) < 1e-9 * L  # equal links: the chain's closed form holds
    adt, gam = step_constants(0, dt, 0.5)
    n_steps = round(9.0 * T1 / dt)
    t = np.arange(n_steps + 1) * dt
    ten = np.empty(n_steps + 1)
    ten[0] = np.linalg.norm(prep.state.ynode[0, 3:6])
    end = np.zeros(3)
    for n in range(1, n_steps + 1):
        r = 1.0 if t[n] >= T1 else 0.5 * (1.0 - math.cos(math.pi * t[n] / T1))
        end[:] = (L + PRE + STEP * r, 0.0, -50.0)
        set_predictors(prep.state.hist, adt, gam, 0)
        ok, _, _ = lumped_step(prep.props, env, prep.state, prep.work, t[n], adt, gam, 0,
                               anchor, 0, end, 1e-10)
        assert ok, t[n]
        ten[n] = np.linalg.norm(prep.state.ynode[0, 3:6])
    om_h = [2.0 / h[0] * math.sqrt(EA / M) * math.sin(n * math.pi * h[0] / (2.0 * L))
            for n in (1, 2, 3)]
    chain = [complex(-BA * w * w / (2.0 * EA), w * math.sqrt(1.0 - (BA * w / (2.0 * EA)) ** 2))
             for w in om_h]
    keep = t >= 2.0 * T1
    lam1 = fit_modes(t[keep], ten[keep], chain)[0]
    expected = discrete_eigenvalue(chain[0], dt, "newmark")
    # as the direct method's mode 1 above: 0.1 % of the decay rate, 0.02 % of the frequency
    assert lam1.real == pytest.approx(expected.real, rel=0.001)
    assert lam1.imag == pytest.approx(expected.imag, rel=0.0002)
