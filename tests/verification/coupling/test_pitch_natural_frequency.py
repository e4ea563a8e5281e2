"""Pitch natural frequency of the moored sphere (OSU test 5) against the closed form of
``docs/validation/pitch-natural-frequency.md``.

Closed form: surge x of G and pitch theta of a sphere with G at its centre, the tether at the
keel (a radius R below G), half immersed. Buoyancy passes through the centre, so only the
taut tether restores: pulling with T towards the anchor a stretched length L below the keel,
it gives the stiffness matrix

    K = [[T/L, -R T/L], [-R T/L, R T (1 + R/L)]]

(the keel's sideways shift x - R theta over the pendulum length L, and the arm R of the
pull). The mass matrix about G is [[M + A11, A15], [A15, I + A55]] with Hulme's zero-frequency
surge coefficient of a floating hemisphere, A11 = 0.5 rho V (Hulme 1982, J. Fluid Mech. 121),
and the case's C_A26, C_A66 (A15 = rho V r_w C_A26, A55 = rho V r_w^2 C_A66); the pitch
frequency is the upper root of det(K - omega^2 M) = 0. Inputs from the bundled case (mass,
diameter, inertia, anchor, water density, gravity, coefficients) and T = rho g V - M g.

Measured (below): a free decay from 2 degrees of pitch in calm water with the large-angle loop,
the frequency from interpolated zero crossings over 8 s.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from tetherdyn.coupling import simulate_coupled
from tetherdyn.io.case import example_path, read_case_data, validate_case
from tetherdyn.kinematics.orientation import quaternion_from_rotation_vector
from tetherdyn.model.simulation import PreparedRun, prepare_run
from tetherdyn.waves.field import RHO, G

NAME = "osu_sphere_test5"
HULME_SURGE_ZERO = 0.5  # Hulme (1982): floating hemisphere, surge, zero frequency, per rho V
PITCH0 = math.radians(2.0)
DURATION = 8.0  # s: 9 periods at 1.13 Hz, 12 at 1.53 Hz


def _prepare(added_mass: str) -> PreparedRun:
    data = read_case_data(example_path(NAME))
    data["environment"]["waves"] = {"kind": "none"}
    data["solver"]["formulation"] = "large_angle"
    if added_mass == "physical":  # the closed form's sphere: no rotational added mass
        for key in ("C_A26", "C_A66"):
            data["buoy"]["added_mass"].pop(key, None)
    return prepare_run(validate_case(data, base_dir=example_path(NAME).parent))


def closed_form(pr: PreparedRun) -> float:
    """Pitch natural frequency [Hz] of the module docstring from the prepared case's inputs."""
    buoy, leg, env = pr.system.buoy, pr.system.legs[0], pr.system.kernel_env
    rho, g = float(env.rpar[RHO]), float(env.rpar[G])
    r = float(buoy.shape.max_radius)
    vol = 2.0 / 3.0 * math.pi * r**3
    tension = rho * g * vol - buoy.mass * g
    length = (pr.initial.position[2] - r) - float(np.asarray(leg.anchor)[2])
    k = np.array([[tension / length, -r * tension / length],
                  [-r * tension / length, r * tension * (1.0 + r / length)]])
    am = buoy.added_mass
    c26 = am.C_A26 or 0.0
    c66 = am.C_A66 or 0.0
    a15 = rho * vol * r * c26
    m = np.array([[buoy.mass + HULME_SURGE_ZERO * rho * vol, a15],
                  [a15, buoy.inertia_transverse + rho * vol * r * r * c66]])
    lam = np.linalg.eigvals(np.linalg.solve(m, k)).real
    return math.sqrt(lam.max()) / (2.0 * math.pi)


def _crossing_frequency(t: np.ndarray, x: np.ndarray) -> float:
    x = x - x.mean()
    i = np.where((x[:-1] > 0) & (x[1:] <= 0))[0]
    tc = t[i] + x[i] / (x[i] - x[i + 1]) * (t[i + 1] - t[i])
    return (len(tc) - 1) / (tc[-1] - tc[0])


# about 5 s warm (two 8 s runs of 121 steps): not marked slow
@pytest.mark.parametrize("added_mass", ["physical", "case"])
def test_free_decay_pitch_frequency_matches_the_closed_form(added_mass: str) -> None:
    pr = _prepare(added_mass)
    buoy = pr.system.buoy
    r = float(buoy.shape.max_radius)
    # premises of the closed form: G at the sphere's centre, the tether at the keel, the
    # sphere half immersed at rest (within 1 % of its radius), the anchor below the keel
    assert buoy.keel_z == pytest.approx(-r, rel=1e-9)
    np.testing.assert_allclose(buoy.attachment_points[0], (0.0, 0.0, -r), atol=1e-9 * r)
    assert abs(pr.initial.position[2]) < 1e-2 * r
    np.testing.assert_allclose(np.asarray(pr.system.legs[0].anchor)[:2], 0.0, atol=1e-9)
    if added_mass == "case":  # the case keeps the thesis's tuned coefficients
        assert buoy.added_mass.C_A26 is not None
    y0 = np.array(pr.initial.buoy_state, dtype=np.float64)
    y0[3:7] = quaternion_from_rotation_vector([0.0, PITCH0, 0.0])
    run = simulate_coupled(pr.system, pr.settings.time_step, DURATION,
                           replace(pr.options, shape_interval=DURATION), initial=y0)
    assert run.success and run.n_unconverged == 0, run.message
    f = _crossing_frequency(run.time, run.rotation_vector[:, 1])
    # 1 %: the closed form neglects the tether's mass and added mass (7e-4 slug against
    # 0.9 slug; its first string mode is at 16 Hz, so it follows quasi-statically), the drag
    # damping (damping ratio 0.005: a shift of 1e-5), and terms of second order in the 2-degree
    # amplitude (6e-4); the run's time discretization moved it by 0.04 % between dt 0.066 and
    # 0.022 s. Measured 1.1311 / 1.1313 Hz (physical) and 1.5315 / 1.5314 Hz (case)
    assert f == pytest.approx(closed_form(pr), rel=1e-2)
