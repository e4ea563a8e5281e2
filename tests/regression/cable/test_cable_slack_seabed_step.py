"""A chain lying slack on the seabed: the lumped step retried with alpha = 1 takes a step that
every other treatment fails.

The state is leg_1 of the bundled example ``three_leg_buoy_jonswap_current`` (120 m of 22 mm
chain, 41 points, 140 substeps, BDF2, dt 0.2 s, its JONSWAP sea, current and seabed), saved
from a coupled run at 446.8 s (tetherdyn 9398487, with a script wrapping
``coupling.kernel.run_block`` that saved the kernel's whole state before every step;
``data/three_leg_leg1_447s.npz``: the packed line, the Newmark history without the sea memo,
the shape and the end positions of the step to 447.0 s that the coupled loop asked for). About
30 links lie on the seabed at zero tension and exactly their unstretched length; the fairlead
moves 7.6 cm over the step.

At 9398487 every treatment of this step fails: the shooting (its start cannot be evaluated:
the collocation stage equations have no solution by the slack links), the tension trust region,
the alpha = 1 retry, the lumped-mass step at BDF2 (its projected Newton stalls, the line search
cut to nothing at merit 0.13, the largest residual 0.4 at the fairlead link) and the
quasi-static restart. The coupled run there recorded ``line_non_finite`` and reset the leg's
velocities, and the fairlead tension jumped from 3.5 kN to 5.9 kN and then to 0.4 kN. The lumped
step retried with alpha = 1 (``tetherdyn.cable.step.line_step``) converges in 116 iterations.
This test fails on 9398487, which has no such retry (status 4, non-finite).

This is a robustness regression, not a physics comparison: its reference is the lumped step's
own convergence criterion (scaled residual below the thesis's 1e-3), the prescribed end
positions, and a factor-2 bound on the fairlead tension's change over one step. With the retry,
the coupled run's fairlead tension goes 2.9, 3.5, 4.2, 5.1, 6.5 kN over 446.6-447.4 s.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tetherdyn.cable.events import LUMPED
from tetherdyn.cable.rhs import H_SUP, N_RP, new_history
from tetherdyn.cable.shooting import make_work
from tetherdyn.cable.state import LineProps, LineState
from tetherdyn.cable.step import line_step
from tetherdyn.io.case import build_environment

DATA = Path(__file__).resolve().parent / "data" / "three_leg_leg1_447s.npz"


def test_slack_chain_on_the_seabed_step_is_taken_by_the_lumped_fallback(three_leg_case):
    d = np.load(DATA)
    # the saved properties predate the internal damping P_BA (appended, 0: none)
    saved = {k: d[k] for k in LineProps._fields}
    saved["rp"] = np.concatenate((saved["rp"], np.zeros(N_RP - saved["rp"].size)))
    props = LineProps(*(saved[k] for k in LineProps._fields))
    env = build_environment(three_leg_case).kernel
    hist = new_history(d["hist"].shape[0], memo=True)
    # the saved history predates the nodal contact's support column, H_SUP (zero here: the
    # line has the distributed contact) and the sea memo after it
    hist[:, :H_SUP] = d["hist"]
    ynode = d["ynode"].copy()
    state = LineState(hist, ynode, d["yprev"].copy(), np.zeros((props.seg.size, 6)))
    t_before = float(np.linalg.norm(ynode[-1, 3:6]))
    status, _, res = line_step(props, env, state, make_work(props), float(d["t_new"]),
                               float(d["dt"]), float(d["alpha"]), 0, d["val0"], 0, d["val1"],
                               float(d["tol"]), int(d["max_iter"]))
    assert status == LUMPED
    assert res <= float(d["tol"])
    assert np.all(np.isfinite(ynode)) and np.all(np.isfinite(hist[:, :9]))
    # the end positions are the ones asked for (position conditions at both ends)
    np.testing.assert_allclose(ynode[0, :3], d["val0"], atol=1e-9)
    np.testing.assert_allclose(ynode[-1, :3], d["val1"], atol=1e-9)
    # the fairlead tension stays of the order of the step before (3.5 kN; the failed handling
    # left 5.9 kN and then 0.4 kN): a factor of 2 either way, the fairlead moves 7.6 cm in 0.2 s
    t_after = float(np.linalg.norm(ynode[-1, 3:6]))
    assert 0.5 * t_before < t_after < 2.0 * t_before, (t_before, t_after)
