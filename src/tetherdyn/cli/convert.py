"""``tetherdyn convert SRC -o DST [--force]``: MoorDyn input files to case files and back.

The direction follows the files: a MoorDyn input file (v1 or v2, recognised by its ``---
LINE TYPES ---`` header, :func:`tetherdyn.io.moordyn_deck.is_moordyn_deck`) becomes a YAML case
file (``-o`` ending ``.yaml`` or ``.yml``); a case file, or a bundled example's name, becomes a
MoorDyn v2 input file of its lines (``-o`` any other name; a table or polynomial tension-strain
law goes to an EA curve file ``<DST stem>_<line type>_EA.dat`` beside it). The mapping is
:mod:`tetherdyn.io.moordyn_case`; what has no equivalent on the other side is printed by name,
one line each (``not supported: BA (internal damping) of line type chain: ...``), and written
as comments at the top of a converted case file.

The case is validated before anything is written, so a converted file always loads. An
existing output is replaced only with ``--force``; the input never. Exit codes: 0 converted,
2 invalid input (a malformed deck, with its file and line; a case the schema refuses; an output
that exists or has the wrong kind of name).
"""

from __future__ import annotations

import textwrap
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from tetherdyn.cli._common import echo_err

if TYPE_CHECKING:  # pragma: no cover
    from tetherdyn.io.moordyn_case import Finding

YAML_SUFFIXES = (".yaml", ".yml")


def _dump(data: dict[str, Any]) -> str:
    """YAML of a case mapping, short lists of numbers (positions) on one line."""
    import yaml

    class Dumper(yaml.SafeDumper):
        """Short lists of numbers on one line."""

    def represent_list(dumper: yaml.SafeDumper, items: list) -> yaml.Node:
        flow = len(items) <= 4 and all(isinstance(x, int | float) for x in items)
        return dumper.represent_sequence("tag:yaml.org,2002:seq", items, flow_style=flow)

    Dumper.add_representer(list, represent_list)
    return yaml.dump(data, Dumper=Dumper, sort_keys=False, allow_unicode=True, width=100)


def _report(source: Path | str, summary: str, findings: tuple[Finding, ...]) -> None:
    echo_err(f"{source}: {summary}")
    for f in findings:
        echo_err(f"  {f}")


def _check_output(dst: Path, src: Path | None, force: bool) -> None:
    from tetherdyn.io.outputs import check_output, prepare_folder

    inputs = [("the input file", src)] if src is not None else []
    check_output(dst, option="-o", overwrite=force, hint="--force", inputs=inputs)
    prepare_folder(dst, "-o")


def deck_to_yaml(src: Path, dst: Path, force: bool) -> None:
    """Convert the MoorDyn input file ``src`` into the case file ``dst``."""
    from tetherdyn.io.case import validate_case
    from tetherdyn.io.errors import CaseError
    from tetherdyn.io.moordyn_case import deck_to_case
    from tetherdyn.io.moordyn_deck import read_deck

    if dst.suffix.lower() not in YAML_SUFFIXES:
        raise CaseError([f"-o: {dst}: a MoorDyn input file converts to a case file: give a "
                         "name ending .yaml or .yml"])
    conv = deck_to_case(read_deck(src), base_dir=src.resolve().parent)
    validate_case(conv.data, base_dir=src.resolve().parent, source=str(src))
    _check_output(dst, src, force)
    head = [f"# Converted by `tetherdyn convert` from the MoorDyn v{conv.deck.version} input "
            f"file {src.name}.",
            "# SI units. What the deck holds that this case does not (also printed by the "
            "command):" if conv.findings else "# Everything in the deck has an equivalent here."]
    for f in conv.findings:
        head += textwrap.wrap(str(f), width=98, initial_indent="#   ",
                              subsequent_indent="#     ")
    dst.write_text("\n".join(head) + "\n" + _dump(conv.data), encoding="utf-8")
    _report(src, conv.summary(), conv.findings)
    typer.echo(f"wrote {dst}")


def case_to_dat(src: str, dst: Path, force: bool) -> None:
    """Write the lines of the case ``src`` (a file or a bundled example) as the deck ``dst``."""
    from tetherdyn.cli._common import load
    from tetherdyn.io.errors import CaseError
    from tetherdyn.io.moordyn_writer import case_to_deck

    if dst.suffix.lower() in YAML_SUFFIXES:
        raise CaseError([f"-o: {dst}: a case file converts to a MoorDyn input file: give a "
                         "name that does not end .yaml or .yml (e.g. .dat or .txt)"])
    case = load(src)
    if not case.lines:
        raise CaseError(["lines: []: the case has no lines to write"],
                        source=None if case.source is None else str(case.source))
    out = case_to_deck(case, curve_name=lambda t: f"{dst.stem}_{t}_EA.dat")
    files = [(dst, out.text())] + [(dst.parent / n, text) for n, text in out.curves.items()]
    for path, _ in files:
        _check_output(path, case.source, force)
    for path, text in files:
        path.write_text(text, encoding="utf-8")
    _report(case.source or src, out.summary(), out.findings)
    for path, _ in files:
        typer.echo(f"wrote {path}")


def convert(
    src: Annotated[str, typer.Argument(
        help="A MoorDyn input file (v1 or v2), or a case file (YAML) or bundled example.")],
    output: Annotated[Path, typer.Option(
        "--output", "-o", help="The file to write: a case file (.yaml) from a MoorDyn input "
                               "file, a MoorDyn v2 input file (.dat, .txt) from a case.")],
    force: Annotated[bool, typer.Option("--force", help="Replace existing output files.")]
    = False,
) -> None:
    """Convert a MoorDyn input file (v1 or v2) into a case file, or a case's lines into a
    MoorDyn v2 input file."""
    from tetherdyn.io.moordyn_deck import is_moordyn_deck

    path = Path(src)
    if is_moordyn_deck(path):
        deck_to_yaml(path, output, force)
    else:
        case_to_dat(src, output, force)


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("convert")(convert)
