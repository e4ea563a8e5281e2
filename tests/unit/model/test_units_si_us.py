"""Unit handling: the same case written in SI and in US units resolves to the same SI values.

References: exact definitions of the US customary units (NIST SP 811): 1 ft = 0.3048 m,
1 lb = 0.45359237 kg, g_n = 9.80665 m/s^2, so 1 lbf = 0.45359237 * 9.80665 N and
1 slug = 1 lbf s^2/ft; 1 knot = 1852/3600 m/s; 1 deg = pi/180 rad.
"""

from __future__ import annotations

import math

import pytest
import yaml
from pydantic import BaseModel

from tetherdyn.io.case import validate_case
from tetherdyn.model.units import (
    ANGLE,
    DENSITY,
    FORCE_PER_LENGTH,
    LENGTH,
    VELOCITY,
    Heading,
    Length,
    Positive,
    to_si,
)

FT = 0.3048
LBF = 0.45359237 * 9.80665
SLUG = LBF / FT  # kg: lbf s^2 / ft
KNOT = 1852.0 / 3600.0
DEG = math.pi / 180.0

US_CASE = """
units: US
environment:
  depth: 11.3
  water_density: 1.99
  gravity: 32.2
  waves: {kind: stream_function, height: 2.5, period: 3.0, heading: 30, ramp: 30}
  current:
    kind: piecewise_linear
    heading: 45
    profile: [[0, 1.0], [-5, 0.5], [-11.3, 0.0]]
"""

SI_CASE = f"""
units: SI
environment:
  depth: {11.3 * FT!r}
  water_density: {1.99 * SLUG / FT**3!r}
  gravity: {32.2 * FT!r}
  waves: {{kind: stream_function, height: {2.5 * FT!r}, period: 3.0, heading: 30, ramp: 30}}
  current:
    kind: piecewise_linear
    heading: 45
    profile: [[0, {1.0 * FT!r}], [{-5 * FT!r}, {0.5 * FT!r}], [{-11.3 * FT!r}, 0.0]]
"""

# Explicit unit strings in an SI file override the system; mixed on purpose.
STRINGS_CASE = """
units: SI
environment:
  depth: 11.3 ft
  water_density: 1.99 slug/ft^3
  gravity: 32.2 ft/s^2
  waves: {kind: stream_function, height: 30 in, period: 3 s, heading: 0.5235987755982988 rad,
          ramp: 0.5 min}
  current:
    kind: piecewise_linear
    heading: 45 deg
    profile: [[0 ft, 1 ft/s], [-5 ft, 0.5 ft/s], [-135.6 in, 0 knot]]
"""


def _flat(d, prefix=""):
    out = {}
    if isinstance(d, dict):
        for k, v in d.items():
            out.update(_flat(v, f"{prefix}.{k}"))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            out.update(_flat(v, f"{prefix}[{i}]"))
    else:
        out[prefix] = d
    return out


def _resolved(text):
    r = validate_case(yaml.safe_load(text)).resolved()
    r.pop("units")
    return _flat(r)


@pytest.mark.parametrize("other", [SI_CASE, STRINGS_CASE], ids=["si_numbers", "unit_strings"])
def test_us_case_resolves_like_si(other):
    us, si = _resolved(US_CASE), _resolved(other)
    assert us.keys() == si.keys()
    for k in us:
        if isinstance(us[k], float):
            # 1e-12 relative: both sides are one or two float multiplications by exact factors.
            assert us[k] == pytest.approx(si[k], rel=1e-12, abs=1e-15), k
        else:
            assert us[k] == si[k], k


def test_us_values_against_definitions():
    r = validate_case(yaml.safe_load(US_CASE)).resolved()["environment"]
    # Tolerance 1e-12 relative: exact unit definitions, float rounding only.
    assert r["depth"] == pytest.approx(11.3 * FT, rel=1e-12)
    assert r["water_density"] == pytest.approx(1.99 * SLUG / FT**3, rel=1e-12)
    assert r["gravity"] == pytest.approx(32.2 * FT, rel=1e-12)
    assert r["waves"]["height"] == pytest.approx(2.5 * FT, rel=1e-12)
    assert r["waves"]["heading"] == pytest.approx(30 * DEG, rel=1e-12)  # degrees in US too
    assert r["current"]["heading"] == pytest.approx(45 * DEG, rel=1e-12)


@pytest.mark.parametrize(
    ("value", "dim", "system", "expected"),
    [
        ("2.42 ft", LENGTH, "SI", 2.42 * FT),
        (2.42, LENGTH, "US", 2.42 * FT),
        ("1 m", LENGTH, "US", 1.0),  # explicit unit overrides the system
        ("1.99 slug/ft^3", DENSITY, "SI", 1.99 * SLUG / FT**3),
        ("0.5 knot", VELOCITY, "SI", 0.5 * KNOT),
        ("30 deg", ANGLE, "SI", 30 * DEG),
        (30, ANGLE, "US", 30 * DEG),  # bare heading: degrees in both systems
        (30, ANGLE, "SI", 30 * DEG),
        ("0.00072 lbf/ft", FORCE_PER_LENGTH, "SI", 0.00072 * LBF / FT),
        ("2.5", LENGTH, "US", 2.5 * FT),  # a number in a string is a bare number
    ],
)
def test_to_si(value, dim, system, expected):
    # 1e-12 relative: exact definitions, float rounding only.
    assert to_si(value, dim, system) == pytest.approx(expected, rel=1e-12)


def test_declared_field_types_compose_and_read_context():
    class Probe(BaseModel):
        length: Positive[Length]
        heading: Heading = 0.0

    p = Probe.model_validate({"length": 10, "heading": 90}, context={"units": "US"})
    assert p.length == pytest.approx(10 * FT, rel=1e-12)  # exact factor
    assert p.heading == pytest.approx(math.pi / 2, rel=1e-12)
    assert Probe.model_validate({"length": 10}).length == 10.0  # no context: SI
