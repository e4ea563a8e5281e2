"""The resolved (SI) form of a validated spec, as plain data.

Used by ``tetherdyn check`` (:func:`annotated`: the unit of each quantity in its key) and for the
``case`` attribute of results (:func:`as_case_file`: a case file, each quantity a string with
its SI unit, each file path absolute).
"""

from __future__ import annotations

import types
import typing
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from pydantic import BaseModel

from tetherdyn.model.environment import resolve_path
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


def _fields(spec: BaseModel) -> Iterator[tuple[str, Any, Any]]:
    """The written fields of a spec, ``kind`` first: (name, field info, value)."""
    for name, info in sorted(type(spec).model_fields.items(), key=lambda kv: kv[0] != "kind"):
        if not info.exclude:
            yield name, info, getattr(spec, name)


def annotated(spec: BaseModel) -> dict[str, Any]:
    """As :func:`resolved`, with the SI unit of each quantity in its key (``"depth [m]"``)."""
    out: dict[str, Any] = {}
    for name, info, value in _fields(spec):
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


#: Fields of the specs that hold a file path relative to the case file's folder (a wave record,
#: a table file, a capytaine cache, the results file).
PATH_FIELDS = frozenset({"file", "cache_file"})


def absolute_path(file: str, base_dir: Path) -> str:
    """``file`` made absolute against ``base_dir`` unless it is (``~`` expanded, symbolic links
    resolved): :func:`tetherdyn.model.environment.resolve_path`, as a string."""
    return str(resolve_path(file, {"base_dir": base_dir}))


def as_case_file(spec: BaseModel, base_dir: str | Path | None = None) -> dict[str, Any]:
    """As :func:`resolved`, each quantity written with its SI unit (``depth: "3.4 m"``): a case
    file, read back to the same SI floats bit for bit (the factors to SI are 1).

    Dimensionless numbers, integers, names and flags stay as they are; angles carry ``rad``
    (a bare angle would be read in degrees). With ``base_dir``, the file paths
    (:data:`PATH_FIELDS`) are written absolute, relative ones resolved against it (the case
    file's folder), so that the text reads the same files wherever it is put; without, as the
    case gives them.
    """
    base = Path(base_dir) if base_dir is not None else None
    out: dict[str, Any] = {}
    for name, info, value in _fields(spec):
        if name in PATH_FIELDS and isinstance(value, str) and base is not None:
            out[name] = absolute_path(value, base)
            continue
        d = dimension_of(list(info.metadata))
        out[name] = (_quantity(value, d, base) if d is not None
                     else _with_units(value, info.annotation, base))
    return out


def _quantity(value: Any, d: Dimension, base: Path | None = None) -> Any:
    """A number of dimension ``d`` with its SI unit; containers element by element."""
    if isinstance(value, BaseModel):
        return as_case_file(value, base)
    if isinstance(value, list | tuple):
        return [_quantity(x, d, base) for x in value]
    if isinstance(value, dict):
        return {k: _quantity(x, d, base) for k, x in value.items()}
    if isinstance(value, int | float) and not isinstance(value, bool) and d.display != "-":
        return f"{float(value)!r} {d.display}"
    return _plain(value)


def _fits(value: Any, annotation: Any) -> bool:
    """Whether ``value`` can be of the (union member) type ``annotation``."""
    origin = typing.get_origin(annotation)
    if origin is typing.Annotated:
        return _fits(value, typing.get_args(annotation)[0])
    if origin is typing.Literal:
        return value in typing.get_args(annotation)
    if origin in (list, tuple):
        return isinstance(value, list | tuple)
    if origin is dict:
        return isinstance(value, dict)
    if origin in (typing.Union, types.UnionType):
        return any(_fits(value, a) for a in typing.get_args(annotation))
    if annotation is type(None):
        return value is None
    if isinstance(annotation, type):
        if annotation is float:
            return isinstance(value, int | float) and not isinstance(value, bool)
        return isinstance(value, annotation)
    return True


def _with_units(value: Any, annotation: Any, base: Path | None = None) -> Any:
    """``value`` of type ``annotation`` with the SI unit of each quantity in it (file paths
    absolute against ``base`` if given, :func:`as_case_file`)."""
    if value is None:
        return None
    if isinstance(value, BaseModel):
        return as_case_file(value, base)
    origin = typing.get_origin(annotation)
    args = typing.get_args(annotation)
    if origin is typing.Annotated:
        d = dimension_of(list(args[1:]))
        return _quantity(value, d, base) if d is not None else _with_units(value, args[0], base)
    if origin in (typing.Union, types.UnionType):
        for a in args:
            if _fits(value, a):
                return _with_units(value, a, base)
        return _plain(value)
    if origin is list and isinstance(value, list | tuple):
        return [_with_units(x, args[0], base) for x in value]
    if origin is tuple and isinstance(value, list | tuple):
        if len(args) == 2 and args[1] is Ellipsis:
            return [_with_units(x, args[0], base) for x in value]
        return [_with_units(x, a, base) for x, a in zip(value, args, strict=False)]
    if origin is dict and isinstance(value, dict):
        return {k: _with_units(x, args[1], base) for k, x in value.items()}
    return _plain(value)
