"""Line dynamics side by side with MoorDyn v2 (lumped-mass, NREL/FloatingArrayDesign).

Prescribed fairlead surge on (i) a chain with most of its length on the seabed and (ii) a taut
stiff synthetic line (cases in :mod:`cable_peers`). MoorDyn is run at two resolutions to
estimate its own discretization error; tetherdyn's :func:`simulate_line` at two resolutions to
show it is converged. Fairlead force = force the line exerts on the fairlead (MoorDyn: the net
force on its end node minus that node's inertia, see :mod:`cable_peers`; tetherdyn: -T(L)).

The criterion of the issue: agreement within 2 % of the tension range once both are converged.
MoorDyn's chain on the seabed converges slowly (its nodes land on the seabed one by one), so its
own measured discretization error (finest minus the next resolution) is added to the budget.
"""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("moordyn")

from tests._peers.cable_peers import (
    chain_case,
    moordyn_stable_dt,
    relative_error,
    run_moordyn,
    run_tetherdyn,
    smooth,
    taut_case,
)

from tetherdyn.cable.catenary import solve_catenary

pytestmark = pytest.mark.peer

DT_OUT = 0.05  # output interval of both codes [s]
#: Running-mean window applied to both codes' series [s]: removes MoorDyn's touchdown jolts
#: (seabed contact period ~1 s) while changing a 15 s-period signal by < 0.2 % of its amplitude
#: (running-mean gain sinc(W/T) = 0.998) and a 10 s one by < 0.5 %.
WINDOW = 0.5
#: MoorDyn RK4 step as a fraction of the shortest node period (axial, seabed contact).
MD_FRACTION = 0.2
MD_COUPLING = 0.01  # [s] MoorDyn moves coupled points linearly between calls

CHAIN_DURATION = 30.0  # two periods of the 15 s surge [s]
TAUT_DURATION = 20.0  # two periods of the 10 s surge [s]


def _moordyn(case, n_segments, duration):
    dt = moordyn_stable_dt(case.line, n_segments, fraction=MD_FRACTION, kbot=case.kbot,
                           cbot=case.cbot)
    return run_moordyn(case, n_segments, dt, duration, coupling_dt=MD_COUPLING,
                       output_interval=DT_OUT, scheme="RK4")


def _series(run, times):
    """Fairlead and anchor tension magnitudes of line 0 at ``times``, smoothed."""
    out = []
    for t in (run.fairlead_tension[:, 0], run.anchor_tension[:, 0]):
        out.append(smooth(np.interp(times, run.time, t), DT_OUT, WINDOW))
    return out


@pytest.fixture(scope="module")
def md_chain():
    case = chain_case()
    return case, {n: _moordyn(case, n, CHAIN_DURATION) for n in (40, 80)}


@pytest.fixture(scope="module")
def md_taut():
    case = taut_case()
    return case, {n: _moordyn(case, n, TAUT_DURATION) for n in (20, 40)}


def test_moordyn_harness_static_start(md_taut) -> None:
    # The harness's t = 0 state is MoorDyn's static solve; for the taut line (no seabed) it must
    # match the elastic catenary to the lumped-mass discretization error, ~5/N^2 relative
    # (validation-refs section 1), N = 40 -> 3e-3.
    case, runs = md_taut
    ln = case.line
    d = case.centers[0] - case.amplitude - case.anchors[0]
    sol = solve_catenary(ln.length, ln.weight(case.rho, case.g), ln.ea, float(np.hypot(d[0], d[1])),
                         float(d[2]), seabed=False)
    assert runs[40].fairlead_tension[0, 0] == pytest.approx(sol.fairlead_tension, rel=5 / 40**2)
    assert runs[40].anchor_tension[0, 0] == pytest.approx(sol.anchor_tension, rel=5 / 40**2)


def _compare(case, md_runs, td_settings, duration):
    """Return (tetherdyn fine-vs-coarse, MoorDyn fine-vs-coarse, tetherdyn-vs-MoorDyn) errors,
    each ``(fairlead, anchor)`` as fractions of MoorDyn's fine tension ranges."""
    times = np.arange(0.0, duration + 1e-9, DT_OUT)
    n_md = sorted(md_runs)
    md_c, md_f = (_series(md_runs[n], times) for n in n_md)
    td = []
    for n, dt in td_settings:
        run = run_tetherdyn(case, n_points=n, dt=dt, duration=duration,
                            output_interval=DT_OUT if dt <= DT_OUT else None)
        assert all(r["status"] == 0 for r in run.info["runs"]), run.info  # every step converged
        td.append(_series(run, times))
    err = {}
    for k, name in enumerate(("fairlead", "anchor")):
        rng = np.ptp(md_f[k])
        err[name] = (
            float(np.max(np.abs(td[1][k] - td[0][k])) / rng),
            float(np.max(np.abs(md_f[k] - md_c[k])) / rng),
            float(np.max(np.abs(td[1][k] - md_f[k])) / rng),
        )
    return err


@pytest.mark.slow  # ~30 s: tetherdyn at dt = 0.05 s needs many RK4 substeps on this chain
def test_chain_on_seabed_vs_moordyn(md_chain) -> None:
    case, md_runs = md_chain
    err = _compare(case, md_runs, [(41, 0.1), (81, 0.05)], CHAIN_DURATION)
    for name, (td_conv, md_conv, delta) in err.items():
        # tetherdyn must be converged: halving dt and the interval size moves it < 1 % of range
        # (measured 0.6 % fairlead, 0.8 % anchor)
        assert td_conv < 0.01, (name, err)
        # 2 % of the range (the criterion) plus MoorDyn's own discretization error,
        # estimated by its 80- minus 40-segment difference (measured 3.2 % fairlead, 4.1 %
        # anchor; tetherdyn vs MoorDyn-80 measured 1.9 % and 1.7 %)
        assert delta < 0.02 + md_conv, (name, err)


def test_taut_line_vs_moordyn(md_taut) -> None:
    case, md_runs = md_taut
    # MoorDyn's taut line converges fast (20 vs 160 segments: 0.2 % of the range)
    assert relative_error(md_runs[20].fairlead_tension[:, 0],
                          md_runs[40].fairlead_tension[:, 0]) < 0.01
    err = _compare(case, md_runs, [(11, 0.1), (21, 0.05)], TAUT_DURATION)
    for name, (td_conv, md_conv, delta) in err.items():
        assert td_conv < 0.01, (name, err)  # converged within 1 % of the range (meas. 3e-5)
        # the 2 % (+ MoorDyn's own error, measured 3e-5); measured delta 1e-4
        assert delta < 0.02 + md_conv, (name, err)
