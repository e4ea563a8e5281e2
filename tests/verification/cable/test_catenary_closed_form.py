"""Verification of the closed-form elastic catenary solver (tetherdyn.cable.catenary).

References: validation-refs.md section 1 (Irvine 1981 worked examples, the FAST v6.10b
force-displacement table for an OC3-Hywind line, MoorPy's regression cases, the OC4-DeepCwind
line) and hand-derived closed forms for the degenerate cases (vertical, slack, flat lines).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tetherdyn.cable.catenary import catenary_shape, catenary_shape_3d, solve_catenary
from tetherdyn.errors import InputError

# --------------------------------------------------------------------------------------------
# Irvine worked examples A, A', B, B' (validation-refs.md section 1, values solved to 1e-9 m)
# --------------------------------------------------------------------------------------------

# The table prints forces to 1e-3 N on ~1e5 N, i.e. 9-10 significant digits; a closed-form
# solver must reproduce them to the rounding of the table: 1e-3 N absolute (the last digit).
FORCE_ATOL_TABLE = 1e-3


def test_example_a_free_hanging() -> None:
    sol = solve_catenary(250.0, 1000.0, 5e8, 200.0, 100.0, seabed=False)
    assert sol.converged and sol.regime == "suspended"
    assert sol.horizontal_tension == pytest.approx(109_067.470, abs=FORCE_ATOL_TABLE)
    assert sol.vertical_tension_fairlead == pytest.approx(194_009.161, abs=FORCE_ATOL_TABLE)
    assert sol.vertical_tension_anchor == pytest.approx(-55_990.839, abs=FORCE_ATOL_TABLE)
    assert sol.fairlead_tension == pytest.approx(222_565.198, abs=FORCE_ATOL_TABLE)
    assert sol.anchor_tension == pytest.approx(122_599.702, abs=FORCE_ATOL_TABLE)
    # With seabed=True the same geometry must give the same answer: this line never touches down
    # (V_A < 0 means it leaves the anchor downward, which a seabed at the anchor would forbid,
    # so the seabed model must take over) -> check it is NOT the suspended answer.
    sol_bed = solve_catenary(250.0, 1000.0, 5e8, 200.0, 100.0, seabed=True)
    assert sol_bed.regime == "seabed"
    assert sol_bed.touchdown_length > 0.0


def test_example_a_profile() -> None:
    sol = solve_catenary(250.0, 1000.0, 5e8, 200.0, 100.0, seabed=False)
    ref = np.array(
        [
            (0.0, 0.0, 0.0, 122_599.70),
            (50.0, 47.807_411, -13.370_924, 109_231.88),
            (100.0, 96.700_938, -4.989_170, 117_611.73),
            (150.0, 138.922_955, 21.397_094, 143_991.09),
            (200.0, 172.799_698, 58.067_704, 180_649.80),
            (250.0, 200.0, 100.0, 222_565.20),
        ]
    )
    x, z, t = catenary_shape(sol, ref[:, 0])
    # positions are printed to 1e-6 m, tensions to 0.01 N: compare to the printed rounding
    np.testing.assert_allclose(x, ref[:, 1], rtol=0, atol=1e-6)
    np.testing.assert_allclose(z, ref[:, 2], rtol=0, atol=1e-6)
    np.testing.assert_allclose(t, ref[:, 3], rtol=0, atol=0.01)


def test_example_a_prime_inextensible() -> None:
    # EA = 1e15 in the table; EA = inf takes the exact inextensible limit. The difference
    # (H L / EA ~ 3e-8 m of span) moves H by far less than the table's 1e-3 N.
    for ea in (1e15, math.inf):
        sol = solve_catenary(250.0, 1000.0, ea, 200.0, 100.0, seabed=False)
        assert sol.horizontal_tension == pytest.approx(109_236.516, abs=FORCE_ATOL_TABLE)
        assert sol.vertical_tension_fairlead == pytest.approx(194_086.028, abs=FORCE_ATOL_TABLE)


def test_example_b_touchdown_no_friction() -> None:
    sol = solve_catenary(250.0, 1000.0, 5e8, 220.0, 50.0, cb=0.0)
    assert sol.converged and sol.regime == "seabed"
    # the table prints 1e-4 N here: half-unit rounding 5e-5 N, use 1e-4 N
    assert sol.horizontal_tension == pytest.approx(16_955.5207, abs=1e-4)
    assert sol.vertical_tension_fairlead == pytest.approx(64_768.7450, abs=1e-4)
    assert sol.fairlead_tension == pytest.approx(66_951.3257, abs=1e-4)
    assert sol.touchdown_length == pytest.approx(185.231_255, abs=1e-6)  # printed to 1e-6 m
    # no friction: anchor tension equals H and the anchor carries no vertical load
    assert sol.anchor_tension == pytest.approx(sol.horizontal_tension, rel=1e-14)
    assert sol.vertical_tension_anchor == 0.0


def test_example_b_profile() -> None:
    sol = solve_catenary(250.0, 1000.0, 5e8, 220.0, 50.0)
    lb = sol.touchdown_length
    # the printed points are at s = L_B + k (L - L_B)/4, k = 1, 2, 3 (201.423, 217.616, 233.808)
    s = np.array([0.0, lb, *(lb + k * (250.0 - lb) / 4.0 for k in (1, 2, 3)), 250.0])
    x, z, t = catenary_shape(sol, s)
    # touchdown point at x = L_B (1 + H/EA) = 185.237 536 (printed to 1e-6 m)
    assert x[1] == pytest.approx(185.237_536, abs=1e-6)
    assert z[0] == 0.0 and z[1] == 0.0
    np.testing.assert_allclose(x[2:5], [199.636_355, 209.020_920, 215.332_672], atol=1e-6)
    np.testing.assert_allclose(z[2:5], [6.489_924, 19.600_107, 34.497_512], atol=1e-6)
    # tensions printed to 0.01 N
    np.testing.assert_allclose(t[2:5], [23_445.18, 36_554.58, 51_450.67], atol=0.01)
    # the end of the shape is the fairlead (closed-form identity, printed inputs exact)
    assert (x[-1], z[-1]) == pytest.approx((220.0, 50.0), abs=1e-9)


def test_example_b_prime_friction() -> None:
    sol = solve_catenary(250.0, 1000.0, 5e8, 220.0, 50.0, cb=0.5)
    assert sol.converged
    assert sol.horizontal_tension == pytest.approx(16_966.7891, abs=1e-4)  # printed to 1e-4 N
    assert sol.vertical_tension_fairlead == pytest.approx(64_777.4415, abs=1e-4)
    assert sol.touchdown_length == pytest.approx(185.222_559, abs=1e-6)
    # C_B w L_B = 92 611 N > H: friction takes up all of H before the anchor
    assert sol.anchor_tension == 0.0
    x, z, t = catenary_shape(sol, [0.0, sol.touchdown_length, 250.0])
    assert t[0] == 0.0
    assert t[1] == pytest.approx(sol.horizontal_tension, rel=1e-14)
    assert (x[-1], z[-1]) == pytest.approx((220.0, 50.0), abs=1e-9)


# --------------------------------------------------------------------------------------------
# FAST v6.10b force-displacement table, OC3-Hywind line (published program output)
# --------------------------------------------------------------------------------------------

OC3 = {"length": 902.2, "w": 698.094, "ea": 384_243_000.0, "z_f": 250.0}


@pytest.mark.parametrize(
    ("x_f", "t_f_kn", "h_kn", "suspended_m"),
    [
        (800.0, 353.5, 179.1, 436.6),
        (848.5, 906.6, 732.4, 765.3),
        (849.0, 919.9, 745.8, 771.5),
        (858.0, 1225.3, 1051.3, 901.6),
        (870.0, 2449.0, 2250.6, 902.2),
    ],
)
def test_fast_oc3_force_displacement(x_f, t_f_kn, h_kn, suspended_m) -> None:
    sol = solve_catenary(OC3["length"], OC3["w"], OC3["ea"], x_f, OC3["z_f"])
    assert sol.converged
    # The table has one decimal (0.1 kN, 0.1 m): allow half a unit plus 0.01 -> 0.06
    assert sol.fairlead_tension / 1e3 == pytest.approx(t_f_kn, abs=0.06)
    assert sol.horizontal_tension / 1e3 == pytest.approx(h_kn, abs=0.06)
    assert OC3["length"] - sol.touchdown_length == pytest.approx(suspended_m, abs=0.06)
    if sol.regime == "seabed":
        # the table's anchor tension equals H while touching down (no friction)
        assert sol.anchor_tension == pytest.approx(sol.horizontal_tension, rel=1e-14)


def test_oc3_at_rest_and_linear_stiffness() -> None:
    x_f = 853.87 - 5.2
    sol = solve_catenary(OC3["length"], OC3["w"], OC3["ea"], x_f, OC3["z_f"])
    # validation-refs [own, independent fsolve] values printed to 0.1 N and 1e-3 m
    assert sol.horizontal_tension == pytest.approx(736_938.3, abs=0.1)
    assert sol.vertical_tension_fairlead == pytest.approx(535_727.5, abs=0.1)
    assert sol.fairlead_tension == pytest.approx(911_088.4, abs=0.1)
    assert sol.touchdown_length == pytest.approx(134.786, abs=1e-3)
    # three lines carry 1 607 kN vertically (Jonkman 2010 pretension, printed to 1 kN)
    assert 3 * sol.vertical_tension_fairlead / 1e3 == pytest.approx(1607.0, abs=0.5)
    # linearized 3-line stiffness by central differences (step 1 cm: truncation ~ (1e-2)^2
    # times the curvature, far below 1 N/m). Jonkman (2010) gives K11 = 41 180 N/m and
    # K33 = 11 940 N/m to 4 significant digits: compare to 5e-4 relative (refs: 41 181, 11 942).
    d = 0.01
    hp = solve_catenary(OC3["length"], OC3["w"], OC3["ea"], x_f + d, OC3["z_f"])
    hm = solve_catenary(OC3["length"], OC3["w"], OC3["ea"], x_f - d, OC3["z_f"])
    k_inline = (hp.horizontal_tension - hm.horizontal_tension) / (2 * d)
    assert k_inline == pytest.approx(26_585.8, abs=1.0)  # refs print 0.1 N/m; FD error < 1 N/m
    k11 = 1.5 * (k_inline + sol.horizontal_tension / x_f)  # 3 lines at 120 deg
    assert k11 == pytest.approx(41_180.0, rel=5e-4)
    vp = solve_catenary(OC3["length"], OC3["w"], OC3["ea"], x_f, OC3["z_f"] + d)
    vm = solve_catenary(OC3["length"], OC3["w"], OC3["ea"], x_f, OC3["z_f"] - d)
    k33 = 3 * (vp.vertical_tension_fairlead - vm.vertical_tension_fairlead) / (2 * d)
    assert k33 == pytest.approx(11_940.0, rel=5e-4)


# --------------------------------------------------------------------------------------------
# MoorPy regression cases (NREL/MoorPy tests/test_catenary.py, MoorPy tolerance 1e-6)
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("x_f", "z_f", "length", "ea", "w", "cb", "seabed", "h_ref", "v_ref", "lb_ref"),
    [
        (400, 200, 500, 7.51e12, 800, 0.0, True, 96_643.428, 237_751.755, 202.81031),
        (400, 200, 500, 7.51e12, 800, 0.1, True, 96_643.429, 237_751.756, 202.81031),
        (400, 200, 500, 7.51e12, 200, 0.0, False, 43_694.581, 77_634.401, 0.0),
        (89.9, 59.2, 130, 7.51e8, 881.05, 0.0, False, 31_373.229, 87_886.159, 0.0),
    ],
)
def test_moorpy_regression_cases(x_f, z_f, length, ea, w, cb, seabed, h_ref, v_ref, lb_ref):
    sol = solve_catenary(length, w, ea, x_f, z_f, cb=cb, seabed=seabed)
    # MoorPy converges to an absolute 1e-6 m span error, which leaves ~5e-7 relative in H:
    # its printed values are only good to 1e-6 relative (the refs' suggested tolerance).
    assert sol.horizontal_tension == pytest.approx(h_ref, rel=1e-6)
    assert sol.vertical_tension_fairlead == pytest.approx(v_ref, rel=1e-6)
    assert sol.touchdown_length == pytest.approx(lb_ref, abs=1e-4)  # L_B printed to 1e-5 m
    if cb > 0:
        # refs: anchor H = 80 418.60 (printed to 0.01 N; MoorPy's 5e-7 rel. error ~0.05 N)
        assert sol.anchor_tension == pytest.approx(80_418.60, abs=0.1)


def test_oc4_deepcwind_line() -> None:
    g, rho, d, m = 9.80665, 1025.0, 0.0766, 113.35
    w = (m - rho * math.pi / 4 * d * d) * g
    assert w == pytest.approx(1065.2613, abs=1e-4)  # refs print 1e-4 N/m
    sol = solve_catenary(835.35, w, 7.536e8, -40.868 + 837.6, 200.0 - 14.0)
    # refs [own, independent fsolve] printed to 0.1 N, 1 N and 1e-3 m
    assert sol.horizontal_tension == pytest.approx(907_498.8, abs=0.1)
    assert sol.vertical_tension_fairlead == pytest.approx(631_106.7, abs=0.1)
    assert sol.fairlead_tension == pytest.approx(1_105_373.0, abs=1.0)
    assert sol.touchdown_length == pytest.approx(242.907, abs=1e-3)


# --------------------------------------------------------------------------------------------
# Hand-derived closed forms and the equations themselves
# --------------------------------------------------------------------------------------------


def _irvine_residual(sol) -> tuple[float, float]:
    """Irvine's span/rise equations evaluated here, independently of the solver's kernel."""
    h, v, w, L, ea, cb = (
        sol.horizontal_tension,
        sol.vertical_tension_fairlead,
        sol.weight,
        sol.length,
        sol.ea,
        sol.cb,
    )
    if sol.regime == "suspended":
        va = v - w * L
        x = h / w * (math.asinh(v / h) - math.asinh(va / h)) + h * L / ea
        z = (
            h / w * (math.sqrt(1 + (v / h) ** 2) - math.sqrt(1 + (va / h) ** 2))
            + (v * L - w * L * L / 2) / ea
        )
    else:
        lb = L - v / w
        x = lb + h / w * math.asinh(v / h) + h * L / ea
        if cb > 0:
            a = lb - h / (cb * w)
            x += cb * w / (2 * ea) * (-lb * lb + a * max(a, 0.0))
        z = h / w * (math.sqrt(1 + (v / h) ** 2) - 1) + v * v / (2 * ea * w)
    return x - sol.x_f, z - sol.z_f


@pytest.mark.parametrize(
    ("length", "w", "ea", "x_f", "z_f", "cb", "seabed"),
    [
        (500.0, 100.0, 1e9, 300.0, 400.0, 0.0, True),  # taut: |AF| = 500 m = L, stretch only
        (500.0, 100.0, 1e9, 300.1, 400.0, 0.0, True),  # beyond the unstretched length
        (1000.0, 50.0, 1e9, 5.0, 999.0, 0.0, True),  # nearly vertical, touching down
        (1000.0, 50.0, 1e9, 1e-3, 1000.1, 0.0, True),  # nearly vertical, taut
        (250.0, 1000.0, 5e8, 249.5, 1.0, 0.3, True),  # almost all on the seabed, friction
        (250.0, 10.0, 1e6, 150.0, 100.0, 0.0, False),  # soft synthetic line, stretched
        (250.0, 100.0, 1e9, 100.0, -50.0, 0.0, False),  # fairlead below the anchor
        (200.0, 5.0, 2e8, 120.0, 160.01, 0.0, True),  # light stiff taut synthetic line
    ],
)
def test_hard_geometries_satisfy_irvine(length, w, ea, x_f, z_f, cb, seabed) -> None:
    sol = solve_catenary(length, w, ea, x_f, z_f, cb=cb, seabed=seabed)
    assert sol.converged
    rx, rz = _irvine_residual(sol)
    # double precision on spans of ~1e3 m with asinh(V/H) terms: 1e-8 m is ~1e5 ulps of margin
    assert abs(rx) < 1e-8 and abs(rz) < 1e-8
    if sol.regime == "seabed":
        assert 0.0 <= sol.touchdown_length <= length
    x, z, _ = catenary_shape(sol, [length])
    assert (x[0], z[0]) == pytest.approx((x_f, z_f), abs=1e-8)


def test_symmetric_span_carries_half_weight() -> None:
    # ends at equal height, free hanging: by symmetry V_F = -V_A = w L / 2 exactly
    sol = solve_catenary(300.0, 500.0, 1e8, 200.0, 0.0, seabed=False)
    assert sol.vertical_tension_fairlead == pytest.approx(0.5 * 500.0 * 300.0, rel=1e-12)
    assert sol.vertical_tension_anchor == pytest.approx(-0.5 * 500.0 * 300.0, rel=1e-12)
    _, z, _ = catenary_shape(sol, [0.0, 150.0, 300.0])
    assert z[1] < 0.0 and z[2] == pytest.approx(0.0, abs=1e-9)


def test_vertical_taut_line() -> None:
    # x_F = 0, z_F > L (1 + ...): T(s) = V_A + w s, z_F = L + (V_A L + w L^2/2)/EA
    L, w, ea, z_f = 100.0, 200.0, 1e7, 101.0
    sol = solve_catenary(L, w, ea, 0.0, z_f)
    v_a = (z_f - L) * ea / L - w * L / 2
    assert sol.horizontal_tension == 0.0 and sol.regime == "vertical"
    # bisection to 1e-12 of w L: 1e-8 relative is ample and far below any physical use
    assert sol.vertical_tension_fairlead == pytest.approx(v_a + w * L, rel=1e-8)
    x, z, t = catenary_shape(sol, [0.0, 50.0, 100.0])
    np.testing.assert_allclose(t, [v_a, v_a + 50 * w, v_a + 100 * w], rtol=1e-8)
    np.testing.assert_allclose(x, 0.0, atol=0.0)
    assert z[-1] == pytest.approx(z_f, abs=1e-8)


def test_slack_line_hangs_vertically() -> None:
    # span shorter than L - l_s: H = 0, l_s from z_F = l_s + w l_s^2 / (2 EA)
    L, w, ea, z_f = 250.0, 1000.0, 5e8, 100.0
    sol = solve_catenary(L, w, ea, 10.0, z_f)
    l_s = (math.sqrt(1 + 2 * w * z_f / ea) - 1) * ea / w
    assert sol.regime == "slack" and sol.horizontal_tension == 0.0
    assert sol.vertical_tension_fairlead == pytest.approx(w * l_s, rel=1e-12)
    assert sol.touchdown_length == pytest.approx(L - l_s, rel=1e-12)


@pytest.mark.parametrize("cb", [0.0, 0.3])
def test_flat_stretched_line(cb) -> None:
    # z_F = 0, x_F > L: all on the seabed with V_F = 0; with friction the tension rises
    # linearly from the anchor: x_F = L + (1/EA) int_0^L max(H - C_B w (L - s), 0) ds
    L, w, ea, x_f = 250.0, 100.0, 1e9, 260.0
    sol = solve_catenary(L, w, ea, x_f, 0.0, cb=cb)
    h_ref = ea * (x_f - L) / L + 0.5 * cb * w * L
    assert sol.horizontal_tension == pytest.approx(h_ref, rel=1e-12)
    assert sol.vertical_tension_fairlead == 0.0
    assert sol.anchor_tension == pytest.approx(h_ref - cb * w * L, rel=1e-12)


def test_continuity_across_touchdown_regimes() -> None:
    # the touchdown branch and the suspended branch meet at V_F = w L: sweeping x_F across the
    # boundary must give a continuous H (within the tiny span step's effect, dH/dx * dx)
    L, w, ea, z_f = 250.0, 1000.0, 5e8, 100.0
    c = z_f - w * L * L / (2 * ea)
    h_star = w * (L * L - c * c) / (2 * c)  # H at which the line touches down at the anchor
    x_star = h_star / w * math.asinh(w * L / h_star) + h_star * L / ea
    lo = solve_catenary(L, w, ea, x_star - 1e-7, z_f)
    hi = solve_catenary(L, w, ea, x_star + 1e-7, z_f)
    assert lo.regime == "seabed" and hi.regime == "suspended"
    assert lo.horizontal_tension == pytest.approx(h_star, rel=1e-6)
    assert hi.horizontal_tension == pytest.approx(h_star, rel=1e-6)


def test_shape_3d_places_the_line_in_its_plane() -> None:
    sol = solve_catenary(250.0, 1000.0, 5e8, 220.0, 50.0)
    anchor = np.array([10.0, -5.0, -80.0])
    direction = np.array([math.cos(0.7), math.sin(0.7), 0.0])
    fairlead = anchor + 220.0 * direction + np.array([0.0, 0.0, 50.0])
    s = np.linspace(0.0, 250.0, 11)
    pos, tvec = catenary_shape_3d(sol, s, anchor, fairlead)
    np.testing.assert_allclose(pos[0], anchor, atol=1e-12)
    np.testing.assert_allclose(pos[-1], fairlead, atol=1e-9)
    _, _, t = catenary_shape(sol, s)
    np.testing.assert_allclose(np.linalg.norm(tvec, axis=1), t, rtol=1e-12)
    # fairlead tension vector = (H along the line's direction, V_F up)
    np.testing.assert_allclose(
        tvec[-1],
        sol.horizontal_tension * direction + [0, 0, sol.vertical_tension_fairlead],
        rtol=1e-12,
    )


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"length": -1.0}, "length"),
        ({"length": 0.0}, "length"),
        ({"w": 0.0}, "w"),
        ({"ea": -5.0}, "ea"),
        ({"x_f": -1.0}, "x_f"),
        ({"z_f": -1.0}, "z_f"),
        ({"cb": -0.1}, "cb"),
        ({"x_f": math.nan}, "x_f"),
        ({"ea": math.inf, "x_f": 240.0, "z_f": 80.0}, "x_f, z_f"),
    ],
)
def test_input_errors(kwargs, field) -> None:
    args = {"length": 250.0, "w": 1000.0, "ea": 5e8, "x_f": 200.0, "z_f": 50.0}
    args.update(kwargs)
    with pytest.raises(InputError) as err:
        solve_catenary(**args)
    assert err.value.field == field
    sol = solve_catenary(250.0, 1000.0, 5e8, 200.0, 50.0)
    with pytest.raises(InputError):
        catenary_shape(sol, [251.0])


@pytest.mark.parametrize(
    ("args", "h_ref", "v_ref"),
    [
        ((250.0, 1000.0, 5e8, 200.0, 100.0, 0.0, False), 109_067.470, 194_009.161),  # example A
        ((250.0, 1000.0, 5e8, 220.0, 50.0, 0.5, True), 16_966.7891, 64_777.4415),  # example B'
    ],
)
def test_bisection_fallback_reaches_the_worked_examples(args, h_ref, v_ref) -> None:
    # max_iter=1 makes the first Newton pass fail, so the nested-bisection fallback must bring
    # the answer (iterations >= 1000 flags it); same table rounding as above
    length, w, ea, x_f, z_f, cb, seabed = args
    sol = solve_catenary(length, w, ea, x_f, z_f, cb=cb, seabed=seabed, max_iter=1)
    assert sol.converged and sol.iterations >= 1000
    assert sol.horizontal_tension == pytest.approx(h_ref, abs=1e-3)
    assert sol.vertical_tension_fairlead == pytest.approx(v_ref, abs=1e-3)
