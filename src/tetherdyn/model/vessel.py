"""The ``vessels:`` section of a case file: rigid bodies moving as a table prescribes.

A vessel is a name, where its reference point rests and its motion: a table of poses, rows
``[t, x, y, z, roll, pitch, yaw]`` inline, or a CSV file with the columns t, x, y, z and
optionally roll, pitch, yaw (a measured motion record). Line ends of ``kind: vessel`` ride on it
(:class:`~tetherdyn.model.lines.VesselEnd`), so one record moves every fairlead of the vessel
and a whole mooring runs alone from it. The geometry is
:mod:`tetherdyn.kinematics.rigid_path`'s: the reference point is displaced by (x, y, z) and
the body turns about it by ``R_z(yaw) R_y(pitch) R_x(roll)``.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, PrivateAttr, ValidationInfo, model_validator
from pydantic_core import PydanticCustomError

from tetherdyn.model.spec import Spec
from tetherdyn.model.tables import file_columns, header_of
from tetherdyn.model.units import ANGLE, LENGTH, TIME, Angle, Length, Point3, Time

__all__ = ["ANGLE_COLUMNS", "POSITION_COLUMNS", "VesselSpec"]

#: Columns of a vessel's motion file: always t, x, y, z; roll, pitch, yaw all or none.
POSITION_COLUMNS = ("t", "x", "y", "z")
ANGLE_COLUMNS = ("roll", "pitch", "yaw")


class VesselSpec(Spec):
    """A rigid body (a vessel) carrying line ends of ``kind: vessel``, moved by a table or by
    a host program.

    Give ``table`` or ``file`` for a prescribed motion; neither, and the host moves it through
    ``tetherdyn.Mooring`` (its 6-DOF pose at each step; statics and runs without a host hold it
    at ``initial_pose``). Each row is a pose: the displacement (x, y, z) of the reference point
    from ``reference_point`` and the rotation about it by roll, pitch and yaw (bare numbers in
    degrees) in the order ``rotation`` names. Poses are interpolated linearly in time and held
    outside the table.
    """

    table: list[tuple[Time, Length, Length, Length, Angle, Angle, Angle]] | None = Field(
        None, description="Rows [t, x, y, z, roll, pitch, yaw], t strictly increasing.")
    file: str | None = Field(None, description="CSV file with a header row t,x,y,z (and "
                                               "roll,pitch,yaw, all three or none), relative "
                                               "to the case file (instead of `table`).")
    units: dict[str, str] | None = Field(
        None, description="Units of the file's columns, e.g. {t: s, x: ft, roll: rad}; "
                          "default: the case's unit system (angles in degrees).")
    reference_point: Point3 = Field(
        (0.0, 0.0, 0.0), description="Where the reference point rests (zero pose): the point "
                                     "x, y, z displace and roll, pitch, yaw turn about.")
    rotation: Literal["zyx", "xyz"] = Field(
        "zyx", description="Order of the rotations: zyx, R_z(yaw) R_y(pitch) R_x(roll) (as "
                           "buoy.initial_orientation; ship motions), or xyz, R_x(roll) "
                           "R_y(pitch) R_z(yaw) (MoorDyn's bodies).")
    initial_pose: tuple[Length, Length, Length, Angle, Angle, Angle] = Field(
        (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        description="Pose [x, y, z, roll, pitch, yaw] of a vessel the host moves (no table or "
                    "file) where statics and runs without a host hold it.")
    _arrays: tuple[np.ndarray, np.ndarray] | None = PrivateAttr(None)

    @model_validator(mode="after")
    def _read_and_check(self, info: ValidationInfo) -> VesselSpec:
        if self.table is not None and self.file is not None:
            raise PydanticCustomError("cross_field", "{msg}", {
                "path": "file", "msg": "give at most one of table or file (neither: the host "
                                       "moves the vessel)"})
        if self.table is None and self.file is None:
            self._arrays = (np.zeros(1), np.array([self.initial_pose], dtype=float))
            return self
        if any(v != 0.0 for v in self.initial_pose):
            raise PydanticCustomError("cross_field", "{msg}", {
                "path": "initial_pose", "msg": "only for a vessel the host moves (no table or "
                                               "file: the table's first row is the pose at "
                                               "t = 0)"})
        poses = np.zeros((0, 6))
        if self.table is not None:
            arr = np.array(self.table, dtype=float).reshape(-1, 7)
            t, poses = arr[:, 0], arr[:, 1:7]
            where = "table"
        else:
            assert self.file is not None
            header = header_of(self.file, info)
            angles = [c for c in ANGLE_COLUMNS if c in header]
            if angles and len(angles) < 3:
                missing = [c for c in ANGLE_COLUMNS if c not in header]
                raise PydanticCustomError("cross_field", "{msg}", {
                    "path": "file", "msg": f"columns {', '.join(angles)} without "
                                           f"{', '.join(missing)}: give roll, pitch and yaw, "
                                           "or none"})
            dims = {c: TIME if c == "t" else LENGTH for c in POSITION_COLUMNS}
            dims.update({c: ANGLE for c in angles})
            cols = file_columns(self.file, info, dims, self.units)  # type: ignore[arg-type]
            t = cols["t"]
            zero = np.zeros_like(t)
            poses = np.column_stack([cols[c] for c in POSITION_COLUMNS[1:]]
                                    + [cols.get(c, zero) for c in ANGLE_COLUMNS])
            where = "file"
        if t.size < 1:
            raise PydanticCustomError("cross_field", "{msg}", {
                "path": where, "msg": "at least one row [t, x, y, z, roll, pitch, yaw] (no "
                                      "table or file: the host moves the vessel)"})
        if np.any(np.diff(t) <= 0.0):
            raise PydanticCustomError("cross_field", "{msg}", {
                "path": where, "msg": "times must be strictly increasing"})
        self._arrays = (t, poses)
        return self

    @property
    def hosted(self) -> bool:
        """Whether the host moves the vessel (no table or file)."""
        return self.table is None and self.file is None

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """Times [s] (k,) and poses [x, y, z (m), roll, pitch, yaw (rad)] (k, 6); a vessel the
        host moves: its initial pose at t = 0."""
        assert self._arrays is not None
        return self._arrays
