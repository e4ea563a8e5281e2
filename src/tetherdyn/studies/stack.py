"""The sweep file: every case's results stacked along the varied keys, written as they arrive.

:class:`SweepWriter` creates a NetCDF4 file with one dimension per factor of the design (named
after its key, or ``case`` for a design table) and a coordinate per varied key (its SI values,
``units`` attribute, the values as written in ``given``). Each case that arrives is written at
once into its slice (:meth:`SweepWriter.add`) and the file is flushed, so only one case is in
memory at a time whatever the design's size:

* every output variable of the case's result (``docs/outputs.md``) becomes a variable over
  ``(*study dims, *its own dims)``; the result's own dimensions are unlimited here, so a case
  with fewer steps (a failed run) or fewer events is padded: NaN for floats, -1 for integers,
  ``""`` for text;
* the coordinates ``time`` and ``shape_time`` are shared when every case has the same time step,
  number of steps and line-shape interval; otherwise each case's own are ``case_time`` and
  ``case_shape_time`` over ``(*study dims, time)`` (and ``shape_time``);
* summary statistics over the run (:mod:`tetherdyn.analysis.statistics`: mean, standard
  deviation, minimum, maximum, significant double amplitude 4 sigma) of the motions
  (``heave_summary``, ...) and of the tension at each end of each line (``tension_summary``),
  along the dimension ``statistic``;
* the case's ``case_status`` (``pending`` until it has run, then its run's status, or
  ``failed``), ``case_message`` (how it ended, or why it failed), ``case_n_steps`` and
  ``case_file`` (its own result file, relative to the sweep file's folder).

The global attribute ``status`` is ``running`` until :meth:`SweepWriter.close`; then
``complete`` (every case reached its end), ``failed`` (some case failed) or ``interrupted``.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from tetherdyn.io.netcdf_lock import locked
from tetherdyn.studies.design import TABLE_DIM
from tetherdyn.studies.plan import StudyPlan

__all__ = ["PENDING", "STATISTICS", "SweepWriter", "sweep_attributes"]

#: Status of a case that has not run.
PENDING = "pending"
#: The summary statistics, in the order of the ``statistic`` dimension.
STATISTICS = ("mean", "std", "min", "max", "significant")
#: Title of a sweep file (how a re-run recognises one).
TITLE = "tetherdyn parameter sweep"
#: The coordinates of the results' time axes, stacked per case when the cases' differ.
TIME_AXES = {"time": "case_time", "shape_time": "case_shape_time"}
#: Largest HDF5 chunk along a result's own dimension.
MAX_CHUNK = 4096
_FILL_INT = -1


def sweep_attributes(plan: StudyPlan) -> dict[str, Any]:
    """The sweep file's global attributes (no wall-clock time: the same study gives the same
    file)."""
    from tetherdyn import __version__

    return {"Conventions": "CF-1.11", "title": TITLE, "source": f"tetherdyn {__version__}",
            "tetherdyn_version": __version__, "base_case_file": str(plan.base.source),
            "design": plan.design.to_json(), "dims": json.dumps(list(plan.design.dims)),
            "duration": "" if plan.duration is None else repr(plan.duration),
            "status": "running"}


def _nc_dtype(values: np.ndarray) -> tuple[Any, Any]:
    """The NetCDF type of ``values`` and its fill value."""
    kind = values.dtype.kind
    if kind in "USO":
        return str, None
    if kind == "b":
        return np.dtype("i1"), np.int8(_FILL_INT)
    if kind in "iu":
        return values.dtype, values.dtype.type(_FILL_INT)
    return values.dtype, values.dtype.type(np.nan)


def _coordinate_values(values: list[Any]) -> np.ndarray:
    """A coordinate's values as an array: integers, floats, else text (lists as JSON)."""
    if all(isinstance(v, int) and not isinstance(v, bool) for v in values):
        return np.asarray(values, dtype=np.int64)
    if all(isinstance(v, int | float) and not isinstance(v, bool) for v in values):
        return np.asarray(values, dtype=np.float64)
    return np.asarray([v if isinstance(v, str) else json.dumps(v) for v in values],
                      dtype=object)


class SweepWriter:
    """Write the sweep file of ``plan`` at ``path`` (replaced if it exists).

    Parameters
    ----------
    path : path
    plan : StudyPlan
    statistics_start : float, optional
        Start of the summary statistics' window [s] (default: the whole run).
    """

    @locked
    def __init__(self, path: str | Path, plan: StudyPlan,
                 statistics_start: float | None = None) -> None:
        import netCDF4

        self.path = Path(path)
        self.plan = plan
        self.dims = plan.design.dims
        self.statistics_start = statistics_start
        self._coord_len: dict[str, int] = {}
        self._counts: dict[str, int] = {}
        nc = netCDF4.Dataset(self.path, "w", format="NETCDF4")
        self._nc: Any = nc
        attrs = sweep_attributes(plan)
        attrs["statistics_window_start"] = ("" if statistics_start is None
                                            else repr(float(statistics_start)))
        nc.setncatts(attrs)
        self._define_design()
        self._define_status()

    # -- definition ------------------------------------------------------------------------

    def _define_design(self) -> None:
        nc = self._nc
        for f in self.plan.design.factors:
            nc.createDimension(f.dim, f.size)
            if f.dim == TABLE_DIM:
                v = nc.createVariable(TABLE_DIM, "i8", (TABLE_DIM,))
                v.setncatts({"long_name": "row of the design table"})
                v[:] = np.arange(f.size)
        for c in self.plan.coordinates:
            values = _coordinate_values(c.values)
            dtype, _ = _nc_dtype(values)
            v = nc.createVariable(c.key, dtype, (c.dim,))
            attrs = {"long_name": f"{c.key} of the case file (varied)"}
            if c.units is not None:
                attrs["units"] = c.units
            factor = next(f for f in self.plan.design.factors if f.dim == c.dim)
            if factor.dim != TABLE_DIM:
                attrs["given"] = json.dumps(list(factor.given))
            v.setncatts(attrs)
            v[:] = values
        nc.createDimension("statistic", len(STATISTICS))
        v = nc.createVariable("statistic", str, ("statistic",))
        v.setncatts({"long_name": "summary statistic over the run (std: population; "
                                  "significant: 4 std)"})
        v[:] = np.asarray(STATISTICS, dtype=object)

    def _define_status(self) -> None:
        nc = self._nc
        shape = self.plan.design.shape
        specs = (("case_status", str, "status of the case's run (pending: not run)"),
                 ("case_message", str, "how the case's run ended, or why it failed"),
                 ("case_file", str, "the case's own result file (relative to this file's "
                                    "folder)"),
                 ("case_n_steps", np.dtype("i4"), "time records of the case's run (0: none)"))
        for name, dtype, long_name in specs:
            v = nc.createVariable(name, dtype, self.dims,
                                  fill_value=None if dtype is str else False)
            v.setncatts({"long_name": long_name, **({"units": "1"} if dtype is not str else {})})
        nc.variables["case_status"][...] = np.full(shape, PENDING, dtype=object)
        nc.variables["case_message"][...] = np.full(shape, "", dtype=object)
        nc.variables["case_file"][...] = np.full(shape, "", dtype=object)
        nc.variables["case_n_steps"][...] = np.zeros(shape, dtype=np.int32)
        nc.sync()

    def _dim(self, name: str) -> None:
        if name not in self._nc.dimensions:
            self._nc.createDimension(name, None)

    def _var(self, name: str, dims: tuple[str, ...], values: np.ndarray,
             attrs: dict[str, Any], coordinate: bool = False) -> Any:
        """The variable ``name`` over ``dims``, created for ``values`` when first needed (a
        ``coordinate`` has no fill value: it is never padded)."""
        nc = self._nc
        if name in nc.variables:
            return nc.variables[name]
        for d in dims:
            self._dim(d)
        dtype, fill = _nc_dtype(values)
        if coordinate and dtype is not str:
            fill = False
        lead = len(dims) - values.ndim
        chunks = (*(1 for _ in range(lead)), *(max(1, min(n, MAX_CHUNK)) for n in values.shape))
        v = nc.createVariable(name, dtype, dims, fill_value=fill, chunksizes=chunks)
        v.setncatts({k: a for k, a in attrs.items() if not k.startswith("_")})
        return v

    # -- one case ------------------------------------------------------------------------

    def _shared_problem(self, ds: Any) -> str | None:
        """Why ``ds``'s shared coordinates (legs, ends, points; the time axes when shared)
        do not fit the ones written, else ``None``."""
        for d in ds.dims:
            if d not in ds.coords or (d in TIME_AXES and not self.plan.shared_time):
                continue
            n_old = self._coord_len.get(d, 0)
            if not n_old:
                continue
            new = np.asarray(ds[d].values)
            old = np.asarray(self._nc.variables[d][:n_old])
            n = min(n_old, new.size)
            same = (np.array_equal(old[:n].astype(str), new[:n].astype(str))
                    if new.dtype.kind in "USO" else np.array_equal(old[:n], new[:n]))
            if not same:
                return (f"its {d} coordinate differs from the other cases' (the sweep stacks "
                        f"results on one {d} axis)")
        return None

    def _write_shared(self, ds: Any) -> None:
        for d in ds.dims:
            if d not in ds.coords or (d in TIME_AXES and not self.plan.shared_time):
                continue
            new = np.asarray(ds[d].values)
            n_old = self._coord_len.get(d, 0)
            if new.size > n_old:
                v = self._var(d, (d,), new, dict(ds[d].attrs), coordinate=True)
                v[n_old:new.size] = new[n_old:].astype(object) if new.dtype.kind in "US" \
                    else new[n_old:]
                self._coord_len[d] = new.size

    def _put(self, name: str, index: tuple[int, ...], dims: tuple[str, ...],
             values: np.ndarray, attrs: dict[str, Any]) -> None:
        if values.size == 0:
            return
        v = self._var(name, (*self.dims, *dims), values, attrs)
        if values.dtype.kind in "US":
            values = values.astype(object)
        elif values.dtype.kind == "b":
            values = values.astype(np.int8)
        v[(*index, *(slice(0, n) for n in values.shape))] = values

    def _put_summary(self, ds: Any, index: tuple[int, ...]) -> None:
        from tetherdyn.analysis.statistics import motion_statistics, tension_statistics

        start = self.statistics_start

        def row(s: Any) -> np.ndarray:
            return np.asarray([s.mean, s.std, s.min, s.max, s.significant])

        for s in motion_statistics(ds, start=start):
            self._put(f"{s.name}_summary", index, ("statistic",), row(s),
                      {"long_name": f"summary statistics of {s.name} over the run",
                       "units": s.units})
        rows = tension_statistics(ds, start=start)
        if rows:
            shape = (ds.sizes["leg"], ds.sizes["end"], len(STATISTICS))
            table = np.asarray([row(s) for s in rows]).reshape(shape)
            self._put("tension_summary", index, ("leg", "end", "statistic"), table,
                      {"long_name": "summary statistics of the tension at the line end over "
                                    "the run", "units": rows[0].units})

    def add(self, index: Sequence[int], ds: Any, status: str, message: str, n_steps: int,
            file: str = "") -> str:
        """Write one case: its result ``ds`` (``None``: it has none) and how it ended.

        ``ds`` is read into memory first (a no-op for :func:`tetherdyn.io.netcdf.open_result`'s
        Datasets): a file behind it is read by xarray under its own lock, which the writing
        then holds (:mod:`tetherdyn.io.netcdf_lock`).

        Returns
        -------
        str
            The status recorded: ``status``, or ``failed`` when the result does not fit the
            sweep's shared coordinates (the reason is then the case's message).
        """
        return self._add(index, None if ds is None else ds.load(), status, message, n_steps,
                         file)

    @locked
    def _add(self, index: Sequence[int], ds: Any, status: str, message: str, n_steps: int,
             file: str) -> str:
        idx = tuple(int(i) for i in index)
        if ds is not None:
            problem = self._shared_problem(ds)
            if problem is not None:
                status, message, ds = "failed", problem, None
        if ds is not None:
            self._write_shared(ds)
            for name, var in ds.data_vars.items():
                self._put(name, idx, tuple(var.dims), np.asarray(var.values), dict(var.attrs))
            if not self.plan.shared_time:
                for axis, name in TIME_AXES.items():
                    if axis in ds.coords:
                        self._put(name, idx, (axis,), np.asarray(ds[axis].values),
                                  dict(ds[axis].attrs))
            self._put_summary(ds, idx)
        nc = self._nc
        nc.variables["case_status"][idx] = status
        nc.variables["case_message"][idx] = message
        nc.variables["case_file"][idx] = file
        nc.variables["case_n_steps"][idx] = np.int32(n_steps)
        self._counts[status] = self._counts.get(status, 0) + 1
        nc.sync()
        return status

    @locked
    def close(self, status: str, attrs: dict[str, Any] | None = None) -> None:
        """Set the sweep's ``status`` and counts, and close the file."""
        if self._nc is None:
            return
        nc = self._nc
        counts = {k: int(n) for k, n in sorted(self._counts.items())}
        n_done = sum(counts.values())
        nc.setncatts({"case_counts": json.dumps({**counts,
                                                 PENDING: self.plan.design.size - n_done}),
                      **(attrs or {})})
        nc.setncattr("status", status)
        nc.sync()
        nc.close()
        self._nc = None
