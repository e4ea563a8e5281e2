"""``tetherdyn sweep CASE --vary KEY=V1,V2,... [--vary ...] -o sweep.nc``: a parameter study.

The sweep is :func:`tetherdyn.studies.sweep.sweep` (``tetherdyn.sweep`` in Python): the cross
product of the varied values (and the rows of a ``--design`` table), every case validated
before any runs, run on a local Dask cluster (one worker per core) or on the workers of
``--scheduler tcp://host:port``, stacked into one NetCDF file along one dimension per varied key
while the cases' own files are kept in ``<sweep file>.d/``. A line on stderr reports each case
as it ends, with the cases done, running and failed and the time left.

Running the same command again resumes: cases whose run reached its end are not run again.

Exit codes (:data:`EXIT_CODES`): 0 every case complete; 1 some case failed (the others are in
the file; the reasons are in ``case_message`` and were printed), or another sweep is writing
the file; 2 invalid input, before anything runs (a bad key or value, naming the key; an
output that may not be written); 3 every case reached its end, some with steps accepted without
convergence; 130 SIGINT (Ctrl-C) and 143 SIGTERM (the cases done are kept; run again to
resume).
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Annotated, Any

import typer

from tetherdyn.cli._common import (
    CASE_HELP,
    SchedulerOption,
    WorkersOption,
    echo_err,
    quantity_option,
)

EXIT_OK, EXIT_FAILED, EXIT_UNCONVERGED = 0, 1, 3
#: Exit code -> meaning.
EXIT_CODES = {
    EXIT_OK: "every case complete",
    EXIT_FAILED: "some case failed (its reason is in case_message), or another sweep is "
                 "writing the file",
    2: "invalid input: a bad key, value or design table, an invalid case, an output that may "
       "not be written (nothing ran)",
    EXIT_UNCONVERGED: "every case reached its end, some with steps accepted without "
                      "convergence",
    130: "interrupted by SIGINT (Ctrl-C): the cases done are kept; run again to resume",
    143: "interrupted by SIGTERM: the cases done are kept; run again to resume",
}


class _Report:
    """The lines on stderr: what runs where, then one line per case that ends (and the counts
    meanwhile)."""

    def __init__(self, where: str) -> None:
        self.where = where
        self.started = False

    def __call__(self, progress: Any, outcome: Any) -> None:
        now = time.perf_counter()
        if not self.started:
            self.started = True
            echo_err(f"sweep: {progress.total} cases, to run on {self.where} (those done "
                     "before are not run again)")
        if outcome is None:
            if progress.done + progress.failed < progress.total:
                echo_err(f"  {progress.line(now)}")
            return
        _case_line(progress, outcome, now)


def _case_line(progress: Any, outcome: Any, now: float) -> None:
    """``[3/6] complete (31 steps, 0.9 s) key=value, ... | 3/6 done, ...``."""
    if outcome.skipped:
        how = "done before"
    else:
        how = f"{outcome.n_steps} steps, {outcome.wall_time:.1f} s"
    reason = f": {outcome.message}" if outcome.status != "complete" and outcome.message else ""
    n = progress.done + progress.failed
    echo_err(f"[{n}/{progress.total}] {outcome.status} ({how}) {outcome.description}{reason}"
             f" | {progress.line(now)}")


def sweep(
    case: Annotated[str, typer.Argument(help=CASE_HELP)],
    vary: Annotated[list[str] | None, typer.Option(
        "--vary", help="KEY=V1,V2,... (values as in the case file, with units: "
                       "'environment.waves.height=2 ft,2.5 ft') or KEY=START:STOP:COUNT; "
                       "repeat for more keys (their cross product).")] = None,
    output: Annotated[Path, typer.Option(
        "--output", "-o", help="The sweep file (NetCDF); the cases' own files go to "
                               "<file>.d/.")] = Path("sweep.nc"),
    design: Annotated[Path | None, typer.Option(
        "--design", help="A design table, CSV (header: key paths, 'key [unit]' for the unit of "
                         "bare numbers) or YAML (a list of mappings): its rows are the "
                         "dimension 'case', crossed with the --vary keys.")] = None,
    duration: Annotated[str | None, typer.Option(
        help="Simulated time of every case, overriding solver.duration (case units or "
             "'10 s').")] = None,
    scheduler: SchedulerOption = None,
    workers: WorkersOption = None,
    stats_from: Annotated[str | None, typer.Option(
        "--stats-from", help="Start of the summary statistics' window (e.g. '30 s' to leave "
                             "out the wave ramp); default the whole run.")] = None,
    force: Annotated[bool, typer.Option(
        "--force", help="Run every case again (no resume) and replace -o even if it is not "
                        "a sweep file.")] = False,
) -> None:
    """Run CASE for every combination of varied values on Dask, stacked into one file."""
    from tetherdyn.cli._common import load
    from tetherdyn.io.outputs import OutputBusyError
    from tetherdyn.io.signals import StopRequested, signal_label
    from tetherdyn.model.units import TIME
    from tetherdyn.studies.cluster import local_workers
    from tetherdyn.studies.sweep import results_folder
    from tetherdyn.studies.sweep import sweep as run_sweep

    c = load(case)
    start = (quantity_option(stats_from, TIME, c.units, "--stats-from")
             if stats_from is not None else None)
    where = (f"the Dask scheduler at {scheduler}" if scheduler else
             f"a local Dask cluster ({workers or local_workers()} workers)")
    try:
        ds = run_sweep(c, vary or [], output=output, design=design, duration=duration,
                       scheduler=scheduler, n_workers=workers, overwrite=force,
                       statistics_start=start, on_progress=_Report(where))
    except StopRequested as exc:
        echo_err(f"tetherdyn sweep: stopped by {signal_label(exc.signum)}: the cases done are "
                 f"kept in {results_folder(output)}; run the same command again to resume")
        raise typer.Exit(exc.exit_code) from None
    except OutputBusyError as exc:
        echo_err(f"error: the sweep did not start: {exc}")
        raise typer.Exit(EXIT_FAILED) from None
    with ds:
        statuses = [str(s) for s in ds["case_status"].values.ravel()]
    counts = {s: statuses.count(s) for s in sorted(set(statuses))}
    text = ", ".join(f"{n} {s}" for s, n in counts.items())
    echo_err(f"{output}: {len(statuses)} cases: {text} (each case's own file in "
             f"{results_folder(output)})")
    if counts.get("failed", 0) or set(counts) - {"complete", "complete_unconverged"}:
        raise typer.Exit(EXIT_FAILED)
    if counts.get("complete_unconverged", 0):
        raise typer.Exit(EXIT_UNCONVERGED)


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("sweep")(sweep)
