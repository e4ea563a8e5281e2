"""The exit code and the file's status tell the truth (issue 25, defects 5 and 3, run side).

One row per defect: unconverged steps (152 of 152, or 40 quasi-static restarts) give status
``complete_unconverged``, the count in ``n_unconverged`` and exit code 3, fallback line steps
only a note; a duration that is not a whole number of steps is an error naming both values or,
within 1 %, rounded with a note; a slack tether at statics, a numerical failure and an internal
error end in exit code 2 / 1 with the reason, never a traceback.
"""

from __future__ import annotations

import json
import warnings
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest
import yaml

from tetherdyn.cli.main import main
from tetherdyn.coupling.results import CoupledEvent
from tetherdyn.io.case import example_path, load_case
from tetherdyn.io.errors import CaseError
from tetherdyn.io.health import run_health
from tetherdyn.io.netcdf import open_result
from tetherdyn.io.runner import plan_time

CASE = "osu_sphere_test5"
DT = 0.066  # the case's time step [s]
QUIET = ["--no-progress", "--no-summary"]


def _events(kind: str, times: Any, leg: int = 0) -> list[CoupledEvent]:
    return [CoupledEvent(float(t), leg, kind, 1.0, f"{kind} at t = {t:g} s") for t in times]


def _summary(n_steps: int, n_unconverged: int, events: list[CoupledEvent],
             n_events: int | None = None, status: int = 0) -> SimpleNamespace:
    """What the coupled loop returns (``CoupledSummary``), for the fields the runner reads."""
    return SimpleNamespace(n_steps=n_steps, n_unconverged=n_unconverged, events=events,
                           n_events=len(events) if n_events is None else n_events,
                           status=status, message=f"loop: {n_unconverged} of {n_steps} bad")


STEPS = DT * np.arange(1, 153)
#: (defect, loop summary, unconverged steps, fallback steps, events by failure kind).
HEALTH = [
    ("152 of 152 steps unconverged",
     _summary(152, 152, _events("coupling_not_converged", STEPS, leg=-1)), 152, 0,
     {"coupling_not_converged": 152}),
    ("40 quasi-static restarts",
     _summary(152, 40, _events("line_quasi_static_restart", STEPS[:40])), 40, 0,
     {"line_quasi_static_restart": 40}),
    ("failed line solves",
     _summary(152, 3, _events("line_no_convergence", STEPS[:3])), 3, 0,
     {"line_no_convergence": 3}),
    ("lumped and damped line steps are a fallback, not a failure",
     _summary(152, 0, _events("line_lumped_step", STEPS[:5])
              + _events("line_damped_step", STEPS[5:7])), 0, 7, {}),
    ("buoy corrector at its limit, counted once per step",
     _summary(152, 1, _events("coupling_not_converged", STEPS[:1], leg=-1)
              + _events("buoy_corrector_not_converged", STEPS[:4], leg=-1)), 4, 0,
     {"coupling_not_converged": 1, "buoy_corrector_not_converged": 4}),
    ("slack episodes are not convergence events",
     _summary(152, 0, _events("slack_start", STEPS[:1]) + _events("slack_end", STEPS[1:2])),
     0, 0, {}),
]


@pytest.mark.parametrize(("summary", "n_bad", "n_fallback", "failures"),
                         [pytest.param(*row[1:], id=row[0]) for row in HEALTH])
def test_run_health_counts_unconverged_steps(summary: SimpleNamespace, n_bad: int,
                                             n_fallback: int, failures: dict) -> None:
    h = run_health(summary)
    assert (h.n_unconverged, h.n_fallback, h.failures) == (n_bad, n_fallback, failures)
    assert h.converged == (n_bad == 0)
    if n_bad:
        assert f"{n_bad} of 152 steps unconverged" in h.describe()


def test_events_past_the_stored_ones_are_reported() -> None:
    h = run_health(_summary(20000, 20000, _events("coupling_not_converged", STEPS, -1),
                            n_events=20000))
    assert h.n_unconverged == 20000 and h.events_dropped == 20000 - len(STEPS)
    assert "not counted by kind" in h.describe()


@pytest.fixture
def fake_loop(monkeypatch):
    """Replace the coupled loop by one returning a given summary (and no block)."""

    def install(summary: Any = None, error: BaseException | None = None) -> None:
        def loop(*args: Any, **kwargs: Any) -> Any:
            if error is not None:
                raise error
            return summary

        monkeypatch.setattr("tetherdyn.model.simulation.coupled_runner",
                            lambda settings: loop)

    return install


#: (defect, loop summary or exception, exit code, file status, stderr fragment).
LOOPS = [
    ("152 of 152 unconverged exited 0 with status complete",
     _summary(152, 152, _events("coupling_not_converged", STEPS, leg=-1)), 3,
     "complete_unconverged", "152 steps were accepted without convergence"),
    ("40 quasi-static restarts exited 0 with status complete",
     _summary(152, 40, _events("line_quasi_static_restart", STEPS[:40])), 3,
     "complete_unconverged", "line_quasi_static_restart 40"),
    ("fallback line steps only: complete, with a note",
     _summary(152, 0, _events("line_lumped_step", STEPS[:5])), 0, "complete",
     "note: 5 steps converged by a fallback"),
    ("a numerical failure", _summary(10, 0, [], status=1), 1, "failed",
     "error: the run failed"),
    ("an internal error gave a traceback", RuntimeError("boom"), 1, None,
     "error: the run failed: RuntimeError: boom"),
]


@pytest.mark.parametrize(("loop", "code", "status", "fragment"),
                         [pytest.param(*row[1:], id=row[0]) for row in LOOPS])
def test_exit_code_and_status_follow_the_loop(loop: Any, code: int, status: str | None,
                                              fragment: str, fake_loop, tmp_path: Path,
                                              capsys) -> None:
    if isinstance(loop, BaseException):
        fake_loop(error=loop)
    else:
        fake_loop(summary=loop)
    out = tmp_path / "r.nc"
    assert main(["run", CASE, "-o", str(out), "--duration", "0.198 s", *QUIET]) == code
    err = capsys.readouterr().err
    assert fragment in err and "Traceback" not in err
    if status is None:
        assert not out.exists()
        return
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # a failed run's file is reported as incomplete
        ds = open_result(out)
    assert ds.attrs["status"] == status
    if status.startswith("complete"):
        assert ds.attrs["n_unconverged"] == loop.n_unconverged
        assert ds.attrs["status_message"].startswith("loop: ")


def _variant(tmp_path: Path, solver: dict, line_length: str | None = None) -> Path:
    """The bundled case with ``solver`` keys set (and its line's length)."""
    data = yaml.safe_load(example_path(CASE).read_text())
    data["solver"].update(solver)
    if line_length is not None:
        data["lines"][0]["length"] = line_length
    path = tmp_path / "variant.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def test_a_converged_run_is_complete_and_exits_0(tmp_path: Path, capsys) -> None:
    # 6.61 s is 100.15 steps of 0.066 s: 100 steps, said on stderr and kept in the file
    out = tmp_path / "ok.nc"
    assert main(["run", CASE, "-o", str(out), "--duration", "6.61 s", *QUIET]) == 0
    err = capsys.readouterr().err
    assert "note: --duration: 6.61 s is not a whole number of time steps of 0.066 s: " \
           "simulating 100 steps, 6.6 s" in err and "all 100 steps converged" in err
    ds = open_result(out)
    assert ds.attrs["status"] == "complete" and ds.attrs["n_unconverged"] == 0
    assert ds.sizes["time"] == 101 and float(ds["time"][-1]) == pytest.approx(6.6)
    assert json.loads(ds.attrs["settings"])["duration_requested"] == 6.61
    assert "simulating 100 steps" in ds.attrs["status_message"]


def test_an_unconverged_run_says_so_and_exits_3(tmp_path: Path, capsys) -> None:
    # defect 5 on a real run: one buoy-line iteration at a tolerance no step can meet
    case = _variant(tmp_path, {"coupling_tolerance": 1.0e-12, "coupling_max_iterations": 1})
    out = tmp_path / "bad.nc"
    assert main(["run", str(case), "-o", str(out), "--duration", "0.198 s", *QUIET]) == 3
    err = capsys.readouterr().err
    assert "complete_unconverged" in err and "exit code 3" in err
    ds = open_result(out)
    assert ds.attrs["status"] == "complete_unconverged"
    assert ds.attrs["n_unconverged"] == 3 == int(ds["not_converged"].sum())


def test_a_slack_tether_at_statics_is_an_input_error(tmp_path: Path, capsys) -> None:
    # defect 3: a ConvergenceError traceback; the tether is longer than the water is deep
    case = _variant(tmp_path, {"initial_state": "as_given"}, line_length="12.0 ft")
    out = tmp_path / "slack.nc"
    assert main(["run", str(case), "-o", str(out), "--duration", "0.198 s", *QUIET]) == 2
    err = capsys.readouterr().err
    assert "lines: " in err and "did not converge" in err and "Traceback" not in err
    assert not out.exists()


#: (defect, time step, duration, steps simulated or None for an error, note / error fragment).
WINDOWS = [
    ("10 s at dt 7 s simulated 7 s", 7.0, 10.0, None,
     "--duration: 10 s: not a whole number of time steps of 7 s (--dt)"),
    ("40 s at dt 0.066 s: 606 steps, with a note", 0.066, 40.0, 606,
     "simulating 606 steps, 39.996 s"),
    ("0.66 s at dt 0.066 s is 10 steps (no note for rounding noise)", 0.066, 0.66, 10, ""),
    ("shorter than one step", 0.066, 0.01, None, "must be at least one time step"),
    ("whole number of steps", 0.5, 100.0, 200, ""),
]


@pytest.mark.parametrize(("dt", "duration", "n_steps", "fragment"),
                         [pytest.param(*row[1:], id=row[0]) for row in WINDOWS])
def test_the_simulated_duration_is_the_one_asked_or_an_error(dt: float, duration: float,
                                                             n_steps: int | None,
                                                             fragment: str) -> None:
    case = load_case(example_path(CASE))
    names = ("--dt", "--duration")
    if n_steps is None:
        with pytest.raises(CaseError) as info:
            plan_time(case, dt, duration, names=names)
        (msg,) = info.value.messages
        assert fragment in msg and f"{duration:g} s" in msg and f"{dt:g} s" in msg
        return
    w = plan_time(case, dt, duration, names=names)
    assert w.n_steps == n_steps and w.duration == pytest.approx(n_steps * dt, rel=1e-12)
    assert (fragment in w.note) if fragment else w.note == ""


def test_a_duration_off_the_steps_is_exit_2_on_the_command_line(tmp_path: Path,
                                                               capsys) -> None:
    out = tmp_path / "x.nc"
    assert main(["run", CASE, "-o", str(out), "--dt", "7 s", "--duration", "10 s",
                 *QUIET]) == 2
    err = capsys.readouterr().err
    assert "--duration: 10 s: not a whole number of time steps of 7 s (--dt)" in err
    assert not out.exists()
