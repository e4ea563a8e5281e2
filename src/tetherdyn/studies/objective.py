"""Least squares against a measured record, its runs in parallel: :class:`Objective`, :func:`fit`.

The residual of a fit at parameters x is the difference between the simulated and the measured
series of every target at the measured times, each divided by the standard deviation of its
measured series over the window, so that heave in metres and tension in newtons weigh alike:

.. math::  r_k(x) = \\frac{y^{sim}_{k}(x) - y^{meas}_{k}}{\\sigma_{target(k)}}

:class:`Objective` evaluates r at x **and** at its finite-difference neighbours
:math:`x + h_i e_i` in one batch, given to the evaluator together (on Dask: one task each, run
side by side), so the Jacobian is ready when the optimizer asks for it: a fit of n parameters
on n + 1 workers costs one run's wall time per iteration. The step is
:math:`h_i = \\epsilon (hi_i - lo_i)` (forward, backward where the forward one would leave the
bounds); the solver's own tolerances make the runs smooth in the parameters to far below that
(the derivatives of the pitch of ``osu_sphere_test5`` to ``C_A26`` from steps 1e-4 and 1e-3
agree to 0.5 %).

:func:`fit` runs :func:`scipy.optimize.least_squares` (trust-region reflective, within the
bounds) and the statistics of the solution: with J the Jacobian of r at the solution, m
residuals and n parameters, :math:`s^2 = \\sum r_k^2 / (m - n)` and the covariance
:math:`C = s^2 (J^T J)^{-1}`; the confidence interval of parameter i is
:math:`x_i \\pm t_{m-n}(1 - \\alpha/2) \\sqrt{C_{ii}}`. The residuals are taken independent with
one variance; when the misfit is not noise but model error they are correlated in time and the
intervals are too narrow (they are those of the linearized problem, not a guarantee).

Before the first step and at the solution, :func:`identifiability` checks that each parameter
moves the targets (over its whole range, the linearized RMS change of r is at least
``min_sensitivity``, a fraction of the targets' standard deviation) and that no two move them
alike (the condition number of J with unit columns is below :data:`MAX_CONDITION`); otherwise
the fit stops with :class:`NotIdentifiableError` naming the parameters.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["MAX_CONDITION", "CalibrationError", "Evaluation", "FitResult",
           "NotIdentifiableError", "Objective", "fit", "identifiability"]

#: Largest condition number of the Jacobian with unit columns: beyond it two parameters move
#: the targets so alike (a correlation of their effects above 1 - 5e-7) that the fit cannot
#: tell them apart.
MAX_CONDITION = 1e3
#: Residual of a trial point whose run failed (the optimizer then steps back).
PENALTY = 1e3


class CalibrationError(Exception):
    """A calibration could not be made (a run at the start point failed, ...)."""


class NotIdentifiableError(CalibrationError):
    """A parameter does not move the targets, or two move them alike."""


@dataclass(frozen=True)
class Evaluation:
    """The simulated targets at one point.

    Attributes
    ----------
    series : dict of str to ndarray, or None
        Per target, at the measured times, in SI; ``None`` when the run failed.
    message : str
        How the run ended.
    """

    series: dict[str, np.ndarray] | None
    message: str = ""


#: Evaluates the targets at each of a batch of points (side by side where it can).
Evaluator = Callable[[Sequence[np.ndarray]], list[Evaluation]]


class Objective:
    """The normalized residuals of a fit and their Jacobian, evaluated in batches.

    Parameters
    ----------
    evaluate : callable
        ``evaluate(points) -> [Evaluation]``.
    measured : dict of str to ndarray
        Per target, the measured series (SI).
    bounds : (ndarray, ndarray)
        Lower and upper bounds of the parameters.
    rel_step : float
        Finite-difference step as a fraction of each parameter's range.
    describe : callable, optional
        ``describe(x) -> str`` for messages.
    """

    def __init__(self, evaluate: Evaluator, measured: dict[str, np.ndarray],
                 bounds: tuple[np.ndarray, np.ndarray], rel_step: float = 1e-3,
                 describe: Callable[[np.ndarray], str] | None = None) -> None:
        self.evaluate = evaluate
        self.targets = list(measured)
        self.measured = measured
        self.scales = {}
        for k, y in measured.items():
            s = float(np.std(y))
            if not s > 0.0:
                raise CalibrationError(f"{k}: the measured series is constant over the window: "
                                       "it cannot be fitted (choose other targets)")
            self.scales[k] = s
        self.lower, self.upper = (np.asarray(b, dtype=np.float64) for b in bounds)
        self.steps = rel_step * (self.upper - self.lower)
        self.describe = describe or (lambda x: np.array2string(x))
        self._cache: dict[bytes, tuple[np.ndarray, np.ndarray | None, Evaluation]] = {}
        self.n_runs = 0
        self.n_batches = 0
        self.history: list[tuple[np.ndarray, float]] = []

    def _residual(self, ev: Evaluation) -> np.ndarray | None:
        if ev.series is None:
            return None
        return np.concatenate([(ev.series[k] - self.measured[k]) / self.scales[k]
                               for k in self.targets])

    def _neighbours(self, x: np.ndarray) -> list[np.ndarray]:
        out = []
        for i, h in enumerate(self.steps):
            p = x.copy()
            p[i] = x[i] + h if x[i] + h <= self.upper[i] else x[i] - h
            out.append(p)
        return out

    def _batch(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray | None, Evaluation]:
        key = np.asarray(x, dtype=np.float64).tobytes()
        if key in self._cache:
            return self._cache[key]
        x = np.array(x, dtype=np.float64)
        near = self._neighbours(x)
        evs = self.evaluate([x, *near])
        self.n_runs += len(evs)
        self.n_batches += 1
        r0 = self._residual(evs[0])
        if r0 is None:
            out = (np.full(sum(v.size for v in self.measured.values()), PENALTY), None, evs[0])
            self._cache[key] = out
            return out
        jac = np.empty((r0.size, x.size))
        for i, (p, ev) in enumerate(zip(near, evs[1:], strict=True)):
            r = self._residual(ev)
            if r is None:
                raise CalibrationError(f"the run at {self.describe(p)} (a finite-difference step "
                                       f"from {self.describe(x)}) failed: {ev.message}")
            jac[:, i] = (r - r0) / (p[i] - x[i])
        self._cache[key] = (r0, jac, evs[0])
        self.history.append((x, float(0.5 * r0 @ r0)))
        return self._cache[key]

    def residuals(self, x: np.ndarray) -> np.ndarray:
        """r(x) (with its Jacobian computed in the same batch)."""
        return self._batch(x)[0]

    def jacobian(self, x: np.ndarray) -> np.ndarray:
        """dr/dx at x (computed with r(x)).

        Raises
        ------
        CalibrationError
            The run at x failed.
        """
        r, jac, ev = self._batch(x)
        if jac is None:
            raise CalibrationError(f"the run at {self.describe(x)} failed: {ev.message}")
        return jac

    def evaluation(self, x: np.ndarray) -> Evaluation:
        """The simulated targets at x."""
        return self._batch(x)[2]


def identifiability(jac: np.ndarray, names: Sequence[str], ranges: np.ndarray,
                    min_sensitivity: float) -> list[str]:
    """Why the parameters ``names`` are not identifiable from a Jacobian ``jac`` (m x n) of
    the normalized residuals, over parameter ``ranges``; empty when they are."""
    m = jac.shape[0]
    problems = []
    norms = np.linalg.norm(jac, axis=0)
    sens = norms * ranges / np.sqrt(m)
    for name, s in zip(names, sens, strict=True):
        if not s >= min_sensitivity:
            problems.append(f"{name}: not identifiable from these targets: over its whole range "
                            f"the targets change by {s:.2g} of their standard deviation (RMS, "
                            f"linearized; at least {min_sensitivity:g} is needed); fit it from "
                            "other targets, or leave it out")
    if problems or jac.shape[1] < 2:
        return problems
    unit = jac / norms
    cond = np.linalg.cond(unit)
    if not cond <= MAX_CONDITION:
        corr = unit.T @ unit
        np.fill_diagonal(corr, 0.0)
        i, j = (int(k) for k in np.unravel_index(np.argmax(np.abs(corr)), corr.shape))
        problems.append(f"{names[i]} and {names[j]}: not separately identifiable from these "
                        f"targets: their effects are alike (correlation {corr[i, j]:.7f}, "
                        f"condition number {cond:.3g}); fix one, or add targets that tell "
                        "them apart")
    return problems


@dataclass(frozen=True)
class FitResult:
    """A least-squares fit and the statistics of its solution.

    Attributes
    ----------
    x, x0 : ndarray (n,)
        Fitted and initial parameters.
    std_error : ndarray (n,)
        Standard errors, :math:`\\sqrt{C_{ii}}`.
    ci_lower, ci_upper : ndarray (n,)
        Confidence interval at ``confidence``.
    confidence : float
    correlation : ndarray (n, n)
        Correlation matrix of the parameters.
    residuals : ndarray (m,)
        Normalized residuals at the solution.
    cost : float
        :math:`\\frac12 \\sum r_k^2` at the solution.
    initial_cost : float
    dof : int
        m - n.
    n_iterations, n_runs : int
        Objective evaluations of the optimizer, and runs made (neighbours included).
    success : bool
        The optimizer met a convergence test.
    message : str
        The optimizer's account.
    at_bound : ndarray of bool (n,)
        Parameters at a bound (their interval is not meaningful).
    """

    x: np.ndarray
    x0: np.ndarray
    std_error: np.ndarray
    ci_lower: np.ndarray
    ci_upper: np.ndarray
    confidence: float
    correlation: np.ndarray
    residuals: np.ndarray
    cost: float
    initial_cost: float
    dof: int
    n_iterations: int
    n_runs: int
    success: bool
    message: str
    at_bound: np.ndarray


def _statistics(jac: np.ndarray, r: np.ndarray, confidence: float
                ) -> tuple[np.ndarray, np.ndarray, int, float]:
    """Standard errors, correlation, degrees of freedom and the t quantile."""
    from scipy import stats

    m, n = jac.shape
    dof = m - n
    s2 = float(r @ r) / dof
    cov = s2 * np.linalg.pinv(jac.T @ jac)
    se = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    with np.errstate(invalid="ignore", divide="ignore"):
        corr = cov / np.outer(se, se)
    tq = float(stats.t.ppf(0.5 + 0.5 * confidence, dof))
    return se, corr, dof, tq


def fit(objective: Objective, x0: np.ndarray, names: Sequence[str], *,
        confidence: float = 0.95, min_sensitivity: float = 1e-3, max_evaluations: int = 30,
        ftol: float = 1e-6, xtol: float = 1e-6) -> FitResult:
    """Fit the parameters by least squares from ``x0`` within the objective's bounds.

    Raises
    ------
    NotIdentifiableError
        At the start or at the solution (:func:`identifiability`).
    CalibrationError
        The run at ``x0`` failed, or there are fewer residuals than parameters + 1.
    """
    from scipy.optimize import least_squares

    lo, hi = objective.lower, objective.upper
    x0 = np.clip(np.asarray(x0, dtype=np.float64), lo, hi)
    ranges = hi - lo
    jac0 = objective.jacobian(x0)
    r_init = objective.residuals(x0)
    if r_init.size <= x0.size:
        raise CalibrationError(f"{r_init.size} measured samples for {x0.size} parameters: "
                               "give a longer window")
    problems = identifiability(jac0, names, ranges, min_sensitivity)
    if problems:
        raise NotIdentifiableError("; ".join(problems) + f" (at {objective.describe(x0)})")
    res = least_squares(objective.residuals, x0, jac=objective.jacobian, bounds=(lo, hi),
                        x_scale=ranges, method="trf", ftol=ftol, xtol=xtol, gtol=1e-10,
                        max_nfev=max_evaluations)
    jac = objective.jacobian(res.x)
    r = objective.residuals(res.x)
    problems = identifiability(jac, names, ranges, min_sensitivity)
    if problems:
        raise NotIdentifiableError("; ".join(problems) + f" (at the fit, "
                                   f"{objective.describe(res.x)})")
    se, corr, dof, tq = _statistics(jac, r, confidence)
    at_bound = (res.x <= lo + 1e-9 * ranges) | (res.x >= hi - 1e-9 * ranges)
    return FitResult(x=np.asarray(res.x), x0=x0, std_error=se, ci_lower=res.x - tq * se,
                     ci_upper=res.x + tq * se, confidence=confidence, correlation=corr,
                     residuals=r, cost=float(0.5 * r @ r),
                     initial_cost=float(0.5 * r_init @ r_init), dof=dof,
                     n_iterations=int(res.nfev), n_runs=objective.n_runs,
                     success=bool(res.status > 0), message=str(res.message), at_bound=at_bound)
