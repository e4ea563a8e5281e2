"""The README's Python example runs clean and agrees with MoorDyn on the same line.

The block is executed as it stands in README.md. Reference: MoorDyn v2 (peer program) on the
same chain, seabed and fairlead motion (``tests/_peers/cable_peers.py``), 80 segments
with RK4 at a fifth of the shortest node period over the same 60 s.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]


def _python_block() -> str:
    text = (ROOT / "README.md").read_text()
    block = re.search(r"```python\n(.*?)```", text, re.S)
    assert block is not None, "README has no python block"
    return block.group(1)


@pytest.mark.peer
def test_readme_python_example_is_clean_and_matches_moordyn(capsys) -> None:
    from tests._peers.cable_peers import catenary_case, moordyn_stable_dt, run_moordyn

    scope: dict = {}
    exec(compile(_python_block(), "README.md", "exec"), scope)
    run = scope["run"]
    printed = capsys.readouterr().out
    # clean: every step converged by the direct method itself (no retry, fallback or restart)
    assert run.status == 0 and "all steps converged" in printed, printed
    assert np.all(run.step_status == 0), np.unique(run.step_status)
    # the README's line is catenary_case moved by -210 m in x: same physics
    case = catenary_case()
    md = run_moordyn(case, 80, moordyn_stable_dt(case.line, 80, fraction=0.2, kbot=case.kbot,
                                                cbot=case.cbot), 60.0, scheme="RK4")
    t_md = md.fairlead_tension[:, 0]
    t_td = np.interp(md.time, run.time, run.tension_end_magnitude)
    # 3 % of the peak: MoorDyn's own error at 80 segments is 0.5-0.8 % of the range against its
    # 160-segment run on this line (bench_cable --quick), and the README's settings (n 41,
    # dt 0.2 s) are 1.13 % of the peak from MoorDyn's 160 segments over 100 s
    assert abs(run.tension_end_magnitude.max() - t_md.max()) <= 0.03 * t_md.max()
    assert np.max(np.abs(t_td - t_md)) <= 0.03 * t_md.max()
