"""Continuing an interrupted run in its results file: :func:`resume` (``tetherdyn run --resume``).

A run that writes a file stores, with every block of steps, the complete state of its coupled
loop after the block (:mod:`tetherdyn.io.checkpoint`). A file whose run did not reach its end
(status ``interrupted``, or ``running`` after a kill) is continued from its last committed
block: the case is the one stored in the file (the global attribute ``case``, rebuilt and
checked to resolve to the same text) or, when one is given, that case, which must resolve to
the stored one; the time step and the duration are the file's (``settings``). The run is
prepared as the first one was, its compiled inputs are checked against the checkpoint's digest,
the state is copied back, and the steps after the checkpoint are appended to the same file: the
kernels are deterministic, so the file ends as the uninterrupted run's would, bit for bit.

A file whose run reached its end (``complete``, ``complete_unconverged``) has nothing to
resume; a ``failed`` run would fail again at the same step and is refused, as is a file that is
not a tetherdyn result or holds no checkpoint (a run stopped before its first block was
committed, or written by a tetherdyn without resume). The file paths of the stored case (a wave
record) are absolute; a file written before they were holds them relative, and its case text
is not this version's: it is refused, as files of other versions are.
"""

from __future__ import annotations

import contextlib
import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from tetherdyn.io.case import load_case
from tetherdyn.io.checkpoint import SavedCheckpoint, read_checkpoint
from tetherdyn.io.errors import CaseError
from tetherdyn.io.netcdf_lock import netcdf_file
from tetherdyn.io.runner import CaseRun, _release, _run_locked, plan_time
from tetherdyn.io.stored_case import case_from_text, case_text, open_netcdf
from tetherdyn.model.case import Case
from tetherdyn.model.result import COMPLETE, FAILED, INTERRUPTED, RUNNING

__all__ = ["ResultInfo", "ResumePoint", "case_from_text", "check_resumable", "inspect_result",
           "resume"]

#: Global attributes every tetherdyn result has (:func:`tetherdyn.model.result.
#: global_attributes`).
REQUIRED = ("tetherdyn_version", "case", "case_sha256", "settings", "status")


@dataclass(frozen=True)
class ResultInfo:
    """What a resume reads from a result file first.

    Attributes
    ----------
    path : Path
    attrs : dict
        The global attributes.
    status : str
        ``running`` (a killed run), ``interrupted``, ``complete``, ``complete_unconverged`` or
        ``failed``.
    checkpoint : SavedCheckpoint or None
        The checkpoint whose records are committed (:func:`tetherdyn.io.checkpoint.
        read_checkpoint`).
    """

    path: Path
    attrs: dict[str, Any]
    status: str
    checkpoint: SavedCheckpoint | None


def inspect_result(path: str | Path) -> ResultInfo:
    """The global attributes, status and checkpoint of a result file.

    Raises
    ------
    CaseError
        The file does not exist, is not a NetCDF file or not a tetherdyn result (the message
        names the path).
    """
    p = Path(path)
    if not p.is_file():
        what = "a directory, not a result file" if p.is_dir() else "file not found"
        raise CaseError([f"{p}: {what}"])
    with open_netcdf(p) as nc:
        attrs = {k: nc.getncattr(k) for k in nc.ncattrs()}
        missing = [k for k in REQUIRED if k not in attrs]
        if missing:
            raise CaseError([f"{p}: not a tetherdyn result file (no global attribute "
                             f"{', '.join(missing)})"])
        try:
            checkpoint = read_checkpoint(nc)
        except (KeyError, ValueError, TypeError, OSError) as exc:
            raise CaseError([f"{p}: its checkpoint cannot be read ({exc})"]) from None
    return ResultInfo(p, attrs, str(attrs["status"]), checkpoint)


def _first_difference(a: str, b: str) -> str:
    for i, (x, y) in enumerate(zip(a.splitlines(), b.splitlines(), strict=False), 1):
        if x != y:
            return f"line {i} of the resolved case: {y.strip()!r}, the file's {x.strip()!r}"
    return "the resolved cases differ in length"


def _case_for(info: ResultInfo, case: Case | str | Path | None) -> Case:
    """The case to resume: ``case`` (it must resolve to the stored one), else the stored."""
    stored = str(info.attrs["case"])
    if case is None:
        return case_from_text(stored, base_dir=Path.cwd(), source=f"{info.path} (case)")
    c = case if isinstance(case, Case) else load_case(case)
    given = case_text(c)
    if given != stored:
        name = str(c.source) if c.source is not None else "the case given"
        raise CaseError([f"{name}: differs from the case {info.path} was written with "
                         f"({_first_difference(stored, given)}); give the same case, or none "
                         "to use the stored one"])
    return c


@dataclass
class ResumePoint:
    """Where a resumed run continues (what :func:`tetherdyn.io.runner._run_locked` takes).

    Attributes
    ----------
    info : ResultInfo
        The file as read before the run (its checkpoint not ``None``).
    """

    info: ResultInfo

    @property
    def checkpoint(self) -> SavedCheckpoint:
        assert self.info.checkpoint is not None
        return self.info.checkpoint

    @property
    def n_steps(self) -> int:
        """Time records of the file at the checkpoint."""
        return self.checkpoint.records["n_steps"]

    def check(self, attrs: dict[str, Any]) -> None:
        """CaseError unless the global attributes this run would write (``attrs``) are the
        file's: the same case, settings and versions (the ``history`` apart, which the
        resumed run extends)."""
        path = self.info.path
        for key, value in attrs.items():
            if key in ("status", "history"):
                continue
            have = self.info.attrs.get(key)
            if have is None or str(have) != str(value):
                shown = str(have)[:80] if have is not None else "none"
                raise CaseError([f"{path}: its {key} ({shown!r}) is not this run's "
                                 f"({str(value)[:80]!r}): it was written by another version "
                                 "or with other settings, and cannot be resumed by this one"])

    def restart(self, keep: int) -> Any:
        """The :class:`tetherdyn.coupling.checkpoint.Restart` of the file: its checkpoint and
        the first and the last ``keep`` of the events before it."""
        from tetherdyn.coupling.checkpoint import KernelCheckpoint, Restart
        from tetherdyn.coupling.results import CoupledEvent
        from tetherdyn.model.result import layout_from_json

        cp = self.checkpoint
        n = cp.records["n_events"]
        idx = (list(range(n)) if n <= 2 * keep
               else [*range(keep), *range(n - keep, n)])
        events: list[CoupledEvent] = []
        if idx:
            with netcdf_file(self.info.path, "r") as nc:
                legs = list(layout_from_json(str(nc.getncattr("layout"))).legs)
                col = {k: nc.variables[f"event_{k}"][:n]
                       for k in ("time", "leg", "kind", "value", "message")}
            for i in idx:
                leg = str(col["leg"][i])
                events.append(CoupledEvent(float(col["time"][i]),
                                           legs.index(leg) if leg in legs else -1,
                                           str(col["kind"][i]), float(col["value"][i]),
                                           str(col["message"][i])))
        state = {k: np.array(v, copy=True) for k, v in cp.state.items()}
        return Restart(KernelCheckpoint(state, cp.digest), tuple(events))

    def writer(self) -> Any:
        """The :class:`tetherdyn.io.netcdf.ResultWriter` that continues the file, its
        ``history`` extended by this command's line."""
        from tetherdyn.io.netcdf import ResultWriter
        from tetherdyn.io.provenance import history_line

        writer = ResultWriter.reopen(self.info.path, self.checkpoint)
        writer.append_history(history_line())
        return writer


def _nothing_to_do(info: ResultInfo) -> CaseRun:
    import warnings

    from tetherdyn.io.netcdf import open_result

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds = open_result(info.path)
    n = int(ds.sizes.get("time", 0))
    return CaseRun(ds, info.status, f"nothing to resume: the run is {info.status} ({n} steps)",
                   n, info.path, n_unconverged=int(info.attrs.get("n_unconverged", 0)),
                   n_fallback=int(info.attrs.get("n_fallback", 0)), resumed_from=n,
                   nothing_to_do=True)


def check_resumable(info: ResultInfo) -> None:
    """CaseError unless the run of ``info`` can be resumed."""
    p = info.path
    if info.status == FAILED:
        why = str(info.attrs.get("status_message", "")) or "a numerical failure"
        raise CaseError([f"{p}: the run failed ({why}); resuming it would fail again at the "
                         "same step: run the case again with other settings"])
    if info.status not in (RUNNING, INTERRUPTED):
        raise CaseError([f"{p}: status {info.status!r}: not a run that can be resumed"])
    if info.checkpoint is None:
        from tetherdyn.io.lines_run import is_lines_run

        if is_lines_run(info.attrs):
            raise CaseError([f"{p}: a run of lines without a buoy keeps no checkpoint to "
                             "resume from: run the case again (the steps in the file are "
                             "kept until then)"])
        raise CaseError([f"{p}: holds no checkpoint to resume from (the run stopped before "
                         "its first block of steps was committed, or the file was written by "
                         "a tetherdyn without --resume): run the case again"])


def resume(path: str | Path, *, case: Case | str | Path | None = None,
           on_chunk: Callable[[dict[str, Any]], None] | None = None) -> CaseRun:
    """Continue the interrupted run of a result file, appending to it.

    Parameters
    ----------
    path : str or Path
        A result file whose status is ``interrupted`` or ``running`` (a killed run).
    case : Case, str or Path, optional
        The case (it must resolve to the case stored in the file); default the stored case.
    on_chunk : callable, optional
        Called with every block of steps once it is written (as :func:`tetherdyn.io.runner.
        run`).

    Returns
    -------
    CaseRun
        The whole run (the steps before the resume included), as :func:`~tetherdyn.io.runner.
        run` returns it; ``resumed_from`` is the steps the file held. For a file whose run had
        reached its end, that result with ``nothing_to_do`` true (nothing is computed).

    Raises
    ------
    CaseError
        The file is missing, not a tetherdyn result, failed, holds no checkpoint, or the case
        or this version differ from those that wrote it.
    tetherdyn.io.outputs.OutputBusyError
        Another run is writing the file.
    """
    from tetherdyn.io.netcdf import COMPLETE_UNCONVERGED
    from tetherdyn.io.outputs import OutputLock
    from tetherdyn.io.provenance import source_date
    from tetherdyn.io.signals import stop_signals

    out = Path(path)
    with stop_signals() as stop, contextlib.ExitStack() as stack:
        source_date()  # the history's date: a bad SOURCE_DATE_EPOCH before anything runs
        info = inspect_result(out)
        if info.status in (COMPLETE, COMPLETE_UNCONVERGED):
            return _nothing_to_do(info)
        lock = OutputLock(out, "--resume")
        with stop.deferred():
            lock.acquire()
            stack.callback(_release, stop, lock)
        info = inspect_result(out)  # again under the lock: another run may have resumed it
        if info.status in (COMPLETE, COMPLETE_UNCONVERGED):
            return _nothing_to_do(info)
        check_resumable(info)
        c = _case_for(info, case)
        settings = json.loads(str(info.attrs["settings"]))
        window = plan_time(c, float(settings["time_step"]),
                           float(settings.get("duration_requested", settings["duration"])))
        return _run_locked(c, window, out, on_chunk, stop, kept=True, overwrite=False,
                           resume=ResumePoint(info))
