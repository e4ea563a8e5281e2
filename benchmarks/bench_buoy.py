"""Buoy benchmarks. Run ``python benchmarks/bench_buoy.py``.

Sections: (1) loads and hydrostatics kernels -- reserved for the buoy-loads part (B1);
(2) rigid-body time loop: wall time of a 100 s free-decay run.
"""

from __future__ import annotations

import math
import time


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
    bench_free_decay_100s()
