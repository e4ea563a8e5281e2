"""Time-discretization error estimate of a coupled run: a Richardson pair at dt and 2 dt.

Both coupled formulations are second order in time (the legs' trapezoidal-like relations,
thesis 2.15 at alpha = 1/2, or BDF2; the buoy's sub-steps far finer). The same run at twice the
step, compared at the times the two share, gives the difference

.. math:: \\delta = \\max_k |u_{\\Delta t}(t_k) - u_{2\\Delta t}(t_k)|, \\qquad
          t_k = 2k\\,\\Delta t,

for the position of G, the orientation (the angle of the rotation between the two) and the
tension at every line end. For a second-order scheme in its asymptotic range the error of the
run at dt is about :math:`\\delta / (2^2 - 1) = \\delta/3` (Richardson 1911), that of the coarse
run about :math:`4\\delta/3`; :class:`ErrorEstimate` reports delta itself, a bound of the
fine run's error up to a factor 3 of margin, as :class:`tetherdyn.cable.results.LineRun`'s
``error_estimate`` does for one line. The estimate is for the time step only: the legs'
discretization in arc length (``n_points``) is not refined by it. It costs the coarse run, half
the fine one's steps (``solver.error_estimate`` in a case file; docs/theory/coupling.md,
"Error estimate").
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from tetherdyn.coupling.results import CoupledRun

__all__ = ["CoarseRun", "ErrorEstimate", "RunArrays", "estimate_error", "richardson_pair"]


class RunArrays(Protocol):
    """What the pair compares of a run (a :class:`~tetherdyn.coupling.results.CoupledRun`, or
    a result file's arrays): times [s] (n,), positions of G [m] (n, 3), Euler parameters
    (n, 4), end tension vectors [N] (n, n_legs, 2, 3); no position and Euler parameters
    (``None``) for lines without a buoy."""

    @property
    def time(self) -> NDArray[np.float64]: ...
    @property
    def position(self) -> NDArray[np.float64] | None: ...
    @property
    def quaternion(self) -> NDArray[np.float64] | None: ...
    @property
    def tension(self) -> NDArray[np.float64]: ...


class CoarseRun(RunArrays, Protocol):
    """The run at 2 dt: its arrays and its status (0: complete)."""

    @property
    def status(self) -> int: ...


@dataclass(frozen=True)
class ErrorEstimate:
    """Largest differences between a coupled run at dt and the same run at 2 dt.

    Attributes
    ----------
    position : float
        Of the centre of gravity G [m].
    rotation : float
        Angle of the rotation between the two orientations [rad].
    tension : float
        Of the tension magnitude at any line end [N] (0 without legs).
    tension_relative : float
        ``tension`` over the largest end tension of the fine run [-] (NaN without legs).
    coarse_step : float
        The coarse run's time step 2 dt [s].
    compared_until : float
        Last time the two runs share [s].
    coarse_status : int
        Status of the coarse run (0: complete; otherwise the comparison stops where it did).
    buoy : bool
        The runs have a buoy (false: lines alone, no position and rotation compared).
    """

    position: float
    rotation: float
    tension: float
    tension_relative: float
    coarse_step: float
    compared_until: float
    coarse_status: int = 0
    buoy: bool = True

    def describe(self) -> str:
        """One line for a run's summary (SI)."""
        rel = ("" if math.isnan(self.tension_relative)
               else f" ({100.0 * self.tension_relative:.3g} % of the largest)")
        buoy = (f"position {self.position:.3g} m, rotation {math.degrees(self.rotation):.3g} "
                "deg, " if self.buoy else "")
        text = (f"error estimate (Richardson pair at dt = {self.coarse_step:.6g} s, up to "
                f"t = {self.compared_until:.6g} s): {buoy}end tension {self.tension:.4g} N{rel}")
        if self.coarse_status != 0:
            text += "; the coarse run stopped early"
        return text

    def attributes(self) -> dict[str, float]:
        """The estimate as result-file attributes (SI, units in the names' docs); without a
        buoy, no position and rotation."""
        out = {"error_estimate_position": self.position,
               "error_estimate_rotation": self.rotation,
               "error_estimate_tension": self.tension,
               "error_estimate_tension_relative": self.tension_relative,
               "error_estimate_coarse_step": self.coarse_step}
        if not self.buoy:
            del out["error_estimate_position"], out["error_estimate_rotation"]
        return out


def _rotation_angles(qa: np.ndarray, qb: np.ndarray) -> np.ndarray:
    """Angles [rad] of the rotations between the orientations of Euler-parameter rows."""
    dot = np.abs(np.sum(qa * qb, axis=1)) / (np.linalg.norm(qa, axis=1)
                                              * np.linalg.norm(qb, axis=1))
    return 2.0 * np.arccos(np.clip(dot, 0.0, 1.0))


def richardson_pair(fine: RunArrays, coarse: CoarseRun | CoupledRun) -> ErrorEstimate:
    """The :class:`ErrorEstimate` of ``fine`` (steps dt) from ``coarse`` (the same run at 2 dt),
    compared at their common times (every second row of ``fine``)."""
    m = min(coarse.time.size, (fine.time.size + 1) // 2)
    f = slice(0, 2 * m - 1, 2)
    dpos = drot = math.nan  # lines without a buoy
    pf, qf, pc, qc = fine.position, fine.quaternion, coarse.position, coarse.quaternion
    buoy = False
    if pf is not None and qf is not None and pc is not None and qc is not None:
        buoy = True
        dpos = float(np.max(np.linalg.norm(pf[f] - pc[:m], axis=1)))
        drot = float(np.max(_rotation_angles(qf[f], qc[:m])))
    if fine.tension.shape[1]:
        tf = np.linalg.norm(fine.tension[f], axis=-1)
        tc = np.linalg.norm(coarse.tension[:m], axis=-1)
        dten = float(np.max(np.abs(tf - tc)))
        peak = float(np.max(np.linalg.norm(fine.tension, axis=-1)))
        rel = dten / peak if peak > 0.0 else math.nan
    else:
        dten, rel = 0.0, math.nan
    dt = float(fine.time[1] - fine.time[0]) if fine.time.size > 1 else math.nan
    return ErrorEstimate(dpos, drot, dten, rel, 2.0 * dt, float(coarse.time[m - 1]),
                         int(coarse.status), buoy)


# lint budget: the arguments of the run it repeats, passed through
def estimate_error(simulate: Callable[..., CoupledRun], fine: CoupledRun, system: Any,
                   dt: float, options: Any, initial: Any = None) -> ErrorEstimate:
    """Run ``simulate`` (:func:`tetherdyn.coupling.simulate_coupled` or
    :func:`~tetherdyn.coupling.simulate_small_angle`) at 2 dt over ``fine``'s duration and
    compare (:func:`richardson_pair`)."""
    n_fine = fine.time.size - 1
    coarse = simulate(system, 2.0 * dt, (n_fine // 2) * 2.0 * dt, options, initial=initial)
    return richardson_pair(fine, coarse)
