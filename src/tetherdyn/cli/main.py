"""The ``tetherdyn`` command line (entry point ``tetherdyn.cli.main:main``).

One module per command (group) in :mod:`tetherdyn.cli`, each with a ``register(app)`` function;
to add a command (``run``, ``statics``, ``plot``, ``sweep``), write ``cli/<name>.py`` with its
function and ``register``, and add it to :data:`COMMANDS` with the first paragraph of its
docstring (a test checks that the two agree). Input errors
(:class:`tetherdyn.errors.InputError`, including :class:`~tetherdyn.io.errors.CaseError`) are
printed to stderr without a traceback and give exit code 2. SIGINT (Ctrl-C) and SIGTERM stop
any command with a message and exit code 128 + the signal's number (130, 143), never a
traceback (:mod:`tetherdyn.io.signals`; ``tetherdyn run`` closes its file first).

Start-up is kept short: a command's module is imported only when that command runs (or its
``--help`` is asked for), and the command modules import NumPy, pydantic, Numba and the physics
inside their functions, so ``tetherdyn --help`` and ``tetherdyn --version`` load none of them.
"""

from __future__ import annotations

import importlib
from collections.abc import Sequence
from typing import Annotated, Any

import typer
from typer.core import TyperGroup

from tetherdyn.cli._common import EXIT_INPUT, echo_err
from tetherdyn.errors import InputError

#: Command name -> (its module in :mod:`tetherdyn.cli`, the first paragraph of its docstring,
#: which ``tetherdyn --help`` shortens into the command list); order = order in ``--help``.
COMMANDS: dict[str, tuple[str, str]] = {
    "check": ("check", "Validate CASE (schema, units, ranges, wave model) and print it resolved "
                       "in SI."),
    "statics": ("statics", "Static equilibrium of each line: end forces, touchdown, shape (buoy "
                           "held at its initial position)."),
    "run": ("run", "Run CASE, a buoy on its mooring or lines alone, writing results as it "
                   "goes."),
    "sweep": ("sweep", "Run CASE for every combination of varied values on Dask, stacked into "
                       "one file."),
    "calibrate": ("calibrate", "Fit coefficients of CASE to a measured record by least "
                               "squares, its runs on Dask."),
    "plot": ("plot", "Write time histories, line-shape snapshots and response spectra of RESULT "
                     "(PNG)."),
    "export": ("export", "Write RESULT for other programs: VTK files for ParaView, MoorDyn-style "
                         "text outputs."),
    "waves": ("waves", "Elevation, fluid velocity and acceleration at a point, and the "
                       "elevation spectrum."),
    "convert": ("convert", "Convert a MoorDyn input file (v1 or v2) into a case file, or a "
                           "case's lines into a MoorDyn v2 input file."),
    "schema": ("schema", "Print the JSON Schema of case files (for editors and validators)."),
    "example": ("examples", "List the bundled example cases, or copy one (or all) into "
                            "DIRECTORY."),
}


def load_command(name: str) -> typer.core.TyperCommand:
    """The click command ``name``, built by importing its module and calling ``register``."""
    module, _ = COMMANDS[name]
    sub = typer.Typer(add_completion=False, pretty_exceptions_enable=False,
                      rich_markup_mode=None)
    importlib.import_module(f"tetherdyn.cli.{module}").register(sub)
    cmd = typer.main.get_command(sub)
    assert isinstance(cmd, typer.core.TyperCommand)
    return cmd


class _Listed(typer.core.TyperCommand):
    """A command's place in ``tetherdyn --help`` before its module is imported."""

    def __init__(self, name: str) -> None:
        super().__init__(name=name, help=COMMANDS[name][1], callback=None)


class _LazyGroup(TyperGroup):
    """The top-level group: each command is imported when it is looked up to run."""

    def __init__(self, **attrs: Any) -> None:
        super().__init__(**attrs)
        for name in COMMANDS:
            self.commands.setdefault(name, _Listed(name))
        self._listing = False

    def get_command(self, ctx: Any, cmd_name: str) -> Any:
        cmd = self.commands.get(cmd_name)
        if isinstance(cmd, _Listed) and not self._listing:
            cmd = self.commands[cmd_name] = load_command(cmd_name)
        return cmd

    def format_commands(self, ctx: Any, formatter: Any) -> None:
        self._listing = True  # the list shows the help in COMMANDS: no module imported
        try:
            super().format_commands(ctx, formatter)
        finally:
            self._listing = False


def _version(value: bool) -> None:
    if value:
        from tetherdyn import __version__

        typer.echo(f"tetherdyn {__version__}")
        raise typer.Exit(0)


def make_app() -> typer.Typer:
    """The typer application; its commands are imported when they run."""
    app = typer.Typer(name="tetherdyn", cls=_LazyGroup, no_args_is_help=True,
                      add_completion=False, pretty_exceptions_enable=False,
                      rich_markup_mode=None,
                      help="Coupled dynamics of tethered buoys and mooring lines in waves and "
                           "currents.")

    @app.callback()
    def _root(
        version: Annotated[bool, typer.Option("--version", callback=_version, is_eager=True,
                                              help="Print the version and exit.")] = False,
    ) -> None:
        """tetherdyn: tethered buoys and mooring lines in waves and currents."""

    return app


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line with ``argv`` (default: ``sys.argv[1:]``); return the exit code."""
    import sys

    from tetherdyn.io.provenance import command_scope
    from tetherdyn.io.signals import StopRequested, exit_code, signal_label, stop_signals

    try:
        with stop_signals(), command_scope(sys.argv[1:] if argv is None else argv):
            return _main(argv)
    except StopRequested as exc:
        echo_err(f"tetherdyn: stopped by {signal_label(exc.signum)}")
        return exc.exit_code
    except KeyboardInterrupt:
        echo_err("tetherdyn: stopped by SIGINT (Ctrl-C)")
        return exit_code(None)


def _main(argv: Sequence[str] | None) -> int:
    app = make_app()
    try:
        # Standalone mode: typer prints usage errors itself and leaves through SystemExit.
        app(args=None if argv is None else list(argv), prog_name="tetherdyn",
            standalone_mode=True)
    except SystemExit as exc:
        code = exc.code
        return code if isinstance(code, int) else (0 if code is None else 1)
    except InputError as exc:
        messages = getattr(exc, "messages", None) or [str(exc)]
        source = getattr(exc, "source", None)
        n = len(messages)
        echo_err(f"error: {source + ': ' if source else ''}{n} problem{'s' if n != 1 else ''}"
                 if n > 1 or source else "error:")
        for m in messages:
            echo_err(f"  {m}")
        return EXIT_INPUT
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
