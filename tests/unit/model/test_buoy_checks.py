"""The buoy's physics checks: made by compiling the section, not by its schema, and reported
with the schema's messages in file order.

References: the message format of the case-file specification (issue #2: key path, value,
what is allowed; physics values in SI); the layer rule that specs do not import compilers.
"""

from __future__ import annotations

import copy

import pytest

from tetherdyn.io.case import CaseError, validate_case
from tetherdyn.model.buoy import BuoySection
from tetherdyn.model.checks import buoy_problems, with_section_problems

BASE = {
    "environment": {"depth": 50.0},
    "line_types": {"rope": {"diameter": 0.1, "mass_per_length": 10.0, "cdn": 1.2, "cdt": 0.02,
                            "can": 1.0, "law": {"kind": "elastic", "ea": 1e7}}},
    "lines": [{"name": "leg", "line_type": "rope", "length": 60.0,
               "start": {"kind": "anchor", "position": [-30, 0, -50]},
               "end": {"kind": "buoy", "point": "bottom"}}],
    "buoy": {"mass": 500.0, "shape": {"kind": "spheroid", "diameter": 2.0, "height": 1.2},
             "centre_of_gravity": 0.4, "inertia": {"axial": 100.0, "transverse": 80.0},
             "attachment_points": {"bottom": [0.0, 0.0, 0.0]},
             "drag_axial": 1.0, "drag_transverse": 1.0,
             "added_mass": {"source": "lamb_spheroid", "submerged": True},
             "initial_position": [0.0, 0.0, -0.3]},
}
#: G 3 m above the keel of a 1.2 m high hull (key path, value in SI, what is allowed).
CG_OUTSIDE = ("buoy.centre_of_gravity: 3 (SI): centre of gravity inside the hull: "
              "-1.2 <= keel_z <= 0 [m] (keel_z = -centre_of_gravity: G between the keel and "
              "the top of the hull)")


def _with(**changes):
    data = copy.deepcopy(BASE)
    for path, value in changes.items():
        node = data
        keys = path.split("__")
        for k in keys[:-1]:
            node = node[int(k)] if k.isdigit() else node[k]
        node[keys[-1]] = value
    return data


def _messages(data) -> list[str]:
    with pytest.raises(CaseError) as info:
        validate_case(data)
    return info.value.messages


def test_the_spec_does_not_compile_the_section():
    section = BuoySection.model_validate(_with(buoy__centre_of_gravity=3.0)["buoy"])
    assert section.centre_of_gravity == 3.0
    assert buoy_problems(section) == [CG_OUTSIDE]
    assert buoy_problems(BuoySection.model_validate(BASE["buoy"])) == []
    assert buoy_problems(None) == []


def test_physics_problem_alone():
    assert _messages(_with(buoy__centre_of_gravity=3.0)) == [CG_OUTSIDE]


def test_physics_problem_with_schema_problems_in_file_order():
    data = _with(buoy__centre_of_gravity=3.0, environment__depth=-1)
    data["solver"] = {"time_step": -1}
    assert _messages(data) == ["environment.depth: -1: must be > 0", CG_OUTSIDE,
                               "solver.time_step: -1: must be > 0"]


def test_no_physics_check_on_a_section_the_schema_rejects():
    data = _with(buoy__centre_of_gravity=3.0, buoy__mass=-1)
    assert _messages(data) == ["buoy.mass: -1: must be > 0"]
    assert with_section_problems(["x: y"], {"buoy": [1, 2]}) == ["x: y"]


def test_section_checked_in_the_case_units():
    data = _with(environment__depth="-1 m", buoy__centre_of_gravity=3.0 / 0.3048)
    data["units"] = "US"  # bare numbers in ft: G 3 m above the keel
    msgs = _messages(data)
    assert msgs[0] == "environment.depth: '-1 m': must be > 0"
    assert msgs[1].startswith("buoy.centre_of_gravity: 3 (SI): centre of gravity inside the "
                              "hull: -0.36576 <= keel_z <= 0 [m]")


def test_lines_are_checked_once_the_buoy_passes():
    bad_line = {"lines__0__line_type": "rop"}
    assert _messages(_with(buoy__centre_of_gravity=3.0, **bad_line)) == [CG_OUTSIDE]
    (msg,) = _messages(_with(**bad_line))
    assert msg.startswith("lines[0].line_type: 'rop': unknown line type; did you mean 'rope'?")
