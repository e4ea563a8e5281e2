"""Output files of a run: never replaced by accident, never an input, one writer at a time.

* :func:`check_output` refuses a path that is an input of the run (the case file, a wave
  record), even when replacing is allowed, a folder, and an existing file unless replacing is
  allowed (``tetherdyn run --force``, ``tetherdyn.run(overwrite=True)``); a folder that cannot be
  created is reported the same way (:class:`~tetherdyn.io.errors.CaseError`, exit code 2).
* :class:`OutputLock` holds ``<file>.lock`` while a run writes ``<file>``: a second run on the
  same file stops at once with :class:`OutputBusyError` (exit code 1), before its start-up. The
  lock is an exclusive ``fcntl.flock`` on the lock file, so a run killed with SIGKILL does not
  leave a stale lock (the lock file stays, its lock goes with the process; the next run takes
  it over); the lock file is removed when the run ends. Without ``fcntl`` (Windows) the lock
  file is created with ``O_EXCL`` and a stale one must be removed by hand.
* :func:`default_output_name` turns a case's ``name`` into a plain file name (no folder, no
  ``..``), so ``name: ../x`` cannot send the results elsewhere.
"""

from __future__ import annotations

import os
import re
import socket
import sys
from collections.abc import Sequence
from pathlib import Path
from types import TracebackType

from tetherdyn.errors import TetherdynError
from tetherdyn.io.errors import CaseError

if sys.platform != "win32":
    import fcntl

__all__ = ["OutputBusyError", "OutputLock", "check_output", "check_writable", "default_output_name",
           "lock_path", "prepare_folder", "same_file"]


class OutputBusyError(TetherdynError, RuntimeError):
    """Another run is writing the output file (its lock is held)."""


def lock_path(path: str | Path) -> Path:
    """The lock file of output ``path``: ``<path>.lock`` beside it."""
    p = Path(path)
    return p.with_name(p.name + ".lock")


def same_file(a: str | Path, b: str | Path) -> bool:
    """``a`` and ``b`` name the same file (through links, ``..`` or a relative path)."""
    pa, pb = Path(a), Path(b)
    try:
        if pa.exists() and pb.exists():
            return os.path.samefile(pa, pb)
    except OSError:
        pass
    return pa.resolve() == pb.resolve()


#: Characters kept in a file name made from a case name (others become ``_``).
_UNSAFE = re.compile(r"[^A-Za-z0-9._+-]+")


def default_output_name(name: str | None, fallback: str = "result", suffix: str = ".nc") -> str:
    """A plain file name for results from a case's ``name``: letters, digits, ``._+-``; no
    folder part, no leading dot; ``fallback`` if nothing is left."""
    text = _UNSAFE.sub("_", name or "").strip("._ ")
    if not text:
        text = _UNSAFE.sub("_", fallback).strip("._ ") or "result"
    return text[:200] + suffix


def prepare_folder(path: Path, option: str) -> Path:
    """Create the folder of output ``path``; a :class:`CaseError` naming ``option`` if not."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise CaseError([f"{option}: {path}: cannot create the folder {path.parent}: "
                         f"{exc.strerror or exc}"]) from None
    if not path.parent.is_dir():
        raise CaseError([f"{option}: {path}: {path.parent} is not a folder"])
    return path


def check_output(path: str | Path, *, option: str, overwrite: bool, hint: str,
                 inputs: Sequence[tuple[str, str | Path]] = ()) -> Path:
    """Check that a run may write ``path``; returns it.

    Parameters
    ----------
    path : path
        The output file.
    option : str
        What the caller calls it, for the messages (``-o``, ``--csv``, ``output``).
    overwrite : bool
        An existing file may be replaced.
    hint : str
        How the caller allows replacing (``--force``, ``overwrite=True``).
    inputs : sequence of (label, path)
        Files the run reads (``("the case file", case.source)``): never an output.

    Raises
    ------
    CaseError
        ``path`` is one of ``inputs``, a folder, or an existing file and ``overwrite`` is
        false.
    """
    p = Path(path)
    for label, src in inputs:
        if same_file(p, src):
            raise CaseError([f"{option}: {p}: is {label} of this run; results never replace "
                             f"it (not even with {hint}): choose another file name"])
    if p.is_dir():
        raise CaseError([f"{option}: {p}: is a folder; give a file name"])
    if (p.exists() or p.is_symlink()) and not overwrite:
        raise CaseError([f"{option}: {p}: the file exists; pass {hint} to replace it, or "
                         "choose another file name"])
    return p


def check_writable(path: str | Path, option: str) -> Path:
    """A :class:`CaseError` naming ``option`` if ``path`` cannot be created (or replaced) in
    its folder; the folder must exist (:func:`prepare_folder`)."""
    import tempfile

    p = Path(path)
    try:
        with tempfile.NamedTemporaryFile(dir=p.parent, prefix=f".{p.name}.", suffix=".probe"):
            pass
    except OSError as exc:
        raise CaseError([f"{option}: {p}: cannot write in {p.parent}: "
                         f"{exc.strerror or exc}"]) from None
    if p.exists() and not os.access(p, os.W_OK):
        raise CaseError([f"{option}: {p}: the file is not writable"])
    return p


class OutputLock:
    """The lock of an output file, held while a run writes it (see the module notes).

    Parameters
    ----------
    path : path
        The output file (the lock is :func:`lock_path` of it).
    option : str
        What the caller calls the file, for the messages.

    Raises
    ------
    OutputBusyError
        From :meth:`acquire`: another process holds the lock.
    CaseError
        From :meth:`acquire`: the lock file cannot be created (the folder is not writable).
    """

    def __init__(self, path: str | Path, option: str = "output") -> None:
        self.path = Path(path)
        self.lock = lock_path(self.path)
        self.option = option
        self._fd: int | None = None

    @property
    def held(self) -> bool:
        """This process holds the lock."""
        return self._fd is not None

    def _open(self, flags: int) -> int:
        try:
            return os.open(self.lock, flags, 0o644)
        except FileExistsError:
            raise
        except OSError as exc:
            raise CaseError([f"{self.option}: {self.path}: cannot write in "
                             f"{self.path.parent or '.'}: {exc.strerror or exc}"]) from None

    def _busy(self, fd: int | None) -> OutputBusyError:
        holder = ""
        try:
            text = self.lock.read_text(encoding="utf-8", errors="replace").split()
            if text:
                holder = f" (process {text[0]}" + (f" on {text[1]}" if len(text) > 1 else "") + ")"
        except OSError:
            pass
        if fd is not None:
            os.close(fd)
        return OutputBusyError(
            f"{self.option}: {self.path}: another run is writing this file{holder}; wait for "
            f"it to end or write elsewhere (lock file {self.lock})")

    def acquire(self) -> OutputLock:
        """Take the lock (non-blocking)."""
        if self._fd is not None:
            return self
        stamp = f"{os.getpid()} {socket.gethostname()}\n".encode()
        if sys.platform == "win32":  # pragma: no cover - no fcntl
            try:
                fd = self._open(os.O_RDWR | os.O_CREAT | os.O_EXCL)
            except FileExistsError:
                raise self._busy(None) from None
            os.write(fd, stamp)
            self._fd = fd
            return self
        for _ in range(8):
            fd = self._open(os.O_RDWR | os.O_CREAT)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                raise self._busy(fd) from None
            # the lock file may have been removed (its run ended) between open and flock: the
            # lock counts only on the file that is at the path now
            try:
                st = os.stat(self.lock)
                mine = os.fstat(fd)
                current = (st.st_dev, st.st_ino) == (mine.st_dev, mine.st_ino)
            except FileNotFoundError:
                current = False
            if not current:
                os.close(fd)
                continue
            os.ftruncate(fd, 0)
            os.write(fd, stamp)
            self._fd = fd
            return self
        raise OutputBusyError(f"{self.option}: {self.path}: the lock file {self.lock} keeps "
                              "changing: another run is starting on this file")

    def release(self) -> None:
        """Remove the lock file and let the lock go."""
        fd, self._fd = self._fd, None
        if fd is None:
            return
        try:
            self.lock.unlink()
        except OSError:
            pass
        os.close(fd)

    def __enter__(self) -> OutputLock:
        return self.acquire()

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.release()
