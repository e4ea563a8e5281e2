"""Wall time of the coupled loop (run: ``python benchmarks/bench_coupled.py [--quick]``).

Cases (SI, assumptions in tests/_peers/coupling_cases.py):
1. the thesis's sphere case (31 integration points, dt 0.066 s, 1500 steps, 50 sub-steps);
2. the two-leg disc case (dt 0.2 s, 20 sub-steps), 20 steps;
3. cost versus the number of legs, 1..8 legs evenly spread around the disc, 10 steps (tangent
   interpolation throughout, so that the sweep measures the legs and not the ``auto`` rule);
4. the shipped chapter-5 two-leg case at 45 degrees (BDF2 legs heavier than the disc, dt 0.5 s,
   50 sub-steps), 40 steps;
5. the shipped three-leg example in its 200-component JONSWAP sea with current (dt 0.2 s),
   its first 10 s (quick) or 30 s: the sea evaluated exactly at every evaluation, and through
   the local expansion of :mod:`tetherdyn.waves.local_expansion` (the default), in the same
   process; the same legs in still water for scale.
Cases 1, 2 and 4 run with the consistent, tangent and linear force interpolations in the same
process: tangent against linear is the cost of the step stiffness (one Jacobian assembly and
three banded solves per leg and step) net of the iterations it saves; consistent against
tangent is the cost of its relaxed (Aitken) iteration. ``auto`` picks tangent for case 1 and
consistent for cases 2 and 4.
The first call of each kernel specialization is excluded (a warm-up run).
"""

import math
import sys
import time
from dataclasses import replace

import _root  # noqa: F401  (the repository root on sys.path, for tests._peers)

# isort: split
from tests._peers.coupling_cases import thesis_sphere, two_leg_disc

from tetherdyn.coupling import CoupledOptions, Leg, simulate_coupled
from tetherdyn.io.case import example_path, load_case
from tetherdyn.model.simulation import prepare_run
from tetherdyn.statics import solve_equilibrium

INTERPOLATIONS = ("consistent", "tangent", "linear")


def timed(system, dt, n, eq, options):
    simulate_coupled(system, dt, 2 * dt, options, initial=eq)  # warm-up
    t = time.perf_counter()
    run = simulate_coupled(system, dt, n * dt, replace(options, shape_interval=10 * dt),
                           initial=eq)
    return time.perf_counter() - t, run


def main(quick: bool) -> None:
    s = thesis_sphere(ramp=10.0)
    eq = solve_equilibrium(s)
    n = 150 if quick else 1500
    for interp in INTERPOLATIONS:
        w, run = timed(s, 0.066, n, eq, CoupledOptions(substeps=50, force_interpolation=interp))
        print(f"sphere ({interp}), {n} steps x 50 sub-steps: {w:.2f} s "
              f"({1e3 * w / n:.2f} ms/step), {run.message}, mean coupling iterations "
              f"{run.coupling_iterations[1:].mean():.2f}")
    s2 = two_leg_disc(height=0.4, ramp=3.0)
    eq2 = solve_equilibrium(s2)
    for interp in INTERPOLATIONS:
        w, run = timed(s2, 0.2, 20, eq2, CoupledOptions(substeps=20, force_interpolation=interp))
        print(f"two-leg disc ({interp}), 20 steps x 20 sub-steps: {w:.2f} s "
              f"({1e3 * w / 20:.1f} ms/step), {run.message}, mean coupling iterations "
              f"{run.coupling_iterations[1:].mean():.2f}")
    lt = s2.legs[0].line_type
    for k in range(1, 9):
        pts, legs = [], []
        for j in range(k):
            a = 2 * math.pi * j / k
            pts.append((0.9 * math.cos(a), 0.9 * math.sin(a), -0.3))
            legs.append(Leg(lt, 80.0, (60 * math.cos(a), 60 * math.sin(a), -40.0), j, 21))
        sk = replace(s2, buoy=replace(s2.buoy, attachment_points=pts), legs=legs)
        eqk = solve_equilibrium(sk)
        w, run = timed(sk, 0.2, 10, eqk, CoupledOptions(substeps=20, force_interpolation="tangent"))
        print(f"{k} legs: {1e3 * w / 10:.1f} ms/step ({run.message})")
    chapter5(10 if quick else 40)
    three_leg_sea(50 if quick else 150)


def chapter5(n: int) -> None:
    """The shipped 45-degree two-leg case, n steps of 0.5 s."""
    prep = prepare_run(load_case(example_path("two_leg_disc_45deg")))
    sub = prep.options.substeps
    dt = prep.settings.time_step
    for interp in INTERPOLATIONS:
        w, run = timed(prep.system, dt, n, prep.initial,
                       replace(prep.options, force_interpolation=interp))
        print(f"chapter-5 45 deg ({interp}), {n} steps x {sub} sub-steps: {w:.2f} s "
              f"({1e3 * w / n:.1f} ms/step), {run.message}, mean coupling iterations "
              f"{run.coupling_iterations[1:].mean():.2f}")


def three_leg_sea(n: int) -> None:
    """The shipped three-leg example, n steps: exact sea, expanded sea, still water."""
    from tetherdyn.waves.field import DEPTH, RHO, X_RADIUS, G, empty_env

    prep = prepare_run(load_case(example_path("three_leg_buoy_jonswap_current")))
    sub = prep.options.substeps
    dt = prep.settings.time_step
    k = prep.system.kernel_env
    exact = k._replace(rpar=k.rpar.copy())
    exact.rpar[X_RADIUS] = 0.0
    calm = empty_env(k.rpar[DEPTH], k.rpar[RHO], k.rpar[G])
    walls = {}
    for name, env in (("expanded", k), ("exact", exact), ("still water", calm)):
        w, run = timed(replace(prep.system, env=env), dt, n, prep.initial, prep.options)
        walls[name] = w
        print(f"three-leg example, sea {name}, {n} steps x {sub} sub-steps: {w:.2f} s "
              f"({1e3 * w / n:.1f} ms/step), {run.message}, mean coupling iterations "
              f"{run.coupling_iterations[1:].mean():.2f}")
    print(f"three-leg example: exact / expanded sea = {walls['exact'] / walls['expanded']:.2f}")


if __name__ == "__main__":
    main("--quick" in sys.argv)
