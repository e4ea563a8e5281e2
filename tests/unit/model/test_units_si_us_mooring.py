"""Units of the line_types / lines / buoy / solver sections: a US case resolves like its SI twin.

References: exact definitions of the US customary units (NIST SP 811): 1 ft = 0.3048 m,
1 lbf = 0.45359237 kg * 9.80665 m/s^2, 1 slug = 1 lbf s^2/ft, 1 in = 1/12 ft, 1 deg = pi/180 rad.
The SI twin below is written with those factors; nothing in it comes from tetherdyn.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from tetherdyn.io.case import validate_case
from tetherdyn.model.compile import compile_buoy, compile_lines, compile_seabed

FT = 0.3048
IN = FT / 12.0
LBF = 0.45359237 * 9.80665
SLUG = LBF / FT
DEG = math.pi / 180.0

US_CASE = """
units: US
environment:
  depth: 11.3
  water_density: 1.99
  gravity: 32.2
  seabed: {stiffness: 2000, damping: 30, friction: 0.4, friction_velocity: 0.05, slope: 2}
line_types:
  rubber:
    diameter: 0.013
    mass_per_length: 2.87e-4
    weight_per_length: 0.00072
    cdn: 1.2
    cdt: 0.03
    can: 1.0
    law: {kind: polynomial, coefficients: [3.15, -0.6, 0.1], max_strain: 5}
  rope:
    diameter: 0.05
    mass_per_length: 0.002
    cdn: 1.0
    cdt: 0.02
    can: 1.0
    law: {kind: table, strain: [0.01, 0.05], tension: [20, 150]}
lines:
  - name: tether
    line_type: rubber
    length: 2.42
    n_points: 31
    start: {kind: anchor, position: [0, 0, -10.3]}
    end: {kind: buoy, point: keel}
  - name: pull
    line_type: rope
    length: 3.0
    start: {kind: sinusoidal, center: [1, 0, -5], amplitude: [0.5, 0, 0.1], period: 3,
            phase: 90}
    end: {kind: tabulated, table: [[0, 3, 0, -4], [2, 3.5, 0, -4]]}
buoy:
  mass: 0.531
  shape: {kind: profile, points: [[0, 0], [0.2, 0.4], [1.0, 0.5625], [1.125, 0]]}
  centre_of_gravity: 6.75 in
  inertia: {axial: 0.08, transverse: 0.09}
  attachment_points: {keel: [0, 0, 0], side: [0.5, 0, 0.9]}
  drag_axial: 0.5
  drag_transverse: 0.6
  added_mass: {source: user, C_A11: 0.5, C_A22: 0.5, C_A33: 0.5, C_A26: -0.5, C_A66: 0.044,
               reference_z: 0.56, reference_volume: 0.3, scaling: constant}
  concentrated_loads:
    - {kind: sinusoidal, point: [0, 0, 1.0], force: [0, 0, 1], amplitude: [2, 0, 0],
       period: 3, phase: 30}
    - {kind: table, point: [0, 0, 0.5], table: [[0, 0, 0, 0], [10, 1, 0, 0]], frame: body}
  wind_loads:
    - {point: [0, 0, 1.1], velocity: [20, 0, 0], area: 0.5, air_density: 0.00238}
  initial_position: [0, 0, 0.1]
  initial_orientation: {roll: 5, pitch: 10, yaw: 20}
solver: {time_step: 0.066, duration: 99, substeps: 50}
output: {interval: 0.066}
"""

SI_CASE = f"""
units: SI
environment:
  depth: {11.3 * FT!r}
  water_density: {1.99 * SLUG / FT**3!r}
  gravity: {32.2 * FT!r}
  seabed: {{stiffness: {2000 * LBF / FT**2!r}, damping: {30 * LBF / FT**2!r}, friction: 0.4,
            friction_velocity: {0.05 * FT!r}, slope: 2}}
line_types:
  rubber:
    diameter: {0.013 * FT!r}
    mass_per_length: {2.87e-4 * SLUG / FT!r}
    weight_per_length: {0.00072 * LBF / FT!r}
    cdn: 1.2
    cdt: 0.03
    can: 1.0
    law: {{kind: polynomial, coefficients: [{3.15 * LBF!r}, {-0.6 * LBF!r}, {0.1 * LBF!r}],
           max_strain: 5}}
  rope:
    diameter: {0.05 * FT!r}
    mass_per_length: {0.002 * SLUG / FT!r}
    cdn: 1.0
    cdt: 0.02
    can: 1.0
    law: {{kind: table, strain: [0.01, 0.05], tension: [{20 * LBF!r}, {150 * LBF!r}]}}
lines:
  - name: tether
    line_type: rubber
    length: {2.42 * FT!r}
    n_points: 31
    start: {{kind: anchor, position: [0, 0, {-10.3 * FT!r}]}}
    end: {{kind: buoy, point: keel}}
  - name: pull
    line_type: rope
    length: {3.0 * FT!r}
    start: {{kind: sinusoidal, center: [{1 * FT!r}, 0, {-5 * FT!r}],
             amplitude: [{0.5 * FT!r}, 0, {0.1 * FT!r}], period: 3, phase: 90}}
    end: {{kind: tabulated, table: [[0, {3 * FT!r}, 0, {-4 * FT!r}],
                                    [2, {3.5 * FT!r}, 0, {-4 * FT!r}]]}}
buoy:
  mass: {0.531 * SLUG!r}
  shape: {{kind: profile, points: [[0, 0], [{0.2 * FT!r}, {0.4 * FT!r}],
                                   [{1.0 * FT!r}, {0.5625 * FT!r}], [{1.125 * FT!r}, 0]]}}
  centre_of_gravity: {6.75 * IN!r}
  inertia: {{axial: {0.08 * SLUG * FT**2!r}, transverse: {0.09 * SLUG * FT**2!r}}}
  attachment_points: {{keel: [0, 0, 0], side: [{0.5 * FT!r}, 0, {0.9 * FT!r}]}}
  drag_axial: 0.5
  drag_transverse: 0.6
  added_mass: {{source: user, C_A11: 0.5, C_A22: 0.5, C_A33: 0.5, C_A26: -0.5, C_A66: 0.044,
               reference_z: {0.56 * FT!r}, reference_volume: {0.3 * FT**3!r},
               scaling: constant}}
  concentrated_loads:
    - {{kind: sinusoidal, point: [0, 0, {1.0 * FT!r}], force: [0, 0, {LBF!r}],
        amplitude: [{2 * LBF!r}, 0, 0], period: 3, phase: 30}}
    - {{kind: table, point: [0, 0, {0.5 * FT!r}], table: [[0, 0, 0, 0], [10, {LBF!r}, 0, 0]],
        frame: body}}
  wind_loads:
    - {{point: [0, 0, {1.1 * FT!r}], velocity: [{20 * FT!r}, 0, 0], area: {0.5 * FT**2!r},
        air_density: {0.00238 * SLUG / FT**3!r}}}
  initial_position: [0, 0, {0.1 * FT!r}]
  initial_orientation: {{roll: 5, pitch: 10, yaw: 20}}
solver: {{time_step: 0.066, duration: 99, substeps: 50}}
output: {{interval: 0.066}}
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


def _case(text):
    return validate_case(yaml.safe_load(text))


def test_us_mooring_case_resolves_like_si():
    us, si = _case(US_CASE).resolved(), _case(SI_CASE).resolved()
    us.pop("units")
    si.pop("units")
    fu, fs = _flat(us), _flat(si)
    assert fu.keys() == fs.keys()
    for k in fu:
        if isinstance(fu[k], float):
            # 1e-12 relative: both sides are one or two float multiplications by exact factors.
            assert fu[k] == pytest.approx(fs[k], rel=1e-12, abs=1e-15), k
        else:
            assert fu[k] == fs[k], k


def test_us_values_against_definitions():
    case = _case(US_CASE)
    # Tolerances 1e-12 relative: exact unit definitions, float rounding only.
    sb = case.environment.seabed
    assert sb.stiffness == pytest.approx(2000 * LBF / FT**2, rel=1e-12)
    assert sb.slope == pytest.approx(2 * DEG, rel=1e-12)  # angles: degrees in US too
    law = case.line_types["rubber"].law
    assert law.coefficients == pytest.approx([3.15 * LBF, -0.6 * LBF, 0.1 * LBF], rel=1e-12)
    assert case.buoy.centre_of_gravity == pytest.approx(6.75 * IN, rel=1e-12)
    assert case.buoy.inertia.axial == pytest.approx(0.08 * SLUG * FT**2, rel=1e-12)
    assert case.buoy.initial_orientation.yaw == pytest.approx(20 * DEG, rel=1e-12)
    assert case.solver.time_step == 0.066  # seconds in both systems


def test_compiled_objects_agree_between_systems():
    us, si = _case(US_CASE), _case(SI_CASE)
    bu, bs = compile_buoy(us), compile_buoy(si)
    # 1e-12: the same SI numbers went into both (exact factors); the physics is deterministic.
    np.testing.assert_allclose(bu.inertia, bs.inertia, rtol=1e-12)
    np.testing.assert_allclose(bu.attachment_points, bs.attachment_points, rtol=1e-12,
                               atol=1e-15)
    assert bu.keel_z == pytest.approx(-6.75 * IN, rel=1e-12)
    assert bu.concentrated_loads[0].omega == pytest.approx(2 * math.pi / 3, rel=1e-12)
    for a, b in zip(compile_lines(us), compile_lines(si), strict=True):
        assert a.name == b.name and a.n_points == b.n_points
        assert a.length == pytest.approx(b.length, rel=1e-12)
        assert a.line_type.weight(1025.0, 9.81) == pytest.approx(b.line_type.weight(1025.0, 9.81),
                                                                  rel=1e-12)
        np.testing.assert_allclose(a.start.position_at(0.7), b.start.position_at(0.7),
                                   rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(a.end.position_at(1.3), b.end.position_at(1.3), rtol=1e-12,
                                   atol=1e-15)
    assert compile_seabed(us).stiffness == pytest.approx(compile_seabed(si).stiffness, rel=1e-12)
