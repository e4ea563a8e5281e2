"""A moored buoy as the coupled solver sees it: the buoy, its legs, the sea (Python specs).

A :class:`CoupledSystem` is one rigid buoy (:class:`tetherdyn.buoy.spec.BuoySpec`) held by any
number of mooring legs (:class:`Leg`). Every leg runs from its anchor (the line's start end,
s = 0, a fixed position) to one of the buoy's attachment points (the terminal end, s = L, whose
position the coupled loop hands to the line solver step by step: the kinematic boundary
condition of the thesis's large-angle formulation, section 3.5). Several legs may share one
attachment point. Legs are independent of each other given the buoy's kinematics (thesis 5.2).

Sign convention: the force a leg exerts on the buoy is :math:`-\\mathbf T(L)` and on its anchor
:math:`+\\mathbf T(0)`, with :math:`\\mathbf T(s)` the internal tension vector pointing along
increasing s (from the anchor towards the buoy).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tetherdyn.buoy.spec import BuoySpec
from tetherdyn.cable.properties import LineType, Seabed
from tetherdyn.cable.statics import kernel_env
from tetherdyn.errors import InputError
from tetherdyn.waves.field import PackedEnv

__all__ = ["CoupledSystem", "Leg"]


@dataclass(frozen=True, eq=False)
class Leg:
    """One mooring leg from an anchor to a buoy attachment point.

    Parameters
    ----------
    line_type : LineType
        Line properties (diameter, mass, drag and added-mass coefficients, constitutive law).
    length : float
        Unstretched length L [m], > 0.
    anchor : array_like
        Anchor position, global frame [m], shape (3,).
    attachment : int
        Index into ``buoy.attachment_points`` (body frame) of the point the leg is attached to.
    n_points : int, optional
        Output/integration points along the leg, >= 3 (thesis: 21-41).
    name : str or None, optional
        Label for outputs (default ``"leg<i>"``).
    """

    line_type: LineType
    length: float
    anchor: ArrayLike
    attachment: int = 0
    n_points: int = 41
    name: str | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.line_type, LineType):
            raise InputError("leg.line_type", self.line_type, "a LineType")
        if not (math.isfinite(float(self.length)) and float(self.length) > 0.0):
            raise InputError("leg.length", self.length, "an unstretched length > 0 [m]")
        a = np.asarray(self.anchor, dtype=np.float64)
        if a.shape != (3,) or not np.all(np.isfinite(a)):
            raise InputError("leg.anchor", self.anchor, "a finite 3-vector [m]")
        object.__setattr__(self, "anchor", a)
        if not (isinstance(self.attachment, int | np.integer) and self.attachment >= 0):
            raise InputError("leg.attachment", self.attachment,
                             "an attachment-point index >= 0")
        if not (isinstance(self.n_points, int | np.integer) and self.n_points >= 3):
            raise InputError("leg.n_points", self.n_points, "an integer >= 3")


@dataclass(eq=False)
class CoupledSystem:
    """A buoy moored by any number of legs in a given sea.

    Parameters
    ----------
    buoy : BuoySpec
        The buoy; its ``initial_position`` / ``initial_orientation`` are the pose the static
        solver starts from (and the default initial pose of a run).
    legs : list of Leg
        Mooring legs (may be empty: a free-floating buoy).
    env : Environment or tuple
        The sea: :func:`tetherdyn.waves.environment.make_environment` or a packed tuple.
    seabed : Seabed or None, optional
        Seabed contact of the legs (elastic foundation); ``None``: no contact.
    """

    buoy: BuoySpec
    legs: list[Leg] = field(default_factory=list)
    env: object = None
    seabed: Seabed | None = None

    def __post_init__(self) -> None:
        self.validate()

    @property
    def kernel_env(self) -> PackedEnv:
        """The packed environment (:func:`tetherdyn.cable.statics.kernel_env`)."""
        return kernel_env(self.env)

    @property
    def leg_names(self) -> list[str]:
        """Names of the legs (``leg<i>`` where not given)."""
        return [lg.name if lg.name else f"leg{i}" for i, lg in enumerate(self.legs)]

    def attachment_global(self, position: ArrayLike, quaternion: ArrayLike) -> NDArray[np.float64]:
        """Global positions of every leg's attachment point for a buoy pose [m], (n_legs, 3)."""
        from tetherdyn.kinematics.euler_parameters import rotation_matrix

        rot = rotation_matrix(np.asarray(quaternion, dtype=np.float64))
        pts = np.asarray(self.buoy.attachment_points, dtype=np.float64).reshape(-1, 3)
        r = np.asarray(position, dtype=np.float64)
        return np.array([r + rot @ pts[lg.attachment] for lg in self.legs]).reshape(-1, 3)

    def validate(self) -> None:
        """Raise :class:`~tetherdyn.errors.InputError` naming the first invalid field."""
        if not isinstance(self.buoy, BuoySpec):
            raise InputError("system.buoy", self.buoy, "a BuoySpec")
        self.kernel_env  # noqa: B018 - validates env
        n_att = len(self.buoy.attachment_points)
        for i, lg in enumerate(self.legs):
            if not isinstance(lg, Leg):
                raise InputError(f"system.legs[{i}]", lg, "a Leg")
            if lg.attachment >= n_att:
                raise InputError(f"system.legs[{i}].attachment", lg.attachment,
                                 f"an index < {n_att} (the buoy has {n_att} attachment points)")
        if self.seabed is not None and not isinstance(self.seabed, Seabed):
            raise InputError("system.seabed", self.seabed, "a Seabed or None")
