"""VTK export of a result for ParaView: one XML PolyData file (``.vtp``) per line-shape snapshot
and a ``.pvd`` collection that gives each file its time.

A result stores the lines' shapes at its snapshot times (``shape_time``, the case's
``output.interval``), so the snapshots are the stored steps of this export: file ``k`` is
``<prefix>_<k>.vtp`` (``k`` zero-padded to at least four digits) and holds, at
``shape_time[k]``:

* **Points**: every output point of every line, line after line (the result's ``leg``
  order), each from its start (s = 0, the anchor) to its terminal end (the buoy), at
  ``shape_position`` [m] in earth-fixed axes (z up, origin at the still-water level).
* **Lines**: one polyline per line through its points; then the **buoy** as the polyline
  through its tether points (the line ends attached to it, in leg order; closed when there are
  three or more). **Verts**: one vertex per tether point of the buoy.
* **PointData**: ``tension [N]`` (``shape_tension``), ``arc_length [m]`` (unstretched, from the
  line's start, ``node_arc_length``) and ``velocity [m/s]`` (``shape_velocity``, 3
  components) when the result has them.
* **CellData**: ``leg [1]``, the line's index in the result (0-based; -1 for the buoy's
  polyline), and ``part [1]``: 0 for a line, 1 for the buoy.
* **FieldData**: ``TimeValue`` (ParaView's name for the time) [s]; the buoy's state at the
  time record nearest to the snapshot (the same instant in a ``tetherdyn run`` result, whose
  snapshots are taken at time steps): ``buoy_time [s]``, ``buoy_position [m]`` (its centre of
  gravity G) and ``buoy_quaternion [1]`` (Euler parameters e0..e3, body to earth-fixed).

The buoy is drawn by its tether points, not by its hull: the result holds the positions of the
line ends but no surface of the buoy; G and the orientation are given as field data.

The files are ASCII (``format="ascii"``, no base64 or compression), with every number written
as the shortest decimal that reads back as the same float64, so they can be read with any XML
parser. VTK's ASCII readers do not read NaN or infinity, so a snapshot holding one is an error
(:class:`~tetherdyn.io.export_base.ResultContentError`) rather than a file that reads wrong.
Written with the standard library only (:mod:`xml.etree.ElementTree`).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from tetherdyn.io.export_base import (
    as_dataset,
    check_finite,
    default_prefix,
    leg_nodes,
    require,
    write_text,
)

__all__ = ["VtkExport", "frame_element", "pvd_element", "vtk_file_names", "write_vtk"]

#: Variables the VTK export reads.
REQUIRED = ("leg", "shape_time", "shape_position", "shape_tension")
#: ``part [1]`` values of the cells.
PART_LINE, PART_BUOY = 0, 1


@dataclass(frozen=True)
class VtkExport:
    """Files written by :func:`write_vtk`."""

    pvd: Path
    frames: tuple[Path, ...]
    times: tuple[float, ...]


@dataclass(frozen=True)
class _Frame:
    """Geometry and data of one snapshot, in the order they are written."""

    points: np.ndarray  # (n, 3) [m]
    point_data: dict[str, np.ndarray]  # name -> (n,) or (n, c)
    verts: list[list[int]]
    lines: list[list[int]]
    cell_data: dict[str, np.ndarray]  # name -> (n_verts + n_lines,), verts first
    field_data: dict[str, np.ndarray]  # name -> (c,)


def _num(values: np.ndarray) -> str:
    """Numbers as text: shortest round-trip decimals (floats), plain integers (ints)."""
    flat = np.asarray(values).ravel()
    if flat.dtype.kind in "iu":
        return " ".join(str(int(v)) for v in flat)
    return " ".join(repr(float(v)) for v in flat)


def _array(parent: ET.Element, name: str | None, values: np.ndarray, *,
           components: int = 1, tuples: bool = False) -> ET.Element:
    """A ``DataArray`` element (ASCII) under ``parent``."""
    a = np.asarray(values)
    attrs = {"type": "Int64" if a.dtype.kind in "iu" else "Float64"}
    if name is not None:
        attrs["Name"] = name
    if components != 1:
        attrs["NumberOfComponents"] = str(components)
    if tuples:
        attrs["NumberOfTuples"] = str(a.size // components)
    attrs["format"] = "ascii"
    el = ET.SubElement(parent, "DataArray", attrs)
    el.text = _num(a)
    return el


def _cells(parent: ET.Element, tag: str, cells: Sequence[Sequence[int]]) -> None:
    """A ``Verts`` / ``Lines`` element: connectivity and end offsets of ``cells``."""
    el = ET.SubElement(parent, tag)
    conn = np.array([i for c in cells for i in c], dtype=np.int64)
    offsets = np.cumsum([len(c) for c in cells], dtype=np.int64)
    _array(el, "connectivity", conn)
    _array(el, "offsets", offsets)


def _buoy_state(ds: Any, t: float) -> dict[str, np.ndarray]:
    """``buoy_*`` field data at the time record nearest to ``t`` (empty without records)."""
    if "time" not in ds.variables or ds.sizes.get("time", 0) == 0 or "position" not in ds:
        return {}
    times = np.asarray(ds["time"].values, dtype=np.float64)
    i = int(np.argmin(np.abs(times - t)))
    out = {"buoy_time [s]": times[i : i + 1],
           "buoy_position [m]": np.asarray(ds["position"].values[i], dtype=np.float64)}
    if "quaternion" in ds.variables:
        out["buoy_quaternion [1]"] = np.asarray(ds["quaternion"].values[i], dtype=np.float64)
    return out


def _tether_points(ds: Any, spans: Sequence[tuple[int, int]]) -> list[tuple[int, int]]:
    """``(leg, point index)`` of every line end attached to the buoy, in leg order."""
    out = []
    for i, (first, n) in enumerate(spans):
        if n == 0:
            continue
        for var, idx in (("leg_start_kind", first), ("leg_terminal_kind", first + n - 1)):
            if var in ds.variables and str(ds[var].values[i]) == "buoy":
                out.append((i, idx))
    return out


def _frame(ds: Any, k: int) -> _Frame:
    """Snapshot ``k`` of ``ds`` as a :class:`_Frame`."""
    t = float(ds["shape_time"].values[k])
    pos = np.asarray(ds["shape_position"].values[k], dtype=np.float64)
    ten = np.asarray(ds["shape_tension"].values[k], dtype=np.float64)
    vel = (np.asarray(ds["shape_velocity"].values[k], dtype=np.float64)
           if "shape_velocity" in ds.variables else None)
    s = (np.asarray(ds["node_arc_length"].values, dtype=np.float64)
         if "node_arc_length" in ds.variables else None)
    pts, tension, arc, velocity = [], [], [], []
    spans, lines, line_legs, first = [], [], [], 0
    for i in range(ds.sizes["leg"]):
        n = leg_nodes(ds, i)
        spans.append((first, n))
        if n == 0:
            continue
        pts.append(pos[i, :n])
        tension.append(ten[i, :n])
        if s is not None:
            arc.append(s[i, :n])
        if vel is not None:
            velocity.append(vel[i, :n])
        lines.append(list(range(first, first + n)))
        line_legs.append(i)
        first += n
    points = np.concatenate(pts) if pts else np.zeros((0, 3))
    point_data = {"tension [N]": np.concatenate(tension) if tension else np.zeros(0)}
    if s is not None:
        point_data["arc_length [m]"] = np.concatenate(arc) if arc else np.zeros(0)
    if vel is not None:
        point_data["velocity [m/s]"] = np.concatenate(velocity) if velocity else np.zeros((0, 3))
    tether = _tether_points(ds, spans)
    verts = [[idx] for _, idx in tether]
    parts = [PART_BUOY] * len(verts) + [PART_LINE] * len(lines)
    legs = [leg for leg, _ in tether] + line_legs
    if len(tether) >= 2:
        ring = [idx for _, idx in tether]
        lines.append(ring + ring[:1] if len(ring) >= 3 else ring)
        parts.append(PART_BUOY)
        legs.append(-1)
    cell_data = {"leg [1]": np.array(legs, dtype=np.int64),
                 "part [1]": np.array(parts, dtype=np.int64)}
    field = {"TimeValue": np.array([t]), **_buoy_state(ds, t)}
    for name, values in (("shape_position", points), *point_data.items(), *field.items()):
        check_finite(values, f"{name} at t = {t:g} s (VTK ASCII holds no NaN)")
    return _Frame(points, point_data, verts, lines, cell_data, field)


def frame_element(ds: Any, k: int) -> ET.Element:
    """The ``VTKFile`` element (PolyData) of snapshot ``k`` of result ``ds``."""
    return _polydata(_frame(ds, k))


def _polydata(f: _Frame) -> ET.Element:
    """The ``VTKFile`` element (PolyData) of one snapshot."""
    root = ET.Element("VTKFile", {"type": "PolyData", "version": "0.1",
                                  "byte_order": "LittleEndian"})
    poly = ET.SubElement(root, "PolyData")
    fd = ET.SubElement(poly, "FieldData")
    for name, values in f.field_data.items():
        _array(fd, name, values, components=values.size, tuples=True)
    piece = ET.SubElement(poly, "Piece", {
        "NumberOfPoints": str(len(f.points)), "NumberOfVerts": str(len(f.verts)),
        "NumberOfLines": str(len(f.lines)), "NumberOfStrips": "0", "NumberOfPolys": "0"})
    pd = ET.SubElement(piece, "PointData", {"Scalars": "tension [N]"})
    if "velocity [m/s]" in f.point_data:
        pd.set("Vectors", "velocity [m/s]")
    for name, values in f.point_data.items():
        _array(pd, name, values, components=1 if values.ndim == 1 else values.shape[1])
    cd = ET.SubElement(piece, "CellData", {"Scalars": "leg [1]"})
    for name, values in f.cell_data.items():
        _array(cd, name, values)
    _array(ET.SubElement(piece, "Points"), "Points", f.points, components=3)
    _cells(piece, "Verts", f.verts)
    _cells(piece, "Lines", f.lines)
    return root


def pvd_element(files: Sequence[str], times: Sequence[float]) -> ET.Element:
    """The ``VTKFile`` element (Collection) listing ``files`` (relative paths) at ``times``
    [s]."""
    root = ET.Element("VTKFile", {"type": "Collection", "version": "0.1",
                                  "byte_order": "LittleEndian"})
    coll = ET.SubElement(root, "Collection")
    for name, t in zip(files, times, strict=True):
        ET.SubElement(coll, "DataSet", {"timestep": repr(float(t)), "group": "", "part": "0",
                                        "file": name})
    return root


def _xml_text(root: ET.Element) -> str:
    ET.indent(root)
    return '<?xml version="1.0" encoding="utf-8"?>\n' + ET.tostring(root, "unicode") + "\n"


def vtk_file_names(prefix: str, n_frames: int) -> tuple[str, list[str]]:
    """Names of the ``.pvd`` and of the ``n_frames`` ``.vtp`` files of prefix ``prefix``."""
    width = max(4, len(str(max(n_frames - 1, 0))))
    return f"{prefix}.pvd", [f"{prefix}_{k:0{width}d}.vtp" for k in range(n_frames)]


def write_vtk(source: Any, directory: str | Path, *, prefix: str | None = None) -> VtkExport:
    """Write the VTK files of a result into ``directory`` (created if missing).

    Parameters
    ----------
    source : path or xarray.Dataset
        A result file of ``tetherdyn run``, or the Dataset opened from it
        (:func:`tetherdyn.io.netcdf.open_result`).
    directory : path
        Output folder; existing files of the same names are replaced.
    prefix : str, optional
        Stem of the file names (default: the result file's stem, else the case name).

    Returns
    -------
    VtkExport
        The ``.pvd`` file, the ``.vtp`` files and their times [s].

    Raises
    ------
    ResultContentError
        ``source`` is not a tetherdyn result, has no line shapes, or a snapshot holds a value
        that is not finite.
    """
    ds = as_dataset(source)
    require(ds, REQUIRED, "the VTK export")
    stem = prefix if prefix is not None else default_prefix(source)
    times = [float(t) for t in ds["shape_time"].values]
    pvd_name, names = vtk_file_names(stem, len(times))
    snapshots = [_frame(ds, k) for k in range(len(times))]  # every value checked first
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    frames = tuple(write_text(out / name, _xml_text(_polydata(f)))
                   for name, f in zip(names, snapshots, strict=True))
    pvd = write_text(out / pvd_name, _xml_text(pvd_element(names, times)))
    return VtkExport(pvd, frames, tuple(times))
