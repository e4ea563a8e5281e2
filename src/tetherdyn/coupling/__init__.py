"""tetherdyn.coupling: the large-angle coupled buoy-mooring time loop (thesis 3.5-3.7, 5.2).

Public API
----------
:class:`CoupledSystem` (a buoy, its :class:`Leg` s, the sea and the seabed);
:func:`simulate_coupled` -> :class:`CoupledRun`; :func:`run_coupled` runs the compiled loop
block by block and hands each block to a callback (results written as the run goes).
The kernel is :func:`tetherdyn.coupling.kernel.run_block`.
"""

from tetherdyn.coupling.results import CHUNK_KEYS, EVENT_NAMES, CoupledEvent, CoupledRun
from tetherdyn.coupling.simulate import CoupledSummary, run_coupled, simulate_coupled
from tetherdyn.coupling.system import CoupledSystem, Leg

__all__ = [
    "CHUNK_KEYS",
    "EVENT_NAMES",
    "CoupledEvent",
    "CoupledRun",
    "CoupledSummary",
    "CoupledSystem",
    "Leg",
    "run_coupled",
    "simulate_coupled",
]
