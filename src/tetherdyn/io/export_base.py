"""What the exporters of a result share: the result they read and the files they write.

An export reads a result written by ``tetherdyn run`` (a NetCDF file, opened with
:func:`tetherdyn.io.netcdf.open_result`, or the xarray Dataset opened from it) and writes text
files for other programs (:mod:`tetherdyn.io.vtk`, :mod:`tetherdyn.io.moordyn_text`).

* :func:`as_dataset` takes either and checks that it is a tetherdyn result;
  :func:`require` checks that it holds the variables an export reads. Both raise
  :class:`ResultContentError`, naming what is missing.
* :func:`leg_nodes` gives the output points of one line, padding (NaN past
  ``leg_node_count``) removed.
* :func:`write_text` writes a file under a temporary name beside it and renames it when
  complete, so an interrupted export leaves no truncated file.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import numpy as np

from tetherdyn.errors import TetherdynError

__all__ = ["ResultContentError", "as_dataset", "check_finite", "default_prefix",
           "is_tetherdyn_result", "leg_nodes", "require", "write_text"]


class ResultContentError(TetherdynError, ValueError):
    """The data given is not a tetherdyn result, or lacks what an export needs."""


def is_tetherdyn_result(ds: Any) -> bool:
    """``ds`` carries the global attributes every tetherdyn result has."""
    attrs = getattr(ds, "attrs", {})
    return "tetherdyn_version" in attrs or str(attrs.get("source", "")).startswith("tetherdyn")


def as_dataset(source: Any) -> Any:
    """The result Dataset of ``source``: a path of a result file, or a Dataset.

    Raises
    ------
    ResultContentError
        ``source`` is a Dataset (or file) without the attributes of a tetherdyn result.
    """
    if isinstance(source, str | os.PathLike):
        from tetherdyn.io.netcdf import open_result

        ds = open_result(Path(source))
        label = f"{os.fspath(source)}: "
    else:
        ds, label = source, ""
    if not is_tetherdyn_result(ds):
        raise ResultContentError(f"{label}not a tetherdyn result (no tetherdyn_version "
                                 "attribute)")
    return ds


def require(ds: Any, names: Iterable[str], purpose: str) -> None:
    """A :class:`ResultContentError` listing the variables of ``names`` that ``ds`` lacks.

    ``purpose`` says what needs them (``"the VTK export"``), for the message.
    """
    missing = [n for n in names if n not in ds.variables]
    if missing:
        raise ResultContentError(f"the result has no {', '.join(missing)}: {purpose} needs "
                                 f"{'it' if len(missing) == 1 else 'them'}")


def default_prefix(source: Any) -> str:
    """Stem of the exported file names: the result file's stem, else the case name."""
    if isinstance(source, str | os.PathLike):
        return Path(source).stem
    name = str(getattr(source, "attrs", {}).get("case_name", "") or "")
    from tetherdyn.io.outputs import default_output_name

    return default_output_name(name, suffix="")


def leg_nodes(ds: Any, leg: int) -> int:
    """Number of output points of line ``leg`` (index along ``leg``) [-]."""
    if "leg_node_count" in ds.variables:
        return int(ds["leg_node_count"].values[leg])
    return int(ds.sizes.get("node", 0))


def check_finite(values: np.ndarray, what: str) -> None:
    """A :class:`ResultContentError` naming ``what`` if ``values`` holds NaN or infinity."""
    if not np.all(np.isfinite(values)):
        raise ResultContentError(f"{what} is not finite (NaN or infinity)")


def write_text(path: Path, text: str) -> Path:
    """Write ``text`` to ``path`` (UTF-8, ``\\n`` line ends) through a temporary file."""
    part = path.with_name(f".{path.name}.{os.getpid()}.partial")
    try:
        with part.open("w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        os.replace(part, path)
    finally:
        part.unlink(missing_ok=True)
    return path
