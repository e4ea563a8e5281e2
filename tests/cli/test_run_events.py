"""``tetherdyn run`` keeps every event (issue 25, defect 5): the file holds them all, with their
counts by kind in ``event_counts``, and the printed summary counts them all."""

from __future__ import annotations

import json
from pathlib import Path

import yaml

from tetherdyn.cli.main import main
from tetherdyn.io.case import example_path
from tetherdyn.io.netcdf import open_result

CASE = "osu_sphere_test5"
N_STEPS = 20


def unconverged_case(tmp_path: Path) -> Path:
    """The bundled sphere with one buoy-line pass per step at a tolerance no pass meets: every
    step logs a ``coupling_not_converged`` event."""
    data = yaml.safe_load(example_path(CASE).read_text())
    data["solver"].update(coupling_max_iterations=1, coupling_tolerance=1e-14)
    path = tmp_path / "unconverged.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_the_file_and_the_summary_hold_every_event(tmp_path: Path, capsys) -> None:
    out = tmp_path / "r.nc"
    code = main(["run", str(unconverged_case(tmp_path)), "-o", str(out), "--duration",
                 f"{N_STEPS * 0.066} s", "--no-progress"])
    assert code == 3  # complete with unconverged steps
    ds = open_result(out)
    kinds = [str(k) for k in ds["event_kind"].values]
    assert kinds.count("coupling_not_converged") == N_STEPS
    assert json.loads(ds.attrs["event_counts"]) == {k: kinds.count(k) for k in set(kinds)}
    assert ds.attrs["n_events"] == len(kinds) and ds.attrs["n_unconverged"] == N_STEPS
    # the last step's event is there
    t_last = float(ds["time"][-1])
    assert float(ds["event_time"][-1]) == t_last and kinds[-1] == "coupling_not_converged"
    rows = {" ".join(cells[:-1]): cells[-1] for line in capsys.readouterr().out.splitlines()
            if len(cells := line.strip("│ ").replace("│", " ").split()) > 1}
    assert rows["events"] == str(len(kinds))
    assert rows["coupling_not_converged"] == str(N_STEPS)
