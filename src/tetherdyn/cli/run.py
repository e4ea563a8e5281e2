"""``tetherdyn run CASE -o out.nc [--csv out.csv]``: a coupled time-domain run.

The run is :func:`tetherdyn.io.runner.run` (``tetherdyn.run`` in Python): the case is compiled
(:func:`tetherdyn.model.system.compile_system`), the coupled loop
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

import time
from pathlib import Path
from typing import Annotated, Any

import typer

from tetherdyn.cli._common import CASE_HELP, ensure_parent, load, quantity_option
from tetherdyn.model.case import Case
from tetherdyn.model.units import TIME

EXIT_FAILED, EXIT_INTERRUPTED = 1, 130


def default_output(case: Case, case_arg: str) -> Path:
    """``output.file`` of the case (relative to the case file), else ``<case name>.nc`` here."""
    out = getattr(case.output, "file", None) if case.output is not None else None
    if out:
        p = Path(out)
        return p if p.is_absolute() or case.base_dir is None else case.base_dir / p
    stem = case.name or (case.source.stem if case.source else Path(case_arg).stem)
    return Path(f"{stem}.nc")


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
    from tetherdyn.io.runner import run as run_case
    from tetherdyn.io.runner import time_window
    from tetherdyn.model.result import FAILED, INTERRUPTED

    c = load(case)
    step = quantity_option(dt, TIME, c.units, "--dt") if dt is not None else None
    t_end = (quantity_option(duration, TIME, c.units, "--duration") if duration is not None
             else None)
    step, t_end = time_window(c, step, t_end, names=("--dt", "--duration"),
                              by="`tetherdyn run`")
    out = ensure_parent(output if output is not None else default_output(c, case))
    with _Progress(t_end, progress) as bar:
        result = run_case(c, duration=t_end, time_step=step, output=out, on_chunk=bar.update)
    typer.echo(f"{out}: {result.status}, {result.n_steps} steps. {result.message}".rstrip(),
               err=True)
    ds = result.dataset
    if csv_out is not None:
        from tetherdyn.io.csv_export import to_csv

        to_csv(ds, ensure_parent(csv_out))
        typer.echo(f"wrote {csv_out}", err=True)
    if summary:
        print_summary(ds)
    if result.status == INTERRUPTED:
        raise typer.Exit(EXIT_INTERRUPTED)
    if result.status == FAILED:
        raise typer.Exit(EXIT_FAILED)


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("run")(run)
