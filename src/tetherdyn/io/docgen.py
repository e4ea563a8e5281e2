"""Generate ``docs/input-reference.md`` from the case schema.

Run ``python -m tetherdyn.io.docgen > docs/input-reference.md``.
Every section, field, unit, default and range comes from the pydantic models, so the reference
cannot drift from the code.
"""

from __future__ import annotations

import math
import types
import typing
from typing import Any

from pydantic import BaseModel
from pydantic.fields import FieldInfo
from pydantic_core import PydanticUndefined

from tetherdyn.model.case import Case
from tetherdyn.model.units import ANGLE, Dimension, Range, dimension_of, range_of

INTRO = """# Input reference

*Generated from the schema by `python -m tetherdyn.io.docgen`; do not edit by hand.*

A case file is YAML. Quantities are bare numbers, read in the file's unit system (`units: SI`:
m, kg, s, N; `units: US`: ft, slug, s, lbf), or strings with explicit units (`"2.42 ft"`,
`"1.99 slug/ft^3"`, `"0.5 knot"`), which override the system. **Angles are degrees** and
**frequencies are Hz** in both systems. Defaults below are given in SI. Ranges are checked
after conversion to SI. Sections chosen by `kind` list the keys of each kind. Unknown keys are
errors. See `docs/conventions.md` for axes and headings.
"""


def _members(tp: Any) -> list[Any]:
    origin = typing.get_origin(tp)
    if origin is typing.Annotated:
        return _members(typing.get_args(tp)[0])
    if origin in (typing.Union, types.UnionType):
        out: list[Any] = []
        for a in typing.get_args(tp):
            out.extend(_members(a))
        return out
    return [tp]


def _inner_metadata(tp: Any) -> list[Any]:
    """Annotated metadata of ``tp`` and of its union members (FieldInfo flattened)."""
    meta: list[Any] = []
    origin = typing.get_origin(tp)
    if origin is typing.Annotated:
        args = typing.get_args(tp)
        for m in args[1:]:
            meta.extend(m.metadata if isinstance(m, FieldInfo) else [m])
        meta.extend(_inner_metadata(args[0]))
    elif origin in (typing.Union, types.UnionType):
        for a in typing.get_args(tp):
            meta.extend(_inner_metadata(a))
    return meta


_TYPE_NAMES = {"str": "text", "int": "integer", "float": "number", "bool": "true/false"}


def ordered_fields(model: type[BaseModel]) -> list[tuple[str, FieldInfo]]:
    """The model's fields with ``kind`` first."""
    items = list(model.model_fields.items())
    return sorted(items, key=lambda kv: kv[0] != "kind")


def _type_text(info: FieldInfo) -> str:
    meta = list(info.metadata) + _inner_metadata(info.annotation)
    dim = dimension_of(meta)
    if dim is not None:
        unit = "deg (bare number)" if dim is ANGLE else _unit_text(dim)
        return f"{dim.name} [{unit}]"
    tp = info.annotation
    names = []
    for m in _members(tp):
        if m is type(None):
            continue
        if typing.get_origin(m) is typing.Literal:
            names.append(" \\| ".join(f"`{a}`" for a in typing.get_args(m)))
        elif isinstance(m, type) and issubclass(m, BaseModel):
            names.append(f"[{m.__name__}](#{m.__name__.lower()})")
        elif typing.get_origin(m) is list:
            inner = typing.get_args(m)[0]
            models = [x for x in _members(inner) if _is_model(x)]
            if models:
                names.append("list of " + " \\| ".join(_link(x) for x in models))
            elif (t := _tuple_text(inner)) is not None:
                names.append(f"list of {t}")
            elif (d := dimension_of(_inner_metadata(inner))) is not None:
                names.append(f"list of {d.name} [{_unit_text(d)}]")
            else:
                names.append("list")
        elif typing.get_origin(m) is tuple:
            names.append(_tuple_text(m) or "list")
        elif typing.get_origin(m) is dict:
            value = typing.get_args(m)[1] if len(typing.get_args(m)) == 2 else None
            models = [x for x in _members(value) if _is_model(x)] if value is not None else []
            if models:
                names.append("mapping name -> " + " \\| ".join(_link(x) for x in models))
            elif value is not None and (t := _tuple_text(value)) is not None:
                names.append(f"mapping name -> {t}")
            else:
                names.append("mapping")
        else:
            n = getattr(m, "__name__", str(m))
            names.append(_TYPE_NAMES.get(n, n))
    return " or ".join(names) or "any"


def _is_model(tp: Any) -> bool:
    return isinstance(tp, type) and issubclass(tp, BaseModel)


def _link(model: type[BaseModel]) -> str:
    return f"[{model.__name__}](#{model.__name__.lower()})"


def _tuple_text(tp: Any) -> str | None:
    """``[length, length, length] [m / ft]`` for a tuple of quantities, else ``None``."""
    tp = _members(tp)[0] if _members(tp) else tp
    if typing.get_origin(tp) is not tuple:
        return None
    dims = [dimension_of(_inner_metadata(a)) for a in typing.get_args(tp)]
    if not dims or not all(isinstance(d, Dimension) for d in dims):
        return None
    ds = [d for d in dims if d is not None]
    if len(ds) == 3 and len({d.name for d in ds}) == 1:
        return f"[x, y, z] {ds[0].name} [{_unit_text(ds[0])}]"
    return "[" + ", ".join(f"{d.name} [{_unit_text(d)}]" for d in ds) + "]"


def _models_in(tp: Any) -> list[type[BaseModel]]:
    """Every model class reachable from an annotation (unions, lists, dicts, Annotated)."""
    out: list[type[BaseModel]] = []
    for m in _members(tp):
        if _is_model(m):
            out.append(m)
        elif typing.get_origin(m) in (list, dict, tuple):
            for a in typing.get_args(m):
                out.extend(_models_in(a))
    return out


def _unit_text(dim: Dimension) -> str:
    if not dim.si:
        return "-"
    us = dim.bare_display("US")
    return dim.display if us == dim.display else f"{dim.display} / {us}"


def _range_text(info: FieldInfo) -> str:
    meta = list(info.metadata) + _inner_metadata(info.annotation)
    parts = []
    rng = range_of(meta)
    if isinstance(rng, Range):
        parts.append(rng.describe().removeprefix("must be "))
    for m in meta:
        for attr, sym in (("ge", ">="), ("le", "<="), ("gt", ">"), ("lt", "<"),
                          ("min_length", "items >=")):
            v = getattr(m, attr, None)
            if v is not None and not isinstance(m, Range):
                parts.append(f"{sym} {v}")
    return "; ".join(dict.fromkeys(parts))


def _default_text(info: FieldInfo) -> str:
    if info.is_required():
        return "**required**"
    if info.default_factory is not None:
        d = info.default_factory()  # type: ignore[call-arg]
        if isinstance(d, dict | list):
            return "`{}`" if isinstance(d, dict) else "`[]`"
        return f"`kind: {d.kind}`" if hasattr(d, "kind") else "see section"
    d = info.default
    if d is None or d is PydanticUndefined:
        return "—"
    if isinstance(d, float):
        return f"`{d:.6g}`" if not math.isclose(d, 1 / 7) else "`1/7`"
    return f"`{d}`"


def _section(model: type[BaseModel], title: str, seen: set[str], out: list[str]) -> None:
    if model.__name__ in seen:
        return
    seen.add(model.__name__)
    out.append(f"\n## {title}\n<a id=\"{model.__name__.lower()}\"></a>\n")
    doc = (model.__doc__ or "").strip().split("\n\n")[0]
    if doc:
        out.append(" ".join(doc.split()) + "\n")
    out.append("| key | type [SI unit / US unit] | default | allowed | description |")
    out.append("|---|---|---|---|---|")
    subs: list[type[BaseModel]] = []
    for name, info in ordered_fields(model):
        desc = " ".join((info.description or "").split()).replace("|", "\\|")
        out.append(f"| `{name}` | {_type_text(info)} | {_default_text(info)} | "
                   f"{_range_text(info)} | {desc} |")
        subs.extend(_models_in(info.annotation))
    for m in subs:
        kind = m.model_fields.get("kind")
        tag = typing.get_args(kind.annotation)[0] if kind is not None else None
        _section(m, f"{m.__name__}" + (f" (`kind: {tag}`)" if tag else ""), seen, out)


def input_reference() -> str:
    """The Markdown input reference of case files."""
    out = [INTRO]
    _section(Case, "Case (top level)", set(), out)
    return "\n".join(out) + "\n"


def main() -> None:
    """Write the reference to stdout."""
    import sys

    sys.stdout.write(input_reference())


if __name__ == "__main__":  # pragma: no cover
    main()
