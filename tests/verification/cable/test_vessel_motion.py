"""A mooring run alone from a vessel's prescribed 6-DOF motion (``vessels:``, ``kind: vessel``).

Closed forms: a pure yaw about the reference point moves each fairlead on its horizontal
circle about the vertical through that point (radius and height kept, angle = the yaw); roll,
pitch and yaw together turn the arm from the reference point by R_z(yaw) R_y(pitch) R_x(roll),
written out here with the elementary rotations; a translation moves every fairlead by itself.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from tetherdyn import Mooring
from tetherdyn.io.case import load_case
from tetherdyn.model.compile_lines import compile_lines

REF = (5.0, -2.0, 0.0)  # the vessel's reference point at rest [m]
FAIRLEADS = [(15.0, -2.0, -8.0), (0.0, 6.66, -8.0), (0.0, -10.66, -8.0)]  # at rest [m]
ANCHORS = [(300.0, -2.0, -100.0), (-145.0, 257.8, -100.0), (-145.0, -261.8, -100.0)]


def _case(tmp_path: Path, motion: str, time_step: float | None = 0.5) -> Path:
    lines = "\n".join(
        f"  - {{name: leg{i}, line_type: chain, length: 320, n_points: 21,\n"
        f"     start: {{kind: anchor, position: {list(a)}}},\n"
        f"     end: {{kind: vessel, vessel: ship, position: {list(f)}}}}}"
        for i, (a, f) in enumerate(zip(ANCHORS, FAIRLEADS, strict=True)))
    solver = "" if time_step is None else f"solver: {{time_step: {time_step}}}\n"
    p = tmp_path / "vessel.yaml"
    p.write_text(f"""units: SI
environment: {{depth: 100, water_density: 1025, gravity: 9.81,
              seabed: {{stiffness: 2.7e5, damping: 2.7e4}}}}
line_types:
  chain: {{diameter: 0.09, mass_per_length: 77.7, cdn: 1.2, cdt: 0.4, can: 1.0,
          law: {{kind: elastic, ea: 3.84e8}}}}
vessels:
  ship:
    reference_point: {list(REF)}
{motion}
lines:
{lines}
{solver}""")
    return p


def _rx(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def test_a_pure_yaw_moves_each_fairlead_on_its_circle(tmp_path: Path) -> None:
    # yaw 0 -> 20 deg in 10 s (a table of two rows, every 0.5 s step sampled in between); the
    # whole mooring runs alone. Each line's end must be where the circle puts it at every
    # step, to the rounding of the rotation (1e-12 m on a 10 m arm: 1e-9 m bounds it).
    path = _case(tmp_path, "    table: [[0, 0, 0, 0, 0, 0, 0], [10, 0, 0, 0, 0, 0, 20]]")
    m = Mooring.from_file(path)
    assert m.points == ()  # nothing for a host to move
    m.init(np.zeros((0, 3)))
    c = np.array(REF)
    for k in range(20):
        run = m.run(0.5)  # one step of the lines, alone
        assert run.time.tolist() == [0.5 * k, 0.5 * (k + 1)]
        yaw = math.radians(20.0) * run.time[-1] / 10.0
        for i, f0 in enumerate(FAIRLEADS):
            arm = np.array(f0) - c
            expect = c + np.array([arm[0] * math.cos(yaw) - arm[1] * math.sin(yaw),
                                   arm[0] * math.sin(yaw) + arm[1] * math.cos(yaw), arm[2]])
            end = m.state().lines[i].position[-1]
            np.testing.assert_allclose(end, expect, rtol=0, atol=1e-9)
            # on the circle: the radius about the vertical through c, and the height
            assert math.hypot(*(end[:2] - c[:2])) == pytest.approx(math.hypot(*arm[:2]),
                                                                    abs=1e-9)
    assert m.events == []
    # the lines pull the vessel back towards the anchors: every fairlead force is finite and
    # points down and outwards (toward its anchor)
    f = run.end_force[-1, :, 1]
    assert np.all(np.isfinite(run.end_force)) and np.all(f[:, 2] < 0.0)
    for i in range(3):
        out = np.array(ANCHORS[i][:2]) - np.array(FAIRLEADS[i][:2])
        assert float(np.dot(f[i, :2], out)) > 0.0


def test_roll_pitch_yaw_and_translation_from_a_motion_file(tmp_path: Path) -> None:
    # a record with all six columns, degrees as bare numbers, read from CSV: at each row the
    # fairleads are c + d + R_z(yaw) R_y(pitch) R_x(roll) (p0 - c), to rounding (1e-9 m)
    rows = [(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0), (5.0, 1.5, -0.5, 0.3, 4.0, -3.0, 10.0),
            (10.0, -2.0, 1.0, -0.2, -6.0, 2.0, -15.0)]
    (tmp_path / "motion.csv").write_text(
        "# a measured vessel motion (synthetic)\nt,x,y,z,roll,pitch,yaw\n"
        + "\n".join(",".join(f"{v:g}" for v in r) for r in rows) + "\n")
    case = load_case(_case(tmp_path, "    file: motion.csv", time_step=2.5))
    c = np.array(REF)
    for line, f0 in zip(compile_lines(case), FAIRLEADS, strict=True):
        assert line.end.times.tolist() == [0.0, 2.5, 5.0, 7.5, 10.0]  # rows and the steps
        for t, x, y, z, roll, pitch, yaw in rows:
            a = _rz(math.radians(yaw)) @ _ry(math.radians(pitch)) @ _rx(math.radians(roll))
            expect = c + np.array([x, y, z]) + a @ (np.array(f0) - c)
            np.testing.assert_allclose(line.end.position_at(t), expect, rtol=0, atol=1e-9)


def test_vessel_input_errors_name_the_key(tmp_path: Path) -> None:
    from tetherdyn import CaseError

    (tmp_path / "motion.csv").write_text("t,x,y,z,roll\n0,0,0,0,0\n1,0,0,0,1\n")
    with pytest.raises(CaseError, match=r"vessels\.ship\.file.*roll without pitch, yaw"):
        load_case(_case(tmp_path, "    file: motion.csv"))
    bad = _case(tmp_path, "    table: [[0, 0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0, 0, 0]]").read_text()
    (tmp_path / "typo.yaml").write_text(bad.replace("vessel: ship", "vessel: shp"))
    with pytest.raises(CaseError, match=r"lines\[0\]\.end\.vessel: 'shp': unknown vessel; "
                                        r"did you mean 'ship'\? \(vessels: ship\)"):
        load_case(tmp_path / "typo.yaml")
    with pytest.raises(CaseError, match=r"vessels\.ship\.table: at least one row"):
        load_case(_case(tmp_path, "    table: []"))
    sink = _case(tmp_path, "    table: [[0, 0, 0, 0, 0, 0, 0], [10, 0, 0, -95, 0, 0, 0]]")
    with pytest.raises(CaseError, match=r"lines\[0\]\.end\.position: .*below the seabed"):
        load_case(sink)


@pytest.mark.parametrize(("time_step", "dt"), [(2.5, 0.4), (None, 0.3)])
def test_a_fairlead_stays_on_the_body_at_any_time_step(tmp_path: Path, time_step: float | None,
                                                       dt: float) -> None:
    # the yaw 0 -> 20 deg in 10 s of two table rows, the lines stepped at a dt that is not
    # solver.time_step (2.5 s, whose multiples are the compiled path's samples) or with no
    # solver.time_step at all (the step from the first host step; the path: the two rows).
    # The step times (0.4, 0.8, ...; 0.3, 0.6, ...) fall between the rows and between the
    # samples, where the chords of the samples leave the circle (by up to 10 (1 - cos 2.5 deg)
    # = 9.5 mm); past t = 10 s the pose is held. A rigid rotation keeps the 10 m radius and
    # turns the arm by the yaw: to the rounding of the rotation (1e-12 m; 1e-9 m bounds it).
    path = _case(tmp_path, "    table: [[0, 0, 0, 0, 0, 0, 0], [10, 0, 0, 0, 0, 0, 20]]",
                 time_step=time_step)
    m = Mooring.from_file(path, dt=dt if time_step is not None else None)
    m.init(np.zeros((0, 3)))
    c = np.array(REF)
    arm = np.array(FAIRLEADS[0]) - c
    assert math.hypot(*arm[:2]) == 10.0
    t, steps, checked = 0.0, 0, 0
    while t < 12.0:
        m.step(np.zeros((0, 3)), np.zeros((0, 3)), t, dt)
        t, steps = m.time, steps + 1
        yaw = math.radians(20.0) * min(t, 10.0) / 10.0
        end = m.state().lines[0].position[-1]
        assert math.hypot(*(end[:2] - c[:2])) == pytest.approx(10.0, abs=1e-9)
        expect = c + np.array([arm[0] * math.cos(yaw) - arm[1] * math.sin(yaw),
                               arm[0] * math.sin(yaw) + arm[1] * math.cos(yaw), arm[2]])
        np.testing.assert_allclose(end, expect, rtol=0, atol=1e-9)
        checked += not math.isclose(t / 2.5, round(t / 2.5), abs_tol=1e-9)
    # every step but one (t = 10 s; 7.5 s) falls between the samples
    assert m.dt == dt and steps >= 30 and checked == steps - 1
    assert m.events == []
