"""Wall time of the same cases with both coupled formulations, side by side.

Run: ``python benchmarks/bench_formulations.py [--quick]``.

Cases (SI, assumptions in tests/_peers/coupling_cases.py):
1. the thesis's sphere case (H 2.5 ft, T 4 s; 31 points; dt 0.066 s): large angle with 20 and
   50 buoy sub-steps (thesis range) against small angle with the analytic and the
   finite-difference Jacobian (once per step), the analytic one kept across steps ("reuse")
   and the analytic one at every iteration;
2. the two-leg disc case (dt 0.2 s, 20 steps).
The first call of each kernel specialization is excluded (a warm-up run). Printed: wall time,
ms per step, mean coupling iterations, line Newton iterations per step, run message.
"""

import sys
import time
from dataclasses import replace

import _root  # noqa: F401  (the repository root on sys.path, for tests._peers)

# isort: split
from tests._peers.coupling_cases import thesis_sphere, two_leg_disc

from tetherdyn.coupling import (
    CoupledOptions,
    SmallAngleOptions,
    simulate_coupled,
    simulate_small_angle,
)
from tetherdyn.statics import solve_equilibrium


def timed(fn, system, dt, n, eq, options):
    fn(system, dt, 2 * dt, options, initial=eq)  # warm-up
    t = time.perf_counter()
    run = fn(system, dt, n * dt, replace(options, shape_interval=10 * dt), initial=eq)
    return time.perf_counter() - t, run


def report(label, w, n, run):
    lit = run.line_iterations[1:].sum(axis=1).mean()
    print(f"| {label} | {w:.2f} | {1e3 * w / n:.2f} | {run.coupling_iterations[1:].mean():.2f} "
          f"| {lit:.1f} | {run.message} |")


def main(quick: bool) -> None:
    print("| case / formulation | wall [s] | ms/step | coupling it./step | line it./step "
          "| message |")
    print("|---|---|---|---|---|---|")
    s = thesis_sphere(ramp=10.0)
    eq = solve_equilibrium(s)
    n = 150 if quick else 1500
    for sub in (20, 50):
        w, run = timed(simulate_coupled, s, 0.066, n, eq, CoupledOptions(substeps=sub))
        report(f"sphere {n} steps, large angle, {sub} sub-steps", w, n, run)
    for jac, upd in (("analytic", "step"), ("analytic", "reuse"),
                     ("finite_difference", "step"), ("analytic", "iteration")):
        w, run = timed(simulate_small_angle, s, 0.066, n, eq,
                       SmallAngleOptions(jacobian=jac, jacobian_update=upd))
        report(f"sphere {n} steps, small angle, {jac} Jacobian per {upd}", w, n, run)
    s2 = two_leg_disc(height=0.4, ramp=3.0)
    eq2 = solve_equilibrium(s2)
    w, run = timed(simulate_coupled, s2, 0.2, 20, eq2, CoupledOptions(substeps=20))
    report("two-leg disc 20 steps, large angle, 20 sub-steps", w, 20, run)
    for upd in ("step", "reuse"):
        w, run = timed(simulate_small_angle, s2, 0.2, 20, eq2,
                       SmallAngleOptions(jacobian_update=upd))
        report(f"two-leg disc 20 steps, small angle, analytic Jacobian per {upd}", w, 20, run)


if __name__ == "__main__":
    main("--quick" in sys.argv)
