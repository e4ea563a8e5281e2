"""Key paths into a case: ``buoy.added_mass.C_A26``, ``lines[0].length``.

A key path names one value of a case file as the error messages do: mapping keys joined by dots,
list items by ``[i]`` (``line_types.rubber_tube.law.coefficients[0]``). :func:`parse_key`
reads one; :func:`with_value` returns a copy of a case's parsed data with the value at a key
path replaced (mappings missing on the way are created, so a key the file leaves at its default
can be varied; the schema then judges the result); :func:`key_quantity` reads the value back
from the validated case, in SI with its unit, from the case's resolved form
(:meth:`tetherdyn.model.case.Case.resolved_with_units`, built by
:func:`tetherdyn.model.resolve.annotated`).
"""

from __future__ import annotations

import copy
import re
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from tetherdyn.io.errors import CaseError

if TYPE_CHECKING:  # pragma: no cover
    from tetherdyn.model.case import Case

__all__ = ["KeyPath", "key_quantity", "parse_key", "udunits", "with_value"]

#: One segment of a key path: a name, then any number of ``[i]`` list indices.
_SEGMENT = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)((?:\[[0-9]+\])*)")
_INDEX = re.compile(r"\[([0-9]+)\]")


@dataclass(frozen=True)
class KeyPath:
    """A key path into a case file.

    Attributes
    ----------
    text : str
        As written (``lines[0].length``); the name of the study's coordinate.
    parts : tuple of str and int
        Mapping keys (str) and list indices (int), outermost first.
    """

    text: str
    parts: tuple[str | int, ...]


def parse_key(text: str, option: str = "--vary") -> KeyPath:
    """The key path ``text`` (``environment.waves.height``, ``lines[0].length``).

    Raises
    ------
    CaseError
        ``text`` is not a key path (the message names ``option``).
    """
    parts: list[str | int] = []
    for segment in text.split("."):
        m = _SEGMENT.fullmatch(segment)
        if m is None:
            raise CaseError([f"{option}: {text!r}: not a key path (write the case file's keys "
                             "joined by dots, list items as [i]: environment.waves.height, "
                             "lines[0].length)"])
        parts.append(m.group(1))
        parts.extend(int(i) for i in _INDEX.findall(m.group(2)))
    return KeyPath(text, tuple(parts))


def _where(parts: tuple[str | int, ...]) -> str:
    """The key path of ``parts`` as messages write it."""
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else p)
    return out


def with_value(data: dict[str, Any], key: KeyPath, value: Any) -> dict[str, Any]:
    """A copy of the parsed case ``data`` with ``value`` at ``key`` (``data`` is unchanged).

    Raises
    ------
    CaseError
        The path goes through a value that is not a mapping or a list of the right kind, or a
        list index is past the end of its list.
    """
    out = copy.deepcopy(data)
    node: Any = out
    parts = key.parts
    for i, part in enumerate(parts):
        last = i == len(parts) - 1
        here = _where(parts[: i + 1])
        if isinstance(part, int):
            if not isinstance(node, list):
                raise CaseError([f"{key.text}: {_where(parts[:i]) or '(top level)'} is not a "
                                 "list"])
            if part >= len(node):
                raise CaseError([f"{key.text}: {here}: no such item ({_where(parts[:i])} has "
                                 f"{len(node)})"])
        elif not isinstance(node, dict):
            raise CaseError([f"{key.text}: {_where(parts[:i])} is not a mapping"])
        if last:
            node[part] = value
        else:
            if isinstance(part, str) and node.get(part) is None:
                node[part] = [] if isinstance(parts[i + 1], int) else {}
            node = node[part]
    return out


def udunits(display: str) -> str:
    """A unit as the case's resolved form writes it (``m/s^2``, ``-``) in the UDUNITS form of
    result files (``m s-2``, ``1``)."""
    if display in ("", "-"):
        return "1"
    num, _, den = display.partition("/")
    terms = []
    for text, sign in ((num, ""), (den, "-")):
        for t in filter(None, text.split("*")):
            name, _, power = t.partition("^")
            p = power or "1"
            terms.append(f"{name}{sign}{p}" if sign or p != "1" else name)
    return " ".join(terms)


def _child(node: dict[str, Any], name: str) -> tuple[str, str | None] | None:
    """The key of ``node`` for ``name`` (``"height [m]"`` for ``height``) and its unit."""
    if name in node:
        return name, None
    for k in node:
        if k.startswith(f"{name} [") and k.endswith("]"):
            return k, k[len(name) + 2 : -1]
    return None


def key_quantity(case: Case, key: KeyPath) -> tuple[Any, str | None]:
    """The value at ``key`` of the validated ``case``, in SI (radians for angles), and its SI
    unit in UDUNITS form (``None`` for a value without one: a name, a count).

    Raises
    ------
    CaseError
        ``key`` names no value of the case, or names a section or a list rather than one value.
    """
    node: Any = case.resolved_with_units()
    unit: str | None = None
    for i, part in enumerate(key.parts):
        here = _where(key.parts[: i + 1])
        if isinstance(part, int):
            if not isinstance(node, list) or part >= len(node):
                raise CaseError([f"{key.text}: {here}: not in the case"])
            node = node[part]
            continue
        found = _child(node, part) if isinstance(node, dict) else None
        if found is None:
            raise CaseError([f"{key.text}: {here}: not in the case"])
        name, shown = found
        node = node[name]
        if shown is not None:
            unit = shown
    if isinstance(node, dict | list):
        what = "a section" if isinstance(node, dict) else "a list"
        raise CaseError([f"{key.text}: {what}, not one value (name one of its items)"])
    if isinstance(node, str) or isinstance(node, bool) or node is None:
        return node, None
    return node, None if unit is None else udunits(unit)
