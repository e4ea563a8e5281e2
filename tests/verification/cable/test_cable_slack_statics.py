"""Slack-line statics (horizontal tension H -> 0) of the direct-integration solver.

References (not our code): the closed form of a vertically hanging line, T(s) = w (length below
s) with the elastic stretch dz/ds = 1 + T/EA; the vertical line sinking into a Winkler foundation
(below); Irvine's elastic catenary in its H = 0 limits (validation-refs.md section 1; our
:mod:`tetherdyn.cable.catenary` implements those limits in closed form and is itself checked
against published numbers in test_catenary_closed_form.py); MoorPy side by side where installed.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tetherdyn.cable import ElasticLaw, FixedEnd, ForceEnd, LineType, Seabed, solve_line_statics
from tetherdyn.waves.field import empty_env

W = 500.0  # submerged weight [N/m]
EA = 1e8  # axial stiffness [N]
ENV = empty_env(100.0, 1025.0, 9.81)


def _line() -> LineType:
    return LineType(0.1, W / 9.81, 0.0, 0.0, 0.0, law=ElasticLaw(EA), weight_per_length=W)


def _hanging_length(rise: float) -> float:
    """Unstretched length l of a vertical line hanging over ``rise`` [m]: l + w l^2/(2 EA) = z."""
    a = W / (2.0 * EA)
    return 2.0 * rise / (1.0 + math.sqrt(1.0 + 4.0 * a * rise))


@pytest.mark.parametrize("top_first", [True, False])
def test_free_hanging_line_tension_and_shape(top_first):
    # top fixed, bottom end free (zero force): T(s) = w (L - s) from the top down, exactly
    length, top = 50.0, np.array([0.0, 0.0, -10.0])
    free = ForceEnd([0.0, 0.0, 0.0])
    a, b = (FixedEnd(top), free) if top_first else (free, FixedEnd(top))
    st = solve_line_statics(_line(), length, ENV, a, b, n_points=21)
    assert st.converged
    below = (length - st.s) if top_first else st.s  # unstretched length below each point
    t_ref = W * below
    # linear T(s) and quadratic z(s) are integrated exactly by the 4th-order collocation, so
    # only round-off and the Newton tolerance (1e-10 scaled on w L) remain
    np.testing.assert_allclose(st.tension, t_ref, atol=1e-8 * W * length)
    # the stretched length from the top down to the point: int_below^L (1 + w u / EA) du
    z_ref = top[2] - (length - below) - W * (length**2 - below**2) / (2.0 * EA)
    np.testing.assert_allclose(st.position[:, 2], z_ref, atol=1e-9 * length)
    np.testing.assert_allclose(st.position[:, :2], 0.0, atol=1e-9 * length)


@pytest.mark.parametrize(("x_f", "n_points"), [(0.0, 21), (0.0, 81), (20.0, 21)])
def test_line_hanging_onto_the_seabed_with_a_heap(x_f, n_points):
    # anchor on the seabed (z = -100), fairlead 60 m above (directly above, or 20 m aside);
    # L = 100 m, so about 40 m lie piled on the seabed and H ~ 0 (Irvine's "slack" limit)
    k = 1e4  # foundation stiffness [N/m/m]: the pile sinks w/k = 5 cm
    length, z_f = 100.0, 60.0
    st = solve_line_statics(_line(), length, ENV, FixedEnd([0.0, 0.0, -100.0]),
                            FixedEnd([x_f, 0.0, -100.0 + z_f]), n_points=n_points,
                            seabed=Seabed(k, contact="distributed"))
    assert st.converged
    h_f, v_f = -st.end_force_end[0], -st.end_force_end[2]
    # Closed form: the hanging part carries its own weight down to the seabed surface; below it
    # the line sinks into the Winkler foundation until k p = w, which adds int_0^{w/k} (w - k p)
    # dp = w^2/(2k) = 12.5 N. The slack floor of the tangent (T_f = 1e-4 w L = 5 N, rhs.py)
    # regularizes the pile and its junctions, so the tolerance is 2 T_f (measured 2.7-3.6 N).
    t_f = 1e-4 * W * length
    v_ref = W * _hanging_length(z_f) + W * W / (2.0 * k)
    assert v_f == pytest.approx(v_ref, abs=2.0 * t_f)
    # the horizontal force is at most the floor tension (the pile cannot carry more)
    assert abs(h_f) <= t_f
    # touchdown: where the line reaches the seabed, at L - l from the fairlead (+- the sinking
    # length w/k and one output interval, the touchdown locator's resolution)
    assert st.touchdown_s == pytest.approx(length - _hanging_length(z_f),
                                           abs=W / k + length / (n_points - 1))


@pytest.mark.peer
def test_slack_vertical_line_vs_moorpy():
    moorpy = pytest.importorskip("moorpy.Catenary")
    k = 1e4
    length, z_f = 100.0, 60.0
    st = solve_line_statics(_line(), length, ENV, FixedEnd([0.0, 0.0, -100.0]),
                            FixedEnd([0.0, 0.0, -100.0 + z_f]), n_points=41,
                            seabed=Seabed(k, contact="distributed"))
    assert st.converged
    fah, fav, fbh, fbv, _ = moorpy.catenary(0.0, z_f, length, EA, W, CB=0.0, Tol=1e-10,
                                            MaxIter=200)
    # MoorPy has a rigid seabed: ours is deeper by the foundation's w^2/(2k) = 12.5 N (closed
    # form, test above), and regularized by the slack floor T_f = 5 N
    assert -st.end_force_end[2] == pytest.approx(abs(fbv) + W * W / (2.0 * k), abs=10.0)
    assert abs(st.end_force_end[0]) <= 5.0 and fbh == pytest.approx(0.0, abs=1e-9)


def test_folded_line_between_two_points_on_a_vertical():
    # no seabed, ends on one vertical 20 m apart, L = 50 m: the line hangs down from both ends
    # and folds at its lowest point (H = 0, Irvine's "vertical" limit). Without stretch the
    # legs are (50 + 20)/2 = 35 m and 15 m, so the top carries w 35 m, the bottom end w 15 m.
    length = 50.0
    st = solve_line_statics(_line(), length, ENV, FixedEnd([0.0, 0.0, -60.0]),
                            FixedEnd([0.0, 0.0, -40.0]), n_points=81)
    assert st.converged
    # legs with stretch: l1 - l2 and the stretch of each leg (closed form to O(w L / EA)^2)
    l1, l2 = 35.0, 15.0
    for _ in range(5):  # fixed point on l1 + s(l1) - (l2 + s(l2)) = 20, l1 + l2 = 50
        d = l1 + W * l1**2 / (2 * EA) - l2 - W * l2**2 / (2 * EA) - 20.0
        l1, l2 = l1 - d / 2, l2 + d / 2
    top, bottom = -st.end_force_end[2], st.end_force_start[2]
    # at the fold the tangent dr/ds = T/|T| jumps from down to up (T passes through zero), so
    # the collocation is only first order there: measured top-end error 1.5 / 0.74 / 0.36 % and
    # bottom-end 3.5 / 1.7 / 0.84 % at 21 / 41 / 81 points; 0.5 % of the top tension (the same
    # absolute error bound, scaled, for the bottom end)
    assert top == pytest.approx(W * l1, rel=5e-3)
    assert -bottom == pytest.approx(W * l2, rel=5e-3 * l1 / l2)
    # both legs together carry the whole weight (statics, exact up to the floor)
    assert top - bottom == pytest.approx(W * length, rel=1e-8)


@pytest.mark.slow
def test_stiff_seabed_catenary():
    # validation-refs 1, case B with a stiff foundation k = 1e8 N/m/m (sinks w/k = 10 um, less
    # than the default finite-difference step 1e-7 L = 25 um: Newton stalls unless statics.py
    # bounds that step by the penetration). 6 143 substep nodes, 48 Newton iterations: 34-88 s
    # measured on the loaded shared 2-core machine
    k = 1e8
    env = empty_env(50.0, 1025.0, 9.81)
    lt = LineType(0.1, 1000.0 / 9.81, 0.0, 0.0, 0.0, law=ElasticLaw(5e8), weight_per_length=1e3)
    st = solve_line_statics(lt, 250.0, env, FixedEnd([0.0, 0.0, -50.0]),
                            FixedEnd([220.0, 0.0, 0.0]), seabed=Seabed(k, contact="distributed"))
    assert st.converged
    # elastic vs rigid seabed: lift-off moves by ~sqrt(H/k) = 0.013 m, changing H and V_F by
    # ~w sqrt(H/k)/V_F ~ 2e-4 at most (as case B in test_cable_statics_irvine.py)
    assert -st.end_force_end[0] == pytest.approx(16955.5207, rel=2e-4)
    assert -st.end_force_end[2] == pytest.approx(64768.7450, rel=2e-4)
    # touchdown located to the foundation's boundary layer plus the locator's resolution (it
    # interpolates the clearance linearly between substep nodes 0.03 m apart)
    assert st.touchdown_s == pytest.approx(185.231255, abs=2.0 * math.sqrt(16955.5 / k) + 0.05)
