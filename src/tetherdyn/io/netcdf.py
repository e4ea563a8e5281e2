"""Results on disk: a NetCDF4 file written as the run goes, and read back as an xarray Dataset.

:class:`ResultWriter` creates the file with unlimited ``time``, ``shape_time`` and ``event``
dimensions, writes every chunk of the coupled loop as it arrives and calls ``sync()`` (HDF5
flush) after it, so a run that is killed keeps every chunk written before. The global attribute
``status`` is ``"running"`` until :meth:`ResultWriter.close` sets ``"complete"``,
``"complete_unconverged"`` (the run reached its end with steps accepted without convergence,
counted in the attribute ``n_unconverged``), ``"interrupted"`` or ``"failed"``
(:data:`STATUSES`). The attributes ``n_steps``, ``n_shapes`` and ``n_events``
count the records *committed*: they are updated after all variables of a chunk are written, so
a chunk cut in the middle by a kill is ignored by :func:`open_result`. Every event of the run is
stored (the coupled loop loses none); ``event_counts`` (JSON) counts the committed ones by
kind. A chunk that carries the loop's ``checkpoint`` (its state after the block) has it stored
in the group ``checkpoint`` in the same two flushes (:mod:`tetherdyn.io.checkpoint`), and
:meth:`ResultWriter.reopen` continues such a file from it (``tetherdyn run --resume``).

:func:`open_result` reads a file into memory (the file is closed afterwards); a file whose
status is still ``"running"`` comes from a run that did not end: it is reported with a warning
and ``ds.attrs["status"] == "interrupted"``.

Every netCDF4 call of the writer holds xarray's lock (:mod:`tetherdyn.io.netcdf_lock`), which
is free between its calls: a run can write its file while other threads of the process read
or write files through xarray.

The writer adds no wall-clock time of its own: the same chunks and attributes give a
byte-identical file (a run's attributes carry the date of its ``history`` line:
:mod:`tetherdyn.io.provenance`).
"""

from __future__ import annotations

import time as _time
import warnings
from collections import Counter
from collections.abc import Mapping
from pathlib import Path
from types import TracebackType
from typing import Any

import numpy as np

from tetherdyn.io.checkpoint import CheckpointSlots, SavedCheckpoint
from tetherdyn.io.netcdf_lock import locked, netcdf_file
from tetherdyn.model.result import (
    COMPLETE,
    EVENT_COUNTS,
    EVENTS,
    FAILED,
    INTERRUPTED,
    RUNNING,
    SERIES,
    SHAPES,
    VARIABLES,
    ResultLayout,
    derive_chunk,
    derive_events,
    derive_shapes,
    global_attributes,
    kind_counts_json,
    layout_from_json,
    layout_with_chunk,
    reference_of,
)

__all__ = ["COMPLETE_UNCONVERGED", "STATUSES", "ResultWriter", "InterruptedResultWarning",
           "has_netcdf_signature", "open_result", "write_dataset"]

#: Status of a run that reached its end with steps accepted without convergence.
COMPLETE_UNCONVERGED = "complete_unconverged"
#: Every value of the global attribute ``status``.
STATUSES = (RUNNING, COMPLETE, COMPLETE_UNCONVERGED, INTERRUPTED, FAILED)

#: Records per HDF5 chunk along the growing dimensions.
TIME_CHUNK, SHAPE_CHUNK, EVENT_CHUNK = 512, 8, 64
#: Bookkeeping attributes (records committed).
COUNTS = {"time": "n_steps", "shape_time": "n_shapes", "event": "n_events"}


class InterruptedResultWarning(UserWarning):
    """The result file comes from a run that did not finish."""


def _nc_type(dtype: str) -> Any:
    return str if dtype == "str" else np.dtype(dtype)


class ResultWriter:
    """Append the chunks of a run to a NetCDF4 file.

    Parameters
    ----------
    path : path
        Output file (replaced if it exists, unless ``overwrite`` is false).
    layout : ResultLayout
        Legs, ends and output points of the run.
    attrs : mapping, optional
        Global attributes (default :func:`tetherdyn.model.result.global_attributes`); ``status``
        is managed by the writer.
    sync_interval : float
        Smallest wall time between two ``sync()`` calls [s]; 0 (default) syncs after every chunk.
        The data of every chunk is written when it arrives either way.
    overwrite : bool
        Replace an existing file (default); false: ``FileExistsError`` if ``path`` exists.

    Examples
    --------
    >>> with ResultWriter("out.nc", layout, attrs) as w:   # doctest: +SKIP
    ...     simulate_coupled(system, dt, duration, on_chunk=w.append)
    """

    @locked
    def __init__(self, path: str | Path, layout: ResultLayout,
                 attrs: Mapping[str, Any] | None = None, *, sync_interval: float = 0.0,
                 overwrite: bool = True) -> None:
        import netCDF4

        self.path = Path(path)
        self.layout = layout
        self.sync_interval = float(sync_interval)
        self._ref: np.ndarray | None = None
        self._counts = {"time": 0, "shape_time": 0, "event": 0}
        self._kinds: Counter[str] = Counter()
        self._last_sync = -np.inf
        self.status = RUNNING
        self._slots: CheckpointSlots | None = None
        if not overwrite and (self.path.exists() or self.path.is_symlink()):
            raise FileExistsError(f"{self.path}: the file exists")
        nc = netCDF4.Dataset(self.path, "w", clobber=overwrite, format="NETCDF4")
        self._nc: Any = nc
        a = dict(attrs) if attrs is not None else global_attributes()
        a["status"] = RUNNING
        for k in COUNTS.values():
            a[k] = np.int64(0)
        a[EVENT_COUNTS] = "{}"
        nc.setncatts(a)
        for d in ("time", "shape_time", "event"):
            nc.createDimension(d, None)
        self._defined = False
        self._sync(force=True)

    @classmethod
    @locked
    def reopen(cls, path: str | Path, checkpoint: SavedCheckpoint) -> ResultWriter:
        """Open a result file to continue it from ``checkpoint`` (read by
        :func:`tetherdyn.io.checkpoint.read_checkpoint`): the records past the checkpoint's are
        dropped (they are computed again), the status is ``running`` again, and the next chunk
        is appended after the checkpoint's records."""
        import netCDF4

        self = cls.__new__(cls)
        self.path = Path(path)
        nc = netCDF4.Dataset(self.path, "a")
        self._nc = nc
        self.layout = layout_from_json(str(nc.getncattr("layout")))
        self.sync_interval = 0.0
        rec = checkpoint.records
        self._counts = {dim: int(rec[key]) for dim, key in COUNTS.items()}
        n_ev = self._counts["event"]
        kinds = nc.variables["event_kind"][:n_ev] if n_ev else []
        self._kinds = Counter(str(k) for k in kinds)
        self._ref = np.asarray(nc.variables["position"][0, :], dtype=np.float64)
        self._defined = True
        self._last_sync = -np.inf
        self._slots = CheckpointSlots(nc, committed=checkpoint.slot)
        self.status = RUNNING
        nc.setncattr("status", RUNNING)
        self._sync(force=True)
        return self

    def _define(self, chunk: Mapping[str, Any]) -> None:
        """Fixed dimensions and per-leg variables, once the first chunk fixes the layout."""
        nc = self._nc
        self.layout = layout = layout_with_chunk(self.layout, chunk)
        if "layout" not in nc.ncattrs():
            nc.setncattr("layout", layout.to_json())
        for d, n in layout.dim_sizes().items():
            nc.createDimension(d, n if n > 0 else None)
        for name, arr in layout.static_variables().items():
            spec = VARIABLES[name]
            v = nc.createVariable(name, _nc_type(spec.dtype), spec.dims, fill_value=False)
            v.setncatts(spec.attrs())
            if arr.size:
                v[...] = arr
        self._var("time")  # the coordinate exists even if no step is ever written
        self._ref = reference_of(chunk, layout)
        self._defined = True

    # -- variables -----------------------------------------------------------------------

    def _var(self, name: str) -> Any:
        nc = self._nc
        if name in nc.variables:
            return nc.variables[name]
        spec = VARIABLES[name]
        sizes = self.layout.dim_sizes()
        lead = {"time": TIME_CHUNK, "shape_time": SHAPE_CHUNK, "event": EVENT_CHUNK}[
            spec.dims[0]]
        chunks = (lead, *(max(sizes[d], 1) for d in spec.dims[1:]))
        v = nc.createVariable(name, _nc_type(spec.dtype), spec.dims, fill_value=False,
                              chunksizes=chunks)
        attrs = spec.attrs()
        if name == "time":
            attrs["axis"] = "T"
        v.setncatts(attrs)
        return v

    def _write(self, dim: str, columns: Mapping[str, np.ndarray], order: tuple[str, ...]) -> None:
        """Write ``columns`` at the end of ``dim`` in ``order`` (its last name written last)."""
        if not columns:
            return
        i0 = self._counts[dim]
        n = len(columns[order[-1]])
        for name in order:
            if name not in columns:
                continue
            spec = VARIABLES[name]
            arr = columns[name]
            arr = arr.astype(object) if spec.dtype == "str" else arr.astype(spec.dtype)
            self._var(name)[i0 : i0 + n, ...] = arr
        self._counts[dim] = i0 + n

    def _sync(self, force: bool = False) -> None:
        """Commit what is written, in two flushes: the records first, then the counts that
        make them visible (``n_steps``, ...). HDF5 writes a flush's blocks in no set order, and
        a count that reached the disk before its records would expose half-written ones after
        a kill; with the counts flushed only once their records are, a file killed at any
        moment holds whole chunks."""
        now = _time.monotonic()
        if force or now - self._last_sync >= self.sync_interval:
            self._nc.sync()
            for dim, key in COUNTS.items():
                self._nc.setncattr(key, np.int64(self._counts[dim]))
            self._nc.setncattr(EVENT_COUNTS, kind_counts_json(self._kinds))
            if self._slots is not None:
                self._slots.commit()
            self._nc.sync()
            self._last_sync = now

    # -- public --------------------------------------------------------------------------

    @locked
    def append_history(self, line: str) -> None:
        """Add ``line`` to the global attribute ``history`` (CF 2.6.2: a line per program that
        wrote the file, oldest first)."""
        nc = self._nc
        old = str(nc.getncattr("history")) if "history" in nc.ncattrs() else ""
        nc.setncattr("history", f"{old}\n{line}" if old else line)

    @property
    def n_steps(self) -> int:
        """Time records written so far."""
        return self._counts["time"]

    @locked
    def append(self, chunk: Mapping[str, Any]) -> None:
        """Write one chunk of the coupled loop (keys of :data:`tetherdyn.model.result.CHUNK_KEYS`).

        Suitable as ``on_chunk`` of :func:`tetherdyn.coupling.simulate_coupled`.
        """
        if not self._defined:
            self._define(chunk)
        assert self._ref is not None
        series = derive_chunk(chunk, self.layout, self._ref)
        if series["time"].size:
            self._write("time", series, (*SERIES, "time"))
        self._write("shape_time", derive_shapes(chunk, self.layout), (*SHAPES, "shape_time"))
        events = derive_events(chunk, self.layout)
        self._write("event", events, (*EVENTS[1:], EVENTS[0]))
        if events:
            self._kinds.update(str(k) for k in events["event_kind"])
        checkpoint = chunk.get("checkpoint")
        if checkpoint is not None:
            if self._slots is None:
                self._slots = CheckpointSlots(self._nc)
            self._slots.write(checkpoint, {key: self._counts[dim] for dim, key in COUNTS.items()})
        self._sync()

    @locked
    def close(self, status: str = COMPLETE, attrs: Mapping[str, Any] | None = None) -> None:
        """Set the final ``status`` (one of :data:`STATUSES` but ``running``) and the global
        attributes ``attrs`` (e.g. ``n_unconverged``), and close the file."""
        if self._nc is None:
            return
        if not self._defined:  # no chunk came: still a well-formed (empty) result
            self._define({})
        self._sync(force=True)
        if attrs:
            self._nc.setncatts(dict(attrs))
        self._nc.setncattr("status", status)
        self.status = status
        self._nc.sync()
        self._nc.close()
        self._nc = None

    def __enter__(self) -> ResultWriter:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        if exc_type is None:
            self.close(COMPLETE)
        elif issubclass(exc_type, KeyboardInterrupt):
            self.close(INTERRUPTED)
        else:
            self.close(FAILED)


def open_result(path: str | Path) -> Any:
    """Read a result file into memory as an :class:`xarray.Dataset` (the file is closed).

    Only the records committed by the writer (attributes ``n_steps``, ``n_shapes``,
    ``n_events``) are returned. A file whose ``status`` is still ``"running"`` (the run was
    killed or is still going) gets ``status = "interrupted"`` and an
    :class:`InterruptedResultWarning` giving the number of steps available.
    """
    p = Path(path)
    try:
        out = _load_committed(p)
    except (OSError, RuntimeError):  # locked by its writer, or caught mid-write
        if not p.is_file():
            raise
        if not has_netcdf_signature(p):
            raise OSError(f"{p}: not a NetCDF file (it starts with neither the HDF5 nor the "
                          "classic NetCDF signature)") from None
        out = _load_live_copy(p)
    for var in out.variables.values():
        var.encoding = {}
    status = str(out.attrs.get("status", RUNNING))
    if status in (RUNNING, INTERRUPTED, FAILED):
        n = out.sizes.get("time", 0)
        t_end = float(out["time"][-1]) if n else float("nan")
        if status == RUNNING:
            out.attrs["status"] = INTERRUPTED
        warnings.warn(f"{p}: the run did not complete (status {status!r}): {n} steps "
                      f"available, up to t = {t_end:g} s", InterruptedResultWarning,
                      stacklevel=2)
    for key in (*COUNTS.values(), "n_unconverged", "n_fallback"):
        if key in out.attrs:
            out.attrs[key] = int(out.attrs[key])
    return out


#: Attempts and pause [s] when reading a copy of a file another process is writing.
LIVE_COPY_ATTEMPTS, LIVE_COPY_PAUSE = 5, 0.2


#: Signatures of a NetCDF-4 (HDF5) file, at byte 0, 512, 1024 or 2048, and of a classic file.
HDF5_SIGNATURE, CDF_SIGNATURE = b"\x89HDF\r\n\x1a\n", b"CDF"


def has_netcdf_signature(p: Path) -> bool:
    """Whether the file starts like a NetCDF file (HDF5 superblock or classic header)."""
    with p.open("rb") as f:
        head = f.read(2048 + len(HDF5_SIGNATURE))
    if head.startswith(CDF_SIGNATURE):
        return True
    return any(head[o:o + len(HDF5_SIGNATURE)] == HDF5_SIGNATURE for o in (0, 512, 1024, 2048))


def _load_committed(p: Path) -> Any:
    """The committed records of a result file, loaded into memory."""
    import xarray as xr

    with xr.open_dataset(p, engine="netcdf4", decode_times=False) as ds:
        sel = {}
        for dim, key in COUNTS.items():
            if dim in ds.dims and key in ds.attrs:
                sel[dim] = slice(0, int(ds.attrs[key]))
        return ds.isel(sel).load()


def _load_live_copy(p: Path) -> Any:
    """Read a file that another process is writing (HDF5 locks it) through a copy.

    The writer flushes whole chunks and then commits the record counts, so a copy taken
    between two flushes is consistent; a copy caught mid-write is retried.
    """
    import shutil
    import tempfile

    last: Exception | None = None
    with tempfile.TemporaryDirectory(prefix="tetherdyn-live-") as tmp:
        copy = Path(tmp) / p.name
        for _ in range(LIVE_COPY_ATTEMPTS):
            shutil.copyfile(p, copy)
            try:
                return _load_committed(copy)
            except (OSError, RuntimeError) as exc:  # netCDF4: RuntimeError for an HDF error
                last = exc                          # in the data of a copy caught mid-write
                _time.sleep(LIVE_COPY_PAUSE)
    raise OSError(f"{p}: cannot be read while it is being written ({last}); try again "
                  "after the run's next flush or when it ends") from last


def update_attributes(path: str | Path, attrs: Mapping[str, Any]) -> None:
    """Set global attributes of a closed result file (a summary computed after its run)."""
    with netcdf_file(path, "a") as nc:
        for key, value in attrs.items():
            nc.setncattr(key, value)


def write_dataset(ds: Any, path: str | Path) -> Path:
    """Write an in-memory result Dataset (e.g. from :func:`tetherdyn.model.result.assemble`)."""
    p = Path(path)
    ds = ds.copy()
    for dim, key in COUNTS.items():
        ds.attrs[key] = int(ds.sizes.get(dim, 0))
    if "event_kind" in ds:
        ds.attrs[EVENT_COUNTS] = kind_counts_json(Counter(str(k) for k in
                                                          ds["event_kind"].values))
    ds.to_netcdf(p, engine="netcdf4", format="NETCDF4")
    return p
