"""The resolved (SI) form of a validated spec, as plain data.

Used by ``tetherdyn check`` and, later, for the ``input`` attribute of results.
"""

from __future__ import annotations

import types
import typing
from typing import Any

from pydantic import BaseModel

from tetherdyn.model.units import Dimension, dimension_of


def resolved(spec: BaseModel) -> dict[str, Any]:
    """``spec`` as a plain dict of SI floats, strings, lists and dicts (JSON/YAML ready)."""
    return _plain(spec.model_dump(mode="python"))


def _plain(v: Any) -> Any:
    if isinstance(v, dict):
        keys = sorted(v, key=lambda k: k != "kind")  # the tag first, as users write it
        return {k: _plain(v[k]) for k in keys}
    if isinstance(v, list | tuple):
        return [_plain(x) for x in v]
    return v


def _dims(annotation: Any) -> list[Dimension] | Dimension | None:
    """Dimension(s) of a field annotation: one, a list for tuples, or None."""
    origin = typing.get_origin(annotation)
    if origin is typing.Annotated:
        args = typing.get_args(annotation)
        dim = dimension_of(list(args[1:]))
        return dim if dim is not None else _dims(args[0])
    if origin in (typing.Union, types.UnionType):
        for a in typing.get_args(annotation):
            d = _dims(a)
            if d is not None:
                return d
        return None
    if origin is list:
        return _dims(typing.get_args(annotation)[0])
    if origin is dict:
        args = typing.get_args(annotation)
        return _dims(args[1]) if len(args) == 2 else None
    if origin is tuple:
        inner = [_dims(a) for a in typing.get_args(annotation)]
        if any(isinstance(d, Dimension) for d in inner):
            return [d for d in inner if isinstance(d, Dimension)]
    return None


def _label(d: list[Dimension] | Dimension) -> str:
    if isinstance(d, Dimension):
        return d.display
    if len({x.display for x in d}) == 1:  # a vector: (x, y, z) [m]
        return d[0].display
    return ", ".join(x.display for x in d)


def annotated(spec: BaseModel) -> dict[str, Any]:
    """As :func:`resolved`, with the SI unit of each quantity in its key (``"depth [m]"``)."""
    out: dict[str, Any] = {}
    fields = sorted(type(spec).model_fields.items(), key=lambda kv: kv[0] != "kind")
    for name, info in fields:
        if info.exclude:
            continue
        value = getattr(spec, name)
        d = dimension_of(list(info.metadata))
        if d is None:
            d = _dims(info.annotation)  # type: ignore[assignment]
        key = name if d is None else f"{name} [{_label(d)}]"
        if isinstance(value, BaseModel):
            out[key] = annotated(value)
        elif isinstance(value, list) and value and isinstance(value[0], BaseModel):
            out[key] = [annotated(x) for x in value]
        elif isinstance(value, dict) and value and all(isinstance(x, BaseModel)
                                                       for x in value.values()):
            out[key] = {k: annotated(x) for k, x in value.items()}
        else:
            out[key] = _plain(value)
    return out
