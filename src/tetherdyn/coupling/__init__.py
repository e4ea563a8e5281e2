"""tetherdyn.coupling: the coupled buoy-mooring time loops (thesis 3.5-3.7, 5.2 and 2.4-2.7).

Public API
----------
:class:`CoupledSystem` (a buoy, its :class:`Leg` s, the sea and the seabed);
:func:`simulate_coupled` -> :class:`CoupledRun`; :func:`run_coupled` runs the compiled loop
block by block and hands each block to a callback (results written as the run goes).
The kernel is :func:`tetherdyn.coupling.kernel.run_block`.
:func:`simulate_small_angle` / :func:`run_small_angle`: the small-angle formulation (the buoy
equations as the lines' terminal boundary condition, Newton on the 6x6 system; kernel
:mod:`tetherdyn.coupling.small_angle_kernel`), same chunk and result format.
Solver controls: :class:`CoupledOptions` (large angle) and :class:`SmallAngleOptions`, both
:class:`CouplingOptions` (:mod:`tetherdyn.coupling.options`).
"""

from tetherdyn.coupling.options import CoupledOptions, CouplingOptions, SmallAngleOptions
from tetherdyn.coupling.results import CHUNK_KEYS, EVENT_NAMES, CoupledEvent, CoupledRun
from tetherdyn.coupling.simulate import CoupledSummary, run_coupled, simulate_coupled
from tetherdyn.coupling.small_angle import (
    run_small_angle,
    simulate_small_angle,
    small_angle_jacobians,
)
from tetherdyn.coupling.system import CoupledSystem, Leg

__all__ = [
    "CHUNK_KEYS",
    "EVENT_NAMES",
    "CoupledEvent",
    "CoupledOptions",
    "CoupledRun",
    "CoupledSummary",
    "CoupledSystem",
    "CouplingOptions",
    "Leg",
    "SmallAngleOptions",
    "run_coupled",
    "run_small_angle",
    "simulate_coupled",
    "simulate_small_angle",
    "small_angle_jacobians",
]
