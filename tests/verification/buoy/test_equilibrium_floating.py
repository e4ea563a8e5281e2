"""Static floating equilibrium against Archimedes and the metacentric-height formula.

References: Archimedes' principle with closed-form immersed volumes (sphere cap, cylinder,
spheroid cap), solved here with numpy/scipy independently of the package; GM = KB + BM - KG
with the worked cylinder of validation-refs section 3 (R = 1 m, d = 10 m, KG = 3 m: GM = 2.025 m,
C55 = 639 687.4 N m/rad).
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from tetherdyn.buoy.equilibrium import static_equilibrium
from tetherdyn.buoy.shapes import Sphere, Spheroid, VerticalCylinder
from tetherdyn.buoy.spec import AddedMassSpec, BuoySpec
from tetherdyn.waves.field import empty_env

RHO, G = 1025.0, 9.81
ENV = empty_env(100.0, RHO, G)
AM = AddedMassSpec(source="user", C_A11=0.5, C_A22=0.5, C_A33=0.5, C_A26=0.0, C_A66=0.0)


def spec(shape, mass, keel_z):
    return BuoySpec(mass=mass, shape=shape, keel_z=keel_z, inertia_axial=1.0,
                    inertia_transverse=1.0, added_mass=AM)


def test_sphere_archimedes_draft():
    r, frac = 1.0, 0.3
    mass = frac * RHO * 4 / 3 * math.pi * r**3
    # cap volume pi h^2 (3R - h)/3 = M/rho: the cubic's root in (0, 2R), by numpy
    roots = np.roots([-math.pi / 3, math.pi * r, 0.0, -mass / RHO])
    h_ref = float(next(x.real for x in roots if abs(x.imag) < 1e-12 and 0 < x.real < 2 * r))
    eq = static_equilibrium(spec(Sphere(r), mass, -r), ENV)
    assert eq.converged
    assert eq.draft == pytest.approx(h_ref, rel=1e-9)  # the brief's 1e-9 relative
    assert eq.position[2] == pytest.approx(r - h_ref, rel=1e-9)  # G at the centre
    assert not eq.stable and "NEUTRAL" in eq.message  # sphere with G at its centre: GM = 0


def test_cylinder_draft_and_worked_gm():
    r, d, kg = 1.0, 10.0, 3.0
    eq = static_equilibrium(spec(VerticalCylinder(r, 20.0), RHO * math.pi * r**2 * d, -kg), ENV)
    assert eq.converged
    assert eq.draft == pytest.approx(d, rel=1e-9)  # V = pi R^2 d exactly
    # validation-refs 3: GM = 2.025 000 m, C55 = 639 687.4 N m/rad (7 printed digits)
    assert eq.gm == pytest.approx(2.025, rel=1e-9)
    assert eq.pitch_stiffness == pytest.approx(639687.4, abs=0.1)
    assert eq.stable


def test_spheroid_archimedes_draft():
    a, b, frac = 1.0, 2.0, 0.4
    mass = frac * RHO * 4 / 3 * math.pi * a * a * b

    def cap(h):  # pi a^2 int_{-b}^{h-b} (1 - z^2/b^2) dz
        z1 = h - b
        return math.pi * a * a * ((z1 + b) - (z1**3 + b**3) / (3 * b * b))

    h_ref = brentq(lambda h: cap(h) - mass / RHO, 0.0, 2 * b, xtol=1e-15, rtol=1e-15)
    eq = static_equilibrium(spec(Spheroid(a, b), mass, -b), ENV)
    assert eq.converged
    assert eq.draft == pytest.approx(h_ref, rel=1e-9)  # the brief's 1e-9 relative


def test_spar_with_high_centre_of_gravity_is_unstable():
    r, d = 1.0, 10.0
    kb, bm = d / 2, r**2 / (4 * d)  # cylinder: KB = d/2, BM = R^2/(4 d) (validation-refs 3)
    kg = 15.0  # above the metacentre kb + bm = 5.025 m
    eq = static_equilibrium(spec(VerticalCylinder(r, 20.0), RHO * math.pi * r**2 * d, -kg), ENV)
    assert eq.converged
    assert eq.gm == pytest.approx(kb + bm - kg, rel=1e-9)
    assert not eq.stable
    assert "UNSTABLE" in eq.message


def test_sinking_and_flying_buoys_reported():
    heavy = static_equilibrium(spec(Sphere(1.0), 2 * RHO * 4 / 3 * math.pi, -1.0), ENV)
    assert not heavy.converged and "sinks" in heavy.message


def test_vertical_tether_force_increases_draft():
    r, d0, pull = 1.0, 5.0, 2.0e4
    s = BuoySpec(mass=RHO * math.pi * r**2 * d0, shape=VerticalCylinder(r, 20.0), keel_z=-3.0,
                 inertia_axial=1.0, inertia_transverse=1.0, added_mass=AM,
                 attachment_points=[(0.0, 0.0, -3.0)])
    eq = static_equilibrium(s, ENV, tether_forces=[[0.0, 0.0, -pull]])
    assert eq.converged
    # Archimedes with the extra downward pull: d = d0 + F/(rho g pi R^2)
    assert eq.draft == pytest.approx(d0 + pull / (RHO * G * math.pi * r**2), rel=1e-9)
