"""Capytaine (BEM) added mass of axisymmetric hulls vs closed forms (validation-refs 4.1, 4.2).

Mesh error. Capytaine's constant panels converge about linearly in the panel size here, and
they over-predict: on a unit sphere in unbounded fluid we measured surge +5.1 % / heave +2.5 %
at 24 x 24 panels (around x along) and +2.7 % / +1.7 % at 48 x 48; on spheroids at 48 x 48 the
transverse and rotational coefficients are +1.4 to +2.8 % and the axial ones +1.7 %. Each
tolerance below is that measured error plus a margin (the values are the exact-volume
normalised coefficients; the inscribed mesh itself is 0.3 % smaller in volume).
"""

import math

import numpy as np
import pytest

cpt = pytest.importorskip("capytaine")

from tetherdyn.buoy import (  # noqa: E402
    AddedMassSpec,
    BuoySpec,
    Profile,
    Sphere,
    Spheroid,
    VerticalCylinder,
    pack_buoy,
)
from tetherdyn.buoy.added_mass import (  # noqa: E402
    HULME_HEAVE_INF,
    HULME_HEAVE_ZERO,
    HULME_SURGE_INF,
    added_mass_body,
    lamb_spheroid,
    transform_reference,
)
from tetherdyn.buoy.bem import (  # noqa: E402
    capytaine_added_mass,
    capytaine_added_mass_unbounded,
    wetted_profile,
)
from tetherdyn.errors import InputError  # noqa: E402

A = 1.0  # sphere radius [m]
V_SPHERE = 4.0 / 3.0 * math.pi * A**3
V_HEMI = 0.5 * V_SPHERE


@pytest.fixture(scope="module")
def cache_file(tmp_path_factory):
    return str(tmp_path_factory.mktemp("bem") / "hemisphere.npz")


@pytest.fixture(scope="module")
def sphere_fine():
    # 48 pieces along the meridian (pi/48 apart) x 48 around: its lower half is exactly the
    # floating hemisphere mesh below (24 pieces over pi/2), G at the centre
    return capytaine_added_mass_unbounded(Sphere(A), -A, n_theta=48, n_profile=48)


@pytest.fixture(scope="module")
def hemisphere(cache_file):
    # default resolution (48 around, 24 along) -- the one pack_buoy uses -- cached to a file
    return {
        f: capytaine_added_mass(Sphere(A), -A, A, f, cache_path=cache_file)
        for f in ("zero", "infinite")
    }


def test_unbounded_sphere_is_half_displaced_mass(sphere_fine):
    """Sphere in unbounded fluid: A11 = A22 = A33 = rho V / 2, no rotational added inertia."""
    a, vol = sphere_fine
    assert vol == pytest.approx(V_SPHERE, rel=1e-12)  # exact hull volume is returned
    # mesh error +2.7 % (surge) / +1.7 % (heave) measured at 48 x 48, see module notes
    assert a[0, 0] / vol == pytest.approx(0.5, rel=0.035)
    assert a[2, 2] / vol == pytest.approx(0.5, rel=0.025)
    # rotation of a sphere about its centre moves no fluid: measured 8e-7 rho V a^2 (the
    # faceted mesh is not a sphere); 1e-4 allows for that facet effect
    assert abs(a[4, 4]) / (vol * A**2) < 1e-4
    assert abs(a[0, 4]) / (vol * A) < 1e-4  # no coupling about the centre, same reason
    # the mesh has 48-fold symmetry: surge = sway exactly, up to solver round-off
    assert a[1, 1] == pytest.approx(a[0, 0], rel=1e-9)


def test_unbounded_sphere_converges_to_half(sphere_fine):
    """Halving the panel size halves the error (first-order convergence toward 1/2)."""
    a_c, vol = capytaine_added_mass_unbounded(Sphere(A), -A, n_theta=24, n_profile=24)
    a_f = sphere_fine[0]
    for i in (0, 2):
        err_c = a_c[i, i] / vol - 0.5
        err_f = a_f[i, i] / vol - 0.5
        # measured ratio 1.9 (surge) and 1.4 (heave); > 1.3 means the error really shrinks
        # with the mesh (a wrong limit would not), < 2.5 excludes accidental cancellation
        assert 1.3 < err_c / err_f < 2.5


def test_hemisphere_zero_frequency_surge_is_half_double_body(hemisphere, sphere_fine):
    """Rigid-wall image at omega = 0: A11(hemisphere) = 1/2 A11(whole sphere, unbounded fluid),
    i.e. 0.5 rho V_hemisphere (validation-refs 4.2)."""
    a0, vol = hemisphere["zero"]
    assert vol == pytest.approx(V_HEMI, rel=1e-12)
    # identical panels (the lower half of the sphere mesh), so the mesh error cancels: the
    # image identity holds to 2e-5 (Capytaine evaluates the image term of its free-surface
    # Green function separately); 1e-4
    assert a0[0, 0] == pytest.approx(0.5 * sphere_fine[0][0, 0], rel=1e-4)
    # closed form 0.5 rho V_h; mesh error +2.7 % (module notes)
    assert a0[0, 0] / vol == pytest.approx(0.5, rel=0.035)


def test_hemisphere_heave_hulme(hemisphere, sphere_fine):
    """Hulme (1982), validation-refs 4.2: heave mu33(0) = 0.8310, mu33(inf) = 0.5,
    surge mu11(inf) = 0.2732 (mu = A / (rho 2/3 pi a^3))."""
    a0, vol = hemisphere["zero"]
    ainf, _ = hemisphere["infinite"]
    # measured 0.8400 (+1.1 %, the breathing image converges slowly); 2 %
    assert a0[2, 2] / vol == pytest.approx(HULME_HEAVE_ZERO, rel=0.02)
    # measured 0.5087 (+1.7 %, same as the unbounded sphere's heave); 2.5 %
    assert ainf[2, 2] / vol == pytest.approx(HULME_HEAVE_INF, rel=0.025)
    # phi = 0 image at infinite frequency: heave = 1/2 double-body heave, same panels, 1e-4
    assert ainf[2, 2] == pytest.approx(0.5 * sphere_fine[0][2, 2], rel=1e-4)
    # measured 0.2820 (+3.2 %, surge converges slowest); 4.5 %
    assert ainf[0, 0] / vol == pytest.approx(HULME_SURGE_INF, rel=0.045)


@pytest.mark.slow
@pytest.mark.parametrize(
    ("a", "c", "tol_axial", "tol_lateral", "tol_rot"),
    [
        # prolate c/a = 2, measured +1.65 % / +2.79 % / +2.80 % at 48 x 48
        (0.5, 1.0, 0.025, 0.035, 0.035),
        # oblate c/a = 0.5, measured +1.78 % / +2.50 % / +1.37 % at 48 x 48
        (1.0, 0.5, 0.025, 0.035, 0.025),
    ],
)
def test_lamb_spheroid_unbounded(a, c, tol_axial, tol_lateral, tol_rot):
    """Lamb's inertia coefficients (validation-refs 4.1) vs Capytaine, spheroid in unbounded
    fluid, rotations about its centre. Tolerances: measured mesh error + about 0.7 %."""
    k_ax, k_eq, k_rot = lamb_spheroid(a, c)
    am, vol = capytaine_added_mass_unbounded(Spheroid(a, c), -c, n_theta=48, n_profile=48)
    assert vol == pytest.approx(4.0 / 3.0 * math.pi * a * a * c, rel=1e-12)
    inertia = vol * (a * a + c * c) / 5.0
    assert am[2, 2] / vol == pytest.approx(k_ax, rel=tol_axial)
    assert am[0, 0] / vol == pytest.approx(k_eq, rel=tol_lateral)
    assert am[4, 4] / inertia == pytest.approx(k_rot, rel=tol_rot)
    assert am[3, 3] == pytest.approx(am[4, 4], rel=1e-9)  # roll = pitch by the mesh's symmetry


# validation-refs 4.3, prolate c/a = 2 half-immersed (centre on the free surface), derived by
# the reference's author from spheroidal harmonics (not Bai's tables): per rho V_h, per
# rho V_h (a^2 + c^2)/5 and per rho V_h c, about the waterplane centre
PROLATE_2_FLOATING = {
    "zero": {"A33": 0.32079, "A11": 0.70421, "A55": 0.27794, "A15": -0.19806},
    "infinite": {"A33": 0.21002, "A55": 0.23942},
}
# measured at 48 x 24: zero +1.38 / +2.79 / +2.94 / +2.93 %, infinite +1.64 / +2.80 %
# (the same first-order mesh error as the unbounded spheroid); tolerances add 0.6-0.9 %
PROLATE_2_TOL = {"A33": 0.02, "A11": 0.035, "A55": 0.035, "A15": 0.035}


@pytest.mark.slow
@pytest.mark.parametrize("frequency", ["zero", "infinite"])
def test_floating_prolate_spheroid(frequency):
    """Half-immersed prolate spheroid, rotations about the waterplane centre: heave, surge,
    pitch and the surge-pitch coupling (its sign: added mass below the reference, A15 < 0)."""
    a, c = 0.5, 1.0
    am, vol = capytaine_added_mass(Spheroid(a, c), -c, c, frequency)
    scale = {"A33": vol, "A11": vol, "A55": vol * (a * a + c * c) / 5.0, "A15": vol * c}
    got = {"A33": am[2, 2], "A11": am[0, 0], "A55": am[4, 4], "A15": am[0, 4]}
    for name, ref in PROLATE_2_FLOATING[frequency].items():
        assert got[name] / scale[name] == pytest.approx(ref, rel=PROLATE_2_TOL[name]), name


def test_profile_hull_hemisphere():
    """A Profile hull through points of the unit sphere floats as Hulme's hemisphere."""
    th = np.linspace(0.0, math.pi, 49)
    hull = Profile(1.0 - np.cos(th), np.sin(th))
    am, _ = capytaine_added_mass(hull, -1.0, 1.0, "zero")
    # per the exact hemisphere volume (the profile's chord volume is 0.1 % smaller); the
    # vertices are those of the Sphere mesh, measured 0.8400 (+1.1 %); 2 %
    assert am[2, 2] / V_HEMI == pytest.approx(HULME_HEAVE_ZERO, rel=0.02)
    # flat-bottomed profile: the mesh is closed on the axis at the keel
    pts = wetted_profile(Profile([0.0, 1.0, 2.0], [0.6, 0.6, 0.3]), 1.5, 12)
    assert pts[0].tolist() == [0.0, 0.0, -1.5]
    assert pts[-1].tolist() == pytest.approx([0.45, 0.0, 0.0])  # r(1.5) on the cone


@pytest.mark.parametrize("frequency", ["zero", "infinite"])
def test_reference_point_transformation(frequency):
    """A floating cylinder computed by Capytaine with rotations about two centres O and P:
    A_P = J^T A_O J (tetherdyn.buoy.added_mass.transform_reference), i.e. for O a height d
    above P, A15_P = A15_O + d A11 and A55_P = A55_O + 2 d A15_O + d^2 A11."""
    cyl = VerticalCylinder(0.8, 2.0)
    draft = 1.2
    # keel 1.5 m below G -> G 0.3 m below the waterline; keel 0.3 m below G -> G 0.9 m below
    a_o, _ = capytaine_added_mass(cyl, -1.5, draft, frequency, n_theta=16, n_profile=10)
    a_p, _ = capytaine_added_mass(cyl, -0.3, draft, frequency, n_theta=16, n_profile=10)
    d = 1.2  # O (the first G, z = -0.3 m) lies 1.2 m above P (the second G, z = -1.5 m)
    # same panels and a linear relation between the rotation boundary conditions: the identity
    # holds to the linear solver's round-off; 1e-9 of the largest entry
    scale = np.max(np.abs(a_p))
    np.testing.assert_allclose(transform_reference(a_o, (0.0, 0.0, d)), a_p, atol=1e-9 * scale)
    a11, a15 = a_o[0, 0], a_o[0, 4]
    assert abs(a15) > 0.05 * a11 * draft  # a real coupling, not a trivial zero
    assert a_p[0, 4] == pytest.approx(a15 + d * a11, rel=1e-9)
    assert a_p[4, 4] == pytest.approx(a_o[4, 4] + 2 * d * a15 + d * d * a11, rel=1e-9)
    # axisymmetry: sway-roll A24 = -A15 (added_mass.py module notes), exact for this mesh
    assert a_p[1, 3] == pytest.approx(-a_p[0, 4], rel=1e-9)
    assert a_p[2, 2] == pytest.approx(a_o[2, 2], rel=1e-9)  # heave does not depend on G


def test_cache_hit_skips_the_solve(tmp_path, monkeypatch):
    path = str(tmp_path / "case.bem.npz")
    args = (VerticalCylinder(0.5, 1.0), -0.4, 0.6)
    a1, v1 = capytaine_added_mass(*args, "zero", n_theta=8, n_profile=6, cache_path=path)

    calls = []

    def no_solve(self, problem, *a, **k):
        calls.append(problem)
        raise AssertionError("the cache should have been used")

    monkeypatch.setattr(cpt.BEMSolver, "solve", no_solve)
    a2, v2 = capytaine_added_mass(*args, "zero", n_theta=8, n_profile=6, cache_path=path)
    assert not calls
    assert np.array_equal(a1, a2) and v1 == v2  # bit-identical (read back from the file)
    # any change of an input is a miss: frequency, mesh resolution, G (keel_z), draft
    for kw in (
        {"frequency": "infinite"},
        {"n_theta": 12},
        {"n_profile": 8},
        {"keel_z": -0.5},
        {"draft": 0.7},
    ):
        call = dict(shape=args[0], keel_z=-0.4, draft=0.6, frequency="zero", n_theta=8, n_profile=6)
        call.update(kw)
        with pytest.raises(AssertionError, match="cache should have been used"):
            capytaine_added_mass(**call, cache_path=path)
    assert len(calls) == 5
    monkeypatch.undo()
    # a second entry joins the first in the same file
    a3, _ = capytaine_added_mass(*args, "infinite", n_theta=8, n_profile=6, cache_path=path)
    with np.load(path) as f:
        assert sum(k.startswith("A_") for k in f.files) == 2
        meta = [str(f[k]) for k in f.files if k.startswith("M_")]
    assert all(cpt.__version__ in m for m in meta)  # provenance: Capytaine's version
    a4, _ = capytaine_added_mass(*args, "zero", n_theta=8, n_profile=6, cache_path=path)
    assert np.array_equal(a1, a4) and not np.array_equal(a1, a3)


def test_pack_buoy_with_capytaine_source(hemisphere, cache_file, monkeypatch):
    """The resolver path (AddedMassSpec source 'capytaine') at the default resolution hits
    the hemisphere cache and scales to Hulme's dimensional added mass."""

    def no_solve(self, problem, *a, **k):
        raise AssertionError("the cache should have been used")

    monkeypatch.setattr(cpt.BEMSolver, "solve", no_solve)
    am = AddedMassSpec(source="capytaine", draft=A, scaling="constant", cache_path=cache_file)
    spec = BuoySpec(
        mass=500.0 * V_SPHERE,
        shape=Sphere(A),
        keel_z=-A,
        inertia_axial=1.0,
        inertia_transverse=1.0,
        added_mass=am,
    )
    pb = pack_buoy(spec)
    assert set(pb.added_mass_sources.values()) == {"capytaine"}
    rho = 1025.0
    out = np.zeros((6, 6))
    added_mass_body(pb.bp, rho, 0.0, out)
    # Hulme 0.8310 rho V_h; mesh error +1.1 % (test_hemisphere_heave_hulme); 2 %
    assert out[2, 2] == pytest.approx(HULME_HEAVE_ZERO * rho * V_HEMI, rel=0.02)


def test_wetted_profile_and_bad_inputs():
    pts = wetted_profile(VerticalCylinder(1.0, 3.0), 1.5, 10)
    assert pts[0].tolist() == [0.0, 0.0, -1.5] and pts[-1].tolist() == [1.0, 0.0, 0.0]
    assert np.all(np.diff(pts[:, 2]) >= 0.0)  # keel to waterline
    # the revolved mesh encloses the wetted volume up to the polygon's chord error
    mesh = cpt.RotationSymmetricMesh.from_profile_points(pts, n=64)
    vol = math.pi * 1.5
    # inscribed 64-gon: area ratio sin(2 pi/64) 64/(2 pi) = 0.9984; 1e-3 around that
    assert mesh.volume == pytest.approx(
        vol * 64 * math.sin(2 * math.pi / 64) / (2 * math.pi), rel=1e-3
    )
    with pytest.raises(InputError, match="draft"):
        capytaine_added_mass(Sphere(1.0), -1.0, 2.5)
    with pytest.raises(InputError, match="frequency"):
        capytaine_added_mass(Sphere(1.0), -1.0, 1.0, "high")
    with pytest.raises(InputError, match="n_theta"):
        capytaine_added_mass(Sphere(1.0), -1.0, 1.0, n_theta=4)
