"""Side-by-side harness: tetherdyn's coupled large-angle run vs MoorDyn v2 on a submerged buoy.

Not a test module (``test_coupled_vs_moordyn.py`` imports it). The case is the submerged sphere
of ``tests/verification/coupling/coupling_cases.py`` (:func:`submerged_sphere`: R 0.5 m,
M 200 kg, C_A 0.5) given drag and put in a uniform current, on one taut light line
(``tests/validation/cable/cable_peers.py`` :class:`LineSpec`, with normal drag and added mass).

**Attachment at the centre.** The tether is attached at the sphere's centre G (the centre of
buoyancy too), so every load on the buoy (tether, weight, buoyancy, drag, added mass) acts
through G and no rotation is excited: the buoy is a 3-DOF mass, exactly MoorDyn's free POINT
(which attaches lines at its centre). With the tether at the sphere's bottom point instead, G
and B coincident give no righting moment, and the buoy would pivot freely about G.

**Coefficient mapping** (fully submerged sphere; tetherdyn drag is per body axis
``1/2 rho C_D,i A_i |q| q_i`` with ``A_perp = A_par = pi R^2`` for a submerged sphere, so with
``drag_axial = drag_transverse = C_D`` it is isotropic ``1/2 rho C_D pi R^2 |q| q``):

- MoorDyn point ``CdA = C_D pi R^2`` [m^2] (MoorDyn: ``1/2 rho CdA |q| q``);
- MoorDyn point ``Ca = C_A`` (MoorDyn: added mass ``rho V Ca`` on each axis; tetherdyn
  ``rho V C_A,ii`` with C_A11 = C_A22 = C_A33, ``scaling='constant'``);
- ``Volume = 4/3 pi R^3``, ``Mass = M``; line properties are identical (same LineSpec).

**Waves are not used.** MoorDyn-C evaluates a point's water kinematics at its centre and
supports regular waves only through wave-elevation or kinematics files or externally set
kinematics at its own node list, so the like-for-like comparison here is a free decay in a
steady uniform current: both codes start at rest from the same displaced position (tetherdyn's
static equilibrium in the current plus an offset), each line in its own static shape between
the anchor and that position (tetherdyn: its leg statics; MoorDyn: its initial-condition solve,
which keeps the free point where it is, measured < 1 mm).

Conventions: SI, z up, still-water level z = 0.
"""

from __future__ import annotations

import math
import sys
import tempfile
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

_HERE = Path(__file__).resolve().parent
for _p in (_HERE.parent / "cable", _HERE.parent.parent / "verification" / "coupling"):
    if str(_p) not in sys.path:
        sys.path.insert(0, str(_p))

from cable_peers import RHO, G, LineSpec, _f, _quiet, tetherdyn_line  # noqa: E402
from coupling_cases import submerged_sphere  # noqa: E402


@dataclass(frozen=True)
class BuoyCase:
    """Submerged sphere on a single vertical-ish tether in a uniform current."""

    line: LineSpec
    radius: float = 0.5  # [m]
    mass: float = 200.0  # [kg]
    ca: float = 0.5  # added-mass coefficient [-]
    cd: float = 0.6  # drag coefficient on pi R^2 [-]
    current: float = 1.2  # uniform current speed along +x [m/s]
    depth: float = 60.0  # [m]
    anchor: tuple = (0.0, 0.0, -25.5)  # [m]
    offset: tuple = (-2.0, 0.0, 0.06)  # start offset from the equilibrium [m]

    @property
    def volume(self) -> float:
        return 4.0 / 3.0 * math.pi * self.radius**3


#: Light taut tether (as submerged_sphere's: d 0.01 m, 0.1 kg/m, EA 3.7e5 N), normal added
#: mass but no drag: the case of the side-by-side test.
TETHER = LineSpec(20.0, 0.01, 0.1, 3.7e5, cdn=0.0, cdt=0.0, can=1.0, cat=0.0)
#: The same tether with normal drag C_Dn 1.2. NOT in the test: measured (20 s free decay,
#: both codes converged to < 0.2 %) the codes differ by 1.8 % (surge), 4.5 % (heave) and 5.5 %
#: (tension) of the ranges, mostly in the axial ringing of the first seconds, and their
#: equilibria in the current by 4.7 mm in surge; cause not found yet (see the report on #5).
TETHER_DRAG = replace(TETHER, cdn=1.2)


def tetherdyn_system(case: BuoyCase, n_points: int):
    """The ``CoupledSystem`` of ``case``: ``submerged_sphere``'s buoy with drag, attached at G."""
    from tetherdyn.coupling import CoupledSystem, Leg
    from tetherdyn.current import CurrentProfile
    from tetherdyn.enums import CurrentKind
    from tetherdyn.waves.environment import make_environment

    base = submerged_sphere(radius=case.radius, mass=case.mass)
    am = replace(base.buoy.added_mass, C_A11=case.ca, C_A22=case.ca, C_A33=case.ca,
                 reference_volume=case.volume)
    spec = replace(base.buoy, added_mass=am, drag_axial=case.cd, drag_transverse=case.cd,
                   attachment_points=[(0.0, 0.0, 0.0)])
    lt, _, _ = tetherdyn_line_spec(case.line)
    env = make_environment(depth=case.depth, rho=RHO, g=G,
                           current=CurrentProfile(CurrentKind.UNIFORM, case.current, 0.0))
    return CoupledSystem(spec, [Leg(lt, case.line.length, case.anchor, 0, n_points)], env)


def tetherdyn_line_spec(line: LineSpec):
    """tetherdyn ``LineType`` of a LineSpec (via cable_peers.tetherdyn_line)."""
    from cable_peers import Case

    c = Case(line, anchors=np.zeros((1, 3)), centers=np.zeros((1, 3)) + [0, 0, 1],
             amplitude=np.zeros(3), period=1.0, depth=1e3)
    return tetherdyn_line(c)


@dataclass
class BuoyRun:
    time: NDArray[np.float64]  # [s]
    position: NDArray[np.float64]  # (nt, 3) [m]
    tension: NDArray[np.float64]  # (nt,) tether tension at the buoy [N]
    info: dict


def run_tetherdyn(case: BuoyCase, n_points: int, dt: float, duration: float,
                  substeps: int = 20) -> BuoyRun:
    """Equilibrium in the current (``solve_equilibrium``), then free decay from the offset."""
    from tetherdyn.coupling import simulate_coupled
    from tetherdyn.statics import solve_equilibrium

    system = tetherdyn_system(case, n_points)
    eq = solve_equilibrium(system)
    y0 = np.array(eq.buoy_state, dtype=float)
    y0[:3] += np.asarray(case.offset)
    run = simulate_coupled(system, dt=dt, duration=duration, substeps=substeps, scheme="rk4",
                           initial=y0, shape_interval=duration)
    ten = np.linalg.norm(run.tension[:, 0, 1, :], axis=-1)
    return BuoyRun(run.time, run.position, ten,
                   {"equilibrium": eq, "events": run.events, "status": run.status})


def write_moordyn(folder: Path, case: BuoyCase, start: NDArray[np.float64], n_segments: int,
                  dt: float) -> Path:
    """MoorDyn v2 input (fixed anchor, free point = the buoy) plus current_profile.txt."""
    ln = case.line
    a = case.anchor
    cda = case.cd * math.pi * case.radius**2
    rows = [
        "tetherdyn coupled side-by-side: submerged sphere in current",
        "---------------------- LINE TYPES -----------------------------------",
        "TypeName  Diam  Mass/m  EA  BA/-zeta  EI  Cd  Ca  CdAx  CaAx",
        "(name)  (m)  (kg/m)  (N)  (N-s)  (N-m^2)  (-)  (-)  (-)  (-)",
        f"line  {_f(ln.diameter)}  {_f(ln.mass_per_length)}  {_f(ln.ea)}  {_f(ln.ba)}  0.0  "
        f"{_f(ln.cdn)}  {_f(ln.can)}  {_f(ln.cdt)}  {_f(ln.cat)}",
        "---------------------- POINTS ---------------------------------------",
        "ID  Attachment  X  Y  Z  Mass  Volume  CdA  Ca",
        "(#)  (-)  (m)  (m)  (m)  (kg)  (m^3)  (m^2)  (-)",
        f"1  Fixed  {_f(a[0])}  {_f(a[1])}  {_f(a[2])}  0  0  0  0",
        f"2  Free  {_f(start[0])}  {_f(start[1])}  {_f(start[2])}  {_f(case.mass)}  "
        f"{_f(case.volume)}  {_f(cda)}  {_f(case.ca)}",
        "---------------------- LINES ----------------------------------------",
        "ID  LineType  AttachA  AttachB  UnstrLen  NumSegs  LineOutputs",
        "(#)  (name)  (#)  (#)  (m)  (-)  (-)",
        f"1  line  1  2  {_f(ln.length)}  {n_segments}  -",
        "---------------------- OPTIONS --------------------------------------",
        f"{_f(dt)}  dtM",
        "RK4  tScheme",
        f"{_f(G)}  g",
        f"{_f(RHO)}  rho",
        f"{_f(case.depth)}  WtrDpth",
        "0  WaveKin",
        "1  Currents",
        "0  FrictionCoefficient",
        "1  disableOutput",
        "1  disableOutTime",
        "0  writeLog",
        "---------------------------------------------------------------------",
    ]
    path = folder / "sphere.txt"
    path.write_text("\n".join(rows) + "\n")
    cur = ["--------------------- MoorDyn steady currents File -------------------",
           "Tabulated file with the water currents components",
           "z (m), ux (m/s), uy (m/s), uz (m/s)"]
    for z in (-case.depth, 0.0):
        cur.append(f"{_f(z)} {_f(case.current)} 0.0 0.0")
    (folder / "current_profile.txt").write_text("\n".join(cur) + "\n")
    return path


def run_moordyn(case: BuoyCase, start: NDArray[np.float64], n_segments: int, dt: float,
                duration: float, output_dt: float) -> BuoyRun:
    """MoorDyn-C v2 from rest at ``start``, outputs every ``output_dt``.

    MoorDyn's initial-condition solve (dynamic relaxation of the lines) keeps the free point
    at ``start`` (measured: it moves < 1 mm) and puts the line in its static shape in the
    current, as tetherdyn starts its legs.
    """
    import moordyn  # peer program, optional dependency

    with tempfile.TemporaryDirectory(prefix="tetherdyn_mdc_") as tmp:
        path = write_moordyn(Path(tmp), case, start, n_segments, dt)
        with _quiet():
            system = moordyn.Create(str(path))
            err = moordyn.Init(system, [], [])
        if err:
            raise RuntimeError(f"moordyn.Init failed with code {err}")
        point = moordyn.GetPoint(system, 2)
        line = moordyn.GetLine(system, 1)
        n = round(duration / output_dt)
        times = np.arange(n + 1) * output_dt
        pos = np.empty((n + 1, 3))
        ten = np.empty(n + 1)
        pos[0] = moordyn.GetPointPos(point)
        ten[0] = np.linalg.norm(moordyn.GetLineNodeTen(line, n_segments))
        for k in range(n):
            moordyn.Step(system, [], [], k * output_dt, output_dt)
            pos[k + 1] = moordyn.GetPointPos(point)
            ten[k + 1] = np.linalg.norm(moordyn.GetLineNodeTen(line, n_segments))
        moordyn.Close(system)
    return BuoyRun(times, pos, ten, {})

