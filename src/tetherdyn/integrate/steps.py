"""Pure step kernels on flat state vectors: the arithmetic of each scheme, nothing else.

The kernels never call the right-hand side. A time loop (e.g.
:func:`tetherdyn.integrate.driver.integrate_fixed` or the buoy loop in
:mod:`tetherdyn.buoy.simulate`) evaluates ``f = y'`` itself and hands the values to these
kernels ("reverse communication"). This keeps every kernel cacheable (Numba cannot cache a
compiled function that receives another compiled function as an argument or closure: the cache
index is keyed on the callee's identity and never hits in a new process) and lets each physics
package specialize its loop around its own right-hand side.

All kernels write into a preallocated ``out`` and allocate nothing.
"""

from __future__ import annotations

import math

from tetherdyn._jit import njit
from tetherdyn.integrate.schemes import AB4_PREDICTOR, AM4_CORRECTOR, RK4_A, RK4_B


@njit
def euler_predict(y, f, h, out):
    """Euler predictor (3.47): out = y + h f. ``h`` is the step [s]."""
    for i in range(y.shape[0]):
        out[i] = y[i] + h * f[i]


@njit
def heun_correct(y, f0, f1, h, out):
    """Heun (modified Euler) corrector (3.48): out = y + h/2 (f0 + f1)."""
    for i in range(y.shape[0]):
        out[i] = y[i] + 0.5 * h * (f0[i] + f1[i])


@njit
def ab4_predict(y, fhist, h, out):
    """Adams-Bashforth 4 predictor (3.53).

    .. math:: y_{n+1}^p = y_n + \\frac{h}{24} (55 f_n - 59 f_{n-1} + 37 f_{n-2} - 9 f_{n-3})

    ``fhist`` is float64[4, n] with rows ``f_n, f_{n-1}, f_{n-2}, f_{n-3}``.
    """
    b0, b1, b2, b3 = AB4_PREDICTOR[0], AB4_PREDICTOR[1], AB4_PREDICTOR[2], AB4_PREDICTOR[3]
    for i in range(y.shape[0]):
        out[i] = y[i] + h * (
            b0 * fhist[0, i] + b1 * fhist[1, i] + b2 * fhist[2, i] + b3 * fhist[3, i]
        )


@njit
def am4_correct(y, fnew, fhist, h, out):
    """Adams-Moulton 4 corrector (3.54).

    .. math:: y_{n+1} = y_n + \\frac{h}{24} (9 f_{n+1} + 19 f_n - 5 f_{n-1} + f_{n-2})

    ``fnew`` is f at the latest estimate of y_{n+1}; ``fhist`` rows ``f_n, f_{n-1}, f_{n-2}``.
    """
    b0, b1, b2, b3 = AM4_CORRECTOR[0], AM4_CORRECTOR[1], AM4_CORRECTOR[2], AM4_CORRECTOR[3]
    for i in range(y.shape[0]):
        out[i] = y[i] + h * (b0 * fnew[i] + b1 * fhist[0, i] + b2 * fhist[1, i] + b3 * fhist[2, i])


@njit
def push_history(fhist, f):
    """Shift ``fhist`` one step back (row k -> k+1) and put ``f`` in row 0."""
    for k in range(fhist.shape[0] - 1, 0, -1):
        for i in range(fhist.shape[1]):
            fhist[k, i] = fhist[k - 1, i]
    for i in range(fhist.shape[1]):
        fhist[0, i] = f[i]


@njit
def rk4_stage_state(y, stages, j, h, out):
    """State at which RK4 stage ``j`` is evaluated: out = y + h sum_l A[j, l] K_l.

    ``stages`` is float64[4, n] (rows K_0..K_3; only rows < j are read). Evaluate f at
    ``t + RK4_C[j] h``.
    """
    for i in range(y.shape[0]):
        acc = 0.0
        for m in range(j):
            acc += RK4_A[j, m] * stages[m, i]
        out[i] = y[i] + h * acc


@njit
def rk4_combine(y, stages, h, out):
    """RK4 update: out = y + h sum_j B[j] K_j."""
    for i in range(y.shape[0]):
        out[i] = y[i] + h * (
            RK4_B[0] * stages[0, i]
            + RK4_B[1] * stages[1, i]
            + RK4_B[2] * stages[2, i]
            + RK4_B[3] * stages[3, i]
        )


@njit
def relative_change(y_new, y_old, floor):
    """Relative change between two corrector iterates (thesis 3.58).

    .. math:: \\epsilon = \\Big[\\frac1n \\sum_i
              \\Big(\\frac{y_i^{(k)} - y_i^{(k-1)}}{\\max(|y_i^{(k)}|, s_i)}\\Big)^2\\Big]^{1/2}

    The thesis divides by ``y_i`` itself, which fails for components that are zero (a buoy at
    rest); ``floor`` float64[n] gives each component a scale ``s_i`` > 0 below which the change
    is measured absolutely (in units of ``s_i``).
    """
    acc = 0.0
    n = y_new.shape[0]
    for i in range(n):
        s = abs(y_new[i])
        if s < floor[i]:
            s = floor[i]
        d = (y_new[i] - y_old[i]) / s
        acc += d * d
    return math.sqrt(acc / n)
