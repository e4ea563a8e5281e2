"""The progress line of ``tetherdyn run`` and the notice before a cold start: the decisions, with
made-up clocks and caches (no run, no compile)."""

from __future__ import annotations

import importlib
import math
import os
import subprocess
import sys
import threading
import types
from pathlib import Path

import pytest

from tetherdyn.cli import compile_notice as cn
from tetherdyn.cli.run import RunClock

DT = 0.066


def test_clock_before_the_first_block_shows_the_start_up():
    clock = RunClock(99.0, DT, start=10.0)
    assert clock.describe(15.0) == "starting up 0:05"
    clock.compiling = True
    assert clock.describe(250.0) == "compiling the solver 4:00"
    assert clock.rate() is None and clock.remaining(250.0) is None
    assert clock.elapsed(250.0) == 0.0


def test_clock_counts_the_simulation_after_the_first_block_only():
    clock = RunClock(99.0, DT, start=0.0)
    clock.compiling = True
    clock.chunk(5 * DT, now=300.0)  # the first block: 5 steps after a 300 s compile
    assert clock.startup(400.0) == 300.0
    assert clock.rate() is None  # one block: no rate yet, and none made of the compile
    assert clock.describe(300.5) == "- steps/s  0:00 elapsed  -:-- left"
    clock.chunk(105 * DT, now=302.0)  # 100 steps in 2 s
    assert clock.steps == 105
    assert clock.rate() == pytest.approx(50.0)
    left = (1500 - 105) / 50.0  # steps left at 50 steps/s
    assert clock.remaining(302.0) == pytest.approx(left)
    assert clock.remaining(303.0) == pytest.approx(left - 1.0)  # counts down between blocks
    assert clock.remaining(302.0 + 2 * left) == 0.0
    assert clock.describe(303.0) == f"50 steps/s  0:03 elapsed  0:{round(left - 1):02d} left"
    assert clock.describe(303.0 + 3600.0) == "50 steps/s  1:00:03 elapsed  0:00 left"


def test_clock_stops_when_the_simulation_is_done():
    clock = RunClock(10 * DT, DT, start=0.0)
    clock.chunk(5 * DT, now=4.0)
    clock.chunk(10 * DT, now=5.0)  # the last block: then the file is closed and read back
    assert clock.done
    assert clock.elapsed(60.0) == 1.0
    assert clock.remaining(60.0) == 0.0
    assert clock.rate() == pytest.approx(5.0)


class _FakeKernel:
    """What :mod:`tetherdyn.cli.compile_notice` reads of a Numba dispatcher."""

    def __init__(self, index: Path, compiled: bool = False) -> None:
        self._cache = types.SimpleNamespace(_cache_file=types.SimpleNamespace(
            _index_path=str(index)))
        self.overloads = {"sig": object()} if compiled else {}


@pytest.fixture
def kernels(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> types.SimpleNamespace:
    mod = types.SimpleNamespace(statics=_FakeKernel(tmp_path / "statics.nbi"),
                                loop=_FakeKernel(tmp_path / "loop.nbi"))
    monkeypatch.setitem(sys.modules, "fake_kernels", mod)
    monkeypatch.setattr(cn, "KERNELS", {"large_angle": (
        cn.Kernel("fake_kernels", "statics", 0.4), cn.Kernel("fake_kernels", "loop", 4.2))})
    return mod


def test_notice_when_the_index_files_are_missing(kernels: types.SimpleNamespace, tmp_path: Path):
    assert cn.compile_minutes("large_angle") == pytest.approx(4.6)
    assert cn.compile_notice("large_angle") == ("compiling the solver (first run only, about "
                                                "5 min)")
    (tmp_path / "statics.nbi").write_bytes(b"")
    assert cn.compile_minutes("large_angle") == pytest.approx(4.2)
    (tmp_path / "loop.nbi").write_bytes(b"")
    assert cn.compile_notice("large_angle") is None


def test_no_notice_for_kernels_compiled_in_this_process_or_plain_python(
        kernels: types.SimpleNamespace, tmp_path: Path):
    kernels.statics = _FakeKernel(tmp_path / "statics.nbi", compiled=True)
    kernels.loop = lambda: None  # NUMBA_DISABLE_JIT=1: a plain function
    assert cn.compile_notice("large_angle") is None
    assert cn.compile_notice("no_such_formulation") is None


@pytest.mark.parametrize("formulation", list(cn.KERNELS))
def test_the_listed_kernels_exist(formulation: str):
    for k in cn.KERNELS[formulation]:
        dispatcher = getattr(importlib.import_module(k.module), k.name)
        if hasattr(dispatcher, "py_func"):  # compiled (not NUMBA_DISABLE_JIT=1)
            index = cn.cache_index(dispatcher)
            assert index is not None and index.suffix == ".nbi"


def test_a_run_with_an_empty_cache_says_it_compiles(tmp_path: Path):
    # the real thing up to the notice, then SIGTERM: the run is stopped before it compiles
    # the solver (about 5 CPU s: the start-up, with the few small kernels the case checks call)
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "numba")}
    env.pop("NUMBA_DISABLE_JIT", None)
    p = subprocess.Popen([sys.executable, "-m", "tetherdyn", "run",
                          "three_leg_buoy_jonswap_current", "-o", str(tmp_path / "out.nc"),
                          "--no-progress", "--no-summary"], env=env, text=True,
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    watchdog = threading.Timer(300.0, p.kill)  # a missing notice must not wait for the compile
    watchdog.start()
    lines: list[str] = []
    try:
        assert p.stderr is not None
        for line in p.stderr:
            lines.append(line)
            if line.startswith("compiling the solver"):
                break
    finally:
        p.terminate()
        p.wait(timeout=60)
        watchdog.cancel()
    minutes = math.ceil(sum(k.minutes for k in cn.KERNELS["large_angle"]))  # all of them cold
    assert lines and lines[-1].strip() == ("compiling the solver (first run only, about "
                                           f"{minutes} min)")
    assert not (tmp_path / "out.nc").exists()
