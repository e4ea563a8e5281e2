"""model/compile_lines and compile_buoy: names -> physics objects, frames, tables read in units.

References: scipy's Rotation for the roll/pitch/yaw convention (A = R_z(yaw) R_y(pitch)
R_x(roll), scipy's intrinsic "ZYX"); the hull-frame definition of the schema (points from the
keel, G at centre_of_gravity above it); exact unit factors; the submerged-weight definition
w = (m - rho pi d^2/4) g.
"""

from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tetherdyn.cable import ExternalEnd, FixedEnd, PolynomialLaw, SinusoidalMotion, TableLaw
from tetherdyn.enums import CableFormulation, IntegrationScheme
from tetherdyn.errors import InputError
from tetherdyn.io.case import validate_case
from tetherdyn.model.compile import (
    BuoyAttachedEnd,
    compile_buoy,
    compile_lines,
    compile_solver,
    initial_attachment_positions,
)

FT = 0.3048
LBF = 0.45359237 * 9.80665

BASE = {
    "environment": {"depth": 50.0},
    "line_types": {"rope": {"diameter": 0.1, "mass_per_length": 10.0, "cdn": 1.2, "cdt": 0.02,
                            "can": 1.0, "law": {"kind": "elastic", "ea": 1e7}}},
    "lines": [{"name": "leg", "line_type": "rope", "length": 60.0,
               "start": {"kind": "anchor", "position": [-30, 0, -50]},
               "end": {"kind": "buoy", "point": "bottom"}}],
    "buoy": {"mass": 500.0, "shape": {"kind": "spheroid", "diameter": 2.0, "height": 1.2},
             "centre_of_gravity": 0.4, "inertia": {"axial": 100.0, "transverse": 80.0},
             "attachment_points": {"top": [0, 0, 1.2], "bottom": [0.3, 0.2, 0.05]},
             "drag_axial": 1.0, "drag_transverse": 1.0,
             "added_mass": {"source": "lamb_spheroid", "submerged": True},
             "initial_position": [1.0, 2.0, -0.3],
             "initial_orientation": {"roll": 12, "pitch": -25, "yaw": 140}},
}


def _case(data=BASE, base_dir=None):
    return validate_case(copy.deepcopy(data), base_dir=base_dir)


def test_orientation_and_attachment_points_match_scipy():
    case = _case()
    spec = compile_buoy(case)
    rot = Rotation.from_euler("ZYX", [140, -25, 12], degrees=True)  # yaw, pitch, roll
    x, y, z, w = rot.as_quat()  # scipy: scalar last
    q = np.array(spec.initial_orientation)
    q_ref = np.array([w, x, y, z]) * np.sign(w) * np.sign(q[0])
    # 1e-12: two closed-form evaluations of the same rotation, float rounding only.
    np.testing.assert_allclose(q, q_ref, rtol=0, atol=1e-12)
    # body frame = hull frame - (0, 0, centre_of_gravity); G at initial_position
    assert spec.keel_z == pytest.approx(-0.4, rel=1e-15)
    np.testing.assert_allclose(spec.attachment_points[1], (0.3, 0.2, 0.05 - 0.4), atol=1e-15)
    pos = initial_attachment_positions(case.buoy)
    ref = np.array([1.0, 2.0, -0.3]) + rot.apply([0.3, 0.2, 0.05 - 0.4])
    np.testing.assert_allclose(pos["bottom"], ref, rtol=0, atol=1e-12)


def test_buoy_end_is_an_external_end_at_the_attachment_point():
    case = _case()
    (line,) = compile_lines(case)
    assert isinstance(line.start, FixedEnd)
    assert isinstance(line.end, ExternalEnd) and isinstance(line.end, BuoyAttachedEnd)
    assert (line.end.attachment, line.end.point) == (1, "bottom")
    rot = Rotation.from_euler("ZYX", [140, -25, 12], degrees=True)
    ref = np.array([1.0, 2.0, -0.3]) + rot.apply([0.3, 0.2, -0.35])
    np.testing.assert_allclose(line.end.position_at(0.0), ref, atol=1e-12)  # rounding only


def test_weight_computed_from_mass_diameter_and_water_density():
    data = copy.deepcopy(BASE)
    data["environment"]["water_density"] = 1000.0
    (line,) = compile_lines(_case(data))
    assert line.line_type.weight_per_length is None
    expected = (10.0 - 1000.0 * math.pi * 0.1**2 / 4.0) * 9.81
    assert line.line_type.weight(1000.0, 9.81) == pytest.approx(expected, rel=1e-14)


def test_table_law_from_csv_in_kilonewtons(tmp_path: Path):
    (tmp_path / "law.csv").write_text("# rope test\neps,T_kN\n0.0,0\n0.01,50\n0.03,200\n")
    data = copy.deepcopy(BASE)
    data["line_types"]["rope"]["law"] = {"kind": "table", "file": "law.csv",
                                         "strain_column": "eps", "tension_column": "T_kN",
                                         "units": {"tension": "kN"}}
    (line,) = compile_lines(_case(data, tmp_path))
    law = line.line_type.law
    assert isinstance(law, TableLaw)
    np.testing.assert_allclose(law.strain, [0.0, 0.01, 0.03], rtol=1e-15)
    np.testing.assert_allclose(law.tension, [0.0, 50e3, 200e3], rtol=1e-14)  # exact kN


def test_us_polynomial_and_tabulated_end_from_csv(tmp_path: Path):
    (tmp_path / "motion.csv").write_text("t,x,y,z\n0,1,0,-2\n1,2,0,-2\n")
    data = copy.deepcopy(BASE)
    data["units"] = "US"
    # 2 slug: the base case's 500 (kg) read as slug would sink the buoy, a case error
    data["buoy"]["mass"] = 2.0
    data["environment"]["depth"] = 100.0
    data["line_types"]["rope"]["law"] = {"kind": "polynomial", "coefficients": [100, 10, 1]}
    data["lines"][0]["end"] = {"kind": "tabulated", "file": "motion.csv",
                               "units": {"x": "m"}}  # x in metres, y and z in feet
    (line,) = compile_lines(_case(data, tmp_path))
    assert isinstance(line.line_type.law, PolynomialLaw)
    # exact lbf factor
    np.testing.assert_allclose(line.line_type.law.coeffs, [100 * LBF, 10 * LBF, LBF],
                               rtol=1e-12)
    np.testing.assert_allclose(line.end.position_at(0.5), [1.5, 0.0, -2 * FT], rtol=1e-12)


def test_sinusoidal_end_and_solver_codes():
    data = copy.deepcopy(BASE)
    data["lines"][0]["end"] = {"kind": "sinusoidal", "center": [0, 0, -10],
                               "amplitude": [2, 0, 0], "period": 8, "phase": 90}
    data["solver"] = {"alpha": 0.6, "buoy_scheme": "abm4", "formulation": "small_angle"}
    case = _case(data)
    (line,) = compile_lines(case)
    assert isinstance(line.end, SinusoidalMotion)
    # phase 90 deg: at t = 0 the end is at center + amplitude (sin 90 deg = 1)
    np.testing.assert_allclose(line.end.position_at(0.0), [2.0, 0.0, -10.0], atol=1e-12)
    s = compile_solver(case)
    assert (s.alpha, s.buoy_scheme, s.formulation) == (0.6, IntegrationScheme.ABM4,
                                                        CableFormulation.SMALL_ANGLE)
    assert s.time_step is None and s.statics_tolerance == 1e-10


def test_line_scheme_and_force_interpolation_reach_the_settings():
    data = copy.deepcopy(BASE)
    data["solver"] = {"line_scheme": "bdf2", "force_interpolation": "parabolic"}
    s = compile_solver(_case(data))
    assert (s.line_scheme, s.force_interpolation) == ("bdf2", "parabolic")
    # defaults: the automatic line scheme and force interpolation
    s = compile_solver(_case(copy.deepcopy(BASE)))
    assert (s.line_scheme, s.force_interpolation) == ("auto", "auto")


def test_automatic_line_scheme_is_bdf2_on_a_seabed_and_newmark_without():
    from tetherdyn.model.simulation import prepare_run

    data = copy.deepcopy(BASE)
    data["solver"] = {"initial_state": "as_given"}
    data["environment"].pop("seabed", None)
    assert prepare_run(_case(data)).settings.line_scheme == "newmark"
    data["environment"]["seabed"] = {"stiffness": "3e4 N/m^2"}
    run = prepare_run(_case(data))
    assert run.settings.line_scheme == "bdf2" and run.options.line_scheme == "bdf2"


def test_n_segments_reaches_the_coupled_run():
    from tetherdyn.model.simulation import prepare_run

    data = copy.deepcopy(BASE)
    data["solver"] = {"n_segments": 4, "initial_state": "as_given"}
    assert prepare_run(_case(data)).options.n_segments == 4
    # default: chosen per leg by the cable layer
    data["solver"] = {"initial_state": "as_given"}
    assert prepare_run(_case(data)).options.n_segments is None
    # more segments than the leg has intervals (41 points: 40) names the field and the range
    data["solver"] = {"n_segments": 41, "initial_state": "as_given"}
    with pytest.raises(InputError, match=r"solver\.n_segments.*\[1, 40\]"):
        prepare_run(_case(data))
