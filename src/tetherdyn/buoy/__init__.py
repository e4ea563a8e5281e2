"""tetherdyn.buoy: rigid axisymmetric buoy -- shapes, geometry, hydrostatics, added mass, loads.

Physics layer (SI, Numba kernels). The typed description is :class:`BuoySpec`;
:func:`pack_buoy` turns it into the packed arrays the kernels read (layout in
:mod:`tetherdyn.buoy.params`); :func:`tetherdyn.buoy.loads.total_loads` is the load kernel of
the equations of motion and :func:`tetherdyn.buoy.added_mass.added_mass_global` its added-mass
matrix.
"""

from tetherdyn.buoy.geometry import (
    centre_of_buoyancy,
    diameter,
    draft_for_displacement,
    horizontal_projected_area,
    vertical_projected_area,
    waterplane_area,
    waterplane_inertia,
    wetted_volume,
)
from tetherdyn.buoy.params import PackedBuoy, pack_buoy
from tetherdyn.buoy.shapes import Profile, Shape, Sphere, Spheroid, VerticalCylinder
from tetherdyn.buoy.spec import (
    AddedMassSpec,
    BuoySpec,
    ConcentratedLoad,
    WindLoad,
    keel_z_from_centre,
)

__all__ = [
    "AddedMassSpec",
    "BuoySpec",
    "ConcentratedLoad",
    "PackedBuoy",
    "Profile",
    "Shape",
    "Sphere",
    "Spheroid",
    "VerticalCylinder",
    "WindLoad",
    "centre_of_buoyancy",
    "diameter",
    "draft_for_displacement",
    "horizontal_projected_area",
    "keel_z_from_centre",
    "pack_buoy",
    "vertical_projected_area",
    "waterplane_area",
    "waterplane_inertia",
    "wetted_volume",
]
