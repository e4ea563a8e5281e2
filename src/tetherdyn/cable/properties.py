"""Mooring-line properties: constitutive laws, line types and the seabed (Python-level specs).

These small frozen dataclasses validate their inputs on construction (an
:class:`~tetherdyn.errors.InputError` names the offending field) and are turned into the flat
arrays the kernels read by :mod:`tetherdyn.cable.pack`.

Constitutive laws :math:`\\varepsilon(T)` (strain per unstretched length as a function of the
tension magnitude :math:`T \\ge 0`; a cable carries no compression, so only :math:`T \\ge 0` is
ever evaluated, MODEL.md section 1):

* :class:`ElasticLaw` -- :math:`T = EA\\,\\varepsilon`.
* :class:`PolynomialLaw` -- :math:`T = c_1\\varepsilon + c_2\\varepsilon^2 + c_3\\varepsilon^3`
  (the thesis fitted this cubic to its rubber tether), required to be strictly increasing on
  :math:`[0, \\varepsilon_{max}]` and continued linearly beyond with the end slope.
* :class:`TableLaw` -- piecewise-linear (strain, tension) table, strictly increasing in both,
  through the origin (prepended when missing), continued linearly beyond its last point.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tetherdyn.errors import InputError

__all__ = ["ElasticLaw", "LineType", "PolynomialLaw", "Seabed", "TableLaw"]

#: Largest strain accepted for the elastic law when checking that the line can span its ends
#: [-] (100 %: no mooring material stretches to twice its length and survives).
ELASTIC_STRAIN_LIMIT = 1.0


def _pos(name: str, value: float, allow_zero: bool = False) -> float:
    v = float(value)
    ok = math.isfinite(v) and (v >= 0.0 if allow_zero else v > 0.0)
    if not ok:
        raise InputError(name, value, "a finite number " + (">= 0" if allow_zero else "> 0"))
    return v


@dataclass(frozen=True)
class ElasticLaw:
    """Linear elastic law :math:`T = EA\\,\\varepsilon`.

    Parameters
    ----------
    ea : float
        Axial stiffness EA [N], > 0.
    """

    ea: float

    def __post_init__(self) -> None:
        _pos("law.ea", self.ea)

    @property
    def max_strain(self) -> float:
        """Largest strain considered physical, :data:`ELASTIC_STRAIN_LIMIT` [-]."""
        return ELASTIC_STRAIN_LIMIT

    def tension(self, strain: ArrayLike) -> NDArray[np.float64]:
        """Tension at the given strain [N]."""
        return self.ea * np.asarray(strain, dtype=np.float64)

    def tangent_stiffness(self) -> float:
        """Small-strain axial stiffness dT/deps at eps = 0 [N]."""
        return self.ea


@dataclass(frozen=True)
class PolynomialLaw:
    """Cubic tension-strain law :math:`T = c_1\\varepsilon + c_2\\varepsilon^2 + c_3\\varepsilon^3`.

    Parameters
    ----------
    coeffs : sequence of float
        ``(c1, c2, c3)`` [N]; fewer are padded with zeros. ``c1 > 0`` and the tension must be
        strictly increasing on ``[0, max_strain]``.
    max_strain : float, optional
        Upper end of the validated range [-] (default 1.0 = 100 %); beyond it the law is
        continued linearly with the slope at ``max_strain``. Also the largest strain accepted
        when checking that the line can span its ends.
    """

    coeffs: tuple[float, ...]
    max_strain: float = 1.0

    def __post_init__(self) -> None:
        c = [float(x) for x in self.coeffs]
        if not 1 <= len(c) <= 3 or not all(math.isfinite(x) for x in c):
            raise InputError("law.coeffs", self.coeffs, "one to three finite coefficients [N]")
        c = c + [0.0] * (3 - len(c))
        object.__setattr__(self, "coeffs", tuple(c))
        _pos("law.max_strain", self.max_strain)
        if c[0] <= 0.0:
            raise InputError("law.coeffs", self.coeffs, "c1 > 0 (positive small-strain stiffness)")
        # dT/deps = c1 + 2 c2 e + 3 c3 e^2 > 0 on [0, e_max]: check the ends and the vertex
        e_max = float(self.max_strain)
        pts = [0.0, e_max]
        if c[2] != 0.0:
            ev = -c[1] / (3.0 * c[2])
            if 0.0 < ev < e_max:
                pts.append(ev)
        if min(c[0] + 2.0 * c[1] * e + 3.0 * c[2] * e * e for e in pts) <= 0.0:
            raise InputError("law.coeffs", self.coeffs,
                             f"a tension strictly increasing with strain on [0, {e_max}]")

    def tension(self, strain: ArrayLike) -> NDArray[np.float64]:
        """Tension at the given strain (linear continuation past ``max_strain``) [N]."""
        e = np.asarray(strain, dtype=np.float64)
        c1, c2, c3 = self.coeffs
        em = self.max_strain
        ec = np.minimum(e, em)
        t = c1 * ec + c2 * ec**2 + c3 * ec**3
        slope = c1 + 2 * c2 * em + 3 * c3 * em**2
        return np.where(e > em, t + slope * (e - em), t)

    def tangent_stiffness(self) -> float:
        """Small-strain axial stiffness c1 [N]."""
        return self.coeffs[0]


@dataclass(frozen=True)
class TableLaw:
    """Piecewise-linear tension-strain table.

    Parameters
    ----------
    strain : array_like
        Strains [-], strictly increasing, >= 0.
    tension : array_like
        Tensions [N] at those strains, strictly increasing, >= 0. The origin (0, 0) is
        prepended when the table does not start there. Beyond the last point the law is
        continued linearly with the last slope; the last strain is the largest one accepted when
        checking that the line can span its ends.
    """

    strain: NDArray[np.float64]
    tension: NDArray[np.float64]

    def __post_init__(self) -> None:
        e = np.asarray(self.strain, dtype=np.float64).ravel()
        t = np.asarray(self.tension, dtype=np.float64).ravel()
        finite = bool(np.all(np.isfinite(e)) and np.all(np.isfinite(t)))
        if e.size < 1 or e.size != t.size or not finite:
            raise InputError("law.strain", self.strain,
                             "finite strains with one finite tension each")
        if e[0] < 0.0 or t[0] < 0.0:
            raise InputError("law.strain", self.strain, "strains and tensions >= 0")
        if e[0] > 0.0 or t[0] > 0.0:
            if not (e[0] > 0.0 and t[0] > 0.0):
                raise InputError("law.tension", self.tension,
                                 "a table through the origin or starting at e > 0 with T > 0")
            e = np.concatenate(([0.0], e))
            t = np.concatenate(([0.0], t))
        if e.size < 2 or np.any(np.diff(e) <= 0.0):
            raise InputError("law.strain", self.strain, "strictly increasing strains")
        if np.any(np.diff(t) <= 0.0):
            raise InputError("law.tension", self.tension,
                             "strictly increasing tensions (a monotone law)")
        object.__setattr__(self, "strain", e)
        object.__setattr__(self, "tension", t)

    @property
    def max_strain(self) -> float:
        """Last strain of the table [-]."""
        return float(self.strain[-1])

    def tension_at(self, strain: ArrayLike) -> NDArray[np.float64]:
        """Tension at the given strain (linear continuation past the table) [N]."""
        e = np.asarray(strain, dtype=np.float64)
        slope = (self.tension[-1] - self.tension[-2]) / (self.strain[-1] - self.strain[-2])
        t = np.interp(e, self.strain, self.tension)
        return np.where(e > self.strain[-1], self.tension[-1] + slope * (e - self.strain[-1]), t)

    def tangent_stiffness(self) -> float:
        """Slope of the first table segment [N]."""
        return float((self.tension[1] - self.tension[0]) / (self.strain[1] - self.strain[0]))


Law = ElasticLaw | PolynomialLaw | TableLaw


@dataclass(frozen=True)
class LineType:
    """Structural and hydrodynamic properties of a mooring line (per unit unstretched length).

    Parameters
    ----------
    diameter : float
        Hydrodynamic (volume-equivalent) diameter d [m], > 0.
    mass_per_length : float
        Mass per unit unstretched length m [kg/m], > 0.
    cdn, cdt : float
        Normal and tangential drag coefficients [-], >= 0 (MODEL.md section 1: normal drag on
        d, tangential drag on the circumference pi d).
    can : float
        Normal added-mass coefficient C_An [-], >= 0.
    cat : float, optional
        Tangential added-mass coefficient C_At [-], >= 0 (default 0, as in the thesis).
    law : ElasticLaw | PolynomialLaw | TableLaw
        Constitutive law eps(T).
    weight_per_length : float or None, optional
        Submerged weight per unit unstretched length w [N/m]. ``None``: computed at solve time
        from the environment as :math:`w = (m - \\rho \\pi d^2/4) g`. May be zero or negative
        (a buoyant line).
    ba : float, optional
        Internal (structural) axial damping :math:`B_A` [N s], >= 0 (default 0: none), MoorDyn's
        BA: the tension is :math:`T = EA\\,\\varepsilon + B_A\\,\\dot\\varepsilon` in dynamics
        (Kelvin-Voigt; statics has no rate). Elastic law only. MoorDyn's negative BA, a damping
        ratio of its segments' axial modes, depends on its segment length: the deck converter
        turns it into N s (:mod:`tetherdyn.io.moordyn_case`). docs/theory/cable.md, section 15.
    """

    diameter: float
    mass_per_length: float
    cdn: float
    cdt: float
    can: float
    cat: float = 0.0
    law: Law = field(default_factory=lambda: ElasticLaw(1e9))
    weight_per_length: float | None = None
    ba: float = 0.0

    def __post_init__(self) -> None:
        _pos("line_type.diameter", self.diameter)
        _pos("line_type.mass_per_length", self.mass_per_length)
        for name in ("cdn", "cdt", "can", "cat"):
            _pos(f"line_type.{name}", getattr(self, name), allow_zero=True)
        if not isinstance(self.law, ElasticLaw | PolynomialLaw | TableLaw):
            raise InputError("line_type.law", self.law,
                             "an ElasticLaw, PolynomialLaw or TableLaw")
        if self.weight_per_length is not None and not math.isfinite(float(self.weight_per_length)):
            raise InputError("line_type.weight_per_length", self.weight_per_length,
                             "a finite weight [N/m] or None")
        self._check_damping()

    def _check_damping(self) -> None:
        """BA: finite, >= 0 [N s], and only with the elastic law."""
        ba = float(self.ba)
        if not math.isfinite(ba) or ba < 0.0:
            why = (" (MoorDyn's negative BA is a damping ratio of its segments' axial modes: "
                   "give BA in N s, or convert the MoorDyn deck, which turns it into N s)"
                   if math.isfinite(ba) else "")
            raise InputError("line_type.ba", self.ba,
                             "a finite internal damping >= 0 [N s]" + why)
        if ba > 0.0 and not isinstance(self.law, ElasticLaw):
            raise InputError("line_type.ba", self.ba,
                             "0 with a polynomial or table law: internal damping is "
                             "implemented for the elastic law only")
        object.__setattr__(self, "ba", ba)

    def weight(self, rho: float, g: float) -> float:
        """Submerged weight per unit unstretched length w [N/m] in fluid of density ``rho``."""
        if self.weight_per_length is not None:
            return float(self.weight_per_length)
        return (self.mass_per_length - rho * math.pi * self.diameter**2 / 4.0) * g


@dataclass(frozen=True)
class Seabed:
    """Elastic-foundation seabed (plane, optionally sloped about y).

    The seabed surface is :math:`z_b(x) = -h + x\\tan\\theta` (``h = depth``, ``theta = slope``:
    a positive slope rises towards +x). Where a line point penetrates it by
    :math:`p = (z_b - z)\\cos\\theta > 0` it feels, per unit unstretched length, the normal force
    :math:`\\max(k p - c\\,\\rho(p)\\, v_n, 0)\\,\\mathbf n`, where the damping share
    :math:`\\rho = 3x^2 - 2x^3`, :math:`x = \\min(p/p_d, 1)`, ramps up over the first
    :math:`p_d = w/k` of penetration (the line's resting depth;
    :func:`tetherdyn.cable.rhs.damping_ramp`) so the force and its slope are continuous where a
    moving point reaches the seabed, and, in dynamics, the regularized Coulomb
    friction :math:`-\\mu N \\tanh(|v_s|/v_{ref})\\, v_s/|v_s|` opposing the velocity along the
    seabed :math:`v_s`.

    Parameters
    ----------
    stiffness : float
        Foundation stiffness k per unit unstretched length [N/m/m], > 0.
    damping : float
        Foundation damping c per unit unstretched length [N s/m/m], >= 0 (dynamics only).
    friction : float, optional
        Coulomb friction coefficient mu [-], >= 0 (dynamics only; statics is frictionless).
    friction_velocity : float, optional
        Regularization velocity v_ref [m/s], > 0.
    slope : float, optional
        Slope angle about y [rad], |slope| < pi/2.
    depth : float or None, optional
        Water depth at x = 0 [m], > 0; ``None`` takes the environment's depth.
    contact : {"auto", "nodal", "distributed"}, optional
        Where the line feels the seabed. ``"nodal"``: the reaction of each substep node's
        tributary length acts at the node (as in lumped-mass codes), and the weight of the
        line between grounded nodes is carried by a distributed support, so the substeps need
        not resolve the foundation's boundary layers of width :math:`\\sqrt{T/k}` and cost and
        robustness do not depend on the stiffness; no friction yet. ``"distributed"``: along
        the line, in the cable equations; the boundary layers are resolved by substeps, which
        on a stiff seabed costs hundreds of them, and its steps fail where the touchdown moves
        on a stiff bed. ``"auto"`` (default): nodal without friction, distributed with it; the
        attribute then holds the model chosen (docs/theory/cable.md, section 13).
    """

    stiffness: float
    damping: float = 0.0
    friction: float = 0.0
    friction_velocity: float = 0.01
    slope: float = 0.0
    depth: float | None = None
    contact: str = "auto"

    def __post_init__(self) -> None:
        _pos("seabed.stiffness", self.stiffness)
        if self.contact not in ("auto", "nodal", "distributed"):
            raise InputError("seabed.contact", self.contact, "'auto', 'nodal' or 'distributed'")
        if self.contact == "auto":
            object.__setattr__(self, "contact",
                               "nodal" if self.friction == 0.0 else "distributed")
        if self.contact == "nodal" and self.friction > 0.0:
            raise InputError("seabed.friction", self.friction,
                             "0 with contact 'nodal' (its contact states carry no friction "
                             "yet); use contact 'distributed' or 'auto' for a frictional seabed")
        _pos("seabed.damping", self.damping, allow_zero=True)
        _pos("seabed.friction", self.friction, allow_zero=True)
        _pos("seabed.friction_velocity", self.friction_velocity)
        if not (math.isfinite(self.slope) and abs(self.slope) < 0.5 * math.pi):
            raise InputError("seabed.slope", self.slope, "an angle in (-pi/2, pi/2) [rad]")
        if self.depth is not None:
            _pos("seabed.depth", self.depth)

    def surface_z(self, x: ArrayLike, env_depth: float) -> NDArray[np.float64]:
        """Seabed height z_b at horizontal position x [m]."""
        h = env_depth if self.depth is None else self.depth
        return -h + np.asarray(x, dtype=np.float64) * math.tan(self.slope)
