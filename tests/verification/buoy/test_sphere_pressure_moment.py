"""A floating sphere in a linear wave: the pressure loads have no moment about its centre.

Closed form: every pressure force on a sphere is normal to its surface and so passes through
its centre; whatever the pressure field, the moment about the centre is zero. tetherdyn splits
the linear wave pressure (Gauss's theorem) into the waterplane term (hydrostatics on the plane
fitted over the waterplane, :mod:`tetherdyn.buoy.hydrostatics`) and the Froude-Krylov volume
term on axis strips (:mod:`tetherdyn.buoy.loads`, with the disc-spread moment). Their sum must
vanish up to the terms the strip model neglects, which are of second order in k R (the
acceleration's variation across a disc beyond its linear part, and the central difference
over +-R/2: relative error (k R/2)^2/6).

Without the disc-spread moment the sum was 0.14 and 0.35 of the waterplane moment at
k R = 0.3 and 1 (a first-order residual, from the vertical Froude-Krylov force's lever arm);
with a tangent plane at one point instead of the waterplane fit it grows further at k R > 1.
"""

import math

import numpy as np
import pytest

from tetherdyn.buoy import AddedMassSpec, BuoySpec, pack_buoy
from tetherdyn.buoy.hydrostatics import hydrostatic_load
from tetherdyn.buoy.loads import hydrodynamic_load
from tetherdyn.buoy.shapes import Sphere
from tetherdyn.waves.environment import make_environment
from tetherdyn.waves.specs import AiryWave

RHO, G, DEPTH, R = 1025.0, 9.81, 50.0, 0.5


@pytest.mark.parametrize("kr", [0.1, 0.3, 0.6, 1.0])
@pytest.mark.parametrize("hydrostatics", ["axial", "exact"])
def test_half_immersed_sphere_has_no_wave_moment_about_centre(kr, hydrostatics):
    k = kr / R
    w = math.sqrt(G * k * math.tanh(k * DEPTH))
    period = 2.0 * math.pi / w
    a = 0.005  # k a <= 0.01: the tilt of the fitted plane is linear
    spec = BuoySpec(
        mass=1.0,
        shape=Sphere(R),
        keel_z=-R,  # G at the centre, the origin here (half-immersed)
        inertia_axial=1.0,
        inertia_transverse=1.0,
        hydrostatics=hydrostatics,
        inertia_integration="strips",
        n_strips=50,
        # a sphere's rotation about its centre moves no fluid, and its added-mass force passes
        # through the centre: no coupling terms (hulme_hemisphere gives the same zeros)
        added_mass=AddedMassSpec(C_A11=0.0, C_A22=0.0, C_A33=0.0, C_A26=0.0, C_A66=0.0),
    )
    bp = pack_buoy(spec).bp
    env = make_environment(depth=DEPTH, rho=RHO, g=G, waves=AiryWave(2 * a, period)).kernel
    scale = RHO * G * (math.pi * R**4 / 4) * k * a  # waterplane moment of the point slope
    worst = 0.0
    hydro_max = 0.0
    for t in np.linspace(0.0, period, 8, endpoint=False):
        h = hydrostatic_load(bp, env, np.zeros(3), np.eye(3), t)
        d = hydrodynamic_load(
            bp, env, np.zeros(3), np.eye(3), np.zeros(3), np.zeros(3), t, h[7], h[8], False, True
        )
        worst = max(worst, abs(h[4] + d[4]) / scale)
        hydro_max = max(hydro_max, abs(h[4]) / scale)
        assert abs(h[3] + d[3]) < 1e-9 * scale and abs(h[5] + d[5]) < 1e-9 * scale
    # the waterplane moment alone is of order one (the test is not trivially small)
    assert hydro_max > 0.5
    # second-order residual: 0.05 (k R)^2 covers the neglected terms above (their coefficient
    # is 1/24 for the central difference alone); + 0.003 for the 50 midpoint strips on the
    # e^(kz) profile and the waterplane quadrature. The old first-order residual (0.14 at
    # k R = 0.3) fails this by a factor 20.
    assert worst < 0.05 * kr**2 + 0.003
