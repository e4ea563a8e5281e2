"""Exception types shared by every layer (leaf module)."""

from __future__ import annotations


class TetherdynError(Exception):
    """Base class of every error tetherdyn raises on purpose."""


class InputError(TetherdynError, ValueError):
    """A user input is invalid.

    The message always names the field (a dotted key path such as
    ``environment.waves.height``), the offending value and what is allowed.
    """

    def __init__(self, field: str, value: object, allowed: str) -> None:
        self.field = field
        self.value = value
        self.allowed = allowed
        super().__init__(f"{field}: {plain(value)}: {allowed}")


def plain(value: object) -> str:
    """``value`` as a user reads it: numbers as ``2.01`` (not ``np.float64(2.01)``), arrays as
    lists, strings quoted; floats keep all their digits."""
    tolist = getattr(value, "tolist", None)
    if callable(tolist):  # a NumPy scalar or array
        value = tolist()
    if isinstance(value, list | tuple):
        return "[" + ", ".join(plain(v) for v in value) + "]"
    return repr(value)


class ConvergenceError(TetherdynError, RuntimeError):
    """A solver did not converge; the message gives time and place."""
