"""``tetherdyn run CASE -o out.nc [--csv out.csv] [--force]``: a coupled time-domain run, or
of lines alone for a case without a buoy; ``tetherdyn run --resume out.nc [CASE]``: the rest of
an interrupted coupled run.

The run is :func:`tetherdyn.io.runner.run` (``tetherdyn.run`` in Python): the case is compiled
(:func:`tetherdyn.model.system.compile_system`), the coupled loop
(:func:`tetherdyn.coupling.run_coupled`) runs block by block and every block is appended to the
NetCDF file as it comes (:class:`tetherdyn.io.netcdf.ResultWriter`): a run that is stopped
keeps what it computed. A run whose Numba cache is cold says so before it compiles
(:mod:`tetherdyn.cli.compile_notice`). A progress bar on stderr shows the simulated time and
:class:`RunClock`: the start-up (compiling, initial statics) apart, then the simulation's own
steps per second, elapsed time and time left; at the end a summary table gives the statistics
of the motions and tensions and the solver's health.

Outputs (``-o``, ``--csv``) are checked before the start-up: an existing file is replaced only
with ``--force``, the case file (or its wave record) never; the NetCDF file is locked while the
run writes it (``<out>.lock``), so a second run on it stops at once.

``--resume out.nc`` continues a run whose file has status ``interrupted`` (or ``running``,
after a kill) from its last committed block, appending to the file
(:func:`tetherdyn.io.resume.resume`): the case is the one stored in the file, or CASE if given
(it must resolve to the stored one); the time step and duration are the file's. A file whose
run reached its end has nothing to resume (exit code 0, with a message).

The summary and the CSV are in the case's unit system (``units: US``: ft, lbf, slug), or in
the one ``--units SI|US`` names (:mod:`tetherdyn.io.result_units`); the NetCDF file is SI.

Exit codes (:data:`EXIT_CODES`): 0 complete, every step converged; 1 the run failed (a
numerical failure: the file holds the steps up to it, status ``failed``; or the output is
being written by another run); 2 invalid input (case file, options, an output that exists or
cannot be written); 3 complete with unconverged steps (status ``complete_unconverged``); 130
SIGINT (Ctrl-C) and 143 SIGTERM (status ``interrupted``, the steps up to then kept).
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from tetherdyn.cli._common import CASE_HELP, EXIT_INPUT, echo_err, load, quantity_option

if TYPE_CHECKING:  # pragma: no cover
    from tetherdyn.model.case import Case

EXIT_OK, EXIT_FAILED, EXIT_UNCONVERGED = 0, 1, 3
#: SIGINT (Ctrl-C); SIGTERM gives 143 (128 + the signal's number).
EXIT_INTERRUPTED = 130
#: Exit code -> meaning, as ``docs/outputs.md`` gives them.
EXIT_CODES = {
    EXIT_OK: "complete: the run reached its end and every step converged",
    EXIT_FAILED: "the run failed (the reason is printed; the file holds the steps before it), "
                 "or another run is writing the output",
    EXIT_INPUT: "invalid input: the case file, an option, or an output that exists (without "
                "--force), is an input or cannot be written",
    EXIT_UNCONVERGED: "complete, with steps accepted without convergence (status "
                      "complete_unconverged)",
    EXIT_INTERRUPTED: "interrupted by SIGINT (Ctrl-C); status interrupted, steps kept",
    143: "interrupted by SIGTERM; status interrupted, steps kept",
}


def default_output(case: Case, case_arg: str) -> Path:
    """``output.file`` of the case (relative to the case file), else ``<case name>.nc`` in the
    current folder (the name made a plain file name: ``name: ../x`` gives ``x.nc``)."""
    from tetherdyn.io.outputs import default_output_name

    out = getattr(case.output, "file", None) if case.output is not None else None
    if out:
        p = Path(out)
        return p if p.is_absolute() or case.base_dir is None else case.base_dir / p
    fallback = case.source.stem if case.source else Path(case_arg).stem
    return Path(default_output_name(case.name, fallback=fallback))


def _clock(seconds: float) -> str:
    """``4:05``, ``1:04:05``: a duration as minutes and seconds, with hours from one hour."""
    h, rest = divmod(max(0, round(seconds)), 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


class RunClock:
    """The wall-clock account of a run that the progress line shows, simulation apart.

    Start-up (reading the case, compiling the kernels, the initial statics) lasts until the
    first block of steps arrives; that block also carries the first call of the compiled time
    loop, so the simulation's own clock starts when it arrives. Elapsed time, steps per second
    and the time left count the blocks after it only.

    Parameters
    ----------
    duration : float
        Simulated time of the run [s].
    time_step : float
        Its time step [s].
    start : float
        ``time.perf_counter()`` at the command's start [s].
    """

    def __init__(self, duration: float, time_step: float, start: float) -> None:
        self.duration, self.time_step, self.start = duration, time_step, start
        self.compiling = False
        self.first: float | None = None  # wall time of the first block's arrival
        self.last = 0.0  # ... of the latest block's
        self.t_first = self.t_last = 0.0  # simulated time at those blocks [s]

    def chunk(self, t_end: float, now: float) -> None:
        """A block of steps up to simulated time ``t_end`` [s] arrived at wall time ``now``."""
        if self.first is None:
            self.first, self.t_first = now, t_end
        self.last, self.t_last = now, t_end

    @property
    def steps(self) -> int:
        """Time steps done."""
        return round(self.t_last / self.time_step)

    def startup(self, now: float) -> float:
        """Wall time before the first block [s]."""
        return (self.first if self.first is not None else now) - self.start

    @property
    def done(self) -> bool:
        """Whether the blocks reached the end of the simulated time."""
        return self.t_last >= self.duration - 0.5 * self.time_step

    def elapsed(self, now: float) -> float:
        """Wall time since the first block [s] (0 before it), up to the last block once the
        simulation is done (writing the file's end and reading it back are not counted)."""
        if self.first is None:
            return 0.0
        return (self.last if self.done else now) - self.first

    def rate(self) -> float | None:
        """Time steps per wall second over the blocks after the first; ``None`` before two."""
        if self.first is None or self.last <= self.first:
            return None
        return (self.t_last - self.t_first) / self.time_step / (self.last - self.first)

    def remaining(self, now: float) -> float | None:
        """Wall time left [s] at the simulation's rate; ``None`` while the rate is unknown."""
        rate = self.rate()
        if rate is None or rate <= 0.0:
            return None
        left = (self.duration - self.t_last) / self.time_step / rate
        return 0.0 if self.done else max(0.0, left - (now - self.last))

    def describe(self, now: float) -> str:
        """The clock part of the progress line: the start-up until the first block, then the
        simulation's rate, elapsed time and time left."""
        if self.first is None:
            what = "compiling the solver" if self.compiling else "starting up"
            return f"{what} {_clock(now - self.start)}"
        rate, left = self.rate(), self.remaining(now)
        return (f"{f'{rate:.0f}' if rate is not None else '-'} steps/s  "
                f"{_clock(self.elapsed(now))} elapsed  "
                f"{_clock(left) if left is not None else '-:--'} left")


class _Progress:
    """A rich progress bar over simulated time (stderr), fed by the chunks."""

    def __init__(self, clock: RunClock, enabled: bool) -> None:
        from rich.console import Console
        from rich.progress import BarColumn, Progress, ProgressColumn, TextColumn
        from rich.text import Text

        class ClockColumn(ProgressColumn):
            """The run's clock (:meth:`RunClock.describe`), read at every refresh."""

            def render(self, task: Any) -> Text:
                return Text(clock.describe(time.perf_counter()))

        self.clock, self.enabled = clock, enabled
        self.progress = Progress(
            TextColumn("[bold]run"), BarColumn(bar_width=16),
            TextColumn("t = {task.completed:.4g} / {task.total:.4g} s"), ClockColumn(),
            console=Console(stderr=True), disable=not enabled, transient=False)
        self.task = self.progress.add_task("run", total=clock.duration)

    def __enter__(self) -> _Progress:
        self.progress.start()
        return self

    def __exit__(self, *exc: Any) -> None:
        self.progress.stop()

    def update(self, chunk: dict[str, Any]) -> None:
        t = chunk["time"]
        if len(t) == 0:
            return
        now = time.perf_counter()
        if self.clock.first is None and self.clock.compiling and self.enabled:
            self.progress.console.print(f"compiled; the run started after "
                                        f"{_clock(now - self.clock.start)}", highlight=False)
        self.clock.chunk(float(t[-1]), now)
        self.progress.update(self.task, completed=min(float(t[-1]), self.clock.duration))


def _health_rows(h: Any, *, coupled: bool) -> list[tuple[str, str]]:
    """The rows of the solver-health table; lines alone (not ``coupled``) have no coupling
    iteration."""
    rows = [("status", str(h.status)), ("steps", str(h.n_steps)),
            ("steps without coupling convergence" if coupled else
             "steps a line did not converge", str(h.n_not_converged)),
            ("line steps retried or failed (events)", str(h.n_line_failures))]
    if coupled:
        rows.append(("max coupling iterations", str(h.max_coupling_iterations)))
    rows.append(("max line iterations", str(h.max_line_iterations)))
    if coupled:
        rows.append(("max coupling error", f"{h.max_coupling_error:.3g}"))
    rows.append(("events", str(h.n_events)))
    return rows


def print_summary(ds: Any, *, start: float | None = None) -> None:
    """Statistics of motions and tensions, and the solver's health, as tables (stdout)."""
    from rich.console import Console
    from rich.table import Table

    from tetherdyn.analysis.statistics import summarize

    s = summarize(ds, start=start)
    con = Console(highlight=False)
    title = f"statistics over t = {s.window[0]:.4g} .. {s.window[1]:.4g} s"
    for label, rows in (("motions", s.motions), ("tensions", s.tensions)):
        if not rows:
            continue
        tab = Table(title=f"{label}, {title}", title_justify="left")
        for col in ("", "units", "mean", "std", "min", "max", "4 std"):
            tab.add_column(col, justify="left" if col in ("", "units") else "right")
        for r in rows:
            tab.add_row(r.name, r.units, *(f"{v:.4g}" for v in (r.mean, r.std, r.min, r.max,
                                                                r.significant)))
        con.print(tab)
    h = s.health
    tab = Table(title="solver health", title_justify="left", show_header=False)
    tab.add_column("")
    tab.add_column("", justify="right")
    for k, v in _health_rows(h, coupled="coupling_iterations" in ds.data_vars):
        tab.add_row(k, v)
    for kind, n in h.events_by_kind.items():
        tab.add_row(f"  {kind}", str(n))
    con.print(tab)


def run(
    case: Annotated[str | None, typer.Argument(
        help=CASE_HELP + " Optional with --resume (the file holds its case).")] = None,
    output: Annotated[Path | None, typer.Option(
        "--output", "-o", help="Results file (NetCDF). Default: the case's output.file, else "
                               "<case name>.nc in the current folder.")] = None,
    csv_out: Annotated[Path | None, typer.Option(
        "--csv", help="Also write the time series as CSV (units in the header).")] = None,
    duration: Annotated[str | None, typer.Option(
        help="Simulated time, overriding solver.duration (case units or '10 s'); a whole "
             "number of time steps (within 1 %, rounded to one, with a note).")] = None,
    dt: Annotated[str | None, typer.Option(
        "--dt", help="Time step, overriding solver.time_step.")] = None,
    force: Annotated[bool, typer.Option(
        "--force", help="Replace existing output files (never the case file).")] = False,
    progress: Annotated[bool, typer.Option(help="Show the progress bar (stderr).")] = True,
    summary: Annotated[bool, typer.Option(help="Print the summary tables at the end.")] = True,
    resume: Annotated[Path | None, typer.Option(
        "--resume", help="Continue the interrupted run of this results file from its last "
                         "completed block, appending to it (CASE, if given, must be the "
                         "file's case).")] = None,
    units: Annotated[str | None, typer.Option(
        "--units", help="Unit system of the summary and the CSV: SI or US (default: the "
                        "case's own). The NetCDF file is always SI.")] = None,
) -> None:
    """Run CASE, a buoy on its mooring or lines alone, writing results as it goes."""
    from tetherdyn.errors import InputError
    from tetherdyn.io.outputs import OutputBusyError
    from tetherdyn.io.provenance import source_date
    from tetherdyn.io.signals import StopRequested, signal_label, stop_signals

    state: dict[str, Any] = {"out": None, "chunks": 0, "result": None}
    with stop_signals():
        try:
            source_date()  # the history's date: a bad SOURCE_DATE_EPOCH is an input error
            if resume is not None:
                code = _resume(resume, case, output, csv_out, (duration, dt), force,
                               (progress, summary, units), state)
            elif case is None:
                from tetherdyn.io.errors import CaseError

                raise CaseError(["CASE: required: a case file or a bundled example's name "
                                 "(or --resume FILE to continue an interrupted run)"])
            else:
                code = _run(case, output, csv_out, (duration, dt), force,
                            (progress, summary, units), state)
        except StopRequested as exc:
            echo_err(f"tetherdyn run: stopped by {signal_label(exc.signum)} "
                     + _stopped_where(state))
            code = exc.exit_code
        except InputError:
            raise  # exit code 2, printed by tetherdyn.cli.main
        except OutputBusyError as exc:
            echo_err(f"error: the run did not start: {exc}")
            code = EXIT_FAILED
        except Exception as exc:
            echo_err(f"error: the run failed: {type(exc).__name__}: {exc}"
                     + (f" ({state['out']}: the steps written so far are kept)"
                        if state["chunks"] else ""))
            code = EXIT_FAILED
    if code:
        raise typer.Exit(code)


def _stopped_where(state: dict[str, Any]) -> str:
    """Where a stop signal caught the command, for its message."""
    out, result = state["out"], state["result"]
    if result is not None:
        return (f"after the run: {out}: {result.status}, {result.n_steps} steps (the CSV and "
                "the summary may be missing)")
    if state["chunks"]:
        return f"as the run ended: {out} is closed with the steps written"
    return "during start-up: no result written" + (
        f" ({out} untouched)" if out is not None and Path(out).exists() else "")


# lint budget: the command's options, passed through from run()
def _run(case: str, output: Path | None, csv_out: Path | None,
         window_options: tuple[str | None, str | None], force: bool,
         show: tuple[bool, bool, str | None], state: dict[str, Any]) -> int:
    """The ``run`` command; returns its exit code."""
    import contextlib
    import warnings

    from tetherdyn.cli.compile_notice import compile_notice
    from tetherdyn.io.errors import CaseError
    from tetherdyn.io.outputs import (
        OutputLock,
        check_output,
        check_writable,
        prepare_folder,
        same_file,
    )
    from tetherdyn.io.result_units import unit_system_option
    from tetherdyn.io.runner import (
        DurationRoundedWarning,
        case_inputs,
        plan_time,
        stored_defaults,
    )
    from tetherdyn.io.runner import run as run_case
    from tetherdyn.model.units import TIME

    started = time.perf_counter()
    duration, dt = window_options
    progress, summary, units = show
    c = load(case)
    system = unit_system_option(units, c.units)
    step = quantity_option(dt, TIME, c.units, "--dt") if dt is not None else None
    t_end = (quantity_option(duration, TIME, c.units, "--duration") if duration is not None
             else None)
    step, t_end = stored_defaults(c, step, t_end)  # a result file: its run's
    window = plan_time(c, step, t_end, names=("--dt", "--duration"), by="`tetherdyn run`")
    out = output if output is not None else default_output(c, case)
    inputs = case_inputs(c)
    check_output(out, option="-o", overwrite=force, hint="--force", inputs=inputs)
    prepare_folder(out, "-o")
    check_writable(out, "-o")
    with contextlib.ExitStack() as stack:
        if csv_out is not None:
            if same_file(csv_out, out):
                raise CaseError([f"--csv: {csv_out}: the same file as -o; give another name"])
            check_output(csv_out, option="--csv", overwrite=force, hint="--force",
                         inputs=inputs)
            prepare_folder(csv_out, "--csv")
            stack.enter_context(OutputLock(csv_out, "--csv"))
            check_output(csv_out, option="--csv", overwrite=force, hint="--force")
        if window.note:
            echo_err(f"note: {window.note}")
        state["out"] = out
        clock = RunClock(window.duration, window.time_step, started)
        notice = compile_notice("lines" if c.buoy is None else c.solver.formulation)
        if notice is not None:
            echo_err(notice)
            clock.compiling = True

        def chunk(ch: dict[str, Any]) -> None:
            state["chunks"] += 1
            bar.update(ch)

        with _Progress(clock, progress) as bar, warnings.catch_warnings():
            # the note is printed above; the run records it (status_message, settings)
            warnings.simplefilter("ignore", DurationRoundedWarning)
            result = run_case(c, duration=window.requested, time_step=window.time_step,
                              output=out, on_chunk=chunk, overwrite=force)
        state["result"] = result
        return _report(result, out, csv_out, force, summary, system)


def _stored_formulation(info: Any) -> str | None:
    """``solver.formulation`` of the case stored in a result file (for the compile notice)."""
    import yaml

    try:
        data = yaml.safe_load(str(info.attrs["case"]))
        return str(data["solver"]["formulation"])
    except (yaml.YAMLError, KeyError, TypeError):
        return None


# lint budget: the command's options, passed through from run()
def _resume(path: Path, case: str | None, output: Path | None, csv_out: Path | None,
            window: tuple[str | None, str | None], force: bool,
            show: tuple[bool, bool, str | None], state: dict[str, Any]) -> int:
    """``run --resume``: continue the run of ``path``; returns the exit code."""
    import contextlib
    import json

    from tetherdyn.cli.compile_notice import compile_notice
    from tetherdyn.io.errors import CaseError
    from tetherdyn.io.netcdf import COMPLETE_UNCONVERGED
    from tetherdyn.io.outputs import OutputLock, check_output, prepare_folder, same_file
    from tetherdyn.io.result_units import case_unit_system, unit_system_option
    from tetherdyn.io.resume import check_resumable, inspect_result
    from tetherdyn.io.resume import resume as resume_run
    from tetherdyn.model.result import COMPLETE

    started = time.perf_counter()
    for option, value in zip(("--duration", "--dt"), window, strict=True):
        if value is not None:
            raise CaseError([f"{option}: {value}: not with --resume: the run continues with "
                             f"the time step and duration {path} was written with"])
    if output is not None and not same_file(output, path):
        raise CaseError([f"-o: {output}: not with --resume: the run continues in {path}"])
    info = inspect_result(path)  # a CaseError naming the file if it is not a result
    if info.status in (COMPLETE, COMPLETE_UNCONVERGED):
        echo_err(f"{path}: {info.status}, {int(info.attrs.get('n_steps', 0))} steps: the run "
                 "reached its end, nothing to resume")
        return EXIT_OK
    check_resumable(info)  # a CaseError: failed, or no checkpoint
    progress, summary, units = show
    system = unit_system_option(units, case_unit_system(info.attrs))
    settings = json.loads(str(info.attrs["settings"]))
    with contextlib.ExitStack() as stack:
        if csv_out is not None:
            if same_file(csv_out, path):
                raise CaseError([f"--csv: {csv_out}: the same file as --resume; give another "
                                 "name"])
            check_output(csv_out, option="--csv", overwrite=force, hint="--force")
            prepare_folder(csv_out, "--csv")
            stack.enter_context(OutputLock(csv_out, "--csv"))
            check_output(csv_out, option="--csv", overwrite=force, hint="--force")
        state["out"] = path
        clock = RunClock(float(settings["duration"]), float(settings["time_step"]), started)
        formulation = _stored_formulation(info)
        notice = compile_notice(formulation) if formulation else None
        if notice is not None:
            echo_err(notice)
            clock.compiling = True
        done = info.checkpoint.records["n_steps"] if info.checkpoint is not None else 0
        echo_err(f"resuming {path} ({info.status}) after its {done} time records")

        def chunk(ch: dict[str, Any]) -> None:
            state["chunks"] += 1
            bar.update(ch)

        with _Progress(clock, progress) as bar:
            result = resume_run(path, case=case, on_chunk=chunk)
        state["result"] = result
        if result.nothing_to_do:  # another run finished it meanwhile
            echo_err(f"{path}: {result.message}")
            return EXIT_OK
        return _report(result, path, csv_out, force, summary, system)


def _report(result: Any, out: Path, csv_out: Path | None, force: bool, summary: bool,
            system: str = "SI") -> int:
    """Print how a run ended, write its CSV and summary (in unit ``system``); returns the
    exit code."""
    from tetherdyn.io.csv_export import to_csv
    from tetherdyn.io.netcdf import COMPLETE_UNCONVERGED
    from tetherdyn.io.result_units import in_units
    from tetherdyn.io.signals import exit_code, signal_label
    from tetherdyn.model.result import COMPLETE, FAILED, INTERRUPTED

    typer.echo(f"{out}: {result.status}, {result.n_steps} steps. {result.message}"
               .rstrip(), err=True)
    ds = in_units(result.dataset, system) if result.n_steps else result.dataset
    if result.status == INTERRUPTED:
        t = float(ds["time"][-1]) if "time" in ds and ds.sizes.get("time", 0) else 0.0
        code = exit_code(result.stop_signal)
        from tetherdyn.io.lines_run import is_lines_run

        again = ("a run of lines without a buoy is run again, not resumed"
                 if is_lines_run(ds.attrs) else f"continue with tetherdyn run --resume {out}")
        echo_err(f"{out}: interrupted by {signal_label(code - 128)}: the {result.n_steps} "
                 f"steps up to t = {t:.6g} s are kept (status interrupted; {again})"
                 + ("; the CSV was not written" if csv_out is not None else ""))
        return code
    if csv_out is not None:
        try:
            to_csv(ds, csv_out, overwrite=force)
        except OSError as exc:
            echo_err(f"error: --csv: {csv_out}: cannot be written: {exc.strerror or exc} "
                     f"(the results are in {out})")
            return EXIT_FAILED
        echo_err(f"wrote {csv_out}")
    if summary and result.n_steps:
        print_summary(ds)
    if result.status == FAILED:
        echo_err(f"error: the run failed: {result.message} ({out} holds the "
                 f"{result.n_steps} steps before it; status failed)")
        return EXIT_FAILED
    if result.status == COMPLETE_UNCONVERGED:
        echo_err(f"warning: {out}: {result.n_unconverged} steps were accepted without "
                 "convergence (status complete_unconverged, exit code 3): the results at those "
                 "steps are not within the solver's tolerance; see the events in the file")
        return EXIT_UNCONVERGED
    return EXIT_OK if result.status == COMPLETE else EXIT_FAILED


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("run")(run)
