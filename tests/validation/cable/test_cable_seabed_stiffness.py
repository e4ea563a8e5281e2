"""A chain catenary on seabeds from soft clay to rock: right by default, convergent, and
against MoorDyn on its default seabed.

The line is :func:`cable_peers.catenary_case`: 250 m of chain in 100 m of water, about 71 m of
it on the seabed, the fairlead surging 5 m at 10 s after a 10 s ramp. tetherdyn runs with its
defaults (nodal seabed contact, BDF2 where a line rests on a seabed, automatic layout) and only
the physics and the resolution set. Fairlead tension = |force the line exerts on the fairlead|.
"""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("moordyn")

from tests._peers.cable_peers import catenary_case, moordyn_stable_dt, run_moordyn, run_tetherdyn

pytestmark = pytest.mark.peer

DURATION = 30.0  # the ramp and two periods of the surge [s]


def _tension(run, times):
    return np.interp(times, run.time, run.fairlead_tension[:, 0])


def _clean(run) -> bool:
    """Every step converged by the direct method itself (no retry, fallback or restart)."""
    return all(r["status"] == 0 and r["message"] == "all steps converged"
               for r in run.info["runs"])


@pytest.fixture(scope="module")
def md_default_bed():
    case = catenary_case()
    runs = {}
    for n in (80, 160):
        dt = moordyn_stable_dt(case.line, n, fraction=0.2, kbot=case.kbot, cbot=case.cbot)
        runs[n] = run_moordyn(case, n, dt, DURATION, scheme="RK4")
    return case, runs


@pytest.mark.slow  # MoorDyn at 160 segments on a stiff seabed: ~20 s
def test_catenary_on_moordyns_default_seabed_vs_moordyn(md_default_bed) -> None:
    case, md = md_default_bed
    times = md[160].time
    ref = _tension(md[160], times)
    peak = ref.max()
    md_err = np.max(np.abs(_tension(md[80], times) - ref)) / peak
    coarse = run_tetherdyn(case, 41, 0.2, DURATION)
    fine = run_tetherdyn(case, 81, 0.05, DURATION)
    assert _clean(coarse) and _clean(fine), (coarse.info, fine.info)
    err_coarse = np.max(np.abs(_tension(coarse, times) - ref)) / peak
    err_fine = np.max(np.abs(_tension(fine, times) - ref)) / peak
    # MoorDyn's own 80-segment error against its 160 is the yardstick of a coarse run (0.50 %
    # of the range over 30 s in bench_cable --quick), with a floor of 1.5 % of the peak:
    # tetherdyn at n 41, dt 0.2 s (41 substep nodes) is measured at 1.1 % over 100 s
    assert err_coarse <= max(md_err, 0.015), (err_coarse, md_err)
    # refined, within 0.6 % of the peak of MoorDyn's 160 segments (n 81, dt 0.05 s measured at
    # 0.41 % of the range over 30 s in bench_cable --quick; the issue reports 0.26 % between
    # MoorDyn's own 160 and 320 segments)
    assert err_fine <= 0.006, err_fine
    assert err_fine < err_coarse


#: (kBot [Pa/m], cBot [Pa s/m]) of the refinement test: MoorDyn's default pair and seabeds 100
#: times softer (cBot scaled with it) and 100 times stiffer with MoorDyn's default damping. The
#: damping ratio of a node on the bed, c / (2 sqrt(k m)) with k = kBot d, c = cBot d and the
#: chain's 77.7 kg/m, is 0.29, 2.9 and 0.29.
SEABEDS = [(3e4, 3e3), (3e6, 3e5), (3e8, 3e5)]


@pytest.mark.slow  # twelve runs of 20 s
@pytest.mark.parametrize(("kbot", "cbot"), SEABEDS,
                         ids=[f"kBot{k:.0e}-cBot{c:.0e}" for k, c in SEABEDS])
def test_refinement_reduces_the_error_whatever_the_seabed_stiffness(kbot, cbot) -> None:
    # Self-convergence: halving dt and the interval (the layout's substeps follow dt) against
    # the run at half the finest step. Every run must be clean and the error must fall at every
    # refinement; the observed order is reported (BDF2 is second order in dt; the nodes landing
    # on the seabed one by one cost some of it: measured 0.6 and 1.6 on the softest seabed,
    # 1.2 and 2.1 on MoorDyn's default, 1.5 and 1.7 on the stiffest; docs/theory/cable.md,
    # section 13).
    case = catenary_case(kbot, cbot)
    ladder = [(41, 0.2), (81, 0.1), (161, 0.05)]
    ref = run_tetherdyn(case, 161, 0.025, 20.0)
    assert _clean(ref), ref.info
    times = np.arange(0.0, 20.0 + 1e-9, 0.4)
    t_ref = _tension(ref, times)
    errs, runs = [], []
    for n, dt in ladder:
        run = run_tetherdyn(case, n, dt, 20.0)
        runs.append(run)
        errs.append(float(np.max(np.abs(_tension(run, times) - t_ref)) / t_ref.max()))
    orders = [np.log2(errs[i] / errs[i + 1]) for i in range(len(errs) - 1)]
    # printed before the checks (`pytest -s`), so that a failing seabed shows its figures
    print(f"kBot {kbot:g} Pa/m, cBot {cbot:g} Pa s/m: errors {errs}, observed orders {orders}; "
          + "; ".join(r.info["runs"][0]["message"] for r in runs))
    for (n, dt), run in zip(ladder, runs, strict=True):
        assert _clean(run), (n, dt, run.info)
    assert all(errs[i + 1] < errs[i] for i in range(len(errs) - 1)), errs


@pytest.mark.slow  # one run of 20 s on a stiff seabed
@pytest.mark.xfail(strict=True, reason="open: on a seabed of kBot 3e8 Pa/m with cBot 3e7 Pa s/m "
                   "(a node on it 29 times critically damped) the chain falling onto it at "
                   "15-16 s takes alpha = 1 retries and lumped-mass steps at n 81, dt 0.1 s")
def test_an_overdamped_rock_seabed_runs_clean() -> None:
    run = run_tetherdyn(catenary_case(3e8, 3e7), 81, 0.1, 20.0)
    print(run.info["runs"][0]["message"])
    assert _clean(run), run.info


@pytest.mark.slow  # three runs of 20 s, one at dt 0.025 s
def test_error_estimate_bounds_the_error_of_the_run() -> None:
    # simulate_line(error_estimate=True) reports the end-tension difference from a companion
    # run at 2 dt. Reference for the run's true error: the same line at a quarter of the step
    # and four times the points. For a monotone convergence of order p >= 1 the estimate
    # bounds the error, and for p ~ 1-2 it is at most 1 / (1/(2^p - 1)) ~ 1-3 times it where
    # the time error dominates. Measured with the default nodal contact: estimate 1.95 %,
    # error 0.40 % (4.9 times): the companion at 2 dt carries the first-order error of the
    # support lagged by a step where the line lands (docs/theory/cable.md section 13), and
    # the error against the reference is mostly spatial. 6 bounds that conservatism; the
    # estimate must never fall below the error.
    from tests._peers.cable_peers import tetherdyn_line

    from tetherdyn.cable import FixedEnd, LineRunOptions, SinusoidalMotion, simulate_line

    case = catenary_case()
    lt, bed, env = tetherdyn_line(case)
    ends = (FixedEnd(case.anchors[0]),
            SinusoidalMotion(case.centers[0], case.amplitude, case.period, 0.0, case.ramp))
    run = simulate_line(lt, case.line.length, env, *ends, dt=0.1, duration=20.0, seabed=bed,
                        options=LineRunOptions(n_points=41, error_estimate=True))
    ref = simulate_line(lt, case.line.length, env, *ends, dt=0.025, duration=20.0, seabed=bed,
                        options=LineRunOptions(n_points=161))
    assert "estimated error" in run.message
    err = 0.0
    for mine, theirs in ((run.tension_start_magnitude, ref.tension_start_magnitude),
                         (run.tension_end_magnitude, ref.tension_end_magnitude)):
        err = max(err, float(np.max(np.abs(mine - theirs[::4][:mine.size]))))
    peak = max(run.tension_start_magnitude.max(), run.tension_end_magnitude.max())
    print(f"estimate {run.error_estimate_relative:.3%}, error {err / peak:.3%}")
    assert err <= run.error_estimate <= 6.0 * err, (run.error_estimate, err)
