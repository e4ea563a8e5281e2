"""``tetherdyn check CASE``: validate a case and print it resolved in SI."""

from __future__ import annotations

from functools import cache
from typing import Annotated, Any

import typer

from tetherdyn.cli._common import CASE_HELP, echo_err, load

HEADER = ("# Resolved case in SI (m, kg, s, N; angles in rad, frequencies in Hz); the unit of\n"
          "# each quantity is in its key, defaults filled in.\n")


@cache
def _dumper() -> Any:
    """A YAML dumper that writes short lists of numbers (vectors, table rows) on one line."""
    import yaml

    class Dumper(yaml.SafeDumper):
        """Short lists of numbers (vectors, table rows) on one line."""

    def represent_list(dumper: yaml.SafeDumper, data: list) -> yaml.Node:
        flow = all(isinstance(x, int | float | str | bool) or x is None for x in data)
        return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)

    Dumper.add_representer(list, represent_list)
    return Dumper


def check(
    case: Annotated[str, typer.Argument(help=CASE_HELP)],
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="Print nothing on success.")] = False,
) -> None:
    """Validate CASE (schema, units, ranges, wave model) and print it resolved in SI."""
    import yaml

    from tetherdyn.io.case import build_environment

    c = load(case)
    build_environment(c)  # the physics checks its own inputs (e.g. breaking waves)
    if quiet:
        return
    name = c.name or (c.source.stem if c.source else "case")
    typer.echo(f"# tetherdyn check: {name}: OK\n" + HEADER
               + yaml.dump(c.resolved_with_units(), Dumper=_dumper(), sort_keys=False,
                           allow_unicode=True, width=100),
               nl=False)
    echo_err(f"{c.source}: OK")


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("check")(check)
