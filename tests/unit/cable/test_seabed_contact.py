"""The seabed foundation force of a moving line point (cable.rhs, Seabed).

Reference: the law stated in :class:`tetherdyn.cable.Seabed` and
:func:`tetherdyn.cable.rhs.damping_ramp`: normal force per unit length
max(k p - c rho(p) v_n, 0) with rho = min(p / p_d, 1), p_d = 0.5 w / k. The property pinned
here is the one the ramp exists for: the force of a point crossing the seabed plane is
continuous (it tends to 0 with the penetration whatever the velocity), and a point resting in
the bed (p >= p_d) feels the plain Kelvin-Voigt force k p - c v_n (MoorDyn's kBot / cBot).
"""

from __future__ import annotations

import numpy as np
import pytest

from tetherdyn.cable.pack import DAMPING_RAMP_FRACTION, line_arrays
from tetherdyn.cable.properties import ElasticLaw, LineType, Seabed
from tetherdyn.cable.rhs import H_P, H_Q, N_HIST, line_rhs
from tetherdyn.waves.environment import make_environment

RHO, G, DEPTH = 1025.0, 9.81, 50.0
K, C = 3e4, 3e3  # N/m/m, N s/m/m


def _bed_force_z(pen: float, vz: float) -> float:
    """Vertical seabed force per unit length [N/m] on a point pen [m] below the bed moving at
    vz [m/s]: line_rhs with the bed minus line_rhs without it (everything else equal)."""
    lt = LineType(diameter=0.1, mass_per_length=60.0, cdn=0.0, cdt=0.0, can=0.0,
                  law=ElasticLaw(1e8))
    env = make_environment(depth=DEPTH, rho=RHO, g=G).kernel
    adt = 0.1
    hist = np.zeros((1, N_HIST))
    r = np.array([0.0, 0.0, -DEPTH - pen])
    v = np.array([0.0, 0.0, vz])
    hist[0, H_P:H_P + 3] = r - v * adt
    hist[0, H_Q:H_Q + 3] = v  # zero acceleration
    out = []
    for bed in (Seabed(K, C), None):
        rp, ip, table = line_arrays(lt, 100.0, RHO, G, DEPTH, bed, 1e5)
        out.append(line_rhs(rp, ip, table, env, hist, 0, 1, adt, 1.0, 0.0, *r, 1e5, 0.0,
                            0.0)[5])
    return out[1] - out[0]  # dT/ds = ... - f_b: the bed force is the drop in dTz/ds


def _ramp_depth() -> float:
    w = 60.0 * G - RHO * G * np.pi * 0.1**2 / 4
    return DAMPING_RAMP_FRACTION * w / K


@pytest.mark.parametrize("vz", [-2.0, -0.5, 0.5])
def test_force_vanishes_at_the_seabed_plane_for_any_velocity(vz):
    # without the ramp a point crossing the plane at -2 m/s would feel c |v| = 6000 N/m at once
    pd = _ramp_depth()
    for pen in (1e-9, 1e-7, 1e-5):
        f = _bed_force_z(pen, vz)
        bound = K * pen + C * abs(vz) * pen / pd  # the law's value, and >= 0 clip
        assert 0.0 <= f <= bound * (1 + 1e-6) + 1e-9, (pen, f, bound)


def test_plain_kelvin_voigt_force_beyond_the_ramp():
    pd = _ramp_depth()
    for pen, vz in ((pd, -0.3), (3 * pd, -0.3), (10 * pd, 0.01), (2 * pd, 0.0)):
        expected = max(K * pen - C * vz, 0.0)
        # round-off of the difference of two dT/ds values of ~600 N/m
        assert _bed_force_z(pen, vz) == pytest.approx(expected, rel=1e-9, abs=1e-7)


def test_damping_grows_linearly_on_the_ramp():
    pd = _ramp_depth()
    pen, vz = 0.25 * pd, -1.0
    expected = K * pen - C * 0.25 * vz
    assert _bed_force_z(pen, vz) == pytest.approx(expected, rel=1e-9, abs=1e-7)
