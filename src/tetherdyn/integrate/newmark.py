"""Newmark-family relations of the cable's time discretization (thesis 2.15, 2.31-2.34).

With the integration control alpha (default 1/2) and gamma = (1 - alpha)/alpha:

.. math::

    v_{n+1} = \\frac{r_{n+1} - r_n}{\\alpha \\Delta t} - \\gamma v_n, \\qquad
    a_{n+1} = \\frac{v_{n+1} - v_n}{\\alpha \\Delta t} - \\gamma a_n

i.e. the generalized trapezoidal rule ``x_{n+1} = x_n + dt ((1 - alpha) x'_n + alpha x'_{n+1})``
applied to position and velocity. alpha = 1/2 is the trapezoidal rule (average acceleration,
second order, no numerical damping); alpha > 1/2 damps; alpha < 1/2 is unstable.

The cable solver has its own copy inside its kernels; these scalar kernels are the reference
implementation and are what the verification tests exercise.

References
----------
N. M. Newmark, "A method of computation for structural dynamics", J. Eng. Mech. Div. ASCE
85(EM3), 67-94 (1959). T. J. R. Hughes, *The Finite Element Method*, Prentice Hall (1987), ch. 9.
"""

from __future__ import annotations

from tetherdyn._jit import njit


@njit
def newmark_velocity(x_new, x_old, v_old, alpha, dt):
    """v_{n+1} from the new position (2.31) [m/s]; ``alpha`` [-], ``dt`` [s]."""
    return (x_new - x_old) / (alpha * dt) - (1.0 - alpha) / alpha * v_old


@njit
def newmark_acceleration(v_new, v_old, a_old, alpha, dt):
    """a_{n+1} from the new velocity (2.32) [m/s^2]."""
    return (v_new - v_old) / (alpha * dt) - (1.0 - alpha) / alpha * a_old


@njit
def newmark_coefficients(x_old, v_old, a_old, alpha, dt):
    """Affine maps of the new position to the new velocity and acceleration.

    ``v_{n+1} = cv * x_{n+1} + dv`` and ``a_{n+1} = ca * x_{n+1} + da``; a solver that writes
    its equations in x_{n+1} (the cable's boundary-value problem) uses these.

    Returns
    -------
    tuple
        ``(cv, dv, ca, da)`` [1/s, m/s, 1/s^2, m/s^2].
    """
    g = (1.0 - alpha) / alpha
    ad = alpha * dt
    cv = 1.0 / ad
    dv = -x_old / ad - g * v_old
    ca = cv / ad
    da = (dv - v_old) / ad - g * a_old
    return cv, dv, ca, da
