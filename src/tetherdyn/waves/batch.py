"""Compiled loops evaluating the point kernels of :mod:`tetherdyn.waves.field` over arrays.

Inputs are contiguous 1-D float64 arrays of equal length (broadcast by the caller); outputs are
preallocated by the caller. Used by the convenience methods of
:class:`~tetherdyn.waves.environment.Environment` and by the benchmark.
"""

from __future__ import annotations

from tetherdyn._jit import njit
from tetherdyn.waves.field import elevation, fluid_kinematics, fluid_total_acceleration, slope


@njit
def elevation_many(env, x, y, t, out):
    """``out[i] = elevation(env, x[i], y[i], t[i])`` [m]."""
    for i in range(x.shape[0]):
        out[i] = elevation(env, x[i], y[i], t[i])


@njit
def slope_many(env, x, y, t, out):
    """``out[i, :] = slope(env, x[i], y[i], t[i])`` [-]; ``out`` is float64[n, 2]."""
    for i in range(x.shape[0]):
        sx, sy = slope(env, x[i], y[i], t[i])
        out[i, 0] = sx
        out[i, 1] = sy


@njit
def kinematics_many(env, x, y, z, t, out):
    """``out[i, :] = fluid_kinematics(env, ...)`` (u [m/s], du/dt [m/s^2]); float64[n, 6]."""
    for i in range(x.shape[0]):
        r = fluid_kinematics(env, x[i], y[i], z[i], t[i])
        for j in range(6):
            out[i, j] = r[j]


@njit
def total_acceleration_many(env, x, y, z, t, out):
    """``out[i, :] = fluid_total_acceleration(env, ...)`` [m/s^2]; float64[n, 3]."""
    for i in range(x.shape[0]):
        ax, ay, az = fluid_total_acceleration(env, x[i], y[i], z[i], t[i])
        out[i, 0] = ax
        out[i, 1] = ay
        out[i, 2] = az
