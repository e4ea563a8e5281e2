"""Kinematics of a point fixed in a rigid body (tether attachment, load point, strip centre).

Large angle (thesis 3.12-3.18), with ``d = A s'`` the body-fixed offset in global axes:

.. math::

    r_P = r + A s', \\qquad v_P = v + \\omega \\times d, \\qquad
    a_P = a + \\dot\\omega \\times d + \\omega \\times (\\omega \\times d)

(3.17-3.18 write the same with ``-2 A s'~ L p'``; ``omega = 2 G p'``).

Small angle (thesis 2.19-2.24), rotation vector ``theta`` small:

.. math:: r_P = r + s' + \\theta \\times s', \\qquad v_P = v + \\dot\\theta \\times s'

All functions take and return scalars/tuples so they can run in inner loops without allocation.
"""

from __future__ import annotations

from tetherdyn._jit import njit
from tetherdyn.kinematics.euler_parameters import rotate


@njit
def cross(ax, ay, az, bx, by, bz):
    """Cross product a x b of two 3-vectors given by components, as a tuple."""
    return ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx


@njit
def point_position(r, p, s):
    """Global position of a body point, r_P = r + A(p) s' (3.12) [m].

    Parameters
    ----------
    r : float64[3]
        Position of the centre of gravity G [m].
    p : float64[4]
        Euler parameters [-].
    s : float64[3]
        Body-frame offset of the point from G, s' [m].
    """
    dx, dy, dz = rotate(p, s[0], s[1], s[2])
    return r[0] + dx, r[1] + dy, r[2] + dz


@njit
def point_velocity(v, p, omega_body, s):
    """Global velocity of a body point, v_P = v + omega x (A s') (3.17) [m/s].

    ``omega_body`` is the angular velocity in body axes omega' [rad/s]; ``v`` the velocity of
    G [m/s]; ``s`` the body offset s' [m].
    """
    wx, wy, wz = omega_body[0], omega_body[1], omega_body[2]
    cx, cy, cz = cross(wx, wy, wz, s[0], s[1], s[2])
    dx, dy, dz = rotate(p, cx, cy, cz)
    return v[0] + dx, v[1] + dy, v[2] + dz


@njit
def point_acceleration(a, p, omega_body, alpha_body, s):
    """Global acceleration of a body point (3.18) [m/s^2].

    .. math:: a_P = a + A(\\dot\\omega' \\times s' + \\omega' \\times (\\omega' \\times s'))

    ``a``: acceleration of G [m/s^2]; ``omega_body``, ``alpha_body``: angular velocity and
    acceleration in body axes [rad/s, rad/s^2]; ``s``: body offset s' [m].
    """
    wx, wy, wz = omega_body[0], omega_body[1], omega_body[2]
    cx, cy, cz = cross(wx, wy, wz, s[0], s[1], s[2])
    ccx, ccy, ccz = cross(wx, wy, wz, cx, cy, cz)
    ax, ay, az = cross(alpha_body[0], alpha_body[1], alpha_body[2], s[0], s[1], s[2])
    dx, dy, dz = rotate(p, ax + ccx, ay + ccy, az + ccz)
    return a[0] + dx, a[1] + dy, a[2] + dz


@njit
def small_angle_point_position(r, theta, s):
    """Small-angle position of a body point, r_P = r + s' + theta x s' (2.19-2.21) [m].

    ``theta`` is the (small) rotation vector [rad]; body and global axes coincide at theta = 0.
    """
    cx, cy, cz = cross(theta[0], theta[1], theta[2], s[0], s[1], s[2])
    return r[0] + s[0] + cx, r[1] + s[1] + cy, r[2] + s[2] + cz


@njit
def small_angle_point_velocity(v, theta_dot, s):
    """Small-angle velocity of a body point, v_P = v + theta' x s' (2.22-2.24) [m/s]."""
    cx, cy, cz = cross(theta_dot[0], theta_dot[1], theta_dot[2], s[0], s[1], s[2])
    return v[0] + cx, v[1] + cy, v[2] + cz
