"""The least squares of a calibration (``tetherdyn.studies.objective``) on models with a closed
form: a model linear in its parameters must give the ordinary-least-squares estimate, standard
errors and t intervals; the Jacobian is evaluated with its point, in one batch; parameters that
do not move the targets, or move them alike, are refused by name."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from tetherdyn.studies.objective import (
    CalibrationError,
    Evaluation,
    NotIdentifiableError,
    Objective,
    fit,
)

T = np.linspace(0.0, 10.0, 201)


def _linear(basis):
    """An evaluator of y(t) = sum_i x_i basis_i(t), recording the batches it is given."""
    batches = []

    def evaluate(points):
        batches.append(len(points))
        return [Evaluation({"y": sum(x[i] * b for i, b in enumerate(basis))}) for x in points]

    return evaluate, batches


def test_a_linear_model_gives_the_least_squares_estimate_and_intervals():
    basis = [np.sin(T), np.cos(2.0 * T) + 0.1 * T]
    truth = np.array([1.5, -0.7])
    rng = np.random.default_rng(1)
    y = truth[0] * basis[0] + truth[1] * basis[1] + 0.05 * rng.standard_normal(T.size)
    evaluate, batches = _linear(basis)
    obj = Objective(evaluate, {"y": y}, (np.array([-5.0, -5.0]), np.array([5.0, 5.0])))
    res = fit(obj, np.array([0.0, 0.0]), ["a", "b"])
    # ordinary least squares in closed form (the normalization by std(y) cancels)
    X = np.column_stack(basis)
    beta, *_ = np.linalg.lstsq(X, y, rcond=None)
    resid = y - X @ beta
    dof = T.size - 2
    cov = resid @ resid / dof * np.linalg.inv(X.T @ X)
    se = np.sqrt(np.diag(cov))
    # a linear model is solved in one Gauss-Newton step: to round-off of the optimizer's
    # tolerances (1e-6 relative on the cost); the statistics to the same order
    np.testing.assert_allclose(res.x, beta, rtol=0, atol=1e-6)
    np.testing.assert_allclose(res.std_error, se, rtol=1e-5)
    half = stats.t.ppf(0.975, dof) * se
    np.testing.assert_allclose(res.ci_upper - res.x, half, rtol=1e-5)
    assert res.dof == dof and res.success
    assert np.all(np.abs(res.x - truth) <= res.ci_upper - res.x)  # truth inside (seed fixed)
    assert set(batches) == {3}  # every point came with its two finite-difference neighbours
    assert res.n_runs == 3 * len(batches)


def test_a_parameter_that_does_not_move_the_targets_is_named():
    evaluate, _ = _linear([np.sin(T), 1e-7 * np.cos(T)])
    y = np.sin(T)
    obj = Objective(evaluate, {"y": y}, (np.array([0.0, 0.0]), np.array([2.0, 1.0])))
    with pytest.raises(NotIdentifiableError, match=r"^b: not identifiable from these targets"):
        fit(obj, np.array([1.0, 0.5]), ["a", "b"])


def test_two_parameters_that_move_the_targets_alike_are_named():
    evaluate, _ = _linear([np.sin(T), 2.0 * np.sin(T)])
    obj = Objective(evaluate, {"y": np.sin(T)}, (np.array([0.0, 0.0]), np.array([2.0, 2.0])))
    with pytest.raises(NotIdentifiableError, match="a and b: not separately identifiable"):
        fit(obj, np.array([1.0, 0.5]), ["a", "b"])


def test_a_constant_target_and_a_failed_start_are_errors():
    evaluate, _ = _linear([np.sin(T)])
    with pytest.raises(CalibrationError, match="y: the measured series is constant"):
        Objective(evaluate, {"y": np.ones_like(T)}, (np.array([0.0]), np.array([1.0])))

    def failing(points):
        return [Evaluation(None, "diverged") for _ in points]

    obj = Objective(failing, {"y": np.sin(T)}, (np.array([0.0]), np.array([1.0])))
    with pytest.raises(CalibrationError, match="failed: diverged"):
        fit(obj, np.array([0.5]), ["a"])


def test_a_failed_trial_point_is_stepped_back_from():
    # y = x^2 sin(t) diverges (no result) above x = 1.6: the fit of x = 1.2 from 0.5 with the
    # bound at 3 meets failed points and still reaches the answer
    def evaluate(points):
        return [Evaluation(None, "diverged") if x[0] > 1.6 else
                Evaluation({"y": x[0] ** 2 * np.sin(T)}) for x in points]

    obj = Objective(evaluate, {"y": 1.44 * np.sin(T)}, (np.array([0.0]), np.array([3.0])))
    res = fit(obj, np.array([0.5]), ["x"])
    assert res.x[0] == pytest.approx(1.2, abs=1e-5)
