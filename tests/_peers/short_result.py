"""A real result file for the export tests: a bundled example run briefly with ``tetherdyn run``.

The case is the thesis's two-leg disc (two 41-point catenary legs from their anchors to the
buoy, dt = 0.5 s); 2 s of it give five time steps and five line-shape snapshots (the
snapshot interval defaults to the time step here), enough for several stored steps and two
lines, in seconds once the Numba cache is warm. One run per test process: the file is kept in
pytest's temporary folder for the rest of the test run, and the tests only read it.
"""

from __future__ import annotations

from pathlib import Path

import pytest

CASE = "two_leg_disc_0deg"
DURATION = "2 s"

_RUNS: dict[str, Path] = {}


def short_result(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Path of the result of :data:`CASE` run for :data:`DURATION` (made on first call)."""
    from tetherdyn.cli.main import main

    done = _RUNS.get(CASE)
    if done is not None and done.is_file():
        return done
    out = tmp_path_factory.mktemp("short_result") / f"{CASE}.nc"
    code = main(["run", CASE, "-o", str(out), "--duration", DURATION, "--no-progress",
                 "--no-summary"])
    assert code == 0, f"tetherdyn run {CASE} exited with {code}"
    _RUNS[CASE] = out
    return out
