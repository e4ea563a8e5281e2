"""Where a first run's compile time goes, kernel by kernel.

Run ``python benchmarks/compile_profile.py [--top 30] [-- ARGS...]`` (about 2.5 min of CPU on
the quick start's case): ``tetherdyn ARGS`` (default: ``run osu_sphere_test5 --duration
"1.98 s"`` into a temporary file) in this process with an empty Numba cache (a temporary
``NUMBA_CACHE_DIR``), every compile of a kernel timed through Numba's ``numba:compile`` event.

For each kernel: its inclusive CPU time (from the start of its compile to its end, the
compiles of the callees it typed first included) and its exclusive time (without those), and
the LLVM share of the exclusive time (Numba's ``llvm_lock`` timer of the compile result: IR
optimization and machine-code generation). Then the exclusive times summed by module. The
exclusive time of a kernel includes the machine code of every kernel it calls: Numba links
the callees' IR into each kernel's own module and generates its code again, so a kernel high
in the call tree (the coupled block, the legs' solve, the line step) pays for the whole tree
below it once more.
"""

from __future__ import annotations

import argparse
import collections
import os
import sys
import tempfile
import time
from typing import Any

DEFAULT_ARGS = ["run", "osu_sphere_test5", "--duration", "1.98 s", "--force", "--no-summary",
                "--no-progress"]


class _Timer:
    """Listener of ``numba:compile``: inclusive and exclusive CPU time per kernel."""

    def __init__(self) -> None:
        self.stack: list[list[Any]] = []
        self.inclusive: dict[str, float] = collections.defaultdict(float)
        self.exclusive: dict[str, float] = collections.defaultdict(float)
        self.count: collections.Counter[str] = collections.Counter()
        self.dispatchers: dict[str, Any] = {}
        self.children: dict[str, set[str]] = collections.defaultdict(set)

    def listener(self) -> Any:
        from numba.core import event

        timer = self

        class Listener(event.Listener):
            def on_start(self, ev: Any) -> None:
                d = ev.data["dispatcher"]
                f = getattr(d, "py_func", None)
                name = f"{f.__module__}.{f.__qualname__}" if f is not None else str(d)
                timer.dispatchers[name] = d
                if timer.stack:
                    timer.children[timer.stack[-1][0]].add(name)
                timer.stack.append([name, time.process_time(), 0.0])

            def on_end(self, ev: Any) -> None:
                name, t0, children = timer.stack.pop()
                dt = time.process_time() - t0
                timer.inclusive[name] += dt
                timer.exclusive[name] += dt - children
                timer.count[name] += 1
                if timer.stack:
                    timer.stack[-1][2] += dt

        return Listener()

    def llvm_inclusive(self, name: str) -> float:
        """Numba's ``llvm_lock`` timer of the kernel's compile results [s]: its callees'
        compiles under it included."""
        total = 0.0
        for cres in getattr(self.dispatchers[name], "overloads", {}).values():
            total += (cres.metadata or {}).get("timers", {}).get("llvm_lock", 0.0)
        return total

    def llvm_exclusive(self, name: str) -> float:
        """The kernel's LLVM time without that of the callees it compiled [s]."""
        return self.llvm_inclusive(name) - sum(self.llvm_inclusive(c)
                                               for c in self.children[name])


def _module(name: str) -> str:
    head = name.split(".<locals>")[0]
    return head.rsplit(".", 1)[0]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--top", type=int, default=30, help="kernels listed")
    ap.add_argument("args", nargs="*", help="arguments of tetherdyn (after --)")
    a = ap.parse_args()
    cache = tempfile.mkdtemp(prefix="tetherdyn-compile-")
    os.environ["NUMBA_CACHE_DIR"] = cache  # before Numba is imported
    args = a.args or [*DEFAULT_ARGS, "-o", os.path.join(cache, "run.nc")]
    from numba.core import event

    from tetherdyn.cli.main import main as tetherdyn

    timer = _Timer()
    event.register("numba:compile", timer.listener())
    t0 = time.process_time()
    try:
        tetherdyn(args)
    except SystemExit:
        pass
    total = time.process_time() - t0
    compiled = sum(timer.exclusive.values())
    llvm = sum(timer.llvm_exclusive(name) for name in timer.exclusive)
    print(f"tetherdyn {' '.join(args)}")
    print(f"CPU {total:.1f} s, of it compiling {compiled:.1f} s ({llvm:.1f} s in LLVM), "
          f"{len(timer.exclusive)} kernels")
    print()
    print("| kernel | compiles | inclusive [s] | exclusive [s] | of it LLVM [s] |")
    print("|---|---:|---:|---:|---:|")
    for name, ex in sorted(timer.exclusive.items(), key=lambda kv: -kv[1])[:a.top]:
        print(f"| `{name}` | {timer.count[name]} | {timer.inclusive[name]:.2f} | {ex:.2f} | "
              f"{timer.llvm_exclusive(name):.2f} |")
    print()
    modules: dict[str, float] = collections.defaultdict(float)
    for name, ex in timer.exclusive.items():
        modules[_module(name)] += ex
    print("| module | exclusive [s] | share |")
    print("|---|---:|---:|")
    for mod, ex in sorted(modules.items(), key=lambda kv: -kv[1])[:a.top]:
        print(f"| `{mod}` | {ex:.1f} | {ex / compiled:.0%} |")
    sys.stdout.flush()


if __name__ == "__main__":
    main()
