"""Where a seabed line's cost goes as the seabed stiffens: Newton iterations and sweeps.

Run ``python benchmarks/seabed_sweeps.py [--duration 30]`` (about 2 minutes warm on an idle
2-core machine; the first run compiles the line kernels).

The catenary of ``bench_cable`` (``tests/_peers/cable_peers.py:catenary_case``: 250 m of
chain, about 70 m of it on the seabed, the fairlead surging 5 m at 10 s after a 10 s ramp) on
seabeds of kBot 3e4, 3e6 (MoorDyn's default) and 3e8 Pa/m with cBot = kBot / 10 s, nodal
contact, at n 41 with dt 0.2 s and 0.1 s, through ``run_tetherdyn`` of
``tests/_peers/cable_peers.py`` (:func:`tetherdyn.cable.simulate_line`).
Per time step: the Newton iterations, the sweeps along the line for a residual
(``LineRun.sweeps``: each trial point of a line search is one) and how many of them were cut
short by a substep whose collocation stage equations had no solution, the sweeps for a
Jacobian; then the CPU seconds per simulated second (best of two runs after a warm-up) and the
steps that did not converge on the first try (``LineRun.step_status``, by
:class:`tetherdyn.enums.LineStatus`).

``--motions`` runs instead the same line on kBot 3e6 and 3e8 Pa/m under four other fairlead
motions (surge amplitude 3, 5, 7 and 4 m at periods 10, 8, 12 and 14 s), n 41 at dt 0.2 and
0.1 s, and prints the residual sweeps a step and the steps not clean for each, with the
totals: how robust the counts above are to the motion (about 3 minutes).
"""

from __future__ import annotations

import argparse
import collections
import dataclasses
import time
from typing import Any

import _root  # noqa: F401  (the repository root on sys.path, for tests._peers)

# isort: split
from tests._peers.cable_peers import catenary_case, run_tetherdyn

from tetherdyn.enums import LineStatus

BEDS = (3.0e4, 3.0e6, 3.0e8)
RUNS = ((41, 0.2), (41, 0.1))
#: ``--motions``: (surge amplitude [m], period [s]) of the fairlead.
MOTIONS = ((3.0, 10.0), (5.0, 8.0), (7.0, 12.0), (4.0, 14.0))


def run(kbot: float, n_points: int, dt: float, duration: float) -> tuple[dict[str, Any], float]:
    """The catenary on a seabed of ``kbot`` [Pa/m] (cBot = kBot / 10 s) through
    :func:`tests._peers.cable_peers.run_tetherdyn`: the line run's record (its ``info``) and
    the CPU seconds per simulated second (best of two after one warm-up)."""
    case = catenary_case(kbot, kbot / 10.0)
    run_tetherdyn(case, n_points, dt, duration)
    best = float("inf")
    record: dict[str, Any] = {}
    for _ in range(2):
        t0 = time.process_time()
        record = run_tetherdyn(case, n_points, dt, duration).info["runs"][0]
        best = min(best, time.process_time() - t0)
    return record, best / duration


def motions(duration: float) -> None:
    """The ``--motions`` table (module docstring)."""
    print("| kBot [Pa/m] | amplitude [m] | period [s] | dt [s] | residual sweeps | "
          "steps not clean |")
    print("|---:|---:|---:|---:|---:|---:|")
    sweeps = unclean = 0
    for kbot in BEDS[1:]:
        for amplitude, period in MOTIONS:
            base = catenary_case(kbot, kbot / 10.0)
            scale = amplitude / float(max(abs(base.amplitude)))
            case = dataclasses.replace(base, amplitude=base.amplitude * scale, period=period)
            for n_points, dt in RUNS:
                r = run_tetherdyn(case, n_points, dt, duration).info["runs"][0]
                status = r["step_status"][1:]
                bad = int((status != 0).sum())
                sweeps += r["sweeps"]["residual"]
                unclean += bad
                print(f"| {kbot:.0e} | {amplitude:g} | {period:g} | {dt} | "
                      f"{r['sweeps']['residual'] / status.size:.1f} | {bad} |", flush=True)
    print(f"\nIn all: {sweeps} residual sweeps, {unclean} steps not clean")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=30.0, help="simulated seconds")
    ap.add_argument("--motions", action="store_true",
                    help="the robustness table over four other fairlead motions")
    a = ap.parse_args()
    if a.motions:
        motions(a.duration)
        return
    print("| kBot [Pa/m] | n | dt [s] | Newton iterations | residual sweeps | of them "
          "failed | Jacobian sweeps | CPU s per s | steps not clean |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---|")
    for kbot in BEDS:
        for n_points, dt in RUNS:
            r, cost = run(kbot, n_points, dt, a.duration)
            status = r["step_status"][1:]
            steps = status.size
            sw = r["sweeps"]
            bad = collections.Counter(LineStatus(int(s)).name.lower() for s in status if s != 0)
            print(f"| {kbot:.0e} | {n_points} | {dt} | {r['mean_iterations']:.2f} | "
                  f"{sw['residual'] / steps:.1f} | "
                  f"{sw['collocation_failed'] / max(sw['residual'], 1):.0%} | "
                  f"{sw['jacobian'] / steps:.1f} | {cost:.4f} | "
                  f"{dict(sorted(bad.items())) or 'none'} |", flush=True)


if __name__ == "__main__":
    main()
