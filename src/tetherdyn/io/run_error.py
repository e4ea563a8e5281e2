"""The time-step error estimate of a case's run (``solver.error_estimate``), added to its file.

After a run completes, :func:`add_error_estimate` runs the same case at twice the time step (in
memory, no file) and compares the two at the times they share
(:func:`tetherdyn.coupling.error_estimate.richardson_pair`): the largest differences of the
position of G [m], of the orientation [rad] and of the end tensions [N] go to the file's
attributes ``error_estimate_*`` and to its status message (docs/outputs.md); a run of lines
without a buoy has the tensions' only.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace
from typing import Any

__all__ = ["add_error_estimate"]


def _fine_run(ds: Any) -> SimpleNamespace:
    """The arrays of a result dataset that the Richardson pair compares (no position and
    orientation without a buoy)."""
    buoy = "position" in ds.data_vars
    return SimpleNamespace(time=ds["time"].values,
                           position=ds["position"].values if buoy else None,
                           quaternion=ds["quaternion"].values if buoy else None,
                           tension=ds["tension_vector"].values)


def _coarse_run(prep: Any, dt: float, duration: float) -> Any:
    """The run of ``prep`` at time step ``dt`` [s] over ``duration`` [s], in memory: a coupled
    run's :class:`~tetherdyn.coupling.results.CoupledRun`, or for lines without a buoy their
    times, end tensions and status."""
    import numpy as np

    from tetherdyn.coupling.scaffold import collect_run
    from tetherdyn.io.lines_run import PreparedLines, prepare_lines, run_lines
    from tetherdyn.model.simulation import coupled_runner

    if isinstance(prep, PreparedLines):  # lines alone
        chunks: list[dict[str, Any]] = []
        coarse = prepare_lines(prep.mooring.case, dt)
        summ = run_lines(coarse, duration, duration, chunks.append)
        coarse.mooring.close()
        return SimpleNamespace(time=np.concatenate([c["time"] for c in chunks]),
                               position=None, quaternion=None, status=summ.status,
                               tension=np.concatenate([c["tension"] for c in chunks]))
    options = replace(prep.options, shape_interval=duration)
    return collect_run(coupled_runner(prep.settings), prep.system, dt, duration, options,
                       prep.initial, None)


def add_error_estimate(prep: Any, ds: Any, out: Path, message: str, stop: Any) -> str:
    """Run ``prep`` (:class:`tetherdyn.model.simulation.PreparedRun`, or
    :class:`tetherdyn.io.lines_run.PreparedLines`) at twice the step of the
    completed result ``ds`` written to ``out``, write the estimate's attributes and the status
    message into ``out``, and return the new message (with why, if no estimate was made)."""
    from tetherdyn.coupling.error_estimate import richardson_pair
    from tetherdyn.errors import ConvergenceError, InputError
    from tetherdyn.io.netcdf import update_attributes
    from tetherdyn.io.signals import StopRequested

    fine = _fine_run(ds)
    n = fine.time.size - 1
    if n < 2:
        return f"{message}; no error estimate: fewer than 2 steps"
    dt = float(fine.time[1] - fine.time[0])
    try:
        with stop.interruptible():
            coarse = _coarse_run(prep, 2.0 * dt, (n // 2) * 2.0 * dt)
    except (StopRequested, KeyboardInterrupt):
        text = f"{message}; error estimate interrupted"
    except (InputError, ConvergenceError, ValueError, ArithmeticError) as exc:
        text = f"{message}; no error estimate: the run at 2 dt failed ({exc})"
    else:
        est = richardson_pair(fine, coarse)
        text = f"{message}; {est.describe()}"
        update_attributes(out, est.attributes())
    update_attributes(out, {"status_message": text})
    return text
