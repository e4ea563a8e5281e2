"""Cost of a coupled step against the number of legs, 1 to 8; the shipped multi-leg examples.

Run ``python benchmarks/bench_legs.py [--steps 30] [--repeats 3]`` (about 3 minutes on an
idle 2-core machine).

**The leg sweep.** Each case is built as a case file would be (a mapping validated by
:func:`tetherdyn.io.case.validate_case`): the hull, chain and seabed of the shipped
``three_leg_buoy_jonswap_current`` (a 3 m discus buoy, 120 m of 22 mm chain a leg, 41 points, in
50 m of water), with n identical legs spread evenly in azimuth, fairleads on the keel 1.2 m
from the axis and anchors on the seabed 100 m out; a regular Airy wave (2 m, 9 s, towards
30 deg) and the example's 1/7 power-law current (1 m/s, but towards 180 deg so that a single leg
is taut), dt 0.2 s, 20 buoy sub-steps, BDF2 legs. The force interpolation is ``consistent`` for
every n (``auto`` would switch at the legs' mass ratio, between one and two legs). Each case
runs from its static equilibrium for ``--steps`` steps, ``--repeats`` times after a warm-up
run, through :func:`tetherdyn.coupling.simulate_coupled`; the figure is the median wall time per
step. The kernel's counters give the line solves and Newton iterations behind it. The fit is
least squares, ms/step = a + b n.

**The examples**: ``two_leg_disc_0deg`` (thesis chapter 5, dt 0.5 s, 50 sub-steps) and
``three_leg_buoy_jonswap_current`` (its 200-component sea through the local expansion, dt 0.2 s,
20 sub-steps), each with its own settings, from t = 0 (the ramp's start) for ``--steps`` steps.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import time
from dataclasses import replace
from typing import Any

import numpy as np

from tetherdyn.coupling import simulate_coupled
from tetherdyn.io.case import example_path, load_case, validate_case
from tetherdyn.model.simulation import prepare_run

#: Fairlead radius on the keel and anchor radius on the seabed [m].
FAIRLEAD_RADIUS, ANCHOR_RADIUS = 1.2, 100.0


def legs_case(n: int) -> dict[str, Any]:
    """The case mapping with ``n`` legs (see the module docstring)."""
    points, lines = {}, []
    for k in range(n):
        a = 2.0 * math.pi * k / n
        c, s = math.cos(a), math.sin(a)
        points[f"fairlead_{k + 1}"] = [FAIRLEAD_RADIUS * c, FAIRLEAD_RADIUS * s, 0.0]
        lines.append({"name": f"leg_{k + 1}", "line_type": "chain_22mm", "length": 120,
                      "n_points": 41,
                      "start": {"kind": "anchor",
                                "position": [ANCHOR_RADIUS * c, ANCHOR_RADIUS * s, -50.0]},
                      "end": {"kind": "buoy", "point": f"fairlead_{k + 1}"}})
    return {
        "name": f"legs_{n}", "units": "SI",
        "environment": {
            "depth": 50, "water_density": 1025, "gravity": 9.81,
            "waves": {"kind": "airy", "height": 2.0, "period": 9.0, "heading": 30,
                      "ramp": "20 s"},
            "current": {"kind": "power_law", "speed": 1.0, "exponent": 1.0 / 7.0,
                        "heading": 180},
            "seabed": {"stiffness": 1.0e4, "damping": 1.0e3, "friction": 0.5},
        },
        "buoy": {
            "mass": 2500, "shape": {"kind": "cylinder", "diameter": 3.0, "height": 1.5},
            "centre_of_gravity": 0.6, "inertia": {"axial": 2812, "transverse": 1875},
            "attachment_points": points, "drag_axial": 1.0, "drag_transverse": 0.8,
            "added_mass": {"source": "user", "C_A11": 2.225, "C_A22": 0.291, "C_A33": 0.291,
                           "C_A26": 0.1887, "C_A66": 0.1434},
            "hydrostatics": "axial", "initial_position": [0, 0, 0.0],
        },
        "line_types": {"chain_22mm": {"diameter": 0.0396, "mass_per_length": 9.63,
                                      "cdn": 1.33, "cdt": 0.64, "can": 1.0, "cat": 0.5,
                                      "law": {"kind": "elastic", "ea": 4.13e7}}},
        "lines": lines,
        "solver": {"time_step": "0.2 s", "duration": "600 s", "substeps": 20,
                   "line_scheme": "bdf2", "tolerance": 0.001, "max_iterations": 50,
                   "force_interpolation": "consistent", "formulation": "large_angle"},
    }


def per_step(prep: Any, steps: int, repeats: int) -> dict[str, float]:
    """Median wall time per step [s] of ``steps`` steps from the prepared state, and the run's
    counters per step."""
    dt = prep.settings.time_step
    opts = replace(prep.options, shape_interval=10 * dt)

    def run() -> Any:
        return simulate_coupled(prep.system, dt, steps * dt, opts, initial=prep.initial)

    run()  # warm-up: the first call loads the compiled code
    cpus, walls = [], []
    res = None
    for _ in range(repeats):
        t, c = time.perf_counter(), time.process_time()
        res = run()
        cpus.append((time.process_time() - c) / steps)
        walls.append((time.perf_counter() - t) / steps)
    assert res is not None
    cit = res.coupling_iterations[1:]
    lit = res.line_iterations[1:]
    n_legs = lit.shape[1]
    s = statistics.median(cpus)
    solves = n_legs * (1.0 + float(np.mean(cit)))
    newton = float(np.mean(lit.sum(axis=1)))
    return {"s": s, "min": min(cpus), "max": max(cpus), "wall": statistics.median(walls),
            "cit": float(np.mean(cit)), "lit_leg": newton / n_legs if n_legs else 0.0,
            "per_solve": s / solves if solves else math.nan,
            "per_newton": s / newton if newton else math.nan,
            "legs": n_legs, "message": res.message,
            "interp": res.settings["force_interpolation"]}


def fit(ns: list[int] | list[float], ms: list[float]) -> tuple[float, float, float, float]:
    """Least-squares ``ms = a + b n``: (a, b, R^2, largest |residual| / value)."""
    x, y = np.asarray(ns, dtype=float), np.asarray(ms, dtype=float)
    b, a = np.polyfit(x, y, 1)
    r = y - (a + b * x)
    r2 = 1.0 - float(np.sum(r**2) / np.sum((y - y.mean()) ** 2))
    return float(a), float(b), r2, float(np.max(np.abs(r) / y))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=30)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--max-legs", type=int, default=8)
    a = ap.parse_args()
    loads = [os.getloadavg()[0]]
    print(f"# Coupled cost per step against legs ({a.steps} steps, median of {a.repeats})\n")
    print("| legs | CPU ms/step (min-max) | wall ms/step | buoy-line iterations | "
          "Newton iterations per leg and step | ms per leg solve | ms per Newton iteration |"
          "\n|---:|---:|---:|---:|---:|---:|---:|")
    ns, ms, newton = [], [], []
    for n in range(1, a.max_legs + 1):
        prep = prepare_run(validate_case(legs_case(n)))
        r = per_step(prep, a.steps, a.repeats)
        ns.append(n)
        ms.append(1e3 * r["s"])
        newton.append(n * r["lit_leg"])
        print(f"| {n} | {1e3 * r['s']:.1f} ({1e3 * r['min']:.1f}-{1e3 * r['max']:.1f}) | "
              f"{1e3 * r['wall']:.1f} | {r['cit']:.2f} | {r['lit_leg']:.2f} | "
              f"{1e3 * r['per_solve']:.2f} | {1e3 * r['per_newton']:.2f} |", flush=True)
        loads.append(os.getloadavg()[0])
    a0, b0, r2, worst = fit(ns, ms)
    print(f"\nfit: CPU ms/step = {a0:.2f} + {b0:.2f} n (R^2 = {r2:.4f}, largest residual "
          f"{100 * worst:.1f} % of the value)")
    a1, b1, r21, worst1 = fit(newton, ms)
    print(f"fit against the line Newton iterations per step N: CPU ms/step = {a1:.2f} + "
          f"{b1:.2f} N (R^2 = {r21:.4f}, largest residual {100 * worst1:.1f} %)")
    print("\n| example | steps | CPU ms/step (min-max) | wall ms/step | legs | interpolation | "
          "buoy-line iterations | Newton iterations per leg and step |"
          "\n|---|---:|---:|---:|---:|---|---:|---:|")
    for name in ("two_leg_disc_0deg", "three_leg_buoy_jonswap_current"):
        prep = prepare_run(load_case(example_path(name)))
        r = per_step(prep, a.steps, a.repeats)
        print(f"| {name} | {a.steps} | {1e3 * r['s']:.1f} ({1e3 * r['min']:.1f}-"
              f"{1e3 * r['max']:.1f}) | {1e3 * r['wall']:.1f} | {r['legs']} | {r['interp']} | "
              f"{r['cit']:.2f} | {r['lit_leg']:.2f} |", flush=True)
        loads.append(os.getloadavg()[0])
    print(f"\nload average during the run: {min(loads):.2f}-{max(loads):.2f} on "
          f"{os.cpu_count()} cores")


if __name__ == "__main__":
    main()
