"""The restart checkpoint of a result file (:mod:`tetherdyn.io.checkpoint`): two slots, the one
whose records are committed taken on reading, whatever flush a kill interrupted."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import netCDF4
import numpy as np
from tests._peers import results_synthetic as S

from tetherdyn.io.checkpoint import GROUP, read_checkpoint
from tetherdyn.io.netcdf import ResultWriter, open_result


def _state(k: int) -> SimpleNamespace:
    """A checkpoint whose arrays say which block it follows (k), of every stored dtype."""
    return SimpleNamespace(digest="d" * 64, state={
        "carried.y": np.full((2, 3), 0.5 + k), "carried.counters": np.array([k, 7, 0]),
        "leg0.work.flag": np.array([k % 2 == 1]), "leg0.work.band": np.arange(4.0) * k,
        "run.rows": np.array([64 * (k + 1)])})


def _write(path: Path, n_blocks: int) -> None:
    with ResultWriter(path, S.layout()) as w:
        for k, ch in enumerate(S.chunks(64 * n_blocks, size=64)):
            w.append({**ch, "checkpoint": _state(k)})


def _read(path: Path):
    with netCDF4.Dataset(path, "r") as nc:
        return read_checkpoint(nc)


def test_the_last_committed_block_is_read_back_exactly(tmp_path: Path) -> None:
    _write(tmp_path / "r.nc", 3)
    cp = _read(tmp_path / "r.nc")
    assert cp is not None and cp.digest == "d" * 64
    assert cp.records == {"n_steps": 192, "n_shapes": 20, "n_events": 2}
    for name, arr in _state(2).state.items():
        assert cp.state[name].dtype == arr.dtype and cp.state[name].shape == arr.shape
        np.testing.assert_array_equal(cp.state[name], arr)
    # the outputs are the same as without a checkpoint (the group is apart from them)
    ref = tmp_path / "ref.nc"
    with ResultWriter(ref, S.layout()) as w:
        for ch in S.chunks(192, size=64):
            w.append(ch)
    assert open_result(tmp_path / "r.nc").identical(open_result(ref))


def test_a_slot_whose_records_are_not_committed_is_passed_over(tmp_path: Path) -> None:
    path = tmp_path / "r.nc"
    _write(path, 3)  # slot of block 2 committed, block 1 in the other
    with netCDF4.Dataset(path, "a") as nc:
        # the counts of block 2 did not reach the disk, its slot pointer did
        nc.setncattr("n_steps", np.int64(128))
    cp = _read(path)
    assert cp is not None and cp.records["n_steps"] == 128
    assert int(cp.state["carried.counters"][0]) == 1
    with netCDF4.Dataset(path, "a") as nc:
        nc.setncattr("n_steps", np.int64(192))
        g = nc.groups[GROUP]
        g.setncattr("slot", np.int64(1 - int(g.getncattr("slot"))))  # the pointer did not
    cp = _read(path)
    assert cp is not None and int(cp.state["carried.counters"][0]) == 1


def test_a_file_without_checkpoint_has_none(tmp_path: Path) -> None:
    with ResultWriter(tmp_path / "r.nc", S.layout()) as w:
        w.append(S.chunk(0, 10))
    assert _read(tmp_path / "r.nc") is None


def test_reopen_continues_after_the_checkpoint(tmp_path: Path) -> None:
    path, ref = tmp_path / "r.nc", tmp_path / "ref.nc"
    _write(ref, 4)
    _write(path, 2)
    cp = _read(path)
    assert cp is not None
    w = ResultWriter.reopen(path, cp)
    for k, ch in enumerate(S.chunks(256, size=64)[2:], start=2):
        w.append({**ch, "checkpoint": _state(k)})
    w.close()
    assert open_result(path).identical(open_result(ref))
    again = _read(path)
    assert again is not None and again.records == _read(ref).records
