"""Base class of every case-file section (strict: unknown keys are errors)."""

from __future__ import annotations

import difflib
import json
from typing import Annotated, Any

from annotated_types import Ge
from pydantic import BaseModel, ConfigDict, Strict
from pydantic_core import PydanticCustomError


class Spec(BaseModel):
    """A strict case-file section: unknown keys are rejected, values are validated on assignment."""

    model_config = ConfigDict(extra="forbid", validate_assignment=True, populate_by_name=False,
                              use_attribute_docstrings=False)


#: An integer written as an integer (``5``, not ``5.0``, ``"5"`` or ``true``).
StrictInt = Annotated[int, Strict()]
#: A non-negative strict integer (seeds).
NonNegativeInt = Annotated[int, Strict(), Ge(0)]
#: A positive strict integer (counts).
PositiveInt = Annotated[int, Strict(), Ge(1)]


def did_you_mean(word: str, allowed: list[str] | tuple[str, ...]) -> str:
    """``"; did you mean 'x'?"`` when ``word`` is close to one of ``allowed``, else ``""``."""
    for a in allowed:
        if str(a).lower() == str(word).lower():
            return f"; did you mean {str(a)!r}?"
    close = difflib.get_close_matches(str(word), [str(a) for a in allowed], n=1, cutoff=0.6)
    return f"; did you mean {close[0]!r}?" if close else ""


def physics_message(exc: Exception) -> str:
    """The value and what is allowed of a physics :class:`~tetherdyn.errors.InputError`.

    ``"5 (SI): centre of gravity inside the hull"`` (numbers from the physics are SI), a text
    value quoted, ``"missing: ..."`` when the physics names no value.
    """
    value = getattr(exc, "value", None)
    allowed = getattr(exc, "allowed", str(exc))
    if value is not None and hasattr(value, "tolist"):
        value = value.tolist()
    if isinstance(value, tuple):
        value = list(value)
    if value is None:
        return f"missing: {allowed}"
    if isinstance(value, str):
        return f"{value!r}: {allowed}"
    return f"{show(value)} (SI): {allowed}"


def physics_error(path: str, exc: Exception) -> PydanticCustomError:
    """A physics :class:`~tetherdyn.errors.InputError` as a ``cross_field`` validation error.

    ``path`` is the key path relative to the model whose validator raises (``"law.strain"``);
    :mod:`tetherdyn.io.errors` prefixes the model's own path. The message is
    :func:`physics_message`.
    """
    return PydanticCustomError("cross_field", "{msg}", {"path": path,
                                                        "msg": physics_message(exc)})


def show(value: Any) -> str:
    """A value as the user would recognise it from the YAML file."""
    if isinstance(value, str):
        return repr(value)
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float):
        return f"{value:g}" if isinstance(value, float) else str(value)
    try:
        text = json.dumps(value, default=str)
    except (TypeError, ValueError):
        text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."
