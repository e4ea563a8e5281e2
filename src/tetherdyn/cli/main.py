"""The ``tetherdyn`` command line (entry point ``tetherdyn.cli.main:main``).

One module per command (group) in :mod:`tetherdyn.cli`, each with a ``register(app)`` function;
to add a command (``run``, ``statics``, ``plot``, ``sweep``), write ``cli/<name>.py`` with its
function and ``register``, and add the module to :data:`COMMANDS`. Input errors
(:class:`tetherdyn.errors.InputError`, including :class:`~tetherdyn.io.errors.CaseError`) are
printed to stderr without a traceback and give exit code 2. SIGINT (Ctrl-C) and SIGTERM stop
any command with a message and exit code 128 + the signal's number (130, 143), never a
traceback (:mod:`tetherdyn.io.signals`; ``tetherdyn run`` closes its file first).
"""

from __future__ import annotations

import importlib
from collections.abc import Sequence
from typing import Annotated

import typer

from tetherdyn import __version__
from tetherdyn.cli._common import EXIT_INPUT, echo_err
from tetherdyn.errors import InputError

#: Command modules, each with ``register(app)``; order = order in ``--help``.
COMMANDS: tuple[str, ...] = ("check", "statics", "run", "plot", "waves", "schema", "examples")


def _version(value: bool) -> None:
    if value:
        typer.echo(f"tetherdyn {__version__}")
        raise typer.Exit(0)


def make_app() -> typer.Typer:
    """The typer application with every command registered."""
    app = typer.Typer(name="tetherdyn", no_args_is_help=True, add_completion=False,
                      pretty_exceptions_enable=False, rich_markup_mode=None,
                      help="Coupled dynamics of tethered buoys and mooring lines in waves and "
                           "currents.")

    @app.callback()
    def _root(
        version: Annotated[bool, typer.Option("--version", callback=_version, is_eager=True,
                                              help="Print the version and exit.")] = False,
    ) -> None:
        """tetherdyn: tethered buoys and mooring lines in waves and currents."""

    for name in COMMANDS:
        importlib.import_module(f"tetherdyn.cli.{name}").register(app)
    return app


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line with ``argv`` (default: ``sys.argv[1:]``); return the exit code."""
    from tetherdyn.io.signals import StopRequested, exit_code, signal_label, stop_signals

    try:
        with stop_signals():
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
