"""Side-by-side harness: tetherdyn's coupled large-angle run vs MoorDyn v2 on a submerged buoy.

Not a test module (``tests/validation/coupling/test_coupled_*vs_moordyn.py`` import it). The
case is the submerged sphere of ``tests/_peers/coupling_cases.py`` (:func:`submerged_sphere`:
R 0.5 m, M 200 kg, C_A 0.5) given drag and put in a uniform current, on one taut light line
(``tests/_peers/cable_peers.py`` :class:`LineSpec`, with normal drag and added mass).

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

**Current only** (:func:`run_moordyn`): a free decay in a steady uniform current: both codes
start at rest from the same displaced position (tetherdyn's static equilibrium in the current
plus an offset), each line in its own static shape between the anchor and that position
(tetherdyn: its leg statics; MoorDyn: its initial-condition solve, which keeps the free point
where it is, measured < 1 mm). MoorDyn's initial-condition solve ignores the current (measured:
a line with drag comes out straight), which does not matter for a tether without drag; with
tether drag the harness of the waves case is used, holding the sphere while the line settles.

**Waves** (:func:`run_moordyn_waves`): MoorDyn-C's free point takes no fluid-acceleration
(Froude-Krylov plus added-mass) load, so in waves the sphere is integrated by this harness as a
3-DOF Morison body on MoorDyn's COUPLED line end, MoorDyn computing the tether with external
wave kinematics (WaveKin 1: the closed-form Airy field of :func:`airy_kinematics` at its nodes)
plus its tabulated current.

Conventions: SI, z up, still-water level z = 0.
"""

from __future__ import annotations

import math
import tempfile
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from .cable_peers import RHO, G, LineSpec, _f, _quiet, moordyn_deck_head, tetherdyn_line
from .coupling_cases import submerged_sphere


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


@dataclass(frozen=True)
class WaveCase:
    """Regular linear (Airy) waves along +x, ramped up from rest by a half-cosine."""

    height: float = 1.0  # H [m]
    period: float = 5.0  # T [s]
    ramp: float = 5.0  # ramp duration T_r [s]


#: Light taut tether (as submerged_sphere's: d 0.01 m, 0.1 kg/m, EA 3.7e5 N), normal added
#: mass but no drag: the case of the side-by-side test.
TETHER = LineSpec(20.0, 0.01, 0.1, 3.7e5, cdn=0.0, cdt=0.0, can=1.0, cat=0.0)
#: The same tether with normal drag C_Dn 1.2 (``test_coupled_vs_moordyn``'s drag case). With
#: MoorDyn's free point (:func:`run_moordyn`) the codes differed by 1.7 % (surge), 3.9 %
#: (heave), 5.6 % (tension) of the ranges: MoorDyn's initial-condition solve ignores the
#: current, so its line started straight (tension 1364 N) while tetherdyn's started in its static
#: shape in the current (1564 N). Run with :func:`run_moordyn_waves` (line settled in the current
#: for ``hold`` s first, 1557 N) and :func:`moordyn_line_in_tetherdyn_convention`, they agree
#: to < 0.3 %.
TETHER_DRAG = replace(TETHER, cdn=1.2)


def moordyn_line_in_tetherdyn_convention(case: BuoyCase) -> BuoyCase:
    """``case`` with the line's normal drag coefficient converted for MoorDyn.

    tetherdyn applies the line's hydrodynamic loads per unit *stretched* length with the
    diameter unchanged (thesis 2.10, ``tetherdyn.cable.rhs``: the factor 1 + eps on f_h), MoorDyn
    per unit *unstretched* length (``Line.cpp``: drag on ``0.5 rho d Cdn l`` with ``l`` the
    unstretched segment length). The same drag per unit unstretched length therefore needs
    ``Cdn_MoorDyn = (1 + eps) C_Dn``, eps = T0 / EA with T0 the static tension at the buoy,
    here from the closed form
    ``T0 = |(rho V - M) g e_z + 1/2 rho C_D pi R^2 U^2 e_x|`` (the sphere's net static load;
    the line's own drag adds about a quarter to T0's horizontal part, which changes eps by
    0.3 % of itself).
    Measured: the static surge of the sphere in the current differs by 4.73 mm without the
    conversion (tetherdyn further downstream) and by 0.03 mm with it. The tension varies
    in time (eps with it, by about +-0.5 %), so the conversion is exact only at rest; the added
    mass (line added mass 1.6 kg against the buoy's 460 kg) is left unconverted.
    """
    t0 = math.hypot((RHO * case.volume - case.mass) * G,
                    0.5 * RHO * case.cd * math.pi * case.radius**2 * case.current**2)
    eps = t0 / case.line.ea
    return replace(case, line=replace(case.line, cdn=case.line.cdn * (1.0 + eps)))


def tetherdyn_system(case: BuoyCase, n_points: int, wave: WaveCase | None = None):
    """The ``CoupledSystem`` of ``case``: ``submerged_sphere``'s buoy with drag, attached at G.

    ``wave``: regular Airy waves along +x (no stretching: every point is deep below the surface,
    and the harness's MoorDyn kinematics are the plain linear profile) with its ramp; ``None``:
    current only.
    """
    from tetherdyn.coupling import CoupledSystem, Leg
    from tetherdyn.current import CurrentProfile
    from tetherdyn.enums import CurrentKind, Stretching
    from tetherdyn.waves.environment import AiryWave, make_environment

    base = submerged_sphere(radius=case.radius, mass=case.mass)
    am = replace(base.buoy.added_mass, C_A11=case.ca, C_A22=case.ca, C_A33=case.ca,
                 reference_volume=case.volume)
    spec = replace(base.buoy, added_mass=am, drag_axial=case.cd, drag_transverse=case.cd,
                   attachment_points=[(0.0, 0.0, 0.0)])
    lt, _, _ = tetherdyn_line_spec(case.line)
    extra = {}
    if wave is not None:
        extra = {"waves": AiryWave(height=wave.height, period=wave.period),
                 "stretching": Stretching.NONE, "ramp_duration": wave.ramp}
    env = make_environment(depth=case.depth, rho=RHO, g=G,
                           current=CurrentProfile(CurrentKind.UNIFORM, case.current, 0.0),
                           **extra)
    return CoupledSystem(spec, [Leg(lt, case.line.length, case.anchor, 0, n_points)], env)


def tetherdyn_line_spec(line: LineSpec):
    """tetherdyn ``LineType`` of a LineSpec (via cable_peers.tetherdyn_line)."""
    from .cable_peers import Case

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
                  substeps: int = 20, wave: WaveCase | None = None) -> BuoyRun:
    """Equilibrium in the current (``solve_equilibrium``), then the run from the offset (free
    decay; with ``wave``: the ramped waves' forced motion)."""
    from tetherdyn.coupling import CoupledOptions, simulate_coupled
    from tetherdyn.statics import solve_equilibrium

    system = tetherdyn_system(case, n_points, wave)
    eq = solve_equilibrium(system)
    y0 = np.array(eq.buoy_state, dtype=float)
    y0[:3] += np.asarray(case.offset)
    run = simulate_coupled(system, dt=dt, duration=duration, initial=y0,
                           options=CoupledOptions(substeps=substeps, scheme="rk4",
                                                  shape_interval=duration))
    ten = np.linalg.norm(run.tension[:, 0, 1, :], axis=-1)
    return BuoyRun(run.time, run.position, ten,
                   {"equilibrium": eq, "events": run.events, "status": run.status})


def write_moordyn(folder: Path, case: BuoyCase, start: NDArray[np.float64], n_segments: int,
                  dt: float, coupled: bool = False) -> Path:
    """MoorDyn v2 input (fixed anchor, free point = the buoy) plus current_profile.txt.

    ``coupled``: the buoy end is a massless, dragless COUPLED point instead (the buoy is then
    integrated by :func:`run_moordyn_waves`) and the waves are external (``WaveKin 1``, added
    by MoorDyn to the tabulated current).
    """
    ln = case.line
    a = case.anchor
    cda = case.cd * math.pi * case.radius**2
    rows = [
        "tetherdyn coupled side-by-side: submerged sphere in current",
        *moordyn_deck_head(ln),
        f"1  Fixed  {_f(a[0])}  {_f(a[1])}  {_f(a[2])}  0  0  0  0",
        (f"2  Coupled  {_f(start[0])}  {_f(start[1])}  {_f(start[2])}  0  0  0  0"
         if coupled else
         f"2  Free  {_f(start[0])}  {_f(start[1])}  {_f(start[2])}  {_f(case.mass)}  "
         f"{_f(case.volume)}  {_f(cda)}  {_f(case.ca)}"),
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
        f"{1 if coupled else 0}  WaveKin",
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



def airy_kinematics(wave: WaveCase, depth: float, points: NDArray[np.float64],
                    t: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Ramped linear Airy velocity and local acceleration at ``points`` (n, 3) [m], time t [s].

    Closed form (e.g. Dean & Dalrymple 1991, ch. 4), written here independently of tetherdyn:
    eta = a R(t) cos(theta), theta = k x - omega t, omega^2 = g k tanh(k h),

        u = R a omega cosh(k (z + h)) / sinh(k h) cos(theta),
        w = R a omega sinh(k (z + h)) / sinh(k h) sin(theta),

    no stretching (every point is metres below the surface), R(t) = (1 - cos(pi t / T_r)) / 2
    for t < T_r (1 after), the acceleration d/dt of that velocity at a fixed point. Returns
    (u, du/dt), each (n, 3), waves only (MoorDyn adds its tabulated current).
    """
    from scipy.optimize import brentq

    omega = 2.0 * math.pi / wave.period
    k = brentq(lambda kk: G * kk * math.tanh(kk * depth) - omega**2, 1e-9, 10.0 * omega**2 / G)
    a = 0.5 * wave.height
    if t >= wave.ramp:
        r, dr = 1.0, 0.0
    elif t <= 0.0:
        r, dr = 0.0, 0.0
    else:
        r = 0.5 * (1.0 - math.cos(math.pi * t / wave.ramp))
        dr = 0.5 * math.pi / wave.ramp * math.sin(math.pi * t / wave.ramp)
    x, z = points[:, 0], np.maximum(points[:, 2], -depth)
    th = k * x - omega * t
    ch = a * omega * np.cosh(k * (z + depth)) / math.sinh(k * depth)
    sh = a * omega * np.sinh(k * (z + depth)) / math.sinh(k * depth)
    u = np.zeros_like(points)
    du = np.zeros_like(points)
    u[:, 0] = ch * np.cos(th)
    u[:, 2] = sh * np.sin(th)
    du[:, 0] = dr * u[:, 0] + r * omega * ch * np.sin(th)
    du[:, 2] = dr * u[:, 2] - r * omega * sh * np.cos(th)
    u *= r
    return u, du


def run_moordyn_waves(case: BuoyCase, wave: WaveCase | None, start: NDArray[np.float64],
                      n_segments: int, dt: float, duration: float, coupling_dt: float,
                      output_dt: float, hold: float = 0.0) -> BuoyRun:
    """MoorDyn-C v2's tether with the sphere integrated here, from rest at ``start``, in waves.

    ``wave`` None: current only. ``hold`` [s]: before t = 0 the sphere is held at ``start``
    for that long while MoorDyn's line settles in the current (MoorDyn's initial-condition
    solve ignores the current -- measured: the line comes out straight -- while tetherdyn
    starts its leg in its static shape in the current).

    MoorDyn's free POINT takes no fluid-acceleration load (``Point::doRHS`` adds drag
    ``1/2 rho CdA |q| q`` from the water velocity and added mass ``rho V Ca`` but no
    ``rho V (1 + Ca) du/dt``: "TODO add Ud to inertia force calculation", MoorDyn source
    ``source/Point.cpp``; likewise bodies), so in waves it is not the Morison sphere of
    tetherdyn. Here the tether end is a COUPLED point and the sphere is a 3-DOF Morison body
    integrated in this function (its loads evaluated at its centre, as tetherdyn does):

        (M + rho V C_A + M_end) a = rho V (1 + C_A) du/dt + 1/2 rho C_D pi R^2 |q| q
                                    + (rho V - M) g e_z + F_net,     q = u + U_c - v,

    ``F_net`` MoorDyn's net force on the coupled end node (top segment plus the end node's own
    half-segment loads) and ``M_end`` that node's mass matrix (``GetPointM``): the end node
    moves with the buoy, so its inertia joins the buoy's, as MoorDyn does for a free point.
    The tension reported is the force the line exerts on the buoy, ``|F_net - M_end a|`` (the
    continuum end tension; MoorDyn's FAIRTEN, the top segment alone, differs from it by the
    end node's half-segment weight and inertia).

    Coupling (explicit, staggered, second order): over each ``coupling_dt`` the sphere is
    integrated by RK4 with the line force extrapolated linearly from the last two steps; then
    ``moordyn.Step`` moves the end from the old to the new sphere position at the secant
    velocity, with the external wave kinematics (WaveKin 1, :func:`airy_kinematics`) set at
    every MoorDyn node for the middle of the step (MoorDyn holds them until set again).
    """
    import moordyn  # peer program, optional dependency

    m_body = case.mass + RHO * case.volume * case.ca
    cda = case.cd * math.pi * case.radius**2
    fk = RHO * case.volume * (1.0 + case.ca)
    f_grav = np.array([0.0, 0.0, (RHO * case.volume - case.mass) * G])
    cur = np.array([case.current, 0.0, 0.0])

    def kinematics(points, t):
        if wave is None:
            return np.zeros_like(points), np.zeros_like(points)
        return airy_kinematics(wave, case.depth, points, t)

    def accel(x, v, t, f_line, m_inv):
        u, du = kinematics(x[None, :], t)
        q = u[0] + cur - v
        f = fk * du[0] + 0.5 * RHO * cda * math.sqrt(q @ q) * q + f_grav + f_line
        return m_inv @ f

    with tempfile.TemporaryDirectory(prefix="tetherdyn_mdw_") as tmp:
        path = write_moordyn(Path(tmp), case, start, n_segments, dt, coupled=True)
        x = np.array(start, dtype=float)
        v = np.zeros(3)
        with _quiet():
            system = moordyn.Create(str(path))
            err = moordyn.Init(system, x.tolist(), [0.0, 0.0, 0.0])
            err = err or moordyn.ExternalWaveKinInit(system)
        if err:
            raise RuntimeError(f"moordyn.Init failed with code {err}")
        point = moordyn.GetPoint(system, 2)
        still = [0.0, 0.0, 0.0]
        n_hold = round(hold / coupling_dt)
        for k in range(n_hold):
            moordyn.Step(system, x.tolist(), still, k * coupling_dt, coupling_dt)
        t_md = n_hold * coupling_dt  # MoorDyn's clock at the release (t = 0 here)
        n_steps = round(duration / coupling_dt)
        every = max(1, round(output_dt / coupling_dt))
        n_out = n_steps // every + 1
        times = np.arange(n_out) * every * coupling_dt
        pos = np.empty((n_out, 3))
        ten = np.empty(n_out)
        f_now = np.array(moordyn.GetPointForce(point))
        f_old = f_now.copy()

        def mass_inv():
            m_end = np.array(moordyn.GetPointM(point)).reshape(3, 3)
            return m_end, np.linalg.inv(m_body * np.eye(3) + m_end)

        def rk4(x, v, t, h, f0, slope, m_inv):
            def acc_at(xx, vv, s):
                return accel(xx, vv, t + s, f0 + slope * s, m_inv)

            k1x, k1v = v, acc_at(x, v, 0.0)
            k2x = v + 0.5 * h * k1v
            k2v = acc_at(x + 0.5 * h * k1x, k2x, 0.5 * h)
            k3x = v + 0.5 * h * k2v
            k3v = acc_at(x + 0.5 * h * k2x, k3x, 0.5 * h)
            k4x = v + h * k3v
            k4v = acc_at(x + h * k3x, k4x, h)
            return (x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x),
                    v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v))

        m_end, m_inv = mass_inv()
        pos[0] = x
        ten[0] = np.linalg.norm(f_now - m_end @ accel(x, v, 0.0, f_now, m_inv))
        h = coupling_dt
        for k in range(n_steps):
            t = k * h
            slope = (f_now - f_old) / h
            x_new, v_new = rk4(x, v, t, h, f_now, slope, m_inv)
            nodes = np.asarray(moordyn.ExternalWaveKinGetCoordinates(system), dtype=float)
            u, du = kinematics(nodes.reshape(-1, 3), t + 0.5 * h)
            moordyn.ExternalWaveKinSet(system, u.tolist(), du.tolist(), t_md + t + 0.5 * h)
            f_new = np.array(moordyn.Step(system, x.tolist(), ((x_new - x) / h).tolist(),
                                          t_md + t, h))
            f_old, f_now = f_now, f_new
            x, v = x_new, v_new
            m_end, m_inv = mass_inv()
            if (k + 1) % every == 0:
                j = (k + 1) // every
                pos[j] = x
                ten[j] = np.linalg.norm(f_now - m_end @ accel(x, v, t + h, f_now, m_inv))
        moordyn.Close(system)
    return BuoyRun(times, pos, ten, {})
