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
tetherdyn's ``-T(L)``; for a Coupled body, its force and moment (6 DOF). The issue's
criterion: within 2 % of the peak force (the largest difference of the force vectors over the
run, over the largest force of MoorDyn's).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("moordyn")

from tests._peers.cable_peers import (
    TAUT,
    _f,
    _quiet,
    catenary_case,
    moordyn_deck_head,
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
    # deck NumSegs 40 (tetherdyn: 41 points). Measured 0.02 % of the peak (1.55 MN): the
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


#: Fairleads of the coupled body in its frame [m] (the reference point at the origin), and
#: their anchors: each taut line 95 m out and 95 m down, 1 % strain at rest (as taut_case).
BODY_POINTS = [(10.0, 0.0, -5.0), (-5.0, 8.66, -5.0), (-5.0, -8.66, -5.0)]


def _body_deck(folder: Path, n_segments: int = 20) -> Path:
    dtm = moordyn_stable_dt(TAUT, n_segments, fraction=0.2)
    rows = ["tetherdyn side-by-side case: a coupled body on three taut lines",
            *moordyn_deck_head(TAUT)[:4],
            "---------------------- BODIES ---------------------------------------",
            "ID  Attachment  X0  Y0  Z0  r0  p0  y0  Mass  CG*  I*  Volume  CdA*  Ca*",
            "(#)  (-)  (m)  (m)  (m)  (deg)  (deg)  (deg)  (kg)  (m)  (kg-m^2)  (m^3)  (m^2)  (-)",
            "1  Coupled  0  0  0  0  0  0  0  0  0  0  0  0",
            *moordyn_deck_head(TAUT)[4:]]
    for i, (x, y, z) in enumerate(BODY_POINTS):
        u = np.array([x, y]) / np.hypot(x, y)
        rows.append(f"{2 * i + 1}  Fixed  {_f(x + 95 * u[0])}  {_f(y + 95 * u[1])}  -100  0  0  "
                    "0  0")
        rows.append(f"{2 * i + 2}  Body1  {_f(x)}  {_f(y)}  {_f(z)}  0  0  0  0")
    rows += ["---------------------- LINES ----------------------------------------",
             "ID  LineType  AttachA  AttachB  UnstrLen  NumSegs  LineOutputs",
             "(#)  (name)  (#)  (#)  (m)  (-)  (-)"]
    rows += [f"{i + 1}  line  {2 * i + 1}  {2 * i + 2}  {_f(TAUT.length)}  {n_segments}  -"
             for i in range(3)]
    rows += ["---------------------- OPTIONS --------------------------------------",
             f"{_f(dtm)}  dtM", "RK4  tScheme", "9.81  g", "1025  rho", "100  WtrDpth",
             "0  kBot", "0  cBot", "1e-5  threshIC", "300  TmaxIC", "1  disableOutput",
             "1  disableOutTime", "0  writeLog",
             "---------------------------------------------------------------------"]
    path = folder / "body.dat"
    path.write_text("\n".join(rows) + "\n")
    return path


def _body_pose(t: float) -> np.ndarray:
    """Surge 0.3 m and yaw 1 deg at 10 s after a 10 s half-cosine ramp, as one pose."""
    ramp = 0.5 * (1.0 - np.cos(np.pi * min(t, 10.0) / 10.0))
    s = ramp * np.sin(2.0 * np.pi * t / 10.0)
    return np.array([0.3 * s, 0.0, 0.0, 0.0, 0.0, np.radians(1.0) * s])


def test_coupled_body_host_loop_vs_moordyn_step(tmp_path) -> None:
    # a MoorDyn Coupled body (no mass or volume) on three taut lines, moved by the host in
    # surge and yaw (MoorDyn's 6 coupled DOFs, its pose absolute, the deck read as a vessel
    # the host moves): the force and the moment about its reference point against MoorDyn's
    # coupled-body force. MoorDyn's includes its end nodes' inertia here, M a with M ~ 105 kg
    # and a <= 0.12 m/s^2: 12 N of ~0.5 MN, negligible. Measured: 0.004 % (force) and 0.1 %
    # (moment) of the peak. Criterion: the 2 % of the peak, for each.
    import moordyn

    deck = _body_deck(tmp_path)
    m = Mooring.from_file(deck, dt=DT)
    assert m.points == () and m.bodies == ("body1",)
    with _quiet():
        system = moordyn.Create(str(deck))
        moordyn.Init(system, _body_pose(0.0).tolist(), [0.0] * 6)
    m.init(np.zeros((0, 3)), body_pose=[_body_pose(0.0)])
    mine, theirs = [], []
    every = round(DT / TICK)
    t_host = 0.0
    q = _body_pose(0.0)
    for k in range(round(20.0 / TICK)):
        t = k * TICK
        q_next = _body_pose(t + TICK)
        f_md = moordyn.Step(system, q.tolist(), ((q_next - q) / TICK).tolist(), t, TICK)
        q = q_next
        if (k + 1) % every == 0:
            m.step(np.zeros((0, 3)), np.zeros((0, 3)), t_host, DT, body_pose=[q])
            t_host += DT
            mine.append(m.body_forces()[0])
            theirs.append(np.asarray(f_md))
    moordyn.Close(system)
    mine_a, theirs_a = np.array(mine), np.array(theirs)
    assert m.events == []
    for part, name in ((slice(0, 3), "force"), (slice(3, 6), "moment")):
        err = _relative_difference(mine_a[:, part], theirs_a[:, part])
        print(f"coupled body {name}: {err:.3%} of the peak")
        assert err <= CRITERION, (name, err)
