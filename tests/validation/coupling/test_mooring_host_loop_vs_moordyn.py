"""The coupling API driven by a host loop, side by side with MoorDyn's own Step on one deck.

One MoorDyn v2 deck (:func:`cable_peers.write_moordyn_input`: a fixed anchor, a Coupled
fairlead) is read by both programs: ``tetherdyn.Mooring.from_file(deck)`` and
``moordyn.Create(deck)``. A host loop moves the fairlead along the prescribed surge of
:mod:`cable_peers` and hands each program the force it asks for:

* MoorDyn, every ``TICK`` = 0.01 s: ``moordyn.Step(r(t), (r(t + TICK) - r(t)) / TICK, t,
  TICK)``: MoorDyn moves a coupled point linearly within a call, so its coupling step must be
  short (at 0.1 s the kinks of that piecewise-linear path jolt the stiff chain by 13 kN);
* tetherdyn, every ``DT`` = 0.05 s: ``m.step(r(t + DT), v, t, DT)``, r and v at the end of
  the step (its lines' implicit step needs no short coupling step).

Compared at every DT: the force of the line on the fairlead, MoorDyn's ``Fnet`` of its end node
less that node's inertia ``M a_F`` (the harness's convention, :mod:`cable_peers`), against
tetherdyn's ``-T(L)``. The issue's criterion: within 2 % of the peak force (the largest
difference of the force vectors over the run, over the largest force of MoorDyn's).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("moordyn")

from tests._peers.cable_peers import (
    _quiet,
    catenary_case,
    moordyn_stable_dt,
    taut_case,
    write_moordyn_input,
)

from tetherdyn import Mooring

pytestmark = pytest.mark.peer

TICK = 0.01  # MoorDyn's coupling step [s]
DT = 0.05  # tetherdyn's host step [s]
#: The issue's criterion: the force difference within 2 % of the peak force.
CRITERION = 0.02


def _host_loop(case, n_segments: int, duration: float, folder: Path):
    """Both programs on one deck of ``case`` with ``n_segments``; the fairlead forces of
    each at every DT, (n, 3) [N], and the Mooring."""
    import moordyn

    dtm = moordyn_stable_dt(case.line, n_segments, fraction=0.2, kbot=case.kbot,
                            cbot=case.cbot)
    deck = write_moordyn_input(folder / f"{case.name}.dat", case, n_segments, dtm,
                               scheme="RK4")
    m = Mooring.from_file(deck, dt=DT)
    assert m.points == ("point2",)  # the deck's Coupled point
    x = case.fairlead(0.0)
    with _quiet():
        system = moordyn.Create(str(deck))
        moordyn.Init(system, x.ravel().tolist(), [0.0, 0.0, 0.0])
    fairlead = moordyn.GetPoint(system, 2)
    mass = np.array(moordyn.GetPointM(fairlead)).reshape(3, 3)
    mine = [m.init(x)[0]]
    theirs = [np.array(moordyn.GetPointForce(fairlead))]
    every = round(DT / TICK)
    t_host = 0.0
    for k in range(round(duration / TICK)):
        t = k * TICK
        x_next = case.fairlead(t + TICK)
        f_md = moordyn.Step(system, x.ravel().tolist(), ((x_next - x) / TICK).ravel().tolist(),
                            t, TICK)
        x = x_next
        if (k + 1) % every == 0:
            v = (case.fairlead(t + TICK + 1e-4) - case.fairlead(t + TICK - 1e-4)) / 2e-4
            mine.append(m.step(x, v, t_host, DT)[0])
            t_host += DT
            theirs.append(np.asarray(f_md) - mass @ case.fairlead_acceleration(t + TICK))
    moordyn.Close(system)
    return np.array(mine), np.array(theirs), m


def _relative_difference(mine, theirs) -> float:
    return float(np.max(np.linalg.norm(mine - theirs, axis=1))
                 / np.max(np.linalg.norm(theirs, axis=1)))


def test_taut_line_host_loop_vs_moordyn_step(tmp_path) -> None:
    # the taut synthetic line (never on the seabed), 1 m surge at 10 s from rest, two periods;
    # deck NumSegs 40 (tetherdyn: 41 points). Measured 0.04 % of the peak (1.55 MN): the
    # physics is the same and both are converged at this resolution; the criterion is the
    # issue's 2 %.
    mine, theirs, m = _host_loop(taut_case(), 40, 20.0, tmp_path)
    assert m.events == []  # every step converged by the direct method
    err = _relative_difference(mine, theirs)
    print(f"taut: {err:.3%} of the peak force")
    assert err <= CRITERION, err


@pytest.mark.slow  # MoorDyn at 160 segments on its default seabed, 30 s: ~15 s
def test_catenary_on_moordyns_default_seabed_host_loop_vs_moordyn_step(tmp_path) -> None:
    # the chain catenary with 71 m on the seabed, MoorDyn's default seabed (kBot 3e6 Pa/m,
    # cBot 3e5 Pa s/m), 5 m surge at 10 s after a 10 s ramp, two periods; deck NumSegs 160
    # (tetherdyn: 161 points). Measured 0.43 % of the peak (218 kN). Why 160 segments: it is
    # MoorDyn's touchdown (its nodes landing one by one on the stiff seabed) that needs them;
    # on a deck of 80 segments the two differ by 1.5 % of the peak, which is MoorDyn's own
    # error at 80 (its 80 and 160 differ by as much). The criterion is the 2 %.
    case = catenary_case()
    mine, theirs, m = _host_loop(case, 160, 30.0, tmp_path)
    assert m.events == []
    err = _relative_difference(mine, theirs)
    print(f"catenary: {err:.3%} of the peak force")
    assert err <= CRITERION, err
