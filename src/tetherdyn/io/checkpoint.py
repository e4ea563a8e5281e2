"""The restart checkpoint of a result file: two slots in the NetCDF group ``checkpoint``.

A run that writes a file (:class:`tetherdyn.io.netcdf.ResultWriter`) stores, with every block
of steps, the complete state of its coupled loop after that block
(:class:`tetherdyn.coupling.checkpoint.KernelCheckpoint`), so ``tetherdyn run --resume`` can
continue it exactly. The group holds:

- ``real (slot, real)`` and ``integer (slot, integer)``: the state's arrays packed end to end,
  float64 and int64 (the names, dtypes, shapes and offsets are the group attribute ``layout``,
  JSON);
- ``records (slot, record)``: the records committed with that state (``n_steps``, ``n_shapes``,
  ``n_events``) and 1 once the slot is written;
- attributes ``digest`` (of the run's compiled inputs) and ``slot``, the committed slot.

Crash safety: a block's state goes into the slot that is *not* committed, in the same flush as
its records; the slot becomes the committed one in the second flush, with the counts that
commit the records (:meth:`tetherdyn.io.netcdf.ResultWriter._sync`). A kill at any moment
leaves one slot whose records are all committed: :func:`read_checkpoint` takes the committed
slot if its records are, else the other one (a block whose counts reached the disk before its
slot did is computed again on resume, to the same numbers). Each slot is its own HDF5 chunk,
uncompressed, so writing one never moves the other.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["GROUP", "CheckpointSlots", "SavedCheckpoint", "read_checkpoint"]

#: Name of the group, and the record counts a slot keeps (in that order).
GROUP = "checkpoint"
RECORDS = ("n_steps", "n_shapes", "n_events")


def _layout(state: Mapping[str, NDArray[Any]]) -> list[list[Any]]:
    """``[name, kind ("real" or "integer"), dtype, shape, offset]`` of every array."""
    out: list[list[Any]] = []
    offset = {"real": 0, "integer": 0}
    for name, arr in state.items():
        kind = "real" if arr.dtype.kind == "f" else "integer"
        if arr.dtype.kind not in "fiub":
            raise TypeError(f"checkpoint array {name}: dtype {arr.dtype} is not stored")
        out.append([name, kind, arr.dtype.str, list(arr.shape), offset[kind]])
        offset[kind] += int(arr.size)
    return out


def _sizes(layout: list[list[Any]]) -> dict[str, int]:
    sizes = {"real": 0, "integer": 0}
    for _, kind, _, shape, offset in layout:
        sizes[kind] = max(sizes[kind], offset + int(np.prod(shape, dtype=np.int64)))
    return sizes


def _pack(state: Mapping[str, NDArray[Any]], layout: list[list[Any]]
          ) -> dict[str, NDArray[Any]]:
    sizes = _sizes(layout)
    out = {"real": np.zeros(max(sizes["real"], 1)),
           "integer": np.zeros(max(sizes["integer"], 1), dtype=np.int64)}
    for name, kind, _, shape, offset in layout:
        a = np.asarray(state[name])
        if list(a.shape) != shape:
            raise ValueError(f"checkpoint array {name}: shape {a.shape}, its layout {shape}")
        out[kind][offset:offset + a.size] = a.reshape(-1)
    return out


def _unpack(real: NDArray[Any], integer: NDArray[Any], layout: list[list[Any]]
            ) -> dict[str, NDArray[Any]]:
    src = {"real": real, "integer": integer}
    out = {}
    for name, kind, dtype, shape, offset in layout:
        n = int(np.prod(shape, dtype=np.int64))
        out[name] = src[kind][offset:offset + n].astype(np.dtype(dtype)).reshape(shape)
    return out


class CheckpointSlots:
    """The checkpoint slots of an open result file (``netCDF4.Dataset``), written by its
    :class:`~tetherdyn.io.netcdf.ResultWriter`.

    Parameters
    ----------
    nc : netCDF4.Dataset
        The file, open for writing. The slots make netCDF4 calls of their own: they are used
        inside the writer's methods, which hold the lock of every netCDF4 call
        (:mod:`tetherdyn.io.netcdf_lock`).
    committed : int
        The slot committed so far (-1: none); a resumed file passes the slot it resumes
        from, committed again at the next commit.
    """

    def __init__(self, nc: Any, committed: int = -1) -> None:
        self._nc = nc
        self.committed = committed
        self.pending: int | None = committed if committed >= 0 else None
        self._layout: list[list[Any]] | None = None
        if GROUP in nc.groups:
            self._layout = json.loads(nc.groups[GROUP].getncattr("layout"))

    def _create(self, state: Mapping[str, NDArray[Any]], digest: str) -> Any:
        layout = _layout(state)
        sizes = _sizes(layout)
        g = self._nc.createGroup(GROUP)
        g.createDimension("slot", 2)
        g.createDimension("record", len(RECORDS) + 1)
        specs = (("real", "f8", "kernel state, floating-point arrays packed (see layout)"),
                 ("integer", "i8", "kernel state, integer arrays packed (see layout)"))
        for name, dtype, long_name in specs:
            g.createDimension(name, max(sizes[name], 1))
            v = g.createVariable(name, dtype, ("slot", name), fill_value=False,
                                 chunksizes=(1, max(sizes[name], 1)))
            v.setncatts({"long_name": long_name, "units": "1"})
        v = g.createVariable("records", "i8", ("slot", "record"), fill_value=False,
                             chunksizes=(1, len(RECORDS) + 1))
        v.setncatts({"long_name": "records committed with the slot's state: "
                                  + ", ".join(RECORDS) + ", then 1 once written",
                     "units": "1"})
        v[...] = np.zeros((2, len(RECORDS) + 1), dtype=np.int64)
        g.setncatts({"layout": json.dumps(layout), "digest": digest, "slot": np.int64(-1),
                     "comment": "state of the coupled loop after the last committed block, "
                                "for tetherdyn run --resume (docs/outputs.md)"})
        self._layout = layout
        return g

    def write(self, checkpoint: Any, records: Mapping[str, int]) -> None:
        """Write ``checkpoint`` (``.state``, ``.digest``) with the ``records`` it belongs to
        into the slot not committed; it is committed by :meth:`commit`."""
        state, digest = checkpoint.state, checkpoint.digest
        g = (self._nc.groups[GROUP] if GROUP in self._nc.groups
             else self._create(state, digest))
        assert self._layout is not None
        if g.getncattr("digest") != digest or [r[0] for r in self._layout] != list(state):
            raise ValueError(f"{GROUP}: the state of another run")
        slot = 1 - self.committed if self.committed >= 0 else 0
        packed = _pack(state, self._layout)
        g.variables["real"][slot, :] = packed["real"]
        g.variables["integer"][slot, :] = packed["integer"]
        g.variables["records"][slot, :] = [*(int(records[k]) for k in RECORDS), 1]
        self.pending = slot

    def commit(self) -> None:
        """Make the slot last written the committed one (in the flush of the counts)."""
        if self.pending is None or GROUP not in self._nc.groups:
            return
        self._nc.groups[GROUP].setncattr("slot", np.int64(self.pending))
        self.committed, self.pending = self.pending, None


@dataclass(frozen=True)
class SavedCheckpoint:
    """The checkpoint a resume starts from.

    Attributes
    ----------
    state : dict of arrays
        The state's arrays by name.
    digest : str
        Digest of the run's compiled inputs.
    records : dict
        ``n_steps``, ``n_shapes``, ``n_events`` committed with it.
    slot : int
        Its slot.
    """

    state: dict[str, NDArray[Any]]
    digest: str
    records: dict[str, int]
    slot: int


def read_checkpoint(nc: Any) -> SavedCheckpoint | None:
    """The checkpoint of an open result file whose records are all committed (see the module
    notes), or ``None`` if the file has none. Called with the lock of every netCDF4 call
    held (the file opened by :func:`tetherdyn.io.stored_case.open_netcdf`)."""
    if GROUP not in nc.groups:
        return None
    g = nc.groups[GROUP]
    committed = {k: int(nc.getncattr(k)) for k in RECORDS}
    recs = np.asarray(g.variables["records"][...], dtype=np.int64)
    first = int(g.getncattr("slot"))
    for slot in ((first, 1 - first) if first >= 0 else (0, 1)):
        r = recs[slot]
        if r[-1] != 1 or any(int(r[i]) > committed[k] for i, k in enumerate(RECORDS)):
            continue
        layout = json.loads(g.getncattr("layout"))
        state = _unpack(np.asarray(g.variables["real"][slot, :], dtype=np.float64),
                        np.asarray(g.variables["integer"][slot, :], dtype=np.int64), layout)
        return SavedCheckpoint(state, str(g.getncattr("digest")),
                               {k: int(r[i]) for i, k in enumerate(RECORDS)}, slot)
    return None
