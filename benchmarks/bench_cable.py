"""Cable solver benchmark: tetherdyn's direct integration side by side with MoorDyn v2.

Run ``python benchmarks/bench_cable.py [--quick] [--jump-start] [--cases ...]``. The cases (see
``tests/_peers/cable_peers.py``): a chain with most of its length on a soft seabed, a taut
stiff synthetic line, a three-leg chain mooring whose fairleads surge together, and the chain
catenary in 100 m of water alone and as a three-leg mooring, on MoorDyn's default seabed and
on one 100 times softer (``*_soft``).

**Start.** The fairleads start from rest at their mean position with a half-cosine ramp over the
first period (``cable_peers.smooth_start``: position, velocity and acceleration continuous).
``--jump-start`` runs the cases as the side-by-side tests do, from the end of the stroke with
``x_F = c - A cos(2 pi t / T)``: the fairlead acceleration, and with it the fairlead tension,
jumps at t = 0 (an axial wave front; on the chain 1.2 kN of the 16 kN range within 0.1 s). A
run that samples its tension every dt = 0.2 s cannot follow that jump, and its largest error was
at t = 0 (2.5 % of the range for BDF2, 0.6 % for alpha = 1/2), wherever the solver converged
(docs/theory/cable.md section 11).

For each case and code:

1. **Accuracy search.** Runs over a grid of resolutions (MoorDyn: segments N with an RK4 step at
   a fixed fraction of the shortest node period; tetherdyn: output/integration points, time
   step and time scheme, the thesis's Newmark-like rule at alpha = 1/2 or BDF2). The error of a
   run is the largest fairlead-tension difference from that code's own finest (converged) run
   (for the seabed chains BDF2 at dt = 0.0125 s), over every line and the whole run, as a
   fraction of the reference's tension range; both series are smoothed with the same 0.5 s
   running mean (MoorDyn's touchdown jolts). The cheapest run within 1 %, 2 % and 0.5 % is
   reported with its wall time per
   simulated second. The two references are also compared with each other.
2. **Cost growth with nodes** (20 to 320) on a short run: MoorDyn at a fixed step (per-step
   cost) and at its stable step (which shrinks with N), tetherdyn at a fixed step.

MoorDyn times exclude its initial-condition solve (reported separately); tetherdyn times
include its initial statics (small). Each time is the fastest of up to three repeats of the run
(:data:`REPEATS`). Writes markdown to stdout and JSON + markdown to
``benchmarks/results/``.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from datetime import UTC, datetime
from pathlib import Path

import numpy as np

import _root  # noqa: F401  (the repository root on sys.path, for tests._peers)

# isort: split
from tests._peers.cable_peers import (
    catenary_case,
    chain_case,
    moordyn_stable_dt,
    run_moordyn,
    run_tetherdyn,
    smooth,
    smooth_start,
    taut_case,
    three_leg_case,
    three_leg_catenary_case,
)

HERE = Path(__file__).resolve().parent
DT_OUT = 0.05  # [s]
WINDOW = 0.5  # smoothing window [s], as in the validation tests
MD_FRACTIONS = (0.2, 0.4)  # RK4 step / shortest node period (RK4 is stable up to ~0.45)
MD_COUPLING = 0.01  # [s]
#: Timing: each run is repeated up to REPEATS times while the repeats' total wall time stays
#: under REPEAT_BUDGET [s], and the fastest is kept (this 2-core virtual machine's timings of the
#: same run vary by up to 2x between runs; the minimum is the least disturbed).
REPEATS = 3
REPEAT_BUDGET = 3.0


def _fastest(run_once):
    """``(last run, fastest timed wall time)`` of up to :data:`REPEATS` calls of ``run_once``,
    stopping once the timed total exceeds :data:`REPEAT_BUDGET`; ``run_once()`` returns
    ``(run, timed wall time)``."""
    walls = []
    for _ in range(REPEATS):
        run, wall = run_once()
        walls.append(wall)
        if sum(walls) > REPEAT_BUDGET:
            break
    return run, min(walls)


def _md(case, n, fraction, duration, tmax_ic=300.0, dt=None):
    dt = dt or moordyn_stable_dt(case.line, n, fraction=fraction, kbot=case.kbot, cbot=case.cbot)

    def once():
        run = run_moordyn(case, n, dt, duration, coupling_dt=MD_COUPLING,
                          output_interval=DT_OUT, scheme="RK4", tmax_ic=tmax_ic)
        return run, run.wall_time - run.wall_time_init

    run, wall = _fastest(once)
    return run, wall, run.wall_time_init


def _td(case, n_points, dt, duration, scheme="newmark"):
    def once():
        run = run_tetherdyn(case, n_points, dt, duration,
                            output_interval=DT_OUT if dt <= DT_OUT else None, scheme=scheme)
        return run, run.wall_time

    run, wall = _fastest(once)
    ok = all(r["status"] == 0 for r in run.info["runs"])
    return run, wall, ok


def _series(run, times):
    """Smoothed fairlead tensions of every line at ``times``, (nt, n_lines) [N]."""
    t = run.fairlead_tension
    out = np.column_stack([np.interp(times, run.time, t[:, i]) for i in range(t.shape[1])])
    return smooth(out, DT_OUT, WINDOW)


def _error(series, ref):
    return float(np.max(np.abs(series - ref) / np.ptp(ref, axis=0)))


def accuracy(case, duration, md_grid, md_ref, td_grid, td_ref, log):
    times = np.arange(0.0, duration + 1e-9, DT_OUT)
    rows = []
    ref_md, _, t_ic = _md(case, md_ref[0], md_ref[1], duration)
    log(f"  MoorDyn reference N={md_ref[0]} done (init {t_ic:.1f} s)")
    failed_refs = []
    for cand in td_ref:  # the finest candidate whose every step converged
        ref_td, _, ok = _td(case, cand[0], cand[1], duration, cand[2])
        log(f"  tetherdyn reference n={cand[0]} dt={cand[1]} {cand[2]} done (ok={ok})")
        if ok:
            td_ref = cand
            break
        failed_refs.append({"nodes": cand[0], "dt": cand[1], "scheme": cand[2],
                            "message": ref_td.info["runs"][0]["message"]})
    else:
        raise RuntimeError(f"no tetherdyn reference converged: {failed_refs}")
    s_md, s_td = _series(ref_md, times), _series(ref_td, times)
    cross = _error(s_td, s_md)
    for n, frac in md_grid:
        run, wall, t_ic = _md(case, n, frac, duration)
        s_run = _series(run, times)
        rows.append({"code": "MoorDyn", "nodes": n + 1, "segments": n, "dt": run.dt,
                     "fraction": frac, "wall_per_sim_s": wall / duration,
                     "init_s": t_ic, "error": _error(s_run, s_md),
                     "error_md": _error(s_run, s_md), "ok": True})
        log(f"  MoorDyn N={n} f={frac}: {rows[-1]['error']:.4f}, {wall / duration:.4f} s/s")
    for n, dt, scheme in td_grid:
        run, wall, ok = _td(case, n, dt, duration, scheme)
        s_run = _series(run, times)
        rows.append({"code": "tetherdyn", "nodes": n, "segments": n - 1, "dt": dt,
                     "scheme": scheme,
                     "substep_nodes": run.info["runs"][0]["n_nodes"],
                     "wall_per_sim_s": wall / duration, "init_s": float("nan"),
                     "error": _error(s_run, s_td), "error_md": _error(s_run, s_md),
                     "ok": ok})
        log(f"  tetherdyn n={n} dt={dt} {scheme}: {rows[-1]['error']:.4f}, "
            f"{wall / duration:.4f} s/s")
    return {"rows": rows, "reference_cross_error": cross,
            "reference_md": {"segments": md_ref[0], "fraction": md_ref[1]},
            "reference_td": {"nodes": td_ref[0], "dt": td_ref[1], "scheme": td_ref[2]},
            "reference_td_failed": failed_refs}


def cheapest(rows, code, target, key="error"):
    """The cheapest converged run of ``code`` whose ``key`` error is within ``target``:
    ``"error"`` against the code's own finest run, ``"error_md"`` against MoorDyn's."""
    ok = [r for r in rows if r["code"] == code and r["ok"] and r.get(key, 1.0) <= target]
    return min(ok, key=lambda r: r["wall_per_sim_s"]) if ok else None


def scaling(case, nodes, duration, td_dt, log):
    out = []
    dt_fixed = moordyn_stable_dt(case.line, max(nodes), fraction=0.2, kbot=case.kbot,
                                 cbot=case.cbot)
    for n in nodes:
        _, w_fixed, _ = _md(case, n, 0.2, duration, tmax_ic=2.0, dt=dt_fixed)
        _, w_cfl, _ = _md(case, n, 0.2, duration, tmax_ic=2.0)
        _, w_td, ok = _td(case, n + 1, td_dt, duration)
        out.append({"nodes": n, "moordyn_fixed_dt": w_fixed / duration,
                    "moordyn_stable_dt": w_cfl / duration, "tetherdyn": w_td / duration,
                    "tetherdyn_ok": ok, "moordyn_dt_fixed": dt_fixed, "tetherdyn_dt": td_dt})
        log(f"  N={n}: MD fixed {w_fixed / duration:.4f}, MD stable {w_cfl / duration:.4f}, "
            f"TD {w_td / duration:.4f} s/s")
    return out


def _fmt(r, key="error"):
    if r is None:
        return "not reached"
    dt = f"{r['dt']:.2e}" if r["dt"] < 1e-2 else f"{r['dt']:g}"
    scheme = f", {r['scheme']}" if "scheme" in r else ""
    return (f"{r['wall_per_sim_s']:.4f} s/s (N={r['segments']}, dt={dt}{scheme}, "
            f"err {r[key]:.2%})")


def markdown(results):
    lines = [f"# bench_cable ({results['mode']}, {results['date']})", "",
             f"Machine: {results['machine']}. Duration {results['duration']} s per run, "
             f"{results.get('start', 'jump')} start. Wall time "
             "per simulated second (fastest of up to 3 repeats); MoorDyn excludes its "
             "initial-condition solve; error = max "
             "|T_F - T_F,ref| / range(T_F,ref) over all lines, 0.5 s running mean, against the "
             "code's own finest run.", ""]
    for name, res in results["cases"].items():
        acc = res["accuracy"]
        lines += [f"## {name}", "",
                  f"References: MoorDyn N={acc['reference_md']['segments']}, tetherdyn "
                  f"n={acc['reference_td']['nodes']} dt={acc['reference_td']['dt']} s "
                  f"{acc['reference_td'].get('scheme', 'newmark')}; they "
                  f"differ by {acc['reference_cross_error']:.2%} of the range."
                  + "".join(f" tetherdyn n={f['nodes']} dt={f['dt']} s failed: {f['message']}."
                            for f in acc.get("reference_td_failed", [])), "",
                  "| target | MoorDyn | tetherdyn | speed-up (MD/TD) |", "|---|---|---|---|"]
        for key, what in (("error", "own finest run"), ("error_md", "MoorDyn's finest run")):
            for target in (0.01, 0.02, 0.005):
                md = cheapest(acc["rows"], "MoorDyn", target, key)
                td = cheapest(acc["rows"], "tetherdyn", target, key)
                ratio = (f"{md['wall_per_sim_s'] / td['wall_per_sim_s']:.2f}x" if md and td
                         else "n/a")
                lines.append(f"| {target:.1%} of {what} | {_fmt(md, key)} | {_fmt(td, key)} | "
                             f"{ratio} |")
        lines += ["", "| code | segments | dt [s] | scheme | error (own) | error (MoorDyn ref) | "
                  "wall/sim s | init [s] |", "|---|---|---|---|---|---|---|---|"]
        for r in acc["rows"]:
            scheme = r.get("scheme", "RK4")
            lines.append(f"| {r['code']} | {r['segments']} | {r['dt']:.3g} | {scheme} | "
                         f"{r['error']:.2%}"
                         f"{'' if r['ok'] else ' (failed steps)'} | "
                         f"{r.get('error_md', float('nan')):.2%} | {r['wall_per_sim_s']:.4f} | "
                         f"{r['init_s']:.2f} |")
        if res.get("scaling"):
            lines += ["", "Cost growth with nodes (wall time per simulated second):", "",
                      "| segments | MoorDyn fixed dt | MoorDyn stable dt | tetherdyn fixed dt |",
                      "|---|---|---|---|"]
            for s in res["scaling"]:
                lines.append(f"| {s['nodes']} | {s['moordyn_fixed_dt']:.4f} | "
                             f"{s['moordyn_stable_dt']:.4f} | {s['tetherdyn']:.4f}"
                             f"{'' if s['tetherdyn_ok'] else ' (failed steps)'} |")
        lines.append("")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="30 s runs, smaller grids")
    parser.add_argument("--cases", default="catenary,catenary_soft,chain,taut,three_leg")
    parser.add_argument("--no-write", action="store_true", help="do not write results/")
    parser.add_argument("--jump-start", action="store_true",
                        help="start at the end of the stroke with a jump of acceleration")
    args = parser.parse_args(argv)
    quick = args.quick
    duration = 30.0 if quick else 100.0
    start = (lambda c: c) if args.jump_start else smooth_start

    def log(msg):
        print(msg, file=sys.stderr, flush=True)

    # compile tetherdyn's kernels before timing anything
    run_tetherdyn(taut_case(), 11, 0.1, 0.2)
    chain_md = [(20, 0.4), (40, 0.4), (40, 0.2), (80, 0.4), (80, 0.2)]
    nm, bd = "newmark", "bdf2"
    chain_td = [(21, 0.4, nm), (21, 0.2, nm), (41, 0.2, nm), (41, 0.1, nm), (81, 0.1, nm),
                (21, 0.4, bd), (21, 0.2, bd), (41, 0.2, bd), (21, 0.1, bd), (41, 0.1, bd),
                (11, 0.4, nm), (11, 0.4, bd), (21, 0.5, bd), (21, 0.6, bd)]
    if not quick:
        chain_md += [(160, 0.4)]
        chain_td += [(41, 0.05, nm), (41, 0.05, bd)]
    # the seabed chains' reference is BDF2 at a fine step: it converges in dt (0.0125 s and
    # 0.00625 s differ by 0.04 % of the tension range after the start), where the alpha = 1/2
    # rule damps nothing and carries the start's ringing (docs/theory/cable.md section 10)
    chain_ref = [(41, 0.0125, bd), (41, 0.025, bd), (81, 0.05, nm)]
    cat_md = [(40, 0.4), (80, 0.4), (80, 0.2)] + ([(160, 0.4)] if not quick else [])
    cat_td = [(21, 0.5, bd), (21, 0.2, bd), (41, 0.2, bd), (41, 0.1, bd), (81, 0.1, bd),
              (41, 0.05, bd), (81, 0.05, bd)]
    cat_ref = [(161, 0.025, bd), (81, 0.025, bd)]
    plan = {
        "catenary": (catenary_case(), cat_md, (320 if not quick else 160, 0.2), cat_td,
                     cat_ref),
        "catenary_soft": (catenary_case(3e4, 3e3), cat_md, (320 if not quick else 160, 0.2),
                          cat_td, cat_ref),
        "chain": (start(chain_case()), chain_md, (320 if not quick else 160, 0.2), chain_td,
                  chain_ref),
        "taut": (start(taut_case()), [(5, 0.4), (10, 0.4), (20, 0.4), (20, 0.2), (40, 0.2)],
                 (160, 0.2), [(6, 0.4, nm), (11, 0.4, nm), (11, 0.2, nm), (11, 0.1, nm),
                              (21, 0.05, nm), (6, 0.4, bd), (11, 0.4, bd), (11, 0.2, bd),
                              (6, 0.8, nm), (11, 0.8, nm), (6, 0.8, bd), (11, 0.8, bd),
                              (6, 0.5, bd), (6, 0.6, bd), (6, 0.6, nm)],
                 [(41, 0.025, nm), (41, 0.05, nm)]),
        "three_leg_catenary": (three_leg_catenary_case(), cat_md,
                               (320 if not quick else 160, 0.2), cat_td, cat_ref),
        "three_leg_catenary_soft": (three_leg_catenary_case(3e4, 3e3), cat_md,
                                    (320 if not quick else 160, 0.2), cat_td, cat_ref),
        "three_leg": (start(three_leg_case()), chain_md[:5], (160, 0.2),
                      chain_td[:5] + [(21, 0.4, bd), (21, 0.2, bd), (41, 0.2, bd),
                                      (41, 0.1, bd), (21, 0.5, bd), (21, 0.6, bd)],
                      chain_ref),
    }
    results = {"mode": "quick" if quick else "full", "duration": duration,
               "start": "jump" if args.jump_start else "smooth",
               "date": datetime.now(UTC).strftime("%Y-%m-%d %H:%M UTC"),
               "machine": f"{platform.processor() or platform.machine()}, "
                          f"python {platform.python_version()}", "cases": {}}
    for name in args.cases.split(","):
        case, md_grid, md_ref, td_grid, td_ref = plan[name]
        log(f"{name}: accuracy search")
        t0 = time.perf_counter()
        res = {"accuracy": accuracy(case, duration, md_grid, md_ref, td_grid, td_ref, log)}
        if name in ("chain", "taut"):
            log(f"{name}: cost growth with nodes")
            nodes = (20, 40, 80, 160) if quick else (20, 40, 80, 160, 320)
            res["scaling"] = scaling(case, nodes, 5.0 if quick else 10.0,
                                     0.1 if name == "chain" else 0.05, log)
        res["bench_wall_s"] = time.perf_counter() - t0
        results["cases"][name] = res
    text = markdown(results)
    print(text)
    if not args.no_write:
        out = HERE / "results"
        out.mkdir(exist_ok=True)
        stem = f"bench_cable_{results['mode']}" + ("_jump" if args.jump_start else "")
        (out / f"{stem}.json").write_text(json.dumps(results, indent=1, default=float))
        (out / f"{stem}.md").write_text(text + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
