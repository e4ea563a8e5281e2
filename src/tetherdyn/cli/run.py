"""``tetherdyn run CASE -o out.nc [--csv out.csv]``: a coupled time-domain run.

The case is compiled (:func:`tetherdyn.model.system.compile_system`), the coupled loop
(:func:`tetherdyn.coupling.run_coupled`) runs block by block and every block is appended to the
NetCDF file as it comes (:class:`tetherdyn.io.netcdf.ResultWriter`): a run that is stopped
keeps what it computed. A progress bar on stderr shows the simulated time, steps per second
and the time left; at the end a summary table gives the statistics of the motions and
tensions and the solver's health.

Exit codes: 0 complete; 1 the run stopped on a numerical failure (the file holds the steps up
to it, status ``failed``); 2 invalid input; 130 interrupted by Ctrl-C (status
``interrupted``).
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Annotated, Any

import typer

from tetherdyn.cli._common import CASE_HELP, ensure_parent, load, quantity_option
from tetherdyn.io.errors import CaseError
from tetherdyn.model.case import Case
from tetherdyn.model.units import TIME

EXIT_FAILED, EXIT_INTERRUPTED = 1, 130
#: Line shapes stored over a run when the case gives no output interval.
DEFAULT_SNAPSHOTS = 100


def default_output(case: Case, case_arg: str) -> Path:
    """``output.file`` of the case (relative to the case file), else ``<case name>.nc`` here."""
    out = getattr(case.output, "file", None) if case.output is not None else None
    if out:
        p = Path(out)
        return p if p.is_absolute() or case.base_dir is None else case.base_dir / p
    stem = case.name or (case.source.stem if case.source else Path(case_arg).stem)
    return Path(f"{stem}.nc")


def case_text(case: Case) -> str:
    """The resolved case (SI) as YAML, for the file's ``case`` attribute."""
    import yaml

    return yaml.safe_dump(case.resolved_with_units(), sort_keys=False, allow_unicode=True,
                          width=100)


class _Progress:
    """A rich progress bar over simulated time (stderr), fed by the chunks."""

    def __init__(self, duration: float, enabled: bool) -> None:
        from rich.console import Console
        from rich.progress import (
            BarColumn,
            Progress,
            TextColumn,
            TimeElapsedColumn,
            TimeRemainingColumn,
        )

        self.duration = duration
        self.steps = 0
        self.t0 = time.perf_counter()
        self.progress = Progress(
            TextColumn("[bold]run"), BarColumn(),
            TextColumn("t = {task.completed:.4g} / {task.total:.4g} s"),
            TextColumn("{task.fields[rate]}"), TimeElapsedColumn(), TextColumn("left"),
            TimeRemainingColumn(), console=Console(stderr=True), disable=not enabled,
            transient=False)
        self.task = self.progress.add_task("run", total=duration, rate="")

    def __enter__(self) -> _Progress:
        self.progress.start()
        return self

    def __exit__(self, *exc: Any) -> None:
        self.progress.stop()

    def update(self, chunk: dict[str, Any]) -> None:
        t = chunk["time"]
        if len(t) == 0:
            return
        self.steps += len(t)
        wall = max(time.perf_counter() - self.t0, 1e-9)
        self.progress.update(self.task, completed=min(float(t[-1]), self.duration),
                             rate=f"{self.steps / wall:.0f} steps/s")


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
    for k, v in (("status", h.status), ("steps", h.n_steps),
                 ("steps without coupling convergence", h.n_not_converged),
                 ("line steps retried or failed (events)", h.n_line_failures),
                 ("max coupling iterations", h.max_coupling_iterations),
                 ("max line iterations", h.max_line_iterations),
                 ("max coupling error", f"{h.max_coupling_error:.3g}"),
                 ("events", h.n_events)):
        tab.add_row(k, str(v))
    for kind, n in h.events_by_kind.items():
        tab.add_row(f"  {kind}", str(n))
    con.print(tab)


def run(
    case: Annotated[str, typer.Argument(help=CASE_HELP)],
    output: Annotated[Path | None, typer.Option(
        "--output", "-o", help="Results file (NetCDF). Default: the case's output.file, else "
                               "<case name>.nc in the current folder.")] = None,
    csv_out: Annotated[Path | None, typer.Option(
        "--csv", help="Also write the time series as CSV (units in the header).")] = None,
    duration: Annotated[str | None, typer.Option(
        help="Simulated time, overriding solver.duration (case units or '10 s').")] = None,
    dt: Annotated[str | None, typer.Option(
        "--dt", help="Time step, overriding solver.time_step.")] = None,
    progress: Annotated[bool, typer.Option(help="Show the progress bar (stderr).")] = True,
    summary: Annotated[bool, typer.Option(help="Print the summary tables at the end.")] = True,
) -> None:
    """Run the coupled buoy-mooring simulation of CASE, writing results as it goes."""
    from tetherdyn.errors import ConvergenceError, InputError
    from tetherdyn.io.case import build_environment
    from tetherdyn.io.netcdf import ResultWriter, open_result
    from tetherdyn.model.result import COMPLETE, FAILED, INTERRUPTED, global_attributes
    from tetherdyn.model.simulation import coupled_runner, prepare_run
    from tetherdyn.model.system import result_layout

    c = load(case)
    env = build_environment(c)
    try:
        prep = prepare_run(c, env)
    except InputError as exc:
        if isinstance(exc, CaseError):
            raise
        raise CaseError([f"{exc.field}: {exc.value!r}: {exc.allowed}"],
                        source=None if c.source is None else str(c.source)) from None
    except ConvergenceError as exc:
        raise CaseError([str(exc)], source=None if c.source is None else str(c.source)) from None
    system, s = prep.system, prep.settings
    step = quantity_option(dt, TIME, c.units, "--dt") if dt is not None else s.time_step
    t_end = (quantity_option(duration, TIME, c.units, "--duration") if duration is not None
             else s.duration)
    if step is None or t_end is None:
        missing = "solver.time_step" if step is None else "solver.duration"
        raise CaseError([f"{missing}: required by `tetherdyn run` (or give --dt / --duration)"])
    if not (step > 0.0 and t_end >= step):
        raise CaseError([f"--duration: {t_end:g} s: must be at least one time step ({step:g} s)"])
    interval = getattr(c.output, "interval", None) if c.output is not None else None
    shape_interval = float(interval) if interval else max(step, t_end / DEFAULT_SNAPSHOTS)
    out = ensure_parent(output if output is not None else default_output(c, case))
    name = c.name or (c.source.stem if c.source else "")
    settings: dict[str, Any] = {"time_step": step, "duration": t_end,
                                "shape_interval": shape_interval,
                                "initial_state": s.initial_state, **prep.coupling}
    attrs = global_attributes(case_text(c), name=name,
                              extra={"settings": json.dumps(settings, sort_keys=True)})
    writer = ResultWriter(out, result_layout(system), attrs)
    status, message = COMPLETE, ""
    with _Progress(t_end, progress) as bar:
        def on_chunk(chunk: dict[str, Any]) -> None:
            writer.append(chunk)
            bar.update(chunk)

        try:
            summ: Any = coupled_runner(s)(system, step, t_end, shape_interval=shape_interval,
                                          initial=prep.initial, on_chunk=on_chunk,
                                          **prep.coupling)
            message = str(summ.message)
            if int(summ.status) != 0:
                status = FAILED
        except KeyboardInterrupt:
            status, message = INTERRUPTED, "interrupted by the user"
        except (ValueError, ZeroDivisionError, FloatingPointError) as exc:
            # raised inside a compiled kernel (e.g. a diverged buoy reaching below the seabed):
            # the blocks already written stay in the file, which is marked failed
            t_last = writer.n_steps * step
            status = FAILED
            message = (f"stopped near t = {t_last:.6g} s: {exc} (the simulated state diverged; "
                       "the steps before are in the file)")
        except BaseException:
            writer.close(FAILED)
            raise
    writer.close(status)
    typer.echo(f"{out}: {status}, {writer.n_steps} steps. {message}".rstrip(), err=True)
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the status is reported above
        ds = open_result(out)
    if csv_out is not None:
        from tetherdyn.io.csv_export import to_csv

        to_csv(ds, ensure_parent(csv_out))
        typer.echo(f"wrote {csv_out}", err=True)
    if summary:
        print_summary(ds)
    if status == INTERRUPTED:
        raise typer.Exit(EXIT_INTERRUPTED)
    if status == FAILED:
        raise typer.Exit(EXIT_FAILED)


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("run")(run)
