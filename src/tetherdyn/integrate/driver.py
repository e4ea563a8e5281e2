"""A generic fixed-step time loop for any first-order system y' = f(t, y).

The right-hand side is a compiled function passed as an argument, ``rhs(t, y, args, out)``.
Numba compiles the loop once per process for each ``rhs`` but cannot cache it on disk (the
cache index is keyed on the identity of the function argument and never hits in a new process,
while a new cache entry would be written every run); this loop is therefore compiled **without**
``cache`` and is meant for tests, studies and small problems. Production loops (the buoy's
:mod:`tetherdyn.buoy.simulate`) call their own right-hand side directly and reuse the same step
kernels of :mod:`tetherdyn.integrate.steps`, so they are cached.

Under ``NUMBA_DISABLE_JIT=1`` the loop runs as Python with a Python ``rhs``.
"""

from __future__ import annotations

import numpy as np

from tetherdyn._jit import njit_nocache
from tetherdyn.integrate.schemes import RK4_C
from tetherdyn.integrate.steps import (
    ab4_predict,
    am4_correct,
    euler_predict,
    heun_correct,
    push_history,
    relative_change,
    rk4_combine,
    rk4_stage_state,
)

HEUN, ABM4, RK4 = 0, 1, 2  # tetherdyn.enums.IntegrationScheme


@njit_nocache
def _heun_step(rhs, args, t, y, f0, h, tol, max_iter, floor, yp, f1, out):
    euler_predict(y, f0, h, yp)
    for k in range(max_iter):
        rhs(t + h, yp, args, f1)
        heun_correct(y, f0, f1, h, out)
        err = relative_change(out, yp, floor)
        yp[:] = out
        if err < tol:
            return k + 1, True
    return max_iter, False


@njit_nocache
def _rk4_step(rhs, args, t, y, f0, h, stages, tmp, out):
    stages[0, :] = f0
    for j in range(1, 4):
        rk4_stage_state(y, stages, j, h, tmp)
        rhs(t + RK4_C[j] * h, tmp, args, stages[j])
    rk4_combine(y, stages, h, out)


@njit_nocache
def integrate_fixed(rhs, args, y0, t0, h, n_steps, scheme, tol, max_iter, floor, rk4_start):
    """Integrate y' = f(t, y) with a fixed step by Heun, ABM4 or RK4.

    Parameters
    ----------
    rhs : compiled function
        ``rhs(t, y, args, out)`` writes f(t, y) into ``out``.
    args : any
        Passed through to ``rhs``.
    y0 : float64[n]
        Initial state.
    t0, h : float
        Initial time and step [s].
    n_steps : int
        Number of steps.
    scheme : int
        :class:`tetherdyn.enums.IntegrationScheme` code.
    tol : float
        Corrector tolerance on the relative change (3.58) [-].
    max_iter : int
        Maximum corrector passes per step (>= 1); a step that reaches it is accepted and counted
        as unconverged.
    floor : float64[n]
        Component scales of the relative change (see :func:`relative_change`).
    rk4_start : bool
        Start ABM4 with three RK4 steps instead of the thesis's three Heun steps (the Heun start
        leaves an O(h^3) error that hides the fourth order in a refinement study).

    Returns
    -------
    ys : float64[n_steps + 1, n]
        States at ``t0 + k h``.
    iterations : int64[n_steps]
        Corrector passes (RK4: 0) per step.
    n_unconverged : int
        Steps accepted with the corrector not converged.
    """
    n = y0.shape[0]
    ys = np.empty((n_steps + 1, n))
    iters = np.zeros(n_steps, dtype=np.int64)
    ys[0] = y0
    f0 = np.empty(n)
    f1 = np.empty(n)
    yp = np.empty(n)
    out = np.empty(n)
    stages = np.empty((4, n))
    fhist = np.zeros((4, n))
    bad = 0
    rhs(t0, y0, args, f0)
    push_history(fhist, f0)
    for k in range(n_steps):
        t = t0 + k * h
        y = ys[k]
        if scheme == RK4 or (scheme == ABM4 and k < 3 and rk4_start):
            _rk4_step(rhs, args, t, y, f0, h, stages, yp, out)
        elif scheme == HEUN or k < 3:
            it, ok = _heun_step(rhs, args, t, y, f0, h, tol, max_iter, floor, yp, f1, out)
            iters[k] = it
            if not ok:
                bad += 1
        else:
            ab4_predict(y, fhist, h, yp)
            ok = False
            it = 0
            for m in range(max_iter):
                rhs(t + h, yp, args, f1)
                am4_correct(y, f1, fhist, h, out)
                err = relative_change(out, yp, floor)
                yp[:] = out
                it = m + 1
                if err < tol:
                    ok = True
                    break
            iters[k] = it
            if not ok:
                bad += 1
        ys[k + 1] = out
        rhs(t + h, out, args, f0)
        push_history(fhist, f0)
    return ys, iters, bad
