"""A case compiled into the coupled solver's :class:`~tetherdyn.coupling.system.CoupledSystem`.

:func:`compile_system` assembles the buoy (:func:`tetherdyn.model.compile.compile_buoy`), the
lines (:func:`tetherdyn.model.compile.compile_lines`), the sea and the seabed. The coupled loop
needs every line to run from a fixed point (``kind: anchor`` or ``fixed``; the start, s = 0) to
a buoy attachment point (``kind: buoy``; the terminal end, s = L); other end kinds are reported
as input errors with their key path. :func:`result_layout` gives the layout of the run's
results (leg names, end kinds, output points).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tetherdyn.coupling.system import CoupledSystem, Leg
from tetherdyn.errors import InputError
from tetherdyn.model.case import Case
from tetherdyn.model.compile import (
    BuoyAttachedEnd,
    compile_buoy,
    compile_environment,
    compile_lines,
    compile_seabed,
)
from tetherdyn.model.result import ResultLayout

__all__ = ["compile_system", "result_layout"]


def compile_system(case: Case, env: Any = None) -> CoupledSystem:
    """The coupled system of a case (SI).

    Parameters
    ----------
    case : Case
        Validated case with ``buoy`` and (optionally) ``lines`` sections.
    env : Environment, optional
        The compiled sea (:func:`tetherdyn.io.case.build_environment`, which also reads wave
        records); default :func:`tetherdyn.model.compile.compile_environment` of the case.

    Raises
    ------
    tetherdyn.errors.InputError
        No buoy, or a line whose ends are not (fixed point, buoy attachment point).
    """
    buoy = compile_buoy(case)
    if buoy is None:
        raise InputError("buoy", None, "a buoy section (the coupled run needs a buoy)")
    legs = []
    for i, line in enumerate(compile_lines(case) if case.lines else []):
        field = f"lines[{i}]"
        if isinstance(line.start, BuoyAttachedEnd) and not isinstance(line.end,
                                                                      BuoyAttachedEnd):
            raise InputError(f"{field}.start.kind", "buoy", "the coupled run needs start = the "
                             "anchor (s = 0) and end = the buoy point (s = L): swap the ends")
        if not isinstance(line.end, BuoyAttachedEnd):
            raise InputError(f"{field}.end.kind", type(line.end).__name__,
                             "kind: buoy (the coupled run attaches every line's end to the "
                             "buoy)")
        anchor = getattr(line.start, "position", None)
        if anchor is None or isinstance(line.start, BuoyAttachedEnd) or callable(anchor):
            raise InputError(f"{field}.start.kind", type(line.start).__name__,
                             "kind: anchor or fixed (the coupled run needs a fixed start)")
        legs.append(Leg(line.line_type, float(line.length), np.asarray(anchor, dtype=float),
                        attachment=int(line.end.attachment), n_points=int(line.n_points),
                        name=line.name))
    if env is None:
        env = compile_environment(case)
    return CoupledSystem(buoy=buoy, legs=legs, env=env, seabed=compile_seabed(case))


def result_layout(system: CoupledSystem) -> ResultLayout:
    """Layout of the results of a run of ``system``: legs anchored at the start, buoy at the end.

    The output points default to ``n_points`` evenly spaced in unstretched arc length; the
    run's first chunk replaces them with the solver's (``shape_s``) when it gives them.
    """
    names = tuple(system.leg_names)
    return ResultLayout(
        names, ("anchor",) * len(names), ("buoy",) * len(names),
        tuple(np.linspace(0.0, float(lg.length), int(lg.n_points)) for lg in system.legs))
