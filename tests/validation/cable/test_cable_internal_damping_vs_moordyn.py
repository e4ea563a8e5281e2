"""Internal axial damping (BA) side by side with MoorDyn v2 on a taut line.

A straight, weightless taut line (neutrally buoyant, no drag or added mass, 1 % pretension
strain) between an anchor and a coupled fairlead; the fairlead is pulled 0.1 m along the line in
a half-cosine ramp of one fundamental axial period, then held. The line's axial modes ring
down through BA alone. Compared: the fairlead tension (MoorDyn: the net force on its end node
minus that node's inertia, :mod:`cable_peers`; tetherdyn: -T(L)) and the decay rate and
frequency of the fundamental mode fitted to it. Two inputs of MoorDyn's: BA in N s, and a
negative BA (a damping ratio of MoorDyn's segments), which tetherdyn gets through the deck
converter's :func:`~tetherdyn.io.moordyn_case.ratio_damping`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest

pytest.importorskip("moordyn")

from scipy.optimize import least_squares
from tests._peers.cable_peers import Case, LineSpec, moordyn_stable_dt, run_moordyn

from tetherdyn.cable import (
    ElasticLaw,
    FixedEnd,
    LineRunOptions,
    LineType,
    TabulatedMotion,
    simulate_line,
)
from tetherdyn.io.moordyn_case import ratio_damping
from tetherdyn.waves.field import empty_env

pytestmark = pytest.mark.peer

L, EA, M, RHO = 100.0, 1.0e6, 10.0, 1025.0  # [m], [N], [kg/m], [kg/m^3]
D = math.sqrt(4.0 * M / (math.pi * RHO))  # neutrally buoyant diameter [m]
OMEGA1 = math.pi / L * math.sqrt(EA / M)  # fundamental axial mode, fixed-fixed [rad/s]
T1 = 2.0 * math.pi / OMEGA1
N_SEG = 40  # MoorDyn's segments: mode-1 frequency error (pi/N)^2/24 = 3e-4
DEPTH, Z = 200.0, -50.0
PRE, STEP = 1.0, 0.1  # pretension stretch and pull [m]
DURATION = 8.0 * T1


@dataclass(frozen=True)
class PullCase(Case):
    """The fairlead pulled by STEP along x in a half-cosine ramp over T1, then held."""

    def _r(self, t: float) -> tuple[float, float]:
        if t >= T1:
            return 1.0, 0.0
        k = math.pi / T1
        t = max(t, 0.0)
        return 0.5 * (1.0 - math.cos(k * t)), 0.5 * k * k * math.cos(k * t)

    def fairlead(self, t: float) -> np.ndarray:
        return self.centers + np.array([STEP * self._r(t)[0], 0.0, 0.0])

    def fairlead_acceleration(self, t: float) -> np.ndarray:
        return np.array([STEP * self._r(t)[1], 0.0, 0.0])


def _moordyn(ba_input: float):
    line = LineSpec(L, D, M, EA, cdn=0.0, cdt=0.0, can=0.0, cat=0.0, ba=ba_input)
    case = PullCase(line, anchors=np.array([[0.0, 0.0, Z]]),
                    centers=np.array([[L + PRE, 0.0, Z]]), amplitude=np.zeros(3), period=1.0,
                    depth=DEPTH, rho=RHO, kbot=0.0, cbot=0.0, name="ba_pull")
    dt = moordyn_stable_dt(line, N_SEG, rho=RHO, fraction=0.1)
    # the damping of the highest segment mode, rate BA (2/l)^2 / m, is stiff for an explicit
    # scheme: keep dt times that rate at most 1 (RK2 is stable below 2)
    ba = ba_input if ba_input > 0 else ratio_damping(-ba_input, L, N_SEG, EA, M)
    dt = min(dt, M / (ba * (2.0 * N_SEG / L) ** 2))
    coupling = T1 / 200.0
    dt = coupling / math.ceil(coupling / dt)  # a whole number of MoorDyn steps per call
    run = run_moordyn(case, N_SEG, dt, DURATION, coupling_dt=coupling)
    return run.time, run.fairlead_tension[:, 0]


def _tetherdyn(ba: float):
    lt = LineType(D, M, 0.0, 0.0, 0.0, 0.0, law=ElasticLaw(EA), weight_per_length=0.0, ba=ba)
    t_ramp = np.linspace(0.0, T1, 81)
    x = L + PRE + STEP * 0.5 * (1.0 - np.cos(np.pi * t_ramp / T1))
    times = np.append(t_ramp, 10.0 * DURATION)
    xs = np.append(x, x[-1])
    table = np.column_stack((xs, np.zeros_like(xs), np.full_like(xs, Z)))
    run = simulate_line(lt, L, empty_env(DEPTH, RHO, 9.81), FixedEnd([0.0, 0.0, Z]),
                        TabulatedMotion(times, table), dt=T1 / 100.0, duration=DURATION,
                        options=LineRunOptions(n_points=21, scheme="newmark", alpha=0.5))
    assert run.status == 0, run.message
    return run.time, np.linalg.norm(run.end_force_end, axis=1)


def _fundamental(t, x, guess: complex) -> complex:
    """sigma + i omega of the fundamental mode fitted to x(t) with the second mode and a
    constant (variable projection)."""
    t = t - t[0]
    x = (x - x.mean()) / np.ptp(x)

    def resid(p):
        cols = [np.ones_like(t)]
        for s, w in ((p[0], p[1]), (p[2], p[3])):
            cols += [np.exp(s * t) * np.cos(w * t), np.exp(s * t) * np.sin(w * t)]
        b = np.column_stack(cols)
        coef, *_ = np.linalg.lstsq(b, x, rcond=None)
        return b @ coef - x

    p0 = np.array([guess.real, guess.imag, 4.0 * guess.real, 2.0 * guess.imag])
    sol = least_squares(resid, p0, x_scale=np.abs(p0) * 0.1, xtol=1e-14, ftol=1e-14)
    return complex(sol.x[0], sol.x[1])


@pytest.mark.parametrize("ba_input", [2.0e4, -0.5], ids=["BA_Ns", "BA_ratio"])
def test_fairlead_tension_decay_matches_moordyn(ba_input):
    # MoorDyn's negative BA: BA = zeta (L/N) sqrt(EA m), with its N segments
    ba = ba_input if ba_input > 0 else ratio_damping(-ba_input, L, N_SEG, EA, M)
    zeta = ba * OMEGA1 / (2.0 * EA)  # the Kelvin-Voigt rod's fundamental mode
    t_md, f_md = _moordyn(ba_input)
    t_td, f_td = _tetherdyn(ba)
    hold = t_td >= 2.0 * T1  # after the ramp and one period (higher modes decayed)
    f_md_at = np.interp(t_td, t_md, f_md)
    guess = complex(-zeta * OMEGA1, OMEGA1)
    lam_md = _fundamental(t_td[hold], f_md_at[hold], guess)
    lam_td = _fundamental(t_td[hold], f_td[hold], guess)
    # decay rate within 1 %, frequency 0.1 %: MoorDyn's 40 segments (3e-4 of the
    # frequency), tetherdyn's trapezoidal step at T1/100 ((omega h)^2/12 = 3e-4) and the fit
    # on 6 periods of a slow decay (1e-3) (measured 1.3e-4 and 4.1e-4 on the decay rate,
    # 2.5e-5 and 1.1e-4 on the frequency)
    assert lam_td.real == pytest.approx(lam_md.real, rel=0.01)
    assert lam_td.imag == pytest.approx(lam_md.imag, rel=0.001)
    # MoorDyn against the rod's closed form, zeta_1 = BA omega_1 / (2 EA): 2 %, the fit of
    # zeta from a record that decays to e^-0.75 (zeta 0.02) only (measured 3e-4 and 4e-3)
    assert -lam_md.real / abs(lam_md) == pytest.approx(zeta, rel=0.02)
    # the series: 2 % of the tension swing after the ramp (the force on MoorDyn's end node
    # differs from the continuum's end tension by its half segment's inertia, and its higher
    # modes are a 40-segment chain's; measured 1.2 % and 0.55 %)
    swing = np.ptp(f_md_at[hold])
    assert np.max(np.abs(f_td[hold] - f_md_at[hold])) < 0.02 * swing
