"""A whole case file: units, environment, line types, lines, buoy, solver, output.

Each section is a strict model (:mod:`tetherdyn.model.environment`, :mod:`~tetherdyn.model.lines`,
:mod:`~tetherdyn.model.buoy`, :mod:`~tetherdyn.model.solver`). Checks that span sections (a
line's type and buoy point exist, anchors above the seabed) and the physics checks of the buoy
are in :mod:`tetherdyn.model.checks`, run by :func:`tetherdyn.io.case.validate_case`.

Validate a mapping with :meth:`Case.model_validate` (it reads ``units:`` first and validates the
rest in that unit system); load a file with :func:`tetherdyn.io.case.load_case`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Literal

from pydantic import Field, PrivateAttr

from tetherdyn.model.buoy import BuoySection
from tetherdyn.model.environment import EnvironmentSpec
from tetherdyn.model.lines import LineSpec, LineTypeSpec
from tetherdyn.model.resolve import annotated, as_case_file, resolved
from tetherdyn.model.solver import OutputSpec, SolverSpec
from tetherdyn.model.spec import Spec
from tetherdyn.model.units import UNIT_SYSTEMS
from tetherdyn.model.vessel import VesselSpec


def validation_context(obj: Any, context: dict[str, Any] | None = None) -> dict[str, Any]:
    """The validation context of the case mapping ``obj``: ``context`` with the unit system.

    ``units`` is the mapping's ``units:`` key when it names a unit system, else the one
    ``context`` gives, else SI. A section validated on its own with this context reads bare
    numbers as it does inside the case.
    """
    ctx = dict(context or {})
    if isinstance(obj, dict) and obj.get("units") in UNIT_SYSTEMS:
        ctx["units"] = obj["units"]
    ctx.setdefault("units", "SI")
    return ctx


class Case(Spec):
    """One simulation case, as read from a YAML case file."""

    units: Literal["SI", "US"] = Field(
        "SI", description="Meaning of bare numbers: SI (m, kg, s, N) or US (ft, slug, s, lbf). "
                          "Angles are degrees and frequencies Hz in both systems; strings with "
                          "units ('2.42 ft') override the system.")
    name: str | None = Field(None, description="Short name of the case.")
    description: str | None = Field(None, description="Free text.")
    environment: EnvironmentSpec = Field(description="Water depth, fluid, waves and current.")
    line_types: dict[str, LineTypeSpec] = Field(
        default_factory=dict, description="Named line types (properties per unit length), "
                                          "referred to by the lines' `line_type`.")
    lines: list[LineSpec] = Field(default_factory=list, description="Mooring lines / tethers.")
    buoy: BuoySection | None = Field(None, description="The buoy (none: lines only).")
    vessels: dict[str, VesselSpec] = Field(
        default_factory=dict, description="Named rigid bodies moving as a table prescribes "
                                          "(measured vessel motion), carrying the line ends of "
                                          "kind vessel.")
    solver: SolverSpec = Field(default_factory=lambda: SolverSpec.model_validate({}),
                               description="Time integration and solver settings.")
    output: OutputSpec = Field(default_factory=lambda: OutputSpec.model_validate({}),
                               description="Results file and what goes in it.")

    _source: Path | None = PrivateAttr(None)
    _base_dir: Path | None = PrivateAttr(None)

    @classmethod
    def model_validate(
        cls,
        obj: Any,
        *,
        strict: bool | None = None,
        from_attributes: bool | None = None,
        context: dict[str, Any] | None = None,
        **kwargs: Any,
    ) -> Case:
        """Validate ``obj``, reading bare numbers in the system its ``units:`` key names.

        ``context`` may give ``base_dir`` (folder against which relative file paths resolve).
        """
        ctx = validation_context(obj, context)
        case = super().model_validate(obj, strict=strict, from_attributes=from_attributes,
                                      context=ctx, **kwargs)
        if ctx.get("base_dir") is not None:
            case._base_dir = Path(ctx["base_dir"]).resolve()
        return case

    def with_source(self, path: str | Path) -> Case:
        """Record the file this case was read from (relative paths resolve against its folder)."""
        self._source = Path(path).resolve()
        self._base_dir = self._source.parent
        return self

    @property
    def source(self) -> Path | None:
        """The case file this case was loaded from, if any."""
        return self._source

    @property
    def base_dir(self) -> Path | None:
        """Folder against which relative paths in the case resolve (the case file's folder)."""
        return self._base_dir

    def resolved(self) -> dict[str, Any]:
        """The case in SI as a plain dict (angles in rad, frequencies in Hz)."""
        return resolved(self)

    def resolved_with_units(self) -> dict[str, Any]:
        """As :meth:`resolved`, with each quantity's SI unit in its key (``"depth [m]"``)."""
        return annotated(self)

    def resolved_as_case_file(self, *, relative: bool = False) -> dict[str, Any]:
        """As :meth:`resolved`, as a case file: each quantity a string with its SI unit
        (``depth: 3.4 m``), read back to the same SI floats bit for bit; each file path (a
        wave record, a table file) absolute, resolved against :attr:`base_dir`, so the case
        reads the same files wherever it is put (``relative``: the paths as the case gives
        them)."""
        return as_case_file(self, None if relative else self.base_dir)
