"""``tetherdyn export out.nc --vtk DIR --moordyn DIR``: a result in other programs' formats.

``--vtk DIR`` writes one VTK PolyData file per line-shape snapshot and a ``.pvd`` collection
for ParaView (:mod:`tetherdyn.io.vtk`); ``--moordyn DIR`` writes MoorDyn-style text outputs,
one file per line and the system file of fairlead tensions (:mod:`tetherdyn.io.moordyn_text`).
Either or both; the file names start with ``--prefix`` (default: the result file's stem).

A result that is missing, unreadable or not written by tetherdyn, and a folder that cannot be
created or written, are input errors (exit code 2) naming the path, checked before any file
is written; an interrupted result is exported as far as it goes (with a warning).
"""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from tetherdyn.cli._common import echo_err

if TYPE_CHECKING:  # pragma: no cover
    from tetherdyn.io.errors import CaseError


def _error(message: str) -> CaseError:
    from tetherdyn.io.errors import CaseError

    return CaseError([message])


#: First bytes of a NetCDF file: HDF5 (NetCDF-4), classic and 64-bit (CDF1, CDF2, CDF5).
NETCDF_SIGNATURES = (b"\x89HDF\r\n\x1a\n", b"CDF\x01", b"CDF\x02", b"CDF\x05")


def _is_netcdf(path: Path) -> bool:
    """``path`` starts with the signature of a NetCDF (or HDF5) file."""
    try:
        with path.open("rb") as f:
            head = f.read(8)
    except OSError:
        return False
    return head.startswith(NETCDF_SIGNATURES)


def open_checked(result: Path) -> Any:
    """The Dataset of result file ``result``; warnings on stderr, errors as ``CaseError``."""
    from tetherdyn.io.export_base import is_tetherdyn_result
    from tetherdyn.io.netcdf import InterruptedResultWarning, open_result

    if not result.is_file():
        raise _error(f"{result}: file not found")
    if not _is_netcdf(result):
        raise _error(f"{result}: not a NetCDF file: give a result file written by "
                     "`tetherdyn run`")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", InterruptedResultWarning)
        try:
            ds = open_result(result)
        except (OSError, ValueError, KeyError) as exc:
            raise _error(f"{result}: not a readable result file: {exc}") from None
    if not is_tetherdyn_result(ds):
        raise _error(f"{result}: not a tetherdyn result file (no tetherdyn_version "
                     "attribute): give a file written by `tetherdyn run`")
    for w in caught:
        echo_err(f"warning: {w.message}")
    return ds


def check_folder(folder: Path, option: str, names: list[str], result: Path) -> Path:
    """Create ``folder``, check that files can be written in it and that none of ``names`` in
    it is the result file; errors name ``option`` (``CaseError``)."""
    from tetherdyn.io.outputs import check_writable, prepare_folder, same_file

    prepare_folder(folder / names[0], option)
    check_writable(folder / names[0], option)
    for name in names:
        if same_file(folder / name, result):
            raise _error(f"{option}: {folder / name}: is the result file; exports never "
                         "replace it: choose another folder or --prefix")
    return folder


def _check_prefix(prefix: str) -> str:
    if not prefix or prefix in {".", ".."} or any(c in prefix for c in "/\\\0"):
        raise _error(f"--prefix: {prefix!r}: give a plain file name stem (no folder part)")
    return prefix


def _write(ds: Any, folder: Path, option: str, prefix: str, result: Path) -> list[str]:
    """Write one export (``--vtk`` or ``--moordyn``) of ``ds`` (read from ``result``); what
    was written, a line each."""
    from tetherdyn.io.export_base import ResultContentError
    from tetherdyn.io.moordyn_text import write_moordyn
    from tetherdyn.io.vtk import write_vtk

    try:
        if option == "--vtk":
            v = write_vtk(ds, folder, prefix=prefix)
            span = f", t = {v.times[0]:g} to {v.times[-1]:g} s" if v.times else ""
            return [f"wrote {v.pvd} ({len(v.frames)} .vtp files beside it{span})"]
        m = write_moordyn(ds, folder, prefix=prefix)
        return ([f"wrote {p} (line {leg})" for p, leg in zip(m.lines, m.legs, strict=True)]
                + [f"wrote {m.system} (fairlead and anchor tensions)"])
    except ResultContentError as exc:
        raise _error(f"{option}: {result}: {exc}") from None
    except OSError as exc:
        raise _error(f"{option}: {exc.filename or folder}: cannot write: "
                     f"{exc.strerror or exc}") from None


def export(
    result: Annotated[Path, typer.Argument(help="Result file (NetCDF) of `tetherdyn run`.")],
    vtk_dir: Annotated[Path | None, typer.Option(
        "--vtk", help="Folder for the VTK files: a .vtp per line-shape snapshot and a .pvd "
                      "series (ParaView).")] = None,
    moordyn_dir: Annotated[Path | None, typer.Option(
        "--moordyn", help="Folder for the MoorDyn-style text outputs: <prefix>_Line<N>.out "
                          "per line and <prefix>.out with the fairlead tensions.")] = None,
    prefix: Annotated[str | None, typer.Option(
        "--prefix", help="Stem of the file names (default: the result file's stem).")] = None,
) -> None:
    """Write RESULT for other programs: VTK files for ParaView, MoorDyn-style text outputs."""
    from tetherdyn.io import moordyn_text, vtk
    from tetherdyn.io.export_base import ResultContentError, require

    if vtk_dir is None and moordyn_dir is None:
        raise _error("give --vtk DIR, --moordyn DIR or both")
    stem = _check_prefix(prefix if prefix is not None else result.stem)
    ds = open_checked(result)
    asked: list[tuple[Path, str, list[str], tuple[str, ...]]] = []
    if vtk_dir is not None:
        pvd, frames = vtk.vtk_file_names(stem, ds.sizes.get("shape_time", 0))
        asked.append((vtk_dir, "--vtk", [pvd, *frames], vtk.REQUIRED))
    if moordyn_dir is not None:
        names = [f"{stem}.out"] + [moordyn_text.line_file_name(stem, i + 1)
                                   for i in range(ds.sizes.get("leg", 0))]
        asked.append((moordyn_dir, "--moordyn", names, moordyn_text.REQUIRED))
    for folder, option, names, required in asked:  # every check before any file is written
        try:
            require(ds, required, f"{option} export")
        except ResultContentError as exc:
            raise _error(f"{option}: {result}: {exc}") from None
        check_folder(folder, option, names, result)
    for folder, option, _, _ in asked:
        for line in _write(ds, folder, option, stem, result):
            typer.echo(line)


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("export")(export)
