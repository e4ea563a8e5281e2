"""A real Dask cluster on loopback for the study tests: a ``dask scheduler`` and ``dask worker``
processes, started as subprocesses and torn down by the caller.

The scheduler picks a free port itself and writes its address to a scheduler file, so no port
is guessed; each worker is one single-threaded process without a nanny (killing it is the
worker's death, as when a machine is lost, not a restart).
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

#: Wall time to wait for the scheduler and the workers to come up [s].
START_TIMEOUT = 60.0
#: Wall time the processes have to end after SIGTERM [s].
STOP_GRACE = 3.0


@dataclass
class LoopbackCluster:
    """A scheduler and its workers (:func:`start_cluster`)."""

    address: str
    scheduler: subprocess.Popen[bytes]
    workers: dict[str, subprocess.Popen[bytes]] = field(default_factory=dict)
    logs: list[Path] = field(default_factory=list)

    def kill(self, name: str) -> None:
        """SIGKILL the worker ``name`` and wait for its end."""
        proc = self.workers[name]
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)

    def stop(self) -> None:
        """End every process this cluster started: SIGTERM, then SIGKILL after
        :data:`STOP_GRACE` (a worker without a nanny may wait for its scheduler a long while)."""
        procs = [*self.workers.values(), self.scheduler]
        for proc in procs:
            if proc.poll() is None:
                proc.terminate()
        deadline = time.monotonic() + STOP_GRACE
        for proc in procs:
            try:
                proc.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait(timeout=20)


def _dask(args: list[str], log: Path, env: dict[str, str]) -> subprocess.Popen[bytes]:
    with log.open("wb") as f:
        return subprocess.Popen([sys.executable, "-m", "dask", *args], stdout=f,
                                stderr=subprocess.STDOUT, env=env)


def start_cluster(folder: Path, n_workers: int = 2) -> LoopbackCluster:
    """Start a scheduler on 127.0.0.1 and ``n_workers`` workers named ``w0``, ``w1``, ...,
    and wait until every worker has joined."""
    from distributed import Client

    folder.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    sched_file = folder / "scheduler.json"
    log = folder / "scheduler.log"
    sched = _dask(["scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                   "--scheduler-file", str(sched_file)], log, env)
    cluster = LoopbackCluster("", sched, logs=[log])
    try:
        deadline = time.monotonic() + START_TIMEOUT
        while not sched_file.is_file() or not sched_file.read_text().strip():
            if sched.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"the scheduler did not start: {log.read_text()}")
            time.sleep(0.1)
        cluster.address = json.loads(sched_file.read_text())["address"]
        for i in range(n_workers):
            name = f"w{i}"
            wlog = folder / f"{name}.log"
            cluster.logs.append(wlog)
            cluster.workers[name] = _dask(
                ["worker", cluster.address, "--name", name, "--nthreads", "1", "--no-nanny",
                 "--no-dashboard", "--host", "127.0.0.1",
                 "--local-directory", str(folder / name)], wlog, env)
        with Client(cluster.address, timeout=START_TIMEOUT) as client:
            client.wait_for_workers(n_workers, timeout=START_TIMEOUT)
    except BaseException:
        cluster.stop()
        raise
    return cluster


def worker_names(address: str) -> dict[str, str]:
    """Worker address -> its name, as the scheduler at ``address`` knows them."""
    from distributed import Client

    with Client(address, timeout=START_TIMEOUT) as client:
        info = client.scheduler_info(n_workers=-1)["workers"]
    return {addr: str(w.get("name")) for addr, w in info.items()}
