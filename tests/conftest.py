"""Fixtures shared across the test suite.

Helper modules that tests and benchmarks both use are in :mod:`tests._peers` (import them from
there); the fixtures below cover what several test modules need at run time.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

#: The repository root (the folder holding ``tests/``, ``src/`` and ``README.md``).
ROOT = Path(__file__).resolve().parents[1]

#: Recorded states and fairlead paths that the regression replays (``tests/regression``) load.
REGRESSION_DATA = ROOT / "tests" / "regression" / "cable" / "data"


@pytest.fixture
def three_leg_fairlead():
    """The fairlead path of leg_1 of the bundled three-leg example in its coupled run, 0-31 s
    every 0.2 s (recorded for the touchdown replay, also drives the sea-expansion test):
    columns time [s], x, y, z [m]."""
    import numpy as np

    return np.loadtxt(REGRESSION_DATA / "three_leg_leg1_fairlead.csv", delimiter=",",
                      comments="#", skiprows=5)


@pytest.fixture
def three_leg_case():
    """The bundled example ``three_leg_buoy_jonswap_current``, loaded and validated afresh for
    each test (120 m chain legs, 200-component JONSWAP sea, sheared current, seabed)."""
    from tetherdyn.io.case import example_path, load_case

    return load_case(example_path("three_leg_buoy_jonswap_current"))


@pytest.fixture
def child_env() -> dict[str, str]:
    """Environment of a child Python interpreter that imports :mod:`tests._peers`: this one's,
    with the repository root prepended to ``PYTHONPATH`` (pytest put the root on this
    interpreter's ``sys.path``, which a child does not inherit)."""
    path = os.environ.get("PYTHONPATH")
    return dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT)] + ([path] if path else [])))
