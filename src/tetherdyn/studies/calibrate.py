"""Coefficients of a case fitted to a measured record on Dask: :func:`calibrate`
(``tetherdyn calibrate``, ``tetherdyn.calibrate``).

Each fitted key (``--fit KEY=LO:HI``, :func:`parse_fit`) is a parameter in the unit its bounds
are written in (``buoy.added_mass.C_A26=-1:0``; ``line_types.rubber_tube.law.coefficients[0]=2
lbf:4 lbf``; bare bounds are in the case's unit system, as a bare number in the file). Every
run sets the keys in the case file's data (:mod:`tetherdyn.studies.keys`), so the value means
what it would mean written in the file. The start is the case's own value, or the middle of the
range when the case's is outside it (or has none).

The runs are the tasks :func:`tetherdyn.studies.tasks.simulate_series`: a case, run from t = 0 to
the end of the window, returns its targets at the measured times. The least squares and the
statistics are :mod:`tetherdyn.studies.objective`; the point and its finite-difference
neighbours are sent to the cluster together, so a fit of n parameters runs n + 1 cases side by
side per iteration.

The result is an :class:`xarray.Dataset`: per parameter (dimension ``parameter``, the keys) the
fitted ``value`` with its ``std_error``, ``ci_lower``, ``ci_upper`` (in the unit of the bounds;
``value_si`` in SI), ``initial``, ``lower``, ``upper`` and ``correlation``; per target
(dimension ``target``) the RMS residual in SI and normalized; and over ``time`` (the measured
times in the window) each target's ``<target>_measured``, ``<target>_initial`` (at the start)
and ``<target>_fitted`` series. :func:`tetherdyn.plotting.calibration.plot_fit` draws them.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from tetherdyn.io.errors import CaseError
from tetherdyn.studies.keys import KeyPath, key_quantity, parse_key, with_value
from tetherdyn.studies.objective import CalibrationError, Evaluation, Objective, fit
from tetherdyn.studies.plan import BaseCase, base_case

__all__ = ["FitParameter", "calibrate", "parse_fit"]

#: Default targets of a fit.
DEFAULT_TARGETS = ("heave", "pitch", "tension")


@dataclass(frozen=True)
class FitParameter:
    """A fitted key and its bounds.

    Attributes
    ----------
    key : KeyPath
    lower, upper : float
        Bounds, in ``unit``.
    unit : str
        The unit the bounds are written in (empty: the case's unit system, as a bare number).
    """

    key: KeyPath
    lower: float
    upper: float
    unit: str = ""

    def value(self, x: float) -> Any:
        """``x`` as the case file would hold it (a number, or text with the unit)."""
        return f"{x!r} {self.unit}" if self.unit else float(x)


def parse_fit(text: str, option: str = "--fit") -> FitParameter:
    """The parameter of ``KEY=LO:HI`` (``buoy.added_mass.C_A26=-1:0``, ``KEY=2 lbf:4 lbf``).

    Raises
    ------
    CaseError
        Not ``KEY=LO:HI``, a bad key, bounds that are not numbers in one unit, or LO >= HI.
    """
    from tetherdyn.model.units import QuantitySyntaxError, parse_quantity

    key_t, eq, rest = text.partition("=")
    parts = rest.split(":")
    if not eq or len(parts) != 2:
        raise CaseError([f"{option}: {text!r}: write KEY=LO:HI (e.g. "
                         "buoy.added_mass.C_A26=-1:0)"])
    key = parse_key(key_t.strip(), option)
    try:
        lo, hi = (parse_quantity(p.strip()) for p in parts)
    except QuantitySyntaxError as exc:
        raise CaseError([f"{option} {key.text}: {rest!r}: {exc.reason}"]) from None
    units = {u for u in (lo.unit, hi.unit) if u}
    if len(units) > 1:
        raise CaseError([f"{option} {key.text}: give both bounds in one unit ({rest!r})"])
    a, b = float(lo.magnitude), float(hi.magnitude)
    if not (math.isfinite(a) and math.isfinite(b) and a < b):
        raise CaseError([f"{option} {key.text}: {rest!r}: the lower bound must be below the "
                         "upper"])
    return FitParameter(key, a, b, units.pop() if units else "")


def _data(base: BaseCase, params: Sequence[FitParameter], x: np.ndarray) -> dict[str, Any]:
    data = base.data
    for p, v in zip(params, x, strict=True):
        data = with_value(data, p.key, p.value(float(v)))
    return data


def _validated(base: BaseCase, data: dict[str, Any]) -> Any:
    from tetherdyn.io.case import validate_case

    case = validate_case(data, base_dir=base.base_dir, source=str(base.source))
    return case.with_source(base.source)


def _start(base: BaseCase, params: Sequence[FitParameter],
           initial: Mapping[str, float] | None) -> np.ndarray:
    """The start: given, else the case's value in the bounds' unit, else mid-range."""
    case = _validated(base, base.data)
    x0 = []
    for p in params:
        if initial and p.key.text in initial:
            x0.append(float(initial[p.key.text]))
            continue
        mid = 0.5 * (p.lower + p.upper)
        try:
            si, _ = key_quantity(case, p.key)
            one, _ = key_quantity(_validated(base, with_value(base.data, p.key, p.value(1.0))),
                                  p.key)
            v = float(si) / float(one)
        except (CaseError, TypeError, ValueError, ZeroDivisionError):
            v = mid
        x0.append(v if p.lower <= v <= p.upper else mid)
    return np.asarray(x0, dtype=np.float64)


def _check_cases(base: BaseCase, params: Sequence[FitParameter], x0: np.ndarray) -> None:
    """The case at the start, and at each bound of each key (the others at the start), is
    valid; each problem is listed once, with the values it was found at."""
    found: dict[str, list[str]] = {}
    points = [(x0, "the start")]
    for i, p in enumerate(params):
        for bound in (p.lower, p.upper):
            x = x0.copy()
            x[i] = bound
            points.append((x, f"{p.key.text}={p.value(bound)}"))
    for x, where in points:
        try:
            _validated(base, _data(base, params, x))
        except CaseError as exc:
            for m in exc.messages:
                found.setdefault(m, []).append(where)
    if found:
        raise CaseError([f"{m} (--fit, at {', '.join(w)})" for m, w in found.items()],
                        source=str(base.source))


class _DaskEvaluator:
    """Runs the points of a batch as tasks on a Dask client, side by side."""

    def __init__(self, client: Any, base: BaseCase, params: Sequence[FitParameter],
                 targets: Sequence[str], times: np.ndarray, duration: float) -> None:
        self.client, self.base, self.params = client, base, params
        self.targets, self.times, self.duration = list(targets), times, duration

    def __call__(self, points: Sequence[np.ndarray]) -> list[Evaluation]:
        from tetherdyn.studies.tasks import CaseJob, simulate_series

        futures = [self.client.submit(
            simulate_series, CaseJob(data=_data(self.base, self.params, x),
                                     source=str(self.base.source), duration=self.duration,
                                     targets=self.targets, times=self.times), pure=False)
            for x in points]
        out = []
        for fut in futures:
            try:
                res = fut.result()
            except Exception as exc:  # the task's workers were lost
                res = {"series": None, "message": f"its task did not return: {exc}"}
            fut.release()
            out.append(Evaluation(res["series"], str(res["message"])))
        return out


def _duration(case: Any, t_end: float) -> float:
    """The simulated time that reaches ``t_end``: a whole number of the case's steps [s]."""
    dt = case.solver.time_step
    if dt is None:
        raise CaseError(["solver.time_step: required by `tetherdyn calibrate`"])
    n = max(1, math.ceil(t_end / dt - 1e-9))
    return n * float(dt)


def _targets(case: Any, names: Iterable[str]) -> list[Any]:
    from tetherdyn.io.measured import parse_target

    legs = [ln.name for ln in case.lines]
    out = [parse_target(t, legs) for t in names]
    if not out:
        raise CaseError(["--target: give at least one target (heave, pitch, tension, ...)"])
    return out


def _seconds(value: Any, units: str) -> float | None:
    """A window end: seconds, or text with units (a bare number in ``units``' system)."""
    from pydantic_core import PydanticCustomError

    from tetherdyn.model.units import TIME, to_si

    if value is None:
        return None
    try:
        return to_si(value if isinstance(value, int | float) else str(value).strip(), TIME,
                     units)
    except PydanticCustomError as exc:
        raise CaseError([f"--window: {value!r}: {exc.message()}"]) from None


def _window(window: tuple[Any, Any] | None, units: str) -> tuple[float | None, float | None]:
    """The window ``(t0, t1)`` [s] (either end ``None``: the record's)."""
    if window is None:
        return None, None
    t0, t1 = (_seconds(v, units) for v in window)
    if t0 is not None and t1 is not None and not t0 < t1:
        raise CaseError([f"--window: {t0:g}:{t1:g} s: the start must be before the end"])
    if t0 is not None and t0 < 0:
        raise CaseError([f"--window: {t0:g} s: the run starts at t = 0"])
    return t0, t1


def calibrate(
    case: Any,
    measured: str | Path,
    fit_keys: Iterable[str | FitParameter],
    *,
    targets: Iterable[str] = DEFAULT_TARGETS,
    window: tuple[Any, Any] | None = None,
    initial: Mapping[str, float] | None = None,
    scheduler: str | None = None,
    client: Any = None,
    n_workers: int | None = None,
    confidence: float = 0.95,
    min_sensitivity: float = 1e-3,
    max_evaluations: int = 30,
    rel_step: float = 1e-3,
) -> Any:
    """Fit coefficients of a case so that its simulated targets match a measured record.

    Parameters
    ----------
    case : str, Path or Case
        A case file, a bundled example's name, or a loaded case (read again from its file).
    measured : str or Path
        The measured record (CSV, :func:`tetherdyn.io.measured.read_measured`).
    fit_keys : iterable of str or FitParameter
        ``"KEY=LO:HI"`` per fitted key (:func:`parse_fit`).
    targets : iterable of str
        Series to match (:func:`tetherdyn.io.measured.parse_target`), default heave, pitch and
        the tension at the buoy.
    window : (t0, t1), optional
        Times compared [s] (numbers, or text with units); default the whole record. The runs
        go from t = 0 to t1.
    initial : mapping, optional
        Start per key, in its bounds' unit (default: the case's value).
    scheduler, client, n_workers
        The Dask cluster (:func:`tetherdyn.studies.cluster.dask_client`).
    confidence : float
        Level of the confidence intervals.
    min_sensitivity : float
        Smallest RMS change of the normalized residuals over a parameter's range for it to be
        identifiable (:func:`tetherdyn.studies.objective.identifiability`).
    max_evaluations : int
        Most objective evaluations of the optimizer (each is n + 1 runs).
    rel_step : float
        Finite-difference step, as a fraction of each parameter's range.

    Returns
    -------
    xarray.Dataset
        The fit (see the module notes); ``attrs`` hold the optimizer's account.

    Raises
    ------
    CaseError
        Before any run: a bad key, bounds, target, window or record, or a case invalid at a
        bound.
    tetherdyn.studies.objective.NotIdentifiableError
        A parameter does not move the targets, or two move them alike.
    tetherdyn.studies.objective.CalibrationError
        The run at the start failed.
    """
    from tetherdyn.io.measured import read_measured
    from tetherdyn.studies.cluster import dask_client

    base = base_case(case)
    params = [p if isinstance(p, FitParameter) else parse_fit(p) for p in fit_keys]
    if not params:
        raise CaseError(["--fit: give at least one key to fit (KEY=LO:HI)"])
    if len({p.key.text for p in params}) != len(params):
        raise CaseError(["--fit: each key once"])
    c0 = _validated(base, base.data)
    x0 = _start(base, params, initial)
    _check_cases(base, params, x0)
    tgts = _targets(c0, targets)
    record = read_measured(measured, tgts, _window(window, c0.units))
    duration = _duration(c0, float(record.time[-1]))
    names = [p.key.text for p in params]

    def describe(x: np.ndarray) -> str:
        return ", ".join(f"{p.key.text}={p.value(float(v))}" for p, v in zip(params, x,
                                                                            strict=True))

    with dask_client(scheduler, client=client, n_workers=n_workers) as c:
        evaluator = _DaskEvaluator(c, base, params, [t.text for t in tgts], record.time,
                                   duration)
        objective = Objective(evaluator, record.series,
                              (np.array([p.lower for p in params]),
                               np.array([p.upper for p in params])),
                              rel_step=rel_step, describe=describe)
        first = objective.evaluation(x0)
        if first.series is None:
            raise CalibrationError(f"the run at the start, {describe(x0)}, failed: "
                                   f"{first.message}")
        result = fit(objective, x0, names, confidence=confidence,
                     min_sensitivity=min_sensitivity, max_evaluations=max_evaluations)
        final = objective.evaluation(result.x)
    return _dataset(base, params, tgts, record, result, first, final, objective)


def _dataset(base: BaseCase, params: Sequence[FitParameter], targets: Sequence[Any],
             record: Any, result: Any, first: Evaluation, final: Evaluation,
             objective: Objective) -> Any:
    """The fit as an :class:`xarray.Dataset`."""
    import xarray as xr

    from tetherdyn import __version__

    names = [p.key.text for p in params]
    si = []
    for p, v in zip(params, result.x, strict=True):
        case = _validated(base, with_value(base.data, p.key, p.value(float(v))))
        si.append(float(key_quantity(case, p.key)[0]))
    units = [p.unit or "(case units)" for p in params]
    ds = xr.Dataset(coords={"parameter": names, "parameter_2": names,
                            "target": [t.text for t in targets],
                            "time": ("time", record.time, {"units": "s",
                                                           "long_name": "measured time"})})
    for name, values, long in (
            ("value", result.x, "fitted value"), ("initial", result.x0, "start of the fit"),
            ("lower", [p.lower for p in params], "lower bound"),
            ("upper", [p.upper for p in params], "upper bound"),
            ("std_error", result.std_error, "standard error of the fitted value"),
            ("ci_lower", result.ci_lower, f"{result.confidence:.0%} confidence interval, low"),
            ("ci_upper", result.ci_upper, f"{result.confidence:.0%} confidence interval, "
                                          "high")):
        ds[name] = xr.Variable(("parameter",), np.asarray(values, dtype=np.float64),
                               {"long_name": long, "units_of_parameter": json_list(units)})
    ds["value_si"] = xr.Variable(("parameter",), np.asarray(si),
                                 {"long_name": "fitted value in SI, as the validated case "
                                               "holds it"})
    ds["at_bound"] = xr.Variable(("parameter",), result.at_bound.astype(np.int8),
                                 {"long_name": "1 if the fitted value is at a bound (its "
                                               "interval is not meaningful)", "units": "1"})
    ds["correlation"] = xr.Variable(("parameter", "parameter_2"), result.correlation,
                                    {"long_name": "correlation of the fitted values",
                                     "units": "1"})
    rms, nrms = [], []
    assert final.series is not None and first.series is not None
    for t in targets:
        diff = final.series[t.text] - record.series[t.text]
        rms.append(float(np.sqrt(np.mean(diff**2))))
        nrms.append(rms[-1] / objective.scales[t.text])
        attrs = {"units": t.units}
        ds[f"{t.text}_measured"] = xr.Variable(("time",), record.series[t.text],
                                               {**attrs, "long_name": f"measured {t.text}"})
        ds[f"{t.text}_initial"] = xr.Variable(("time",), first.series[t.text],
                                              {**attrs, "long_name": f"simulated {t.text} at "
                                                                     "the start"})
        ds[f"{t.text}_fitted"] = xr.Variable(("time",), final.series[t.text],
                                             {**attrs, "long_name": f"simulated {t.text} at "
                                                                    "the fit"})
    ds["rms_residual"] = xr.Variable(("target",), np.asarray(rms),
                                     {"long_name": "RMS of simulated - measured at the fit "
                                                   "(SI, the target's unit)",
                                      "units_of_target": json_list([t.units for t in targets])})
    ds["normalized_rms_residual"] = xr.Variable(
        ("target",), np.asarray(nrms),
        {"long_name": "RMS residual over the measured standard deviation", "units": "1"})
    ds.attrs.update({
        "title": "tetherdyn calibration", "source": f"tetherdyn {__version__}",
        "base_case_file": str(base.source), "measured_file": str(record.path),
        "units_of_parameter": json_list(units), "confidence": result.confidence,
        "cost": result.cost, "initial_cost": result.initial_cost, "dof": result.dof,
        "n_evaluations": result.n_iterations, "n_runs": result.n_runs,
        "success": int(result.success), "message": result.message})
    return ds


def json_list(values: Sequence[str]) -> str:
    """``values`` as a JSON list (NetCDF attributes hold text)."""
    import json

    return json.dumps(list(values))
