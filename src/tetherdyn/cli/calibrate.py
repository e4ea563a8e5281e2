"""``tetherdyn calibrate CASE --measured RECORD.csv --fit KEY=LO:HI [--fit ...]``: coefficients
fitted to a measured record.

The fit is :func:`tetherdyn.studies.calibrate.calibrate` (``tetherdyn.calibrate`` in Python):
least squares (SciPy's trust-region reflective method, within the bounds) of the simulated
targets against the measured ones over ``--window``, each run of the objective and of its
finite-difference Jacobian a task on the Dask cluster (a local one, or ``--scheduler``), the
point and its neighbours side by side. It prints the fitted values with their standard errors
and confidence intervals (from the Jacobian at the solution) and the residual of each target,
and writes the fit (NetCDF, ``-o``) and a figure of measured against simulated (``--figure``,
:func:`tetherdyn.plotting.calibration.plot_fit`).

Exit codes (:data:`EXIT_CODES`): 0 the fit converged; 1 it could not be made (a parameter not
identifiable from the targets, named with the reason; the run at the start failed); 2 invalid
input, before any run; 3 the optimizer stopped at ``--max-evaluations`` before converging (the
fit so far is written); 130 / 143 interrupted.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer

from tetherdyn.cli._common import CASE_HELP, SchedulerOption, WorkersOption, echo_err

EXIT_OK, EXIT_FAILED, EXIT_NOT_CONVERGED = 0, 1, 3
#: Exit code -> meaning.
EXIT_CODES = {
    EXIT_OK: "the fit converged",
    EXIT_FAILED: "the fit could not be made: a parameter not identifiable from the targets, "
                 "or the run at the start failed",
    2: "invalid input (nothing ran)",
    EXIT_NOT_CONVERGED: "the optimizer stopped at --max-evaluations before converging",
    130: "interrupted by SIGINT (Ctrl-C)",
    143: "interrupted by SIGTERM",
}


def _window(text: str | None) -> tuple[str | None, str | None] | None:
    """``"T0:T1"`` -> its two ends as text (an empty end: the record's)."""
    if text is None:
        return None
    from tetherdyn.io.errors import CaseError

    parts = text.split(":")
    if len(parts) != 2:
        raise CaseError([f"--window: {text!r}: write T0:T1 (e.g. '30 s:99 s', or ':50' from "
                         "the record's start)"])
    a, b = (p.strip() or None for p in parts)
    return a, b


def _print(ds: Any) -> None:
    """The fitted values and the residuals, as tables (stdout)."""
    import json

    from rich.console import Console
    from rich.table import Table

    con = Console(highlight=False, width=max(Console().width, 120))
    units = json.loads(str(ds.attrs["units_of_parameter"]))
    level = float(ds.attrs["confidence"])
    tab = Table(title=f"fitted values ({level:.0%} confidence intervals from the Jacobian)",
                title_justify="left")
    for col in ("key", "unit", "start", "fitted", "std error", "interval"):
        tab.add_column(col, justify="left" if col in ("key", "unit") else "right")
    for i, name in enumerate(ds["parameter"].values):
        at = " (at a bound)" if int(ds["at_bound"].values[i]) else ""
        tab.add_row(str(name), units[i], f"{ds['initial'].values[i]:.6g}",
                    f"{ds['value'].values[i]:.6g}{at}", f"{ds['std_error'].values[i]:.3g}",
                    f"{ds['ci_lower'].values[i]:.6g} .. {ds['ci_upper'].values[i]:.6g}")
    con.print(tab)
    tab = Table(title="residual per target at the fit (simulated - measured)",
                title_justify="left")
    for col in ("target", "RMS", "unit", "RMS / measured std"):
        tab.add_column(col, justify="left" if col in ("target", "unit") else "right")
    t_units = json.loads(str(ds["rms_residual"].attrs["units_of_target"]))
    for i, t in enumerate(ds["target"].values):
        tab.add_row(str(t), f"{ds['rms_residual'].values[i]:.4g}", t_units[i],
                    f"{ds['normalized_rms_residual'].values[i]:.4g}")
    con.print(tab)


def calibrate(
    case: Annotated[str, typer.Argument(help=CASE_HELP)],
    measured: Annotated[Path, typer.Option(
        "--measured", help="The measured record (CSV as `tetherdyn run --csv` writes one: "
                           "'time (s)', then a column per series, e.g. 'pitch (deg)').")],
    fit: Annotated[list[str], typer.Option(
        "--fit", help="KEY=LO:HI, a coefficient to fit and its bounds (e.g. "
                      "buoy.added_mass.C_A26=-1:0); repeat for more.")],
    target: Annotated[str, typer.Option(
        "--target", help="Series to match, comma-separated (heave, pitch, tension, "
                         "tension[LINE,terminal], position[z], ...).")] = "heave,pitch,tension",
    window: Annotated[str | None, typer.Option(
        "--window", help="T0:T1, the times compared (e.g. '30 s:99 s'); default the whole "
                         "record. The runs go from t = 0 to T1.")] = None,
    output: Annotated[Path, typer.Option(
        "--output", "-o", help="The fit (NetCDF).")] = Path("calibration.nc"),
    figure: Annotated[Path | None, typer.Option(
        "--figure", help="Figure of measured against simulated (PNG); default beside -o.")]
    = None,
    scheduler: SchedulerOption = None,
    workers: WorkersOption = None,
    max_evaluations: Annotated[int, typer.Option(
        "--max-evaluations", help="Most objective evaluations (each runs the point and its "
                                  "finite-difference neighbours).")] = 30,
    force: Annotated[bool, typer.Option(
        "--force", help="Replace existing output files.")] = False,
) -> None:
    """Fit coefficients of CASE to a measured record by least squares, its runs on Dask."""
    from tetherdyn.cli._common import load
    from tetherdyn.io.outputs import check_output, prepare_folder
    from tetherdyn.io.signals import StopRequested, signal_label
    from tetherdyn.plotting.calibration import plot_fit
    from tetherdyn.studies.calibrate import calibrate as run_calibration
    from tetherdyn.studies.objective import CalibrationError

    c = load(case)
    fig = figure if figure is not None else output.with_suffix(".png")
    inputs: list[tuple[str, str | Path]] = [("the measured record", measured)]
    if c.source is not None:
        inputs.append(("the case file", c.source))
    for path, option in ((output, "-o"), (fig, "--figure")):
        check_output(path, option=option, overwrite=force, hint="--force", inputs=inputs)
        prepare_folder(path, option)
    where = f"the Dask scheduler at {scheduler}" if scheduler else "a local Dask cluster"
    echo_err(f"calibrate {', '.join(fit)} against {measured} on {where}")
    try:
        ds = run_calibration(c, measured, fit,
                             targets=[t for t in target.split(",") if t.strip()],
                             window=_window(window), scheduler=scheduler, n_workers=workers,
                             max_evaluations=max_evaluations)
    except CalibrationError as exc:
        echo_err(f"error: the calibration could not be made: {exc}")
        raise typer.Exit(EXIT_FAILED) from None
    except StopRequested as exc:
        echo_err(f"tetherdyn calibrate: stopped by {signal_label(exc.signum)}")
        raise typer.Exit(exc.exit_code) from None
    ds.to_netcdf(output, engine="netcdf4")
    plot_fit(ds, fig)
    _print(ds)
    echo_err(f"{ds.attrs['message']} ({ds.attrs['n_evaluations']} evaluations, "
             f"{ds.attrs['n_runs']} runs); wrote {output} and {fig}")
    if not int(ds.attrs["success"]):
        raise typer.Exit(EXIT_NOT_CONVERGED)


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("calibrate")(calibrate)
