"""Axial (thesis) and exact (inclined-volume) hydrostatics vs closed forms and a grid integration.

References: the wall-sided formula GZ = sin(a) (KB - KG + BM (1 + tan^2 a / 2)) for a vertical
cylinder (exact while neither the bottom edge emerges nor the deck edge immerses); a sphere's
buoyancy passes through its centre with the cap volume of the plane's depth; and a regular-grid
column integration of the inclined spheroid written here with numpy.
"""

import math

import numpy as np
import pytest

from tetherdyn.buoy import Sphere, Spheroid, VerticalCylinder
from tetherdyn.buoy.hydrostatics import axial_hydrostatics, exact_hydrostatics
from tetherdyn.waves.field import empty_env

RHO, G = 1025.0, 9.81
ENV = empty_env(200.0, RHO, G)


def rot_y(a):
    return np.array([[math.cos(a), 0, math.sin(a)], [0, 1, 0], [-math.sin(a), 0, math.cos(a)]])


def place(keel, zeta_w, rot):
    """G position such that the axis point zeta_w above the keel is on the still-water level."""
    return -(keel + zeta_w) * rot[:, 2]


@pytest.mark.parametrize("deg", [1.0, 10.0, 30.0, 45.0])
def test_exact_cylinder_matches_wall_sided_formula(deg):
    radius, hgt, draft, kg = 1.0, 10.0, 5.0, 3.0
    kind, sr, prof = VerticalCylinder(radius, hgt).pack()
    a = math.radians(deg)
    rot = rot_y(a)
    out = exact_hydrostatics(kind, sr, prof, -kg, 64, ENV, place(-kg, draft, rot), rot, 0.0)
    vol = math.pi * radius**2 * draft
    bm = radius**2 / (4 * draft)
    gz = math.sin(a) * (draft / 2 - kg + bm * (1 + math.tan(a) ** 2 / 2))
    # The volume is exact up to rounding (the wedges cancel analytically); the moment carries
    # the Gauss error on the band, whose integrand ends like (r - |w0|)^(3/2): observed
    # convergence n^-2.5, 3e-7 at 64 nodes -> 2e-6.
    assert out[6] == pytest.approx(vol, rel=1e-12)
    assert out[2] == pytest.approx(RHO * G * vol, rel=1e-12)
    assert out[4] == pytest.approx(-RHO * G * vol * gz, rel=2e-6)
    assert abs(out[3]) < 1e-9 * RHO * G * vol and abs(out[5]) < 1e-9 * RHO * G * vol


@pytest.mark.parametrize("deg", [0.0, 30.0, 60.0, 120.0])
def test_exact_sphere_buoyancy_through_centre(deg):
    radius, kg, depth_c = 1.0, 0.3, 0.4  # G 0.3 m below the centre, centre 0.4 m below water
    kind, sr, prof = Sphere(radius).pack()
    keel = -(radius - kg)
    rot = rot_y(math.radians(deg))
    centre_offset = (keel + radius) * rot[:, 2]  # G -> centre
    r = np.array([0.0, 0.0, -depth_c]) - centre_offset
    out = exact_hydrostatics(kind, sr, prof, keel, 64, ENV, r, rot, 0.0)
    h = radius + depth_c
    vol = math.pi * h * h * (3 * radius - h) / 3
    # spherical cap centroid is on the vertical through the centre
    m_ref = np.cross(centre_offset, [0.0, 0.0, RHO * G * vol])
    # tolerance: Gauss error on the band (see the cylinder test), relative to rho g V R
    assert out[6] == pytest.approx(vol, rel=2e-6)
    np.testing.assert_allclose(out[3:6], m_ref, atol=2e-6 * RHO * G * vol * radius)


def grid_reference(a_eq, b_ax, keel, rot, r, n=500):
    """Wetted volume and moment about G of a spheroid under z = 0, by column integration.

    Columns parallel to the body axis on an n x n grid over the equatorial disc; in each the
    hull spans zeta in [b - b s, b + b s], s = sqrt(1 - rho^2/a^2), and the plane cuts the
    column at one zeta; the wet segment and its midpoint are exact, the grid (midpoint rule
    over the disc) carries the error.
    """
    xs = (np.arange(n) + 0.5) / n * 2 * a_eq - a_eq
    x, y = np.meshgrid(xs, xs, indexing="ij")
    da = (2 * a_eq / n) ** 2
    rr = np.hypot(x, y)
    inside = rr < a_eq
    s = np.sqrt(np.clip(1 - (rr / a_eq) ** 2, 0, None))
    lo, hi = b_ax * (1 - s), b_ax * (1 + s)
    e = rot[:, 2]
    # global z of the body point (x, y, keel + zeta): z0 + zeta * e_z
    z0 = r[2] + rot[2, 0] * x + rot[2, 1] * y + rot[2, 2] * keel
    if e[2] > 0:
        cut = np.clip(-z0 / e[2], lo, hi)
        wlo, whi = lo, cut
    else:
        cut = np.clip(-z0 / e[2], lo, hi)
        wlo, whi = cut, hi
    length = np.where(inside, whi - wlo, 0.0)
    vol = np.sum(length) * da
    zmid = 0.5 * (wlo + whi) + keel
    pts = np.stack([x, y, zmid], axis=-1) @ rot.T  # G -> point, global
    cen = np.sum(pts * length[..., None], axis=(0, 1)) * da / vol
    return vol, np.cross(cen, [0.0, 0.0, RHO * G * vol])


@pytest.mark.parametrize(("a_eq", "b_ax", "deg"), [(1.0, 0.4, 20.0), (0.5, 2.0, 40.0)])
def test_exact_spheroid_vs_grid_integration(a_eq, b_ax, deg):
    keel = -0.7 * b_ax
    rot = rot_y(math.radians(deg)) @ np.array(
        [[math.cos(0.3), -math.sin(0.3), 0], [math.sin(0.3), math.cos(0.3), 0], [0, 0, 1]]
    )
    r = place(keel, 1.1 * b_ax, rot)
    kind, sr, prof = Spheroid(a_eq, b_ax).pack()
    out = exact_hydrostatics(kind, sr, prof, keel, 128, ENV, r, rot, 0.0)
    vol, mom = grid_reference(a_eq, b_ax, keel, rot, r)
    # the 500 x 500 midpoint grid over a disc with a sqrt edge has a relative error ~ n^-1.5
    # (~1e-4); 5e-4 on the volume, 5e-4 rho g V (a + b) on the moment
    assert out[6] == pytest.approx(vol, rel=5e-4)
    np.testing.assert_allclose(out[3:6], mom, atol=5e-4 * RHO * G * vol * (a_eq + b_ax))
    # the thesis's axial model is visibly different at this tilt (checked against the grid)
    ax = axial_hydrostatics(kind, sr, prof, keel, 10.0, ENV, r, rot, 0.0)
    assert abs(ax[6] / vol - 1) > 5e-3 or np.linalg.norm(
        np.array(ax[3:6]) - mom
    ) > 0.05 * np.linalg.norm(mom)


def _axial_vs_exact(shape, keel, zeta_w, deg):
    kind, sr, prof = shape.pack()
    rot = rot_y(math.radians(deg))
    r = place(keel, zeta_w, rot)
    ex = exact_hydrostatics(kind, sr, prof, keel, 256, ENV, r, rot, 0.0)
    ax = axial_hydrostatics(kind, sr, prof, keel, 10.0, ENV, r, rot, 0.0)
    return abs(ax[4] / ex[4] - 1), abs(ax[6] / ex[6] - 1)


@pytest.mark.parametrize(
    ("shape", "keel", "zw"),
    [(Spheroid(1.0, 0.5), -0.3, 0.6), (Spheroid(0.4, 1.5), -1.8, 1.4), (Sphere(1.0), -0.7, 0.8)],
)
def test_axial_agrees_with_exact_to_second_order_in_tilt(shape, keel, zw):
    """Both models agree to first order (the metacentric restoring rho g V GM tilt); the
    difference of the pitch moment and volume is O(tilt^2) relative: halving the tilt divides
    it by 4 (accepted 3.3-4.7: the O(tilt^4) remainder at 8 degrees). The exact model's own
    quadrature error (< 1e-8 at 256 nodes) is far below the differences compared (> 1e-5)."""
    d8m, d8v = _axial_vs_exact(shape, keel, zw, 8.0)
    d4m, d4v = _axial_vs_exact(shape, keel, zw, 4.0)
    assert d4m > 1e-5
    assert 3.3 < d8m / d4m < 4.7
    if d4v > 1e-10:  # the sphere's volume difference is also O(tilt^2)
        assert 3.3 < d8v / d4v < 4.7


def test_axial_sphere_uses_axis_immersion_at_large_tilt():
    """At large tilt the axial model takes the immersion along the axis, h = R + d / cos(a),
    instead of the exact R + d: its volume is the cap volume of the former (closed form)."""
    radius, kg, depth_c, a = 1.0, 0.2, 0.3, math.radians(40.0)
    kind, sr, prof = Sphere(radius).pack()
    keel = -(radius - kg)
    rot = rot_y(a)
    r = np.array([0.0, 0.0, -depth_c]) - (keel + radius) * rot[:, 2]
    ax = axial_hydrostatics(kind, sr, prof, keel, 10.0, ENV, r, rot, 0.0)
    h_ax = radius + depth_c / math.cos(a)
    h_ex = radius + depth_c
    cap = lambda h: math.pi * h * h * (3 * radius - h) / 3  # noqa: E731
    assert ax[6] == pytest.approx(cap(h_ax), rel=1e-12)
    ex = exact_hydrostatics(kind, sr, prof, keel, 64, ENV, r, rot, 0.0)
    assert ex[6] == pytest.approx(cap(h_ex), rel=2e-6)


def test_upright_both_models_equal_archimedes():
    kind, sr, prof = VerticalCylinder(0.5, 3.0).pack()
    rot = np.eye(3)
    r = np.array([0.0, 0.0, 1.0])  # keel at -1.0 with keel_z = -2.0
    vol = math.pi * 0.25 * 1.0
    for fn, arg in ((exact_hydrostatics, 64), (axial_hydrostatics, 10.0)):
        out = fn(kind, sr, prof, -2.0, arg, ENV, r, rot, 0.0)
        assert out[6] == pytest.approx(vol, rel=1e-12)
        np.testing.assert_allclose(out[3:6], 0.0, atol=1e-9)
