"""MoorDyn-style text outputs (``tetherdyn.io.moordyn_text``): per-line node positions and
segment tensions, and the system file of fairlead and anchor tensions, read back with
``numpy.loadtxt(skiprows=2)`` and with MHKiT's MoorDyn reader when it is installed.

The reference is the result file. Numbers are written with 12 significant digits, so a value
read back is within half a unit of the 12th digit of the result's: relative error at most
5e-12; the comparisons allow rtol = 1e-11.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from tests._peers.short_result import short_result

from tetherdyn.io.moordyn_text import Table, format_table, segment_tensions, write_moordyn
from tetherdyn.io.netcdf import open_result

#: 12 significant digits written: relative rounding error <= 5e-12 (see the module notes).
RTOL = 1e-11


@pytest.fixture(scope="module")
def result(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return short_result(tmp_path_factory)


@pytest.fixture(scope="module")
def exported(result: Path, tmp_path_factory: pytest.TempPathFactory):
    return write_moordyn(result, tmp_path_factory.mktemp("moordyn"))


def _header(path: Path) -> tuple[list[str], list[str]]:
    names, units = path.read_text().splitlines()[:2]
    return names.split(), units.split()


def test_file_names_and_line_numbering(result: Path, exported) -> None:
    ds = open_result(result)
    stem = result.stem
    assert exported.system.name == f"{stem}.out"
    assert [p.name for p in exported.lines] == [f"{stem}_Line1.out", f"{stem}_Line2.out"]
    assert exported.legs == tuple(ds["leg"].values) == ("leg_1", "leg_2")


def test_line_files_hold_node_positions_and_segment_tensions(result: Path, exported) -> None:
    ds = open_result(result)
    for leg, path in enumerate(exported.lines):
        n = int(ds["leg_node_count"].values[leg])
        names, units = _header(path)
        assert names == (["Time"] + [f"Node{i}p{c}" for i in range(n) for c in "xyz"]
                         + [f"Seg{j}Ten" for j in range(1, n)])
        assert units == ["(s)"] + ["(m)"] * (3 * n) + ["(N)"] * (n - 1)
        table = np.loadtxt(path, skiprows=2, ndmin=2)
        assert table.shape == (ds.sizes["shape_time"], 1 + 3 * n + n - 1)
        np.testing.assert_allclose(table[:, 0], ds["shape_time"].values, rtol=RTOL, atol=0)
        pos = ds["shape_position"].values[:, leg, :n, :]
        np.testing.assert_allclose(table[:, 1 : 1 + 3 * n].reshape(-1, n, 3), pos, rtol=RTOL,
                                   atol=0)
        # node 0 is the anchor end, node n - 1 the fairlead (MoorDyn's numbering)
        assert ds["leg_start_kind"].values[leg] == "anchor"
        assert ds["leg_terminal_kind"].values[leg] == "buoy"
        ten = ds["shape_tension"].values[:, leg, :n]
        seg = table[:, 1 + 3 * n :]
        np.testing.assert_allclose(seg, 0.5 * (ten[:, :-1] + ten[:, 1:]), rtol=RTOL, atol=0)
        # node 0 carries the anchor's tension, node n - 1 the fairlead's: the result stores
        # the same values for both (here every step is a snapshot: the same time axes), computed
        # along two paths (the shape's node states, the end forces), so equal to round-off:
        # 1e-14 relative (one ulp, 2e-16, measured)
        np.testing.assert_array_equal(ds["shape_time"].values, ds["time"].values)
        np.testing.assert_allclose(ten[:, [0, -1]], ds["tension"].values[:, leg, :], rtol=1e-14,
                                   atol=0)


def test_system_file_holds_fairlead_and_anchor_tensions(result: Path, exported) -> None:
    ds = open_result(result)
    names, units = _header(exported.system)
    assert names == ["Time", "FairTen1", "FairTen2", "AnchTen1", "AnchTen2"]
    assert units == ["(s)"] + ["(N)"] * 4
    table = np.loadtxt(exported.system, skiprows=2, ndmin=2)
    assert table.shape == (ds.sizes["time"], 5)
    np.testing.assert_allclose(table[:, 0], ds["time"].values, rtol=RTOL, atol=0)
    ten = ds["tension"]
    for i, leg in enumerate(ds["leg"].values):
        np.testing.assert_allclose(table[:, 1 + i], ten.sel(leg=leg, end="terminal"), rtol=RTOL)
        np.testing.assert_allclose(table[:, 3 + i], ten.sel(leg=leg, end="start"), rtol=RTOL)


def test_mhkit_reads_the_files(result: Path, exported) -> None:
    mooring_io = pytest.importorskip("mhkit.mooring.io")  # optional peer reader
    ds = open_result(result)
    system = mooring_io.read_moordyn(str(exported.system))
    np.testing.assert_allclose(system["Time"], ds["time"].values, rtol=RTOL, atol=0)
    np.testing.assert_allclose(system["FairTen2"], ds["tension"].values[:, 1, 1], rtol=RTOL)
    line = mooring_io.read_moordyn(str(exported.lines[0]))
    n = int(ds["leg_node_count"].values[0])
    assert len(line.data_vars) == 3 * n + n - 1  # every channel kept: none read as NaN
    np.testing.assert_allclose(line[f"Node{n - 1}pz"], ds["shape_position"].values[:, 0, -1, 2],
                               rtol=RTOL)
    from mhkit.mooring.main import lay_length

    # MHKiT's own analysis runs on the file unchanged: the grounded length of leg 1 lies
    # between zero and its unstretched length
    seabed_z = float(ds["shape_position"].values[0, 0, 0, 2])  # the anchor, on the seabed
    lay = np.asarray(lay_length(line, depth=seabed_z, tolerance=0.25))
    assert np.all((lay > 0.0) & (lay < float(ds["node_arc_length"].values[0, n - 1])))


def test_segment_tension_is_the_mean_of_its_nodes() -> None:
    np.testing.assert_array_equal(segment_tensions(np.array([1.0, 3.0, 7.0])), [2.0, 5.0])
    assert segment_tensions(np.ones((4, 1))).shape == (4, 0)


def test_non_finite_values_read_back_as_nan(tmp_path: Path) -> None:
    text = format_table(Table(("Time", "FairTen1"), ("(s)", "(N)"),
                              np.array([[0.0, 1.5], [0.5, np.nan]])))
    (tmp_path / "x.out").write_text(text)
    table = np.loadtxt(tmp_path / "x.out", skiprows=2)
    assert table[0, 1] == 1.5 and np.isnan(table[1, 1])
