"""A parameter sweep of a case on Dask: :func:`sweep` (``tetherdyn sweep``, ``tetherdyn.sweep``).

The study (:mod:`tetherdyn.studies.design`) is planned first: every case is built and validated
and its time steps planned (:func:`tetherdyn.studies.plan.plan_study`), so a bad key or value
stops the sweep before anything runs. Then each case that has no completed result yet is sent
to the cluster (:mod:`tetherdyn.studies.cluster`) as one task
(:func:`tetherdyn.studies.tasks.run_case`), a bounded number at a time. Each case's own result
file is kept beside the sweep file, in ``<sweep file>.d/case-<digest>.nc`` (the digest of its
resolved case and time window, :func:`tetherdyn.studies.plan.case_digest`), written under a
temporary name and renamed once whole. The sweep file (:mod:`tetherdyn.studies.stack`) is
written case by case as the results arrive.

Running the same sweep again resumes it: a case whose own file exists with a run that reached
its end is not run again (its results are copied into the new sweep file); failed and
interrupted cases run again. ``overwrite=True`` (``--force``) runs every case again.

A case that fails (invalid start-up, a numerical failure, its worker lost more often than
Dask's ``distributed.scheduler.allowed-failures``) is recorded as failed with its reason and
the others go on. A worker that dies mid-case loses that case's run only: Dask runs it again on
another worker.
"""

from __future__ import annotations

import os
import time
import warnings
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tetherdyn.io.errors import CaseError
from tetherdyn.io.netcdf_lock import netcdf_file
from tetherdyn.studies.design import Design, Factor, parse_vary, read_table
from tetherdyn.studies.keys import parse_key
from tetherdyn.studies.plan import StudyPlan, base_case, case_data, plan_study
from tetherdyn.studies.progress import CaseOutcome, SweepProgress
from tetherdyn.studies.stack import TITLE, SweepWriter

__all__ = ["REFRESH", "case_file", "results_folder", "sweep"]

#: Wall time between two progress reports while no case finishes [s].
REFRESH = 10.0
#: Tasks in flight per worker thread (the next case is queued while one runs).
IN_FLIGHT_PER_THREAD = 2
#: Statuses of a run that reached its end (its case is not run again).
REACHED_END = ("complete", "complete_unconverged")

ProgressCallback = Callable[[SweepProgress, CaseOutcome | None], None]


def results_folder(output: Path) -> Path:
    """The folder of the cases' own result files: ``<output>.d``."""
    return output.with_name(output.name + ".d")


def case_file(output: Path, digest: str) -> Path:
    """The result file of the case of ``digest``."""
    return results_folder(output) / f"case-{digest[:16]}.nc"


def _factors(vary: Iterable[str | Factor] | Mapping[str, Sequence[Any]],
             design: str | Path | None) -> Design:
    """The study's design: the table first (dimension ``case``), then each varied key."""
    factors: list[Factor] = []
    if design is not None:
        factors.append(read_table(design))
    if isinstance(vary, Mapping):
        for key, values in vary.items():
            k = parse_key(str(key), option="vary")
            factors.append(Factor(k.text, (k,), tuple((v,) for v in values),
                                  tuple(str(v) for v in values)))
    else:
        factors.extend(v if isinstance(v, Factor) else parse_vary(v) for v in vary)
    return Design(tuple(factors))


def _stored(path: Path) -> dict[str, Any] | None:
    """How the run of a result file ended (``status``, ``message``, ``n_steps``), ``None`` if
    there is no such file or it cannot be read."""
    if not path.is_file():
        return None
    try:
        with netcdf_file(path, "r") as nc:
            attrs = {k: nc.getncattr(k) for k in nc.ncattrs()}
    except (OSError, RuntimeError):
        return None
    return {"status": str(attrs.get("status", "")),
            "message": str(attrs.get("status_message", "")),
            "n_steps": int(attrs.get("n_steps", 0))}


def _check_output(out: Path, plan: StudyPlan, overwrite: bool) -> None:
    """A :class:`CaseError` if ``out`` may not be written: it is the case file, a folder, or
    an existing file that is not a sweep file (without ``overwrite``)."""
    from tetherdyn.io.outputs import check_output, prepare_folder

    check_output(out, option="-o", overwrite=True, hint="--force",
                 inputs=[("the case file", plan.base.source)])
    prepare_folder(out, "-o")
    folder = results_folder(out)
    if folder.exists() and not folder.is_dir():
        raise CaseError([f"-o: {out}: {folder} (the cases' files) is not a folder"])
    if out.exists() and not overwrite:
        try:
            with netcdf_file(out, "r") as nc:
                title = str(getattr(nc, "title", ""))
        except (OSError, RuntimeError):
            title = ""
        if title != TITLE:
            raise CaseError([f"-o: {out}: the file exists and is not a sweep file; pass --force "
                             "to replace it, or choose another file name"])


def _unique(plan: StudyPlan) -> dict[str, list[tuple[int, ...]]]:
    """Digest -> the indices of the cases it is (identical cases run once)."""
    out: dict[str, list[tuple[int, ...]]] = {}
    for digest, index in zip(plan.digests, plan.design.indices(), strict=True):
        out.setdefault(digest, []).append(index)
    return out


@dataclass
class _Run:
    """The state of one sweep while it runs."""

    plan: StudyPlan
    out: Path
    writer: SweepWriter
    progress: SweepProgress
    on_progress: ProgressCallback | None

    def record(self, digest: str, indices: list[tuple[int, ...]], result: dict[str, Any],
               file: Path | None, skipped: bool = False) -> None:
        """Write a case's result into the sweep file and report it."""
        from tetherdyn.io.netcdf import open_result

        ds = None
        if file is not None:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # a failed run's warning: its status says it
                ds = open_result(file)
        rel = "" if file is None else os.path.relpath(file, self.out.parent)
        status = ""
        for index in indices:
            status = self.writer.add(index, ds, result["status"], result["message"],
                                     result["n_steps"], rel)
        for index in indices:
            self.progress.finish(status in REACHED_END, skipped)
            outcome = CaseOutcome(index, self.plan.design.describe(index), status,
                                  result["message"], int(result["n_steps"]),
                                  float(result.get("wall_time", 0.0)), skipped)
            if self.on_progress is not None:
                self.on_progress(self.progress, outcome)


def _save(out: Path, digest: str, data: bytes) -> Path:
    """Write a case's result file (under a temporary name, then renamed)."""
    path = case_file(out, digest)
    path.parent.mkdir(parents=True, exist_ok=True)
    part = path.with_name(f".{path.name}.{os.getpid()}.partial")
    try:
        part.write_bytes(data)
        os.replace(part, path)
    finally:
        part.unlink(missing_ok=True)
    return path


def _jobs(plan: StudyPlan, todo: dict[str, list[tuple[int, ...]]]
          ) -> Iterator[tuple[str, dict[str, Any]]]:
    """``(digest, job)`` of every case to run, built when it is sent."""
    from tetherdyn.studies.tasks import CaseJob

    for digest, indices in todo.items():
        data = case_data(plan.base, plan.design.values(indices[0]))
        yield digest, CaseJob(data=data, source=str(plan.base.source), duration=plan.duration)


def _lost(exc: BaseException) -> dict[str, Any]:
    """The result of a case whose task did not return (its workers lost, cancelled)."""
    return {"status": "failed", "message": f"its task did not return: {type(exc).__name__}: "
            f"{exc}", "n_steps": 0, "wall_time": 0.0, "netcdf": None}


def _running(client: Any, keys: set[str]) -> int:
    """How many of ``keys`` the workers are running now: those the scheduler has given to a
    worker, at most one per worker thread (a worker may hold the next one queued)."""
    try:
        processing = client.processing()
        threads = client.nthreads()
    except (OSError, TimeoutError):  # pragma: no cover - the scheduler went away
        return 0
    return sum(min(sum(1 for k in tasks if k in keys), threads.get(w, 1))
               for w, tasks in processing.items())


def _run_cases(client: Any, run: _Run, todo: dict[str, list[tuple[int, ...]]]) -> None:
    """Send the cases of ``todo`` to ``client``'s cluster and record them as they finish."""
    from distributed import wait

    from tetherdyn.studies.tasks import run_case

    jobs = _jobs(run.plan, todo)
    in_flight: dict[Any, str] = {}

    def fill() -> None:
        threads = sum(client.nthreads().values()) or 1
        while len(in_flight) < IN_FLIGHT_PER_THREAD * threads:
            nxt = next(jobs, None)
            if nxt is None:
                return
            digest, job = nxt
            fut = client.submit(run_case, job, key=f"tetherdyn-case-{digest}", pure=False)
            in_flight[fut] = digest

    run.progress.started = time.perf_counter()
    last = 0.0
    try:
        fill()
        while in_flight:
            try:
                with client.as_current():
                    done, _ = wait(list(in_flight), timeout=REFRESH,
                                   return_when="FIRST_COMPLETED")
            except TimeoutError:
                done = set()
            for fut in done:
                digest = in_flight.pop(fut)
                try:
                    result = fut.result()
                except Exception as exc:  # the task's workers were lost, or it was cancelled
                    result = _lost(exc)
                fut.release()
                data = result.pop("netcdf", None)
                file = _save(run.out, digest, data) if data is not None else None
                run.progress.running = _running(client, {f.key for f in in_flight})
                run.record(digest, todo[digest], result, file)
            fill()
            now = time.perf_counter()
            run.progress.running = _running(client, {f.key for f in in_flight})
            if run.on_progress is not None and not done and now - last >= REFRESH:
                run.on_progress(run.progress, None)
                last = now
    finally:
        if in_flight:
            client.cancel(list(in_flight))


def sweep(
    case: Any,
    vary: Iterable[str | Factor] | Mapping[str, Sequence[Any]] = (),
    *,
    output: str | Path,
    design: str | Path | None = None,
    duration: float | str | None = None,
    scheduler: str | None = None,
    client: Any = None,
    n_workers: int | None = None,
    overwrite: bool = False,
    statistics_start: float | None = None,
    on_progress: ProgressCallback | None = None,
) -> Any:
    """Run a case for every combination of varied values, on Dask, into one sweep file.

    Parameters
    ----------
    case : str, Path or Case
        A case file, a bundled example's name, or a loaded case (read again from its file).
    vary : iterable of str, or mapping
        ``"KEY=V1,V2,..."`` or ``"KEY=START:STOP:COUNT"`` per varied key
        (:func:`tetherdyn.studies.design.parse_vary`), or a mapping of key paths to their
        values as a case file would hold them (``{"buoy.added_mass.C_A26": [-0.5, 0.0]}``).
    output : str or Path
        The sweep file (NetCDF); the cases' own files go to ``<output>.d/``.
    design : str or Path, optional
        A design table (CSV or YAML, :func:`tetherdyn.studies.design.read_table`): its rows
        are the dimension ``case``, crossed with the varied keys.
    duration : float or str, optional
        Simulated time of every case [s] (or text with units), default each case's
        ``solver.duration``.
    scheduler : str, optional
        Address of a running Dask scheduler; default a local cluster.
    client : distributed.Client, optional
        Use this client instead (left open).
    n_workers : int, optional
        Worker processes of the local cluster (default: one per core).
    overwrite : bool
        Run every case again, and replace ``output`` even if it is not a sweep file.
    statistics_start : float, optional
        Start of the summary statistics' window [s] (default: the whole run).
    on_progress : callable, optional
        Called with the :class:`~tetherdyn.studies.progress.SweepProgress` and the
        :class:`~tetherdyn.studies.progress.CaseOutcome` of every case as it finishes
        (skipped ones included), and with ``None`` before the first case is sent and every
        :data:`REFRESH` seconds while none finishes.

    Returns
    -------
    xarray.Dataset
        The sweep file, opened lazily (``.load()`` reads it into memory); layout in
        :mod:`tetherdyn.studies.stack`.

    Raises
    ------
    CaseError
        Before any case runs: a bad key, value or design table, an invalid case (every problem
        listed with its case), an output that may not be written, or no cluster.
    tetherdyn.io.outputs.OutputBusyError
        Another sweep is writing ``output``.
    """
    import xarray as xr

    from tetherdyn.io.outputs import OutputLock
    from tetherdyn.studies.cluster import dask_client

    base = base_case(case)
    plan = plan_study(base, _factors(vary, design), duration=duration)
    out = Path(output)
    _check_output(out, plan, overwrite)
    with OutputLock(out, "-o"):
        _check_output(out, plan, overwrite)  # again under the lock
        unique = _unique(plan)
        stored = {} if overwrite else {d: _stored(case_file(out, d)) for d in unique}
        done = {d: r for d, r in stored.items() if r is not None and r["status"] in REACHED_END}
        progress = SweepProgress(total=plan.design.size)
        writer = SweepWriter(out, plan, statistics_start)
        run = _Run(plan, out, writer, progress, on_progress)
        status = "interrupted"
        try:
            for digest, result in done.items():
                run.record(digest, unique[digest], result, case_file(out, digest), skipped=True)
            todo = {d: ix for d, ix in unique.items() if d not in done}
            if on_progress is not None:
                on_progress(progress, None)  # the cases done before counted, none sent yet
            if todo:
                with dask_client(scheduler, client=client, n_workers=n_workers) as c:
                    _run_cases(c, run, todo)
            status = "complete" if progress.failed == 0 else "failed"
        finally:
            writer.close(status)
    return xr.open_dataset(out, decode_times=False)

