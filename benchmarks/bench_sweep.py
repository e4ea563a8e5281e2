"""Throughput of ``tetherdyn sweep``. Run ``python benchmarks/bench_sweep.py [--cases N]
[--duration D]``.

The same N cases (``osu_sphere_test5``, ``buoy.added_mass.C_A26`` from -0.5 to 0 in N values,
each D of simulated time) are run three ways, each from a cold process:

* one by one in a shell-like loop: ``tetherdyn run CASE_i.yaml`` per case, each a new process
  (start-up, loading the compiled kernels, the run, writing its file);
* ``tetherdyn sweep --workers 1`` and ``--workers 2``: a local Dask cluster (its start-up
  included), the cases sent as tasks.

The table gives the wall time of each, its cases per minute and, against the compute of one
case in a warm process (``tetherdyn.run`` timed in this process after a first run), the wall
time per case beyond that compute: the overhead of a case's process or task.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
import time
import warnings
from pathlib import Path


def _cases(folder: Path, n: int) -> list[tuple[float, Path]]:
    from tetherdyn.io.case import example_path

    text = example_path("osu_sphere_test5").read_text()
    out = []
    for i in range(n):
        c = -0.5 + 0.5 * i / max(1, n - 1)
        p = folder / f"case_{i}.yaml"
        p.write_text(text.replace("C_A26: -0.5 ", f"C_A26: {c!r} "))
        out.append((c, p))
    return out


def _loop(cases: list[tuple[float, Path]], duration: str, folder: Path) -> float:
    t0 = time.perf_counter()
    for i, (_, p) in enumerate(cases):
        subprocess.run([sys.executable, "-m", "tetherdyn.cli.main", "run", str(p),
                        "--duration", duration, "-o", str(folder / f"one_{i}.nc"), "--force",
                        "--no-progress", "--no-summary"], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def _sweep(n: int, duration: str, workers: int, folder: Path) -> float:
    out = folder / f"sweep_{workers}.nc"
    shutil.rmtree(folder / f"sweep_{workers}.nc.d", ignore_errors=True)
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "tetherdyn.cli.main", "sweep", "osu_sphere_test5",
                    "--vary", f"buoy.added_mass.C_A26=-0.5:0:{n}", "--duration", duration,
                    "-o", str(out), "--workers", str(workers), "--force"], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def _compute(duration: str) -> float:
    """Wall time of one run in a warm process [s]."""
    import tetherdyn

    case = tetherdyn.load_case("osu_sphere_test5")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        tetherdyn.run(case, duration=duration)
        t0 = time.perf_counter()
        tetherdyn.run(case, duration=duration)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cases", type=int, default=8)
    ap.add_argument("--duration", default="9.9 s", help="simulated time of each case")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench-sweep-") as tmp:
        folder = Path(tmp)
        cases = _cases(folder, args.cases)
        compute = _compute(args.duration)
        rows = [("one by one (tetherdyn run per case)", _loop(cases, args.duration, folder)),
                ("tetherdyn sweep --workers 1", _sweep(args.cases, args.duration, 1, folder)),
                ("tetherdyn sweep --workers 2", _sweep(args.cases, args.duration, 2, folder))]
    n = args.cases
    print(f"{n} cases of osu_sphere_test5, {args.duration} each; one case's compute in a warm "
          f"process: {compute:.2f} s")
    print()
    print("| how | wall [s] | cases per minute | wall per case beyond its compute [s] |")
    print("|---|---|---|---|")
    for label, wall in rows:
        workers = 2 if label.endswith("2") else 1
        beyond = wall * workers / n - compute
        print(f"| {label} | {wall:.1f} | {60 * n / wall:.1f} | {beyond:.2f} |")


if __name__ == "__main__":
    main()
