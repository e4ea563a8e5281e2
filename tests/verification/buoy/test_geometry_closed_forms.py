"""Hull geometry vs textbook closed forms (spherical cap, circular segment, cylinder, cone).

References are written here independently of tetherdyn.buoy.geometry: the spherical-cap volume
pi h^2 (3R - h)/3 and its centroid 3(2R - h)^2 / (4(3R - h)) from the centre, the circular
segment area R^2 acos((R - h)/R) - (R - h) sqrt(2Rh - h^2), and a spheroid as the sphere scaled
by (a, a, b).
"""

import math

import numpy as np
import pytest

from tetherdyn.buoy import (
    Profile,
    Sphere,
    Spheroid,
    VerticalCylinder,
    centre_of_buoyancy,
    diameter,
    draft_for_displacement,
    horizontal_projected_area,
    vertical_projected_area,
    waterplane_area,
    waterplane_inertia,
    wetted_volume,
)


def cap(radius, h):
    """Volume, centroid above the keel, waterplane radius, lateral area of a sphere cap."""
    v = math.pi * h * h * (3 * radius - h) / 3
    zc_from_centre = 3 * (2 * radius - h) ** 2 / (4 * (3 * radius - h))
    zb = radius - zc_from_centre
    rw = math.sqrt(max(h * (2 * radius - h), 0.0))
    seg = radius**2 * math.acos((radius - h) / radius) - (radius - h) * rw
    return v, zb, rw, seg


# Closed forms against closed forms: only floating-point rounding separates them.
RTOL = 1e-12


@pytest.mark.parametrize("h", [0.05, 0.3, 1.0, 1.7, 1.999])
def test_sphere_matches_cap_formulas(h):
    s = Sphere(1.0)
    v, zb, rw, seg = cap(1.0, h)
    assert wetted_volume(s, h) == pytest.approx(v, rel=RTOL)
    # centroid: the two formulas round differently near the keel; 1e-11 relative
    assert centre_of_buoyancy(s, h) == pytest.approx(zb, rel=1e-11)
    assert waterplane_area(s, h) == pytest.approx(math.pi * rw * rw, rel=1e-11)
    assert waterplane_inertia(s, h) == pytest.approx(math.pi * rw**4 / 4, rel=1e-10)
    assert horizontal_projected_area(s, h) == pytest.approx(seg, rel=1e-10)
    rmax = 1.0 if h >= 1.0 else rw
    assert vertical_projected_area(s, h) == pytest.approx(math.pi * rmax**2, rel=1e-11)
    assert diameter(s, h) == pytest.approx(2 * rw, rel=1e-11)


@pytest.mark.parametrize(("a", "b"), [(2.0, 0.5), (0.4, 3.0)])
@pytest.mark.parametrize("frac", [0.1, 0.5, 0.8])
def test_spheroid_is_scaled_sphere(a, b, frac):
    s = Spheroid(a, b)
    h = frac * 2 * b
    v, zb, rw, seg = cap(1.0, h / b)
    assert wetted_volume(s, h) == pytest.approx(a * a * b * v, rel=RTOL)
    assert centre_of_buoyancy(s, h) == pytest.approx(b * zb, rel=1e-11)
    assert waterplane_area(s, h) == pytest.approx(math.pi * (a * rw) ** 2, rel=1e-11)
    assert waterplane_inertia(s, h) == pytest.approx(math.pi * (a * rw) ** 4 / 4, rel=1e-10)
    assert horizontal_projected_area(s, h) == pytest.approx(a * b * seg, rel=1e-10)


@pytest.mark.parametrize("h", [0.0, 0.7, 2.5, 4.0])
def test_cylinder(h):
    c = VerticalCylinder(0.6, 4.0)
    assert wetted_volume(c, h) == pytest.approx(math.pi * 0.36 * h, rel=RTOL, abs=1e-15)
    if h > 0:
        assert centre_of_buoyancy(c, h) == pytest.approx(h / 2, rel=RTOL)
    assert horizontal_projected_area(c, h) == pytest.approx(1.2 * h, rel=RTOL, abs=1e-15)
    assert waterplane_inertia(c, h) == pytest.approx(math.pi * 0.6**4 / 4, rel=RTOL)
    assert vertical_projected_area(c, h) == pytest.approx(math.pi * 0.36 if h > 0 else 0.0)


def test_cone_profile_is_exact():
    """Piecewise-linear profiles are integrated exactly: a cone (apex down) V = pi r^2 h / 3."""
    p = Profile([0.0, 3.0], [0.0, 1.5])
    for h in (0.5, 2.0, 3.0):
        r = 0.5 * h
        assert wetted_volume(p, h) == pytest.approx(math.pi * r * r * h / 3, rel=RTOL)
        assert centre_of_buoyancy(p, h) == pytest.approx(0.75 * h, rel=RTOL)  # cone centroid
        assert horizontal_projected_area(p, h) == pytest.approx(r * h, rel=RTOL)


def test_open_profile_closed_by_flat_discs():
    """A two-point constant-radius profile is a cylinder with flat ends."""
    p = Profile([-1.0, 2.0], [0.5, 0.5])
    assert wetted_volume(p, 3.0) == pytest.approx(math.pi * 0.25 * 3.0, rel=RTOL)


@pytest.mark.parametrize("n", [50, 200, 800])
def test_sphere_profile_converges_to_sphere(n):
    """A sphere sampled as an n-segment profile (uniform polar angle) vs the sphere.

    Tolerance: the inscribed chords have a mean radius deficit R (pi/n)^2/12 over the curved
    wet surface 2 pi R h, so the cap volume is low by pi R^2 h (pi/n)^2/6, i.e. relative
    R^2 pi^2 / (2 n^2 h (3R - h)) (pi^2/(4 n^2) for the whole sphere); we allow twice that.
    The centroid and the lateral area carry the same O(1/n^2) chord error with smaller constants.
    """
    p = Sphere(1.3).to_profile(n)
    for h in (0.4, 1.3, 2.2, 2.6):
        tol = 1.3**2 * math.pi**2 / (n * n * h * (3 * 1.3 - h))
        v, zb, rw, seg = cap(1.3, h)
        assert wetted_volume(p, h) == pytest.approx(v, rel=tol)
        assert centre_of_buoyancy(p, h) == pytest.approx(zb, rel=tol)
        assert horizontal_projected_area(p, h) == pytest.approx(seg, rel=tol)
    # the waterplane at a knot-free height: radius from linear interpolation, error O(1/n^2);
    # relative to R^2 (not to r(h)^2, which vanishes near the poles)
    tol = math.pi**2 / (2 * n * n)
    for h in (0.4, 1.3, 2.2):
        rw = cap(1.3, h)[2]
        assert waterplane_area(p, h) == pytest.approx(math.pi * rw * rw, abs=tol * math.pi * 1.69)


@pytest.mark.parametrize(
    "shape", [Sphere(0.5), VerticalCylinder(0.3, 2.0), Spheroid(0.8, 0.3), Spheroid(0.2, 1.0)]
)
@pytest.mark.parametrize("fill", [0.1, 0.5, 0.9])
def test_draft_for_displacement_archimedes(shape, fill):
    """Free-floating buoy of mass M: wetted volume at the computed draft is M / rho (1e-9).

    The check recomputes the volume from the cap / cylinder formulas above, not from the
    function the root-finder used.
    """
    rho = 1025.0
    mass = fill * rho * shape.volume
    h = draft_for_displacement(shape, mass / rho)
    if isinstance(shape, VerticalCylinder):
        v = math.pi * shape.radius**2 * h
    else:
        a, b = shape.max_radius, shape.height / 2
        v = a * a * b * cap(1.0, h / b)[0]
    assert v == pytest.approx(mass / rho, rel=1e-9)


def test_hull_volume():
    assert Spheroid(2.0, 0.5).volume == pytest.approx(4 / 3 * math.pi * 4 * 0.5, rel=RTOL)
    assert np.isclose(Sphere(1.0).volume, 4 / 3 * math.pi, rtol=RTOL)
