"""Limits of the coupled loop: a very heavy buoy drives its line like a prescribed motion; a buoy
without lines is a free buoy.

1. A submerged sphere 1e12 kg heavy (weight balanced by a constant concentrated load) under a
   load F1 cos(w t) moves as x = A (1 - cos w t), A = F1 / (M w^2) (closed form; the line's
   force changes that by F_line / (M w^2) ~ 1e-8 m). The tensions at both ends of its leg must
   equal those of the same line run with that motion prescribed (cable.simulate_line).
2. A buoy with no legs must reproduce simulate_buoy (same integrator, same sub-steps).
"""

import math

import numpy as np
import pytest
from tests._peers.coupling_cases import RHO, G, failures

from tetherdyn.buoy.rigid_body import initial_state
from tetherdyn.buoy.shapes import Sphere
from tetherdyn.buoy.simulate import simulate_buoy
from tetherdyn.buoy.spec import AddedMassSpec, BuoySpec, ConcentratedLoad
from tetherdyn.cable import (
    ElasticLaw,
    FixedEnd,
    LineRunOptions,
    LineType,
    SinusoidalMotion,
    simulate_line,
)
from tetherdyn.coupling import CoupledOptions, CoupledSystem, Leg, simulate_coupled
from tetherdyn.waves.environment import AiryWave, make_environment
from tetherdyn.waves.field import empty_env


def test_heavy_buoy_reproduces_prescribed_motion_line():
    big, r, zc, amp, per = 1e12, 1.0, -5.0, 1.0, 10.0
    w = 2 * math.pi / per
    vol = 4 / 3 * math.pi * r**3
    am = AddedMassSpec(source="user", C_A11=0.0, C_A22=0.0, C_A33=0.0, C_A26=0.0, C_A66=0.0,
                       scaling="constant", reference_volume=vol)
    load = ConcentratedLoad(point=(0.0, 0.0, 0.0), force=(0.0, 0.0, big * G - RHO * G * vol),
                            time="sinusoidal", amplitude=(big * w * w * amp, 0.0, 0.0), omega=w,
                            phase=math.pi / 2)
    spec = BuoySpec(mass=big, shape=Sphere(r), keel_z=-r, inertia_axial=big,
                    inertia_transverse=big, added_mass=am, attachment_points=[(0.0, 0.0, -r)],
                    concentrated_loads=[load], initial_position=(0.0, 0.0, zc))
    lt = LineType(diameter=0.04, mass_per_length=3.0, cdn=1.2, cdt=0.02, can=1.0,
                  law=ElasticLaw(1e7))
    anchor = (-40.0, 0.0, -45.0)
    env = empty_env(100.0, RHO, G)
    sysm = CoupledSystem(spec, [Leg(lt, 60.0, anchor, 0, 21)], env)
    dt, dur = 0.1, 12.0
    run = simulate_coupled(sysm, dt, dur,
                           options=CoupledOptions(substeps=20, tol=1e-9, coupling_tol=1e-9))
    assert run.success and run.n_unconverged == 0 and not failures(run)
    x_ref = amp * (1 - np.cos(w * run.time))
    # Heun with h = 5 ms: phase error (w h)^2/12 per radian ~ 1e-7 m over 12 s
    assert np.max(np.abs(run.position[:, 0] - x_ref)) < 1e-5 * amp
    p0 = np.array([0.0, 0.0, zc - r])
    lr = simulate_line(lt, 60.0, env, FixedEnd(anchor),
                       SinusoidalMotion(p0 + [amp, 0, 0], [-amp, 0, 0], per, math.pi / 2), dt, dur,
                       options=LineRunOptions(n_points=21, tol=1e-9))
    assert lr.status == 0
    scale = np.max(np.abs(lr.tension_end))
    # the same line solver with the same end motion; the motion differs by < 1e-5 m (above)
    # and both Newton solves stop at a scaled change of 1e-9: 1e-5 of the tension is ample
    np.testing.assert_allclose(run.tension[:, 0, 1], lr.tension_end, atol=1e-5 * scale)
    np.testing.assert_allclose(run.tension[:, 0, 0], lr.tension_start, atol=1e-5 * scale)
    # and the tension did change (the test can fail): dynamic range > 1 % of the mean
    assert np.ptp(np.linalg.norm(lr.tension_end, axis=1)) > 0.01 * scale


@pytest.mark.parametrize("scheme", ["heun", "abm4", "rk4"])
def test_buoy_without_lines_is_a_free_buoy(scheme):
    r = 1.0
    vh = 2 / 3 * math.pi * r**3
    am = AddedMassSpec(source="user", C_A11=0.42189, C_A22=0.5, C_A33=0.5, C_A26=0.0,
                       C_A66=0.0, scaling="constant", reference_volume=vh)
    spec = BuoySpec(mass=RHO * vh, shape=Sphere(r), keel_z=-r, inertia_axial=400.0,
                    inertia_transverse=400.0, added_mass=am, drag_axial=0.5, drag_transverse=0.5)
    env = make_environment(depth=30.0, rho=RHO, g=G, waves=AiryWave(height=0.5, period=5.0),
                           ramp_duration=2.0)
    y0 = initial_state(position=[0.0, 0.0, 0.05])
    dt, n_sub = 0.1, 10
    run = simulate_coupled(CoupledSystem(spec, [], env), dt, 6.0, initial=y0,
                           options=CoupledOptions(substeps=n_sub, scheme=scheme))
    ref = simulate_buoy(spec, env.kernel, dt=dt, duration=6.0, scheme=scheme, substeps=n_sub,
                        initial_state=y0, max_corrector=50, length_scale=r,
                        time_scale=math.sqrt(r / G))
    assert run.success and ref.success
    # the same sub-step sequence and arithmetic: agreement to round-off (1e-12 m)
    np.testing.assert_allclose(run.position, ref.position, rtol=0, atol=1e-12)
    np.testing.assert_allclose(run.quaternion, ref.quaternion, rtol=0, atol=1e-12)
    # and the buoy moved (heave decay + waves): the comparison is not trivial
    assert np.ptp(run.position[:, 2]) > 0.05
