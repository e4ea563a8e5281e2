"""Results in the user's unit system: what a user reads of a run (the summary of ``tetherdyn
run``, its CSV, the figures of ``tetherdyn plot``) in SI or in US units.

A result holds SI values, each variable with its UDUNITS ``units`` (the NetCDF file always stays
SI). :func:`in_units` gives a copy of a result with every length, velocity, acceleration,
force and mass converted to US units (ft, ft s-1, ft s-2, lbf, slug) and its ``units``
attribute changed to match; angles, times and dimensionless numbers are the same in both
systems. The default system is the case's own (``units:`` of the case file:
:func:`case_unit_system`), so a case written in US units is reported in US units.

The factors are exact by definition (:data:`METRE_PER_FOOT`, :data:`NEWTON_PER_POUND_FORCE`):
the international foot is 0.3048 m and the pound 0.45359237 kg (the international yard and
pound of 1959), and the pound-force is the pound's weight at the standard gravity
9.80665 m/s^2, 4.4482216152605 N.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from tetherdyn.io.errors import CaseError
from tetherdyn.model.units import UNIT_SYSTEMS  # the unit systems a result is reported in

__all__ = ["KILOGRAM_PER_SLUG", "METRE_PER_FOOT", "NEWTON_PER_POUND_FORCE", "UNIT_SYSTEMS",
           "US_UNITS", "case_unit_system", "in_units", "unit_system_option"]

#: The international foot [m] (exact).
METRE_PER_FOOT = 0.3048
#: The pound-force [N]: 0.45359237 kg * 9.80665 m/s^2 (exact).
NEWTON_PER_POUND_FORCE = 4.4482216152605
#: The slug [kg]: 1 lbf s^2/ft.
KILOGRAM_PER_SLUG = NEWTON_PER_POUND_FORCE / METRE_PER_FOOT

#: SI units of the results (UDUNITS) -> (US unit, SI value of one US unit).
US_UNITS: dict[str, tuple[str, float]] = {
    "m": ("ft", METRE_PER_FOOT),
    "m s-1": ("ft s-1", METRE_PER_FOOT),
    "m s-2": ("ft s-2", METRE_PER_FOOT),
    "N": ("lbf", NEWTON_PER_POUND_FORCE),
    "kg": ("slug", KILOGRAM_PER_SLUG),
}


def unit_system_option(value: str | None, default: str, option: str = "--units") -> str:
    """The unit system an option names (``SI`` or ``US``, in any case), else ``default``.

    Raises
    ------
    CaseError
        Naming the option, the value and the systems allowed.
    """
    if value is None:
        return default
    system = value.strip().upper()
    if system not in UNIT_SYSTEMS:
        raise CaseError([f"{option}: {value!r}: not a unit system; allowed: "
                         f"{', '.join(UNIT_SYSTEMS)}"])
    return system


def case_unit_system(attrs: Mapping[str, Any]) -> str:
    """``units:`` of the case a result was run with (the ``case`` of its global attributes
    ``attrs``), ``SI`` if it has none."""
    import yaml

    try:
        data = yaml.safe_load(str(attrs.get("case", "")))
    except yaml.YAMLError:
        return "SI"
    system = data.get("units") if isinstance(data, dict) else None
    return system if system in UNIT_SYSTEMS else "SI"


def in_units(ds: Any, system: str) -> Any:
    """A copy of the result Dataset ``ds`` in ``system`` (``SI``: ``ds`` itself, unchanged).

    Every floating-point variable whose ``units`` is in :data:`US_UNITS` is divided by the SI
    value of its US unit and gets that unit; the others are kept as they are: ``event_value``
    (unit ``1``, its meaning per ``event_kind``: a tension in N, a speed in m/s) and the event
    and status messages stay SI (docs/outputs.md). The attribute ``unit_system`` of the copy
    says which system it is in.
    """
    if system == "SI":
        return ds
    if system != "US":
        raise ValueError(f"system: {system!r}: allowed: {', '.join(UNIT_SYSTEMS)}")
    out = ds.copy()
    for name, var in ds.variables.items():
        us = US_UNITS.get(str(var.attrs.get("units", "")))
        if us is None or var.dtype.kind != "f" or name in ds.dims:
            continue
        unit, factor = us
        attrs = {**var.attrs, "units": unit}
        out[name] = var.copy(data=var.values / factor)
        out[name].attrs = attrs
    out.attrs["unit_system"] = system
    return out
