"""NetCDF results: streamed write = in-memory Dataset, round trips, status, kill safety."""

from __future__ import annotations

import contextlib
import hashlib
import signal
import subprocess
import sys
import time
import warnings
from collections.abc import Iterator
from pathlib import Path

import netCDF4
import numpy as np
import pytest
from tests._peers import results_synthetic as S

from tetherdyn.io.netcdf import InterruptedResultWarning, ResultWriter, open_result, write_dataset
from tetherdyn.model.result import assemble

_HELPER = Path(S.__file__)  # run as a script by the kill test


def _stream(path: Path, chunks: list[dict]) -> None:
    with ResultWriter(path, S.layout()) as w:
        for c in chunks:
            w.append(c)


def test_streamed_file_reads_back_identical_to_the_in_memory_dataset(tmp_path: Path) -> None:
    chunks = S.chunks(700, size=64)
    ref = assemble(chunks, S.layout())
    _stream(tmp_path / "a.nc", chunks)
    ds = open_result(tmp_path / "a.nc")
    assert ds.identical(ref)
    assert ds.attrs["status"] == "complete" and ds.sizes["time"] == 700


def test_write_read_round_trip_is_identical(tmp_path: Path) -> None:
    ref = assemble(S.chunks(300), S.layout())
    write_dataset(ref, tmp_path / "b.nc")
    assert open_result(tmp_path / "b.nc").identical(ref)


def test_same_input_gives_byte_identical_files(tmp_path: Path) -> None:
    chunks = S.chunks(400)
    _stream(tmp_path / "1.nc", chunks)
    time.sleep(1.1)  # a wall-clock timestamp in the file would now differ
    _stream(tmp_path / "2.nc", chunks)
    h = [hashlib.sha256((tmp_path / f"{i}.nc").read_bytes()).hexdigest() for i in (1, 2)]
    assert h[0] == h[1]


def test_a_running_file_is_reported_interrupted(tmp_path: Path) -> None:
    w = ResultWriter(tmp_path / "r.nc", S.layout())
    for c in S.chunks(200):
        w.append(c)
    # not closed: on disk it is what a killed run leaves (status "running")
    with netCDF4.Dataset(tmp_path / "r.nc") as nc:
        assert nc.status == "running"
    with pytest.warns(InterruptedResultWarning, match="200 steps"):
        ds = open_result(tmp_path / "r.nc")
    assert ds.attrs["status"] == "interrupted"
    assert ds.sizes["time"] == 200
    w.close()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert open_result(tmp_path / "r.nc").attrs["status"] == "complete"


def test_keyboard_interrupt_marks_the_file(tmp_path: Path) -> None:
    with pytest.raises(KeyboardInterrupt), ResultWriter(tmp_path / "k.nc", S.layout()) as w:
        w.append(S.chunk(0, 10))
        raise KeyboardInterrupt
    with pytest.warns(InterruptedResultWarning):
        ds = open_result(tmp_path / "k.nc")
    assert ds.attrs["status"] == "interrupted" and ds.sizes["time"] == 10


def test_uncommitted_records_are_not_returned(tmp_path: Path) -> None:
    p = tmp_path / "u.nc"
    _stream(p, S.chunks(128))
    with netCDF4.Dataset(p, "a") as nc:  # as if a kill hit between data and commit
        nc.variables["heave"][128:160] = np.ones(32)
    ds = open_result(p)
    assert ds.sizes["time"] == 128


def test_empty_run_gives_a_readable_file(tmp_path: Path) -> None:
    ResultWriter(tmp_path / "e.nc", S.layout()).close()
    ds = open_result(tmp_path / "e.nc")
    assert ds.sizes["time"] == 0 and list(ds["leg"].values) == list(S.LEGS)


@contextlib.contextmanager
def _writer_process(path: Path) -> Iterator[subprocess.Popen]:
    """A separate process streaming chunks of 64 steps into ``path`` until it is SIGKILLed
    (at the end of the block)."""
    proc = subprocess.Popen([sys.executable, str(_HELPER), str(path)], stdout=subprocess.PIPE,
                            text=True)
    try:
        assert proc.stdout is not None and proc.stdout.readline().strip() == "ready"
        yield proc
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)


def _assert_whole_chunks_as_written(ds) -> None:
    n = ds.sizes["time"]
    assert n >= 64 and n % 64 == 0  # whole committed chunks only
    ref = assemble(S.chunks(n), S.layout())
    ds.attrs.pop("status")
    ref.attrs.pop("status")
    assert ds.identical(ref)


def test_sigkill_leaves_a_readable_file_with_the_steps_so_far(tmp_path: Path) -> None:
    p = tmp_path / "kill.nc"
    with _writer_process(p):
        time.sleep(0.5)  # let it write many more chunks: the kill lands mid-stream
    with pytest.warns(InterruptedResultWarning):
        ds = open_result(p)
    _assert_whole_chunks_as_written(ds)


def test_a_file_another_process_is_writing_reads_its_committed_steps(tmp_path: Path) -> None:
    # HDF5 locks a file its writer holds open; open_result reads it through a copy
    p = tmp_path / "live.nc"
    with _writer_process(p) as proc:
        time.sleep(0.3)
        assert proc.poll() is None  # still writing
        with pytest.warns(InterruptedResultWarning):
            ds = open_result(p)
    _assert_whole_chunks_as_written(ds)
