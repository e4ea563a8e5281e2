"""Added mass: Lamb's spheroids (validation-refs 4.1), Hulme's hemisphere (4.2), reference-point
transformation (thesis 2.6 / A.5 and the rigid-body kinetic-energy identity), Capytaine."""

import math

import numpy as np
import pytest

from tetherdyn.buoy import AddedMassSpec, BuoySpec, Sphere, Spheroid, VerticalCylinder, pack_buoy
from tetherdyn.buoy.added_mass import (
    added_mass_body,
    axisymmetric_matrix,
    lamb_spheroid,
    rotate_6x6,
    transform_reference,
)

# validation-refs 4.1, prolate a/b -> (k1 axial, k2 lateral, k')
PROLATE = {
    1.5: (0.303749, 0.622084, 0.095124),
    2.0: (0.210015, 0.704210, 0.239424),
    2.5: (0.156265, 0.761887, 0.365196),
    3.0: (0.121969, 0.803899, 0.465678),
    4.0: (0.081557, 0.859761, 0.607938),
    5.0: (0.059121, 0.894261, 0.699851),
    6.0: (0.045183, 0.917123, 0.762315),
    8.0: (0.029253, 0.944728, 0.839395),
    10.0: (0.020706, 0.960235, 0.883538),
    20.0: (0.006795, 0.986592, 0.960141),
}
# oblate c/a -> (k_axial, k_equatorial, k_rot, m_axial/(rho a^3), I_rot/(rho a^5))
OBLATE = {
    0.75: (0.702311, 0.415866, 0.057816, 2.206374, 0.056761),
    0.5: (1.115060, 0.309586, 0.338578, 2.335377, 0.177279),
    0.25: (2.374291, 0.173956, 1.322929, 2.486352, 0.294391),
    0.1: (6.184129, 0.074804, 4.022304, 2.590402, 0.340341),
}
# the table is printed to 6 decimals: allow one unit of rounding in the last place
TABLE_TOL = 1.0e-6


@pytest.mark.parametrize("ratio", sorted(PROLATE))
def test_lamb_prolate_table(ratio):
    k1, k2, kr = lamb_spheroid(1.0, ratio)
    np.testing.assert_allclose((k1, k2, kr), PROLATE[ratio], atol=TABLE_TOL)


@pytest.mark.parametrize("ratio", sorted(OBLATE))
def test_lamb_oblate_table(ratio):
    ka, ke, kr = lamb_spheroid(1.0, ratio)
    ref = OBLATE[ratio]
    np.testing.assert_allclose((ka, ke, kr), ref[:3], atol=TABLE_TOL)
    vol = 4 / 3 * math.pi * ratio
    # dimensional columns, same rounding (values of order 1: relative 1e-6)
    assert ka * vol == pytest.approx(ref[3], abs=2e-6)
    assert kr * vol * (1 + ratio**2) / 5 == pytest.approx(ref[4], abs=2e-6)


def test_lamb_printed_table_and_limits():
    """Lamb's own rounded table (R&M 623): +-0.002 (he read ratios off hyperbolic tables)."""
    printed = {
        1.50: 0.305,
        2.00: 0.209,
        2.51: 0.156,
        2.99: 0.122,
        3.99: 0.082,
        4.99: 0.059,
        6.01: 0.045,
        6.97: 0.036,
        8.01: 0.029,
        9.97: 0.021,
    }
    for ratio, k1 in printed.items():
        assert lamb_spheroid(1.0, ratio)[0] == pytest.approx(k1, abs=0.002)
    # printed k2 = 0.702 at 2.00 is 0.0022 below the closed form 0.70421 (same rounding story)
    assert lamb_spheroid(1.0, 2.0)[1] == pytest.approx(0.702, abs=0.0025)
    # sphere: 1/2 in every direction, no rotational added inertia (closed form)
    np.testing.assert_allclose(lamb_spheroid(0.7, 0.7), (0.5, 0.5, 0.0), atol=1e-14)
    # thin disc: m_axial -> 8/3 rho a^3 (validation-refs 4.1); at c/a = 1e-4 within 1e-3
    c = 1e-4
    assert lamb_spheroid(1.0, c)[0] * 4 / 3 * math.pi * c == pytest.approx(8 / 3, rel=1e-3)


def test_transformation_is_thesis_formula():
    """Thesis (2.6)/(A.5): C26(G) = mu26 + z mu22, C66(G) = mu66 + 2 z mu26 + z^2 mu22."""
    mu22, mu26, mu66, z = 0.7, -0.13, 0.21, 0.45
    c = axisymmetric_matrix(0.3, mu22, mu22, mu26, mu66, 1.0)
    cg = transform_reference(c, (0.0, 0.0, z))
    assert cg[0, 4] == pytest.approx(mu26 + z * mu22, rel=1e-14)
    assert cg[4, 4] == pytest.approx(mu66 + 2 * z * mu26 + z * z * mu22, rel=1e-14)
    assert cg[1, 3] == pytest.approx(-(mu26 + z * mu22), rel=1e-14)  # axisymmetry sign
    assert cg[2, 2] == pytest.approx(0.3)  # heave unaffected by a vertical offset


def test_transformation_preserves_kinetic_energy():
    """Hand-derived check: the same rigid motion seen from P and O has the same energy,
    with v_O = v_P + omega x (O - P) computed by np.cross (no J matrix)."""
    rng = np.random.default_rng(3)
    b = rng.normal(size=(6, 6))
    a_o = b @ b.T + 6 * np.eye(6)
    d = rng.normal(size=3)
    a_p = transform_reference(a_o, d)
    for _ in range(5):
        v, w = rng.normal(size=3), rng.normal(size=3)
        u_p = np.r_[v, w]
        u_o = np.r_[v + np.cross(w, d), w]
        assert u_p @ a_p @ u_p == pytest.approx(u_o @ a_o @ u_o, rel=1e-12)


def test_transformation_of_point_mass_is_rigid_body_mass_matrix():
    """A point mass m at O: about P its 6x6 matrix is [[m I, -m[d]x], [m[d]x, m(d.d I - d d^T)]]."""
    m, d = 2.5, np.array([0.3, -0.4, 1.2])
    a_o = np.zeros((6, 6))
    a_o[:3, :3] = m * np.eye(3)
    s = np.array([[0, -d[2], d[1]], [d[2], 0, -d[0]], [-d[1], d[0], 0]])
    ref = np.block([[m * np.eye(3), -m * s], [m * s, m * (d @ d * np.eye(3) - np.outer(d, d))]])
    np.testing.assert_allclose(transform_reference(a_o, d), ref, atol=1e-14)


def _spec(shape, keel, am, mass=None):
    mass = mass or 0.5 * 1025.0 * shape.volume
    return BuoySpec(
        mass=mass,
        shape=shape,
        keel_z=keel,
        inertia_axial=1.0,
        inertia_transverse=1.0,
        added_mass=am,
    )


def test_hemisphere_zero_frequency_about_g():
    """Hulme (validation-refs 4.2) at zero frequency: heave 0.8310, surge 0.5 of rho 2/3 pi a^3
    about the centre; a sphere's rotation about its centre moves no fluid, so about G (a
    distance d below the centre) A55 = A11 d^2 and A15 = -A11 d (parallel axes)."""
    a, d = 0.8, 0.25
    pb = pack_buoy(
        _spec(Sphere(a), -(a - d), AddedMassSpec(source="hulme_hemisphere", scaling="constant"))
    )
    rho = 1000.0
    out = np.zeros((6, 6))
    added_mass_body(pb.bp, rho, 123.0, out)  # constant scaling: the wetted volume is ignored
    m_h = rho * 2 / 3 * math.pi * a**3
    assert out[2, 2] == pytest.approx(0.8310 * m_h, rel=1e-12)
    assert out[0, 0] == pytest.approx(0.5 * m_h, rel=1e-12)
    assert out[4, 4] == pytest.approx(0.5 * m_h * d * d, rel=1e-12)
    assert out[0, 4] == pytest.approx(0.5 * m_h * d, rel=1e-12)  # centre above G: z_ref = +d
    assert pb.added_mass_sources["C_A11"] == "hulme_hemisphere"


def test_hemisphere_infinite_frequency():
    a = 0.5
    pb = pack_buoy(
        _spec(
            Sphere(a),
            -a,
            AddedMassSpec(source="hulme_hemisphere", frequency="infinite", scaling="constant"),
        )
    )
    out = np.zeros((6, 6))
    added_mass_body(pb.bp, 1.0, 0.0, out)
    m_h = 2 / 3 * math.pi * a**3
    assert out[2, 2] == pytest.approx(0.5 * m_h)
    assert out[0, 0] == pytest.approx(0.2732 * m_h)


def test_lamb_submerged_spheroid_packed():
    a, c = 0.4, 1.2
    pb = pack_buoy(
        _spec(
            Spheroid(a, c),
            -c,
            AddedMassSpec(source="lamb_spheroid", submerged=True, scaling="constant"),
        )
    )
    out = np.zeros((6, 6))
    added_mass_body(pb.bp, 1.0, 0.0, out)
    vol = 4 / 3 * math.pi * a * a * c
    k1, k2, kr = PROLATE[3.0]
    # table rounding 1e-6 relative to values of order 1
    assert out[2, 2] / vol == pytest.approx(k1, abs=2e-6)
    assert out[0, 0] / vol == pytest.approx(k2, abs=2e-6)
    assert out[4, 4] / (vol * (a * a + c * c) / 5) == pytest.approx(kr, abs=2e-6)


def test_lamb_floating_needs_missing_coefficients():
    from tetherdyn.errors import InputError

    with pytest.raises(InputError, match="C_A11"):
        pack_buoy(_spec(Spheroid(1.0, 0.5), -0.5, AddedMassSpec(source="lamb_spheroid")))
    pb = pack_buoy(
        _spec(
            Spheroid(1.0, 0.5),
            -0.5,
            AddedMassSpec(source="lamb_spheroid", C_A11=1.2, C_A26=0.0, C_A66=0.1),
        )
    )
    assert pb.added_mass_sources == {
        "C_A11": "user",
        "C_A26": "user",
        "C_A66": "user",
        "C_A22": "lamb_spheroid",
        "C_A33": "lamb_spheroid",
    }


def test_rotate_to_global_matches_numpy():
    rng = np.random.default_rng(1)
    a = rng.normal(size=(6, 6))
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    t = np.zeros((6, 6))
    t[:3, :3] = t[3:, 3:] = q
    out = np.zeros((6, 6))
    rotate_6x6(a, q, out)
    np.testing.assert_allclose(out, t @ a @ t.T, atol=1e-13)


def test_capytaine_cylinder_infinite_frequency():
    """ecosystem.md 3.3: cylinder R 1 m, draft 1.5 m, rho 1000: A33(inf) ~ 1886 kg (panel code,
    converged to ~0.1 %; we use a coarser mesh: 3 %)."""
    pytest.importorskip("capytaine")
    from tetherdyn.buoy.bem import capytaine_added_mass

    a, vol = capytaine_added_mass(VerticalCylinder(1.0, 3.0), -1.0, 1.5, "infinite")
    assert a[2, 2] * 1000.0 == pytest.approx(1886.0, rel=0.03)
    assert vol == pytest.approx(math.pi * 1.5)
