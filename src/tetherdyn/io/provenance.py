"""Where a result file comes from: the command and the date (CF ``history``), the versions of
what computed it (``dependency_versions``).

``history`` has one line per program that wrote the file, oldest first, as the CF conventions
ask (section 2.6.2): ``2026-12-25T05:30:09Z: tetherdyn run case.yaml -o out.nc``; a resumed run
appends its own line. The command is the one :func:`tetherdyn.cli.main.main` was given
(:func:`command_scope`), else the process's (``sys.argv``: a Python script that calls
``tetherdyn.run``). The date is the current UTC time to the second, or, when the environment
variable ``SOURCE_DATE_EPOCH`` is set (the reproducible-builds convention: seconds since
1970-01-01 UTC), that time, so that the same run can give a byte-identical file; a value that
is not a whole number of seconds is an input error (:func:`source_date`), which ``tetherdyn
run`` reports before the run starts.

``dependency_versions`` (JSON) gives the versions of Python and of the packages and C
libraries whose code computes or writes the numbers (:data:`DEPENDENCIES`): a result is
reproduced bit for bit with the same versions.
"""

from __future__ import annotations

import contextlib
import json
import os
import shlex
import sys
from collections.abc import Iterator, Sequence
from contextvars import ContextVar
from datetime import UTC, datetime

__all__ = ["DEPENDENCIES", "command_line", "command_scope", "dependency_versions",
           "history_line", "provenance_attributes", "source_date"]

#: Distributions whose versions a result records (their import names may differ).
DEPENDENCIES = ("numpy", "numba", "llvmlite", "scipy", "xarray", "netCDF4", "pydantic", "pint",
                "PyYAML")

#: The command line of the running ``tetherdyn`` command (``None``: not run from the CLI).
_COMMAND: ContextVar[tuple[str, ...] | None] = ContextVar("tetherdyn_command", default=None)


@contextlib.contextmanager
def command_scope(argv: Sequence[str]) -> Iterator[None]:
    """Record ``tetherdyn ARGV...`` as the command of the results written in this scope."""
    token = _COMMAND.set(("tetherdyn", *argv))
    try:
        yield
    finally:
        _COMMAND.reset(token)


def command_line() -> str:
    """The command that is writing results, quoted as a shell would take it."""
    argv = _COMMAND.get()
    if argv is None:
        prog = os.path.basename(sys.argv[0]) if sys.argv and sys.argv[0] else "python"
        argv = (prog, *sys.argv[1:])
    return shlex.join(argv)


def source_date() -> datetime | None:
    """The UTC time ``SOURCE_DATE_EPOCH`` gives, ``None`` if it is not set (or empty).

    Raises
    ------
    CaseError
        Its value is not a whole number of seconds since 1970-01-01 UTC that the system can
        date (the message names the variable and the value): an input error, exit code 2 of
        ``tetherdyn run``, which checks it before the run starts.
    """
    from tetherdyn.io.errors import CaseError

    raw = os.environ.get("SOURCE_DATE_EPOCH", "")
    epoch = raw.strip()
    if not epoch:
        return None
    try:
        return datetime.fromtimestamp(int(epoch), tz=UTC)
    except (ValueError, OverflowError, OSError):
        raise CaseError([f"the environment variable SOURCE_DATE_EPOCH: {raw!r}: expected a "
                         "whole number of seconds since 1970-01-01 UTC (the date of the "
                         "result's history), or unset it"]) from None


def _now() -> datetime:
    """The UTC time of the history line: ``SOURCE_DATE_EPOCH`` if set, else now."""
    when = source_date()
    return when if when is not None else datetime.now(tz=UTC)


def history_line(command: str | None = None) -> str:
    """``<UTC date and time>: <command>``, one line of the ``history`` attribute."""
    when = _now().strftime("%Y-%m-%dT%H:%M:%SZ")
    text = command if command is not None else command_line()
    return f"{when}: {' '.join(text.splitlines())}"


def dependency_versions() -> dict[str, str]:
    """``{"python": "3.11.7", "numpy": "2.1.3", ..., "netcdf-c": ..., "hdf5": ...}``; a package
    that is not installed is left out."""
    from importlib.metadata import PackageNotFoundError, version

    out = {"python": sys.version.split()[0]}
    for name in DEPENDENCIES:
        with contextlib.suppress(PackageNotFoundError):
            out[name] = version(name)
    with contextlib.suppress(ImportError):
        import netCDF4

        out["netcdf-c"] = str(netCDF4.__netcdf4libversion__)
        out["hdf5"] = str(netCDF4.__hdf5libversion__)
    return out


def provenance_attributes() -> dict[str, str]:
    """The global attributes ``history`` and ``dependency_versions`` (JSON) of a new result."""
    return {"history": history_line(),
            "dependency_versions": json.dumps(dependency_versions(), sort_keys=True)}
