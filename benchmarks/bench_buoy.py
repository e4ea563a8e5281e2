"""Buoy benchmarks. Run ``python benchmarks/bench_buoy.py``.

Sections: (1) loads and hydrostatics kernels: cost of one evaluation of all buoy loads of a
tilted spar (50 strips, axial and exact hydrostatics); (2) rigid-body time loop: wall time of a
100 s free-decay run.
"""

from __future__ import annotations

import math
import time


# ----------------------------------------------------------------------------------------
# (1) loads and hydrostatics kernels (buoy.loads, buoy.hydrostatics)
# ----------------------------------------------------------------------------------------
def bench_loads_rhs() -> None:
    """Cost of one right-hand-side evaluation of the buoy loads [us].

    Tilted spar (cylinder R 0.5 m, H 10 m) in an Airy wave, drag and inertia in 50 strips,
    axial and exact hydrostatics; one tether point.
    """
    import numpy as np

    from tetherdyn.buoy import AddedMassSpec, BuoySpec, VerticalCylinder, pack_buoy
    from tetherdyn.buoy.loads import total_loads_into
    from tetherdyn.waves.environment import make_environment
    from tetherdyn.waves.specs import AiryWave

    env = make_environment(depth=50.0, rho=1025.0, g=9.81, waves=AiryWave(2.0, 8.0)).kernel
    a = 0.1
    rot = np.array([[math.cos(a), 0, math.sin(a)], [0, 1, 0], [-math.sin(a), 0, math.cos(a)]])
    for hydro in ("axial", "exact"):
        spec = BuoySpec(mass=5000.0, shape=VerticalCylinder(0.5, 10.0), keel_z=-6.0,
                        inertia_axial=600.0, inertia_transverse=40000.0, drag_axial=1.0,
                        drag_transverse=1.0, drag_integration="strips",
                        inertia_integration="strips", n_strips=50, hydrostatics=hydro,
                        attachment_points=[(0.0, 0.0, -6.0)],
                        added_mass=AddedMassSpec(C_A11=0.1, C_A22=1.0, C_A33=1.0,
                                                 C_A26=0.0, C_A66=0.0))
        bp = pack_buoy(spec).bp
        r, v, om = np.array([0.1, 0.0, -1.0]), np.array([0.2, 0.0, 0.1]), np.zeros(3)
        tp = np.array([[0.0, 0.0, -1.0e4]])
        out = np.zeros(8)
        total_loads_into(bp, env, r, rot, v, om, 1.0, tp, out)  # compile / warm
        n = 20000
        t0 = time.perf_counter()
        for i in range(n):
            total_loads_into(bp, env, r, rot, v, om, 1.0 + 1e-4 * i, tp, out)
        us = (time.perf_counter() - t0) / n * 1e6
        _loop(bp, env, r, rot, v, om, tp, out, 10)
        t0 = time.perf_counter()
        _loop(bp, env, r, rot, v, om, tp, out, n)
        us_k = (time.perf_counter() - t0) / n * 1e6
        print(f"buoy loads, 50 strips, {hydro:5s} hydrostatics: {us_k:6.2f} us per evaluation "
              f"in a compiled loop ({us:6.2f} us called from Python)")


_RUN = None


def _loop(bp, env, r, rot, v, om, tp, out, n):
    """Compiled loop over total_loads_into (what a time integrator inside the JIT sees)."""
    global _RUN
    if _RUN is None:
        import numba

        from tetherdyn.buoy.loads import total_loads_into

        @numba.njit
        def run(bp, env, r, rot, v, om, tp, out, n):
            s = 0.0
            for i in range(n):
                total_loads_into(bp, env, r, rot, v, om, 1.0 + 1e-4 * i, tp, out)
                s += out[0]
            return s

        _RUN = run
    return _RUN(bp, env, r, rot, v, om, tp, out, n)


# ----------------------------------------------------------------------------------------
# (2) rigid-body time loop (kinematics / integrate / buoy.rigid_body, buoy.simulate)
# ----------------------------------------------------------------------------------------
def bench_free_decay_100s() -> None:
    """Heave free decay of a floating sphere (R = 1 m), 100 s at dt = 0.01 s, each scheme."""
    from tetherdyn.buoy.rigid_body import initial_state
    from tetherdyn.buoy.shapes import Sphere
    from tetherdyn.buoy.simulate import simulate_buoy
    from tetherdyn.buoy.spec import AddedMassSpec, BuoySpec
    from tetherdyn.waves.field import empty_env

    rho, g, r = 1025.0, 9.81, 1.0
    vh = 2.0 / 3.0 * math.pi * r**3
    am = AddedMassSpec(source="user", C_A11=0.42189, C_A22=0.5, C_A33=0.5, C_A26=0.0,
                       C_A66=0.0, scaling="constant", reference_volume=vh)
    spec = BuoySpec(mass=rho * vh, shape=Sphere(r), keel_z=-r, inertia_axial=1.0,
                    inertia_transverse=1.0, added_mass=am)
    env = empty_env(100.0, rho, g)
    y0 = initial_state(position=[0.0, 0.0, 0.05], quaternion=[math.cos(0.025), 0.0,
                                                              math.sin(0.025), 0.0])
    for scheme in ("heun", "abm4", "rk4"):
        simulate_buoy(spec, env, dt=0.01, duration=0.1, scheme=scheme, initial_state=y0)  # warm
        t0 = time.perf_counter()
        run = simulate_buoy(spec, env, dt=0.01, duration=100.0, scheme=scheme, initial_state=y0)
        wall = time.perf_counter() - t0
        n = len(run.time) - 1
        evals = 4 * n if scheme == "rk4" else int(run.corrector_iterations.sum()) + n
        print(f"free decay 100 s, dt 0.01 s, {scheme:5s}: {wall * 1e3:8.1f} ms "
              f"({n} steps, {evals} right-hand-side evaluations)")


if __name__ == "__main__":
    bench_loads_rhs()
    bench_free_decay_100s()
