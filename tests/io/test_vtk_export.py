"""VTK export (``tetherdyn.io.vtk``): the ``.pvd`` series and each ``.vtp`` file hold the result
file's own snapshots, read back with ``xml.etree``.

The reference is the result file: numbers are written as the shortest decimal that reads back
as the same float64 (``repr``), so coordinates, tensions and times compare exactly.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from tests._peers import results_synthetic as S
from tests._peers.short_result import short_result

from tetherdyn.io.export_base import ResultContentError
from tetherdyn.io.netcdf import open_result
from tetherdyn.io.vtk import write_vtk
from tetherdyn.model.result import assemble


@pytest.fixture(scope="module")
def result(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return short_result(tmp_path_factory)


@pytest.fixture(scope="module")
def exported(result: Path, tmp_path_factory: pytest.TempPathFactory):
    return write_vtk(result, tmp_path_factory.mktemp("vtk"))


def _arrays(parent: ET.Element) -> dict[str, np.ndarray]:
    return {a.get("Name"): np.array((a.text or "").split(), dtype=float)
            for a in parent.iter("DataArray")}


def _piece(path: Path) -> tuple[ET.Element, ET.Element]:
    root = ET.parse(path).getroot()
    assert root.get("type") == "PolyData"
    piece = root.find("PolyData/Piece")
    assert piece is not None
    return root, piece


def _expected_points(ds, k: int) -> tuple[np.ndarray, np.ndarray, list[int]]:
    """Line points and tensions of snapshot ``k`` from the result, line after line."""
    counts = [int(n) for n in ds["leg_node_count"].values]
    pos = ds["shape_position"].values[k]
    ten = ds["shape_tension"].values[k]
    return (np.concatenate([pos[i, :n] for i, n in enumerate(counts)]),
            np.concatenate([ten[i, :n] for i, n in enumerate(counts)]), counts)


def test_pvd_lists_every_stored_snapshot_with_its_time(result: Path, exported) -> None:
    ds = open_result(result)
    root = ET.parse(exported.pvd).getroot()
    assert root.get("type") == "Collection"
    sets = root.findall("Collection/DataSet")
    assert len(sets) == ds.sizes["shape_time"] == 5  # 2 s at dt = 0.5 s: t = 0 ... 2 s
    times = np.array([float(d.get("timestep")) for d in sets])
    np.testing.assert_array_equal(times, ds["shape_time"].values)  # repr round-trips exactly
    for d in sets:
        assert (exported.pvd.parent / d.get("file")).is_file()
    assert [exported.pvd.parent / d.get("file") for d in sets] == list(exported.frames)


def test_each_vtp_holds_the_result_line_points_and_tensions(result: Path, exported) -> None:
    ds = open_result(result)
    for k, path in enumerate(exported.frames):
        root, piece = _piece(path)
        pts, ten, counts = _expected_points(ds, k)
        assert int(piece.get("NumberOfPoints")) == sum(counts) == 82  # two 41-point legs
        xyz = _arrays(piece.find("Points"))["Points"].reshape(-1, 3)
        np.testing.assert_array_equal(xyz, pts)
        point_data = _arrays(piece.find("PointData"))
        np.testing.assert_array_equal(point_data["tension [N]"], ten)
        s = ds["node_arc_length"].values
        np.testing.assert_array_equal(point_data["arc_length [m]"],
                                      np.concatenate([s[i, :n] for i, n in enumerate(counts)]))
        field = _arrays(root.find("PolyData/FieldData"))
        assert field["TimeValue"][0] == ds["shape_time"].values[k]
        # the buoy's state is the time record of the same instant (snapshots are taken at steps)
        i = int(np.argmin(np.abs(ds["time"].values - ds["shape_time"].values[k])))
        assert field["buoy_time [s]"][0] == ds["time"].values[i] == ds["shape_time"].values[k]
        np.testing.assert_array_equal(field["buoy_position [m]"], ds["position"].values[i])
        np.testing.assert_array_equal(field["buoy_quaternion [1]"], ds["quaternion"].values[i])


def test_lines_are_polylines_from_anchor_to_buoy_and_the_buoy_its_tether_points(
        result: Path, exported) -> None:
    ds = open_result(result)
    _, piece = _piece(exported.frames[-1])
    lines = _arrays(piece.find("Lines"))
    conn, ends = lines["connectivity"].astype(int), lines["offsets"].astype(int)
    cells = np.split(conn, ends[:-1])
    # leg 0 is points 0-40, leg 1 points 41-81, each from its start (the anchor); then the
    # buoy's polyline through the two fairleads (the lines' terminal points)
    assert [list(c) for c in cells[:2]] == [list(range(41)), list(range(41, 82))]
    assert list(cells[2]) == [40, 81]
    assert list(ds["leg_start_kind"].values) == ["anchor", "anchor"]
    assert list(ds["leg_terminal_kind"].values) == ["buoy", "buoy"]
    verts = _arrays(piece.find("Verts"))
    assert list(verts["connectivity"].astype(int)) == [40, 81]
    cell_data = _arrays(piece.find("CellData"))  # verts first, then lines
    assert list(cell_data["leg [1]"].astype(int)) == [0, 1, 0, 1, -1]
    assert list(cell_data["part [1]"].astype(int)) == [1, 1, 0, 0, 1]


def test_a_dataset_gives_the_same_files_as_its_file(result: Path, exported,
                                                    tmp_path: Path) -> None:
    again = write_vtk(open_result(result), tmp_path, prefix=exported.pvd.stem)
    for a, b in zip((*exported.frames, exported.pvd), (*again.frames, again.pvd), strict=True):
        assert a.name == b.name
        assert a.read_bytes() == b.read_bytes()


def test_vtk_reads_the_files(result: Path, exported) -> None:
    vtk = pytest.importorskip("vtk")  # optional: VTK's own reader, as ParaView uses it
    from vtk.util.numpy_support import vtk_to_numpy

    ds = open_result(result)
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(exported.frames[2]))
    reader.Update()
    out = reader.GetOutput()
    pts, ten, _ = _expected_points(ds, 2)
    assert out.GetNumberOfPoints() == len(pts)
    assert out.GetNumberOfLines() == 3 and out.GetNumberOfVerts() == 2
    np.testing.assert_array_equal(vtk_to_numpy(out.GetPoints().GetData()), pts)
    np.testing.assert_array_equal(vtk_to_numpy(out.GetPointData().GetArray("tension [N]")), ten)


def test_lines_of_different_lengths_drop_their_padding(tmp_path: Path) -> None:
    ds = assemble(S.chunks(40), S.layout())  # legs of 5 and 3 points, NaN-padded to 5
    out = write_vtk(ds, tmp_path, prefix="synthetic")
    assert out.pvd.name == "synthetic.pvd"
    assert len(out.frames) == ds.sizes["shape_time"] == 4  # every 10th of 40 steps
    _, piece = _piece(out.frames[1])
    assert int(piece.get("NumberOfPoints")) == 8
    xyz = _arrays(piece.find("Points"))["Points"].reshape(-1, 3)
    pos = ds["shape_position"].values[1]
    np.testing.assert_array_equal(xyz, np.concatenate([pos[0, :5], pos[1, :3]]))
    lines = _arrays(piece.find("Lines"))
    assert list(lines["offsets"].astype(int)) == [5, 8, 10]  # two legs, then the buoy's 4-7


def test_non_finite_snapshot_is_an_error_and_writes_nothing(result: Path,
                                                            tmp_path: Path) -> None:
    ds = open_result(result).copy(deep=True)
    ds["shape_tension"].values[3, 1, 7] = np.nan
    with pytest.raises(ResultContentError, match=r"tension \[N\] at t = 1\.5 s"):
        write_vtk(ds, tmp_path / "out")
    assert not (tmp_path / "out").exists()


def test_a_dataset_that_is_not_a_result_is_refused(tmp_path: Path) -> None:
    import xarray as xr

    with pytest.raises(ResultContentError, match="not a tetherdyn result"):
        write_vtk(xr.Dataset({"a": ("t", np.zeros(3))}), tmp_path)
    ds = assemble(S.chunks(20), S.layout()).drop_vars(["shape_position"])
    with pytest.raises(ResultContentError, match="no shape_position"):
        write_vtk(ds, tmp_path)
