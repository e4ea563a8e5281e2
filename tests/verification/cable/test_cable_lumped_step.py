"""The lumped-mass fallback step (``tetherdyn.cable.lumped``) against closed forms.

The fallback takes a time step that the shooting Newton cannot (a slack line: the tangent
T / |T| of the direct method is undefined at T = 0) as a chain of tension-only links on the same
substep nodes, with the same loads, time scheme and history. References: each strain law's own
closed form (every link slack or at the length its tension gives); a hanging chain with a clump
weight (tension linear in s, top tension = clump + w L) staying at rest; a slack line in vacuum
falling freely (z = z0 - g t^2 / 2, T = 0). And a robustness case: a chain driven slack at its
touchdown takes every step.
"""

from __future__ import annotations

import numpy as np
import pytest

from tetherdyn.cable.ends import FixedEnd, ForceEnd
from tetherdyn.cable.lumped import lumped_step
from tetherdyn.cable.properties import ElasticLaw, LineType, PolynomialLaw, TableLaw
from tetherdyn.cable.results import LineStatics
from tetherdyn.cable.rhs import set_predictors
from tetherdyn.cable.shooting import commit_row
from tetherdyn.cable.simulate import prepare_line
from tetherdyn.cable.step import step_constants
from tetherdyn.waves.field import empty_env

G = 9.81


_TABLE = (np.array([0.0, 0.01, 0.05, 0.1]), np.array([0.0, 1.0e4, 8.0e4, 2.0e5]))
LAWS = {
    "elastic": (ElasticLaw(2.0e6), lambda e: 2.0e6 * e),
    "cubic": (PolynomialLaw((1.0e6, 5.0e6, 2.0e7), 0.1),
              lambda e: 1.0e6 * e + 5.0e6 * e**2 + 2.0e7 * e**3),
    "table": (TableLaw(*_TABLE), lambda e: np.interp(e, *_TABLE)),
}


@pytest.mark.parametrize("name", sorted(LAWS))
def test_every_link_is_slack_or_obeys_the_strain_law(name):
    # a vertical 10 m line in vacuum holding a 100 N clump, its top pushed down 0.3 m in one
    # 0.1 s step: the clump falls less than that (under g, from rest), so the upper links
    # must go slack while the lower ones still carry the clump. Each link of the converged step
    # must be either slack (T = 0, length <= h) or at the length its tension gives by the law's
    # own closed form (T = EA e; c1 e + c2 e^2 + c3 e^3; the table's interpolation).
    law, tension_of = LAWS[name]
    lt = LineType(0.02, 1.0, 0.0, 0.0, 0.0, law=law)
    env = empty_env(100.0, 0.0, G)
    clump = np.array([0.0, 0.0, -100.0])
    prep = prepare_line(lt, 10.0, env, ForceEnd(clump), FixedEnd([0.0, 0.0, -1.0]), 0.1, 21,
                        0.5, None, None, None, None, "bdf2")
    adt, gam = step_constants(1, 0.1, 0.5)
    set_predictors(prep.state.hist, adt, gam, 1)
    ok, its, res = lumped_step(prep.props, env, prep.state, prep.work, 0.1, adt, gam, 1, clump,
                               0, np.array([0.0, 0.0, -1.3]), 1e-10)
    assert ok
    r, tl = prep.work.lumped.pos, prep.work.lumped.link_tension
    h = np.diff(prep.props.sub_s)
    strain = np.linalg.norm(np.diff(r, axis=0), axis=1) / h - 1.0
    slack = tl <= 1e-8 * 198.1
    assert slack.any() and (~slack).any(), (strain, tl)
    # slack links: shorter than h (to 1e-12 of the strain: round-off)
    assert np.all(strain[slack] <= 1e-12)
    # taut links: the law's tension at their strain, to 1e-6 N (the solve's 1e-10 scaled
    # residual is 2e-8 N of tension; the table's kinks are not crossed at these strains)
    np.testing.assert_allclose(tension_of(strain[~slack]), tl[~slack], rtol=0.0, atol=1e-6)


def test_hanging_chain_with_a_clump_weight_stays_at_rest():
    # in vacuum a vertical chain (1 kg/m, 10 m) holding a 100 N clump: T(s) = 100 + w s, so the
    # top tension is 100 + w L = 198.1 N; from that static state the lumped step must keep the
    # line at rest (its links are exact for a linear tension profile).
    lt = LineType(0.02, 1.0, 0.0, 0.0, 0.0, law=ElasticLaw(1.0e6))
    env = empty_env(100.0, 0.0, G)
    clump = ForceEnd([0.0, 0.0, -100.0])
    prep = prepare_line(lt, 10.0, env, clump, FixedEnd([0.0, 0.0, -1.0]), 0.1, 21, 0.5,
                        None, None, None, None, "bdf2")
    hist, ynode = prep.state.hist, prep.state.ynode
    z_static = ynode[:, 2].copy()
    adt, gam = step_constants(1, 0.1, 0.5)
    set_predictors(hist, adt, gam, 1)
    ok, its, res = lumped_step(prep.props, env, prep.state, prep.work, 0.1, adt, gam, 1,
                               np.array([0.0, 0.0, -100.0]), 0, np.array([0.0, 0.0, -1.0]),
                               1e-10)
    assert ok
    w = 1.0 * G
    # tensions: top = clump + w L, bottom = clump (tolerance 1e-6 relative: the solve's 1e-10
    # scaled residual and round-off)
    assert np.linalg.norm(ynode[-1, 3:6]) == pytest.approx(100.0 + w * 10.0, rel=1e-6)
    assert np.linalg.norm(ynode[0, 3:6]) == pytest.approx(100.0, rel=1e-6)
    # at rest: no node moved by more than 1e-9 m (the static stretch is 1e-4 m)
    assert np.max(np.abs(ynode[:, 2] - z_static)) < 1e-9


def test_slack_line_in_vacuum_falls_freely():
    # a straight horizontal line at its natural length (T = 0) with both ends free, in vacuum:
    # it must fall rigidly, unstretched and without tension, every node with acceleration -g, and
    # follow z0 - g t^2 / 2. The lumped step is driven directly here: through simulate_line the
    # direct method's shooting "converges" on such a slack line with spurious tensions of up to
    # 300 N (it has no tangent at T = 0), which is why a slack line needs the fallback.
    lt = LineType(0.02, 1.0, 0.0, 0.0, 0.0, law=ElasticLaw(1.0e6))
    env = empty_env(100.0, 0.0, G)
    s = np.linspace(0.0, 10.0, 11)
    init = LineStatics(s=s, position=np.column_stack((s, 0 * s, -5.0 + 0 * s)),
                       tension_vector=np.zeros((11, 3)), tension=np.zeros(11),
                       touchdown_s=float("nan"), end_force_start=np.zeros(3),
                       end_force_end=np.zeros(3), iterations=0, residual=0.0, converged=True)
    dt = 0.05
    free = np.zeros(3)
    prep = prepare_line(lt, 10.0, env, FixedEnd([0.0, 0.0, -5.0]), FixedEnd([10.0, 0.0, -5.0]),
                        dt, 11, 0.5, None, init, None, None, "bdf2")
    hist, ynode = prep.state.hist, prep.state.ynode
    ns = ynode.shape[0] - 1
    # the state at rest, straight (the direct method's own initialization crumples a T = 0 line
    # within each segment, as its tangent has no direction there)
    sub_s = prep.props.sub_s
    for k in range(ns + 1):
        ynode[k] = (sub_s[k], 0.0, -5.0, 0.0, 0.0, 0.0)
        commit_row(hist, 2 * ns + k, sub_s[k], 0.0, -5.0, 1.0, 0.0, 2)
    for k in range(ns):
        for i, c in enumerate((0.5 - np.sqrt(3.0) / 6.0, 0.5 + np.sqrt(3.0) / 6.0)):
            x = sub_s[k] + c * (sub_s[k + 1] - sub_s[k])
            commit_row(hist, 2 * k + i, x, 0.0, -5.0, 1.0, 0.0, 2)
    prep.state.yprev[:, :] = ynode
    x0 = ynode[:, 0].copy()
    adt, gam = step_constants(1, dt, 0.5)
    for n in range(1, 21):
        t = n * dt
        set_predictors(hist, adt, gam, 1)
        ok, its, res = lumped_step(prep.props, env, prep.state, prep.work, t, adt, gam, 1, free,
                                   1, free, 1e-8)
        assert ok, t
        # the weight is the only load: every node's acceleration is -g (to the solve's 1e-8
        # scaled residual), the line falls rigidly (1e-9 m vertically) without tension (1e-6 N);
        # along the line 1e-7 m: a slack link's length is held by no force (T = 0 for any
        # shorter length), only by inertia, so the Newton's round-off shortens the line
        # (measured 1.6e-8 m after 20 steps)
        np.testing.assert_allclose(hist[2 * ns:, 8], -G, rtol=0.0, atol=1e-6)
        assert np.ptp(ynode[:, 2]) < 1e-9
        assert np.max(np.abs(ynode[:, 0] - x0)) < 1e-7
        assert np.max(np.abs(ynode[:, 3:6])) < 1e-6
    # the fall against the closed form g t^2 / 2: BDF2 started from a history at rest switches
    # the acceleration on at t = 0 and lags the continuous fall (measured 4.678 m against
    # 4.905 m at t = 1 s, dt = 0.05 s), by less than one step: between g (t - dt)^2 / 2 and
    # g t^2 / 2
    fall = -5.0 - ynode[0, 2]
    assert 0.5 * G * (1.0 - dt) ** 2 < fall < 0.5 * G * 1.0**2, fall


def test_chain_driven_slack_at_its_touchdown_takes_every_step():
    # the bundled three-leg example's chain (120 m, 9.63 kg/m, EA 41.3 MN, 50 m deep, on an
    # elastic seabed with damping and friction), its fairlead heaving 2.2 m at 4 s (3.5 m/s at
    # most, faster than the chain sinks): the touchdown goes slack in the troughs. (At 2 m the
    # least tension is marginal: 89 N against the 98 N slack threshold without the chord across
    # time steps (cable.step), 197 N with it, so the path through the lumped steps decides it.
    # At 2.2 m both go slack twice.) Slack must be
    # reported, and every step taken: by the shooting, or by the lumped step through slack --
    # no quasi-static restart, no failed or non-finite step -- with finite output. (A faster
    # drop, 2.5 m at 4 s, slams the chain onto the seabed at 3-4 m/s: docs/theory/cable.md
    # section 9 has its measured lumped steps and retries; not pinned by a test.)
    from tetherdyn.cable import LineRunOptions, Seabed, SinusoidalMotion, simulate_line

    chain = LineType(0.0396, 9.63, 1.33, 0.64, 1.0, 0.5, law=ElasticLaw(4.13e7))
    bed = Seabed(stiffness=1.0e4, damping=1.0e3, friction=0.5, friction_velocity=0.01)
    drive = SinusoidalMotion(center=(1.2, 0.0, -0.6), amplitude=(0.0, 0.0, 2.2), period=4.0)
    run = simulate_line(chain, 120.0, empty_env(50.0, 0.0, G), FixedEnd([100.0, 0.0, -50.0]), drive,
                        dt=0.2, duration=20.0, seabed=bed,
                        options=LineRunOptions(n_points=41, alpha=0.5, scheme="bdf2"))
    kinds = [e.kind for e in run.events]
    assert "slack_start" in kinds and "lumped_step" in kinds
    failed = [(e.kind, e.time) for e in run.events
              if e.kind in ("no_convergence", "non_finite", "quasi_static_restart")]
    assert not failed
    t = run.tension_end_magnitude
    assert np.all(np.isfinite(t)) and np.all(np.isfinite(run.shape_position))
