"""Helpers shared by the command modules: loading a case given as a path or example name.

Like the command modules, this one imports the case machinery (pydantic, pint, the physics) in
the functions that use it, so that ``tetherdyn --help`` loads none of it.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import typer

if TYPE_CHECKING:  # pragma: no cover
    from tetherdyn.model.case import Case
    from tetherdyn.model.units import Dimension

#: Exit code for invalid input (case file, options).
EXIT_INPUT = 2

CASE_HELP = "Case file (YAML), or the name of a bundled example (see `tetherdyn example list`)."


def load(case: str) -> Case:
    """Load ``case`` (a path, or a bundled example's name); errors raise ``CaseError``."""
    from tetherdyn.io.case import load_case, resolve_case_path

    return load_case(resolve_case_path(case))


def quantity_option(text: str, dim: Dimension, system: str, option: str) -> float:
    """Read an option value like ``130`` or ``"2 min"`` as a quantity in SI."""
    from pydantic_core import PydanticCustomError

    from tetherdyn.io.errors import CaseError
    from tetherdyn.model.units import to_si

    try:
        value: float | str = float(text)
    except ValueError:
        value = text
    try:
        return to_si(value, dim, system)
    except PydanticCustomError as exc:
        raise CaseError([f"{option}: {text!r}: {exc.message()}"]) from None


def echo_err(text: str) -> None:
    """Write a line to stderr."""
    typer.echo(text, err=True)


def ensure_parent(path: Path) -> Path:
    """Create the parent folder of an output file."""
    path.parent.mkdir(parents=True, exist_ok=True)
    return path
