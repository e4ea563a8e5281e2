"""Free decay in still water against linear theory with the same added mass (validation-refs 3).

Heave: T3 = 2 pi sqrt((M + A33)/(rho g A_wp)); pitch: T5 = 2 pi sqrt((I + A55)/(rho g V GM)).
Small amplitude, drag off, frequency-independent added mass given as a user coefficient.
The brief's tolerance is 1 %; the model has no radiation damping, so the motion is undamped and
the period is measured over several cycles by interpolated zero crossings.
"""

import math

import numpy as np
import pytest

from tetherdyn.buoy.rigid_body import initial_state
from tetherdyn.buoy.shapes import Sphere, VerticalCylinder
from tetherdyn.buoy.simulate import simulate_buoy
from tetherdyn.buoy.spec import AddedMassSpec, BuoySpec
from tetherdyn.waves.field import empty_env

RHO, G = 1025.0, 9.81
ENV = empty_env(200.0, RHO, G)


def period(t, x):
    idx = np.where((x[:-1] > 0) & (x[1:] <= 0))[0]
    tc = t[idx] + x[idx] / (x[idx] - x[idx + 1]) * (t[1] - t[0])
    return (tc[-1] - tc[0]) / (len(tc) - 1)


def test_sphere_heave_period():
    r = 1.0
    vh = 2 / 3 * math.pi * r**3
    mu = 0.421890  # Hulme 1982 at the natural frequency, validation-refs 3 (KR = 1.054 934)
    am = AddedMassSpec(source="user", C_A11=mu, C_A22=0.5, C_A33=0.5, C_A26=0.0, C_A66=0.0,
                       scaling="constant", reference_volume=vh)
    spec = BuoySpec(mass=RHO * vh, shape=Sphere(r), keel_z=-r, inertia_axial=1.0,
                    inertia_transverse=1.0, added_mass=am)
    t_ref = 1.953137  # validation-refs 3, R = 1 m
    assert 2 * math.pi * math.sqrt(RHO * vh * (1 + mu) / (RHO * G * math.pi * r**2)) == \
        pytest.approx(t_ref, rel=1e-6)
    run = simulate_buoy(spec, ENV, dt=0.01, duration=10 * t_ref, scheme="heun",
                        initial_state=initial_state(position=[0, 0, 0.01 * r]))
    assert run.success and run.n_unconverged == 0
    # 1 % (brief); measured ~0.02 %: trapezoidal phase error (w dt)^2/12 ~ 9e-5 plus the
    # corrector tolerance 1e-3 and the z^3 nonlinearity of the sphere's waterplane (1e-5)
    assert period(run.time, run.position[:, 2]) == pytest.approx(t_ref, rel=1e-2)
    assert period(run.time, run.position[:, 2]) == pytest.approx(t_ref, rel=1e-3)


def test_vertical_cylinder_heave_period():
    r, d = 1.0, 10.0
    v = math.pi * r**2 * d
    a33 = RHO * 2 / 3 * math.pi * r**3  # hemisphere-of-water estimate of validation-refs 3
    am = AddedMassSpec(source="user", C_A11=a33 / (RHO * v), C_A22=1.0, C_A33=1.0, C_A26=0.0,
                       C_A66=0.0, scaling="constant", reference_volume=v)
    spec = BuoySpec(mass=RHO * v, shape=VerticalCylinder(r, 20.0), keel_z=-3.0,
                    inertia_axial=1.0e4, inertia_transverse=1.0e5, added_mass=am)
    t_ref = 6.551786  # validation-refs 3 (R = 1 m, d = 10 m, with this A33)
    run = simulate_buoy(spec, ENV, dt=0.02, duration=6 * t_ref, scheme="abm4",
                        initial_state=initial_state(position=[0, 0, 3.0 - d + 0.05]))
    assert run.success
    # 1 % (brief); the cylinder's waterplane is constant, so the heave is exactly linear and
    # only the integrator's phase error (ABM4, 330 steps/period, tol 1e-3) remains: 1e-3 ample
    assert period(run.time, run.position[:, 2] - (3.0 - d)) == pytest.approx(t_ref, rel=1e-3)


def test_spar_pitch_period():
    r, d, kg, k_gyr = 1.0, 10.0, 3.0, 3.5
    v = math.pi * r**2 * d
    mass = RHO * v
    am = AddedMassSpec(source="user", C_A11=0.0, C_A22=0.0, C_A33=0.0, C_A26=0.0, C_A66=0.0,
                       scaling="constant", reference_volume=v)
    spec = BuoySpec(mass=mass, shape=VerticalCylinder(r, 20.0), keel_z=-kg,
                    inertia_axial=0.5 * mass * r**2, inertia_transverse=mass * k_gyr**2,
                    added_mass=am)
    t_ref = 4.934020  # validation-refs 3: GM = 2.025 m, gyration radius 3.5 m, A55 = 0
    gm = d / 2 + r**2 / (4 * d) - kg
    assert 2 * math.pi * math.sqrt(mass * k_gyr**2 / (RHO * G * v * gm)) == \
        pytest.approx(t_ref, rel=1e-6)
    th = 0.01  # rad: small-angle (the restoring moment is linear in tan/sin to 3e-5)
    y0 = initial_state(position=[0, 0, kg - d],
                       quaternion=[math.cos(th / 2), 0, math.sin(th / 2), 0])
    run = simulate_buoy(spec, ENV, dt=0.01, duration=6 * t_ref, scheme="heun",
                        initial_state=y0)
    assert run.success
    # 1 % (brief); integrator phase error ~ (w dt)^2/12 ~ 1.3e-5, amplitude effects ~ th^2
    assert period(run.time, run.rotation_vector[:, 1]) == pytest.approx(t_ref, rel=1e-2)
    assert period(run.time, run.rotation_vector[:, 1]) == pytest.approx(t_ref, rel=2e-3)
