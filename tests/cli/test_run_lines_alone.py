"""``tetherdyn run`` of a case without a buoy: its lines alone, through :class:`tetherdyn.Mooring`
(issue 24: the API is what the command line uses underneath).

References: Irvine's elastic catenary with touchdown, worked example B (the bundled
``chain_catenary``'s geometry; closed form H = 16 955.52 N, V = 64 768.75 N at the fairlead);
a line held still in still water, which stays in its static equilibrium; and the coupling API
:meth:`tetherdyn.Mooring.run` on the same case, whose numbers the file must hold bit for bit
(one code path).
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import tetherdyn
from tetherdyn.cli.main import main
from tetherdyn.enums import LINE_STEP_OK
from tetherdyn.io.netcdf import InterruptedResultWarning, open_result, update_attributes

QUIET = ["--no-progress"]
#: The sea and the chain of the cases written here (SI).
CHAIN = """\
units: SI
environment: {depth: 100, water_density: 1025, gravity: 9.81}
line_types:
  chain: {diameter: 0.09, mass_per_length: 77.7, cdn: 1.2, cdt: 0.4, can: 1.0,
          law: {kind: elastic, ea: 3.84e8}}
"""
#: Irvine's worked example B: horizontal and vertical fairlead tension [N].
IRVINE_H, IRVINE_V = 16955.52, 64768.75


def _run(folder: Path, text: str, stem: str, code: int = 0) -> Any:
    """``tetherdyn run`` of the case ``text`` written to ``folder``; the exit code must be
    ``code``; the result read back."""
    case, out = folder / f"{stem}.yaml", folder / f"{stem}.nc"
    case.write_text(text)
    assert main(["run", str(case), "-o", str(out), *QUIET, "--no-summary"]) == code
    return open_result(out)


@pytest.fixture(scope="module")
def catenary(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """2 s (20 steps) of the bundled chain catenary, written by the command line."""
    out = tmp_path_factory.mktemp("lines") / "chain.nc"
    assert main(["run", "chain_catenary", "--duration", "2 s", "-o", str(out), *QUIET,
                 "--no-summary"]) == 0
    return out


def test_the_file_starts_from_the_closed_form_catenary(catenary: Path) -> None:
    ds = open_result(catenary)
    assert ds.attrs["status"] == "complete"
    assert ds.attrs["title"] == "tetherdyn mooring lines simulation"
    assert list(ds["leg"].values) == ["chain"]
    assert list(ds["leg_start_kind"].values) == ["anchor"]
    assert list(ds["leg_terminal_kind"].values) == ["sinusoidal"]
    # no buoy: none of its variables
    assert not {"position", "quaternion", "surge", "heave"} & set(ds.data_vars)
    fair = ds["tension_vector"].sel(end="terminal").isel(time=0, leg=0).values
    # 5e-4: the seabed is an elastic foundation (1 mm deep under the chain's weight), not the
    # closed form's rigid bed, and the touchdown falls within a substep of the run's own
    # layout (the run's t = 0 is measured 2.0e-4 off in H; `tetherdyn statics`, which refines
    # its touchdown, 7e-5)
    assert fair[0] == pytest.approx(IRVINE_H, rel=5e-4)
    assert fair[2] == pytest.approx(IRVINE_V, rel=5e-4)
    assert ds.sizes["time"] == 21 and float(ds["time"][-1]) == pytest.approx(2.0)
    assert ds.sizes["shape_time"] >= 2  # t = 0 and the end at least


def test_the_file_holds_the_mooring_apis_numbers_bit_for_bit(catenary: Path) -> None:
    ds = open_result(catenary)
    m = tetherdyn.Mooring.from_file("chain_catenary", dt=0.1, on_failure="record")
    m.init(m.case_points())
    api = m.run(2.0)
    m.close()
    np.testing.assert_array_equal(ds["time"].values, api.time)
    np.testing.assert_array_equal(ds["tension"].values, api.tension)
    # the file's tension_vector is the internal tension T: +T(0) at the start, T(L) at the
    # terminal end, where the API gives the forces on the ends, +T(0) and -T(L)
    vec = ds["tension_vector"].values
    np.testing.assert_array_equal(vec[:, :, 0], api.end_force[:, :, 0])
    np.testing.assert_array_equal(vec[:, :, 1], -api.end_force[:, :, 1])


def test_lines_held_still_stay_in_their_static_equilibrium(tmp_path: Path) -> None:
    # a coupled point at its case position, and a vessel the host would move at its initial
    # pose: without a host both stay where the case puts them
    ds = _run(tmp_path, CHAIN + """\
vessels:
  ship: {initial_pose: [0, 5, 0, 0, 0, 0]}
lines:
  - {name: leg, line_type: chain, length: 120, n_points: 11,
     start: {kind: anchor, position: [-100, 0, -50]},
     end: {kind: coupled, point: fairlead, position: [0, 0, 0]}}
  - {name: hawser, line_type: chain, length: 120, n_points: 7,
     start: {kind: anchor, position: [100, 0, -50]},
     end: {kind: vessel, vessel: ship, position: [0, -5, 0]}}
solver: {time_step: 0.5, duration: 10}
""", "still")
    t = ds["tension"].values  # (time, leg, end)
    # 1e-6 of the tension: a state that should not move, which it does by about 1e-11 (the
    # Newton iteration starts each step at the solution)
    np.testing.assert_allclose(t, np.broadcast_to(t[0], t.shape), rtol=1e-6)
    # the vessel's point at its initial pose: (0, -5, 0) + (0, 5, 0)
    np.testing.assert_allclose(ds["shape_position"].isel(leg=1, node=6).values,
                               np.zeros((ds.sizes["shape_time"], 3)), atol=1e-9)


def test_the_summary_lists_the_tensions_and_no_motions(catenary: Path, capsys) -> None:
    out = catenary.with_name("again.nc")
    code = main(["run", "chain_catenary", "--duration", "0.5 s", "-o", str(out),
                 "--csv", str(out.with_suffix(".csv")), *QUIET])
    assert code == 0
    text = capsys.readouterr().out
    assert "tensions, statistics" in text and "motions" not in text
    assert "steps a line did not converge" in text and "coupling" not in text
    header = out.with_suffix(".csv").read_text().splitlines()[0]
    assert header.startswith("time (s),") and "tension[chain,terminal] (N)" in header


def test_a_lines_file_is_rerun_from_itself_and_not_resumed(catenary: Path, capsys) -> None:
    again = catenary.with_name("rerun.nc")
    assert main(["run", str(catenary), "-o", str(again), *QUIET, "--no-summary"]) == 0
    a, b = open_result(catenary), open_result(again)
    np.testing.assert_array_equal(a["tension_vector"].values, b["tension_vector"].values)
    capsys.readouterr()
    assert main(["run", "--resume", str(catenary), *QUIET]) == 0  # complete: nothing to do
    assert "nothing to resume" in capsys.readouterr().err
    cut = catenary.with_name("cut.nc")
    shutil.copy(catenary, cut)
    update_attributes(cut, {"status": "interrupted"})
    assert main(["run", "--resume", str(cut), *QUIET]) == 2
    assert "a run of lines without a buoy keeps no checkpoint" in capsys.readouterr().err


def test_a_sea_alone_is_refused_by_name(tmp_path: Path, capsys) -> None:
    out = tmp_path / "sea.nc"
    code = main(["run", "north_sea_jonswap_current", "--dt", "0.1 s", "--duration", "1 s",
                 "-o", str(out), *QUIET])
    assert code == 2 and not out.exists()
    assert "lines: 'none': at least one line, or a buoy section" in capsys.readouterr().err


def test_the_fairlead_follows_the_ramped_sinusoid_of_the_case(catenary: Path) -> None:
    # chain_catenary: x = -0 + R(t) 5 sin(2 pi t / 10), R = (1 - cos(pi t / 10)) / 2 (t < 10 s)
    ds = open_result(catenary)
    t = ds["shape_time"].values
    x = ds["shape_position"].isel(leg=0, node=int(ds["leg_node_count"][0]) - 1,
                                  component=0).values
    ramp = 0.5 * (1.0 - np.cos(np.pi * t / 10.0))
    # 1e-9 m: the end is put where the motion says, up to round-off
    np.testing.assert_allclose(x, ramp * 5.0 * np.sin(2.0 * np.pi * t / 10.0), atol=1e-9)


def test_an_interrupted_lines_run_keeps_its_steps_and_says_run_again(tmp_path: Path,
                                                                     capsys) -> None:
    from tetherdyn.cli.run import _report

    out = tmp_path / "cut.nc"
    blocks = []

    def stop_in_second_block(chunk: dict) -> None:
        blocks.append(chunk["time"].size)
        if len(blocks) == 1:
            raise KeyboardInterrupt  # as Ctrl-C after the first block is written

    result = tetherdyn.run("chain_catenary", duration="2 s", output=out,
                           on_chunk=stop_in_second_block)
    assert result.status == "interrupted"
    with pytest.warns(InterruptedResultWarning):
        assert result.n_steps == open_result(out).sizes["time"] == blocks[0]
    assert _report(result, out, None, False, False) == 130
    err = capsys.readouterr().err
    assert "a run of lines without a buoy is run again, not resumed" in err
    assert "--resume" not in err


def test_a_stop_between_two_steps_keeps_every_step_done(tmp_path: Path, monkeypatch) -> None:
    # Ctrl-C (or SIGTERM) in the middle of a block: the steps the block completed are written
    calls = []
    step = tetherdyn.Mooring.step

    def interrupted_at_the_eighth(self, *args, **kwargs):
        calls.append(1)
        if len(calls) == 8:
            raise KeyboardInterrupt
        return step(self, *args, **kwargs)

    monkeypatch.setattr(tetherdyn.Mooring, "step", interrupted_at_the_eighth)
    out = tmp_path / "cut.nc"
    result = tetherdyn.run("chain_catenary", duration="2 s", output=out)
    assert result.status == "interrupted"
    with pytest.warns(InterruptedResultWarning):
        ds = open_result(out)
    assert ds.sizes["time"] == 8  # t = 0 and the 7 steps taken
    np.testing.assert_array_equal(ds["time"].values, 0.1 * np.arange(8))  # k dt, as the run


MOORING = CHAIN + """\
lines:
  - {name: a, line_type: chain, length: 120, n_points: 11,
     start: {kind: anchor, position: [-100, 0, -50]},
     end: {kind: coupled, point: p, position: [0, 0, -10]}}
  - {name: b, line_type: chain, length: 60, n_points: 7,
     start: {kind: coupled, point: p, position: [0, 0, -10]},
     end: {kind: sinusoidal, center: [40, 0, -5], amplitude: [2, 0, 0], period: 8 s,
           ramp: 8 s}}
  - {name: c, line_type: chain, length: 80, n_points: 5,
     start: {kind: anchor, position: [0, -70, -50]},
     end: {kind: force, force: [0, 0, 5000]}}
solver: {time_step: 0.5, duration: 4%s}
"""


def test_several_lines_of_their_own_layouts_and_ends(tmp_path: Path) -> None:
    ds = _run(tmp_path, MOORING % "", "mooring")
    assert list(ds["leg_node_count"].values) == [11, 7, 5]
    assert np.isnan(ds["node_arc_length"].values[2, 5:]).all()
    assert np.isnan(ds["shape_position"].values[:, 1, 7:]).all()
    # a force end: the line's tension there is the force applied (its boundary condition),
    # to the line's Newton tolerance (1e-3 of the scaled residual)
    np.testing.assert_allclose(ds["tension_vector"].sel(leg="c", end="terminal").values,
                               np.broadcast_to([0.0, 0.0, 5000.0], (ds.sizes["time"], 3)),
                               atol=5.0)
    # the shared point p is held where the case puts it: the end of a and the start of b
    p = ds["shape_position"].values
    np.testing.assert_allclose(p[:, 0, 10], np.broadcast_to([0, 0, -10], (p.shape[0], 3)),
                               atol=1e-9)
    np.testing.assert_allclose(p[:, 1, 0], p[:, 0, 10], atol=1e-9)


def test_unconverged_line_steps_are_counted_row_by_row(tmp_path: Path) -> None:
    # a Newton tolerance no step can meet in two iterations: every line step is unconverged
    ds = _run(tmp_path, MOORING % ", tolerance: 1.0e-14, max_iterations: 2", "tight", code=3)
    bad = ds["not_converged"].values.astype(bool)
    status = ds["line_status"].values
    failed = status != 0
    # a row is unconverged where a line's step was not a valid one (converged, or converged
    # by a fallback: damped or lumped)
    valid = np.isin(status, [int(s) for s in LINE_STEP_OK])
    np.testing.assert_array_equal(bad, ~valid.all(axis=1))
    assert ds.attrs["status"] == "complete_unconverged"
    assert int(ds.attrs["n_unconverged"]) == int(bad.sum()) > 0
    # one event per line and step that did not converge, on that line, at that step's time
    kinds = ds["event_kind"].values.astype(str)
    assert set(kinds) <= {"line_no_convergence", "line_non_finite", "line_quasi_static_restart",
                          "line_damped_step", "line_lumped_step"}
    assert kinds.size == int(failed.sum())
    rows = {(float(t), str(leg)) for t, leg in zip(ds["event_time"].values,
                                                   ds["event_leg"].values, strict=True)}
    legs = ds["leg"].values.astype(str)
    expected = {(float(ds["time"][i]), legs[j]) for i, j in zip(*np.nonzero(failed),
                                                               strict=True)}
    assert rows == expected
