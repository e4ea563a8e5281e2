"""Fixed vertical cylinder in linear waves: depth-integrated inertia force (FK + added mass).

Closed form (linear Airy theory, written here): with a_x(z) = a w^2 cosh(k(z+h))/sinh(kh) sin(th),
the force on a cylinder of radius R from its bottom at z = -d to the still-water level is

    F_x = rho (1 + C_A) pi R^2 a w^2 (sinh(kh) - sinh(k(h - d))) / (k sinh(kh)) * sin(th).

At x = 0, t = T/4 the phase is th = -pi/2 (peak acceleration) and the elevation is zero, so the
wetted length is exactly d and Wheeler stretching is the identity there.
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from tetherdyn.buoy import AddedMassSpec, BuoySpec, VerticalCylinder, pack_buoy
from tetherdyn.buoy.hydrostatics import hydrostatic_load
from tetherdyn.buoy.loads import hydrodynamic_load
from tetherdyn.waves.environment import make_environment
from tetherdyn.waves.specs import AiryWave

RHO, G, DEPTH = 1025.0, 9.81, 20.0


@pytest.mark.parametrize(
    ("draft", "period", "integration"),
    [(10.0, 6.0, "strips"), (19.0, 8.0, "strips"), (2.0, 5.0, "point")],
)
def test_inertia_force_amplitude(draft, period, integration):
    height, radius, ca = 0.2, 0.5, 1.0
    cyl = VerticalCylinder(radius, draft + 5.0)
    spec = BuoySpec(
        mass=1.0,
        shape=cyl,
        keel_z=-draft / 2,
        inertia_axial=1.0,
        inertia_transverse=1.0,
        inertia_integration=integration,
        n_strips=50,
        added_mass=AddedMassSpec(C_A11=0.0, C_A22=ca, C_A33=ca, C_A26=0.0, C_A66=0.0),
    )
    bp = pack_buoy(spec).bp
    env = make_environment(depth=DEPTH, rho=RHO, g=G, waves=AiryWave(height, period)).kernel
    w = 2 * math.pi / period
    k = brentq(lambda kk: G * kk * math.tanh(kk * DEPTH) - w * w, 1e-6, 10.0, xtol=1e-14)
    a = height / 2
    ref = (
        -RHO
        * (1 + ca)
        * math.pi
        * radius**2
        * a
        * w
        * w
        * (math.sinh(k * DEPTH) - math.sinh(k * (DEPTH - draft)))
        / (k * math.sinh(k * DEPTH))
    )
    r = np.array([0.0, 0.0, -draft / 2])  # G at mid-draft, keel at -draft
    rot = np.eye(3)
    t = period / 4
    h = hydrostatic_load(bp, env, r, rot, t)
    assert h[8] - h[7] == pytest.approx(draft, rel=1e-9)  # wet length: elevation is zero
    f = hydrodynamic_load(bp, env, r, rot, np.zeros(3), np.zeros(3), t, h[7], h[8], False, True)
    if integration == "strips":
        # 50 midpoint strips on a cosh profile: error (k dz)^2/24 < 1e-4 (measured 3e-5); the
        # brief asks 1 %
        assert f[0] == pytest.approx(ref, rel=0.01)
    else:
        # one point at mid-draft: the depth average of e^(kz) exceeds its mid value by
        # (k d)^2/24 = 0.4 % for d = 2 m at T = 5 s (k = 0.161 /m); 1 %
        assert f[0] == pytest.approx(ref, rel=0.01)
    assert abs(f[1]) < 1e-9 * abs(ref) and abs(f[2]) < 0.05 * abs(ref)
