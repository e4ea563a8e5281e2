"""Statics of the direct-integration solver vs Irvine's elastic catenary (published numbers).

References: validation-refs.md section 1 -- worked examples A, A', B (with profiles) and the
MoorPy regression cases (NREL/MoorPy tests/test_catenary.py, program output, MoorPy tol 1e-6).
"""

from __future__ import annotations

import numpy as np
import pytest

from tetherdyn.cable import ElasticLaw, FixedEnd, LineType, Seabed, solve_line_statics
from tetherdyn.waves.field import empty_env


def _line(w: float, ea: float) -> LineType:
    return LineType(0.1, w / 9.81, 0.0, 0.0, 0.0, law=ElasticLaw(ea), weight_per_length=w)


def _fairlead_forces(st):
    """(H, V_F) magnitudes: the line pulls the fairlead (terminal end) with -T(L)."""
    f = st.end_force_end
    return -f[0], -f[2]


ENV = empty_env(1000.0, 1025.0, 9.81)


@pytest.mark.parametrize(
    ("length", "w", "ea", "x_f", "z_f", "h_ref", "v_ref", "rtol"),
    [
        # case A (validation-refs 1), strongly sagging free-hanging line; printed to 1e-3 N, so
        # the reference itself is good to ~5e-9; 1e-6 is the brief's default-resolution target
        (250.0, 1000.0, 5e8, 200.0, 100.0, 109067.470, 194009.161, 1e-6),
        # case A' (inextensible limit EA = 1e15), printed to 1e-3 N
        (250.0, 1000.0, 1e15, 200.0, 100.0, 109236.516, 194086.028, 1e-6),
        # MoorPy free-hanging cases (program output); MoorPy's own tolerance is 1e-6, and our
        # notes show MoorPy itself 2e-7 to 5e-7 off the exact closed form, hence 2e-6
        (500.0, 200.0, 7.51e12, 400.0, 200.0, 43694.581, 77634.401, 2e-6),
        # near-taut line: L = 130 m for a chord of 107.7 m
        (130.0, 881.05, 7.51e8, 89.9, 59.2, 31373.229, 87886.159, 2e-6),
    ],
)
def test_suspended_line_matches_irvine(length, w, ea, x_f, z_f, h_ref, v_ref, rtol):
    st = solve_line_statics(
        _line(w, ea), length, ENV, FixedEnd([0.0, 0.0, -500.0]), FixedEnd([x_f, 0.0, -500.0 + z_f])
    )
    assert st.converged
    h, v = _fairlead_forces(st)
    assert h == pytest.approx(h_ref, rel=rtol)
    assert v == pytest.approx(v_ref, rel=rtol)


def test_profile_of_case_a():
    # validation-refs 1: profile of case A (s, x, z, T) at s = 50 ... 250, printed to 1e-6 m
    st = solve_line_statics(
        _line(1000.0, 5e8), 250.0, ENV, FixedEnd([0.0, 0.0, -500.0]), FixedEnd([200.0, 0.0, -400.0])
    )
    ref = np.array(
        [
            (0, 0, 0, 122599.70),
            (50, 47.807411, -13.370924, 109231.88),
            (100, 96.700938, -4.989170, 117611.73),
            (150, 138.922955, 21.397094, 143991.09),
            (200, 172.799698, 58.067704, 180649.80),
            (250, 200, 100, 222565.20),
        ]
    )
    idx = [int(round(s / 6.25)) for s in ref[:, 0]]
    np.testing.assert_allclose(st.s[idx], ref[:, 0])
    # positions to 1e-6 L (4th-order collocation at 41 points gives ~1e-8 relative)
    np.testing.assert_allclose(st.position[idx, 0], ref[:, 1], atol=250e-6)
    np.testing.assert_allclose(st.position[idx, 2] + 500.0, ref[:, 2], atol=250e-6)
    # tensions printed to 0.01 N
    np.testing.assert_allclose(st.tension[idx], ref[:, 3], atol=0.02)


def test_resolution_order_is_four():
    # observed order of the collocation in s (Gauss-Legendre, superconvergent order 4 at the
    # nodes) on case A: errors against the printed H at 11, 21 points
    errs = []
    for n in (11, 21):
        st = solve_line_statics(
            _line(1000.0, 5e8),
            250.0,
            ENV,
            FixedEnd([0.0, 0.0, -500.0]),
            FixedEnd([200.0, 0.0, -400.0]),
            n_points=n,
        )
        errs.append(abs(_fairlead_forces(st)[0] / 109067.470 - 1.0))
    order = np.log2(errs[0] / errs[1])
    # 4 +- 0.5: the printed reference (5e-9) is far below both errors (2.7e-6, 1.6e-7)
    assert 3.5 < order < 4.5


def test_convergence_from_poor_guess_and_single_shooting():
    ref = 109067.470
    for kw in ({"guess": "straight"}, {"n_segments": 1}, {"guess": "straight", "n_segments": 1}):
        st = solve_line_statics(
            _line(1000.0, 5e8),
            250.0,
            ENV,
            FixedEnd([0.0, 0.0, -500.0]),
            FixedEnd([200.0, 0.0, -400.0]),
            **kw,
        )
        assert st.converged
        assert _fairlead_forces(st)[0] == pytest.approx(ref, rel=1e-6)  # as case A


def test_reversed_line_gives_same_statics():
    lt = _line(1000.0, 5e8)
    a, b = FixedEnd([0.0, 0.0, -500.0]), FixedEnd([200.0, 0.0, -400.0])
    fwd = solve_line_statics(lt, 250.0, ENV, a, b)
    rev = solve_line_statics(lt, 250.0, ENV, b, a)
    # same physics: the force on the fairlead is the end force of one and the start force of the
    # other; 1e-6: both are 1e-8 from Irvine (case A above)
    np.testing.assert_allclose(rev.end_force_start, fwd.end_force_end, rtol=1e-6)
    np.testing.assert_allclose(rev.position[::-1], fwd.position, atol=250e-6)


@pytest.mark.parametrize("contact", ["nodal", "distributed"])
@pytest.mark.parametrize("reverse", [False, True])
def test_touchdown_case_b(reverse, contact):
    # validation-refs 1, case B: anchor on the seabed, L_B = 185.231255 m, H = 16955.5207 N,
    # V_F = 64768.7450 N (rigid, frictionless seabed)
    k = 1e6  # foundation stiffness [N/m/m]: sinks w/k = 1 mm
    env = empty_env(50.0, 1025.0, 9.81)
    anchor, fair = FixedEnd([0.0, 0.0, -50.0]), FixedEnd([220.0, 0.0, 0.0])
    start, end = (fair, anchor) if reverse else (anchor, fair)
    st = solve_line_statics(_line(1000.0, 5e8), 250.0, env, start, end,
                            seabed=Seabed(k, contact=contact))
    assert st.converged
    f = st.end_force_start if reverse else st.end_force_end
    h, v = abs(f[0]), abs(f[2])
    # the elastic foundation replaces the rigid seabed: the lift-off point sits ~sqrt(H/k) =
    # 0.13 m past Irvine's vertex (a string on a Winkler foundation), which moves V_F and H by
    # ~w sqrt(H/k) / V_F ~ 2e-3 at most; measured 3.5e-5 and 1.4e-5
    assert h == pytest.approx(16955.5207, rel=2e-4)
    assert v == pytest.approx(64768.7450, rel=2e-4)
    td = 250.0 - st.touchdown_s if reverse else st.touchdown_s
    assert td == pytest.approx(185.231255, abs=2.0 * np.sqrt(16955.5 / k))
    # the laid part carries H (no friction in statics)
    t_anchor = st.tension[-1] if reverse else st.tension[0]
    assert t_anchor == pytest.approx(16955.5207, rel=2e-4)


def test_taut_line_anchored_on_the_seabed_is_irvine_without_contact():
    # A taut line whose anchor sits on the seabed but pulls off it (vertical anchor tension
    # 30.7 kN against the line's submerged weight w L = 11.2 kN): the seabed carries nothing, so
    # the statics is Irvine's suspended elastic catenary (cable.catenary, itself pinned to the
    # published cases above in test_catenary_closed_form.py), to 1e-6 as the suspended cases;
    # and the layout gives it no foundation substeps (pack.interval_stats counts a node as in
    # contact only where the line rests or may come to rest: one substep per interval, 41 nodes).
    from tetherdyn.cable.catenary import solve_catenary

    w, ea, length, x_f, z_f = 84.0, 1e8, 133.0, 94.0, 94.0
    ref = solve_catenary(length, w, ea, x_f, z_f, seabed=False)
    assert ref.vertical_tension_anchor > w * length
    st = solve_line_statics(_line(w, ea), length, empty_env(100.0, 1025.0, 9.81),
                            FixedEnd([0.0, 0.0, -100.0]), FixedEnd([x_f, 0.0, -100.0 + z_f]),
                            seabed=Seabed(stiffness=3.6e5, damping=0.0))
    assert st.converged
    h, v = _fairlead_forces(st)
    assert h == pytest.approx(ref.horizontal_tension, rel=1e-6)
    assert v == pytest.approx(ref.vertical_tension_fairlead, rel=1e-6)
    assert st.node_s.size == st.s.size == 41


def test_touchdown_case_b_nodal_contact_converges_under_refinement():
    # case B with the default contact model (nodal, the grounded line supported between its
    # nodes, the touchdown's intervals refined): the error falls with the node spacing towards
    # the foundation's own shift of the lift-off point (about 4.5e-5, the distributed model's);
    # measured 6.9e-5, 5.3e-5, 4.8e-5, 4.6e-5 of H at 41, 81, 161, 321 points
    env = empty_env(50.0, 1025.0, 9.81)
    errors = []
    for n in (41, 81, 161, 321):
        st = solve_line_statics(_line(1000.0, 5e8), 250.0, env, FixedEnd([0.0, 0.0, -50.0]),
                                FixedEnd([220.0, 0.0, 0.0]), n_points=n,
                                seabed=Seabed(1e6, contact="nodal"))
        assert st.converged
        errors.append(abs(abs(st.end_force_end[0]) / 16955.5207 - 1.0))
    # every refinement lowers the error (a refinement that raises it is a defect)
    assert all(b < a for a, b in zip(errors, errors[1:], strict=False)), errors
    # the finest within 1e-4 of Irvine's H (4.6e-5 measured; without the touchdown's
    # refinement 1.8e-2 at 41 points)
    assert errors[-1] < 1e-4, errors
