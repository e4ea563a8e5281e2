"""Pack a :class:`~tetherdyn.buoy.spec.BuoySpec` into the flat arrays the load kernels read.

Packed layout ``bp`` (a :class:`BuoyParams` named tuple; never changes during a run)
------------------------------------------------------------------------------------
``bp = BuoyParams(ipar, rpar, prof, amass, attach, cl_int, cl_real, cl_table, wind)``

* ``ipar`` int64[16], indices ``I_*``:
  ``I_SHAPE`` (:class:`~tetherdyn.enums.BuoyShape`), ``I_HYDRO``
  (:class:`~tetherdyn.enums.Hydrostatics`), ``I_DRAG`` and ``I_INERTIA``
  (:class:`~tetherdyn.enums.LoadIntegration`), ``I_NSTRIPS``, ``I_NSLICES``, ``I_AMSCALE``
  (:class:`~tetherdyn.enums.AddedMassScaling`), ``I_NATT``, ``I_NCL``, ``I_NWIND``.
* ``rpar`` float64[24], indices ``R_*``: ``R_MASS`` [kg]; ``R_IXX, R_IYY, R_IZZ, R_IXY, R_IXZ,
  R_IYZ`` inertia tensor about G, body axes [kg m^2]; ``R_KEEL`` keel z' [m]; ``R_SA, R_SB,
  R_HEIGHT`` shape parameters ``sr = [a, b, H]`` [m] (see :mod:`tetherdyn.buoy.geometry`);
  ``R_RMAX`` maximum radius r_w [m]; ``R_CD_AX, R_CD_TR`` drag coefficients (axial,
  transverse); ``R_AM_VREF`` reference volume of the added mass [m^3] (constant scaling);
  ``R_TAN_MAX`` cap on tan(theta_rel) of the axial waterplane moment.
* ``prof`` float64[n, 6]: profile table (``zeta, r, V_cum, M_cum, A_cum, r_cummax``), (0, 6)
  for closed-form shapes.
* ``amass`` float64[6, 6]: added-mass coefficients **about G in body axes per unit rho V**
  (translation block [-], coupling [m], rotation [m^2]; DOF order x', y', z', rx', ry', rz').
  Dimensional matrix ``A = rho * V * amass`` with V the wetted volume (``WETTED``) or
  ``rpar[R_AM_VREF]`` (``CONSTANT``); see :func:`tetherdyn.buoy.added_mass.added_mass_body`.
* ``attach`` float64[n_att, 3]: tether attachment points, body frame [m].
* ``cl_int`` int64[n_cl, 4]: ``time kind`` (:class:`~tetherdyn.enums.LoadTime`), ``frame``
  (:class:`~tetherdyn.enums.LoadFrame`), ``table start row``, ``table rows``.
* ``cl_real`` float64[n_cl, 11]: ``px, py, pz`` (body) [m], ``F0x, F0y, F0z`` [N],
  ``F1x, F1y, F1z`` [N], ``omega`` [rad/s], ``phase`` [rad].
* ``cl_table`` float64[m, 4]: concatenated tables ``t, Fx, Fy, Fz``.
* ``wind`` float64[n_w, 8]: ``px, py, pz`` (body) [m], ``Ux, Uy, Uz`` [m/s], ``C_D A`` [m^2],
  ``rho_air`` [kg/m^3].
"""

from __future__ import annotations

from collections import namedtuple
from dataclasses import dataclass

import numpy as np

from tetherdyn.buoy.added_mass import resolve_added_mass
from tetherdyn.buoy.spec import BuoySpec
from tetherdyn.enums import AddedMassScaling, Hydrostatics, LoadFrame, LoadIntegration, LoadTime

#: The packed buoy of the module docstring (field access compiles like indexing).
BuoyParams = namedtuple("BuoyParams", "ipar rpar prof amass attach cl_int cl_real cl_table wind")

I_SHAPE, I_HYDRO, I_DRAG, I_INERTIA, I_NSTRIPS, I_NSLICES, I_AMSCALE = 0, 1, 2, 3, 4, 5, 6
I_NATT, I_NCL, I_NWIND = 7, 8, 9
N_IPAR = 16

R_MASS, R_IXX, R_IYY, R_IZZ, R_IXY, R_IXZ, R_IYZ = 0, 1, 2, 3, 4, 5, 6
R_KEEL, R_SA, R_SB, R_HEIGHT, R_RMAX = 7, 8, 9, 10, 11
R_CD_AX, R_CD_TR, R_AM_VREF, R_TAN_MAX = 12, 13, 14, 15
N_RPAR = 24

#: Default cap on tan(theta_rel) in the axial waterplane moment (about 84 degrees).
TAN_MAX_DEFAULT = 10.0


@dataclass
class PackedBuoy:
    """Kernel arrays of a buoy plus the metadata results report.

    Attributes
    ----------
    bp : BuoyParams
        The packed tuple (module docstring).
    added_mass_sources : dict
        Source of every added-mass coefficient (``"user"``, ``"lamb_spheroid"``,
        ``"hulme_hemisphere"``, ``"capytaine"``), keyed ``C_A11`` ... ``C_A66``.
    added_mass_reference_z : float
        Body z' [m] of the point the coefficients referred to before transformation to G.
    """

    bp: BuoyParams
    added_mass_sources: dict
    added_mass_reference_z: float


def pack_buoy(spec: BuoySpec) -> PackedBuoy:
    """Build the packed kernel arrays of ``spec`` (see the module docstring)."""
    spec.validate()
    kind, sr, prof = spec.shape.pack()
    ipar = np.zeros(N_IPAR, dtype=np.int64)
    rpar = np.zeros(N_RPAR)
    ipar[I_SHAPE] = kind
    ipar[I_HYDRO] = Hydrostatics.EXACT if spec.hydrostatics == "exact" else Hydrostatics.AXIAL
    ipar[I_DRAG] = (
        LoadIntegration.STRIPS if spec.drag_integration == "strips" else LoadIntegration.POINT
    )
    ipar[I_INERTIA] = (
        LoadIntegration.STRIPS if spec.inertia_integration == "strips" else LoadIntegration.POINT
    )
    ipar[I_NSTRIPS] = int(spec.n_strips)
    ipar[I_NSLICES] = int(spec.n_slices)
    rpar[R_MASS] = spec.mass
    it = spec.inertia
    rpar[R_IXX], rpar[R_IYY], rpar[R_IZZ] = it[0, 0], it[1, 1], it[2, 2]
    rpar[R_IXY], rpar[R_IXZ], rpar[R_IYZ] = it[0, 1], it[0, 2], it[1, 2]
    rpar[R_KEEL] = spec.keel_z
    rpar[R_SA], rpar[R_SB], rpar[R_HEIGHT] = sr
    rpar[R_RMAX] = spec.shape.max_radius
    rpar[R_CD_AX], rpar[R_CD_TR] = spec.drag_axial, spec.drag_transverse
    rpar[R_TAN_MAX] = TAN_MAX_DEFAULT

    am = resolve_added_mass(spec.added_mass, spec.shape, spec.keel_z)
    ipar[I_AMSCALE] = (
        AddedMassScaling.WETTED
        if spec.added_mass.scaling == "wetted"
        else AddedMassScaling.CONSTANT
    )
    rpar[R_AM_VREF] = am.reference_volume

    attach = np.zeros((len(spec.attachment_points), 3))
    for j, p in enumerate(spec.attachment_points):
        attach[j] = p
    ipar[I_NATT] = attach.shape[0]

    ncl = len(spec.concentrated_loads)
    cl_int = np.zeros((ncl, 4), dtype=np.int64)
    cl_real = np.zeros((ncl, 11))
    tables = []
    row = 0
    for j, cl in enumerate(spec.concentrated_loads):
        cl_int[j, 0] = {
            "constant": LoadTime.CONSTANT,
            "sinusoidal": LoadTime.SINUSOIDAL,
            "table": LoadTime.TABLE,
        }[cl.time]
        cl_int[j, 1] = LoadFrame.BODY if cl.frame == "body" else LoadFrame.GLOBAL
        cl_real[j, 0:3] = cl.point
        cl_real[j, 3:6] = cl.force
        cl_real[j, 6:9] = cl.amplitude
        cl_real[j, 9], cl_real[j, 10] = cl.omega, cl.phase
        if cl.time == "table":
            tab = np.asarray(cl.table, dtype=float)
            cl_int[j, 2], cl_int[j, 3] = row, tab.shape[0]
            tables.append(tab)
            row += tab.shape[0]
    cl_table = np.vstack(tables) if tables else np.zeros((0, 4))
    ipar[I_NCL] = ncl

    wind = np.zeros((len(spec.wind_loads), 8))
    for j, w in enumerate(spec.wind_loads):
        wind[j, 0:3] = w.point
        wind[j, 3:6] = w.velocity
        wind[j, 6] = w.drag_coefficient * w.area
        wind[j, 7] = w.air_density
    ipar[I_NWIND] = wind.shape[0]

    bp = BuoyParams(
        ipar,
        rpar,
        np.ascontiguousarray(prof),
        am.matrix_g,
        attach,
        cl_int,
        cl_real,
        np.ascontiguousarray(cl_table),
        wind,
    )
    return PackedBuoy(
        bp=bp, added_mass_sources=dict(am.sources), added_mass_reference_z=am.reference_z
    )
