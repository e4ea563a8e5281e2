"""Bad buoy input raises InputError naming the field, the value and what is allowed."""

import numpy as np
import pytest

from tetherdyn.buoy import AddedMassSpec, BuoySpec, Profile, Sphere, Spheroid, VerticalCylinder
from tetherdyn.errors import InputError

AM = AddedMassSpec(C_A11=0.5, C_A22=0.5, C_A33=0.5, C_A26=0.0, C_A66=0.0)


def make(**kw):
    base = dict(
        mass=100.0,
        shape=VerticalCylinder(0.5, 2.0),
        keel_z=-0.8,
        inertia_axial=10.0,
        inertia_transverse=20.0,
        added_mass=AM,
    )
    base.update(kw)
    return BuoySpec(**base)


def test_valid_spec_passes():
    make(attachment_points=[(0.0, 0.0, -0.8), (0.5, 0.0, 0.2)])


@pytest.mark.parametrize(
    ("kw", "field"),
    [
        ({"mass": 0.0}, "buoy.mass"),
        ({"mass": -3.0}, "buoy.mass"),
        ({"inertia_axial": 0.0}, "buoy.inertia_axial"),
        ({"inertia_transverse": -1.0}, "buoy.inertia_transverse"),
        ({"inertia_tensor": np.diag([1.0, 1.0, -1.0])}, "buoy.inertia_tensor"),
        ({"inertia_tensor": np.diag([1.0, 1.0, 5.0])}, "buoy.inertia_tensor"),  # I1 + I2 < I3
        ({"keel_z": 0.3}, "buoy.keel_z"),  # G below the keel
        ({"keel_z": -2.5}, "buoy.keel_z"),  # G above the top
        ({"attachment_points": [(0.0, 0.0, -1.5)]}, "buoy.attachment_points[0]"),
        ({"attachment_points": [(0.0, 0.0, -0.8), (1.0, 0.0, 0.0)]}, "buoy.attachment_points[1]"),
        ({"drag_axial": -0.1}, "buoy.drag_axial"),
        ({"initial_orientation": (1.0, 1.0, 0.0, 0.0)}, "buoy.initial_orientation"),
        ({"hydrostatics": "wet"}, "buoy.hydrostatics"),
    ],
)
def test_bad_spec(kw, field):
    with pytest.raises(InputError) as exc:
        make(**kw)
    assert exc.value.field == field
    assert field in str(exc.value)


def test_attachment_tolerance_is_respected():
    make(attachment_points=[(0.0, 0.0, -0.85)])  # 5 cm below the keel: within 5 % of 2 m
    with pytest.raises(InputError):
        make(attachment_points=[(0.0, 0.0, -0.85)], hull_tolerance=0.01)


@pytest.mark.parametrize(
    ("z", "r", "field"),
    [
        ([0.0, 1.0, 2.0], [0.0, -0.1, 0.0], "shape.profile.r[1]"),
        ([0.0, 1.0, 0.5], [0.0, 0.3, 0.0], "shape.profile.z[2]"),
        ([1.0, 1.0], [0.3, 0.3], "shape.profile.z"),
        ([0.0, 1.0], [0.0, 0.0], "shape.profile.r"),
        ([0.0], [0.2], "shape.profile"),
    ],
)
def test_bad_profile(z, r, field):
    with pytest.raises(InputError) as exc:
        Profile(z, r)
    assert exc.value.field == field


@pytest.mark.parametrize(
    ("ctor", "field"),
    [
        (lambda: Sphere(0.0), "shape.radius"),
        (lambda: Spheroid(1.0, -1.0), "shape.b"),
        (lambda: VerticalCylinder(1.0, float("nan")), "shape.height"),
    ],
)
def test_bad_closed_shapes(ctor, field):
    with pytest.raises(InputError) as exc:
        ctor()
    assert exc.value.field == field


def test_user_added_mass_needs_all_coefficients():
    from tetherdyn.buoy import pack_buoy

    with pytest.raises(InputError) as exc:
        pack_buoy(make(added_mass=AddedMassSpec(C_A11=0.5)))
    assert exc.value.field == "buoy.added_mass.C_A22"


def test_closed_form_needs_matching_shape():
    from tetherdyn.buoy import pack_buoy

    with pytest.raises(InputError) as exc:
        pack_buoy(make(added_mass=AddedMassSpec(source="hulme_hemisphere")))
    assert exc.value.field == "buoy.added_mass.source"
