"""Hydrostatics of an upright vertical cylinder in a linear wave as short as the buoy.

Closed form (linear theory, written here): to first order the hydrostatic force and moment of
the wave on a wall-sided buoy of waterplane radius R are the waterplane integrals
rho g int eta dA and rho g int eta x dA. For eta = a cos(k x + th0) over the disc |x| < R,

    int eta dA   = pi R^2 * a cos(th0) * 2 J1(kR)/(kR),
    int eta x dA = (pi R^4 / 4) * (-a k sin(th0)) * 8 J2(kR)/(kR)^2,

so the upright cylinder (G on its axis) carries Fz = rho g pi R^2 (d + eta_bar) and
My = -rho g (pi R^4/4) eta_bar_x. A tangent plane at the axis point would keep the point
values a cos(th0) and -a k sin(th0), wrong by factors 0.23 and 0.43 at kR = 3.
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq
from scipy.special import jv

from tetherdyn.buoy import AddedMassSpec, BuoySpec, VerticalCylinder, pack_buoy
from tetherdyn.buoy.hydrostatics import hydrostatic_load
from tetherdyn.waves.environment import make_environment
from tetherdyn.waves.specs import AiryWave

RHO, G, DEPTH = 1025.0, 9.81, 20.0
RADIUS, DRAFT, HEIGHT_W = 0.5, 2.0, 0.1


@pytest.mark.parametrize("kr", [0.3, 1.5, 3.0])
@pytest.mark.parametrize("hydrostatics", ["axial", "exact"])
def test_waterplane_force_and_moment_of_short_wave(kr, hydrostatics):
    k = kr / RADIUS
    w = math.sqrt(G * k * math.tanh(k * DEPTH))
    period = 2.0 * math.pi / w
    # the wave package's own dispersion must give back k (it solves the same relation)
    assert brentq(lambda q: G * q * math.tanh(q * DEPTH) - w * w, 1e-6, 100.0) == pytest.approx(k)
    spec = BuoySpec(
        mass=1.0,
        shape=VerticalCylinder(RADIUS, DRAFT + 1.0),
        keel_z=-DRAFT / 2,
        inertia_axial=1.0,
        inertia_transverse=1.0,
        hydrostatics=hydrostatics,
        added_mass=AddedMassSpec(C_A11=0.0, C_A22=0.0, C_A33=0.0, C_A26=0.0, C_A66=0.0),
    )
    bp = pack_buoy(spec).bp
    env = make_environment(depth=DEPTH, rho=RHO, g=G, waves=AiryWave(HEIGHT_W, period)).kernel
    a = HEIGHT_W / 2
    t = period / 6.0  # eta = a cos(k x - w t): phase th0 = -pi/3 at x = 0
    th0 = -w * t
    eta_bar = a * math.cos(th0) * 2.0 * jv(1, kr) / kr
    slope_bar = -a * k * math.sin(th0) * 8.0 * jv(2, kr) / kr**2
    iwp = math.pi * RADIUS**4 / 4.0
    fz_ref = RHO * G * math.pi * RADIUS**2 * (DRAFT + eta_bar)
    my_ref = -RHO * G * iwp * slope_bar
    h = hydrostatic_load(bp, env, np.array([0.0, 0.0, -DRAFT / 2]), np.eye(3), t)
    # Fz: the fitted plane's height on the axis is eta_bar; the quadrature (3 Gauss radii x 8
    # angles) reproduces 2 J1(kR)/(kR) within 1e-3 a for kR <= 3 (Bessel tail of the angular
    # trapezoid, independent numpy check); the tilt of the plane changes the cylinder's volume
    # only at second order, (slope)^2 ~ 1e-3 relative to eta for these waves; 2e-3 a is allowed
    assert h[2] / (RHO * G * math.pi * RADIUS**2) == pytest.approx(
        fz_ref / (RHO * G * math.pi * RADIUS**2), abs=2e-3 * a
    )
    # My: quadrature error of 8 J2(kR)/(kR)^2 below 1.5e-3 of k a at kR <= 3; the exact model's
    # centroid shift equals the waterplane moment to first order in the slope (k a <= 0.3 here:
    # relative error ~ (k a)^2 / 2 on the moment); 2 % of the point-slope moment rho g I k a
    scale = RHO * G * iwp * k * a
    tol = 2e-3 if hydrostatics == "axial" else 0.02 + 0.5 * (k * a) ** 2
    assert h[4] / scale == pytest.approx(my_ref / scale, abs=tol)
    # a tangent plane at the axis point would give -a k sin(th0) * rho g I: distinguishable at
    # kR >= 1.5 (factor 0.71 or less)
    assert abs(h[3]) < 1e-9 * scale and abs(h[5]) < 1e-9 * scale
