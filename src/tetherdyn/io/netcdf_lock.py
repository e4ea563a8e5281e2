"""The lock every netCDF4 call of tetherdyn holds: xarray's own (:func:`netcdf_lock`).

Neither the HDF5 library nor the netCDF-C library is thread-safe, and netCDF4-python releases
the GIL inside their calls: two threads in them at once (a result written while a dask or
thread-pool sweep reads other files through xarray) can corrupt the libraries' state and crash
the process. xarray therefore holds a lock around each of its own netCDF4 calls; tetherdyn's
direct ones (:class:`tetherdyn.io.netcdf.ResultWriter`, the result and sweep files it opens
with ``netCDF4.Dataset``) hold the same lock, so that no two calls of the process can overlap,
whoever makes them.

The lock is not reentrant (xarray's locks are plain ``threading.Lock``): code that holds it
must not call xarray on a file-backed Dataset, nor take it again. Holding it keeps out
threads of this process only; other processes have files of their own.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Literal, ParamSpec, TypeVar

__all__ = ["locked", "netcdf_file", "netcdf_lock"]

_P = ParamSpec("_P")
_R = TypeVar("_R")


@functools.cache
def netcdf_lock() -> Any:
    """The lock xarray's netCDF4 backend holds around each netCDF4 call: its netCDF-C and
    HDF5 locks combined (``xarray.backends.netCDF4_.NETCDF4_PYTHON_LOCK``), built from
    ``xarray.backends.locks`` so that it excludes xarray's h5netcdf calls (HDF5 only) too.

    xarray is imported on the first call, not with tetherdyn.
    """
    from xarray.backends.locks import HDF5_LOCK, NETCDFC_LOCK, combine_locks

    return combine_locks([NETCDFC_LOCK, HDF5_LOCK])


@contextmanager
def netcdf_file(path: str | Path, mode: Literal["r", "w", "a"] = "r",
                **kwargs: Any) -> Iterator[Any]:
    """``path`` opened with ``netCDF4.Dataset(path, mode, **kwargs)``, with
    :func:`netcdf_lock` held from the opening to the closing (for a file read or written
    in one go; a file kept open between calls takes the lock in each, :func:`locked`)."""
    import netCDF4

    with netcdf_lock():
        nc = netCDF4.Dataset(Path(path), mode, **kwargs)
        try:
            yield nc
        finally:
            nc.close()


def locked(method: Callable[_P, _R]) -> Callable[_P, _R]:
    """``method`` run with :func:`netcdf_lock` held: for the methods of a writer that keeps
    its file open between calls, so that the lock is free while the run computes."""

    @functools.wraps(method)
    def run(*args: _P.args, **kwargs: _P.kwargs) -> _R:
        with netcdf_lock():
            return method(*args, **kwargs)

    return run
