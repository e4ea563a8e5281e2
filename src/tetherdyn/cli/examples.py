"""``tetherdyn example list`` / ``tetherdyn example NAME DIR``: the bundled example cases."""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Annotated

import typer


def _describe(name: str) -> str:
    from tetherdyn.io.case import example_path, read_case_data

    data = read_case_data(example_path(name))
    text = data.get("description", "") if isinstance(data, dict) else ""
    return " ".join(str(text).split())[:90]


def example(
    name: Annotated[str, typer.Argument(help="'list', an example's name, or 'all'.")] = "list",
    directory: Annotated[Path | None, typer.Argument(help="Folder to write the case into.")]
    = None,
    force: Annotated[bool, typer.Option("--force", "-f", help="Overwrite existing files.")]
    = False,
) -> None:
    """List the bundled example cases, or copy one (or all) into DIRECTORY."""
    from tetherdyn.io.case import example_names, example_path, read_case_data

    if name == "list":
        for n in example_names():
            typer.echo(f"{n:34s} {_describe(n)}")
        return
    if directory is None:
        raise typer.BadParameter("give the folder to write the example into", param_hint="DIR")
    names = example_names() if name == "all" else [name]
    directory.mkdir(parents=True, exist_ok=True)
    for n in names:
        src = example_path(n)
        files = [src]
        data = read_case_data(src)
        waves = data.get("environment", {}).get("waves", {}) if isinstance(data, dict) else {}
        if isinstance(waves, dict) and waves.get("kind") == "record":
            files.append(src.parent / str(waves.get("file")))  # the record travels with its case
        for f in files:
            dst = directory / f.name
            if dst.exists() and not force:
                raise typer.BadParameter(f"{dst} exists (use --force to overwrite)")
            shutil.copyfile(f, dst)
            typer.echo(f"wrote {dst}")


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("example")(example)
