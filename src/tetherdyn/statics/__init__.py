"""tetherdyn.statics: static equilibrium of a moored buoy and calibration (MODEL.md section 5).

Public API
----------
:func:`solve_equilibrium` -> :class:`SystemEquilibrium` (Newton on the buoy's 6 DOF with every
leg's statics); :func:`calibrate` -> :class:`Calibration` (thesis 4.2.5: c1 / EA of a leg
adjusted to a measured draft or pretension). Both take a
:class:`tetherdyn.coupling.CoupledSystem`, typed as the :class:`MooredBuoy` protocol (with its
:class:`MooringLeg` s): statics and coupling are independent sibling layers, so statics names
what it reads instead of importing the class (:mod:`tetherdyn.statics.protocols`).
"""

from tetherdyn.statics.calibration import Calibration, calibrate
from tetherdyn.statics.equilibrium import SystemEquilibrium, solve_equilibrium
from tetherdyn.statics.protocols import MooredBuoy, MooringLeg

__all__ = ["Calibration", "MooredBuoy", "MooringLeg", "SystemEquilibrium", "calibrate",
           "solve_equilibrium"]
