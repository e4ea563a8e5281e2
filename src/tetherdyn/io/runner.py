"""A run of a case, written to NetCDF as it goes and read back: :func:`run`.

``tetherdyn run`` and ``tetherdyn.run`` (Python) both go through :func:`run`: the case is
compiled and its initial state found (:func:`tetherdyn.model.simulation.prepare_run`), the
coupled loop the case's ``solver.formulation`` selects runs block by block, every block is
appended to the NetCDF file as it comes (:class:`tetherdyn.io.netcdf.ResultWriter`), and the
file is read back into memory (:func:`tetherdyn.io.netcdf.open_result`). Without an output file
the run writes to a temporary one, removed once it has been read: the results are the same
numbers either way. A case without a buoy is its lines alone, stepped by the case's
:class:`tetherdyn.Mooring` (:mod:`tetherdyn.io.lines_run`) into a file of the same layout
without the buoy's variables.

The output file is never an input of the run, an existing one is replaced only with
``overwrite=True``, and it is locked while the run writes it (:mod:`tetherdyn.io.outputs`). The
file is created when the first block of steps arrives, so an input error found at start-up
leaves no file (and an existing one untouched).

A numerical failure inside the loop, Ctrl-C (SIGINT) and SIGTERM end the run early without
raising: the result holds the steps computed before, with status ``failed`` or
``interrupted`` (:mod:`tetherdyn.io.signals`). A run that reaches its end has status
``complete`` when every step converged by the solver's primary method, else
``complete_unconverged`` with the count in ``n_unconverged`` (:mod:`tetherdyn.io.health`).

The simulated time is a whole number of time steps: a duration that is not is rounded to the
nearest number of steps when that changes it by at most :data:`DURATION_ROUNDING` of itself
(the run's message and a warning say so), and is an input error otherwise.
"""

from __future__ import annotations

import contextlib
import json
import math
import tempfile
import warnings
from collections.abc import Callable
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

from tetherdyn.errors import ConvergenceError, InputError
from tetherdyn.io.case import build_environment, load_case
from tetherdyn.io.errors import CaseError
from tetherdyn.io.provenance import provenance_attributes, source_date
from tetherdyn.io.stored_case import case_text, stored_window
from tetherdyn.model.case import Case
from tetherdyn.model.result import COMPLETE, FAILED, INTERRUPTED, global_attributes
from tetherdyn.model.units import TIME, to_si

__all__ = ["DEFAULT_SNAPSHOTS", "DURATION_ROUNDING", "CaseRun", "DurationRoundedWarning",
           "TimeWindow", "case_inputs", "case_text", "plan_time", "run", "stored_defaults",
           "time_window"]

#: Line shapes stored over a run when the case gives no output interval.
DEFAULT_SNAPSHOTS = 100
#: The ``title`` of a result file of lines without a buoy.
LINES_TITLE = "tetherdyn mooring lines simulation"
#: Largest change of the simulated time, as a fraction of the duration asked, that rounding
#: to a whole number of time steps may make (beyond it the duration is an input error).
DURATION_ROUNDING = 0.01
#: A duration within this fraction of a step of a whole number of steps is that number.
_WHOLE = 1e-6


class DurationRoundedWarning(UserWarning):
    """The duration asked for was rounded to a whole number of time steps."""


@dataclass(frozen=True)
class CaseRun:
    """A coupled run of a case: its results and how it ended.

    Attributes
    ----------
    dataset : xarray.Dataset
        Every output variable (``docs/outputs.md``: ``time``, ``surge`` ... ``yaw``,
        ``tension`` per leg and end, line shapes over ``shape_time``, events), in memory, as
        the NetCDF file holds them; ``dataset.attrs["status"]`` is :attr:`status`.
    status : str
        ``"complete"`` (every step converged), ``"complete_unconverged"`` (the run reached its
        end; :attr:`n_unconverged` steps were accepted without convergence), ``"failed"`` (a
        numerical failure; the steps before it are kept) or ``"interrupted"`` (SIGINT or
        SIGTERM; the steps before it are kept).
    message : str
        The solver's account of the run, or why it stopped.
    n_steps : int
        Time records written (t = 0 included).
    path : Path or None
        The NetCDF file written (``None``: the run had no output file).
    n_unconverged : int
        Steps accepted without convergence (:func:`tetherdyn.io.health.run_health`).
    n_fallback : int
        Steps that converged by a fallback method (a note, not a failure).
    stop_signal : int or None
        The signal that interrupted the run (``signal.SIGINT``, ``signal.SIGTERM``).
    resumed_from : int or None
        A resumed run (:func:`tetherdyn.io.resume.resume`): the time records of the file it
        continued from (``None``: a run from t = 0).
    nothing_to_do : bool
        A resume of a file whose run had reached its end: nothing was computed.
    """

    dataset: Any
    status: str
    message: str
    n_steps: int
    path: Path | None
    n_unconverged: int = 0
    n_fallback: int = 0
    stop_signal: int | None = None
    resumed_from: int | None = None
    nothing_to_do: bool = False

    @property
    def success(self) -> bool:
        """The run reached its end time with every step converged."""
        return self.status == COMPLETE

    @property
    def reached_end(self) -> bool:
        """The run reached its end time (converged or not)."""
        from tetherdyn.io.netcdf import COMPLETE_UNCONVERGED

        return self.status in (COMPLETE, COMPLETE_UNCONVERGED)


def case_inputs(case: Case) -> list[tuple[str, Path]]:
    """The files a run of ``case`` reads, as ``(label, path)``: the case file, a wave record."""
    out: list[tuple[str, Path]] = []
    if case.source is not None:
        out.append(("the case file", Path(case.source)))
    waves = getattr(getattr(case, "environment", None), "waves", None)
    record = getattr(waves, "path", None) if getattr(waves, "kind", None) == "record" else None
    if callable(record):
        with contextlib.suppress(Exception):
            out.append(("the wave record", Path(record(case.base_dir))))
    return out


def _seconds(value: float | str | None, name: str, case: Case) -> float | None:
    """A time given as seconds or as a string with units (``"2 min"``), in s."""
    if value is None or isinstance(value, int | float):
        return None if value is None else float(value)
    from pydantic_core import PydanticCustomError

    try:
        return to_si(value, TIME, case.units)
    except PydanticCustomError as exc:
        raise CaseError([f"{name}: {value!r}: {exc.message()}"]) from None


@dataclass(frozen=True)
class TimeWindow:
    """The time steps of a run (:func:`plan_time`).

    Attributes
    ----------
    time_step : float
        [s]
    n_steps : int
        Steps simulated.
    duration : float
        Simulated time, ``n_steps * time_step`` [s].
    requested : float
        The duration asked for [s].
    note : str
        Empty, or how the duration was rounded to a whole number of steps.
    """

    time_step: float
    n_steps: int
    duration: float
    requested: float
    note: str = ""


def plan_time(case: Case, time_step: float | None = None, duration: float | None = None, *,
              names: tuple[str, str] = ("time_step=", "duration="),
              by: str = "tetherdyn.run") -> TimeWindow:
    """The time step, the number of steps and the simulated time [s] of a run: the arguments,
    else the case's.

    ``names`` are what the caller calls the two arguments and ``by`` what it is, for the
    messages (``("--dt", "--duration")`` and ``"`tetherdyn run`"`` on the command line).

    Raises
    ------
    CaseError
        Neither the arguments nor ``solver`` give a value, the duration is shorter than one
        step, or it is not a whole number of steps and the nearest whole number changes it by
        more than :data:`DURATION_ROUNDING` of itself.
    """
    step = case.solver.time_step if time_step is None else time_step
    t_end = case.solver.duration if duration is None else duration
    dt_name, dur_name = (n.rstrip("=") for n in names)
    if step is None or t_end is None:
        missing = "solver.time_step" if step is None else "solver.duration"
        raise CaseError([f"{missing}: required by {by} (or give {names[0]} / {names[1]})"])
    step, t_end = float(step), float(t_end)
    if not (math.isfinite(step) and step > 0.0):
        raise CaseError([f"{dt_name}: {step:g} s: must be a finite time > 0"])
    if not (math.isfinite(t_end) and t_end >= step):
        raise CaseError([f"{dur_name}: {t_end:g} s: must be at least one time "
                         f"step ({step:g} s)"])
    ratio = t_end / step
    n = max(1, round(ratio))
    simulated = n * step
    if abs(ratio - n) <= _WHOLE * max(1.0, ratio):
        return TimeWindow(step, n, simulated, t_end)
    if abs(simulated - t_end) > DURATION_ROUNDING * t_end:
        lo, hi = math.floor(ratio), math.ceil(ratio)
        raise CaseError([f"{dur_name}: {t_end:g} s: not a whole number of time steps of "
                         f"{step:g} s ({dt_name}): {ratio:.6g} steps; give {lo * step:.6g} s "
                         f"({lo} step{'s' if lo != 1 else ''}) or {hi * step:.6g} s ({hi} "
                         "steps), or another time step"])
    note = (f"{dur_name}: {t_end:g} s is not a whole number of time steps of {step:g} s: "
            f"simulating {n} steps, {simulated:.6g} s")
    return TimeWindow(step, n, simulated, t_end, note)


def time_window(case: Case, time_step: float | None = None, duration: float | None = None, *,
                names: tuple[str, str] = ("time_step=", "duration="),
                by: str = "tetherdyn.run") -> tuple[float, float]:
    """The time step and the simulated time [s] of a run (:func:`plan_time`'s, without its
    note)."""
    w = plan_time(case, time_step, duration, names=names, by=by)
    return w.time_step, w.duration


def stored_defaults(case: Case, time_step: float | None,
                    duration: float | None) -> tuple[float | None, float | None]:
    """``time_step`` and ``duration`` [s], each that is ``None`` taken from the run that wrote
    the case's source when it is a result file (:func:`tetherdyn.io.stored_case.stored_window`),
    so that a result file run again reproduces its run."""
    stored = stored_window(case.source) if case.source is not None else None
    if stored is None:
        return time_step, duration
    return (stored[0] if time_step is None else time_step,
            stored[1] if duration is None else duration)


def _start_up_error(exc: BaseException, source: str | None) -> CaseError:
    """An input or statics error found before the first step, as a :class:`CaseError`."""
    if isinstance(exc, CaseError):
        return exc
    if isinstance(exc, ConvergenceError):
        text = str(exc)
        if not text.startswith("solver."):
            text = (f"lines: {text} (the static shape of a line between its anchor and the "
                    "buoy's initial pose; check the lines' lengths and end positions, or "
                    "solver.initial_state)")
        return CaseError([text], source=source)
    if isinstance(exc, InputError):
        return CaseError([f"{exc.field}: {exc.value!r}: {exc.allowed}"], source=source)
    return CaseError([str(exc)], source=source)


def run(
    case: Case | str | Path,
    *,
    duration: float | str | None = None,
    time_step: float | str | None = None,
    output: str | Path | None = None,
    on_chunk: Callable[[dict[str, Any]], None] | None = None,
    overwrite: bool = False,
) -> CaseRun:
    """Run the simulation of a case: the coupled buoy and mooring, or lines without a buoy.

    Parameters
    ----------
    case : Case, str or Path
        A validated case (:func:`tetherdyn.io.case.load_case`), or a case file's path or a
        bundled example's name, loaded first; or a result file, whose run is made again.
    duration, time_step : float or str, optional
        Simulated time and time step, overriding ``solver.duration`` and ``solver.time_step``
        (for a case read from a result file, the time step and duration of its run):
        seconds, or a string with units (``"2 min"``). A duration that is not a whole number
        of steps is rounded to the nearest when that changes it by at most 1 % (with a
        warning), else it is an error.
    output : str or Path, optional
        NetCDF file to write (its folder is created; never the case file). Default: none kept
        (the results are returned in memory only).
    on_chunk : callable, optional
        Called with every block of the coupled loop (a dict of arrays, keys
        :data:`tetherdyn.coupling.CHUNK_KEYS`) once it is written, e.g. to show progress.
    overwrite : bool, optional
        Replace an existing ``output`` (default: an error).

    Returns
    -------
    CaseRun
        The results as an :class:`xarray.Dataset` and how the run ended.

    Raises
    ------
    CaseError
        Invalid input: a line cannot be coupled (or, without a buoy, driven), no time step or
        duration, the static equilibrium it starts from did not converge, or ``output``
        exists (without ``overwrite``), is an input of the run or cannot be written; the
        environment variable ``SOURCE_DATE_EPOCH`` is not a whole number of seconds.
    tetherdyn.io.outputs.OutputBusyError
        Another run is writing ``output``.
    tetherdyn.io.signals.StopRequested
        SIGINT or SIGTERM before the run's first step or after its file was closed (during the
        run they end it with status ``interrupted`` instead).
    """
    from tetherdyn.io.outputs import OutputLock, check_output, prepare_folder
    from tetherdyn.io.signals import stop_signals

    with stop_signals() as stop, contextlib.ExitStack() as stack:
        source_date()  # the history's date: a bad SOURCE_DATE_EPOCH before the start-up
        c = case if isinstance(case, Case) else load_case(case)
        step, t_end = stored_defaults(c, _seconds(time_step, "time_step", c),
                                      _seconds(duration, "duration", c))
        window = plan_time(c, step, t_end)
        if window.note:
            warnings.warn(window.note, DurationRoundedWarning, stacklevel=3)
        if output is None:
            folder = stack.enter_context(tempfile.TemporaryDirectory(prefix="tetherdyn-"))
            out = Path(folder) / "run.nc"
        else:
            out = Path(output)
            check_output(out, option="output", overwrite=overwrite, hint="overwrite=True",
                         inputs=case_inputs(c))
            prepare_folder(out, "output")
            lock = OutputLock(out, "output")
            with stop.deferred():
                lock.acquire()
                stack.callback(_release, stop, lock)
            # again under the lock: another run may have written the file meanwhile
            check_output(out, option="output", overwrite=overwrite, hint="overwrite=True")
        return _run_locked(c, window, out, on_chunk, stop, kept=output is not None,
                           overwrite=overwrite)


def _release(stop: Any, lock: Any) -> None:
    with stop.deferred():
        lock.release()


class _OutputFailed(Exception):
    """The result file could not be created or written."""


class _Stream:
    """The result file of a run, created when the first block arrives (so an error found at
    start-up leaves no file), every block written with stop signals held."""

    def __init__(self, out: Path, layout: Any, attrs: dict[str, Any], stop: Any,
                 overwrite: bool, on_chunk: Callable[[dict[str, Any]], None] | None,
                 reopen: Callable[[], Any] | None = None) -> None:
        self.out, self.layout, self.attrs, self.stop = out, layout, attrs, stop
        self.overwrite, self.on_chunk = overwrite, on_chunk
        self.reopen = reopen  # a resumed run: the writer that continues the file
        self.writer: Any = None

    @property
    def n_steps(self) -> int:
        return 0 if self.writer is None else int(self.writer.n_steps)

    def open(self) -> Any:
        from tetherdyn.io.netcdf import ResultWriter

        if self.writer is None:
            try:
                self.writer = (self.reopen() if self.reopen is not None else
                               ResultWriter(self.out, self.layout, self.attrs,
                                            overwrite=self.overwrite))
            except OSError as exc:
                raise _OutputFailed(f"{self.out}: cannot be written: "
                                    f"{exc.strerror or exc}") from exc
        return self.writer

    def append(self, chunk: dict[str, Any]) -> None:
        with self.stop.deferred():
            w = self.open()
            try:
                w.append(chunk)
            except OSError as exc:
                raise _OutputFailed(f"{self.out}: writing failed: {exc.strerror or exc}") from exc
        if self.on_chunk is not None:
            self.on_chunk(chunk)

    def close(self, status: str, extra: dict[str, Any]) -> str:
        """Close with ``status`` (the file is created if no block came); the status set."""
        with self.stop.deferred():
            try:
                w = self.open()
            except _OutputFailed:
                return FAILED
            w.close(status, extra)
        return status


def _prepare(c: Case, window: TimeWindow) -> tuple[Any, dict[str, Any], Any, float]:
    """The compiled run of ``c`` (:func:`tetherdyn.model.simulation.prepare_run`), the file's
    global attributes, its layout and the line-shape interval [s]."""
    from tetherdyn.model.simulation import prepare_run
    from tetherdyn.model.system import result_layout

    step, t_end = window.time_step, window.duration
    source = None if c.source is None else str(c.source)
    try:
        if c.buoy is None:  # lines alone: the case's Mooring
            from tetherdyn.io.lines_run import prepare_lines

            prep: Any = prepare_lines(c, step)
            options, layout = prep.settings_record(), prep.layout
            title = {"title": LINES_TITLE}
        else:
            prep = prepare_run(c, build_environment(c))
            options, layout, title = asdict(prep.options), result_layout(prep.system), {}
    except (InputError, ConvergenceError) as exc:
        raise _start_up_error(exc, source) from None
    interval = getattr(c.output, "interval", None) if c.output is not None else None
    shape_interval = float(interval) if interval else max(step, t_end / DEFAULT_SNAPSHOTS)
    name = c.name or (c.source.stem if c.source else "")
    settings: dict[str, Any] = {"time_step": step, "duration": t_end, **options,
                                "shape_interval": shape_interval,
                                "initial_state": prep.settings.initial_state}
    if window.note:
        settings["duration_requested"] = window.requested
    attrs = global_attributes(case_text(c), name=name,
                              extra={**title, "settings": json.dumps(settings, sort_keys=True),
                                     **provenance_attributes()})
    return prep, attrs, layout, shape_interval


def _loop(c: Case, prep: Any, window: TimeWindow, shape_interval: float, stream: _Stream,
          restart: Any = None, checkpoints: bool = False) -> tuple[str, str, int | None, Any]:
    """Run the coupled loop into ``stream``: ``(status, message, stop signal, summary)``;
    with ``checkpoints`` every block carries the loop's state, and a ``restart``
    (:class:`tetherdyn.coupling.checkpoint.Restart`) continues a run from one."""
    import signal

    from tetherdyn.io.signals import StopRequested, signal_label
    from tetherdyn.model.simulation import coupled_runner

    step = window.time_step
    try:
        with stream.stop.interruptible():
            if c.buoy is None:
                from tetherdyn.io.lines_run import run_lines

                summ: Any = run_lines(prep, window.duration, shape_interval, stream.append)
            else:
                options = replace(prep.options, shape_interval=shape_interval)
                summ = coupled_runner(prep.settings)(
                    prep.system, step, window.duration, options, initial=prep.initial,
                    on_chunk=stream.append, checkpoints=checkpoints, restart=restart)
    except (StopRequested, KeyboardInterrupt) as exc:
        signum = exc.signum if isinstance(exc, StopRequested) else int(signal.SIGINT)
        return INTERRUPTED, f"interrupted by {signal_label(signum)}", signum, None
    except _OutputFailed as exc:
        return FAILED, str(exc), None, None
    except (InputError, ConvergenceError) as exc:
        if stream.writer is None:  # found while the loop set up its legs: no step computed
            raise _start_up_error(exc, None if c.source is None else str(c.source)) from None
        return FAILED, f"stopped near t = {stream.n_steps * step:.6g} s: {exc}", None, None
    except (ValueError, ArithmeticError) as exc:
        # raised inside a compiled kernel (e.g. a diverged buoy reaching below the seabed):
        # the blocks already written stay in the file, which is marked failed
        return FAILED, (f"stopped near t = {stream.n_steps * step:.6g} s: {exc} (the "
                        "simulated state diverged; the steps before are in the file)"), None, None
    except BaseException:
        with stream.stop.deferred():
            if stream.writer is not None:
                stream.writer.close(FAILED)
        raise
    return (COMPLETE if int(summ.status) == 0 else FAILED), str(summ.message), None, summ


def _run_locked(c: Case, window: TimeWindow, out: Path,
                on_chunk: Callable[[dict[str, Any]], None] | None, stop: Any, *,
                kept: bool, overwrite: bool, resume: Any = None) -> CaseRun:
    """:func:`run` once the output is checked and locked; ``resume``
    (:class:`tetherdyn.io.resume.ResumePoint`) continues the file instead of creating it."""
    from tetherdyn.io.health import run_health
    from tetherdyn.io.netcdf import COMPLETE_UNCONVERGED, open_result

    prep, attrs, layout, shape_interval = _prepare(c, window)
    restart = reopen = None
    if resume is not None:
        resume.check(attrs)  # a CaseError if the file is not this run's
        restart = resume.restart(prep.options.kept_events)
        reopen = resume.writer
    stream = _Stream(out, layout, attrs, stop, overwrite or not kept, on_chunk, reopen)
    status, message, signum, summ = _loop(c, prep, window, shape_interval, stream, restart,
                                          checkpoints=kept)
    health = run_health(summ) if summ is not None else None
    extra: dict[str, Any] = {}
    if health is not None:
        extra = {"n_unconverged": int(health.n_unconverged),
                 "n_fallback": int(health.n_fallback)}
        if status == COMPLETE and not health.converged:
            status = COMPLETE_UNCONVERGED
        detail = health.describe()
        if detail:
            message = f"{message}; {detail}" if message else detail
    if window.note:
        message = f"{message}; {window.note}" if message else window.note
    extra["status_message"] = message
    if stream.close(status, extra) != status:  # not even an empty file could be created
        import xarray as xr

        status, message = FAILED, f"{message}; {out}: cannot be written"
        ds = xr.Dataset(attrs={"status": status})
    else:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the status is in the result
            ds = open_result(out)
        if prep.settings.error_estimate and summ is not None and int(summ.status) == 0:
            from tetherdyn.io.run_error import add_error_estimate

            message = add_error_estimate(prep, ds, out, message, stop)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                ds = open_result(out)
    return CaseRun(ds, status, message, stream.n_steps, out if kept else None,
                   n_unconverged=health.n_unconverged if health is not None else 0,
                   n_fallback=health.n_fallback if health is not None else 0,
                   stop_signal=signum,
                   resumed_from=None if resume is None else resume.n_steps)
