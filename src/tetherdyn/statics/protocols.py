"""What the static solvers read of a moored buoy: :class:`MooredBuoy` and its :class:`MooringLeg`.

``statics`` and ``coupling`` are independent sibling layers (``pyproject.toml``,
``lint-imports``), so statics does not import :class:`tetherdyn.coupling.CoupledSystem`. It names
instead, as structural types, exactly the members it uses; ``CoupledSystem`` and
:class:`tetherdyn.coupling.Leg` have them, and mypy checks it in :mod:`tetherdyn.model.simulation`
(a layer above both) and wherever a ``CoupledSystem`` is handed to
:func:`tetherdyn.statics.solve_equilibrium` or :func:`tetherdyn.statics.calibrate`. Both are
dataclasses, and
:func:`~tetherdyn.statics.calibrate` copies them with :func:`dataclasses.replace`: the
``__dataclass_fields__`` member says so.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import Field
from typing import Any, ClassVar, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tetherdyn.buoy.spec import BuoySpec
from tetherdyn.cable.properties import LineType, Seabed
from tetherdyn.waves.field import PackedEnv

__all__ = ["MooredBuoy", "MooringLeg"]


class MooringLeg(Protocol):
    """A mooring leg from a fixed anchor (s = 0) to a buoy attachment point (s = L)."""

    __dataclass_fields__: ClassVar[dict[str, Field[Any]]]

    @property
    def line_type(self) -> LineType:
        """Line properties."""

    @property
    def length(self) -> float:
        """Unstretched length L [m]."""

    @property
    def anchor(self) -> ArrayLike:
        """Anchor position, global frame [m], (3,)."""

    @property
    def attachment(self) -> int:
        """Index of the buoy attachment point the leg ends at."""

    @property
    def n_points(self) -> int:
        """Output/integration points along the leg."""


class MooredBuoy(Protocol):
    """A buoy held by mooring legs in a sea, as the static solvers read it."""

    __dataclass_fields__: ClassVar[dict[str, Field[Any]]]

    @property
    def buoy(self) -> BuoySpec:
        """The buoy; its initial pose is where the static solve starts."""

    @property
    def legs(self) -> Sequence[MooringLeg]:
        """The mooring legs (may be empty)."""

    @property
    def seabed(self) -> Seabed | None:
        """Seabed contact of the legs, or ``None``."""

    @property
    def kernel_env(self) -> PackedEnv:
        """The packed environment (waves and current)."""

    def attachment_global(self, position: ArrayLike, quaternion: ArrayLike
                          ) -> NDArray[np.float64]:
        """Global positions of every leg's attachment point for a buoy pose [m], (n_legs, 3)."""
