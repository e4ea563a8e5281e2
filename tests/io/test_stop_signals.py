"""A stop signal is raised where the program is, except inside the compiler
(:mod:`tetherdyn.io.signals`).

Raised inside Numba's or llvmlite's code, the exception can be swallowed by a ctypes callback
of LLVM (the stop is lost: the run went on to its end with exit code 0) or leave LLVM's objects
half-built (SIGSEGV at the interpreter's exit); both were seen with SIGINT during start-up.
A function whose module name is in ``llvmlite`` stands for that code here.
"""

from __future__ import annotations

import signal
import sys
import threading
import time

import pytest

from tetherdyn.io.signals import RETRY_S, StopRequested, in_compiler, stop_signals

pytestmark = pytest.mark.skipif(threading.current_thread() is not threading.main_thread(),
                                reason="signal handlers are installed in the main thread only")

@pytest.fixture(autouse=True)
def _sigint_as_a_terminal_sends_it():
    """SIGINT with Python's own handler (a test runner's worker may ignore it)."""
    old = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, old)


_STAND_IN = "def inside(send):\n    send()\n    return 'finished'\n"


def _compiler_function():
    """``inside(send)``: calls ``send`` from a frame of a module named like llvmlite's."""
    namespace = {"__name__": "llvmlite.binding.stand_in"}
    exec(compile(_STAND_IN, "<llvmlite stand-in>", "exec"), namespace)
    return namespace["inside"]


def _wait_for_stop(limit: float) -> float:
    """Sleep in small steps until StopRequested arrives; the time it took [s]."""
    t0 = time.monotonic()
    with pytest.raises(StopRequested) as info:
        while time.monotonic() - t0 < limit:
            time.sleep(0.005)
    assert info.value.signum == signal.SIGINT and info.value.exit_code == 130
    return time.monotonic() - t0


def test_a_signal_in_plain_code_is_raised_at_once() -> None:
    with stop_signals(), pytest.raises(StopRequested):
        signal.raise_signal(signal.SIGINT)
        for _ in range(1000):  # the handler runs at the next bytecode, well within this
            pass


def test_a_signal_inside_the_compiler_is_raised_once_outside_it() -> None:
    inside = _compiler_function()
    with stop_signals() as stop:
        assert inside(lambda: signal.raise_signal(signal.SIGINT)) == "finished"
        assert stop.signum == signal.SIGINT  # received, held
        # raised again after RETRY_S; 40 times that bounds a busy machine's thread switch
        assert _wait_for_stop(40 * RETRY_S) < 40 * RETRY_S


def test_a_signal_held_in_the_compiler_waits_for_a_deferred_block() -> None:
    inside = _compiler_function()
    with stop_signals() as stop:
        with pytest.raises(StopRequested):
            with stop.deferred():
                inside(lambda: signal.raise_signal(signal.SIGINT))
                time.sleep(4 * RETRY_S)  # the retry comes while deferred: held again
                assert stop.signum == signal.SIGINT
        # raised as the deferred block ended, not later


def test_a_second_signal_inside_the_compiler_stops_at_once(capsys) -> None:
    # a first run compiles for minutes inside Numba: the first Ctrl-C says it is held, the
    # second one stops there and then
    def twice():
        signal.raise_signal(signal.SIGINT)
        for _ in range(1000):  # the first is handled (held) within these bytecodes
            pass
        signal.raise_signal(signal.SIGINT)
        for _ in range(1000):
            pass

    inside = _compiler_function()
    with stop_signals(), pytest.raises(StopRequested):
        inside(twice)
        pytest.fail("the second signal did not stop inside the compiler")
    assert "received inside Numba's compiler" in capsys.readouterr().err


def test_no_signal_arrives_after_the_guard_is_gone() -> None:
    inside = _compiler_function()
    with stop_signals():
        inside(lambda: signal.raise_signal(signal.SIGINT))
        with pytest.raises(StopRequested):
            time.sleep(40 * RETRY_S)
    time.sleep(4 * RETRY_S)  # no KeyboardInterrupt from a late retry


def test_frames_of_the_compiler_are_recognised() -> None:
    assert in_compiler(None) is False
    assert in_compiler(sys._getframe()) is False
    seen: list[bool] = []
    _compiler_function()(lambda: seen.append(in_compiler(sys._getframe())))
    assert seen == [True]
