"""SIGINT (Ctrl-C) and SIGTERM as a clean stop: :func:`stop_signals`.

Inside ``with stop_signals() as stop:`` both signals raise :class:`StopRequested` where the
program is, like Ctrl-C raises ``KeyboardInterrupt``, except inside ``with stop.deferred():``
blocks (writing a block of results, closing the file, removing the lock), where the signal is
held and raised when the block ends, so a file is never left half-closed. The result writer of
:func:`tetherdyn.io.runner.run` defers; the coupled loop is interruptible between its blocks
(a compiled block runs to its end, about 2 s of wall time).

:class:`StopRequested` derives from ``BaseException``, not ``KeyboardInterrupt``: the command
line framework (click) turns a ``KeyboardInterrupt`` into "Aborted!" and exit code 1, while
``tetherdyn run`` answers with the file's status and exit code 128 + the signal's number (130
for SIGINT, 143 for SIGTERM).

A signal that arrives while Python runs Numba's or llvmlite's own code (importing Numba,
loading cached machine code, a callback from LLVM) is not raised there: an exception inside
the compiler can be swallowed by a ctypes callback (the stop is lost and the run goes on) or
leave LLVM's objects half-built (a crash at the interpreter's exit). It is held and raised
again a moment later (:data:`RETRY_S`), at the first point outside the compiler, with a line
on stderr that says so: a first run compiles for minutes, all of it inside Numba. A second
signal while one is held there stops at once, as before (the user insists; the small risk of
a crash at exit is theirs).

The handlers are installed only in the main thread and only over the default ones (a program
that set its own SIGTERM handler keeps it); they are restored when the outermost ``with`` ends.
Nested ``stop_signals()`` share the outer guard.
"""

from __future__ import annotations

import _thread
import contextlib
import signal
import sys
import threading
from collections.abc import Iterator
from types import FrameType
from typing import Any

__all__ = ["StopRequested", "StopSignals", "exit_code", "signal_label", "stop_signals"]

#: The signals that stop a run.
STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)

#: Packages inside whose code a stop signal is held: the compiler and its LLVM binding.
COMPILER_PACKAGES = frozenset({"numba", "llvmlite"})

#: Delay before a signal held inside the compiler is raised again [s].
RETRY_S = 0.05


def in_compiler(frame: FrameType | None) -> bool:
    """Whether ``frame`` or a frame that called it runs code of :data:`COMPILER_PACKAGES`."""
    while frame is not None:
        name = frame.f_globals.get("__name__")
        if isinstance(name, str) and name.partition(".")[0] in COMPILER_PACKAGES:
            return True
        frame = frame.f_back
    return False


def signal_label(signum: int) -> str:
    """``"SIGINT (Ctrl-C)"``, ``"SIGTERM"``, ..."""
    try:
        name = signal.Signals(signum).name
    except ValueError:
        name = f"signal {signum}"
    return f"{name} (Ctrl-C)" if signum == signal.SIGINT else name


def exit_code(signum: int | None) -> int:
    """The shell's exit code of a process stopped by ``signum`` (SIGINT when unknown): 128 + n."""
    return 128 + int(signal.SIGINT if signum is None else signum)


class StopRequested(BaseException):
    """SIGINT or SIGTERM arrived: stop, keep what is written.

    Attributes
    ----------
    signum : int
        The signal's number.
    """

    def __init__(self, signum: int) -> None:
        self.signum = int(signum)
        super().__init__(f"stopped by {signal_label(self.signum)}")

    @property
    def exit_code(self) -> int:
        """128 + the signal's number."""
        return exit_code(self.signum)


class StopSignals:
    """The handler state of :func:`stop_signals` (use that function).

    Attributes
    ----------
    signum : int or None
        The first stop signal received, if any.
    """

    def __init__(self) -> None:
        self.signum: int | None = None
        self._armed = True
        self._pending = False
        self._saved: dict[int, Any] = {}
        self._retry: threading.Timer | None = None
        self._redelivered = False

    # -- handlers -----------------------------------------------------------------------

    def _handler(self, signum: int, frame: FrameType | None) -> None:
        again, self._redelivered = self._redelivered, False
        if self.signum is None:
            self.signum = signum
        insists = self._pending and not again  # a new signal while one is held
        if self._armed and (insists or not in_compiler(frame)):
            self._pending = False
            raise StopRequested(signum)
        if self._armed and not self._pending:
            sys.stderr.write(f"tetherdyn: {signal_label(signum)} received inside Numba's "
                             "compiler: stopping as soon as it returns (send it again to stop "
                             "at once)\n")
        self._pending = True
        if self._armed:
            self._raise_later(signum)

    def _raise_later(self, signum: int) -> None:
        """Deliver ``signum`` to this handler again after :data:`RETRY_S` (a signal held
        inside the compiler)."""
        if self._retry is not None:
            return  # one is on its way
        self._retry = threading.Timer(RETRY_S, self._redeliver, (signum,))
        self._retry.daemon = True
        self._retry.start()

    def _redeliver(self, signum: int) -> None:
        self._retry = None
        if self._saved and self._pending:
            self._redelivered = True
            _thread.interrupt_main(signal.Signals(signum))

    def install(self) -> None:
        """Install the handlers over the default ones (main thread only)."""
        if threading.current_thread() is not threading.main_thread():
            return
        defaults = {signal.SIGINT: signal.default_int_handler, signal.SIGTERM: signal.SIG_DFL}
        for sig in STOP_SIGNALS:
            current = signal.getsignal(sig)
            if current is defaults[sig] or current is None:
                self._saved[sig] = current
                signal.signal(sig, self._handler)

    def uninstall(self) -> None:
        """Restore the handlers found by :meth:`install`."""
        if self._retry is not None:
            self._retry.cancel()
        for sig, old in self._saved.items():
            signal.signal(sig, old if old is not None else signal.SIG_DFL)
        self._saved.clear()

    # -- regions --------------------------------------------------------------------------

    def raise_pending(self) -> None:
        """Raise :class:`StopRequested` if a signal came while deferred and was not raised."""
        if self._pending and self.signum is not None:
            self._pending = False
            raise StopRequested(self.signum)

    @contextlib.contextmanager
    def deferred(self) -> Iterator[None]:
        """Hold stop signals inside the block; raise a held one when it ends (if the
        surrounding code is interruptible)."""
        prev, self._armed = self._armed, False
        try:
            yield
        finally:
            self._armed = prev
            if prev:
                self.raise_pending()

    @contextlib.contextmanager
    def interruptible(self) -> Iterator[None]:
        """Let stop signals raise inside the block (a held one at once)."""
        prev, self._armed = self._armed, True
        try:
            self.raise_pending()
            yield
        finally:
            self._armed = prev


_ACTIVE: list[StopSignals] = []


@contextlib.contextmanager
def stop_signals() -> Iterator[StopSignals]:
    """SIGINT and SIGTERM raise :class:`StopRequested` inside the block (see the module notes)."""
    if _ACTIVE:
        yield _ACTIVE[-1]
        return
    guard = StopSignals()
    guard.install()
    _ACTIVE.append(guard)
    try:
        yield guard
    finally:
        _ACTIVE.pop()
        guard.uninstall()
