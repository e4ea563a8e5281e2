"""Builders of the coupled cases shared by the tests and the coupled benchmarks (no tests here).

Every value is SI and stated; thesis cases are converted from US units (1 ft = 0.3048 m,
1 slug = 14.5939 kg, 1 lbf = 4.44822 N) with the assumptions written next to them.
"""

import math

from tetherdyn.buoy.shapes import Sphere, VerticalCylinder
from tetherdyn.buoy.spec import AddedMassSpec, BuoySpec
from tetherdyn.cable.properties import ElasticLaw, LineType, PolynomialLaw
from tetherdyn.coupling import CoupledSystem, Leg
from tetherdyn.waves.environment import AiryWave, make_environment
from tetherdyn.waves.field import empty_env

RHO, G = 1025.0, 9.81
FT, SLUG, LBF = 0.3048, 14.5939, 4.44822


def submerged_sphere(ea=3.7e5, zc=-5.0, lstr=20.0, m=0.1, d=0.01, radius=0.5, mass=200.0,
                     weight=None):
    """validation-refs 3 (inverted pendulum) / 2(d) (axial end mass): a fully submerged sphere
    (R 0.5 m, M 200 kg, C_A 0.5, no drag) on a vertical taut elastic tether of stretched
    length ``lstr`` from its bottom point; a light line (0.1 kg/m, no drag, no added mass).
    ``weight``: the line's submerged weight per length [N/m] (default: from m, d, rho)."""
    vol = 4.0 / 3.0 * math.pi * radius**3
    am = AddedMassSpec(source="user", C_A11=0.5, C_A22=0.5, C_A33=0.5, C_A26=0.0, C_A66=0.0,
                       scaling="constant", reference_volume=vol)
    t0 = (RHO * vol - mass) * G
    length = lstr / (1.0 + t0 / ea)
    spec = BuoySpec(mass=mass, shape=Sphere(radius), keel_z=-radius,
                    inertia_axial=0.4 * mass * radius**2, inertia_transverse=0.4 * mass * radius**2,
                    added_mass=am, attachment_points=[(0.0, 0.0, -radius)],
                    initial_position=(0.0, 0.0, zc))
    lt = LineType(diameter=d, mass_per_length=m, cdn=0.0, cdt=0.0, can=0.0, law=ElasticLaw(ea),
                  weight_per_length=weight)
    leg = Leg(lt, length, (0.0, 0.0, zc - radius - lstr), 0, 21)
    return CoupledSystem(spec, [leg], empty_env(60.0, RHO, G))


def tethered_sphere(ea=3.7e5, n_points=11):
    """The sphere of :func:`submerged_sphere` (R 0.5 m, M 200 kg, C_A 0.5, no drag, inertia
    20 kg m^2, G at -5 m) on a 19.8 m tether (d 0.01 m, 0.1 kg/m, C_Dn 1, C_An 1, axial
    stiffness ``ea`` [N], ``n_points`` points) from its bottom point to an anchor at -25.5 m, in
    60 m of still water: the small case of the coupled API tests."""
    r, m = 0.5, 200.0
    vol = 4 / 3 * math.pi * r**3
    am = AddedMassSpec(source="user", C_A11=0.5, C_A22=0.5, C_A33=0.5, C_A26=0.0, C_A66=0.0,
                       scaling="constant", reference_volume=vol)
    spec = BuoySpec(mass=m, shape=Sphere(r), keel_z=-r, inertia_axial=20.0,
                    inertia_transverse=20.0, added_mass=am, attachment_points=[(0, 0, -r)],
                    initial_position=(0.0, 0.0, -5.0))
    lt = LineType(diameter=0.01, mass_per_length=0.1, cdn=1.0, cdt=0.0, can=1.0,
                  law=ElasticLaw(ea))
    return CoupledSystem(spec, [Leg(lt, 19.8, (0.0, 0.0, -25.5), 0, n_points)],
                         empty_env(60.0, RHO, G))


def thesis_sphere(heading=0.0, height=2.5 * FT, period=4.0, ramp=3.0, c1=13.5):
    """The thesis's sphere case (table 4.1-4.2, test 6: H 2.5 ft, T 4 s) in SI.

    Given: sphere 13.5 in diameter, 0.531 slug, drag 0.5; tether 2.42 ft, 31 points, buoyant
    weight 0.00072 lb/ft, diameter 0.013 ft, C_Dt 0.03, C_Dn 1.2, C_A 1.0; rho 1.99 slug/ft^3,
    g 32.2 ft/s^2, depth 11.3 ft, anchor 1 ft above the bed. Assumed: G at the centre,
    inertia 0.4 M R^2; added mass C_A11 0.831 (zero-frequency floating hemisphere),
    C_A22 = C_A33 0.5, the thesis's tuned C_A62 -0.5 and C_A66 0.044 about G, constant for the
    half-immersed volume; tether mass 0.0137 kg/m (from the buoyant weight and the diameter);
    linear law c1 = 13.5 N (the rubber's curve is not in the text: about 40 N at 300 % strain);
    Airy waves (the thesis used stream-function theory) with a 3 s ramp.
    """
    rho = 1.99 * SLUG / FT**3
    g = 32.2 * FT
    depth = 11.3 * FT
    r = 13.5 * 0.0254 / 2.0
    mass = 0.531 * SLUG
    vh = 2.0 / 3.0 * math.pi * r**3
    am = AddedMassSpec(source="user", C_A11=0.831, C_A22=0.5, C_A33=0.5, C_A26=-0.5,
                       C_A66=0.044, scaling="constant", reference_volume=vh)
    spec = BuoySpec(mass=mass, shape=Sphere(r), keel_z=-r, inertia_axial=0.4 * mass * r * r,
                    inertia_transverse=0.4 * mass * r * r, added_mass=am, drag_axial=0.5,
                    drag_transverse=0.5, attachment_points=[(0.0, 0.0, -r)],
                    initial_position=(0.0, 0.0, -0.02))
    d = 0.013 * FT
    w = 0.00072 * LBF / FT
    lt = LineType(diameter=d, mass_per_length=w / g + rho * math.pi * d * d / 4.0, cdn=1.2,
                  cdt=0.03, can=1.0, law=PolynomialLaw((c1, 0.0, 0.0), max_strain=5.0),
                  weight_per_length=w)
    leg = Leg(lt, 2.42 * FT, (0.0, 0.0, -depth + 1.0 * FT), 0, 31)
    env = make_environment(depth=depth, rho=rho, g=g,
                           waves=AiryWave(height=height, period=period, heading=heading),
                           ramp_duration=ramp)
    return CoupledSystem(spec, [leg], env)


def two_leg_disc(heading=0.0, height=1.0, period=6.0, ramp=5.0, ea=2e6):
    """A symmetric two-leg, two-point mooring of a disc buoy (after thesis chapter 5, scaled
    down for test speed): vertical cylinder R 1 m, H 0.6 m, G at mid-height, 800 kg, drag 0.5;
    legs from the bottom edge points (0, +-0.9, -0.3) to anchors (0, +-60, -40) m, 80 m,
    d 0.04 m, 2 kg/m, EA 2e6 N (a synthetic rope), C_Dn 1.2, C_Dt 0.02, C_A 1; depth 50 m
    (anchors 10 m above the bed: the
    catenary sags 3 m below them); Airy waves."""
    mass = 800.0
    r, h = 1.0, 0.6
    vol = math.pi * r * r * h
    am = AddedMassSpec(source="user", C_A11=0.8, C_A22=0.5, C_A33=0.5, C_A26=0.0, C_A66=0.1,
                       scaling="constant", reference_volume=0.5 * vol)
    spec = BuoySpec(mass=mass, shape=VerticalCylinder(r, h), keel_z=-0.3,
                    inertia_axial=0.5 * mass * r * r,
                    inertia_transverse=mass * (3 * r * r + h * h) / 12.0, added_mass=am,
                    drag_axial=0.5, drag_transverse=0.5,
                    attachment_points=[(0.0, 0.9, -0.3), (0.0, -0.9, -0.3)],
                    initial_position=(0.0, 0.0, 0.0))
    lt = LineType(diameter=0.04, mass_per_length=2.0, cdn=1.2, cdt=0.02, can=1.0,
                  law=ElasticLaw(ea))
    legs = [Leg(lt, 80.0, (0.0, 60.0, -40.0), 0, 21), Leg(lt, 80.0, (0.0, -60.0, -40.0), 1, 21)]
    env = make_environment(depth=50.0, rho=RHO, g=G,
                           waves=AiryWave(height=height, period=period, heading=heading),
                           ramp_duration=ramp)
    return CoupledSystem(spec, legs, env)


def failures(run):
    """Events of a coupled run that are failures: everything but the documented alpha = 1 retry
    of a line step (``line_damped_step``, a converged step) and slack transitions."""
    benign = ("line_damped_step", "slack_start", "slack_end")
    return [e for e in run.events if e.kind not in benign]
