"""The tension trust region of the shooting Newton (tetherdyn.cable.shooting.tension_trust).

Reference: the closed form of the first step fraction at which |T + lam dT| reaches
beta |T| along a straight line in tension space (a quadratic in lam), for the trust fraction
the step retry uses and for a tighter one (on either side of 1/sqrt(2), where an oblique step
starts to be limited).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tetherdyn.cable.shooting import TENSION_TRUST, tension_trust

TREF = 1000.0  # N, the scale of the scaled Newton step


def _one_node(t, dt):
    y = np.zeros((1, 6))
    y[0, 3:6] = t
    dz = np.zeros(6)
    dz[3:6] = np.asarray(dt, dtype=float) / TREF
    return y, dz


@pytest.mark.parametrize("beta", [TENSION_TRUST, 0.8])
@pytest.mark.parametrize("shrink", [1.0, 2.0, 4.0])
def test_step_along_the_tension_stops_at_the_trust_fraction(beta, shrink):
    # T = 1000 N along x, dT = -shrink * 1000 N: |T + lam dT| = 1000 (1 - shrink lam), which
    # reaches beta 1000 at lam = (1 - beta) / shrink
    y, dz = _one_node((1000.0, 0.0, 0.0), (-shrink * 1000.0, 0.0, 0.0))
    lam = tension_trust(y, dz, TREF, 1.0, beta)
    assert lam == pytest.approx((1.0 - beta) / shrink, rel=1e-12)


@pytest.mark.parametrize("beta", [TENSION_TRUST, 0.8])
def test_growing_and_oblique_steps(beta):
    # growth and a perpendicular step: the magnitude only increases, no limit
    for step in [(3000.0, 0.0, 0.0), (0.0, 1000.0, 0.0)]:
        y, dz = _one_node((1000.0, 0.0, 0.0), step)
        assert tension_trust(y, dz, TREF, 1.0, beta) == 1.0
    # oblique dT = (-1000, 1000, 0): |T + lam dT|^2 = 1e6 ((1 - lam)^2 + lam^2), smallest
    # 1e6 / 2 at lam = 1/2; it reaches beta^2 1e6 at lam = (1 - sqrt(2 beta^2 - 1)) / 2 when
    # beta > 1/sqrt(2), and never otherwise
    y, dz = _one_node((1000.0, 0.0, 0.0), (-1000.0, 1000.0, 0.0))
    expected = (1.0 - math.sqrt(2.0 * beta**2 - 1.0)) / 2.0 if beta > 2**-0.5 else 1.0
    assert tension_trust(y, dz, TREF, 1.0, beta) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("beta", [TENSION_TRUST, 0.8])
def test_slack_nodes_are_free_and_the_tightest_node_decides(beta):
    y = np.zeros((3, 6))
    y[:, 3] = (5.0, 1000.0, 2000.0)  # N; the first is below t_min = 10 N (slack)
    dz = np.zeros(18)
    dz[3] = -5.0 / TREF           # slack node driven to zero: ignored
    dz[9] = -100.0 / TREF         # 1000 -> 900 N at lam = 1: within the trust region
    dz[15] = -4000.0 / TREF       # 2000 N falls to beta 2000 N at lam = (1 - beta) / 2
    lam = tension_trust(y, dz, TREF, 10.0, beta)
    assert lam == pytest.approx((1.0 - beta) / 2.0, rel=1e-12)
