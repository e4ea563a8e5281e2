"""What a Dask worker runs: one case, returned as its result file's bytes or as target series.

The tasks take and return plain data (the case's parsed YAML, numbers, bytes), so that any
worker that can import tetherdyn runs them and nothing but the results crosses the network;
a worker needs no shared file system. Each task catches every error of its case and reports it
as the case's status and message: a case that fails never fails the study. Only the loss of the
worker itself (killed, out of memory) reaches the study, which Dask then retries elsewhere.
"""

from __future__ import annotations

import tempfile
import time
import warnings
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["CaseJob", "run_case", "simulate_series"]

#: Status of a case that failed before its run started (invalid, statics did not converge).
FAILED = "failed"


class CaseJob(dict[str, Any]):
    """The plain-data description of one run (a ``dict``, so that it pickles anywhere).

    Keys: ``data`` (the case's parsed YAML), ``source`` (the case file's path, as text: its
    relative paths resolve against its folder), ``duration`` (simulated time [s] or ``None``
    for the case's own).
    """


def _case(job: dict[str, Any]) -> Any:
    """The validated case of ``job``."""
    from tetherdyn.io.case import validate_case

    source = Path(job["source"])
    case = validate_case(job["data"], base_dir=source.parent, source=str(source))
    return case.with_source(source)


def _reason(exc: BaseException) -> str:
    """One line for why a case failed."""
    messages = getattr(exc, "messages", None)
    if messages:
        return "; ".join(str(m) for m in messages)
    return f"{type(exc).__name__}: {exc}"


def run_case(job: dict[str, Any]) -> dict[str, Any]:
    """Run one case to a temporary NetCDF file and return it.

    Returns
    -------
    dict
        ``status`` (the run's, or ``failed`` when it could not start), ``message``,
        ``n_steps``, ``wall_time`` (the run's wall-clock time on the worker [s]) and
        ``netcdf`` (the result file's bytes; ``None`` when no file was written).
    """
    from tetherdyn.io.runner import DurationRoundedWarning, run

    start = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="tetherdyn-case-") as tmp:
        out = Path(tmp) / "case.nc"
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", DurationRoundedWarning)
                result = run(_case(job), duration=job.get("duration"), output=out)
        except Exception as exc:  # the case's failure, reported as its status
            return {"status": FAILED, "message": _reason(exc), "n_steps": 0,
                    "wall_time": time.perf_counter() - start, "netcdf": None}
        data = out.read_bytes() if out.is_file() else None
        return {"status": result.status, "message": result.message,
                "n_steps": int(result.n_steps), "wall_time": time.perf_counter() - start,
                "netcdf": data}


def _series(ds: Any, target: str) -> tuple[np.ndarray, np.ndarray]:
    """``(time [s], values [SI])`` of the target ``target`` of a result (see
    :func:`tetherdyn.io.measured.target_variable`)."""
    from tetherdyn.io.measured import target_variable

    name, sel = target_variable(ds, target)
    var = ds[name].isel(sel) if sel else ds[name]
    return (np.asarray(ds["time"].values, dtype=np.float64),
            np.asarray(var.values, dtype=np.float64))


def simulate_series(job: dict[str, Any]) -> dict[str, Any]:
    """Run one case and return its target series at given times (the calibration's task).

    ``job`` is a :class:`CaseJob` with also ``targets`` (names, see
    :func:`tetherdyn.io.measured.target_variable`) and ``times`` (the measured record's times in
    the fit's window [s]).

    Returns
    -------
    dict
        ``status``, ``message``, ``wall_time`` [s] and ``series``: per target, the simulated
        values interpolated linearly to ``times`` (SI), or ``None`` when the run did not reach
        the window's end.
    """
    from tetherdyn.io.runner import run

    start = time.perf_counter()
    times = np.asarray(job["times"], dtype=np.float64)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # rounding notes, an incomplete run's warning
            result = run(_case(job), duration=job.get("duration"))
        ds = result.dataset
        series: dict[str, Any] | None = {}
        t_sim = np.asarray(ds["time"].values, dtype=np.float64)
        if not t_sim.size or t_sim[-1] < times[-1] - 1e-9 * max(1.0, abs(times[-1])):
            series = None
        else:
            series = {target: np.interp(times, *_series(ds, target))
                      for target in job["targets"]}
        status, message = result.status, result.message
    except Exception as exc:  # the evaluation's failure, reported to the fit
        series, status, message = None, FAILED, _reason(exc)
    return {"status": status, "message": message, "series": series,
            "wall_time": time.perf_counter() - start}
