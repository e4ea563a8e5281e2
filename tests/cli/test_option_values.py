"""Quantity options (``--dt``, ``--duration``, ``--at``) read as strictly as case-file values
(issue 25): every bad value is exit code 2 with the option, the value and what is allowed,
never a traceback nor a value changed silently (``float()`` took ``1_000``, ``１０``, ``٣``)."""

from __future__ import annotations

import pytest

from tetherdyn.cli._common import quantity_option, shown_value
from tetherdyn.cli.main import main
from tetherdyn.io.errors import CaseError
from tetherdyn.model.units import LENGTH, TIME, to_si

CASE = "osu_sphere_test5"
ALLOWED = "e.g. '3 s', '0.5 min'"

#: (what, option value, a fragment of the reason).
BAD = [
    ("empty", "", "empty"),
    ("a word", "fast", "starts with a number"),
    ("nan", "nan", "starts with a number"),
    ("infinity", "1e999", "not a finite time"),
    ("too large once in SI", "1e308 min", "not a finite time"),
    ("digit separators", "1_000", "'_' is not accepted"),
    ("full-width digits", "１０", "FULLWIDTH DIGIT ONE"),
    ("Arabic-Indic digit", "٣", "ARABIC-INDIC DIGIT THREE"),
    ("typographic minus", "−3 s", "not the ASCII minus sign"),
    ("hexadecimal", "0x10", "hexadecimal"),
    ("two numbers", "1 2 s", "a second number"),
    ("a length", "10 m", "expected a time"),
    ("a power tower", "9**9**9", "expected a unit name"),
    ("a NUL byte", "\x00", "starts with a number"),
    ("5000 digits", "1" * 5000, "longer than 200 characters"),
    ("3000 parentheses", "(" * 3000 + "1 s" + ")" * 3000, "longer than 200 characters"),
]


@pytest.mark.parametrize(("value", "reason"), [pytest.param(v, r, id=w) for w, v, r in BAD])
def test_a_bad_value_names_the_option_the_value_and_what_is_allowed(value: str,
                                                                    reason: str) -> None:
    with pytest.raises(CaseError) as exc:
        quantity_option(value, TIME, "SI", "--dt")
    (msg,) = exc.value.messages
    assert msg.startswith(f"--dt: {shown_value(value)}: "), msg
    assert reason in msg and ALLOWED in msg, msg
    assert len(msg) < 400  # a long value is cut in the message


def test_good_values_are_read_as_before() -> None:
    # a bare number is the number in the case's unit system, as float() then to_si read it
    assert quantity_option("130", TIME, "SI", "--dt") == 130.0
    assert quantity_option("2 min", TIME, "SI", "--duration") == 120.0
    assert quantity_option("3", LENGTH, "US", "--at") == to_si(3.0, LENGTH, "US")
    assert quantity_option("-2.5e-1 ft", LENGTH, "SI", "--at") == to_si(-0.25, LENGTH, "US")


@pytest.mark.parametrize("argv", [
    ["run", CASE, "--dt", "1_000", "--no-progress"],
    ["run", CASE, "--duration", "１０ s", "--no-progress"],
    ["waves", CASE, "--at", "0,0,9**9**9", "--duration", "10 s"],
    ["waves", CASE, "--at", "0,0,0", "--duration", "nan"],
], ids=["run --dt", "run --duration", "waves --at", "waves --duration"])
def test_the_commands_exit_2_without_a_traceback(argv: list[str], capsys) -> None:
    assert main(argv) == 2
    err = capsys.readouterr().err
    option = next(a for i, a in enumerate(argv) if a.startswith("--")
                  and argv[i + 1] in ("1_000", "１０ s", "0,0,9**9**9", "nan"))
    assert f"{option}: " in err and "e.g." in err
    assert "Traceback" not in err
