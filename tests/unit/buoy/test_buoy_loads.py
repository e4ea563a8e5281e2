"""Load kernels against hand formulas (numpy cross products, drag and wind formulas)."""

import math

import numpy as np
import pytest

from tetherdyn.buoy import (
    AddedMassSpec,
    BuoySpec,
    ConcentratedLoad,
    VerticalCylinder,
    WindLoad,
    pack_buoy,
)
from tetherdyn.buoy.added_mass import added_mass_global, added_mass_reaction
from tetherdyn.buoy.loads import (
    concentrated_loads,
    hydrodynamic_load,
    tether_loads,
    total_loads,
    total_loads_into,
    wind_loads,
)
from tetherdyn.waves.field import empty_env

RHO, G = 1025.0, 9.81
ENV = empty_env(100.0, RHO, G)
AM = AddedMassSpec(C_A11=0.4, C_A22=1.0, C_A33=1.0, C_A26=0.1, C_A66=0.2)


def rot_y(a):
    return np.array([[math.cos(a), 0, math.sin(a)], [0, 1, 0], [-math.sin(a), 0, math.cos(a)]])


def spec(**kw):
    base = dict(
        mass=300.0,
        shape=VerticalCylinder(0.5, 4.0),
        keel_z=-2.0,
        inertia_axial=10.0,
        inertia_transverse=50.0,
        added_mass=AM,
        drag_axial=0.8,
        drag_transverse=1.1,
    )
    base.update(kw)
    return BuoySpec(**base)


def test_static_upright_total_is_buoyancy_minus_weight():
    bp = pack_buoy(spec(attachment_points=[(0.0, 0.0, -2.0)])).bp
    r = np.array([0.0, 0.0, 0.5])  # keel at -1.5: 1.5 m immersion
    f, m = total_loads(bp, ENV, r, np.eye(3), np.zeros(3), np.zeros(3), 0.0, np.zeros((1, 3)))
    assert f[2] == pytest.approx(RHO * G * math.pi * 0.25 * 1.5 - 300.0 * G, rel=1e-12)
    np.testing.assert_allclose(m, 0.0, atol=1e-9)
    out = np.zeros(8)
    total_loads_into(bp, ENV, r, np.eye(3), np.zeros(3), np.zeros(3), 0.0, np.zeros((1, 3)), out)
    assert out[6] == pytest.approx(math.pi * 0.25 * 1.5) and out[7] == pytest.approx(1.5)


def test_tether_moment_is_cross_product():
    pts = [(0.3, 0.0, -2.0), (-0.2, 0.1, 1.0)]
    bp = pack_buoy(spec(attachment_points=pts)).bp
    rot = rot_y(0.3)
    forces = np.array([[10.0, -20.0, -300.0], [1.0, 2.0, 3.0]])
    got = tether_loads(bp, rot, forces)
    ref_m = sum(np.cross(rot @ np.array(p), f) for p, f in zip(pts, forces, strict=True))
    np.testing.assert_allclose(got[:3], forces.sum(axis=0))
    np.testing.assert_allclose(got[3:], ref_m, atol=1e-12)


def test_concentrated_loads_time_and_frame():
    tab = np.array([[0.0, 0.0, 0.0, 0.0], [2.0, 10.0, 0.0, -4.0], [4.0, 10.0, 5.0, 0.0]])
    cls = [
        ConcentratedLoad(point=(0.0, 0.0, 1.0), force=(1.0, 0.0, 0.0), frame="body"),
        ConcentratedLoad(
            point=(0.2, 0.0, 0.0),
            force=(0.0, 0.0, -5.0),
            time="sinusoidal",
            amplitude=(0.0, 0.0, 2.0),
            omega=1.5,
            phase=0.3,
        ),
        ConcentratedLoad(point=(0.0, 0.1, 0.0), time="table", table=tab),
    ]
    bp = pack_buoy(spec(concentrated_loads=cls)).bp
    rot = rot_y(0.4)
    t = 1.0
    f1 = rot @ np.array([1.0, 0.0, 0.0])
    f2 = np.array([0.0, 0.0, -5.0 + 2.0 * math.sin(1.5 * t + 0.3)])
    f3 = 0.5 * tab[1, 1:]  # linear interpolation halfway between rows 0 and 1
    ref_f = f1 + f2 + f3
    ref_m = (
        np.cross(rot @ [0, 0, 1.0], f1)
        + np.cross(rot @ [0.2, 0, 0], f2)
        + np.cross(rot @ [0, 0.1, 0], f3)
    )
    got = concentrated_loads(bp, rot, t)
    np.testing.assert_allclose(got[:3], ref_f, atol=1e-12)
    np.testing.assert_allclose(got[3:], ref_m, atol=1e-12)
    np.testing.assert_allclose(
        concentrated_loads(bp, rot, 10.0)[:3],
        f1 + [0, 0, -5 + 2 * math.sin(15.3)] + tab[2, 1:],
        atol=1e-12,
    )


def test_wind_drag_formula_and_underwater_cutoff():
    w = WindLoad(point=(0.0, 0.0, 1.5), velocity=(12.0, 3.0, 0.0), area=0.8, drag_coefficient=1.2)
    bp = pack_buoy(spec(wind_loads=[w])).bp
    v = np.array([0.5, 0.0, 0.1])
    om = np.array([0.0, 0.2, 0.0])
    r = np.zeros(3)
    arm = np.array([0.0, 0.0, 1.5])
    q = np.array([12.0, 3.0, 0.0]) - (v + np.cross(om, arm))
    ref = 0.5 * 1.225 * 1.2 * 0.8 * np.linalg.norm(q) * q
    got = wind_loads(bp, ENV, r, np.eye(3), v, om, 0.0)
    np.testing.assert_allclose(got[:3], ref, rtol=1e-13)
    np.testing.assert_allclose(got[3:], np.cross(arm, ref), rtol=1e-13, atol=1e-12)
    below = wind_loads(bp, ENV, np.array([0.0, 0.0, -2.0]), np.eye(3), v, om, 0.0)
    assert np.allclose(below, 0.0)


@pytest.mark.parametrize("mode", ["point", "strips"])
def test_translational_drag_closed_form(mode):
    """Upright cylinder moving sideways and down in calm water: F = -1/2 rho C_D A |v| v_i."""
    bp = pack_buoy(spec(drag_integration=mode)).bp
    r = np.array([0.0, 0.0, 0.5])  # 1.5 m immersion
    v = np.array([0.6, -0.2, -0.3])
    f = hydrodynamic_load(bp, ENV, r, np.eye(3), v, np.zeros(3), 0.0, 0.0, 1.5, True, False)
    sp = np.linalg.norm(v)
    a_tr, a_ax = 2 * 0.5 * 1.5, math.pi * 0.25
    ref = -0.5 * RHO * sp * np.array([1.1 * a_tr * v[0], 1.1 * a_tr * v[1], 0.8 * a_ax * v[2]])
    np.testing.assert_allclose(f[:3], ref, rtol=1e-12)


def test_rotational_drag_strips_closed_form():
    """A submerged cylinder of length L pitching about its mid-point G: each strip sees
    q = -omega x r; M_y = -rho C_D a w|w| (L/2)^4 / 2. Midpoint strips: O(1/n^2), n = 200."""
    length, a, w = 4.0, 0.5, 0.7
    bp = pack_buoy(spec(drag_integration="strips", n_strips=200)).bp
    r = np.array([0.0, 0.0, -10.0])
    f = hydrodynamic_load(
        bp, ENV, r, np.eye(3), np.zeros(3), np.array([0.0, w, 0.0]), 0.0, 0.0, length, True, False
    )
    ref = -RHO * 1.1 * a * w * abs(w) * (length / 2) ** 4 / 2
    assert f[4] == pytest.approx(ref, rel=1e-4)  # (1/n^2) ~ 2.5e-5 midpoint error
    assert abs(f[0]) < 1e-9 * abs(ref)


def test_added_mass_reaction_matches_matrix_product():
    bp = pack_buoy(spec()).bp
    rot = rot_y(0.2)
    work, a = np.zeros((6, 6)), np.zeros((6, 6))
    added_mass_global(bp, RHO, 0.9, rot, work, a)
    acc, alpha = np.array([0.1, -0.3, 0.5]), np.array([0.02, 0.04, -0.01])
    got = added_mass_reaction(a, acc, alpha)
    np.testing.assert_allclose(got, -a @ np.r_[acc, alpha], rtol=1e-13)
    # heave added mass along the (tilted) axis: e^T A e = rho V C_A11
    e = rot[:, 2]
    assert e @ a[:3, :3] @ e == pytest.approx(RHO * 0.9 * 0.4, rel=1e-12)
    assert np.allclose(a, a.T)
