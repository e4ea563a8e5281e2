"""JONSWAP / Pierson-Moskowitz spectra (validation-refs 5.4) and their realization."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from tetherdyn.enums import SpectrumKind
from tetherdyn.waves import (
    SpectralSea,
    cos2s_spreading,
    dnv_gamma,
    jonswap,
    make_environment,
    pierson_moskowitz,
    spectral_moment,
)

HS, TP = 4.0, 10.0
WP = 2 * math.pi / TP


def test_pm_peak_value_closed_form():
    # S(wp) = (5/16) Hs^2 e^{-5/4} / wp exactly (validation-refs 5.4): 1e-12 relative
    # (round-off in the power and exp).
    ref = 5 / 16 * HS**2 * math.exp(-1.25) / WP
    assert pierson_moskowitz(WP, HS, TP) == pytest.approx(ref, rel=1e-12)
    assert ref == pytest.approx(2.279933, rel=1e-6)  # the table's printed 7 digits


@pytest.mark.parametrize("gamma, m0, tz, t1, speak", [
    (1.0, 1.000000, 7.1037, 7.7177, 2.279933),
    (2.0, 0.997828, 7.4644, 8.0630, 3.652757),
    (3.3, 1.002416, 7.7740, 8.3433, 4.945712),
    (5.0, 1.000003, 8.0529, 8.5834, 6.134060),
    (7.0, 0.982465, 8.2850, 8.7747, 7.046512),
])
def test_jonswap_table(gamma, m0, tz, t1, speak):
    # validation-refs 5.4 (Hs = 4 m, Tp = 10 s, DNV form with A_gamma, no renormalization).
    # S(wp) printed to 7 significant digits -> 1e-6 relative; m0 printed to 6 decimals ->
    # 1e-6 absolute; Tz, T1 printed to 4 decimals -> 1e-4 s. Moments by adaptive quadrature
    # (scipy.quad over (0.05, inf), split at the peak) of our spectrum function.
    assert jonswap(WP, HS, TP, gamma) == pytest.approx(speak, rel=1e-6)

    def mom(n):
        f = lambda w: w**n * float(jonswap(w, HS, TP, gamma))  # noqa: E731
        return (quad(f, 0.05, WP, limit=200, epsabs=1e-13)[0]
                + quad(f, WP, 4 * WP, limit=200, epsabs=1e-13)[0]
                + quad(f, 4 * WP, np.inf, limit=200, epsabs=1e-13)[0])

    m0q, m1q, m2q = mom(0), mom(1), mom(2)
    assert m0q == pytest.approx(m0, abs=1e-6)
    assert 2 * math.pi * math.sqrt(m0q / m2q) == pytest.approx(tz, abs=1e-4)
    assert 2 * math.pi * m0q / m1q == pytest.approx(t1, abs=1e-4)
    # 4 sqrt(m0) within 1 % of Hs with A_gamma (no renormalization) for gamma <= 7.
    assert 4 * math.sqrt(m0q) == pytest.approx(HS, rel=0.01)


def test_peak_at_tp():
    # The maximum of S is at wp: on a grid of step 1e-5 wp the argmax is within one step.
    w = np.linspace(0.5 * WP, 2 * WP, 150001)
    for gamma in (1.0, 3.3):
        s = jonswap(w, HS, TP, gamma)
        assert abs(w[np.argmax(s)] - WP) <= 1e-5 * WP


def test_dnv_gamma_rule():
    # validation-refs 5.4 examples: Hs = 4 m with Tp = 6 -> 5; 8 -> 3.158193; 10 -> 1
    # (printed to 7 digits: 1e-6 relative).
    assert dnv_gamma(4.0, 6.0) == 5.0
    assert dnv_gamma(4.0, 8.0) == pytest.approx(3.158193, rel=1e-6)
    assert dnv_gamma(4.0, 10.0) == 1.0
    assert jonswap(WP, 4.0, 8.0) == pytest.approx(jonswap(WP, 4.0, 8.0, 3.158192909689769))


def test_spreading_normalized():
    # int D dtheta = 1 over the circle (cos-2s normalization): quadrature to 1e-10.
    for s in (1.0, 4.5, 20.0):
        val = quad(lambda th, s=s: float(cos2s_spreading(th, 0.3, s)), 0.3 - math.pi,
                   0.3 + math.pi,
                   epsabs=1e-13)[0]
        assert val == pytest.approx(1.0, abs=1e-10)


def test_spectral_moment_trapezoid():
    # Trapezoidal m0 of PM on a fine grid vs the closed form Hs^2/16 over (0, inf): the grid
    # 0.1..60 rad/s loses (5/4)(wp/60)^4 = 1.5e-8 of it; trapezoid error ~1e-8: 1e-6 rel.
    w = np.linspace(0.1, 60.0, 600001)
    assert spectral_moment(w, pierson_moskowitz(w, HS, TP), 0) == pytest.approx(HS**2 / 16,
                                                                                rel=1e-6)


def sea(**kw):
    args = dict(spectrum=SpectrumKind.PIERSON_MOSKOWITZ, hs=HS, tp=TP, n_components=100)
    args.update(kw)
    return make_environment(depth=200.0, rho=1025.0, g=9.81, waves=SpectralSea(**args))


def test_component_variance_equals_band_integral():
    # sum a_i^2 / 2 = integral of S over [f_min, f_max] (amplitudes from bin integrals):
    # against scipy.quad of the closed-form PM written here, 1e-9 relative (8-point Gauss per
    # bin on a smooth integrand).
    env = sea(f_min=0.04, f_max=0.6)
    pm = lambda w: 5 / 16 * HS**2 * (WP / w) ** 4 / w * math.exp(-1.25 * (WP / w) ** 4)  # noqa
    ref = quad(pm, 2 * math.pi * 0.04, 2 * math.pi * 0.6, limit=200, epsabs=1e-14)[0]
    assert 0.5 * np.sum(env.components[:, 0] ** 2) == pytest.approx(ref, rel=1e-9)
    # default band 0.5..5 fp loses (5/64)(1/5)^4 Hs^2 ~ 0.2 % of m0: Hm0 within 1 % of Hs.
    assert sea().hm0 == pytest.approx(HS, rel=0.01)
    assert sea(spectrum=SpectrumKind.JONSWAP, gamma=3.3).hm0 == pytest.approx(HS, rel=0.01)


def test_realized_elevation_variance():
    # Sample variance of the realized elevation at 20,000 uniformly random times over 1e7 s
    # (far longer than every beat period 2 pi/|wi - wj|): the samples are then nearly
    # independent draws of a near-Gaussian variable of variance m0, so the relative standard
    # error of the sample variance is sqrt(2/n) = 1 %; tolerance 4 standard errors (4 %)
    # against Hs^2/16 (the band truncation, 0.2 %, is far inside it).
    env = sea()
    rng = np.random.default_rng(123)
    t = rng.uniform(0.0, 1e7, 20000)
    eta = env.elevation(0.0, 0.0, t)
    assert np.var(eta) == pytest.approx(HS**2 / 16, rel=4 * math.sqrt(2 / t.size))


def test_no_early_repeat():
    # Randomly perturbed frequencies: the elevation one equal-spacing repeat period
    # 2 pi / dw later is uncorrelated with the original (an equally spaced discretization would
    # give correlation 1). Bound: |corr| < 0.3 (for 100 components the correlation is a mean
    # of ~30 effective random cosines, standard deviation ~0.15-0.2).
    env = sea()
    w = env.components[:, 1]
    dw = (w.max() - w.min()) / (w.size - 1)
    t = np.linspace(0, 2000, 4001)
    a = env.elevation(0.0, 0.0, t)
    b = env.elevation(0.0, 0.0, t + 2 * math.pi / dw)
    assert abs(np.corrcoef(a, b)[0, 1]) < 0.3


def test_directional_spreading_energy_and_mean_direction():
    # With cos-2s spreading over 15 directions the total variance is unchanged (weights sum to
    # 1, round-off) and the energy-weighted mean direction is the heading (symmetric bins).
    heading = 0.6
    env1 = sea(heading=heading)
    env2 = sea(heading=heading, spreading_s=6.0, n_directions=15)
    c = env2.components
    assert c.shape[0] == 100 * 15
    assert np.sum(c[:, 0] ** 2) == pytest.approx(np.sum(env1.components[:, 0] ** 2), rel=1e-12)
    mean_dir = math.atan2(np.sum(c[:, 0] ** 2 * c[:, 5]), np.sum(c[:, 0] ** 2 * c[:, 4]))
    assert mean_dir == pytest.approx(heading, abs=1e-12)


def test_determinism():
    # Same seed -> identical sea (bit for bit); different seed -> different phases.
    a, b, c = sea(seed=42), sea(seed=42), sea(seed=43)
    assert np.array_equal(a.components, b.components)
    t = np.linspace(0, 100, 50)
    assert np.array_equal(a.elevation(1.0, 2.0, t), b.elevation(1.0, 2.0, t))
    assert not np.array_equal(a.components[:, 3], c.components[:, 3])


def test_against_mhkit_spectrum():
    # Peer check, only if MHKiT is importable (it is not a dependency): its JONSWAP (IEC form,
    # frequency in Hz) at gamma = 3.3 against ours converted S(f) = 2 pi S(omega). MHKiT
    # normalizes differently near the peak only through A_gamma variants, so 2 %.
    mhkit_res = pytest.importorskip("mhkit.wave.resource")
    f = np.linspace(0.05, 0.4, 50)
    ref = np.asarray(mhkit_res.jonswap_spectrum(f, TP, HS, gamma=3.3)).ravel()
    ours = 2 * math.pi * jonswap(2 * math.pi * f, HS, TP, 3.3)
    assert np.allclose(ours, ref, rtol=0.02, atol=0.02 * ours.max())
