"""``tetherdyn schema [-o FILE]``: the JSON Schema of case files."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from tetherdyn.cli._common import ensure_parent


def schema(
    output: Annotated[Path | None, typer.Option("--output", "-o",
                                                help="Write to FILE instead of stdout.")] = None,
) -> None:
    """Print the JSON Schema of case files (for editors and validators)."""
    from tetherdyn.io.schema import case_json_schema

    text = json.dumps(case_json_schema(), indent=2) + "\n"
    if output is None:
        typer.echo(text, nl=False)
    else:
        ensure_parent(output).write_text(text, encoding="utf-8")
        typer.echo(f"wrote {output}", err=True)


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("schema")(schema)
