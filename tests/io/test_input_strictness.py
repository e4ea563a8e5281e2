"""Strict input: no value changed silently, no traceback, no hang (issue #25, defects 1, 3, 4).

One row per defect: the bundled example ``osu_sphere_test5`` (US units) with one value written
the hostile way. Each row must fail with :class:`CaseError` within a time bound, name the key
path and the value in its message, and give exit 2 with that message (no traceback) through
``tetherdyn check`` and ``tetherdyn run``. Then the inputs that must keep working: every bundled
example, common unit strings, and the YAML 1.2 reading of numbers (``017`` is 17).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import pytest
from pydantic_core import PydanticCustomError
from tests._peers.time_limit import time_limit

from tetherdyn.cli.main import main
from tetherdyn.io.case import CaseError, example_names, example_path, load_case
from tetherdyn.io.yaml_strict import LIMITS, parse_case_text
from tetherdyn.model.units import (
    ACCELERATION,
    ANGLE,
    DENSITY,
    DIMENSIONLESS,
    FORCE,
    FOUNDATION_DAMPING,
    FREQUENCY,
    LENGTH,
    MOMENT_OF_INERTIA,
    PRESSURE,
    VELOCITY,
    Dimension,
    to_si,
)

FT, IN, SLUG, LBF = 0.3048, 0.0254, 14.593902937206364, 4.4482216152605
DEG = math.pi / 180.0
#: Seconds a rejected case may take to load (a warm load takes about 0.03 s).
TIME_BOUND = 5.0

BASE = example_path("osu_sphere_test5").read_text(encoding="utf-8")


def line_of(start: str, text: str = BASE) -> int:
    """Number (from 1) of the first line of ``text`` that starts with ``start``."""
    return next(i for i, line in enumerate(text.splitlines(), 1) if line.startswith(start))


ENV_LINE, DEPTH_LINE = line_of("environment:"), line_of("  depth:")
END_LINE = BASE.count("\n") + 1
POSITION_LINE = line_of("      position: [0, 0, -10.3]")


def sub(old: str, new: str, text: str = BASE) -> str:
    """``text`` with the single occurrence of ``old`` replaced by ``new``."""
    assert text.count(old) == 1, f"{old!r} occurs {text.count(old)} times"
    return text.replace(old, new)


def _bomb() -> str:
    """Ten anchors, each a list of ten aliases of the one before: 10^10 values expanded."""
    lines = ["lol0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    for i in range(1, 10):
        lines.append(f"lol{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 10) + "]")
    return "\n".join(lines) + "\n"


@dataclass(frozen=True)
class Row:
    """A hostile input: the case text, the key path and value the message must name, and the
    reason it must give."""

    id: str
    text: Callable[[], str]
    key: str
    value: str
    reason: str


ROWS = [
    # -- defect 1: values that changed silently ---------------------------------------------
    Row("typographic-minus", lambda: sub("[0, 0, -10.3]", "[0, 0, \u221210.3]"),
        "lines[0].start.position[2]", "'\u221210.3'", "U+2212 MINUS SIGN"),
    Row("typographic-minus-with-unit", lambda: sub("[0, 0, -10.3]", '[0, 0, "\u221210.3 ft"]'),
        "lines[0].start.position[2]", "'\u221210.3 ft'", "write '-'"),
    Row("typographic-minus-angle", lambda: sub("heading: 0 ", "heading: \u221290 deg "),
        "environment.waves.heading", "'\u221290 deg'", "U+2212"),
    Row("unicode-unit-symbol", lambda: sub("length: 2.42 ft", "length: 343 \u339c"),
        "lines[0].length", "'343 \u339c'", "U+339C SQUARE MM"),
    Row("two-numbers", lambda: sub("length: 2.42 ft", "length: 1 2 m"),
        "lines[0].length", "'1 2 m'", "a second number '2'"),
    Row("sexagesimal", lambda: sub("depth: 11.3", "depth: 190:20:30"),
        "environment.depth", "'190:20:30'", "base 60"),
    Row("hexadecimal", lambda: sub("depth: 11.3", "depth: 0x1F"),
        "environment.depth", "'0x1F'", "hexadecimal"),
    Row("octal-explicit", lambda: sub("depth: 11.3", "depth: 0o17"),
        "environment.depth", "'0o17'", "octal"),
    Row("underscore", lambda: sub("depth: 11.3", "depth: 1_1"),
        "environment.depth", "'1_1'", "'_'"),
    Row("decimal-comma", lambda: sub("length: 2.42 ft", "length: 2,42 ft"),
        "lines[0].length", "'2,42 ft'", "','"),
    Row("duplicate-section", lambda: BASE + "environment:\n  depth: 5\n",
        "environment", "duplicate key", f"first at line {ENV_LINE}, again at line {END_LINE}"),
    Row("duplicate-key", lambda: sub("  depth: 11.3", "  depth: 11.3\n  depth: 5"),
        "environment.depth", "duplicate key",
        f"first at line {DEPTH_LINE}, again at line {DEPTH_LINE + 1}"),
    # -- defect 3: tracebacks ------------------------------------------------------------------
    Row("401-digit-integer", lambda: sub("depth: 11.3", "depth: " + "9" * 401),
        "environment.depth", "'" + "9" * 40, "401 digits"),
    Row("401-digit-count", lambda: sub("n_points: 31", "n_points: " + "9" * 401),
        "lines[0].n_points", "'" + "9" * 40, "401 digits"),
    Row("nested-parentheses", lambda: sub("length: 2.42 ft",
                                          'length: "2.42 ' + "(" * 3000 + "ft" + ")" * 3000 + '"'),
        "lines[0].length", "'2.42 (((", "longer than 200 characters"),
    Row("shallow-parentheses", lambda: sub("length: 2.42 ft", "length: 2.42 ((((ft))))"),
        "lines[0].length", "'2.42 ((((ft))))'", "nested more than 3 deep"),
    Row("nested-lists", lambda: sub("[0, 0, -10.3]", "[" * 1000 + "]" * 1000),
        "lines[0].start.position[0][0]", "nested deeper than 32 levels", f"line {POSITION_LINE}"),
    Row("int-tag-text", lambda: sub("n_points: 31", "n_points: !!int 'abc'"),
        "lines[0].n_points", "'abc'", "decimal integer"),
    Row("float-tag-text", lambda: sub("depth: 11.3", "depth: !!float 'x1'"),
        "environment.depth", "'x1'", "decimal number"),
    Row("foreign-tag", lambda: sub("depth: 11.3", "depth: !!binary aGVsbG8="),
        "environment.depth", "'!!binary'", "not accepted"),
    Row("nan-load", lambda: sub("  drag_axial: 0.5",
                                "  concentrated_loads:\n    - {kind: constant, point: [0, 0, 0], "
                                "force: [.nan, 0, 0]}\n  drag_axial: 0.5"),
        "buoy.concentrated_loads[0].force[0]", "nan", "not a finite force"),
    Row("inf-quantity", lambda: sub("length: 2.42 ft", "length: 1e999 ft"),
        "lines[0].length", "'1e999 ft'", "not a finite length"),
    Row("self-alias", lambda: sub("[0, 0, -10.3]", "&p [0, 0, *p]"),
        "lines[0].start.position", "alias inside the value of its own anchor",
        f"line {POSITION_LINE}"),
    # -- defect 4: hangs -----------------------------------------------------------------------
    Row("power-tower", lambda: sub("length: 2.42 ft", "length: 9**9**9"),
        "lines[0].length", "'9**9**9'", "expected a unit name, found '**'"),
    Row("power-tower-with-unit", lambda: sub("time_step: 0.066 s", "time_step: 9**9**9 s"),
        "solver.time_step", "'9**9**9 s'", "found '**'"),
    Row("underflow-to-zero", lambda: sub("time_step: 0.066 s", "time_step: 1e-400 s"),
        "solver.time_step", "'1e-400 s'", "too small for a double-precision number"),
    Row("alias-bomb", lambda: _bomb() + sub("[0, 0, -10.3]", "*l9"),
        "lol", "more than 100000 values once the aliases are expanded", "(line"),
    Row("100000-digit-number", lambda: sub("depth: 11.3", "depth: " + "9" * 100_000),
        "environment.depth", "'" + "9" * 40, "100000 digits"),
    Row("100000-digit-string", lambda: sub("length: 2.42 ft", f'length: "{"9" * 100_000} ft"'),
        "lines[0].length", "'" + "9" * 40, "at most 10000 are accepted"),
    Row("huge-file", lambda: BASE + ("# " + "x" * 98 + "\n") * 11_000,
        "case.yaml", " bytes", "a case file may have at most 1048576 bytes"),
]


@pytest.fixture(scope="module", autouse=True)
def _warm() -> None:
    """Create the unit registry once, so that the time bounds measure the loading alone."""
    load_case("osu_sphere_test5")


@pytest.mark.parametrize("row", ROWS, ids=[r.id for r in ROWS])
def test_hostile_input_is_a_clean_error(row: Row, tmp_path: Path, capsys) -> None:
    path = tmp_path / "case.yaml"
    path.write_text(row.text(), encoding="utf-8")
    t0 = time.perf_counter()
    with time_limit(3 * TIME_BOUND), pytest.raises(CaseError) as info:
        load_case(path)
    elapsed = time.perf_counter() - t0
    assert elapsed < TIME_BOUND, f"{row.id}: {elapsed:.2f} s"
    text = str(info.value)
    assert row.key in text and row.value in text and row.reason in text, text

    # The command line: exit 2, the message on stderr, no traceback. The case was rejected
    # above, so `run` stops at loading and simulates nothing.
    for argv in (["check", "-q", str(path)], ["run", str(path), "-o", str(tmp_path / "o.nc")]):
        with time_limit(3 * TIME_BOUND):
            assert main(argv) == 2
        cap = capsys.readouterr()
        assert "Traceback" not in cap.out + cap.err
        assert row.key in cap.err and row.reason in cap.err
    assert not (tmp_path / "o.nc").exists()


def test_unit_field_of_a_record_rejects_a_power_tower(tmp_path: Path) -> None:
    """A unit alone (a wave record's column unit) goes through the same grammar."""
    src = example_path("record_example")
    (tmp_path / "record_example.csv").write_bytes(
        src.with_name("record_example.csv").read_bytes())
    path = tmp_path / "case.yaml"
    path.write_text(sub("units: {time: s,", "units: {time: '9**9**9',",
                        src.read_text(encoding="utf-8")), encoding="utf-8")
    with time_limit(3 * TIME_BOUND), pytest.raises(CaseError) as info:
        load_case(path)
    assert "environment.waves.units.time: '9**9**9'" in str(info.value)


# -- what keeps working -------------------------------------------------------------------------

@pytest.mark.parametrize("name", example_names())
def test_bundled_example_loads(name: str) -> None:
    assert load_case(name).source is not None


@pytest.mark.parametrize(
    ("text", "dim", "expected"),
    [
        ("2.5 ft", LENGTH, 2.5 * FT),
        ("1e-3 m/s", VELOCITY, 1e-3),
        ("30 deg", ANGLE, 30 * DEG),
        ("9.81 m/s^2", ACCELERATION, 9.81),
        ("1025 kg/m**3", DENSITY, 1025.0),
        ("1025 kg/m³", DENSITY, 1025.0),
        ("1.99 slug/ft^3", DENSITY, 1.99 * SLUG / FT**3),
        ("-10.3 ft", LENGTH, -10.3 * FT),
        ("+3 m", LENGTH, 3.0),
        (".5 m", LENGTH, 0.5),
        ("2.42ft", LENGTH, 2.42 * FT),
        ("13.5 in", LENGTH, 13.5 * IN),
        ("5/16 in", LENGTH, 5 / 16 * IN),
        ("1/7", DIMENSIONLESS, 1 / 7),
        ("5 %", DIMENSIONLESS, 0.05),
        ("30°", ANGLE, 30 * DEG),
        ("3 µm", LENGTH, 3e-6),
        ("10\u00a0m", LENGTH, 10.0),  # a no-break space is a space
        ("0.05 Hz", FREQUENCY, 0.05),
        ("1.5 1/s", FREQUENCY, 1.5),
        ("5/s", FREQUENCY, 5.0),
        ("10 kN", FORCE, 1e4),
        ("3 lbf", FORCE, 3 * LBF),
        ("200 GPa", PRESSURE, 2e11),
        ("1e4 N*s/m^2", FOUNDATION_DAMPING, 1e4),
        ("1e4 N * s / m^2", FOUNDATION_DAMPING, 1e4),
        ("1 kg/(m*s^2)", PRESSURE, 1.0),
        ("0.2 slug*ft^2", MOMENT_OF_INERTIA, 0.2 * SLUG * FT**2),
        ("1 m^(-2)*m^3", LENGTH, 1.0),
        ("2.5", LENGTH, 2.5 * FT),  # a number in a string is a bare number (US: ft)
        (17, LENGTH, 17 * FT),
    ],
)
def test_common_unit_strings(text: str | int, dim: Dimension, expected: float) -> None:
    # 1e-12 relative: exact unit definitions, float rounding only.
    assert to_si(text, dim, "US") == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("text", ["5 m/m", "3 kg m", "3 m^2^2", "m", "", "5 1", "1/0",
                                  "nan m", "- 3 m", "3 per", "1.2.3 m", "1 m\u22121"])
def test_other_strings_are_errors_with_a_reason(text: str) -> None:
    with pytest.raises(PydanticCustomError) as info:
        to_si(text, LENGTH, "SI")
    assert info.value.message()


def test_yaml_numbers_follow_yaml_1_2() -> None:
    data = parse_case_text("a: 017\nb: 1e3\nc: .5\nd: 0x1F\ne: 190:20:30\nf: yes\ng: 2001-12-14\n"
                           "h: -.inf\ni: ~\nj: TRUE\n1: k\n")
    assert data == {"a": 17, "b": 1000.0, "c": 0.5, "d": "0x1F", "e": "190:20:30", "f": "yes",
                    "g": "2001-12-14", "h": -math.inf, "i": None, "j": True, "1": "k"}
    assert isinstance(data["a"], int) and isinstance(data["b"], float)


def test_leading_zero_depth_is_decimal(tmp_path: Path) -> None:
    path = tmp_path / "case.yaml"
    path.write_text(sub("depth: 11.3", "depth: 017"), encoding="utf-8")
    assert load_case(path).environment.depth == pytest.approx(17 * FT, rel=1e-12)  # not 15 ft


def test_aliases_within_the_limit_still_work() -> None:
    data = parse_case_text("p: &p [1, 2, 3]\nq: *p\n")
    assert data == {"p": [1, 2, 3], "q": [1, 2, 3]}
    assert LIMITS.max_nodes >= 10_000 and LIMITS.max_depth >= 16
