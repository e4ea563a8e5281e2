"""A coupled run of a case, written to NetCDF as it goes and read back: :func:`run`.

``tetherdyn run`` and ``tetherdyn.run`` (Python) both go through :func:`run`: the case is
compiled and its initial state found (:func:`tetherdyn.model.simulation.prepare_run`), the
coupled loop the case's ``solver.formulation`` selects runs block by block, every block is
appended to the NetCDF file as it comes (:class:`tetherdyn.io.netcdf.ResultWriter`), and the
file is read back into memory (:func:`tetherdyn.io.netcdf.open_result`). Without an output file
the run writes to a temporary one, removed once it has been read: the results are the same
numbers either way.

A numerical failure inside the loop and Ctrl-C end the run early without raising: the result
holds the steps computed before, with status ``failed`` or ``interrupted``.
"""

from __future__ import annotations

import contextlib
import json
import tempfile
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tetherdyn.errors import ConvergenceError, InputError
from tetherdyn.io.case import build_environment, load_case
from tetherdyn.io.errors import CaseError
from tetherdyn.model.case import Case
from tetherdyn.model.result import COMPLETE, FAILED, INTERRUPTED, global_attributes
from tetherdyn.model.units import TIME, to_si

__all__ = ["DEFAULT_SNAPSHOTS", "CaseRun", "case_text", "run", "time_window"]

#: Line shapes stored over a run when the case gives no output interval.
DEFAULT_SNAPSHOTS = 100


@dataclass(frozen=True)
class CaseRun:
    """A coupled run of a case: its results and how it ended.

    Attributes
    ----------
    dataset : xarray.Dataset
        Every output variable (``docs/outputs.md``: ``time``, ``surge`` ... ``yaw``,
        ``tension`` per leg and end, line shapes over ``shape_time``, events), in memory, as
        the NetCDF file holds them; ``dataset.attrs["status"]`` is :attr:`status`.
    status : str
        ``"complete"``, ``"failed"`` (a numerical failure; the steps before it are kept) or
        ``"interrupted"`` (Ctrl-C).
    message : str
        The solver's account of the run, or why it stopped.
    n_steps : int
        Time records written (t = 0 included).
    path : Path or None
        The NetCDF file written (``None``: the run had no output file).
    """

    dataset: Any
    status: str
    message: str
    n_steps: int
    path: Path | None

    @property
    def success(self) -> bool:
        """The run reached its end time."""
        return self.status == COMPLETE


def case_text(case: Case) -> str:
    """The resolved case (SI) as YAML, for the result file's ``case`` attribute."""
    import yaml

    return yaml.safe_dump(case.resolved_with_units(), sort_keys=False, allow_unicode=True,
                          width=100)


def _seconds(value: float | str | None, name: str, case: Case) -> float | None:
    """A time given as seconds or as a string with units (``"2 min"``), in s."""
    if value is None or isinstance(value, int | float):
        return None if value is None else float(value)
    from pydantic_core import PydanticCustomError

    try:
        return to_si(value, TIME, case.units)
    except PydanticCustomError as exc:
        raise CaseError([f"{name}: {value!r}: {exc.message()}"]) from None


def time_window(case: Case, time_step: float | None = None, duration: float | None = None, *,
                names: tuple[str, str] = ("time_step=", "duration="),
                by: str = "tetherdyn.run") -> tuple[float, float]:
    """The time step and the simulated time [s] of a run: the arguments, else the case's.

    ``names`` are what the caller calls the two arguments and ``by`` what it is, for the
    messages (``("--dt", "--duration")`` and ``"`tetherdyn run`"`` on the command line).

    Raises
    ------
    CaseError
        Neither the arguments nor ``solver`` give a value, or the duration is shorter than one
        step.
    """
    step = case.solver.time_step if time_step is None else time_step
    t_end = case.solver.duration if duration is None else duration
    if step is None or t_end is None:
        missing = "solver.time_step" if step is None else "solver.duration"
        raise CaseError([f"{missing}: required by {by} (or give {names[0]} / {names[1]})"])
    if not (step > 0.0 and t_end >= step):
        raise CaseError([f"{names[1].rstrip('=')}: {t_end:g} s: must be at least one time "
                         f"step ({step:g} s)"])
    return float(step), float(t_end)


def run(
    case: Case | str | Path,
    *,
    duration: float | str | None = None,
    time_step: float | str | None = None,
    output: str | Path | None = None,
    on_chunk: Callable[[dict[str, Any]], None] | None = None,
) -> CaseRun:
    """Run the coupled buoy-mooring simulation of a case.

    Parameters
    ----------
    case : Case, str or Path
        A validated case (:func:`tetherdyn.io.case.load_case`), or a case file's path or a
        bundled example's name, loaded first.
    duration, time_step : float or str, optional
        Simulated time and time step, overriding ``solver.duration`` and ``solver.time_step``:
        seconds, or a string with units (``"2 min"``).
    output : str or Path, optional
        NetCDF file to write (its folder is created). Default: none kept (the results are
        returned in memory only).
    on_chunk : callable, optional
        Called with every block of the coupled loop (a dict of arrays, keys
        :data:`tetherdyn.coupling.CHUNK_KEYS`) once it is written, e.g. to show progress.

    Returns
    -------
    CaseRun
        The results as an :class:`xarray.Dataset` and how the run ended.

    Raises
    ------
    CaseError
        Invalid input: the case has no buoy, a line cannot be coupled, no time step or
        duration, or the static equilibrium it starts from did not converge.
    """
    c = case if isinstance(case, Case) else load_case(case)
    step, t_end = time_window(c, _seconds(time_step, "time_step", c),
                              _seconds(duration, "duration", c))
    from tetherdyn.io.netcdf import ResultWriter, open_result
    from tetherdyn.model.simulation import coupled_runner, prepare_run
    from tetherdyn.model.system import result_layout

    source = None if c.source is None else str(c.source)
    env = build_environment(c)
    try:
        prep = prepare_run(c, env)
    except InputError as exc:
        if isinstance(exc, CaseError):
            raise
        raise CaseError([f"{exc.field}: {exc.value!r}: {exc.allowed}"], source=source) from None
    except ConvergenceError as exc:
        raise CaseError([str(exc)], source=source) from None
    system, s = prep.system, prep.settings
    interval = getattr(c.output, "interval", None) if c.output is not None else None
    shape_interval = float(interval) if interval else max(step, t_end / DEFAULT_SNAPSHOTS)
    name = c.name or (c.source.stem if c.source else "")
    settings: dict[str, Any] = {"time_step": step, "duration": t_end,
                                "shape_interval": shape_interval,
                                "initial_state": s.initial_state, **prep.coupling}
    attrs = global_attributes(case_text(c), name=name,
                              extra={"settings": json.dumps(settings, sort_keys=True)})
    with contextlib.ExitStack() as stack:
        if output is None:
            folder = stack.enter_context(tempfile.TemporaryDirectory(prefix="tetherdyn-"))
            out = Path(folder) / "run.nc"
        else:
            out = Path(output)
            out.parent.mkdir(parents=True, exist_ok=True)
        writer = ResultWriter(out, result_layout(system), attrs)

        def chunk_written(chunk: dict[str, Any]) -> None:
            writer.append(chunk)
            if on_chunk is not None:
                on_chunk(chunk)

        status, message = COMPLETE, ""
        try:
            summ: Any = coupled_runner(s)(system, step, t_end, shape_interval=shape_interval,
                                          initial=prep.initial, on_chunk=chunk_written,
                                          **prep.coupling)
            message = str(summ.message)
            if int(summ.status) != 0:
                status = FAILED
        except KeyboardInterrupt:
            status, message = INTERRUPTED, "interrupted by the user"
        except (ValueError, ZeroDivisionError, FloatingPointError) as exc:
            # raised inside a compiled kernel (e.g. a diverged buoy reaching below the seabed):
            # the blocks already written stay in the file, which is marked failed
            t_last = writer.n_steps * step
            status = FAILED
            message = (f"stopped near t = {t_last:.6g} s: {exc} (the simulated state diverged; "
                       "the steps before are in the file)")
        except BaseException:
            writer.close(FAILED)
            raise
        writer.close(status)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the status is in the result
            ds = open_result(out)
    return CaseRun(ds, status, message, writer.n_steps, None if output is None else out)
