"""CSV export (header with units, values) and the statistics summary against numpy."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
from tests._peers import results_synthetic as S

from tetherdyn.analysis.statistics import solver_health, summarize
from tetherdyn.io.csv_export import to_csv
from tetherdyn.model.result import assemble


def test_csv_header_has_units_and_values_match(tmp_path: Path) -> None:
    ds = assemble(S.chunks(150), S.layout())
    p = to_csv(ds, tmp_path / "r.csv")
    with p.open() as f:
        rows = list(csv.reader(f))
    head = rows[0]
    assert head[0] == "time (s)"
    for h in ("heave (m)", "pitch (rad)", "roll_rate (rad s-1)", "heave_acceleration (m s-2)",
              "tension[tether,terminal] (N)", "tension_vector[aux,terminal,x] (N)",
              "coupling_iterations (1)", "wave_elevation (m)"):
        assert h in head, h
    assert all(h.endswith(")") and " (" in h for h in head)  # every column has its unit
    assert len(rows) == 151
    data = np.array(rows[1:], dtype=float)
    # 12 significant digits are written: relative agreement 1e-11
    np.testing.assert_allclose(data[:, head.index("heave (m)")], ds["heave"], rtol=1e-11,
                               atol=1e-13)
    np.testing.assert_allclose(data[:, head.index("tension[tether,terminal] (N)")],
                               ds["tension"].sel(leg="tether", end="terminal"), rtol=1e-11)


def test_statistics_against_numpy() -> None:
    ds = assemble(S.chunks(1000), S.layout())
    s = summarize(ds)
    heave = {m.name: m for m in s.motions}["heave"]
    x = ds["heave"].values
    # same numbers computed by numpy directly; only summation order may differ (1e-15)
    assert np.isclose(heave.mean, np.mean(x), atol=1e-15)
    assert np.isclose(heave.std, np.std(x), rtol=1e-13)
    assert heave.min == np.min(x) and heave.max == np.max(x)
    assert np.isclose(heave.significant, 4.0 * np.std(x), rtol=1e-13)
    assert heave.units == "m"
    ten = {t.name: t for t in s.tensions}
    y = ds["tension"].sel(leg="tether", end="terminal").values
    assert np.isclose(ten["tether.terminal"].mean, np.mean(y), rtol=1e-13)
    assert np.isclose(ten["tether.terminal"].std, np.std(y), rtol=1e-13)
    assert ten["aux.terminal"].std < 1e-12  # constant 5 N
    # the synthetic signal is T_MEAN + T_AMP sin: over whole periods std = T_AMP/sqrt(2)
    w = summarize(ds, start=0.0, end=49.95)  # 1000 steps of 0.05 s = 20 periods of 2.5 s
    sd = {t.name: t for t in w.tensions}["tether.terminal"].std
    assert np.isclose(sd, S.T_AMP / np.sqrt(2.0), rtol=1e-12)


def test_solver_health_counts() -> None:
    ds = assemble(S.chunks(1000), S.layout())
    h = solver_health(ds)
    k = np.arange(1000)
    assert h.n_steps == 1000
    assert h.n_not_converged == int(np.sum(k % 97 == 50))
    assert h.n_events == h.n_not_converged
    assert h.max_coupling_iterations == 4  # 2 + k % 3
    assert h.max_line_iterations == 4  # 3 + k % 2
    assert np.isclose(h.max_coupling_error, 5e-6)
    assert h.events_by_kind == {"coupling_not_converged": h.n_events}
    assert h.n_line_failures == 0
