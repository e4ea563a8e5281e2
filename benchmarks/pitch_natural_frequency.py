"""Pitch natural frequency of the moored sphere (OSU test 5): closed form and tetherdyn's free
decay, for ``docs/validation/pitch-natural-frequency.md``.

Run ``python benchmarks/pitch_natural_frequency.py`` (about a minute with a warm Numba
cache). Every row: the case's inputs with one change, the closed form of the page (surge and
pitch of G, the taut tether's stiffness, the mass and added-mass matrix about G) and the
frequency of a free decay from 2 degrees of pitch in calm water (interpolated zero crossings
over 12 s).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace

import numpy as np
from scipy.optimize import brentq

from tetherdyn.coupling import simulate_coupled, simulate_small_angle
from tetherdyn.io.case import example_path, read_case_data, validate_case
from tetherdyn.kinematics.orientation import quaternion_from_rotation_vector
from tetherdyn.model.simulation import prepare_run

NAME = "osu_sphere_test5"
# the case's inputs (US units: ft, slug, lbf, s), osu_sphere_test5.yaml
R = 13.5 / 2.0 / 12.0    # sphere radius [ft]
M = 0.531                # mass [slug]
RHO, G = 1.99, 32.2      # [slug/ft^3], [ft/s^2]
Z_ANCHOR = -10.3         # [ft]
I_CASE = 0.08            # transverse inertia about G [slug ft^2], ASSUMED in the case
C26, C66 = -0.5, 0.044   # the case's tuned coefficients (thesis's parametric study)
HULME_SURGE_ZERO = 0.5   # floating hemisphere, surge, zero frequency (Hulme 1982)


def closed_form(inertia: float = I_CASE, c26: float = 0.0, c66: float = 0.0,
                z_g: float = 0.0, tension: float | None = None) -> float:
    """Pitch frequency [Hz]: upper root of det(K - omega^2 M) = 0 in (surge, pitch) of G.

    ``z_g``: height of G above the sphere's centre [ft] (the tether stays at the keel, the
    buoyancy passes through the centre); ``tension``: the tether's pull [lbf] (default the net
    buoyancy of the half-immersed sphere).
    """
    vol = 2.0 / 3.0 * math.pi * R**3
    rv = RHO * vol
    t = rv * G - M * G if tension is None else tension
    length = -R - Z_ANCHOR        # keel (half immersed, G at the centre) to anchor [ft]
    a = R + z_g                   # G to keel [ft]
    k = np.array([[t / length, -a * t / length],
                  [-a * t / length, a * t * (1.0 + a / length) - rv * G * z_g]])
    a11, a15c, a55c = HULME_SURGE_ZERO * rv, rv * R * c26, rv * R * R * c66
    a15 = a15c - z_g * a11        # coefficients about the centre moved to G
    a55 = a55c - 2.0 * z_g * a15c + z_g * z_g * a11
    m = np.array([[M + a11, a15], [a15, inertia + a55]])
    lam = np.linalg.eigvals(np.linalg.solve(m, k)).real
    return math.sqrt(lam.max()) / (2.0 * math.pi)


def measured(edit: Callable[[dict], None], formulation: str = "large_angle",
             duration: float = 12.0) -> float:
    """Pitch frequency [Hz] of tetherdyn's free decay of the case changed by ``edit``."""
    path = example_path(NAME)
    data = read_case_data(path)
    data["environment"]["waves"] = {"kind": "none"}
    data["solver"]["formulation"] = formulation
    edit(data)
    pr = prepare_run(validate_case(data, base_dir=path.parent))
    y0 = np.array(pr.initial.buoy_state, dtype=np.float64)
    y0[3:7] = quaternion_from_rotation_vector([0.0, math.radians(2.0), 0.0])
    simulate = simulate_coupled if formulation == "large_angle" else simulate_small_angle
    run = simulate(pr.system, pr.settings.time_step, duration,
                   replace(pr.options, shape_interval=duration), initial=y0)
    x = run.rotation_vector[:, 1] - run.rotation_vector[:, 1].mean()
    t = run.time
    i = np.where((x[:-1] > 0) & (x[1:] <= 0))[0]
    tc = t[i] + x[i] / (x[i] - x[i + 1]) * (t[i + 1] - t[i])
    return (len(tc) - 1) / (tc[-1] - tc[0])


def physical(data: dict) -> None:
    """Hulme's closed form alone: no rotational or coupled added mass about the centre."""
    for key in ("C_A26", "C_A66"):
        data["buoy"]["added_mass"].pop(key, None)


def inertia(value: float) -> Callable[[dict], None]:
    def edit(data: dict) -> None:
        physical(data)
        data["buoy"]["inertia"]["transverse"] = value
    return edit


def raised_g(dz_in: float) -> Callable[[dict], None]:
    def edit(data: dict) -> None:
        physical(data)
        data["buoy"]["centre_of_gravity"] = f"{6.75 + dz_in} in"
    return edit


def main() -> None:
    rows = [
        ("physical added mass (C_A26 = C_A66 = 0)", physical, "large_angle", closed_form()),
        ("the case as bundled (tuned C_A26 -0.5, C_A66 0.044)", lambda d: None, "large_angle",
         closed_form(c26=C26, c66=C66)),
        ("physical, small-angle formulation", physical, "small_angle", closed_form()),
        ("as bundled, small-angle formulation", lambda d: None, "small_angle",
         closed_form(c26=C26, c66=C66)),
        ("physical, I = 0.112 slug ft^2 (thin shell)", inertia(0.112), "large_angle",
         closed_form(inertia=0.112)),
        ("physical, I = 0.2 slug ft^2", inertia(0.2), "large_angle", closed_form(inertia=0.2)),
        ("physical, G 1.745 in above the centre", raised_g(1.745), "large_angle",
         closed_form(z_g=1.745 / 12.0)),
    ]
    print(f"{'case':55s} {'formulation':12s} {'closed form':>12s} {'tetherdyn':>10s}")
    for label, edit, formulation, ref in rows:
        f = measured(edit, formulation)
        print(f"{label:55s} {formulation:12s} {ref:12.4f} {f:10.4f}")
    print("closed form, what gives 0.7 Hz (all else as the case, physical added mass):")
    print(f"  inertia {brentq(lambda i: closed_form(inertia=i) - 0.7, 0.05, 1.0):.3f} slug ft^2"
          f" (tuned coefficients: "
          f"{brentq(lambda i: closed_form(inertia=i, c26=C26, c66=C66) - 0.7, 0.05, 1.0):.3f})")
    print(f"  tether pull {brentq(lambda t: closed_form(tension=t) - 0.7, 0.1, 7.0):.2f} lbf")
    print(f"  G {12 * brentq(lambda z: closed_form(z_g=z) - 0.7, 0.0, 0.2):.2f} in above the "
          "centre")


if __name__ == "__main__":
    main()
