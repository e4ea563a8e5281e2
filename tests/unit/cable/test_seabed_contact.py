"""The seabed foundation force of a moving line point (cable.rhs, Seabed).

Reference: the law stated in :class:`tetherdyn.cable.Seabed` and
:func:`tetherdyn.cable.rhs.damping_ramp`: normal force per unit length
max(k p - c rho(p) v_n, 0) with the smooth step rho = 3x^2 - 2x^3, x = min(p / p_d, 1),
p_d = w / k. The properties pinned here are the ones the ramp exists for: the force of a point
crossing the seabed plane is continuous (it tends to 0 with the penetration whatever the
velocity), its slope has no jump at either end of the ramp (a kink there stalled the shooting
Newton), and a point resting in the bed (p >= p_d) feels the plain Kelvin-Voigt force
k p - c v_n (MoorDyn's kBot / cBot).
"""

from __future__ import annotations

import numpy as np
import pytest

from tetherdyn.cable.pack import DAMPING_RAMP_FRACTION, line_arrays
from tetherdyn.cable.properties import ElasticLaw, LineType, Seabed
from tetherdyn.cable.rhs import H_P, H_Q, line_rhs, new_history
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
    hist = new_history(1)
    r = np.array([0.0, 0.0, -DEPTH - pen])
    v = np.array([0.0, 0.0, vz])
    hist[0, H_P:H_P + 3] = r - v * adt
    hist[0, H_Q:H_Q + 3] = v  # zero acceleration
    out = []
    for bed in (Seabed(K, C, contact="distributed"), None):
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


@pytest.mark.parametrize("x", [0.25, 0.5, 0.9])
def test_damping_follows_the_smooth_step_on_the_ramp(x):
    pd = _ramp_depth()
    pen, vz = x * pd, -1.0
    expected = K * pen - C * (3 * x**2 - 2 * x**3) * vz
    assert _bed_force_z(pen, vz) == pytest.approx(expected, rel=1e-9, abs=1e-7)


@pytest.mark.parametrize("vz", [-0.5, 0.05])
def test_force_slope_is_continuous_at_both_ends_of_the_ramp(vz):
    # one-sided difference quotients over 1e-4 p_d on either side of p = 0 (the force is 0
    # above the bed) and of p = p_d; the linear ramp had slope jumps of C |vz| / p_d there,
    # 2.6 MN/m/m at vz = -0.5, against the ones allowed here (the smooth step's curvature
    # over the difference step: 6 C |vz| / p_d^2 * 1e-4 p_d, i.e. about 1e-3 C |vz| / p_d)
    pd = _ramp_depth()
    d = 1e-4 * pd
    allowed = 1e-3 * C * abs(vz) / pd + 1e-3 * K
    slope_in = (_bed_force_z(d, vz) - _bed_force_z(1e-12 * pd, vz)) / d
    assert abs(slope_in - K) < allowed, (slope_in, K)
    below = (_bed_force_z(pd, vz) - _bed_force_z(pd - d, vz)) / d
    beyond = (_bed_force_z(pd + d, vz) - _bed_force_z(pd, vz)) / d
    assert abs(below - beyond) < allowed, (below, beyond)
    assert beyond == pytest.approx(K, rel=1e-4)


@pytest.mark.parametrize("share", [-1.0, 0.0, 0.7])
def test_nodal_force_jacobian_is_the_derivative_of_the_force(share):
    # The nodal contact's jump uses seabed_force and its total position derivative (through
    # the Newmark velocity v = (r - P) / tau); reference: central differences of the force.
    from tetherdyn.cable.rhs import seabed_force
    from tetherdyn.cable.rhs_jacobian import seabed_force_jacobian

    lt = LineType(diameter=0.1, mass_per_length=60.0, cdn=0.0, cdt=0.0, can=0.0,
                  law=ElasticLaw(1e8))
    rp = line_arrays(lt, 100.0, RHO, G, DEPTH, Seabed(K, C, friction=0.6,
                                                       friction_velocity=0.3, slope=0.05), 0.0)[0]
    tau = 0.1
    bed_z = -DEPTH + np.tan(0.05) * 3.0  # the sloped seabed near x = 3 m
    for r in (np.array([3.1, 1.05, bed_z - 0.01]), np.array([2.9, 0.98, bed_z - 0.21])):
        p_pred = r - np.array([0.03, -0.02, 0.002])  # sliding, rising at 0.02 m/s
        v = (r - p_pred) / tau
        jac = np.array(seabed_force_jacobian(rp, True, tau, r[0], r[2], *v, share)[3])
        jac = jac.reshape(3, 3)
        fd = np.zeros((3, 3))
        h = 1e-7
        for c in range(3):
            rr = [r.copy(), r.copy()]
            rr[0][c] += h
            rr[1][c] -= h
            fp, fm = (np.array(seabed_force(rp, q[0], q[2], *((q - p_pred) / tau), share))
                      for q in rr)
            fd[:, c] = (fp - fm) / (2 * h)
        assert np.array(seabed_force(rp, r[0], r[2], *v, share))[2] > 0.0  # in contact
        # central differences of a smooth force: truncation ~h^2, round-off ~1e-16 F / h
        np.testing.assert_allclose(jac, fd, rtol=1e-5, atol=1e-4 * np.abs(fd).max())


def test_nodal_contact_with_friction_is_refused_by_name():
    # the nodal contact's per-step states are frictionless springs: a friction coefficient
    # must not be dropped silently
    from tetherdyn.errors import InputError

    with pytest.raises(InputError, match="seabed.friction"):
        Seabed(K, C, friction=0.5, contact="nodal")
    assert Seabed(K, C, friction=0.5).contact == "distributed"
