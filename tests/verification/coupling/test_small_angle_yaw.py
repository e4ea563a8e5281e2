"""The small-angle sphere (OSU test 5) in its head sea: a yaw neither grows nor reaches the
loads (issue 26; ``docs/theory/small-angle.md``, "The yaw of the sphere in a head sea").

References. Axisymmetry: turning an axisymmetric hull about its own axis changes none of its
loads and none of its mass and added-mass matrix, and a tether attached on the axis pulls at
the same point. Spin conservation: for such a body every moment about G is normal to its axis,
so Euler's third equation, :math:`I_a \\dot\\omega_3 = (I_t - I_t)\\,\\omega_1\\omega_2 + N_3 = 0`,
keeps the spin :math:`\\omega_3`; a yaw rate :math:`\\omega_0` given at rest turns the buoy at
that rate whatever it does in the waves' plane, yaw(t) = omega_0 t, and nothing leaves that
plane. The large-angle loop integrates those equations (Euler parameters, exact kinematics) and
is run beside the small-angle one.

When the small-angle loads took the exact rotation of theta, a yaw tilted the body axis sideways
by theta_y theta_z / 2, the yaw had a negative mean stiffness along the pitching orbit, and the
yaw of this run grew as exp(0.37 t) from t = 10 s (status runaway at t = 31 s with
omega_0 = 1e-4 rad/s); the loads then changed by 0.2 N and 0.05 N m for a yaw of 0.2 rad.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from tetherdyn.buoy.params import pack_buoy
from tetherdyn.buoy.time_loop import B_ADDED, body_array
from tetherdyn.coupling import simulate_coupled, simulate_small_angle
from tetherdyn.coupling import small_angle_kernel as S
from tetherdyn.io.case import example_path, read_case_data, validate_case
from tetherdyn.model.simulation import PreparedRun, prepare_run
from tetherdyn.waves.field import G

NAME = "osu_sphere_test5"
RAMP = 10.0         # s, wave ramp (bundled: 30 s)
DURATION = 40.0     # s simulated
OMEGA0 = 1e-4       # rad/s, seeded yaw rate (body axis z')


def _prepare(formulation: str, name: str = NAME) -> PreparedRun:
    """The bundled case ``name`` with the wave ramp :data:`RAMP` and ``formulation``."""
    data = read_case_data(example_path(name))
    data["environment"]["waves"]["ramp"] = f"{RAMP} s"
    data["solver"]["formulation"] = formulation
    return prepare_run(validate_case(data, base_dir=example_path(name).parent))


def test_sphere_loads_and_mass_do_not_see_the_yaw() -> None:
    pr = _prepare("small_angle")
    bp = pack_buoy(pr.system.buoy).bp
    body = body_array(bp)[:B_ADDED].copy()
    env = pr.system.kernel_env
    ws = S.make_workspace(1)
    # a pitched, moving buoy in the full wave (after the ramp), at 12 times over one period
    v = np.array([0.3, 0.0, 0.1, 0.0, 0.5, 0.0])
    a = np.array([1.0, 0.0, 0.5, 0.0, 3.0, 0.0])
    x0 = np.array([0.05, 0.0, 0.03, 0.0, 0.12, 0.0])
    fref = float(pr.system.buoy.mass) * float(env.rpar[G])  # M g [N]
    size = float(pr.system.buoy.shape.max_radius)            # r_w [m]
    n_wet = 0
    for t in np.linspace(12.0, 15.0, 12, endpoint=False):
        S.buoy_terms(bp, body, env, x0, v, t, ws)
        r0 = ws.mass @ a - ws.loads
        n_wet += abs(ws.loads[2] + fref) > 1e-3 * fref  # buoyancy acts: the buoy is wet
        for yaw in (0.05, 0.2):
            x1 = x0.copy()
            x1[5] = yaw
            S.buoy_terms(bp, body, env, x1, v, t, ws)
            d = ws.mass @ a - ws.loads - r0
            # axisymmetry: no change but round-off in the forces; the moments keep the yaw
            # dependence of the Froude-Krylov spread moment's two-direction central-difference
            # stencil (h = r_w/2, error O((k h)^2) = 1.5e-3 of a 0.05 N m moment; measured
            # 4e-5 N m per rad, 1e-6 F_ref r_w at 0.2 rad), 1e-5 F_ref r_w allowed. The exact
            # rotation of theta changed the forces by 4e-3 F_ref, the moments by 5e-3 F_ref r_w
            assert np.max(np.abs(d[0:3])) < 1e-12 * fref, (t, yaw, d)
            assert np.max(np.abs(d[3:6])) < 1e-5 * fref * size, (t, yaw, d)
    assert n_wet >= 6  # the premise: most of the sampled states are in the water


def _seeded_run(formulation: str, name: str = NAME, omega0: float = OMEGA0):
    """``DURATION`` s of ``name`` from its static state with the spin rate ``omega0`` [rad/s]
    about the body axis z' (at rest otherwise)."""
    pr = _prepare(formulation, name)
    y0 = np.array(pr.initial.buoy_state, dtype=np.float64)
    y0[10:13] = (0.0, 0.0, omega0)  # omega' (body axes)
    simulate = simulate_small_angle if formulation == "small_angle" else simulate_coupled
    run = simulate(pr.system, pr.settings.time_step, DURATION,
                   replace(pr.options, shape_interval=DURATION), initial=y0)
    assert run.success and run.n_unconverged == 0, run.message
    return run


def _stays_in_the_waves_plane(rv: np.ndarray, pos: np.ndarray, r_w: float) -> None:
    """Sway below 1e-4 of the hull's radius ``r_w`` [m], roll below the rotation vector's
    cross term of a yawed, pitching body, max|pitch| max|yaw| (the tests give the reasons)."""
    assert np.max(np.abs(pos[:, 1])) < 1e-4 * r_w, np.max(np.abs(pos[:, 1]))
    bound = np.max(np.abs(rv[:, 1])) * np.max(np.abs(rv[:, 2]))
    assert np.max(np.abs(rv[:, 0])) < bound, (np.max(np.abs(rv[:, 0])), bound)


# about 15 s warm (two 40 s runs of 606 steps): not marked slow
@pytest.mark.parametrize("formulation", ["small_angle", "large_angle"])
def test_seeded_yaw_turns_at_its_rate_in_the_head_sea(formulation: str) -> None:
    run = _seeded_run(formulation)
    t, rv, pos = run.time, run.rotation_vector, run.position
    late = t >= DURATION - 15.0
    # the premise: the sphere pitches as in the runaway (amplitude over 5 degrees; 0.37 / s of
    # growth at 7 degrees before the fix)
    assert math.degrees(np.max(np.abs(rv[late, 1]))) > 5.0
    # spin conservation: yaw = omega_0 t. 5 %: the rotation vector's yaw of a body that spins
    # about its pitching axis differs from the spin angle at second order in the pitch
    # (0.16^2 = 2.6 %; measured 0.998-1.015 small angle, 0.998-1.033 large angle); growth at
    # 0.37 / s would exceed it 1e4 times by 40 s
    n = t > 1.0
    ratio = rv[n, 2] / (OMEGA0 * t[n])
    assert np.all(np.abs(ratio - 1.0) < 0.05), (ratio.min(), ratio.max())
    # nothing leaves the waves' plane. Sway: a spin exerts no force on the hull; 1e-4 r_w
    # allowed (measured 1e-6 r_w small angle, 1e-5 r_w large angle; 0.03 r_w by 40 s before
    # the fix). Roll: only the rotation vector's cross term theta_y theta_z / 2 of a yawed,
    # pitching body, bounded by max|pitch| max|yaw| (measured half of it in both loops)
    _stays_in_the_waves_plane(rv, pos, 13.5 / 2 * 0.0254)  # sphere radius [m] (case file)


# The spar (OSU test 44): an elongated hull, transverse inertia 41 times the axial one. With
# omega = theta' in the dynamics (the yaw rate a turn about the global z axis) its yaw grew from
# round-off to 15 degrees in the 99 s case and a seeded yaw rate ran away; the dynamics now use
# the attitude's own rates (docs/theory/small-angle.md, "The yaw of the spar in a head sea").
SPAR = "osu_spar_test44"
SPAR_OMEGA0 = 1e-4  # rad/s, seeded spin rate (body axis z')


# about 10 s warm (two 40 s runs of 606 steps): not marked slow
@pytest.mark.parametrize("formulation", ["small_angle", "large_angle"])
def test_spar_seeded_yaw_turns_at_its_rate_in_the_head_sea(formulation: str) -> None:
    run = _seeded_run(formulation, SPAR, SPAR_OMEGA0)
    t, rv, pos = run.time, run.rotation_vector, run.position
    late = t >= DURATION - 15.0
    # the premise: the spar pitches as in the 99 s case (10 degrees)
    assert math.degrees(np.max(np.abs(rv[late, 1]))) > 8.0
    # spin conservation, yaw = omega_0 t; 5 % as for the sphere (the rotation vector's yaw
    # of a spinning body pitched by 0.18 rad differs from the spin angle at second order,
    # 0.18^2 = 3 %; measured 0.995-1.000 small angle, 0.997-1.000 large angle; before the fix
    # the small-angle ratio reached -16)
    n = t > 1.0
    ratio = rv[n, 2] / (SPAR_OMEGA0 * t[n])
    assert np.all(np.abs(ratio - 1.0) < 0.05), (ratio.min(), ratio.max())
    # nothing leaves the waves' plane: sway below 1e-4 r_w (measured 6e-6 r_w in both), roll
    # below the rotation vector's cross term of a yawed, pitching body, as for the sphere
    # (measured 0.43 of the bound in both)
    _stays_in_the_waves_plane(rv, pos, 6.35 / 2 * 0.0254)  # spar radius [m] (case file)
