"""NetCDF files from threads: tetherdyn's netCDF4 calls hold xarray's lock
(:mod:`tetherdyn.io.netcdf_lock`), so results can be written while other threads read files
through xarray.

The HDF5 and netCDF-C libraries are not thread-safe. Without the lock, result files streamed by
threads while other threads read NetCDF data through xarray crash the process on this stack
(netCDF4 1.7.6, HDF5 2.2.0, xarray 2026.9.0): one round of ``tests/_peers/threaded_netcdf.py``
with 2 writers and 2 readers ended in SIGSEGV or SIGBUS in 10 of 10 runs, with 1 writer and 1
reader in 9 of 10 (``python -m tests._peers.threaded_netcdf DIR 1 2 2`` on the code before the
lock). With it, the 6 rounds of 2 and 2 below passed 10 runs of 10 (6.7 s each), and 30
rounds of 3 writers and 2 readers passed.
"""

from __future__ import annotations

import subprocess
import sys
import threading
from collections.abc import Callable
from pathlib import Path

import pytest
from tests._peers import results_synthetic as S
from tests._peers.threaded_netcdf import CHUNK, N_STEPS

from tetherdyn.io.netcdf import ResultWriter, open_result, update_attributes
from tetherdyn.io.resume import inspect_result
from tetherdyn.io.stored_case import stored_window
from tetherdyn.model.result import assemble, global_attributes

_ROOT = Path(__file__).resolve().parents[2]  # the checkout: tests._peers importable from it


def test_results_written_while_xarray_reads_in_other_threads(tmp_path: Path) -> None:
    # 6 rounds of 2 writers and 2 readers (a few seconds): without the lock one round
    # crashed every run measured (module notes), so 6 leave no chance to pass by luck
    proc = subprocess.run([sys.executable, "-m", "tests._peers.threaded_netcdf", str(tmp_path),
                           "6", "2", "2"], cwd=_ROOT, capture_output=True, text=True,
                          timeout=600, check=False)
    assert proc.returncode == 0, (proc.returncode, proc.stdout, proc.stderr[-3000:])
    assert proc.stdout.startswith("ok 6 ")
    assert int(proc.stdout.split()[2]) > 0  # the readers did read while the writers wrote
    ref = assemble(S.chunks(N_STEPS, size=CHUNK), S.layout())
    for i in range(2):
        assert open_result(tmp_path / f"out{i}.nc").identical(ref)


def _waits_for_xarrays_lock(call: Callable[[], object]) -> None:
    """``call`` run in a thread while this one holds xarray's HDF5 lock: it must not end
    before the lock is released (0.5 s is ample: each call takes milliseconds), then end
    without an error."""
    from xarray.backends.locks import HDF5_LOCK

    done = threading.Event()
    errors: list[BaseException] = []

    def run() -> None:
        try:
            call()
        except BaseException as exc:  # re-raised below, in the test's thread
            errors.append(exc)
        finally:
            done.set()

    with HDF5_LOCK:
        thread = threading.Thread(target=run)
        thread.start()
        ended_while_held = done.wait(0.5)
    thread.join(timeout=60)
    assert not ended_while_held, "the call ran while xarray held its lock"
    assert done.is_set()
    if errors:
        raise errors[0]


def _result(path: Path) -> Path:
    """A short result with the attributes every run writes (what inspect_result checks)."""
    attrs = {**global_attributes(), "case": "", "case_sha256": "", "settings": "{}"}
    with ResultWriter(path, S.layout(), attrs) as w:
        w.append(S.chunk(0, 10))
    return path


def test_writer_calls_wait_for_xarrays_lock(tmp_path: Path) -> None:
    p = tmp_path / "w.nc"
    _waits_for_xarrays_lock(lambda: ResultWriter(tmp_path / "new.nc", S.layout()).close())
    w = ResultWriter(p, S.layout())
    _waits_for_xarrays_lock(lambda: w.append(S.chunk(0, 10)))
    _waits_for_xarrays_lock(lambda: w.append_history("a line"))
    _waits_for_xarrays_lock(w.close)
    assert open_result(p).sizes["time"] == 10


@pytest.mark.parametrize("call", [
    lambda p: update_attributes(p, {"status_message": "checked"}),
    stored_window,
    inspect_result,
], ids=["update_attributes", "stored_window", "inspect_result"])
def test_file_reads_and_updates_wait_for_xarrays_lock(
        tmp_path: Path, call: Callable[[Path], object]) -> None:
    p = _result(tmp_path / "r.nc")
    _waits_for_xarrays_lock(lambda: call(p))
