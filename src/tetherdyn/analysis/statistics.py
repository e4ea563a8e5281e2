"""Summary statistics of a coupled run: motions, tensions and the solver's health.

For each series x over the selected window: mean, standard deviation sigma (population,
``ddof = 0``), minimum, maximum and the *significant* value ``4 sigma`` (the significant
double amplitude, by analogy with the significant wave height H_s = 4 sqrt(m0) of a
narrow-band Gaussian process; it is a range, not a peak).
"""

from __future__ import annotations

import json
from collections import Counter
from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = ["SeriesStatistics", "SolverHealth", "RunSummary", "series_statistics",
           "motion_statistics", "tension_statistics", "solver_health", "summarize",
           "MOTION_VARIABLES"]

#: Motion variables summarized by default.
MOTION_VARIABLES = ("surge", "sway", "heave", "roll", "pitch", "yaw")


@dataclass(frozen=True)
class SeriesStatistics:
    """Statistics of one series [units of the series]."""

    name: str
    units: str
    mean: float
    std: float
    min: float
    max: float

    @property
    def significant(self) -> float:
        """Significant double amplitude 4 sigma [units]."""
        return 4.0 * self.std


@dataclass(frozen=True)
class SolverHealth:
    """Diagnostics of the solver over a run.

    Attributes
    ----------
    n_steps : int
        Time records in the result.
    n_not_converged : int
        Steps accepted without convergence of the coupling iteration.
    max_coupling_iterations, max_line_iterations : int
        Largest number of iterations in a step (-1 if not recorded).
    max_coupling_error : float
        Largest final relative change of the coupling iteration (nan if not recorded) [-].
    n_line_failures : int
        (step, leg) pairs whose line step was not a converged step of the direct method at the
        requested scheme (``line_status != 0``: a damped alpha = 1 retry or a lumped-mass
        fallback step, both converged, or a quasi-static restart or failure; the events say
        which).
    n_events : int
        Number of numerical events; ``events_by_kind`` counts them by kind.
    status : str
        ``complete``, ``interrupted``, ``failed`` or ``running``.
    """

    n_steps: int
    n_not_converged: int
    max_coupling_iterations: int
    max_line_iterations: int
    max_coupling_error: float
    n_line_failures: int
    n_events: int
    status: str
    events_by_kind: dict[str, int] = field(default_factory=dict)


@dataclass(frozen=True)
class RunSummary:
    """Motions, tensions and solver health of a run."""

    motions: list[SeriesStatistics]
    tensions: list[SeriesStatistics]
    health: SolverHealth
    window: tuple[float, float]


def _window(ds: Any, start: float | None, end: float | None) -> Any:
    if start is None and end is None:
        return ds
    return ds.sel(time=slice(start, end))


def _stats(name: str, units: str, x: np.ndarray) -> SeriesStatistics:
    x = np.asarray(x, dtype=np.float64)
    x = x[np.isfinite(x)]
    if x.size == 0:
        nan = float("nan")
        return SeriesStatistics(name, units, nan, nan, nan, nan)
    return SeriesStatistics(name, units, float(np.mean(x)), float(np.std(x)),
                            float(np.min(x)), float(np.max(x)))


def series_statistics(ds: Any, names: list[str] | tuple[str, ...], *, start: float | None = None,
                      end: float | None = None) -> list[SeriesStatistics]:
    """Statistics of the scalar time series ``names`` of ``ds`` between ``start`` and ``end`` [s].

    Names absent from ``ds`` are skipped.
    """
    w = _window(ds, start, end)
    return [_stats(n, str(w[n].attrs.get("units", "")), w[n].values) for n in names
            if n in w.data_vars and w[n].dims == ("time",)]


def motion_statistics(ds: Any, *, start: float | None = None,
                      end: float | None = None) -> list[SeriesStatistics]:
    """Statistics of surge, sway, heave [m] and roll, pitch, yaw (rotation vector) [rad]."""
    return series_statistics(ds, MOTION_VARIABLES, start=start, end=end)


def tension_statistics(ds: Any, *, start: float | None = None,
                       end: float | None = None) -> list[SeriesStatistics]:
    """Statistics of the tension at both ends of every leg [N], named ``<leg>.<end>``."""
    if "tension" not in ds.data_vars:
        return []
    w = _window(ds, start, end)
    units = str(w["tension"].attrs.get("units", "N"))
    out = []
    for leg in w["leg"].values:
        for e in w["end"].values:
            out.append(_stats(f"{leg}.{e}", units, w["tension"].sel(leg=leg, end=e).values))
    return out


def _event_counts(ds: Any) -> Counter[str]:
    """Events by kind: the file's ``event_counts`` attribute (JSON, every committed event),
    else the ``event_kind`` variable counted."""
    text = ds.attrs.get("event_counts")
    if isinstance(text, str):
        try:
            counts = json.loads(text)
        except ValueError:
            counts = None
        if isinstance(counts, dict):
            return Counter({str(k): int(n) for k, n in counts.items()})
    return Counter(str(k) for k in ds["event_kind"].values) if "event_kind" in ds else Counter()


def solver_health(ds: Any) -> SolverHealth:
    """Non-converged steps, iteration maxima, largest residual and events of a run."""
    def _max_int(name: str) -> int:
        if name not in ds.data_vars or ds[name].size == 0:
            return -1
        return int(ds[name].max())

    n_nc = int(ds["not_converged"].sum()) if "not_converged" in ds.data_vars else 0
    res = (float(np.nanmax(ds["coupling_error"].values)) if "coupling_error" in ds.data_vars
           and ds["coupling_error"].size else float("nan"))
    n_lf = int((ds["line_status"] != 0).sum()) if "line_status" in ds.data_vars else 0
    kinds = _event_counts(ds)
    return SolverHealth(
        n_steps=int(ds.sizes.get("time", 0)), n_not_converged=n_nc,
        max_coupling_iterations=_max_int("coupling_iterations"),
        max_line_iterations=_max_int("line_iterations"), max_coupling_error=res,
        n_line_failures=n_lf,
        n_events=int(sum(kinds.values())), status=str(ds.attrs.get("status", "")),
        events_by_kind=dict(sorted(kinds.items())))


def summarize(ds: Any, *, start: float | None = None, end: float | None = None) -> RunSummary:
    """Motions, tensions (over the window [start, end] s) and the solver health (whole run)."""
    t = ds["time"].values
    w0 = float(t[0]) if t.size else float("nan")
    w1 = float(t[-1]) if t.size else float("nan")
    return RunSummary(motion_statistics(ds, start=start, end=end),
                      tension_statistics(ds, start=start, end=end), solver_health(ds),
                      (w0 if start is None else start, w1 if end is None else end))
