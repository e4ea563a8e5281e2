"""Line statics side by side with MoorPy (NREL's quasi-static catenary, an independent program).

MoorPy's ``moorpy.Catenary.catenary`` solves the same elastic-catenary closed form (Irvine 1981;
Jonkman 2007) as :mod:`tetherdyn.cable.catenary` with its own Newton solver and start guess, so
the two must agree to their convergence tolerances. The direct-integration statics
(:func:`tetherdyn.cable.solve_line_statics`: RK4 in s, multiple shooting) solves the same
physics differently; it is compared with MoorPy on the same lines. A stiff elastic seabed stands
in for MoorPy's rigid one.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("moorpy")

from tests._peers.cable_peers import moorpy_catenary

from tetherdyn.cable import ElasticLaw, FixedEnd, LineType, Seabed, solve_line_statics
from tetherdyn.cable.catenary import solve_catenary
from tetherdyn.waves.field import empty_env

pytestmark = pytest.mark.peer

W_CHAIN = (77.7 - 1025.0 * math.pi / 4 * 0.09**2) * 9.81  # chain of MODEL.md section 1 [N/m]

# (length, w, EA, x_F, z_F, C_B, seabed)
CASES = {
    "chain-slack": (250.0, W_CHAIN, 3.84e8, 200.0, 45.0, 0.0, True),  # H = 0, piled
    "chain-near": (250.0, W_CHAIN, 3.84e8, 215.0, 45.0, 0.0, True),
    "chain-mid": (250.0, W_CHAIN, 3.84e8, 225.0, 45.0, 0.0, True),
    "chain-tight": (250.0, W_CHAIN, 3.84e8, 235.0, 45.0, 0.0, True),
    "chain-friction": (250.0, W_CHAIN, 3.84e8, 225.0, 45.0, 0.5, True),
    "oc3-hywind": (902.2, 698.094, 384_243_000.0, 848.67, 250.0, 0.0, True),
    "oc3-lifted": (902.2, 698.094, 384_243_000.0, 870.0, 250.0, 0.0, True),
    "free-hanging": (250.0, 1000.0, 5e8, 200.0, 100.0, 0.0, False),
    "free-deep-sag": (250.0, 1000.0, 5e8, 100.0, 30.0, 0.0, False),
    "taut-synthetic": (133.0, 82.48, 1e8, 95.0, 95.0, 0.0, False),
    "fairlead-below": (250.0, 100.0, 1e9, 100.0, -50.0, 0.0, False),
}


def _moorpy(case):
    length, w, ea, x_f, z_f, cb, seabed = case
    return moorpy_catenary(x_f, z_f, length, ea, w, cb=cb, seabed=seabed)


@pytest.mark.parametrize("name", list(CASES))
def test_closed_form_vs_moorpy(name) -> None:
    length, w, ea, x_f, z_f, cb, seabed = CASES[name]
    ref = _moorpy(CASES[name])
    sol = solve_catenary(length, w, ea, x_f, z_f, cb=cb, seabed=seabed)
    # Both solve the same equations to a span/rise residual of 1e-10 m (MoorPy Tol=1e-10) or
    # better; with end stiffnesses dT/dx ~ 1e3-1e6 N/m that leaves < 1e-4 N, i.e. < 1e-8
    # relative. 1e-7 relative leaves a margin for the conditioning of near-vertical cases.
    assert sol.horizontal_tension == pytest.approx(ref["H"], rel=1e-7)
    assert sol.vertical_tension_fairlead == pytest.approx(ref["V_F"], rel=1e-7)
    assert sol.anchor_tension == pytest.approx(ref["T_A"], rel=1e-7, abs=1e-6 * ref["H"])
    assert sol.touchdown_length == pytest.approx(ref["L_B"], abs=1e-6 * length)


# Direct integration: the frictionless cases (its statics has no seabed friction), except the
# slack one (H = 0: the line piles up on the seabed, its shape there is undetermined).
DI_CASES = [k for k, v in CASES.items() if v[5] == 0.0 and k != "chain-slack"]


def _di_end_forces(case, stiffness: float | None, contact: str = "distributed",
                   n_points: int = 41) -> np.ndarray:
    """(H, V_F, T_A) of the direct-integration statics; ``stiffness`` of the seabed or None,
    ``contact`` its model."""
    length, w, ea, x_f, z_f, _, seabed = case
    if seabed:
        depth = z_f + 5.0
        z_anchor = -depth
    else:
        depth = abs(z_f) + 1000.0
        z_anchor = -depth + 500.0
    env = empty_env(depth, 1025.0, 9.81)
    lt = LineType(0.1, 100.0, 1.2, 0.0, 1.0, law=ElasticLaw(ea), weight_per_length=w)
    bed = Seabed(stiffness=stiffness, contact=contact) if stiffness is not None else None
    st = solve_line_statics(lt, length, env, FixedEnd([0.0, 0.0, z_anchor]),
                            FixedEnd([x_f, 0.0, z_anchor + z_f]), n_points=n_points,
                            seabed=bed)
    assert st.converged
    f_end = st.end_force_end  # force on the fairlead, -T(L)
    return np.array([math.hypot(f_end[0], f_end[1]), -f_end[2],
                     float(np.linalg.norm(st.end_force_start))])


@pytest.mark.parametrize("name", DI_CASES)
def test_direct_integration_statics_vs_moorpy(name) -> None:
    case = CASES[name]
    ref = _moorpy(case)
    ref_v = np.array([ref["H"], ref["V_F"], ref["T_A"]])
    t_f = math.hypot(ref["H"], ref["V_F"])
    if case[6]:
        # MoorPy's seabed is rigid, tetherdyn's an elastic foundation: its penetration w/k
        # shifts the end forces by O(1/k) (measured: 1e-4 of T_F at k = 1e5 N/m^2, 1e-5 at
        # 1e6). A very stiff foundation is slow (many substeps), so extrapolate k -> inf from
        # k = 1e5 and 1e6 (Richardson, first order in 1/k).
        lo = _di_end_forces(case, 1e5)
        hi = _di_end_forces(case, 1e6)
        got = hi + (hi - lo) / 9.0
        # what remains is the O(h^2) error of RK4 across the touchdown kink with 40 intervals
        # and the O(1/k^2) rest of the extrapolation: a few 1e-6 of T_F; allow 1e-5 of T_F
        # (0.5-10 N here), far below engineering significance (1e-3)
        tol = 1e-5 * t_f
    else:
        got = _di_end_forces(case, None)
        # smooth suspended line: RK4 truncation O(h^4) with 40 intervals ~1e-10 measured;
        # Newton tolerance 1e-10: allow 1e-8 of T_F
        tol = 1e-8 * t_f
    np.testing.assert_allclose(got, ref_v, rtol=0.0, atol=tol)


SEABED_CASES = [k for k in DI_CASES if CASES[k][6]]


@pytest.mark.parametrize("name", SEABED_CASES)
def test_nodal_contact_statics_vs_moorpy(name) -> None:
    """The default contact model (nodal, with the support of the grounded line) on MoorDyn's
    default seabed stiffness for this chain, kBot d = 3e6 Pa/m x 0.1 m."""
    case = CASES[name]
    ref = _moorpy(case)
    ref_v = np.array([ref["H"], ref["V_F"], ref["T_A"]])
    t_f = math.hypot(ref["H"], ref["V_F"])
    got = _di_end_forces(case, 3e5, contact="nodal")
    # the nodal contact places the touchdown at a substep node (docs/theory/cable.md section
    # 13), in statics of an interval refined 16 times; what remains is that and the foundation's
    # penetration w/k: measured 4.6e-5 to 6.7e-5 of T_F on the chains. 2e-4 of T_F leaves
    # room and fails without the support of the grounded line (0.4-8.5 %) and, on chain-near
    # and chain-mid, without the touchdown's refinement (0.06-0.09 %; chain-tight 0.01 %)
    np.testing.assert_allclose(got, ref_v, rtol=0.0, atol=2e-4 * t_f)
