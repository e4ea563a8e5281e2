"""Whether a run starts by compiling the solver, and for about how long.

Numba compiles a kernel on its first call and keeps the machine code in its cache
(:mod:`tetherdyn._jit`: next to the sources, or in ``NUMBA_CACHE_DIR``); a run whose cache is
cold spends minutes compiling before its first step. ``tetherdyn run`` says so once, on stderr,
before the first compiled call: ``compiling the solver (first run only, about N min)``.

The cache is taken as warm when the index file Numba writes for each of a formulation's main
kernels (:data:`KERNELS`) exists. Importing the kernels' modules first runs
:func:`tetherdyn._jit.invalidate_stale_cache`, which deletes every cache file written for other
sources, so an index file that is there belongs to the current sources. A kernel already
compiled in this process, or running as plain Python (``NUMBA_DISABLE_JIT=1``), compiles nothing.
"""

from __future__ import annotations

import importlib
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class Kernel:
    """A compiled entry point of a run.

    Attributes
    ----------
    module, name : str
        Where the Numba dispatcher is (``tetherdyn.coupling.kernel``, ``run_block``).
    minutes : float
        Its compile time (with the kernels it calls that are not compiled yet), in CPU
        minutes on a 2-core development machine.
    """

    module: str
    name: str
    minutes: float


#: Formulation (``solver.formulation``; ``lines`` for a case without a buoy) -> the kernels a
#: run compiles, in call order: the line shooting of the initial statics (with the kernels it
#: calls), then the time loop. Compile times in CPU minutes (Numba compiles on one core, so
#: about the wall time of an idle machine), measured with an empty ``NUMBA_CACHE_DIR`` at
#: :data:`tetherdyn._jit.KERNEL_OPT` (benchmarks/README.md, "First run"): the statics as
#: ``prepare_run`` of ``osu_sphere_test5`` (52 CPU s), the whole ``tetherdyn run
#: osu_sphere_test5 --duration "1.98 s"`` (large angle 126 CPU s; with ``solver.formulation:
#: small_angle`` 141 CPU s) and ``tetherdyn run chain_catenary --duration "1 s"`` (lines,
#: 70 CPU s), the loops being the differences.
KERNELS: dict[str, tuple[Kernel, ...]] = {
    "large_angle": (Kernel("tetherdyn.cable.shooting", "solve_bvp", 0.86),
                    Kernel("tetherdyn.coupling.kernel", "run_block", 1.25)),
    "small_angle": (Kernel("tetherdyn.cable.shooting", "solve_bvp", 0.86),
                    Kernel("tetherdyn.coupling.small_angle_kernel", "run_block_small_angle",
                           1.5)),
    "lines": (Kernel("tetherdyn.cable.shooting", "solve_bvp", 0.86),
              Kernel("tetherdyn.cable.step", "line_step", 0.3)),
}


def cache_index(dispatcher: Any) -> Path | None:
    """The index file Numba writes for ``dispatcher``'s cached code; ``None`` when it has none
    (not a caching Numba dispatcher, e.g. under ``NUMBA_DISABLE_JIT=1``)."""
    cache = getattr(dispatcher, "_cache", None)
    index = getattr(getattr(cache, "_cache_file", None), "_index_path", None)
    return Path(index) if index else None


def needs_compile(dispatcher: Any) -> bool:
    """Whether calling ``dispatcher`` compiles it first: a Numba kernel with no machine code in
    this process and no index file in its cache."""
    index = cache_index(dispatcher)
    if index is None or getattr(dispatcher, "overloads", None):
        return False
    return not index.is_file()


def compile_minutes(formulation: str) -> float:
    """CPU minutes a run of ``formulation`` will spend compiling (0 when the cache is warm)."""
    total = 0.0
    for k in KERNELS.get(formulation, ()):
        if needs_compile(getattr(importlib.import_module(k.module), k.name)):
            total += k.minutes
    return total


def compile_notice(formulation: str) -> str | None:
    """The line ``tetherdyn run`` prints before a cold start, or ``None`` when warm."""
    minutes = compile_minutes(formulation)
    if minutes <= 0.0:
        return None
    return f"compiling the solver (first run only, about {max(1, math.ceil(minutes))} min)"
