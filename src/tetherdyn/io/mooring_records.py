"""What a host-stepped mooring (:class:`tetherdyn.io.mooring.Mooring`) reports: its state at a
time level, a run alone, and the error of a step that did not converge."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from tetherdyn.errors import ConvergenceError

__all__ = ["LineSnapshot", "MooringRun", "MooringState", "MooringStepError"]


class MooringStepError(ConvergenceError):
    """A line step did not converge; ``failures`` lists (time [s], line, status, residual)."""

    def __init__(self, failures: list[tuple[float, str, str, float]]) -> None:
        self.failures = failures
        what = "; ".join(f"line {ln} at t = {t:.6g} s: {st} (scaled residual {res:.3g})"
                         for t, ln, st, res in failures)
        super().__init__(f"a line step did not converge: {what}. The mooring has advanced "
                         "(a restarted line from its static equilibrium, else from the best "
                         "iterate); restore a checkpoint to take the step otherwise")


@dataclass(frozen=True)
class LineSnapshot:
    """One line at the last time level, at its output points.

    Attributes
    ----------
    name : str
        The line's name.
    s : ndarray
        Unstretched arc length of the output points [m], (p,).
    position, velocity : ndarray
        Position [m] and velocity [m/s] of the output points, (p, 3).
    tension : ndarray
        Tension magnitude [N], (p,).
    """

    name: str
    s: NDArray[np.float64]
    position: NDArray[np.float64]
    velocity: NDArray[np.float64]
    tension: NDArray[np.float64]


@dataclass(frozen=True)
class MooringState:
    """The mooring at its last time level (:meth:`Mooring.state`).

    Attributes
    ----------
    time : float
        Time [s].
    points : tuple of str
        Names of the coupled points.
    position, velocity, force : ndarray
        The coupled points' positions [m] and velocities [m/s] as the host gave them, and the
        forces of the lines on them [N], (n_coupled, 3).
    lines : tuple of LineSnapshot
        Every line.
    bodies : tuple of str
        Names of the vessels the host moves.
    body_pose, body_force : ndarray
        Their poses [m, rad] and the force and moment of the lines on them [N, N m],
        (n_bodies, 6) (:meth:`Mooring.body_forces`).
    """

    time: float
    points: tuple[str, ...]
    position: NDArray[np.float64]
    velocity: NDArray[np.float64]
    force: NDArray[np.float64]
    lines: tuple[LineSnapshot, ...]
    bodies: tuple[str, ...] = ()
    body_pose: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 6)))
    body_force: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 6)))


@dataclass(frozen=True)
class MooringRun:
    """A mooring stepped alone (:meth:`Mooring.run`).

    Attributes
    ----------
    time : ndarray
        Time levels [s], (n,).
    line_names : tuple of str
        The lines, in the order of ``end_force``.
    end_force : ndarray
        Force of each line on what holds its start and its end [N], (n, n_lines, 2, 3).
    """

    time: NDArray[np.float64]
    line_names: tuple[str, ...]
    end_force: NDArray[np.float64]

    @property
    def tension(self) -> NDArray[np.float64]:
        """Tension at each line's start and end [N], (n, n_lines, 2)."""
        return np.linalg.norm(self.end_force, axis=-1)
