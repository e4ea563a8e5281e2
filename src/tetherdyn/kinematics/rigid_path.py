"""Paths of points fixed in a rigid body whose motion is prescribed by a table of poses.

A pose is the displacement ``d = (x, y, z)`` [m] of the body's reference point from where it
rests, ``c``, and the Tait-Bryan angles (roll, pitch, yaw) [rad] of its rotation about that
point, in one of two orders (the body axes are the global axes at rest):

* ``"zyx"``: ``A = R_z(yaw) R_y(pitch) R_x(roll)`` (:mod:`tetherdyn.kinematics.orientation`,
  a case's ``buoy.initial_orientation``; ship motions);
* ``"xyz"``: ``A = R_x(roll) R_y(pitch) R_z(yaw)`` (MoorDyn-C's bodies).

A point of the body at ``p0`` at rest is at

.. math:: \\mathbf r(t) = \\mathbf c + \\mathbf d(t) + A(t)\\,(\\mathbf p_0 - \\mathbf c)

(thesis 3.12: a point fixed in a rigid body, as :func:`tetherdyn.kinematics.points.point_position`;
here on arrays of poses, in either order).
Between the table's rows the pose is interpolated linearly, each of the six columns on its own
(angles as given: a yaw through 180 deg is not wrapped); the paths are evaluated at the times
asked for, so a line stepped at those times sees points exactly on the rigid body.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from tetherdyn.errors import InputError

__all__ = ["ORDERS", "body_points", "pose_at", "rigid_point_paths", "rotation_matrices",
           "sample_times"]


def pose_at(times: NDArray[np.float64], poses: NDArray[np.float64],
            at: NDArray[np.float64]) -> NDArray[np.float64]:
    """The poses (n, 6) [m, rad] of the table ``times`` (k,), ``poses`` (k, 6) at the times
    ``at`` (n,) [s]: linear in each column, held outside the table."""
    return np.column_stack([np.interp(at, times, poses[:, j]) for j in range(6)])


def sample_times(times: NDArray[np.float64], step: float | None) -> NDArray[np.float64]:
    """The table's times and, with ``step`` [s], every multiple of it within the table, sorted
    and without repeats [s] (a line stepped at ``step`` then reads its end exactly there)."""
    t = np.asarray(times, dtype=np.float64)
    if step is None or t.size < 2:
        return t.copy()
    k0, k1 = int(np.ceil(t[0] / step - 1e-9)), int(np.floor(t[-1] / step + 1e-9))
    grid = step * np.arange(k0, k1 + 1, dtype=np.float64)
    both = np.concatenate((t, grid[(grid > t[0]) & (grid < t[-1])]))
    both.sort()
    keep = np.concatenate(([True], np.diff(both) > 1e-9 * max(step, 1.0)))
    return both[keep]


#: The rotation orders of a pose's angles.
ORDERS = ("zyx", "xyz")


def rotation_matrices(angles: ArrayLike, order: str = "zyx") -> NDArray[np.float64]:
    """Rotation matrices (n, 3, 3) of roll, pitch, yaw [rad], (n, 3), in ``order``."""
    if order not in ORDERS:
        raise InputError("rotation", order, f"one of {', '.join(ORDERS)}")
    a = np.asarray(angles, dtype=np.float64).reshape(-1, 3)
    out = np.empty((a.shape[0], 3, 3))
    for i, (roll, pitch, yaw) in enumerate(a):
        cr, sr = np.cos(roll), np.sin(roll)
        cp, sp = np.cos(pitch), np.sin(pitch)
        cy, sy = np.cos(yaw), np.sin(yaw)
        rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
        ry = np.array([[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]])
        rz = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
        out[i] = rz @ ry @ rx if order == "zyx" else rx @ ry @ rz
    return out


def body_points(pose: ArrayLike, reference: ArrayLike, points: ArrayLike,
                order: str = "zyx") -> NDArray[np.float64]:
    """Global positions of body points at one pose [m], (m, 3): ``c + d + A (p0 - c)``."""
    q = np.asarray(pose, dtype=np.float64).reshape(6)
    c = np.asarray(reference, dtype=np.float64).reshape(3)
    p0 = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    a = rotation_matrices(q[3:6], order)[0]
    return c + q[0:3] + (p0 - c) @ a.T


def rigid_point_paths(times: ArrayLike, poses: ArrayLike, reference: ArrayLike,
                      points: ArrayLike, at: ArrayLike, order: str = "zyx"
                      ) -> NDArray[np.float64]:
    """Global positions of body points at the times ``at`` [m], (n, m, 3).

    Parameters
    ----------
    times : array_like
        Times of the pose table [s], (k,), strictly increasing.
    poses : array_like
        Poses [x, y, z (m), roll, pitch, yaw (rad)], (k, 6).
    reference : array_like
        Where the reference point rests, c [m], (3,).
    points : array_like
        The points at rest, p0 [m], (m, 3).
    at : array_like
        Times of the paths [s], (n,).
    order : {"zyx", "xyz"}, optional
        Order of the rotations (module docstring).
    """
    t = np.asarray(times, dtype=np.float64)
    q = np.asarray(poses, dtype=np.float64)
    c = np.asarray(reference, dtype=np.float64)
    p0 = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if t.ndim != 1 or q.shape != (t.size, 6) or np.any(np.diff(t) <= 0.0):
        raise InputError("poses", f"{q.shape} at {t.size} times",
                         "poses (k, 6) at k strictly increasing times")
    pose = pose_at(t, q, np.asarray(at, dtype=np.float64).ravel())
    rot = rotation_matrices(pose[:, 3:6], order)
    return c + pose[:, None, 0:3] + np.einsum("nij,mj->nmi", rot, p0 - c)
