"""MoorDyn-style text outputs of a result, for scripts written for MoorDyn's output files
(``mhkit.mooring.io.read_moordyn``, ``numpy.loadtxt(path, skiprows=2)``).

Two kinds of file, as MoorDyn writes them:

* ``<prefix>_Line<N>.out``, one per line, N = 1, 2, ... in the result's ``leg`` order: a row
  per line-shape snapshot (``shape_time``) with ``Time`` [s], the position of every node
  ``Node<i>px Node<i>py Node<i>pz`` [m] and the tension of every segment ``Seg<j>Ten`` [N].
* ``<prefix>.out``, the system file: a row per time record (``time``) with ``Time`` [s], the
  fairlead tension of every line ``FairTen<N>`` [N] (``tension`` at the line's terminal end,
  the buoy) and its anchor tension ``AnchTen<N>`` [N] (``tension`` at its start).

Node numbering is MoorDyn's: node 0 is the line's anchor end and node n - 1 its fairlead end,
i.e. tetherdyn's output points in the order of ``node`` (from the start, s = 0, which is the
anchor, to the terminal end at the buoy). Segment j (1 to n - 1) joins nodes j - 1 and j, as
in MoorDyn. tetherdyn gives the tension at the nodes (``shape_tension``), MoorDyn per
segment; ``Seg<j>Ten`` is the mean of the tensions at the segment's two nodes, the tension at
its middle to second order in its length.

Layout (MoorDyn's, which ``read_moordyn`` reads with ``pandas.read_csv(sep=" ",
skipinitialspace=True)``, the names row as header and the units row skipped): a row of
channel names, a row of units in brackets (``(s)``, ``(m)``, ``(N)``), then the data, every
column right-aligned and separated by spaces. Numbers have 12 significant digits (the CSV
export's precision); a value that is not finite is written ``NaN`` (``read_moordyn`` drops
such a column). Line files hold the snapshots only: a result keeps the line shapes at its
output interval, not at every step.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from tetherdyn.io.export_base import as_dataset, default_prefix, leg_nodes, require, write_text

__all__ = ["MoorDynExport", "Table", "format_table", "line_file_name", "line_table",
           "segment_tensions", "system_table", "write_moordyn"]

#: Variables the MoorDyn-style export reads.
REQUIRED = ("leg", "time", "tension", "shape_time", "shape_position", "shape_tension")
#: Width of a number column: ``-1.23456789012E+03``.
NUMBER_WIDTH = 18


@dataclass(frozen=True)
class Table:
    """Channels of one MoorDyn-style file: names, units and a row per time."""

    names: tuple[str, ...]
    units: tuple[str, ...]
    values: np.ndarray  # (rows, channels)


@dataclass(frozen=True)
class MoorDynExport:
    """Files written by :func:`write_moordyn`."""

    system: Path
    lines: tuple[Path, ...]
    legs: tuple[str, ...]


def segment_tensions(node_tension: np.ndarray) -> np.ndarray:
    """Tension of each segment from the tensions at the nodes.

    .. math:: T^{\\mathrm{seg}}_j = \\tfrac12 (T_{j-1} + T_j), \\quad j = 1 \\ldots n - 1

    Parameters
    ----------
    node_tension : array (..., n)
        Tension at the nodes, from the anchor [N].

    Returns
    -------
    array (..., n - 1)
        Mean tension of each segment [N].
    """
    t = np.asarray(node_tension, dtype=np.float64)
    return 0.5 * (t[..., :-1] + t[..., 1:])


def line_table(ds: Any, leg: int) -> Table:
    """The ``_Line<N>.out`` channels of line ``leg`` (index along ``leg``) of result ``ds``."""
    n = leg_nodes(ds, leg)
    pos = np.asarray(ds["shape_position"].values[:, leg, :n, :], dtype=np.float64)
    ten = np.asarray(ds["shape_tension"].values[:, leg, :n], dtype=np.float64)
    m = pos.shape[0]
    names = ["Time"] + [f"Node{i}p{c}" for i in range(n) for c in "xyz"]
    names += [f"Seg{j}Ten" for j in range(1, n)]
    units = ["(s)"] + ["(m)"] * (3 * n) + ["(N)"] * max(n - 1, 0)
    values = np.column_stack([np.asarray(ds["shape_time"].values, dtype=np.float64),
                              pos.reshape(m, 3 * n),
                              segment_tensions(ten).reshape(m, max(n - 1, 0))])
    return Table(tuple(names), tuple(units), values)


def system_table(ds: Any) -> Table:
    """The system ``.out`` channels of result ``ds``: fairlead and anchor tensions."""
    ten = np.asarray(ds["tension"].values, dtype=np.float64)  # (time, leg, end)
    legs = range(1, ds.sizes["leg"] + 1)
    names = ["Time", *(f"FairTen{i}" for i in legs), *(f"AnchTen{i}" for i in legs)]
    units = ["(s)"] + ["(N)"] * (len(names) - 1)
    values = np.column_stack([np.asarray(ds["time"].values, dtype=np.float64),
                              ten[:, :, 1], ten[:, :, 0]])
    return Table(tuple(names), tuple(units), values)


def _fmt(v: float) -> str:
    return f"{v:.11E}" if np.isfinite(v) else ("NaN" if np.isnan(v) else
                                               ("Inf" if v > 0 else "-Inf"))


def format_table(table: Table) -> str:
    """The text of a MoorDyn-style file: names row, units row, data rows."""
    widths = [max(len(n), NUMBER_WIDTH) for n in table.names]

    def row(cells: Sequence[str]) -> str:
        return " ".join(c.rjust(w) for c, w in zip(cells, widths, strict=True)) + "\n"

    out = [row(table.names), row(table.units)]
    out += [row([_fmt(float(v)) for v in r]) for r in table.values]
    return "".join(out)


def line_file_name(prefix: str, number: int) -> str:
    """``<prefix>_Line<number>.out`` (``number`` from 1)."""
    return f"{prefix}_Line{number}.out"


def write_moordyn(source: Any, directory: str | Path, *,
                  prefix: str | None = None) -> MoorDynExport:
    """Write the MoorDyn-style text outputs of a result into ``directory`` (created if missing).

    Parameters
    ----------
    source : path or xarray.Dataset
        A result file of ``tetherdyn run``, or the Dataset opened from it
        (:func:`tetherdyn.io.netcdf.open_result`).
    directory : path
        Output folder; existing files of the same names are replaced.
    prefix : str, optional
        Stem of the file names (default: the result file's stem, else the case name).

    Returns
    -------
    MoorDynExport
        The system file, the line files (line N at index N - 1) and the line names.

    Raises
    ------
    ResultContentError
        ``source`` is not a tetherdyn result, or lacks the tensions or the line shapes.
    """
    ds = as_dataset(source)
    require(ds, REQUIRED, "the MoorDyn-style export")
    stem = prefix if prefix is not None else default_prefix(source)
    texts = [format_table(line_table(ds, i)) for i in range(ds.sizes["leg"])]
    system_text = format_table(system_table(ds))
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    lines = tuple(write_text(out / line_file_name(stem, i + 1), text)
                  for i, text in enumerate(texts))
    system = write_text(out / f"{stem}.out", system_text)
    return MoorDynExport(system, lines, tuple(str(x) for x in ds["leg"].values))
