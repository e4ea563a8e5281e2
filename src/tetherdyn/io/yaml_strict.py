"""Reading case files as YAML 1.2, strictly and within limits: :func:`parse_case_text`.

PyYAML reads YAML 1.1, whose number rules change values a user did not mean to change
(``017`` is 15, ``190:20:30`` is 685230, ``0x1F`` is 31), lets a repeated key replace the first,
and has no limits (an alias bomb of ten nested lists of ten aliases is 10^10 values). The loader
here is PyYAML's safe loader with:

* **YAML 1.2 core schema** for plain scalars: decimal integers (``017`` is 17), floats with an
  optional exponent (``1e3``, ``.5``, ``.inf``, ``.nan``), ``true``/``false``, ``null``/``~``;
  everything else is text. Hexadecimal, octal and binary (``0x1F``, ``0o17``), base 60
  (``190:20:30``), ``1_000``, ``yes``/``no``/``on``/``off`` and dates are text, which a number
  field then rejects with its own message. There are no merge keys (``<<``).
* **Keys are text**: a key is the text written (``1:`` is the key ``"1"``); a list or a mapping
  as a key is an error; a key that appears twice in one mapping is an error that names the key
  path and both lines.
* **Explicit tags** only for the core types (``!!str``, ``!!int``, ``!!float``, ``!!bool``,
  ``!!null``, ``!!seq``, ``!!map``), their values by the same rules (``!!int 'abc'`` is an
  error).
* **Limits** (:class:`Limits`): the file size, the nesting depth, the number of values once
  aliases are expanded, the digits of a number and the length of a text.

Every problem raises :class:`~tetherdyn.io.errors.CaseError` with the key path (as in the
schema messages: ``lines[0].start.position``), the line and what is allowed.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from tetherdyn.io.errors import CaseError

__all__ = ["LIMITS", "Limits", "parse_case_text"]


@dataclass(frozen=True)
class Limits:
    """Limits on a case file; a file beyond any of them is rejected with a message.

    A case file is a few kilobytes, nests about six levels and holds a few hundred values; the
    limits leave room for long tables written inline.
    """

    #: Largest file, in bytes (UTF-8).
    max_bytes: int = 1_048_576
    #: Deepest nesting of lists and mappings (the top-level mapping is level 1).
    max_depth: int = 32
    #: Most values (scalars, lists, mappings) once every alias is expanded.
    max_nodes: int = 100_000
    #: Most digits in a number (mantissa and exponent together).
    max_digits: int = 100
    #: Longest text value or key, in characters.
    max_text: int = 10_000


LIMITS = Limits()

_TAG = "tag:yaml.org,2002:"
_INT_RE = re.compile(r"[-+]?[0-9]+\Z")
_FLOAT_RE = re.compile(
    r"(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
    r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))\Z")
_BOOL_RE = re.compile(r"(?:true|True|TRUE|false|False|FALSE)\Z")
_NULL_RE = re.compile(r"(?:~|null|Null|NULL|)\Z")
_ALLOWED_TAGS = {_TAG + t for t in ("str", "int", "float", "bool", "null", "seq", "map")}


def _short(text: str, n: int = 40) -> str:
    return repr(text) if len(text) <= n else repr(text[:n]) + f"... ({len(text)} characters)"


class _LimitError(yaml.YAMLError):
    """A limit passed (found while composing or checking): the key path, line and message."""

    def __init__(self, path: str, line: int, message: str) -> None:
        super().__init__(message)
        self.path, self.line, self.message = path, line, message


class _Loader(yaml.SafeLoader):
    """PyYAML's safe loader with the YAML 1.2 core schema, text keys and a depth limit."""

    yaml_implicit_resolvers: dict[Any, Any] = {}
    limits: Limits = LIMITS

    def __init__(self, stream: str, limits: Limits) -> None:
        super().__init__(stream)
        self.limits = limits
        self._path: list[str] = []

    # -- composing: track the key path, stop at the depth limit --------------------------------

    def compose_node(self, parent: Node | None, index: Any) -> Node | None:
        if parent is None:
            label = ""
        elif isinstance(parent, SequenceNode):
            label = f"[{index}]"
        elif index is None:
            label = "(a key)"
        else:
            key = index.value if isinstance(index, ScalarNode) else "(a key)"
            label = ("." if self._path and self._path[-1] != "" else "") + str(key)[:60]
        if (self.check_event(yaml.SequenceStartEvent, yaml.MappingStartEvent)
                and len(self._path) >= self.limits.max_depth):
            mark = self.peek_event().start_mark
            raise _LimitError(
                _path_text([*self._path, label]), mark.line + 1,
                f"nested deeper than {self.limits.max_depth} levels of lists and mappings")
        self._path.append(label)
        try:
            return super().compose_node(parent, index)
        finally:
            self._path.pop()

    # -- constructing: YAML 1.2 values, keys as text ---------------------------------------------

    def construct_mapping(self, node: MappingNode, deep: bool = False) -> dict[Any, Any]:
        mapping: dict[Any, Any] = {}
        for key_node, value_node in node.value:
            mapping[key_node.value] = self.construct_object(value_node, deep=deep)
        return mapping

    def construct_yaml_int(self, node: ScalarNode) -> int:
        return int(self.construct_scalar(node), 10)

    def construct_yaml_float(self, node: ScalarNode) -> float:
        value = str(self.construct_scalar(node))
        low = value.lower()
        if low.endswith(".inf"):
            return float("-inf") if low.startswith("-") else float("inf")
        if low == ".nan":
            return float("nan")
        return float(value)

    def construct_yaml_bool(self, node: ScalarNode) -> bool:
        return str(self.construct_scalar(node)).lower() == "true"


for _tag, _regexp, _first in (
        ("bool", _BOOL_RE, "tTfF"),
        ("null", _NULL_RE, ["~", "n", "N", ""]),
        ("int", _INT_RE, "-+0123456789"),
        ("float", _FLOAT_RE, "-+0123456789."),
):
    _Loader.add_implicit_resolver(_TAG + _tag, _regexp, list(_first))
_Loader.add_constructor(_TAG + "int", _Loader.construct_yaml_int)
_Loader.add_constructor(_TAG + "float", _Loader.construct_yaml_float)
_Loader.add_constructor(_TAG + "bool", _Loader.construct_yaml_bool)


def _path_text(parts: list[str]) -> str:
    return "".join(parts) or "(top level)"


class _Checker:
    """One walk over the composed nodes, as if every alias were expanded, up to the limits.

    An anchored node is checked once; an alias of it adds the number of values and the depth
    of its expansion (memoized), so the walk is as long as the file, not as its expansion.
    """

    def __init__(self, limits: Limits) -> None:
        self.limits = limits
        self.count = 0
        self.on_path: set[int] = set()
        #: id(node) -> (values in its expansion, levels of lists and mappings in it)
        self.memo: dict[int, tuple[int, int]] = {}
        self.problems: list[str] = []

    def fail(self, path: str, node: Node, message: str) -> None:
        line = node.start_mark.line + 1
        self.problems.append(f"{path or '(top level)'}: {message} (line {line})")

    def _add(self, n: int, path: str, node: Node) -> None:
        self.count += n
        if self.count > self.limits.max_nodes:
            raise _LimitError(
                path or "(top level)", node.start_mark.line + 1,
                f"more than {self.limits.max_nodes} values once the aliases are expanded; "
                "an alias (*name) repeats its anchor's whole value")

    def _too_deep(self, path: str, node: Node) -> _LimitError:
        return _LimitError(path or "(top level)", node.start_mark.line + 1,
                           f"nested deeper than {self.limits.max_depth} levels of lists and "
                           "mappings once the aliases are expanded")

    def walk(self, node: Node, path: str, depth: int) -> tuple[int, int]:
        """Check ``node`` at ``depth`` (the top level is 1); its (values, levels)."""
        key = id(node)
        if key in self.on_path:
            raise _LimitError(path or "(top level)", node.start_mark.line + 1,
                              "an alias inside the value of its own anchor: a value cannot "
                              "contain itself")
        known = self.memo.get(key)
        if known is not None:  # an alias of a node checked already
            if depth + known[1] - 1 > self.limits.max_depth:
                raise self._too_deep(path, node)
            self._add(known[0], path, node)
            return known
        self._add(1, path, node)
        count, levels = 1, 0
        if node.tag not in _ALLOWED_TAGS:
            tag = node.tag.replace(_TAG, "!!")
            self.fail(path, node, f"the tag {tag!r} is not accepted (allowed: !!str, !!int, "
                      "!!float, !!bool, !!null, !!seq, !!map)")
        elif isinstance(node, ScalarNode):
            self.scalar(node, path)
        else:
            if depth > self.limits.max_depth:
                raise self._too_deep(path, node)
            self.on_path.add(key)
            try:
                children: list[tuple[int, int]] = []
                if isinstance(node, SequenceNode):
                    children = [self.walk(child, f"{path}[{i}]", depth + 1)
                                for i, child in enumerate(node.value)]
                elif isinstance(node, MappingNode):
                    children = self.mapping(node, path, depth)
            finally:
                self.on_path.discard(key)
            count += sum(c for c, _ in children)
            levels = 1 + max((lv for _, lv in children), default=0)
        self.memo[key] = (count, levels)
        return count, levels

    def mapping(self, node: MappingNode, path: str, depth: int) -> list[tuple[int, int]]:
        seen: dict[str, Node] = {}
        children: list[tuple[int, int]] = []
        for key_node, value_node in node.value:
            if not isinstance(key_node, ScalarNode):
                self.fail(path, key_node, "a key must be a name, not a list or a mapping")
                continue
            key = str(key_node.value)
            sub = f"{path}.{key}" if path else key
            if len(key) > self.limits.max_text:
                self.fail(path, key_node, f"a key of {len(key)} characters; at most "
                          f"{self.limits.max_text} are accepted")
                continue
            if key in seen:
                first = seen[key]
                self.problems.append(
                    f"{sub}: duplicate key: first at line {first.start_mark.line + 1}, again "
                    f"at line {key_node.start_mark.line + 1}; a key may appear once in a "
                    "mapping (merge the two or remove one)")
            else:
                seen[key] = key_node
            children.append(self.walk(value_node, sub, depth + 1))
        return children

    def scalar(self, node: ScalarNode, path: str) -> None:
        value = str(node.value)
        tag = node.tag[len(_TAG):]
        if tag in ("int", "float"):
            digits = sum(c.isdigit() for c in value)
            if digits > self.limits.max_digits:
                self.fail(path, node, f"{_short(value)}: a number of {digits} digits; at most "
                          f"{self.limits.max_digits} digits are accepted")
                return
        if len(value) > self.limits.max_text:
            self.fail(path, node, f"{_short(value)}: a text of {len(value)} characters; at most "
                      f"{self.limits.max_text} are accepted")
            return
        # A plain scalar resolved to a number, a bool or null matches its pattern already; an
        # explicit tag (!!int 'abc') may not.
        if tag == "int" and not _INT_RE.match(value):
            self.fail(path, node, f"{_short(value)}: '!!int' needs a decimal integer (like 17)")
        elif tag == "float" and not (_FLOAT_RE.match(value) or _INT_RE.match(value)):
            self.fail(path, node, f"{_short(value)}: '!!float' needs a decimal number (like "
                      "1.5 or 2e-3)")
        elif tag == "bool" and not _BOOL_RE.match(value):
            self.fail(path, node, f"{_short(value)}: '!!bool' needs true or false")
        elif tag == "null" and not _NULL_RE.match(value):
            self.fail(path, node, f"{_short(value)}: '!!null' needs null, ~ or nothing")


def parse_case_text(text: str, source: str | None = None, limits: Limits = LIMITS) -> Any:
    """The data of a case file's text, read as YAML 1.2 within ``limits``.

    Parameters
    ----------
    text : str
        The file's content.
    source : str, optional
        Name of the file, for messages.
    limits : Limits
        The limits (default :data:`LIMITS`).

    Raises
    ------
    CaseError
        For a YAML syntax error, a duplicate key, a value beyond the limits or a tag that is
        not accepted; every message names the key path (or the line) and what is allowed.
    """
    where = f"{source}: " if source else ""
    size = len(text.encode("utf-8", errors="replace"))
    if size > limits.max_bytes:
        raise CaseError([f"{where}{size} bytes; a case file may have at most "
                         f"{limits.max_bytes} bytes"], source=source)
    loader: _Loader | None = None
    try:
        loader = _Loader(text, limits)  # the reader checks the characters here
        node = loader.get_single_node()
        if node is None:
            return None
        checker = _Checker(limits)
        checker.walk(node, "", 1)
        if checker.problems:
            raise CaseError(checker.problems, source=source)
        return loader.construct_document(node)
    except _LimitError as exc:
        raise CaseError([f"{exc.path}: {exc.message} (line {exc.line})"],
                        source=source) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        at = f"line {mark.line + 1}, column {mark.column + 1}" if mark else "unknown place"
        problem = exc.problem or exc.context or "invalid YAML"
        raise CaseError([f"{where}YAML syntax error at {at}: {problem}"],
                        source=source) from None
    except yaml.YAMLError as exc:
        raise CaseError([f"{where}YAML error: {exc}"], source=source) from None
    except RecursionError:  # not reached within the limits; a message rather than a traceback
        raise CaseError([f"{where}nested too deeply to read"], source=source) from None
    finally:
        if loader is not None:
            loader.dispose()
