"""CSV export of a result's time series: one column per variable component, units in the header.

The header row names each column ``name (units)`` for scalar series (``heave (m)``) and
``name[label,...] (units)`` for the components of array series
(``tension[tether,terminal] (N)``, ``position[z] (m)``); the first column is ``time (s)``.
Only variables along ``time`` are exported (line shapes and events stay in the NetCDF file).
Numbers are written with 12 significant digits, comma-separated. The file is written under a
temporary name beside it and renamed when complete, so an interrupted export leaves no
truncated table.
"""

from __future__ import annotations

import itertools
import os
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["column_names", "series_columns", "to_csv"]


def series_columns(ds: Any) -> list[tuple[str, np.ndarray]]:
    """``[(header, values (n,))]`` of every time series of ``ds``, ``time`` first."""
    # seconds from the start of the run (the NetCDF's CF units add a placeholder date)
    cols: list[tuple[str, np.ndarray]] = [("time (s)",
                                           np.asarray(ds["time"].values, dtype=np.float64))]
    for name, var in ds.data_vars.items():
        if not var.dims or var.dims[0] != "time":
            continue
        units = var.attrs.get("units", "")
        values = np.asarray(var.values)
        if var.ndim == 1:
            cols.append((f"{name} ({units})", values))
            continue
        labels = [[str(x) for x in (ds[d].values if d in ds.coords else range(ds.sizes[d]))]
                  for d in var.dims[1:]]
        for idx in itertools.product(*(range(len(lab)) for lab in labels)):
            lab = ",".join(labels[k][i] for k, i in enumerate(idx))
            key: tuple[Any, ...] = (slice(None), *idx)
            cols.append((f"{name}[{lab}] ({units})", values[key]))
    return cols


def column_names(ds: Any) -> list[str]:
    """Header of :func:`to_csv` for ``ds``."""
    return [h for h, _ in series_columns(ds)]


def _fmt(v: Any) -> str:
    if isinstance(v, np.integer | int):
        return str(int(v))
    return f"{float(v):.12g}"


def to_csv(ds: Any, path: str | Path, *, overwrite: bool = True) -> Path:
    """Write the time series of a result Dataset to ``path`` (CSV with a header row).

    ``overwrite=False``: ``FileExistsError`` if ``path`` exists (``tetherdyn run --csv``
    without ``--force``).
    """
    p = Path(path)
    if not overwrite and (p.exists() or p.is_symlink()):
        raise FileExistsError(f"{p}: the file exists")
    cols = series_columns(ds)
    names = [h for h, _ in cols]
    arrays = [a for _, a in cols]
    part = p.with_name(f".{p.name}.{os.getpid()}.partial")
    try:
        with part.open("w", encoding="utf-8", newline="\n") as f:
            f.write(",".join(f'"{h}"' if "," in h else h for h in names) + "\n")
            for i in range(len(arrays[0])):
                f.write(",".join(_fmt(a[i]) for a in arrays) + "\n")
        os.replace(part, p)
    finally:
        part.unlink(missing_ok=True)
    return p
