"""Measured records for calibration (``tetherdyn.io.measured``): targets named as a result names
its series, columns read in their units into SI, the window applied, bad records refused with
the file and the reason."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from tetherdyn.io.errors import CaseError
from tetherdyn.io.measured import parse_target, read_measured, target_variable

LEGS = ("tether",)


def test_targets():
    assert parse_target("heave", LEGS).text == "heave"
    t = parse_target("tension", LEGS)
    assert (t.text, t.variable, t.labels, t.units) == ("tension[tether,terminal]", "tension",
                                                       ("tether", "terminal"), "N")
    assert parse_target("position[z]", LEGS).units == "m"
    with pytest.raises(CaseError, match="did you mean 'pitch'"):
        parse_target("pich", LEGS)
    with pytest.raises(CaseError, match="the case has 2 lines; name one"):
        parse_target("tension", ("a", "b"))
    with pytest.raises(CaseError, match=r"give tension\[tether,start\|terminal\]"):
        parse_target("tension[other,terminal]", LEGS)
    with pytest.raises(CaseError, match="not a time series"):
        parse_target("shape_tension", LEGS)


def test_target_variable_finds_the_labels():
    import xarray as xr

    ds = xr.Dataset({"tension": (("time", "leg", "end"), np.zeros((3, 2, 2)))},
                    coords={"leg": ["a", "b"], "end": ["start", "terminal"]})
    assert target_variable(ds, "tension[b,terminal]") == ("tension", {"leg": 1, "end": 1})


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


def test_units_and_window(tmp_path: Path):
    p = _write(tmp_path / "m.csv", "# a gauge record\ntime (s),pitch (deg),heave (ft),"
               '"tension[tether,terminal] (lbf)",surge\n'
               + "".join(f"{0.5 * i},{i},{2 * i},{1.5},{0.1 * i}\n" for i in range(10)))
    targets = [parse_target(t, LEGS) for t in ("pitch", "heave", "tension", "surge")]
    rec = read_measured(p, targets, (1.0, 3.0))
    np.testing.assert_allclose(rec.time, [1.0, 1.5, 2.0, 2.5, 3.0])
    np.testing.assert_allclose(rec.series["pitch"], np.radians([2, 3, 4, 5, 6]))
    np.testing.assert_allclose(rec.series["heave"], 0.3048 * np.array([4, 6, 8, 10, 12]))
    assert rec.series["tension[tether,terminal]"][0] == pytest.approx(1.5 * 4.4482216152605)
    np.testing.assert_allclose(rec.series["surge"], [0.2, 0.3, 0.4, 0.5, 0.6])  # no unit: SI
    assert math.isclose(read_measured(p, targets[:1]).time[-1], 4.5)


@pytest.mark.parametrize(("text", "expected"), [
    ("t (s),pitch (rad)\n0,1\n1,2\n2,3\n", "the first column must be the time"),
    ("time (s),heave (m)\n0,1\n1,2\n2,3\n", "no column 'pitch'"),
    ("time (s),pitch (kg)\n0,1\n1,2\n2,3\n", "cannot read 'kg' as a unit of pitch"),
    ("time (s),pitch (rad)\n0,1\n2,2\n1,3\n", "not strictly increasing"),
    ("time (s),pitch (rad)\n0,1\n1,x\n2,3\n", "a row has no number there"),
    ("time (s),pitch (rad)\n0,1\n1,nan\n2,3\n", "not every value is a finite number"),
    ("time (s),pitch (rad)\n0,1\n1,2\n", "at least 3"),
])
def test_bad_records(tmp_path: Path, text: str, expected: str):
    p = _write(tmp_path / "m.csv", text)
    with pytest.raises(CaseError, match=expected):
        read_measured(p, [parse_target("pitch", LEGS)])
