"""``tetherdyn plot out.nc [-o DIR]``: the standard figures of a result file (PNG).

Writes ``<stem>_time_histories.png`` (heave, surge, pitch, tensions), ``<stem>_line_shapes.png``
(x-z elevation of every leg at a few times) and ``<stem>_spectra.png`` (Welch response
spectra) into DIR (default: the result file's folder); see :mod:`tetherdyn.plotting.results`.
An interrupted result is plotted as far as it goes (with a warning). The figures are in the
unit system of the result's case (``units: US``: ft, lbf), or in the one ``--units SI|US``
names (:mod:`tetherdyn.io.result_units`).
"""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Annotated

import typer

from tetherdyn.cli._common import echo_err


def plot(
    result: Annotated[Path, typer.Argument(help="Result file (NetCDF) of `tetherdyn run`.")],
    out_dir: Annotated[Path | None, typer.Option(
        "--output", "-o", help="Folder for the PNG files (default: the result's folder).")]
    = None,
    units: Annotated[str | None, typer.Option(
        "--units", help="Unit system of the figures: SI or US (default: the units of the "
                        "result's case).")] = None,
) -> None:
    """Write time histories, line-shape snapshots and response spectra of RESULT (PNG)."""
    from tetherdyn.io.errors import CaseError
    from tetherdyn.io.netcdf import InterruptedResultWarning, open_result
    from tetherdyn.io.result_units import case_unit_system, in_units, unit_system_option
    from tetherdyn.plotting.results import save_result_figures

    unit_system_option(units, "SI")  # a bad value is reported before the file is read
    if not result.is_file():
        raise CaseError([f"{result}: file not found"])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", InterruptedResultWarning)
        try:
            ds = open_result(result)
        except (OSError, ValueError) as exc:
            raise CaseError([f"{result}: not a readable result file: {exc}"]) from None
    for w in caught:
        echo_err(f"warning: {w.message}")
    ds = in_units(ds, unit_system_option(units, case_unit_system(ds.attrs)))
    d = out_dir if out_dir is not None else result.resolve().parent
    for p in save_result_figures(ds, d, stem=result.stem):
        typer.echo(f"wrote {p}")


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("plot")(plot)
