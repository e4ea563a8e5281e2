"""tetherdyn.cable: mooring lines by the direct integration method (thesis 2.3, Chiou 1989).

Public API
----------
Properties: :class:`LineType`, :class:`ElasticLaw`, :class:`PolynomialLaw`, :class:`TableLaw`,
:class:`Seabed`. Ends: :class:`FixedEnd`, :class:`SinusoidalMotion`, :class:`TabulatedMotion`,
:class:`ForceEnd`, :class:`ExternalEnd`. Solvers: :func:`solve_line_statics` ->
:class:`LineStatics`; :func:`simulate_line` -> :class:`LineRun` (with :class:`LineEvent`), its
controls in :class:`LineRunOptions` (the step's, shared with the coupled legs, in
:class:`LineSolverOptions`).
Coupling: :func:`prepare_line` compiles a line for a time step into the arrays of the step kernel
:func:`line_step` (see :mod:`tetherdyn.cable.step` for its signature). The closed-form elastic
catenary is in :mod:`tetherdyn.cable.catenary`.
"""

from tetherdyn.cable.ends import (
    ExternalEnd,
    FixedEnd,
    ForceEnd,
    SinusoidalMotion,
    TabulatedMotion,
    end_condition,
)
from tetherdyn.cable.options import LineRunOptions, LineSolverOptions
from tetherdyn.cable.properties import ElasticLaw, LineType, PolynomialLaw, Seabed, TableLaw
from tetherdyn.cable.results import LineEvent, LineRun, LineStatics
from tetherdyn.cable.simulate import PreparedLine, prepare_line, simulate_line
from tetherdyn.cable.statics import solve_line_statics
from tetherdyn.cable.step import line_step

__all__ = [
    "ElasticLaw",
    "ExternalEnd",
    "FixedEnd",
    "ForceEnd",
    "LineEvent",
    "LineRun",
    "LineRunOptions",
    "LineSolverOptions",
    "LineStatics",
    "LineType",
    "PolynomialLaw",
    "PreparedLine",
    "Seabed",
    "SinusoidalMotion",
    "TableLaw",
    "TabulatedMotion",
    "end_condition",
    "line_step",
    "prepare_line",
    "simulate_line",
    "solve_line_statics",
]
