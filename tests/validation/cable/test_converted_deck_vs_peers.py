"""Statics of converted MoorDyn decks side by side with MoorPy and MoorDyn's initial state.

The deck ``tests/data/moordyn/chain_catenary_v2.dat`` (a 250 m chain in 100 m of water from an
anchor on the seabed to a fairlead 220 m away and 50 m up, about 185 m of it on the seabed;
40 segments) is read three ways from the same file:

* tetherdyn: :func:`tetherdyn.io.moordyn_case.deck_to_case` converts it (as
  :func:`tetherdyn.io.case.load_case` does), :func:`tetherdyn.cli.statics.solve_statics` (what
  ``tetherdyn statics`` runs) solves it by direct integration on an elastic seabed of
  stiffness kBot d = 2.7e5 N/m^2, in the cable equations (``seabed.contact: distributed``,
  set here: the continuum model whose rigid limit MoorPy solves; the nodal contact lets the
  grounded chain sag between nodes, an error of first order in the node spacing);
* MoorPy: ``moorpy.System(file=deck)``, ``solveEquilibrium`` (the elastic catenary on a rigid
  seabed);
* MoorDyn-C: ``moordyn.Create(deck)`` and ``moordyn.Init`` with the fairlead where the deck has
  it: its initial state is a lumped-mass line of 40 segments relaxed to rest.

A v1 deck (``rm3_legs_v1.txt``), which neither peer reads, is converted by tetherdyn and
written back as v2 (:func:`tetherdyn.io.moordyn_writer.case_to_deck`), which MoorPy then solves.

A free body (``float_three_legs_v2.dat``: a 4.19 m^3, 2000 kg float on three taut ropes) becomes
tetherdyn's buoy, a sphere of its volume (:mod:`tetherdyn.io.moordyn_body`); the equilibrium of
buoy and legs (:func:`tetherdyn.statics.equilibrium.solve_equilibrium`, the coupled run's
initial state) is compared with MoorDyn's body run from rest, averaged once it oscillates about
its equilibrium (its initial-condition solver does not converge for this deck).
"""

from __future__ import annotations

import contextlib
import io
import shutil
from pathlib import Path

import numpy as np
import pytest

from tetherdyn.cli.statics import solve_statics
from tetherdyn.io.case import validate_case
from tetherdyn.io.moordyn_case import deck_to_case
from tetherdyn.io.moordyn_deck import read_deck
from tetherdyn.io.moordyn_writer import case_to_deck
from tetherdyn.model.system import compile_system
from tetherdyn.statics.equilibrium import solve_equilibrium

pytestmark = pytest.mark.peer

DATA = Path(__file__).resolve().parents[2] / "data" / "moordyn"
FAIRLEAD = [0.0, 0.0, -50.0]


def _case(path: Path) -> object:
    """The converted case of the deck ``path``, its seabed contact distributed."""
    data = deck_to_case(read_deck(path), base_dir=path.parent).data
    data["environment"]["seabed"]["contact"] = "distributed"
    return validate_case(data, base_dir=path.parent, source=str(path))


@pytest.fixture(scope="module")
def deck(tmp_path_factory) -> Path:
    """A copy of the deck in a folder of its own (MoorDyn may write files beside it)."""
    folder = tmp_path_factory.mktemp("deck")
    return Path(shutil.copy(DATA / "chain_catenary_v2.dat", folder))


@pytest.fixture(scope="module")
def tetherdyn_force(deck) -> np.ndarray:
    """Force of the line on the fairlead from tetherdyn's statics of the converted deck [N]."""
    (result,) = solve_statics(_case(deck))
    assert result.statics.converged
    return np.asarray(result.statics.end_force_end)


def _moorpy(path: Path) -> object:
    moorpy = pytest.importorskip("moorpy")
    with contextlib.redirect_stdout(io.StringIO()):  # MoorPy prints as it reads
        ms = moorpy.System(file=str(path))
        ms.initialize()
        ms.solveEquilibrium()
    return ms


def test_fairlead_force_vs_moorpy(deck, tetherdyn_force):
    ms = _moorpy(deck)
    ref = np.asarray(ms.pointList[1].getForces())  # the coupled fairlead, held in place
    assert np.linalg.norm(ref) == pytest.approx(ms.lineList[0].TB, rel=1e-9)
    # Same elastic catenary; tetherdyn's seabed is an elastic foundation (the chain rests
    # w/k = 3.7 mm deep and its touchdown is softened) where MoorPy's is rigid. Measured: H
    # 2.2e-4 and |T| 0.9e-4 apart (16959.6 vs 16955.9 N, 66959.0 vs 66952.9 N); 1e-3 leaves
    # a margin of 4.
    assert np.linalg.norm(tetherdyn_force) == pytest.approx(np.linalg.norm(ref), rel=1e-3)
    assert tetherdyn_force[0] == pytest.approx(ref[0], rel=1e-3)
    assert tetherdyn_force[2] == pytest.approx(ref[2], rel=1e-3)
    assert abs(tetherdyn_force[1]) < 1e-9 * abs(ref[0])


def test_fairlead_force_vs_moordyn_initial_state(deck, tetherdyn_force):
    moordyn = pytest.importorskip("moordyn")
    from tests._peers.cable_peers import _quiet

    with _quiet():
        system = moordyn.Create(str(deck))
        assert moordyn.Init(system, FAIRLEAD, [0.0, 0.0, 0.0]) == 0
        ref = np.asarray(moordyn.GetPointForce(moordyn.GetPoint(system, 2)))
        moordyn.Close(system)
    # MoorDyn's initial state is a lumped-mass line of 40 segments: its touchdown falls
    # between nodes 6.25 m apart. Against MoorPy's continuous catenary the deck's MoorDyn
    # fairlead tension is -1.2 %, +0.32 % and -0.003 % off with 20, 40 and 80 segments (H:
    # -2.7 %, +0.75 %, -0.02 %), with its initial-condition threshold at 1e-5 (the deck's
    # threshIC; relaxed to 9e-5 m/s^2). Measured here: tension 0.31 %, H 0.72 % above
    # tetherdyn. 1 % on the tension and the vertical force, 1.5 % on H.
    assert np.linalg.norm(tetherdyn_force) == pytest.approx(np.linalg.norm(ref), rel=0.01)
    assert tetherdyn_force[2] == pytest.approx(ref[2], rel=0.01)
    assert tetherdyn_force[0] == pytest.approx(ref[0], rel=0.015)


def test_v1_deck_converted_and_written_as_v2_vs_moorpy(tmp_path):
    case = _case(DATA / "rm3_legs_v1.txt")
    out = case_to_deck(case)
    written = tmp_path / "rm3_legs_v2.dat"
    written.write_text(out.text())
    ms = _moorpy(written)
    results = solve_statics(case)
    assert len(results) == len(ms.lineList) == 2
    for r, line in zip(results, ms.lineList, strict=True):
        assert r.statics.converged
        # the float's lines end at fixed points here (tetherdyn's lines do not join), and so
        # in the written deck: the same two catenaries. Line 1 (240 m, touchdown at its
        # anchor) has NumSegs 15, so tetherdyn solves it on 16 points: measured 0.37 % above
        # MoorPy's H (0.03 % with 41 points, 0.014 % with 101); line 2 (hanging, 40 m) 2e-5.
        assert r.statics.tension[-1] == pytest.approx(line.TB, rel=5e-3)
        assert abs(r.statics.end_force_end[0]) == pytest.approx(abs(line.fB[0]), rel=5e-3)


def test_free_body_float_equilibrium_vs_moordyn(tmp_path):
    moordyn = pytest.importorskip("moordyn")
    from tests._peers.cable_peers import _quiet

    deck = Path(shutil.copy(DATA / "float_three_legs_v2.dat", tmp_path))
    case = _case(deck)
    eq = solve_equilibrium(compile_system(case))
    assert eq.converged
    centre_z = eq.position[2] - (-0.2)  # the body's reference point is 0.2 m above G
    with _quiet():
        system = moordyn.Create(str(deck))
        assert moordyn.Init(system, [], []) == 0
        body = moordyn.GetBody(system, 1)
        lines = [moordyn.GetLine(system, i) for i in (1, 2, 3)]
        n = moordyn.GetLineN(lines[0])
        t, dt, tension, z = 0.0, 0.1, [], []
        for _ in range(600):  # 60 s from rest; the float oscillates +-0.5 % about its rest
            moordyn.Step(system, [], [], t, dt)
            t += dt
            if t > 30.0:
                tension.append([np.linalg.norm(moordyn.GetLineNodeForce(ln, n)) for ln in lines])
                z.append(moordyn.GetBodyPos(body)[2])
        moordyn.Close(system)
    # Same buoyancy (rho g V, V submerged), weight and G; the legs are 20 segments in MoorDyn
    # and continuous in tetherdyn. Measured: mean fairlead tension 9398.6 N (std 45 N over
    # 30-60 s) vs 9399.0 N, 4e-5 apart; the float's centre at z = -19.8499 m in both. 2e-3
    # covers the mean of a decaying +-0.5 % oscillation over 30 s; 1 mm the centre.
    assert eq.fairlead_tension == pytest.approx(np.mean(tension, axis=0), rel=2e-3)
    assert centre_z == pytest.approx(float(np.mean(z)), abs=1e-3)
