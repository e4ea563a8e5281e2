"""How far a sweep is: cases done, running and failed, and the time left (:class:`SweepProgress`).

The time left is the cases still to run divided by the rate at which this run has finished
cases (finished cases per wall second since the first task was sent), so it accounts for the
workers running side by side and for their start-up; cases skipped because an earlier run
completed them count as done but not in the rate.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["CaseOutcome", "SweepProgress", "clock"]


def clock(seconds: float) -> str:
    """``4:05``, ``1:04:05``: a duration as minutes and seconds, with hours from one hour."""
    h, rest = divmod(max(0, round(seconds)), 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


@dataclass(frozen=True)
class CaseOutcome:
    """How one case ended.

    Attributes
    ----------
    index : tuple of int
        Its level per dimension of the study.
    description : str
        Its varied values (``environment.waves.height=2 ft, ...``).
    status : str
        Its run's status (``complete``, ``complete_unconverged``, ``failed``, ...).
    message : str
        How it ended, or why it failed.
    n_steps : int
        Time records of its run.
    wall_time : float
        Its run's wall time on the worker [s] (0 for a case skipped as done).
    skipped : bool
        An earlier run completed it: it was not run again.
    """

    index: tuple[int, ...]
    description: str
    status: str
    message: str
    n_steps: int
    wall_time: float = 0.0
    skipped: bool = False


@dataclass
class SweepProgress:
    """The counts of a sweep.

    Attributes
    ----------
    total : int
        Cases in the study.
    skipped : int
        Cases completed by an earlier run (not run again).
    started : float
        ``time.perf_counter()`` when the first case was sent [s].
    done, failed, running : int
        Cases completed (skipped ones included), failed, running now.
    """

    total: int
    skipped: int = 0
    started: float = 0.0
    done: int = 0
    failed: int = 0
    running: int = 0

    def finish(self, ok: bool, skipped: bool = False) -> None:
        """Count one finished case (``skipped``: completed by an earlier run)."""
        if ok:
            self.done += 1
        else:
            self.failed += 1
        if skipped:
            self.skipped += 1

    def remaining(self, now: float) -> float | None:
        """Wall time left [s]; ``None`` before this run has finished a case."""
        finished = self.done + self.failed - self.skipped
        left = self.total - self.done - self.failed
        if left <= 0:
            return 0.0
        if finished <= 0 or now <= self.started:
            return None
        return left * (now - self.started) / finished

    def line(self, now: float) -> str:
        """``4/6 done, 2 running, 0 failed, 0:12 left``."""
        left = self.remaining(now)
        return (f"{self.done}/{self.total} done, {self.running} running, {self.failed} failed, "
                f"{clock(left) if left is not None else '-:--'} left")
