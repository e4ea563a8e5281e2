"""Property-based fuzzing of case files: every mutated bundled example either loads or raises a
clean input error, quickly, and never with a changed meaning (issue #25).

Each example is a bundled case with one mutation (:func:`mutations`): a scalar replaced by a
random text, number or unicode string; a quantity written the hostile way (a typographic minus,
a compatibility unit symbol such as ``㎜``, two numbers, YAML 1.1 octal, hex or base-60
numbers, a power tower, deep parentheses, nan); a duplicated key; deep nesting; a huge number;
an alias bomb. Loading and validating (:func:`tetherdyn.io.case.load_case`, what ``tetherdyn
check`` and ``run`` do first; no wave model is compiled and nothing is simulated) must

* succeed or raise :class:`~tetherdyn.errors.InputError` (``CaseError``), nothing else;
* finish within :data:`TIME_BOUND` seconds (a hard alarm stops a hang);
* not change a value silently: when a mutated quantity is accepted, it must mean what its ASCII
  equivalent means (``"10\\u00a0m"`` is ``"10 m"``); a mutation with no such equivalent
  (``"1 2 m"``, ``0x1F``, a duplicated key) must be rejected.

``TETHERDYN_FUZZ_EXAMPLES=2000`` runs more cases; ``TETHERDYN_FUZZ_REPORT=fuzz.json`` writes
the tally (cases tried, accepted, clean errors, tracebacks, hangs, silent changes, slowest
case) there and reports instead of stopping at the first bad case.
"""

from __future__ import annotations

import json
import math
import os
import re
import time
import unicodedata
from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass
from datetime import timedelta
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from tests._peers.time_limit import Hang, time_limit

from tetherdyn.errors import InputError
from tetherdyn.io.case import example_names, example_path, load_case

#: Seconds one case may take to load and validate (a warm load takes about 0.03 s).
TIME_BOUND = 5.0
#: Seconds after which a case counts as a hang and is stopped.
HARD_LIMIT = 30.0
N_EXAMPLES = int(os.environ.get("TETHERDYN_FUZZ_EXAMPLES", "200"))
REPORT = os.environ.get("TETHERDYN_FUZZ_REPORT")

EXAMPLES = {name: example_path(name).read_text(encoding="utf-8") for name in example_names()}
_NUMERIC = re.compile(r"[-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?"
                      r"(?: ?[A-Za-z][A-Za-z0-9/*^]*)?\Z")
#: Compatibility characters for units (NFKC: mm, cm, km, kg, Hz, m2, m∕s, dB).
_COMPAT_UNITS = ["\u339c", "\u339d", "\u339e", "\u338f", "\u3390", "\u33a1", "\u33a7",
                 "\u33c8"]
_SUPERSCRIPT = str.maketrans({"\u00b2": "^2", "\u00b3": "^3", "\u00b9": "^1"})


@dataclass(frozen=True)
class Span:
    """A scalar of an example: where its text is, and whether it is a key or a number."""

    start: int
    end: int
    text: str
    is_key: bool
    numeric: bool
    line_start: int  # index of the first character of its line
    block_key: bool  # a key alone at the start of its line (block style)


def _spans(text: str) -> list[Span]:
    root = yaml.compose(text, Loader=yaml.SafeLoader)
    out: list[Span] = []

    def add(node: Any, is_key: bool) -> None:
        a, b = node.start_mark.index, node.end_mark.index
        s = text[a:b]
        line_start = text.rfind("\n", 0, a) + 1
        block = is_key and text[line_start:a].strip() == ""
        out.append(Span(a, b, s, is_key, not is_key and bool(_NUMERIC.match(s)), line_start,
                        block))

    def walk(node: Any) -> None:
        if isinstance(node, yaml.ScalarNode):
            add(node, False)
        elif isinstance(node, yaml.SequenceNode):
            for child in node.value:
                walk(child)
        elif isinstance(node, yaml.MappingNode):
            for k, v in node.value:
                add(k, True)
                walk(v)

    walk(root)
    return out


SPANS = {name: _spans(text) for name, text in EXAMPLES.items()}


@dataclass(frozen=True)
class Mutation:
    """One mutated example: its text, and the ASCII text of the same meaning if there is one.

    ``equivalent`` is ``"same"`` when no meaning is claimed (random numbers, deep nesting),
    ``None`` when the mutation has no meaning and must be rejected, else the text of the case
    with the ASCII form of the mutated value, which must validate to the same case.
    """

    example: str
    family: str
    text: str
    value: str
    equivalent: str | None


def _splice(text: str, span: Span, new: str) -> str:
    return text[:span.start] + new + text[span.end:]


def _ascii_form(value: str) -> str | None:
    """The ASCII text a unicode quantity means, or ``None`` (no such form)."""
    s = value.translate(_SUPERSCRIPT).replace("\u00b0", " deg").replace("\u00b5", "u")
    s = s.replace("\u03bc", "u")
    s = "".join(" " if c.isspace() and not c.isascii() else c for c in s)
    return s if s.isascii() else None


def _hostile(value: str, draw: Any) -> tuple[str, str, str | None]:
    """A hostile form of the quantity ``value``: (family, text, ASCII text of its meaning)."""
    m = re.match(r"([-+]?)([0-9.eE+-]+?)( ?)([A-Za-z][A-Za-z0-9/*^]*)?\Z", value)
    assert m is not None
    sign, num, space, unit = m.group(1), m.group(2), m.group(3), m.group(4) or ""
    body = num + space + unit
    families = ["minus", "dash", "compat-unit", "two-numbers", "leading-zero", "hex", "octal",
                "sexagesimal", "underscore", "fullwidth", "nbsp", "superscript", "power-tower",
                "parentheses", "nan", "comma"]
    family = draw(st.sampled_from(families))
    neg = "-" if sign != "-" else ""
    if family in ("minus", "dash"):
        c = "\u2212" if family == "minus" else "\u2013"
        return family, f'"{c}{body}"', f'"-{body}"' if sign != "-" else f'"{body}"'
    if family == "compat-unit":
        sym = draw(st.sampled_from(_COMPAT_UNITS))
        text = f"{sign}{num} {sym}"
        norm = unicodedata.normalize("NFKC", text)
        return family, f'"{text}"', f'"{norm}"' if norm.isascii() else None
    if family == "two-numbers":
        return family, f"{sign}{num} {draw(st.integers(0, 99))} {unit}".strip(), None
    if family == "leading-zero":
        zeros = "0" * draw(st.integers(1, 3))
        return family, f"{sign}{zeros}{body}", f"{sign}{body}"
    if family == "hex":
        return family, f"{sign}0x{draw(st.integers(0, 4095)):X}", None
    if family == "octal":
        return family, f"{sign}0o{draw(st.integers(0, 511)):o}", None
    if family == "sexagesimal":
        return family, f"{sign}{draw(st.integers(1, 300))}:{draw(st.integers(0, 59)):02d}:30", None
    if family == "underscore":
        return family, f"{sign}1_{draw(st.integers(0, 999)):03d}", None
    if family == "fullwidth":
        text = sign + num.translate({ord(c): 0xFF10 + int(c) for c in "0123456789"}) + space + unit
        return family, f'"{text}"', f'"{unicodedata.normalize("NFKC", text)}"'
    if family == "nbsp":
        return family, f'"{sign}{num}\u00a0{unit}"', f'"{sign}{num} {unit}"'
    if family == "superscript":
        if unit.endswith(("^2", "^3")):
            sup = "\u00b2" if unit.endswith("^2") else "\u00b3"
            return family, f'"{sign}{num}{space}{unit[:-2]}{sup}"', f'"{value}"'
        return family, f'"{sign}{num} m\u00b2"', f'"{sign}{num} m^2"'
    if family == "power-tower":
        return family, f"9**9**9 {unit}".strip(), None
    if family == "parentheses":
        n = draw(st.sampled_from([1, 2, 3, 4, 50, 3000]))
        u = unit or "m"
        return family, f'"{sign}{num} {"(" * n}{u}{")" * n}"', f'"{sign}{num} {u}"'
    if family == "comma":
        comma = num.replace(".", ",") if "." in num else num + ",5"
        return family, f'"{sign}{comma}{space}{unit}"', None
    return family, draw(st.sampled_from([".nan", ".inf", "-.inf", "1e999", f"{neg}1e400 m"])), None


def _bomb(levels: int) -> str:
    lines = ["lol0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    for i in range(1, levels):
        lines.append(f"lol{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 10) + "]")
    return "\n".join(lines) + "\n"


@st.composite
def mutations(draw: Any) -> Mutation:
    """A bundled example with one mutation (see the module docstring)."""
    name = draw(st.sampled_from(sorted(EXAMPLES)))
    text = EXAMPLES[name]
    spans = SPANS[name]
    values = [s for s in spans if not s.is_key]
    numeric = [s for s in values if s.numeric]
    family = draw(st.sampled_from(
        ["hostile", "hostile", "hostile", "text", "text-raw", "number", "digits", "deep",
         "duplicate", "bomb", "key"]))
    if family == "hostile":
        span = draw(st.sampled_from(numeric))
        fam, new, eq = _hostile(span.text, draw)
        return Mutation(name, fam, _splice(text, span, new), new,
                        None if eq is None else _splice(text, span, eq))
    if family in ("text", "text-raw"):
        span = draw(st.sampled_from(values))
        s = draw(st.text(max_size=40))
        new = json.dumps(s, ensure_ascii=False) if family == "text" else s
        eq: str | None = "same"
        if span.numeric:  # a quantity field: accepted only with an ASCII meaning
            form = _ascii_form(s)
            quoted = json.dumps(form) if family == "text" else form
            eq = None if form is None else _splice(text, span, str(quoted))
        return Mutation(name, family, _splice(text, span, new), new, eq)
    if family == "number":
        span = draw(st.sampled_from(values))
        x = draw(st.one_of(st.integers(-(10**120), 10**120), st.floats(allow_nan=True,
                                                                      allow_infinity=True)))
        new = repr(x) if isinstance(x, int) else draw(st.sampled_from(
            [repr(x), f"{x:e}", f'"{x!r} m"']))
        return Mutation(name, family, _splice(text, span, new), new, "same")
    if family == "digits":
        span = draw(st.sampled_from(values))
        n = draw(st.sampled_from([1, 20, 99, 100, 101, 401, 5000, 100_000]))
        form = draw(st.sampled_from(["{d}", "-{d}", "0.{d}", "{d}e3", '"{d} m"', "1e{d}"]))
        new = form.format(d="9" * n)
        return Mutation(name, family, _splice(text, span, new), new[:40], "same")
    if family == "deep":
        span = draw(st.sampled_from(values))
        n = draw(st.sampled_from([1, 2, 30, 31, 32, 33, 100, 1000, 5000]))
        opener, closer = draw(st.sampled_from([("[", "]"), ("{a: ", "}")]))
        new = opener * n + "1" + closer * n
        return Mutation(name, family, _splice(text, span, new), f"{opener}x{n}", "same")
    if family == "duplicate":
        keys = [s for s in spans if s.block_key]
        span = draw(st.sampled_from(keys))
        indent = text[span.line_start:span.start]
        new_line = f"{indent}{span.text}: {draw(st.sampled_from(['1', 'x', '{}', '[1]']))}\n"
        mutated = text[:span.line_start] + new_line + text[span.line_start:]
        return Mutation(name, family, mutated, span.text, None)
    if family == "bomb":
        levels = draw(st.integers(2, 10))
        span = draw(st.sampled_from(values))
        return Mutation(name, family, _bomb(levels) + _splice(text, span, f"*l{levels - 1}"),
                        f"bomb {levels}", "same")
    span = draw(st.sampled_from([s for s in spans if s.is_key]))
    new = json.dumps(draw(st.text(min_size=1, max_size=20)), ensure_ascii=False)
    return Mutation(name, "key", _splice(text, span, new), new, "same")


def _load(folder: Path, example: str, text: str) -> Any:
    """Load ``text`` as the file ``<example>.yaml`` in ``folder`` (so a record file resolves)."""
    path = folder / f"{example}.yaml"
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    return load_case(path)


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, float) and isinstance(b, float):
        return a == b or (math.isnan(a) and math.isnan(b)) or math.isclose(a, b, rel_tol=1e-12)
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, list | tuple) and isinstance(b, list | tuple):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    return bool(a == b)


def classify(m: Mutation, folder: Path) -> tuple[str, float, str]:
    """The outcome of one mutated case: (kind, seconds, detail).

    ``kind`` is ``accepted``, ``clean_error``, ``traceback``, ``hang`` or ``silent_change``.
    """
    t0 = time.perf_counter()
    try:
        with time_limit(HARD_LIMIT):
            case = _load(folder, m.example, m.text)
    except InputError:
        kind, detail, case = "clean_error", "", None
    except Hang as exc:
        return "hang", time.perf_counter() - t0, str(exc)
    except Exception as exc:  # what the test looks for
        return "traceback", time.perf_counter() - t0, f"{type(exc).__name__}: {exc}"[:300]
    else:
        kind, detail = "accepted", ""
    elapsed = time.perf_counter() - t0
    if elapsed > TIME_BOUND:
        return "hang", elapsed, f"{elapsed:.1f} s"
    if case is not None and m.equivalent != "same":
        if m.equivalent is None:
            return "silent_change", elapsed, f"accepted {m.value!r} ({m.family})"
        try:
            with time_limit(HARD_LIMIT):
                ref = _load(folder, m.example, m.equivalent)
        except InputError:
            return "silent_change", elapsed, f"{m.value!r} accepted, its ASCII form is not"
        if not _same(case.model_dump(), ref.model_dump()):
            return "silent_change", elapsed, f"{m.value!r} ({m.family}) differs from ASCII"
    return kind, elapsed, detail


TALLY: Counter[str] = Counter()
FAMILIES: Counter[str] = Counter()
WORST: dict[str, Any] = {"seconds": 0.0, "case": ""}
BAD: list[str] = []


@pytest.fixture(scope="module")
def folder(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """A folder with the record file the ``record_example`` case reads; the tally at the end."""
    d = tmp_path_factory.mktemp("fuzz")
    csv = example_path("record_example").with_name("record_example.csv")
    (d / "record_example.csv").write_bytes(csv.read_bytes())
    load_case(example_path("osu_sphere_test5"))  # the unit registry, before the clock runs
    yield d
    if REPORT:
        Path(REPORT).write_text(json.dumps({"tried": sum(TALLY.values()), **TALLY,
                                            "slowest": WORST, "bad": BAD[:50],
                                            "families": dict(sorted(FAMILIES.items()))},
                                           indent=1))


@settings(max_examples=N_EXAMPLES, derandomize=True, database=None,
          deadline=None if REPORT else timedelta(seconds=TIME_BOUND), print_blob=False,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                 HealthCheck.large_base_example])
@given(m=mutations())
def test_mutated_examples_load_or_fail_cleanly(folder: Path, m: Mutation) -> None:
    kind, seconds, detail = classify(m, folder)
    TALLY[kind] += 1
    FAMILIES[f"{m.family}: {kind}"] += 1
    if seconds > WORST["seconds"]:
        WORST.update(seconds=round(seconds, 3), case=f"{m.example} {m.family} {m.value[:40]!r}")
    if kind in ("traceback", "hang", "silent_change"):
        BAD.append(f"{kind}: {m.example} {m.family} {m.value[:60]!r}: {detail}")
        if not REPORT:
            raise AssertionError(f"{kind}: {m.example} ({m.family}) {m.value[:80]!r}: {detail}")
