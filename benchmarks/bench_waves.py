"""Throughput of irregular-wave kinematics: compiled point kernel vs vectorized NumPy.

Velocity and local acceleration (Wheeler stretching, exact time derivative of the stretched
field) at 10,000 points for a 200-component JONSWAP sea, single thread, after warm-up; figures
in point-components per second. The NumPy version evaluates the same sums with (points x
components) arrays. Run ``python benchmarks/bench_waves.py``; add ``--cold-start`` to also time
a first import-and-run with the waves/current Numba caches deleted against a warm second run
(this deletes ``__pycache__/*.nbi|*.nbc`` of those two packages).
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import argparse
import pathlib
import subprocess
import sys
import time

import numpy as np

from tetherdyn.enums import SpectrumKind
from tetherdyn.waves import SpectralSea, make_environment
from tetherdyn.waves.batch import kinematics_many

N_POINTS, N_COMP, DEPTH = 10_000, 200, 100.0


def numpy_kinematics(comp: np.ndarray, x, y, z, t, h: float) -> np.ndarray:
    """Same sums as the kernel (Wheeler stretching), vectorized over points x components."""
    a, w, k, ph, cd, sd = (comp[:, i][None, :] for i in range(6))
    th = k * (x[:, None] * cd + y[:, None] * sd) - w * t[:, None] + ph
    c, s = np.cos(th), np.sin(th)
    eta = (a * c).sum(axis=1)
    eta_t = (a * w * s).sum(axis=1)
    zs = (z - eta) * h / (h + eta)
    dzs_dt = (-h * (z + h) / (h + eta) ** 2 * eta_t)[:, None]
    e2 = np.exp(-2.0 * k * h)
    ez = np.exp(k * zs[:, None])
    ezz = np.exp(-k * (zs[:, None] + 2.0 * h))
    ch = (ez + ezz) / (1.0 - e2)
    sh = (ez - ezz) / (1.0 - e2)
    aw = a * w
    uh = aw * ch * c
    out = np.empty((x.size, 6))
    out[:, 0] = (uh * cd).sum(axis=1)
    out[:, 1] = (uh * sd).sum(axis=1)
    out[:, 2] = (aw * sh * s).sum(axis=1)
    ut = aw * w * ch * s + aw * k * sh * c * dzs_dt
    out[:, 3] = (ut * cd).sum(axis=1)
    out[:, 4] = (ut * sd).sum(axis=1)
    out[:, 5] = (-aw * w * sh * c + aw * k * ch * s * dzs_dt).sum(axis=1)
    out[z > eta] = 0.0
    return out


def best_of(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def throughput() -> None:
    env = make_environment(depth=DEPTH, rho=1025.0, g=9.81,
                           waves=SpectralSea(SpectrumKind.JONSWAP, hs=6.0, tp=11.0, gamma=3.3,
                                             n_components=N_COMP, seed=1))
    rng = np.random.default_rng(0)
    x = rng.uniform(-200, 200, N_POINTS)
    y = rng.uniform(-200, 200, N_POINTS)
    z = rng.uniform(-DEPTH, 3.0, N_POINTS)
    t = rng.uniform(0, 1000, N_POINTS)
    out = np.empty((N_POINTS, 6))
    kinematics_many(env.kernel, x, y, z, t, out)  # warm-up (compile or load cache)
    ref = numpy_kinematics(env.components, x, y, z, t, DEPTH)
    err = np.max(np.abs(out - ref)) / np.max(np.abs(ref))
    t_jit = best_of(lambda: kinematics_many(env.kernel, x, y, z, t, out), 5)
    t_np = best_of(lambda: numpy_kinematics(env.components, x, y, z, t, DEPTH), 5)
    work = N_POINTS * N_COMP
    print(f"irregular-wave kinematics: {N_POINTS} points x {N_COMP} components, "
          f"velocity + acceleration, Wheeler, single thread (best of 5)")
    print(f"{'implementation':<24}{'time [ms]':>12}{'point-comp/s':>16}")
    print(f"{'numba kernel':<24}{1e3 * t_jit:>12.2f}{work / t_jit:>16.3e}")
    print(f"{'numpy vectorized':<24}{1e3 * t_np:>12.2f}{work / t_np:>16.3e}")
    print(f"ratio numba/numpy throughput: {t_np / t_jit:.2f}   "
          f"(max relative difference {err:.1e})")


def cold_start() -> None:
    src = pathlib.Path(__file__).resolve().parents[1] / "src" / "tetherdyn"
    code = ("import time; t0 = time.perf_counter(); import numpy as np; "
            "from tetherdyn.waves import make_environment, SpectralSea; "
            "from tetherdyn.enums import SpectrumKind; "
            "e = make_environment(depth=100.0, rho=1025.0, g=9.81, waves=SpectralSea("
            "SpectrumKind.JONSWAP, hs=6.0, tp=11.0, n_components=200)); "
            "e.kinematics(np.zeros(10), 0.0, -np.arange(10.0), 0.0); "
            "e.total_acceleration(0.0, 0.0, -1.0, 0.0); e.elevation(0.0, 0.0, 1.0); "
            "print(time.perf_counter() - t0)")
    for pkg in ("waves", "current"):
        for f in (src / pkg / "__pycache__").glob("*.nb[ic]"):
            f.unlink()
    runs = []
    for _ in range(2):
        res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             check=True)
        runs.append(float(res.stdout.strip().splitlines()[-1]))
    print(f"import + build + evaluate: cold cache {runs[0]:.2f} s, warm cache {runs[1]:.2f} s")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cold-start", action="store_true",
                        help="also time a cold-cache vs warm-cache import-and-run")
    args = parser.parse_args()
    throughput()
    if args.cold_start:
        cold_start()
