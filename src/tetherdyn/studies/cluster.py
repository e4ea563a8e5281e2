"""The Dask cluster a study runs on: :func:`dask_client`.

By default a ``dask.distributed.LocalCluster`` sized to the machine: one single-threaded worker
process per core this process may use (the Numba kernels hold the GIL, so processes, not
threads, run cases side by side), its scheduler's HTTP server (the dashboard, when bokeh is
installed) on a free port, so that two studies, or another cluster on the default port 8787,
do not collide. With ``scheduler="tcp://host:port"`` the study
connects to a running ``dask scheduler`` and uses its workers, which must be able to import
the same tetherdyn version (the tasks, :mod:`tetherdyn.studies.tasks`, send the case and return
the results, so the workers need no shared file system). A ``Client`` given by the caller is
used as it is and left open.

Dask is imported here, inside the function, so that ``import tetherdyn`` and
``tetherdyn --help`` do not load it; without ``dask[distributed]`` installed the study stops
with a message saying how to install it.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator
from typing import Any

from tetherdyn.io.errors import CaseError

__all__ = ["CONNECT_TIMEOUT", "dask_client", "local_workers"]

#: Wall time to wait for a scheduler to answer [s].
CONNECT_TIMEOUT = 20.0


def local_workers() -> int:
    """The cores this process may run on (its CPU affinity), at least one."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


def _distributed() -> Any:
    try:
        import distributed
    except ImportError:  # pragma: no cover - dask is a dependency
        raise CaseError(["a study runs on dask.distributed, which is not installed: "
                         "pip install 'dask[distributed]'"]) from None
    return distributed


@contextlib.contextmanager
def dask_client(scheduler: str | None = None, *, client: Any = None,
                n_workers: int | None = None) -> Iterator[Any]:
    """A ``distributed.Client`` for a study, closed (with its local cluster) on exit.

    Parameters
    ----------
    scheduler : str, optional
        Address of a running scheduler (``tcp://host:port``); default a local cluster.
    client : distributed.Client, optional
        Use this client (left open on exit).
    n_workers : int, optional
        Worker processes of the local cluster (default :func:`local_workers`).

    Raises
    ------
    CaseError
        The scheduler cannot be reached, or the local cluster cannot start.
    """
    if client is not None:
        yield client
        return
    distributed = _distributed()
    if scheduler is not None:
        try:
            c = distributed.Client(scheduler, timeout=CONNECT_TIMEOUT, set_as_default=False)
        except (OSError, TimeoutError, ValueError) as exc:
            raise CaseError([f"--scheduler: {scheduler}: cannot connect to a Dask scheduler: "
                             f"{exc}"]) from None
        with c:
            yield c
        return
    n = local_workers() if n_workers is None else int(n_workers)
    if n < 1:
        raise CaseError([f"--workers: {n}: give at least one worker"])
    try:
        cluster = distributed.LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                           dashboard_address=":0")
    except (OSError, RuntimeError, TimeoutError) as exc:  # pragma: no cover - the machine's
        raise CaseError([f"cannot start a local Dask cluster: {exc}"]) from None
    with cluster, distributed.Client(cluster, set_as_default=False) as c:
        yield c
