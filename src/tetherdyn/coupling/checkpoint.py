"""The complete state of a coupled run at a block boundary, to restart it exactly.

Between two blocks a coupled loop is in named arrays: the kernel's carried state
(:data:`tetherdyn.coupling.records.CoupledState` or ``SmallAngleState``: buoy state, histories,
forces, slack flags, counters), every leg's :class:`~tetherdyn.cable.state.CompiledLeg`
(properties, time-stepping state, the Newton solver's arrays, some of which carry from step to
step: the factored Jacobian and its key, the last step's guesses, the fluid memos; and the
backup of the step's start) and a few Python-side values (rows written, the event tally, the
largest rotation of a small-angle run). :func:`kernel_state` names them all, as
``"carried.y"``, ``"leg0.work.band"``, ``"run.rows"``; a :class:`KernelCheckpoint` is a copy of
them, with the digest of what the run was compiled from (:func:`inputs_digest`: the sea, the
buoy, the legs' properties at t = 0, the controls and the step count). A run restarted from a
checkpoint (:func:`restore`) rebuilds the same compiled inputs, checks the digest, copies the
arrays back into place and continues: the kernels are deterministic, so its steps are the
uninterrupted run's, bit for bit.
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from tetherdyn.coupling.results import CoupledEvent
from tetherdyn.errors import InputError

__all__ = ["KernelCheckpoint", "Restart", "inputs_digest", "kernel_state", "restore",
           "snapshot"]


def _walk(prefix: str, obj: Any, out: dict[str, NDArray[Any]]) -> None:
    """Add the arrays of ``obj`` (an array or a named tuple of them, nested) under ``prefix``."""
    if isinstance(obj, np.ndarray):
        out[prefix] = obj
    elif isinstance(obj, tuple) and hasattr(obj, "_fields"):
        for name in obj._fields:
            _walk(f"{prefix}.{name}", getattr(obj, name), out)
    else:
        raise TypeError(f"{prefix}: {type(obj).__name__} is not an array or a named tuple")


def kernel_state(carried: Any, legs: list[Any], **run: NDArray[Any]) -> dict[str, NDArray[Any]]:
    """The live arrays of a run between blocks, by name (not copies).

    Parameters
    ----------
    carried : named tuple of arrays
        The kernel's carried state (``"carried.<field>"``).
    legs : list of CompiledLeg
        The legs as the kernels hold them (``"leg<i>.<part>.<field>"``).
    **run : arrays
        Python-side values kept in arrays (``"run.<name>"``), e.g. the rows written.
    """
    out: dict[str, NDArray[Any]] = {}
    _walk("carried", carried, out)
    for i, leg in enumerate(legs):
        _walk(f"leg{i}", leg, out)
    for name, arr in run.items():
        _walk(f"run.{name}", arr, out)
    return out


def inputs_digest(*parts: Any) -> str:
    """SHA-256 of what a run is compiled from: arrays, named tuples of arrays, numbers and
    strings, each with its name or position, dtype and shape."""
    h = hashlib.sha256()
    for k, part in enumerate(parts):
        arrays: dict[str, NDArray[Any]] = {}
        if isinstance(part, np.ndarray | tuple):
            _walk(str(k), part, arrays)
        else:
            arrays[str(k)] = np.asarray(part)
        for name, arr in arrays.items():
            a = np.ascontiguousarray(arr)
            h.update(f"{name}|{a.dtype.str}|{a.shape}|".encode())
            h.update(a.tobytes())
    return h.hexdigest()


@dataclass(frozen=True)
class KernelCheckpoint:
    """A copy of a run's arrays at a block boundary (:func:`kernel_state` names) and the digest
    of its compiled inputs (:func:`inputs_digest`)."""

    state: dict[str, NDArray[Any]]
    digest: str

    @property
    def rows(self) -> int:
        """Output rows written before the checkpoint."""
        return int(self.state["run.rows"][0])


def snapshot(live: Mapping[str, NDArray[Any]], digest: str) -> KernelCheckpoint:
    """A :class:`KernelCheckpoint` of the ``live`` arrays (copied)."""
    return KernelCheckpoint({k: np.array(v, copy=True) for k, v in live.items()}, digest)


@dataclass(frozen=True)
class Restart:
    """Where a restarted run continues: the checkpoint, and the events of the run so far that
    its summary keeps (the first and the last ``kept_events``, in time order)."""

    checkpoint: KernelCheckpoint
    events: tuple[CoupledEvent, ...] = ()


def restore(live: Mapping[str, NDArray[Any]], digest: str, saved: KernelCheckpoint) -> None:
    """Copy ``saved`` into the ``live`` arrays of a run compiled afresh (in place).

    Raises
    ------
    InputError
        ``saved`` is the checkpoint of another run: the compiled inputs differ (another case,
        time window or version), or an array is missing or has another shape or type.
    """
    if saved.digest != digest:
        raise InputError("checkpoint", saved.digest[:12],
                         f"the checkpoint of this run (its compiled inputs hash to "
                         f"{digest[:12]}: the case, the time window or the version differ)")
    names, have = set(live), set(saved.state)
    if names != have:
        diff = sorted(names ^ have)
        raise InputError("checkpoint", ", ".join(diff[:3]),
                         "the arrays this run carries (they differ in name)")
    for name, arr in live.items():
        src = saved.state[name]
        if src.shape != arr.shape or src.dtype != arr.dtype:
            raise InputError(f"checkpoint.{name}", f"{src.dtype}{list(src.shape)}",
                             f"{arr.dtype}{list(arr.shape)} as this run carries it")
        np.copyto(arr, src)
