"""The synthetic coupled run of the results tests (``tests/_peers/results_synthetic.py``)."""

from __future__ import annotations

import numpy as np
from tests._peers.results_synthetic import chunk


def test_synthetic_quaternions_are_unit() -> None:
    q = chunk(0, 100)["quaternion"]
    # closed-form unit quaternions: only rounding (1e-15) can separate |q| from 1
    assert np.allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-14)
