"""Turn pydantic validation errors into messages a user can act on.

Every message starts with the dotted key path of the offending value as the user wrote it
(``environment.waves.height``, list items as ``lines[1].line_type``), then the value, then what
is allowed::

    environment.waves.height: -1: must be > 0
    environment.waves.hieght: unknown key; did you mean 'height'? (allowed: heading, height, ...)
    environment.waves.kind: 'jonswop': unknown kind; did you mean 'jonswap'? (allowed: none, ...)
"""

from __future__ import annotations

import re
import types
import typing
from typing import Any

from pydantic import BaseModel, ValidationError
from pydantic.fields import FieldInfo

from tetherdyn.errors import InputError
from tetherdyn.model.spec import did_you_mean, show

__all__ = ["CaseError", "did_you_mean", "format_validation_error", "plain_numbers", "show"]


class CaseError(InputError):
    """A case file is invalid; :attr:`messages` lists every problem found (all reported at once)."""

    def __init__(self, messages: list[str], source: str | None = None) -> None:
        self.messages = [plain_numbers(str(m)) for m in messages]
        self.source = source
        super().__init__(source or "case", "", "; ".join(self.messages))

    def __str__(self) -> str:
        head = f"{self.source}: " if self.source else ""
        n = len(self.messages)
        return f"{head}{n} problem{'s' if n != 1 else ''}:\n" + "\n".join(
            f"  {m}" for m in self.messages)


_NUMPY_SCALAR = re.compile(r"\b(?:np|numpy)\.(?:float|int|uint|complex)(?:\d+|_)?\(([^()]*)\)")
_NUMPY_BOOL = re.compile(r"\b(?:np|numpy)\.(True|False)_")


def plain_numbers(text: str) -> str:
    """``text`` with numpy scalar reprs written as plain numbers: ``np.float64(2.5)`` -> ``2.5``.

    Physics and third-party messages (raschii's, an :class:`~tetherdyn.errors.InputError`'s
    ``repr`` of its value) show numpy scalars so under numpy 2; a case file's user never wrote
    them. Every :class:`CaseError` message passes through here.
    """
    text = _NUMPY_SCALAR.sub(r"\1", text)
    return _NUMPY_BOOL.sub(lambda m: m.group(1).lower(), text)


_MISSING = object()


def _strip_optional(tp: Any) -> Any:
    origin = typing.get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        if len(args) == 1:
            return _strip_optional(args[0])
    if origin is typing.Annotated:
        return _strip_optional(typing.get_args(tp)[0])
    return tp


def _discriminator_of(tp: Any) -> str | None:
    """The discriminator of ``Annotated[A | B, Field(discriminator=...)]`` (else ``None``)."""
    if typing.get_origin(tp) is typing.Annotated:
        for meta in typing.get_args(tp)[1:]:
            if isinstance(meta, FieldInfo) and isinstance(meta.discriminator, str):
                return meta.discriminator
    return None


def _is_model(tp: Any) -> bool:
    return isinstance(tp, type) and issubclass(tp, BaseModel)


def _tag_of(model: type[BaseModel], discriminator: str) -> str | None:
    f = model.model_fields.get(discriminator)
    if f is None:
        return None
    args = typing.get_args(f.annotation)
    return str(args[0]) if args else None


class _Walk:
    """Follow an error location through the schema and the raw data together."""

    def __init__(self, root: type[BaseModel], raw: Any) -> None:
        self.parts: list[str] = []
        self.tp: Any = root
        self.disc: str | None = None
        self.raw: Any = raw
        self.model: type[BaseModel] | None = root  # the model the last key belongs to
        self.unknown_key = False
        #: (path, raw value, length) of the fixed-length list the last index went into
        self.tuple_parent: tuple[str, Any, int] | None = None

    def _key(self, key: str | int) -> None:
        if isinstance(key, int):
            self.parts.append(f"[{key}]")
        else:
            self.parts.append(("." if self.parts else "") + key)
        if isinstance(self.raw, dict):
            self.raw = self.raw.get(key, _MISSING)
        elif isinstance(self.raw, list | tuple) and isinstance(key, int) and key < len(self.raw):
            self.raw = self.raw[key]
        else:
            self.raw = _MISSING

    def step(self, el: str | int) -> None:
        tp = _strip_optional(self.tp)
        if self.disc is not None and isinstance(el, str):  # tag of a discriminated union
            members = [m for m in typing.get_args(tp) if _is_model(m)]
            chosen = [m for m in members if _tag_of(m, self.disc) == el]
            self.tp, self.disc = (chosen[0] if chosen else Any), None
            return
        self.disc = None
        if _is_model(tp) and isinstance(el, str):
            self.model = tp
            field: FieldInfo | None = tp.model_fields.get(el)
            self._key(el)
            if field is None:
                self.unknown_key = True
                self.tp = Any
                return
            self.tp = field.annotation
            self.disc = field.discriminator if isinstance(field.discriminator, str) else None
            return
        origin = typing.get_origin(tp)
        if origin in (typing.Union, types.UnionType) and isinstance(el, str):
            return  # label of a plain-union member: not part of the user's path
        self.model = None
        if origin is dict and isinstance(el, str):  # a named entry (line_types.chain)
            self._key(el)
            args = typing.get_args(tp)
            self.tp = args[1] if len(args) == 2 else Any
            self.disc = _discriminator_of(self.tp)
        elif origin is list and isinstance(el, int):
            self._key(el)
            self.tp = typing.get_args(tp)[0]
            self.disc = _discriminator_of(self.tp)  # items of a list of tagged unions
        elif origin is tuple and isinstance(el, int):
            self.tuple_parent = (self.path, self.raw, len(typing.get_args(tp)))
            self._key(el)
            args = typing.get_args(tp)
            self.tp = args[el] if el < len(args) else Any
        else:
            self._key(el)
            self.tp = Any

    @property
    def path(self) -> str:
        return "".join(self.parts) or "(top level)"


def _allowed_kinds(ctx: dict[str, Any], w: _Walk) -> list[str]:
    text = str(ctx.get("expected_tags", ""))
    tags = [t.strip().strip("'") for t in text.split(",") if t.strip()]
    if not tags and w.disc is not None:
        members = typing.get_args(_strip_optional(w.tp))
        tags = [t for m in members if _is_model(m) and (t := _tag_of(m, w.disc)) is not None]
    return tags


def _message(err: dict[str, Any], w: _Walk) -> str:
    kind, ctx = err["type"], err.get("ctx") or {}
    value = w.raw if w.raw is not _MISSING else err.get("input", _MISSING)
    path = w.path
    if kind == "extra_forbidden":
        allowed = sorted(w.model.model_fields) if w.model is not None else []
        key = w.parts[-1].lstrip(".") if w.parts else ""
        return (f"{path}: unknown key{did_you_mean(key, allowed)} "
                f"(allowed: {', '.join(allowed)})")
    if kind == "union_tag_invalid":
        kinds = _allowed_kinds(ctx, w)
        tag = ctx.get("tag", "")
        return (f"{path}.kind: {show(tag)}: unknown kind{did_you_mean(tag, kinds)} "
                f"(allowed: {', '.join(kinds)})")
    if kind == "union_tag_not_found":
        kinds = _allowed_kinds(ctx, w)
        return f"{path}.kind: missing; say which kind (allowed: {', '.join(kinds)})"
    if kind == "missing":
        tp = w.tuple_parent
        if tp is not None and path.startswith(tp[0]) and path[len(tp[0]):].startswith("["):
            return f"{tp[0]}: {show(tp[1])}: expected a list of {tp[2]} values"
        return f"{path}: required key is missing"
    if kind == "cross_field":
        sub = str(ctx.get("path", ""))
        return f"{path}.{sub}: {ctx.get('msg', err['msg'])}" if sub else f"{path}: {err['msg']}"
    shown = show(value) if value is not _MISSING else "(missing)"
    if kind == "literal_error":
        expected = [e.strip().strip("'") for e in
                    str(ctx.get("expected", "")).replace(" or ", ", ").split(",")]
        return (f"{path}: {shown}: must be one of {', '.join(expected)}"
                f"{did_you_mean(str(value), expected)}")
    texts = {
        "int_type": "expected an integer",
        "int_parsing": "expected an integer",
        "int_from_float": "expected a whole number",
        "float_type": "expected a number",
        "float_parsing": "expected a number",
        "string_type": "expected a text string",
        "dict_type": "expected a mapping (key: value pairs)",
        "model_type": "expected a mapping (key: value pairs)",
        "model_attributes_type": "expected a mapping (key: value pairs)",
        "list_type": "expected a list",
        "tuple_type": "expected a list",
        "bool_type": "expected true or false",
    }
    if kind in texts:
        msg = texts[kind]
    elif kind == "greater_than_equal":
        msg = f"must be >= {ctx.get('ge')}"
    elif kind == "greater_than":
        msg = f"must be > {ctx.get('gt')}"
    elif kind == "less_than_equal":
        msg = f"must be <= {ctx.get('le')}"
    elif kind == "less_than":
        msg = f"must be < {ctx.get('lt')}"
    elif kind == "too_short":
        msg = f"expected at least {ctx.get('min_length')} items"
    elif kind == "too_long":
        msg = f"expected at most {ctx.get('max_length')} items"
    else:
        msg = err["msg"]
        if msg.startswith("Value error, "):
            msg = msg[len("Value error, "):]
        msg = msg[:1].lower() + msg[1:]
    return f"{path}: {shown}: {msg}"


def format_validation_error(exc: ValidationError, root: type[BaseModel], raw: Any) -> list[str]:
    """One message per problem in ``exc`` (duplicates removed, file order kept)."""
    out: list[str] = []
    for err in exc.errors(include_url=False):
        w = _Walk(root, raw)
        for el in err["loc"]:
            w.step(el)
        msg = _message(dict(err), w)
        if msg in out:
            continue
        # Alternatives of a plain union at the same place: "expected a list or a mapping".
        head = msg.rsplit(": ", 1)[0] + ": "
        if out and out[-1].startswith(head) and w.disc is None and ": " in msg:
            out[-1] = out[-1] + " or " + msg[len(head):]
        else:
            out.append(msg)
    return out
