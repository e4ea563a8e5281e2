"""The user guide's "Python API" examples run as they stand and print what the guide says.

Each ``python`` block of the section is executed on its own, in an empty folder. Reference for
the line's static tension (one line, and the mooring's): the elastic catenary of the same line
between the same points (:mod:`tetherdyn.cable.catenary`, no seabed).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]


def _python_blocks() -> list[str]:
    text = (ROOT / "docs" / "user-guide.md").read_text()
    assert "\n## Python API\n" in text, "the user guide has no Python API section"
    section = text.split("\n## Python API\n", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert len(blocks) == 3, ("expected three python blocks: a bundled example, one line, a "
                              "mooring stepped by a host")
    return blocks


def _run_block(index: int, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> dict:
    monkeypatch.chdir(tmp_path)
    scope: dict = {"__name__": "__user_guide__"}
    exec(compile(_python_blocks()[index], "docs/user-guide.md", "exec"), scope)
    return scope


def test_bundled_example_block(tmp_path: Path, monkeypatch, capsys) -> None:
    import tetherdyn

    scope = _run_block(0, tmp_path, monkeypatch)
    result = scope["result"]
    printed = capsys.readouterr().out.splitlines()
    assert printed[0] == "complete 6"  # as the comment in the block says
    assert result.success and result.n_steps == 6
    assert result.path == Path("osu.nc") and (tmp_path / "osu.nc").is_file()
    ds = result.dataset
    np.testing.assert_allclose(ds["time"], 0.066 * np.arange(6), rtol=1e-12)
    # the file holds the numbers returned
    again = tetherdyn.open_result(tmp_path / "osu.nc")
    np.testing.assert_array_equal(again["heave"], ds["heave"])
    # the tether holds the buoy down: positive tension, nearly constant over 5 steps from rest
    tension = scope["tension"]
    assert float(tension.min()) > 0.0
    assert float(tension.max() - tension.min()) < 1e-2 * float(tension.max())


def test_line_block(tmp_path: Path, monkeypatch, capsys) -> None:
    from tetherdyn.cable.catenary import solve_catenary

    scope = _run_block(1, tmp_path, monkeypatch)
    statics, line = scope["statics"], scope["line"]
    printed = capsys.readouterr().out.splitlines()
    assert printed[0] == "True 84.7 kN"  # as the comment in the block says
    assert statics.converged
    chain = scope["chain"]
    cat = solve_catenary(120.0, chain.weight(1025.0, 9.81), chain.law.ea, 100.0, 50.0,
                         seabed=False)
    assert statics.tension[-1] == pytest.approx(cat.fairlead_tension, rel=1e-3)
    # "It prints `all steps converged` and ... about 87 kN"
    assert line.status == 0 and line.message == "all steps converged"
    assert np.all(line.step_status == 0)
    assert printed[1].startswith("all steps converged ")
    assert line.tension_end_magnitude.max() == pytest.approx(87e3, rel=0.02)


def test_mooring_block(tmp_path: Path, monkeypatch, capsys) -> None:
    from tetherdyn.cable.catenary import solve_catenary

    scope = _run_block(2, tmp_path, monkeypatch)
    printed = capsys.readouterr().out.splitlines()
    # as the comments in the block say
    assert printed[0] == "('fairlead',) -69.9 kN"
    assert printed[1] == "4.0 [] 86.2 kN"
    chain = scope["m"].case.line_types["chain"]
    w = (chain.mass_per_length - 1025.0 * np.pi * chain.diameter**2 / 4.0) * 9.81
    cat = solve_catenary(120.0, w, 3.84e8, 100.0, 50.0, seabed=False)
    # the statics force on the fairlead: the line pulls it down by the catenary's vertical
    # force V_F; 11 points resolve the static state to 1e-3 (as the one-line block's check)
    f0 = float(printed[0].split()[1]) * 1e3
    assert f0 == pytest.approx(-cat.vertical_tension_fairlead, rel=1e-3)
    # the host pulled the fairlead 1 m away from the anchor: a tauter line
    assert 86.2e3 > cat.fairlead_tension
    assert scope["saved"].state  # a checkpoint of the carried arrays
