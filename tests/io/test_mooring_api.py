"""The coupling API for host codes (:class:`tetherdyn.Mooring`): one code path with the line
run, forces summed at a shared point, checkpoints, bad input and numerical trouble.

References: the line run :func:`tetherdyn.simulate_line` (the API must be the same compiled
step, so its numbers are that run's bit for bit), the elastic catenary in closed form
(:func:`tetherdyn.cable.catenary.solve_catenary`) for the statics of two lines on one point,
and the uninterrupted run for a restored checkpoint.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from tetherdyn import (
    ElasticLaw,
    FixedEnd,
    InputError,
    LineRunOptions,
    LineType,
    Mooring,
    SinusoidalMotion,
    empty_env,
    simulate_line,
)
from tetherdyn.cable.ends import encode_end, end_condition
from tetherdyn.io.mooring import MooringStepError

CHAIN = """
line_types:
  chain: {diameter: 0.09, mass_per_length: 77.7, cdn: 1.2, cdt: 0.4, can: 1.0,
          law: {kind: elastic, ea: 3.84e8}}
"""


def _case(tmp_path: Path, lines: str, solver: str = "{time_step: 0.5}",
          environment: str = "{depth: 100, water_density: 1025, gravity: 9.81}") -> Path:
    p = tmp_path / "case.yaml"
    p.write_text(f"units: SI\nenvironment: {environment}\n{CHAIN}\nlines:\n{lines}\n"
                 f"solver: {solver}\n")
    return p


ONE_LEG = """
  - {name: leg, line_type: chain, length: 120, n_points: 11,
     start: {kind: anchor, position: [-100, 0, -50]},
     end: {kind: coupled, point: fairlead, position: [0, 0, 0]}}
"""


@pytest.fixture
def one_leg(tmp_path: Path) -> Path:
    return _case(tmp_path, ONE_LEG)


def test_a_host_driven_end_is_the_line_run_bit_for_bit(one_leg: Path) -> None:
    # The host moves the coupled end exactly as the line run's prescribed motion moves it (the
    # motion's kernel evaluated at the same times): the forces must be the run's end tensions
    # to the last bit, because both advance the line with the same compiled step.
    dt, n_steps = 0.5, 12
    motion = SinusoidalMotion((0.0, 0.0, 0.0), (2.0, 0.0, 1.0), 10.0, ramp=10.0)
    chain = LineType(0.09, 77.7, 1.2, 0.4, 1.0, law=ElasticLaw(3.84e8))
    run = simulate_line(chain, 120.0, empty_env(100.0, 1025.0, 9.81),
                        FixedEnd((-100.0, 0.0, -50.0)), motion, dt, n_steps * dt,
                        LineRunOptions(n_points=11))
    assert run.status == 0
    drive = encode_end(motion)

    def at(t: float) -> np.ndarray:
        return np.array([end_condition(drive.code, drive.par, drive.table, t)[1:]])

    m = Mooring.from_file(one_leg)
    assert m.points == ("fairlead",) and m.line_names == ("leg",)
    forces = [m.init(at(0.0))]
    for n in range(n_steps):
        forces.append(m.step(at((n + 1) * dt), np.zeros((1, 3)), n * dt, dt))
        assert m.tensions()[0, 0] == np.linalg.norm(run.tension_start[n + 1])
    # the force on the point is -T(L), the line run's terminal tension
    np.testing.assert_array_equal(np.array(forces)[:, 0], -run.tension_end)
    assert m.time == n_steps * dt and m.events == []


def test_lines_on_one_point_sum_their_forces(tmp_path: Path) -> None:
    # Two legs mirrored about x = 0 meet at one coupled point: the statics force on it is twice
    # the closed-form elastic catenary's vertical fairlead force, and no horizontal force. The
    # direct integration at 11 points matches the catenary to 1e-6 relative (the cable's
    # statics resolution, docs/theory/cable.md), so 1e-5 of the tension.
    from tetherdyn.cable.catenary import solve_catenary

    legs = ONE_LEG + """
  - {name: mirror, line_type: chain, length: 120, n_points: 11,
     start: {kind: coupled, point: fairlead, position: [0, 0, 0]},
     end: {kind: anchor, position: [100, 0, -50]}}
"""
    m = Mooring.from_file(_case(tmp_path, legs))
    assert m.points == ("fairlead",)
    f = m.init(np.array([0.0, 0.0, 0.0]))  # MoorDyn's flat order is accepted too
    w = LineType(0.09, 77.7, 1.2, 0.4, 1.0, law=ElasticLaw(3.84e8)).weight(1025.0, 9.81)
    cat = solve_catenary(120.0, w, 3.84e8, 100.0, 50.0, seabed=False)
    assert f.shape == (1, 3)
    assert abs(f[0, 0]) <= 1e-5 * cat.fairlead_tension
    assert f[0, 2] == pytest.approx(-2.0 * cat.vertical_tension_fairlead, rel=1e-5)
    tens = m.tensions()
    assert tens[0, 1] == pytest.approx(cat.fairlead_tension, rel=1e-5)
    assert tens[1, 0] == pytest.approx(cat.fairlead_tension, rel=1e-5)


def test_a_host_step_of_several_line_steps_follows_the_hermite_curve(one_leg: Path) -> None:
    # lines at dt 0.25 s, host steps of 0.5 s: within a host step the point follows the cubic
    # Hermite curve of (r, v) at both ends, which is any cubic motion itself. The motion is
    # the cubic smooth step x = 2 (3 u^2 - 2 u^3), u = t / 5 s (2 m in 5 s, from rest to
    # rest); reference: the line run at 0.25 s with the same positions in a table. Equal to
    # rounding: the Hermite weights reproduce a cubic to ~1e-16 m, and the line (a chain at
    # 30 kN, its straight-line stiffness EA/L 3.2e6 N/m) turns that into < 1e-9 N; 1e-9 of
    # the tension bounds it with room.
    from tetherdyn import TabulatedMotion

    def x(t: float) -> float:
        u = t / 5.0
        return 2.0 * (3.0 * u * u - 2.0 * u**3)

    def v(t: float) -> float:
        u = t / 5.0
        return 2.0 * (6.0 * u - 6.0 * u * u) / 5.0

    times = 0.25 * np.arange(21)
    table = TabulatedMotion(times, [[x(t), 0.0, 0.0] for t in times])
    chain = LineType(0.09, 77.7, 1.2, 0.4, 1.0, law=ElasticLaw(3.84e8))
    run = simulate_line(chain, 120.0, empty_env(100.0, 1025.0, 9.81),
                        FixedEnd((-100.0, 0.0, -50.0)), table, 0.25, 5.0,
                        LineRunOptions(n_points=11))
    assert run.status == 0
    m = Mooring.from_file(one_leg, dt=0.25)
    m.init([[0.0, 0.0, 0.0]])
    for n in range(10):
        t1 = (n + 1) * 0.5
        f = m.step([[x(t1), 0.0, 0.0]], [[v(t1), 0.0, 0.0]], n * 0.5, 0.5)
        ref = -run.tension_end[2 * (n + 1)]
        assert np.max(np.abs(f[0] - ref)) <= 1e-9 * np.linalg.norm(ref), (n, f[0] - ref)


CATENARY = """
  - {name: chain, line_type: chain, length: 250, n_points: 21,
     start: {kind: anchor, position: [-220, 0, -100]},
     end: {kind: coupled, point: fairlead, position: [0, 0, -50]}}
  - {name: chain2, line_type: chain, length: 250, n_points: 21,
     start: {kind: anchor, position: [220, 0, -100]},
     end: {kind: coupled, point: fairlead, position: [0, 0, -50]}}
  - {name: taut, line_type: chain, length: 60, n_points: 11,
     start: {kind: anchor, position: [0, -50, -100]},
     end: {kind: coupled, point: spar, position: [0, -20, -50]}}
"""
SEABED = ("{depth: 100, water_density: 1025, gravity: 9.81, "
          "seabed: {stiffness: 2.7e5, damping: 2.7e4}}")


def _surge(t: float) -> np.ndarray:
    x = 4.0 * math.sin(2.0 * math.pi * t / 8.0)
    return np.array([[x, 0.0, -50.0], [0.2 * x, -20.0, -50.0]])


def _drive(m: Mooring, t0: float, n: int, dt: float) -> np.ndarray:
    out = []
    for k in range(n):
        t = t0 + k * dt
        out.append(m.step(_surge(t + dt), np.zeros((2, 3)), t, dt))
    return np.array(out)


def test_a_restored_checkpoint_continues_bit_for_bit(tmp_path: Path) -> None:
    # two chains resting on the seabed (nodal contact, BDF2) sharing one point and a third line
    # on its own point: the steps after a checkpoint, taken again after restoring it in memory
    # and from a file, are the uninterrupted run's to the last bit
    path = _case(tmp_path, CATENARY, "{time_step: 0.2}", SEABED)
    m = Mooring.from_file(path)
    assert m.points == ("fairlead", "spar")
    m.init(_surge(0.0))
    _drive(m, 0.0, 10, 0.2)
    cp = m.checkpoint()
    saved = m.save(tmp_path / "mooring.npz")
    t_cp = m.time
    ahead = _drive(m, t_cp, 15, 0.2)
    state_ahead = m.state()
    m.restore(cp)
    assert m.time == t_cp
    np.testing.assert_array_equal(_drive(m, t_cp, 15, 0.2), ahead)
    m.close()
    again = Mooring.load(saved)
    assert again.time == t_cp
    np.testing.assert_array_equal(_drive(again, t_cp, 15, 0.2), ahead)
    state = again.state()
    for a, b in zip(state.lines, state_ahead.lines, strict=True):
        np.testing.assert_array_equal(a.position, b.position)
        np.testing.assert_array_equal(a.tension, b.tension)
    # the forces are the sums: the shared point carries both chains
    assert state.force.shape == (2, 3) and state.points == ("fairlead", "spar")


def test_a_checkpoint_of_another_mooring_is_refused(tmp_path: Path, one_leg: Path) -> None:
    a = Mooring.from_file(one_leg)
    a.init([[0.0, 0.0, 0.0]])
    a.step([[0.1, 0.0, 0.0]], [[0.0, 0.0, 0.0]], 0.0, 0.5)
    b = Mooring.from_file(one_leg)
    b.init([[1.0, 0.0, 0.0]])  # another initial position: another layout and statics
    b.step([[1.0, 0.0, 0.0]], [[0.0, 0.0, 0.0]], 0.0, 0.5)
    with pytest.raises(InputError, match="checkpoint"):
        b.restore(a.checkpoint())


def test_bad_input_names_the_argument_the_value_and_what_is_allowed(one_leg: Path) -> None:
    m = Mooring.from_file(one_leg)
    zero = np.zeros((1, 3))
    with pytest.raises(InputError, match=r"^step: 'before init\(\)': init\(r, v\) first"):
        m.step(zero, zero, 0.0, 0.5)
    with pytest.raises(InputError, match=r"^r: 'an array of shape \(2, 3\)': an array of shape "
                                         r"\(1, 3\), or 3 numbers .*\(fairlead\)"):
        m.init(np.zeros((2, 3)))
    with pytest.raises(InputError, match=r"^r: \[\[0.0, nan, 0.0\]\]: finite numbers"):
        m.init([[0.0, math.nan, 0.0]])
    m.init(zero)
    with pytest.raises(InputError, match=r"^v: .*shape \(3, 1\)"):
        m.step(zero, np.zeros((3, 1)), 0.0, 0.5)
    with pytest.raises(InputError, match=r"^dt: 0.0: a time step > 0"):
        m.step(zero, zero, 0.0, 0.0)
    with pytest.raises(InputError, match=r"^dt: -0.5: a time step > 0"):
        m.step(zero, zero, 0.0, -0.5)
    with pytest.raises(InputError, match=r"^dt: 0.7: a whole multiple of the lines' time "
                                         r"step, 0.5 s"):
        m.step(zero, zero, 0.0, 0.7)
    m.step(zero, zero, 0.0, 0.5)
    with pytest.raises(InputError, match=r"^t: 0.0: the time the mooring has reached, 0.5 s "
                                         r"\(t goes backwards"):
        m.step(zero, zero, 0.0, 0.5)
    with pytest.raises(InputError, match=r"^t: 2.0: .*\(t skips ahead"):
        m.step(zero, zero, 2.0, 0.5)
    with pytest.raises(InputError, match=r"^t: nan: a finite time"):
        m.step(zero, zero, math.nan, 0.5)
    m.close()
    with pytest.raises(InputError, match=r"^step: 'after close\(\)'"):
        m.step(zero, zero, 0.5, 0.5)


def test_a_buoy_end_is_refused(tmp_path: Path) -> None:
    from tetherdyn.io.case import load_case

    case = load_case("osu_sphere_test5")
    with pytest.raises(InputError, match=r"^lines\[0\]\.end\.kind: 'buoy': an end a Mooring "
                                         "drives"):
        Mooring.from_case(case)


def test_a_step_that_does_not_converge_is_reported_with_time_and_line(tmp_path: Path) -> None:
    # a Newton limit of one iteration at a tolerance of 1e-14 cannot converge a dynamic step:
    # the line is restarted from its static equilibrium (its dynamics lost at that step),
    # which a host must hear of
    path = _case(tmp_path, ONE_LEG, "{time_step: 0.5, tolerance: 1e-14, max_iterations: 1}")
    m = Mooring.from_file(path)
    m.init([[0.0, 0.0, 0.0]])
    with pytest.raises(MooringStepError, match=r"line leg at t = 0.5 s: quasi_static_restart"):
        m.step([[1.0, 0.0, 0.0]], [[0.0, 0.0, 0.0]], 0.0, 0.5)
    assert m.time == 0.5  # every line took the step
    recorded = Mooring.from_file(path, on_failure="record")
    recorded.init([[0.0, 0.0, 0.0]])
    f = recorded.step([[1.0, 0.0, 0.0]], [[0.0, 0.0, 0.0]], 0.0, 0.5)
    assert np.all(np.isfinite(f))
    (ev,) = recorded.events
    assert (ev.time, ev.kind) == (0.5, "quasi_static_restart") and "line leg" in ev.message


def test_a_vessel_the_host_moves_needs_its_pose(tmp_path: Path) -> None:
    legs = """
  - {name: leg, line_type: chain, length: 120, n_points: 11,
     start: {kind: anchor, position: [-100, 0, -50]},
     end: {kind: vessel, vessel: ship, position: [0, 0, 0]}}
vessels:
  ship: {initial_pose: [0, 0, 0, 0, 0, 0]}
"""
    m = Mooring.from_file(_case(tmp_path, legs))
    assert m.points == () and m.bodies == ("ship",)
    none = np.zeros((0, 3))
    f0 = m.init(none)  # at the initial pose
    assert f0.shape == (0, 3) and m.body_forces().shape == (1, 6)
    with pytest.raises(InputError, match=r"^body_pose: None: an array \(1, 6\): the poses at "
                                         r"t \+ dt of the vessels the host moves \(ship\)"):
        m.step(none, none, 0.0, 0.5)
    with pytest.raises(InputError, match=r"^body_pose: 'an array of shape \(1, 3\)': an array "
                                         r"of shape \(1, 6\), or 6 numbers"):
        m.step(none, none, 0.0, 0.5, body_pose=np.zeros((1, 3)))
    m.step(none, none, 0.0, 0.5, body_pose=[[1.0, 0.0, 0.0, 0.0, 0.0, 0.0]])
    # the line pulls its end, (1, 0, 0) at this pose, and the body about its reference point
    # (1, 0, 0) too: no moment
    f = m.body_forces()[0]
    np.testing.assert_array_equal(f[0:3], m.end_forces()[0, 1])
    np.testing.assert_allclose(f[3:6], 0.0, atol=1e-9 * np.linalg.norm(f[0:3]))
    np.testing.assert_allclose(m.state().lines[0].position[-1], [1.0, 0.0, 0.0], atol=1e-12)
