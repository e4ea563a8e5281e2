"""Small-angle against large-angle formulation in small waves on the bundled OSU spar (test 44)
and disc (test 59) cases (issue: both agree within 2 % of the range for wave slopes under about
2 degrees; the sphere is in ``test_small_angle_coupled.py``).

Reference: the large-angle loop (thesis 3.5-3.7) is an independent algorithm run side by side:
Euler parameters instead of a rotation vector, exact attachment-point kinematics instead of the
linearized s' + theta x s' (2.19), the buoy integrated separately with predictor-corrector
sub-steps (Heun, 20 / 50 per cable step) and coupled to the line kinematically (velocity
matching), where the small-angle loop solves buoy and line monolithically by Newton with one
trapezoidal Newmark step. The two share only the load kernels (hydrostatics, drag, Froude-Krylov,
added-mass coefficients) and the line step, so agreement tests the small-angle equations, their
time discretization and the Newton coupling, not a copy of themselves.

The bundled cases are run through the model API (case file -> ``prepare_run``, the formulation
chosen by ``solver.formulation``) with the wave height lowered to 0.45 ft, a 10 s ramp instead
of 30 s, and 40 s simulated; the last 15 s (five wave periods) are compared.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.optimize import brentq

from tetherdyn.coupling import simulate_coupled, simulate_small_angle
from tetherdyn.io.case import example_path, read_case_data, validate_case
from tetherdyn.model.simulation import PreparedRun, prepare_run

FT = 0.3048            # m per ft (exact)
HEIGHT = 0.45          # ft, reduced wave height (bundled: 2.5 ft)
DURATION = 40.0        # s simulated
RAMP = 10.0            # s, wave ramp (bundled: 30 s)
T_COMPARE = 25.0       # s, start of the compared window (after the ramp and start transient)
TOL = 1e-5             # line and coupling tolerance of both loops (bundled: 1e-3)


def _prepare(name: str, formulation: str) -> PreparedRun:
    data = read_case_data(example_path(name))
    waves = data["environment"]["waves"]
    waves["height"] = HEIGHT
    waves["ramp"] = f"{RAMP} s"
    data["solver"]["formulation"] = formulation
    data["solver"]["tolerance"] = TOL
    data["solver"]["coupling_tolerance"] = TOL
    return prepare_run(validate_case(data, base_dir=example_path(name).parent))


def _run(name: str, formulation: str):
    pr = _prepare(name, formulation)
    dt = pr.settings.time_step
    options = replace(pr.options, shape_interval=DURATION)
    simulate = simulate_coupled if formulation == "large_angle" else simulate_small_angle
    run = simulate(pr.system, dt, DURATION, options, initial=pr.initial)
    assert run.success and run.n_unconverged == 0, run.message
    return run


def _max_wave_slope(name: str) -> float:
    """pi H / L [rad] with L from the linear dispersion relation omega^2 = g k tanh(k h)."""
    data = read_case_data(example_path(name))
    env = data["environment"]
    g, depth = env["gravity"] * FT, env["depth"] * FT
    omega = 2.0 * math.pi / env["waves"]["period"]
    k = brentq(lambda k: g * k * math.tanh(k * depth) - omega**2, 1e-6, 100.0)
    return 0.5 * HEIGHT * FT * k  # pi H / L = k H / 2


def _series(run) -> dict[str, np.ndarray]:
    return {"heave": run.position[:, 2], "surge": run.position[:, 0],
            "pitch": run.rotation_vector[:, 1],
            "anchor tension": np.linalg.norm(run.tension[:, 0, 0], axis=1),
            "buoy tension": np.linalg.norm(run.tension[:, 0, 1], axis=1)}


# measured max |small - large| / range(large) over the last 15 s, in %, with the small-angle
# mass matrix rotated with theta (T M_b T^T). With the matrix in body axes taken as global the
# spar was at heave 1.05, surge 0.99, pitch 0.77, tensions 1.07 (last
# 20 s): the tilted anisotropic added mass (C_A11 0.039 against C_A22 0.939) gave a mean
# set-down of 0.4 mm (0.26 % of the heave range) and a second harmonic in heave
MEASURED = {
    "osu_spar_test44": "heave 0.48, surge 0.23, pitch 0.49, anchor / buoy tension 0.53 / 0.52",
    "osu_disc_test59": "heave 0.04, surge 0.20, pitch 0.11, anchor / buoy tension 0.07 / 0.07",
}


# about 10 s per case warm (two 40 s runs): not marked slow
@pytest.mark.parametrize("name", sorted(MEASURED))
def test_small_waves_agree_with_large_angle(name: str) -> None:
    # precondition of the claim: the maximum wave slope pi H / L is under 2 degrees
    # (T 3 s on 3.44 m: L = 13.07 m, slope 1.89 degrees)
    assert math.degrees(_max_wave_slope(name)) < 2.0
    la, sa = _run(name, "large_angle"), _run(name, "small_angle")
    np.testing.assert_allclose(sa.time, la.time, atol=1e-9)
    n = int(np.searchsorted(la.time, T_COMPARE))
    a, b = _series(sa), _series(la)
    for key in a:
        rng = np.ptp(b[key][n:])
        diff = np.max(np.abs(a[key][n:] - b[key][n:])) / rng
        # 2 % of the range (issue). Measured: see MEASURED. What is left is mostly the time
        # discretization: the trapezoidal Newmark step at dt 0.066 s (21 steps per wave
        # period; (omega dt)^2 / 12 = 0.16 %) against the large-angle's Heun sub-steps; halving
        # dt halves the amplitude differences (spar heave amplitude ratio 1.0018 -> 1.0002,
        # pitch 1.005 -> 1.0015); the rest is second order in theta (linearized tether arm,
        # no gyroscopic term; pitch amplitude 1.7 degrees). Both tolerances at 1e-5 so that
        # neither loop's iteration error shows (at the bundled 1e-3 the spar's pitch
        # difference moves by 0.3 % of the range)
        assert diff < 2e-2, (key, diff)
