"""Equations of motion of the buoy as a rigid body (Newton-Euler form in Euler parameters).

State (flat float64[13]): ``y = (r, p, v, omega')`` with ``r`` the position of the centre of
gravity G [m] (global), ``p = (e0, e1, e2, e3)`` the Euler parameters [-], ``v = r'`` [m/s]
(global) and ``omega'`` the angular velocity in **body** axes [rad/s]. Its derivative is

.. math::

    r' = v, \\qquad p' = \\tfrac12 L(p)^T \\omega'                        \\quad (3.19\\text{-}3.21)

and the accelerations solve the 6x6 system written in body axes at G,

.. math::

    \\Big(\\begin{bmatrix} M I_3 & 0 \\\\ 0 & I_G \\end{bmatrix} + \\mathcal{A}\\Big)
    \\begin{bmatrix} A^T \\ddot r \\\\ \\dot\\omega' \\end{bmatrix} =
    \\begin{bmatrix} A^T F \\\\ A^T N_G - \\omega' \\times I_G \\omega' \\end{bmatrix}

with ``F`` and ``N_G`` the sum of all external loads except the added-mass reaction (global axes,
moments about G) and ``\\mathcal{A}`` the 6x6 added-mass matrix about G in body axes (surge,
sway, heave, roll, pitch, yaw; includes the surge-pitch coupling C_A26 = C_A62).

Why Newton-Euler rather than the Lagrangian form (3.41-3.44): the two are the same equations
(3.44 reduces to the above with ``omega' = 2 L p'``, ``omega'' = 2 L p''`` since ``L' p' = 0``
and ``8 L'^T J'_pp L' p`` is the Euler-parameter image of the gyroscopic moment
``-omega' x I omega'``), but the 6x6 system is symmetric positive definite, needs no Lagrange
multiplier, and carries the added mass in the body axes where it is defined. Only the
rigid-body gyroscopic term is kept: the added mass is frequency-independent and acts on the
body's acceleration (Morison-type, as in the thesis), so the Coriolis-centripetal ("Munk")
terms of the added mass, ``-nu x (A nu)``, and radiation memory are neglected (see
``docs/theory/buoy-dynamics.md``). The unit norm of p (3.5) is restored by the time loop after
each accepted step (projection), which records the drift |p| - 1 before it.

References
----------
P. E. Nikravesh, *Computer-Aided Analysis of Mechanical Systems*, Prentice Hall (1988), ch. 11.
T. I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion Control*, Wiley (2011), ch. 3, 6.
"""

from __future__ import annotations

import numpy as np

from tetherdyn._jit import njit
from tetherdyn.kinematics.euler_parameters import rate_from_body_omega, rotate, rotate_inverse

#: Offsets of r, p, v, omega' in the state vector, and its length.
I_R, I_P, I_V, I_W, N_STATE = 0, 3, 7, 10, 13


@njit
def mass_matrix_into(mass, inertia, added, out):
    """Total 6x6 mass matrix about G in body axes, rigid body plus added mass.

    Parameters
    ----------
    mass : float
        Mass M [kg].
    inertia : float64[3, 3]
        Inertia tensor about G in body axes I_G [kg m^2].
    added : float64[6, 6]
        Added-mass matrix about G in body axes [kg, kg m, kg m^2].
    out : float64[6, 6]
        Written.
    """
    for i in range(6):
        for j in range(6):
            out[i, j] = added[i, j]
    for i in range(3):
        out[i, i] += mass
        for j in range(3):
            out[3 + i, 3 + j] += inertia[i, j]


@njit
def solve6_inplace(m, b):
    """Solve the 6x6 system ``m x = b`` in place (Gaussian elimination, partial pivoting).

    ``m`` (float64[6, 6]) is destroyed; ``b`` (float64[6]) is overwritten with ``x``. Returns
    False if the matrix is singular (zero pivot).
    """
    n = 6
    for k in range(n):
        piv = k
        big = abs(m[k, k])
        for i in range(k + 1, n):
            if abs(m[i, k]) > big:
                big = abs(m[i, k])
                piv = i
        if big == 0.0:
            return False
        if piv != k:
            for j in range(n):
                m[k, j], m[piv, j] = m[piv, j], m[k, j]
            b[k], b[piv] = b[piv], b[k]
        for i in range(k + 1, n):
            f = m[i, k] / m[k, k]
            if f != 0.0:
                for j in range(k, n):
                    m[i, j] -= f * m[k, j]
                b[i] -= f * b[k]
    for k in range(n - 1, -1, -1):
        acc = b[k]
        for j in range(k + 1, n):
            acc -= m[k, j] * b[j]
        b[k] = acc / m[k, k]
    return True


@njit
def accelerations_into(y, mass, inertia, added, force, moment, work, acc):
    """Accelerations of the buoy from the loads (Newton-Euler equations, module docstring).

    Parameters
    ----------
    y : float64[13]
        State ``(r, p, v, omega')`` [m, -, m/s, rad/s].
    mass : float
        Mass M [kg].
    inertia : float64[3, 3]
        Inertia tensor about G in body axes [kg m^2].
    added : float64[6, 6]
        Added-mass matrix about G in body axes [kg, kg m, kg m^2].
    force : float64[3]
        Sum of external forces, added-mass reaction excluded, global axes [N].
    moment : float64[3]
        Sum of their moments about G, global axes [N m].
    work : float64[6, 6]
        Scratch.
    acc : float64[6]
        Written: ``(r'' (global) [m/s^2], omega'' (body) [rad/s^2])``.

    Returns
    -------
    bool
        False if the mass matrix is singular.
    """
    p = y[I_P : I_P + 4]
    wx, wy, wz = y[I_W], y[I_W + 1], y[I_W + 2]
    fx, fy, fz = rotate_inverse(p, force[0], force[1], force[2])
    mx, my, mz = rotate_inverse(p, moment[0], moment[1], moment[2])
    hx = inertia[0, 0] * wx + inertia[0, 1] * wy + inertia[0, 2] * wz
    hy = inertia[1, 0] * wx + inertia[1, 1] * wy + inertia[1, 2] * wz
    hz = inertia[2, 0] * wx + inertia[2, 1] * wy + inertia[2, 2] * wz
    acc[0], acc[1], acc[2] = fx, fy, fz
    acc[3] = mx - (wy * hz - wz * hy)
    acc[4] = my - (wz * hx - wx * hz)
    acc[5] = mz - (wx * hy - wy * hx)
    mass_matrix_into(mass, inertia, added, work)
    ok = solve6_inplace(work, acc)
    acc[0], acc[1], acc[2] = rotate(p, acc[0], acc[1], acc[2])
    return ok


@njit
def state_derivative_into(y, acc, out):
    """Assemble y' = (v, 1/2 L^T omega', r'', omega'') (3.19, 3.57) into ``out`` (float64[13])."""
    p = y[I_P : I_P + 4]
    for i in range(3):
        out[I_R + i] = y[I_V + i]
        out[I_V + i] = acc[i]
        out[I_W + i] = acc[3 + i]
    d0, d1, d2, d3 = rate_from_body_omega(p, y[I_W], y[I_W + 1], y[I_W + 2])
    out[I_P], out[I_P + 1], out[I_P + 2], out[I_P + 3] = d0, d1, d2, d3


@njit
def kinetic_energy(y, mass, inertia):
    """Rigid-body kinetic energy 1/2 M v.v + 1/2 omega'.I_G omega' [J] (added mass excluded)."""
    t = 0.0
    for i in range(3):
        t += 0.5 * mass * y[I_V + i] * y[I_V + i]
        for j in range(3):
            t += 0.5 * y[I_W + i] * inertia[i, j] * y[I_W + j]
    return t


@njit
def angular_momentum_about_g(y, inertia):
    """Angular momentum about G in global axes, H = A I_G omega' [kg m^2/s], as a tuple."""
    p = y[I_P : I_P + 4]
    wx, wy, wz = y[I_W], y[I_W + 1], y[I_W + 2]
    hx = inertia[0, 0] * wx + inertia[0, 1] * wy + inertia[0, 2] * wz
    hy = inertia[1, 0] * wx + inertia[1, 1] * wy + inertia[1, 2] * wz
    hz = inertia[2, 0] * wx + inertia[2, 1] * wy + inertia[2, 2] * wz
    return rotate(p, hx, hy, hz)


def initial_state(
    position: np.ndarray | None = None,
    quaternion: np.ndarray | None = None,
    velocity: np.ndarray | None = None,
    omega_body: np.ndarray | None = None,
) -> np.ndarray:
    """Pack an initial state float64[13] ``(r [m], p [-], v [m/s], omega' [rad/s])``.

    Missing parts default to zero (identity orientation for ``quaternion``); the quaternion is
    normalized.
    """
    y = np.zeros(N_STATE)
    y[I_P] = 1.0
    if position is not None:
        y[I_R : I_R + 3] = np.asarray(position, dtype=np.float64)
    if quaternion is not None:
        q = np.asarray(quaternion, dtype=np.float64)
        y[I_P : I_P + 4] = q / np.linalg.norm(q)
    if velocity is not None:
        y[I_V : I_V + 3] = np.asarray(velocity, dtype=np.float64)
    if omega_body is not None:
        y[I_W : I_W + 3] = np.asarray(omega_body, dtype=np.float64)
    return y
