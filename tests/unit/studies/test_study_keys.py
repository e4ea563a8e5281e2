"""Key paths into a case (``tetherdyn.studies.keys``): parsed as the error messages write them,
set in a copy of the parsed file, read back from the validated case in SI with the unit."""

from __future__ import annotations

import math

import pytest

from tetherdyn.io.case import example_path, read_case_data, validate_case
from tetherdyn.io.errors import CaseError
from tetherdyn.studies.keys import key_quantity, parse_key, udunits, with_value

CASE = "osu_sphere_test5"


def _case(data):
    path = example_path(CASE)
    return validate_case(data, base_dir=path.parent, source=str(path))


def test_parse_key_reads_names_and_list_items():
    assert parse_key("environment.waves.height").parts == ("environment", "waves", "height")
    assert parse_key("lines[0].length").parts == ("lines", 0, "length")
    key = parse_key("line_types.rubber_tube.law.coefficients[1]")
    assert key.parts == ("line_types", "rubber_tube", "law", "coefficients", 1)
    for bad in ("", "a..b", "lines[x].length", "waves.height=2", "a b", "[0]"):
        with pytest.raises(CaseError, match="not a key path"):
            parse_key(bad)


def test_with_value_copies_and_creates_missing_sections():
    data = read_case_data(example_path(CASE))
    out = with_value(data, parse_key("lines[0].length"), "3 ft")
    assert out["lines"][0]["length"] == "3 ft"
    assert data["lines"][0]["length"] == "2.42 ft"  # the original is unchanged
    out = with_value(data, parse_key("solver.statics.tolerance"), 1e-9)
    assert out["solver"]["statics"] == {"tolerance": 1e-9}
    with pytest.raises(CaseError, match=r"lines\[2\]: no such item \(lines has 1\)"):
        with_value(data, parse_key("lines[2].length"), 1.0)
    with pytest.raises(CaseError, match="environment.depth is not a mapping"):
        with_value(data, parse_key("environment.depth.x"), 1.0)


def test_key_quantity_is_the_validated_value_in_si():
    data = read_case_data(example_path(CASE))
    case = _case(with_value(data, parse_key("environment.waves.height"), "2 ft"))
    assert key_quantity(case, parse_key("environment.waves.height")) == (
        pytest.approx(0.6096, abs=1e-12), "m")
    assert key_quantity(case, parse_key("environment.waves.heading"))[1] == "rad"
    assert key_quantity(case, parse_key("buoy.added_mass.C_A26")) == (-0.5, "1")
    assert key_quantity(case, parse_key("lines[0].n_points")) == (31, None)
    assert key_quantity(case, parse_key("solver.formulation")) == ("large_angle", None)
    c0, unit = key_quantity(case, parse_key("line_types.rubber_tube.law.coefficients[0]"))
    assert math.isclose(c0, 3.15 * 4.4482216152605, rel_tol=1e-12) and unit == "N"
    with pytest.raises(CaseError, match="a section, not one value"):
        key_quantity(case, parse_key("environment.waves"))
    with pytest.raises(CaseError, match="not in the case"):
        key_quantity(case, parse_key("buoy.colour"))


@pytest.mark.parametrize(("shown", "expected"), [
    ("m", "m"), ("-", "1"), ("m/s^2", "m s-2"), ("kg*m^2", "kg m2"), ("kg/m^3", "kg m-3"),
    ("N*s/m^2", "N s m-2"), ("N/m", "N m-1"), ("rad", "rad")])
def test_udunits(shown: str, expected: str):
    assert udunits(shown) == expected
