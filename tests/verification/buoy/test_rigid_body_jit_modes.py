"""The buoy loop is cached by Numba (cache=True) and also runs as plain Python
(NUMBA_DISABLE_JIT=1), giving the closed-form torque-free motion both ways."""

import os
import subprocess
import sys

SCRIPT = """
import math, sys
import numpy as np
from scipy.special import ellipj
from tetherdyn.buoy import time_loop
from tetherdyn.buoy.rigid_body import initial_state
from tetherdyn.buoy.simulate import RigidBodyProperties, simulate_buoy
run = simulate_buoy(RigidBodyProperties(mass=1.0, inertia=[1.0, 2.0, 3.0]),
                    initial_state=initial_state(omega_body=[1.0, 0.0, 1.0]), dt=0.01,
                    duration=1.0, scheme="rk4")
tau = 1.0 * math.sqrt(1.0 * 6.0 / 6.0)
sn, cn, dn, _ = ellipj(tau, 1.0 / 3.0)
ref = np.array([math.sqrt(2.0 / 2.0) * cn, math.sqrt(2.0 / 2.0) * sn, math.sqrt(6.0 / 6.0) * dn])
err = float(np.max(np.abs(run.omega_body[-1] - ref)))
stats = getattr(time_loop.run_buoy, "stats", None)
hits = sum(stats.cache_hits.values()) if stats is not None else -1
misses = sum(stats.cache_misses.values()) if stats is not None else -1
print(err, hits, misses)
"""


def run_script(env_extra):
    env = {**os.environ, **env_extra}
    out = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True,
                         env=env, check=True, timeout=300)
    err, hits, misses = out.stdout.split()
    return float(err), int(hits), int(misses)


def test_loop_is_loaded_from_the_numba_cache():
    run_script({})  # make sure the cache is populated
    err, hits, misses = run_script({})
    assert err < 1e-8  # RK4 at dt = 0.01 over 1 s: ~1e-10 (validation-refs 6.4 closed form)
    assert hits >= 1 and misses == 0  # a fresh process compiled nothing: the index hit


def test_loop_runs_as_plain_python():
    err, hits, _ = run_script({"NUMBA_DISABLE_JIT": "1"})
    assert hits == -1  # plain Python function: no dispatcher
    assert err < 1e-8  # the same numbers as compiled (same arithmetic)
