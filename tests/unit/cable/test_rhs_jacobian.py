"""The analytic Jacobian of the cable ODE (rhs_jacobian) against central finite differences.

Reference: central differences of ``line_rhs`` itself (independent of the hand-derived
formulas), at random states, for each strain law, with and without seabed contact (sloped,
with friction), with waves and current, in dynamics and statics.
"""

from __future__ import annotations

import math
import zlib

import numpy as np
import pytest

from tetherdyn.cable.collocation import stage_jacobian_fd
from tetherdyn.cable.pack import line_arrays
from tetherdyn.cable.properties import (
    ElasticLaw,
    LineType,
    PolynomialLaw,
    Seabed,
    TableLaw,
)
from tetherdyn.cable.rhs import (
    H_EPS,
    H_P,
    H_PE,
    H_Q,
    P_LREF,
    P_TFLOOR,
    P_TREF,
    line_rhs,
    new_history,
)
from tetherdyn.cable.rhs_jacobian import line_rhs_jacobian
from tetherdyn.cable.state import LineProps
from tetherdyn.current.profile import CurrentProfile
from tetherdyn.enums import CurrentKind
from tetherdyn.waves.environment import make_environment
from tetherdyn.waves.specs import AiryWave

RHO, G, DEPTH = 1025.0, 9.81, 50.0
LAWS = {
    "elastic": ElasticLaw(5e8),
    "elastic_damped": ElasticLaw(5e8),  # with internal damping BA (DAMPING)
    "polynomial": PolynomialLaw((1e8, 5e8, 2e9), max_strain=0.03),
    "table": TableLaw(np.array([0.002, 0.005, 0.01, 0.02]),
                      np.array([1e5, 3e5, 8e5, 2e6])),
}


#: Internal damping BA [N s] of a law entry (the others have none): BA / adt = 4e8 N at
#: adt = 0.05 s, of the order of EA, so that the damped law is felt.
DAMPING = {"elastic_damped": 2e7}


def _env(kind: str):
    if kind == "calm":
        return make_environment(depth=DEPTH, rho=RHO, g=G).kernel
    cur = CurrentProfile(CurrentKind.POWER_LAW, 0.8, heading=0.4)
    return make_environment(depth=DEPTH, rho=RHO, g=G, waves=AiryWave(3.0, 8.0, heading=0.3),
                            current=cur).kernel


def _props(law_name: str, bed: bool):
    lt = LineType(diameter=0.12, mass_per_length=80.0, cdn=1.2, cdt=0.4, can=1.0, cat=0.3,
                  law=LAWS[law_name], ba=DAMPING.get(law_name, 0.0))
    # sloped seabed shallower than the water depth, so contact points are in the wave field
    # the distributed foundation: its force is part of the right-hand side
    seabed = Seabed(3e4, 3e3, friction=0.6, friction_velocity=0.3, slope=0.05,
                    depth=30.0, contact="distributed") if bed else None
    return line_arrays(lt, 250.0, RHO, G, DEPTH, seabed, 1e6)


def _state(rng, bed: bool, rp):
    """A random point: position, tension vector, velocity and acceleration."""
    x, y = rng.uniform(-100, 100), rng.uniform(-50, 50)
    if bed:
        # 1 mm - 50 cm into the seabed, log-uniform: about a third on the damping ramp
        # (rhs.damping_ramp, depth w/k = 22 mm here)
        z = -30.0 + 0.05 * x - 10.0 ** rng.uniform(-3.0, math.log10(0.5))
    else:
        z = rng.uniform(-45.0, -2.0)
    d = rng.normal(size=3)
    t = rng.uniform(1e4, 1.5e6) * d / np.linalg.norm(d)
    return np.array([x, y, z, *t]), rng.normal(size=3), rng.normal(size=3)


def _fd(args, y, lref):
    """Central differences of line_rhs: position step 1e-8 L (2.5 um, a velocity step of
    5e-5 m/s at adt = 0.05 s), tension step 1e-6 |T|."""
    jac = np.empty((6, 6))
    for c in range(6):
        d = 1e-8 * lref if c < 3 else 1e-6 * np.linalg.norm(y[3:])
        yp, ym = y.copy(), y.copy()
        yp[c] += d
        ym[c] -= d
        jac[:, c] = (np.array(line_rhs(*args, *yp)) - np.array(line_rhs(*args, *ym))) / (2 * d)
    return jac


CASES = [("calm", False, 1), ("calm", True, 1), ("calm", True, 0), ("waves", False, 1),
         ("waves", True, 1), ("waves", False, 0)]


@pytest.mark.parametrize("law", sorted(LAWS))
@pytest.mark.parametrize(("sea", "bed", "dynamic"), CASES)
def test_jacobian_matches_central_differences(law, sea, bed, dynamic):
    rp, ip, table = _props(law, bed)
    env = _env(sea)
    rng = np.random.default_rng(zlib.crc32(f"{law}{sea}{bed}{dynamic}".encode()))
    adt, gam, t = 0.05, 1.0, 3.7
    lref, tref = rp[P_LREF], rp[P_TREF]
    scale = np.array([lref] * 3 + [tref] * 3)
    fscale = np.array([1.0] * 3 + [tref / lref] * 3)
    hist = new_history(4)
    jout = np.zeros((12, 6))
    worst = worst_inexact = 0.0
    for trial in range(12):
        y, v, a = _state(rng, bed, rp)
        if trial == 0:
            y[3:] *= 0.5 * rp[P_TFLOOR] / np.linalg.norm(y[3:])  # below the slack floor
        e = trial % 4
        hist[e, H_P:H_P + 3] = y[:3] - v * adt  # so that v = (r - P)/adt
        hist[e, H_Q:H_Q + 3] = v - a * adt
        hist[e, H_PE] = rng.uniform(0.0, 3e-3)  # strain predictor of the damped law
        args = (rp, ip, table, env, hist, e, dynamic, adt, gam, t)
        f = line_rhs_jacobian(*args, *y, jout, 6, True)
        # same arithmetic as line_rhs: equal to round-off
        np.testing.assert_allclose(f, line_rhs(*args, *y), rtol=1e-14, atol=1e-12)
        jfd = _fd(args, y, lref)
        jan = jout[6:12]
        # compare the scaled Jacobian diag(1/fscale) J diag(scale), entries O(1) or below
        err = np.abs((jan - jfd) * scale[None, :] / fscale[:, None])
        ref = np.abs(jfd * scale[None, :] / fscale[:, None]).max()
        worst = max(worst, err.max() / ref)
        if sea == "waves" and dynamic:
            line_rhs_jacobian(*args, *y, jout, 6, False)
            err = np.abs((jout[6:12] - jfd) * scale[None, :] / fscale[:, None])
            worst_inexact = max(worst_inexact, err.max() / ref)
    # 1e-6 of the largest scaled entry: the reference's central-difference truncation is
    # ~(dv/|q|)^2 of the quadratic-drag part (dv = 5e-5 m/s, |q| ~ 1 m/s: ~1e-9) and
    # ~(1e-6)^2 for the tension direction; its round-off ~1e-16 |r| / 2.5 um ~ 1e-9; the
    # kernel's own forward difference of the wave field (1e-6 m step) errs by ~k 1e-6 m / 2
    # (k = 0.06 /m) ~ 3e-8 of the wave-gradient part. Measured worst 2e-8 over all cases; with
    # the wave gradient switched off the wave cases fail (2e-5 to 3e-4): the test sees that term.
    assert worst < 1e-6, worst
    # neglecting the wave gradient: error k |u_w| adt (0.06/m * 1 m/s * 0.05 s = 3e-3) of the
    # drag-velocity part, which is below 1/10 of the largest scaled entry here (measured
    # up to 3.4e-4); 1e-3 states that bound
    assert worst_inexact < 1e-3, worst_inexact


def test_fd_stage_jacobian_agrees():
    """The collocation's FD stage Jacobian (kept for tests) agrees with the analytic one."""
    rp, ip, table = _props("polynomial", True)
    env = _env("waves")
    rng = np.random.default_rng(7)
    adt, gam, t = 0.05, 1.0, 1.3
    hist = new_history(2)
    st = np.zeros((2, 6))
    for i in range(2):
        y, v, a = _state(rng, i == 1, rp)
        st[i] = y
        hist[i, H_P:H_P + 3] = y[:3] - v * adt
        hist[i, H_Q:H_Q + 3] = v - a * adt
    fst = np.array([line_rhs(rp, ip, table, env, hist, i, 1, adt, gam, t, *st[i])
                    for i in range(2)])
    # only the property vectors are read; the layout arrays are placeholders
    props = LineProps(rp, ip, table, np.zeros(1), np.zeros(1, np.int64), np.zeros(1, np.int64))
    jfd = np.zeros((12, 6))
    stage_jacobian_fd(props, env, hist, 0, 1, adt, gam, t, st, jfd, fst)
    jan = np.zeros((12, 6))
    for i in range(2):
        line_rhs_jacobian(rp, ip, table, env, hist, i, 1, adt, gam, t, *st[i], jan, 6 * i,
                          True)
    scale = np.array([rp[P_LREF]] * 3 + [rp[P_TREF]] * 3)
    fscale = np.tile(np.array([1.0] * 3 + [rp[P_TREF] / rp[P_LREF]] * 3), 2)
    err = np.abs((jan - jfd) * scale[None, :] / fscale[:, None]).max()
    ref = np.abs(jfd * scale[None, :] / fscale[:, None]).max()
    # forward differences, position step 1e-7 L = 25 um, i.e. a velocity step of 5e-4 m/s at
    # adt = 0.05 s: the quadratic drag's truncation error is ~5e-4 m/s / |q| (~1 m/s) of the
    # drag part (measured 7e-5 of the largest entry); 1e-3 bounds it
    assert err / ref < 1e-3
    assert math.isfinite(err)


@pytest.mark.parametrize("law", ["elastic", "polynomial", "table"])
def test_without_damping_the_strain_history_is_not_read(law):
    """BA = 0: the right-hand side and its Jacobian are those of the law alone, bit for bit,
    whatever the strain history holds (the code path of a line without internal damping)."""
    rp, ip, table = _props(law, False)
    env = _env("waves")
    rng = np.random.default_rng(11)
    adt, gam, t = 0.05, 1.0, 2.1
    hist = new_history(1)
    y, v, a = _state(rng, False, rp)
    hist[0, H_P:H_P + 3] = y[:3] - v * adt
    hist[0, H_Q:H_Q + 3] = v - a * adt
    args = (rp, ip, table, env, hist, 0, 1, adt, gam, t)
    f0 = line_rhs(*args, *y)
    j0 = np.zeros((6, 6))
    line_rhs_jacobian(*args, *y, j0, 0, True)
    hist[0, H_EPS:H_PE + 1] = rng.uniform(0.0, 1e-2, 4)  # eps, rate, eps^(n-1), predictor
    j1 = np.zeros((6, 6))
    assert line_rhs(*args, *y) == f0
    line_rhs_jacobian(*args, *y, j1, 0, True)
    assert np.array_equal(j0, j1)
