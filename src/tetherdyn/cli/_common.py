"""Helpers shared by the command modules: loading a case given as a path or example name.

Like the command modules, this one imports the case machinery (pydantic, pint, the physics) in
the functions that use it, so that ``tetherdyn --help`` loads none of it.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

if TYPE_CHECKING:  # pragma: no cover
    from tetherdyn.model.case import Case
    from tetherdyn.model.units import Dimension

#: Exit code for invalid input (case file, options).
EXIT_INPUT = 2

CASE_HELP = "Case file (YAML), or the name of a bundled example (see `tetherdyn example list`)."

#: ``--scheduler`` of the commands that run on Dask (``sweep``, ``calibrate``).
SchedulerOption = Annotated[str | None, typer.Option(
    "--scheduler", help="Address of a running Dask scheduler (tcp://host:port); default "
                        "a local cluster.")]
#: ``--workers`` of the commands that run on Dask (``sweep``, ``calibrate``).
WorkersOption = Annotated[int | None, typer.Option(
    "--workers", help="Worker processes of the local cluster (default: one per core).")]


def load(case: str) -> Case:
    """Load ``case`` (a path, or a bundled example's name); errors raise ``CaseError``."""
    from tetherdyn.io.case import load_case, resolve_case_path

    return load_case(resolve_case_path(case))


#: Characters of an option value a message shows (a longer one is cut, with its length).
SHOWN_CHARACTERS = 60


def shown_value(text: str) -> str:
    """``text`` quoted as a message shows it: whole up to :data:`SHOWN_CHARACTERS`, else its
    start and its length."""
    if len(text) <= SHOWN_CHARACTERS:
        return repr(text)
    return f"{text[:SHOWN_CHARACTERS - 20]!r}... ({len(text)} characters)"


def quantity_option(text: str, dim: Dimension, system: str, option: str) -> float:
    """Read an option value like ``130`` or ``"2 min"`` as a quantity in SI.

    The value is read as a case file's is (:func:`tetherdyn.model.units.to_si`): a decimal
    number in ASCII digits, then an optional unit; a bare number is in the unit system
    ``system``. Nothing else is read as a number (``float()`` would take ``"1_000"``,
    ``"１０"`` or ``"٣"``).

    Raises
    ------
    CaseError
        For any value that is not such a quantity, finite, of dimension ``dim``: the message
        names the option, the value and what is allowed (never another exception).
    """
    from pydantic_core import PydanticCustomError

    from tetherdyn.io.errors import CaseError
    from tetherdyn.model.units import to_si

    try:
        return to_si(text, dim, system)
    except PydanticCustomError as exc:
        reason = exc.message()
    except (ValueError, TypeError, ArithmeticError, RecursionError) as exc:
        # not reached by the grammar's own checks; a message rather than a traceback
        reason = f"cannot read a {dim.name}: {type(exc).__name__}: {exc}"
    if dim.examples not in reason:
        reason += f" (give a {dim.name}: a number with an optional unit, e.g. {dim.examples})"
    raise CaseError([f"{option}: {shown_value(str(text))}: {reason}"])


def echo_err(text: str) -> None:
    """Write a line to stderr."""
    typer.echo(text, err=True)


def ensure_parent(path: Path) -> Path:
    """Create the parent folder of an output file."""
    path.parent.mkdir(parents=True, exist_ok=True)
    return path
