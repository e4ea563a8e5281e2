"""Time series of the sea at one point: elevation, fluid velocity and acceleration."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from tetherdyn.analysis.spectra import Spectrum, welch_spectrum


@dataclass(frozen=True)
class WavePointSeries:
    """The sea at a fixed point over time.

    Attributes
    ----------
    time : ndarray, shape (n,)
        Time [s].
    elevation : ndarray, shape (n,)
        Free-surface elevation at (x, y) [m].
    velocity, acceleration : ndarray, shape (n, 3)
        Fluid velocity [m/s] and local acceleration [m/s^2] at (x, y, z), waves plus current.
    point : tuple of float
        (x, y, z) [m].
    """

    time: np.ndarray
    elevation: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    point: tuple[float, float, float]


def _as_n3(parts: Any, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Velocity and acceleration, (n, 3) each, from ``Environment.kinematics``' (n, 6) array."""
    arr = np.asarray(parts, dtype=float).reshape(n, 6)
    return arr[:, :3], arr[:, 3:]


def sample_point(env: Any, point: tuple[float, float, float], time: np.ndarray) -> WavePointSeries:
    """Evaluate ``env`` (a :class:`tetherdyn.waves.environment.Environment`) at a point.

    Parameters
    ----------
    env : Environment
        The sea.
    point : (x, y, z)
        Point [m], z up from the still-water level.
    time : ndarray, shape (n,)
        Times [s].
    """
    t = np.ascontiguousarray(time, dtype=float)
    n = t.size
    x, y, z = (float(c) for c in point)
    xs, ys, zs = np.full(n, x), np.full(n, y), np.full(n, z)
    eta = np.broadcast_to(np.asarray(env.elevation(xs, ys, t), dtype=float), (n,)).copy()
    vel, acc = _as_n3(env.kinematics(xs, ys, zs, t), n)
    return WavePointSeries(t, eta, np.array(vel), np.array(acc), (x, y, z))


def elevation_spectrum(series: WavePointSeries, start: float = 0.0) -> Spectrum | None:
    """Welch spectrum of the elevation after ``start`` [s] (e.g. the end of the ramp).

    ``None`` if fewer than 16 samples remain.
    """
    keep = series.time >= start
    if np.count_nonzero(keep) < 16:
        return None
    dt = float(np.mean(np.diff(series.time)))
    return welch_spectrum(series.elevation[keep], dt)
