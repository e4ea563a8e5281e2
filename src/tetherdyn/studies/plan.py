"""Every case of a study built and validated before anything runs: :func:`plan_study`.

A study starts from a case file (:class:`BaseCase`: its parsed data, not the validated case, so
that a varied value is read exactly as the file would read it). :func:`case_data` sets a case's
varied keys (:func:`tetherdyn.studies.keys.with_value`); :func:`plan_study` validates every case
of the design as ``tetherdyn check`` would, plans its time steps
(:func:`tetherdyn.io.runner.plan_time`) and raises one :class:`~tetherdyn.io.errors.CaseError`
listing every problem, each with the case it was found in. Only small facts are kept per case
(its digest), so a large design does not hold its cases in memory.

A case's **digest** (:func:`case_digest`) is the SHA-256 of its resolved text (the ``case``
attribute of its result file), its time window and the tetherdyn version: two cases with the
same digest give the same result file, so a completed case is found again by it on a re-run
(``tetherdyn sweep`` resumes) whatever the design's order.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tetherdyn.io.errors import CaseError
from tetherdyn.studies.design import Design
from tetherdyn.studies.keys import key_quantity, with_value

if TYPE_CHECKING:  # pragma: no cover
    from tetherdyn.io.runner import TimeWindow
    from tetherdyn.model.case import Case

__all__ = ["BaseCase", "Coordinate", "StudyPlan", "base_case", "case_at", "case_data",
           "case_digest", "plan_study"]

#: Problems a failed validation lists before "... and N more".
MAX_LISTED = 20


@dataclass(frozen=True)
class BaseCase:
    """The case file a study varies.

    Attributes
    ----------
    data : dict
        The file's parsed YAML.
    source : Path
        The file.
    """

    data: dict[str, Any]
    source: Path

    @property
    def base_dir(self) -> Path:
        """Folder against which the case's relative paths resolve."""
        return self.source.resolve().parent


def base_case(case: Any) -> BaseCase:
    """The :class:`BaseCase` of a case file path, a bundled example's name, or a loaded
    :class:`~tetherdyn.model.case.Case` (read again from its file).

    Raises
    ------
    CaseError
        The file cannot be read, is not a mapping, is a MoorDyn input file (convert it to a
        case first), or the case has no file.
    """
    from tetherdyn.io.case import read_case_data, resolve_case_path
    from tetherdyn.io.moordyn_deck import is_moordyn_deck
    from tetherdyn.model.case import Case

    if isinstance(case, Case):
        if case.source is None:
            raise CaseError(["CASE: a study varies a case file's keys; this case has no file "
                             "(load it with tetherdyn.load_case, or give its path)"])
        path = case.source
    else:
        path = resolve_case_path(case)
    if is_moordyn_deck(path):
        raise CaseError([f"CASE: {path}: a MoorDyn input file; a study varies a case file's "
                         "keys: convert it first (tetherdyn convert DECK -o case.yaml)"])
    data = read_case_data(path)
    if not isinstance(data, dict):
        raise CaseError([f"CASE: {path}: a case file must be a mapping"], source=str(path))
    return BaseCase(data, Path(path).resolve())


def case_data(base: BaseCase, values: Sequence[tuple[Any, Any]]) -> dict[str, Any]:
    """The parsed data of ``base`` with each ``(key, value)`` of ``values`` set."""
    data = base.data
    for key, value in values:
        data = with_value(data, key, value)
    return data


def case_at(base: BaseCase, design: Design, index: Sequence[int]) -> Case:
    """The validated case at ``index`` of ``design`` (its source: the base case's file).

    Raises
    ------
    CaseError
        The case the values make is invalid.
    """
    from tetherdyn.io.case import validate_case

    data = case_data(base, design.values(index))
    case = validate_case(data, base_dir=base.base_dir, source=str(base.source))
    return case.with_source(base.source)


def case_digest(case: Case, window: TimeWindow) -> str:
    """The SHA-256 (hex) of the case's resolved text, its time window and the version."""
    from tetherdyn import __version__
    from tetherdyn.io.runner import case_text

    head = json.dumps([__version__, window.time_step, window.n_steps])
    return hashlib.sha256((head + "\n" + case_text(case)).encode("utf-8")).hexdigest()


@dataclass
class Coordinate:
    """The values one varied key takes along its factor's dimension.

    Attributes
    ----------
    key : str
        The key path.
    dim : str
        The dimension it lies along.
    values : list
        Per level, the value in SI as the validated case holds it (``None`` until seen).
    units : str or None
        Its SI unit (UDUNITS), ``None`` for names and counts.
    """

    key: str
    dim: str
    values: list[Any]
    units: str | None = None


@dataclass
class StudyPlan:
    """The validated cases of a study.

    Attributes
    ----------
    design : Design
    base : BaseCase
    digests : list of str
        Per case (flat C order of :meth:`Design.indices`), :func:`case_digest`.
    coordinates : list of Coordinate
        Every varied key's values, factor by factor.
    windows : set of tuple
        The distinct ``(time step [s], steps, line-shape interval [s])`` of the cases: one
        means the cases share their time axes.
    duration : float or None
        The simulated time asked for (``--duration``) [s], else each case's own.
    notes : list of str
        How durations were rounded to whole steps.
    """

    design: Design
    base: BaseCase
    digests: list[str]
    coordinates: list[Coordinate]
    windows: set[tuple[float, int, float]] = field(default_factory=set)
    duration: float | None = None
    notes: list[str] = field(default_factory=list)

    @property
    def shared_time(self) -> bool:
        """Every case has the same time steps and line-shape times."""
        return len(self.windows) <= 1


def _shape_interval(case: Case, window: TimeWindow) -> float:
    """The line-shape interval of a run (as :func:`tetherdyn.io.runner.run` sets it) [s]."""
    from tetherdyn.io.runner import DEFAULT_SNAPSHOTS

    interval = getattr(case.output, "interval", None) if case.output is not None else None
    return float(interval) if interval else max(window.time_step,
                                                window.duration / DEFAULT_SNAPSHOTS)


def _record(plan: StudyPlan, case: Case, index: Sequence[int]) -> None:
    """Note the SI value of every varied key of ``case`` at its level."""
    k = 0
    for f, level in zip(plan.design.factors, index, strict=True):
        for key in f.keys:
            c = plan.coordinates[k]
            k += 1
            if c.values[level] is None:
                value, units = key_quantity(case, key)
                c.values[level] = value
                if units is not None:
                    c.units = units


def _problems(found: dict[str, tuple[int, str]]) -> list[str]:
    """One line per distinct problem, with the first case it was found in."""
    out = []
    for message, (n, where) in found.items():
        also = f" and {n - 1} more case{'s' if n > 2 else ''}" if n > 1 else ""
        out.append(f"{message} (case {where}{also})")
    if len(out) > MAX_LISTED:
        out = [*out[:MAX_LISTED], f"... and {len(out) - MAX_LISTED} more problems"]
    return out


def plan_study(base: BaseCase, design: Design, *, duration: float | str | None = None,
               option: str = "--duration") -> StudyPlan:
    """Validate every case of ``design`` and plan its time steps.

    Parameters
    ----------
    base : BaseCase
    design : Design
    duration : float or str, optional
        Simulated time of every case [s], or text with units (``"10 s"``; a bare number in
        the case's unit system); default each case's ``solver.duration``.
    option : str
        What the caller calls ``duration``, for messages.

    Raises
    ------
    CaseError
        Every problem of every case, each with the case's varied values.
    """
    from tetherdyn.io.runner import plan_time
    from tetherdyn.model.units import TIME, to_si

    t_end: float | None = None
    if duration is not None:
        from pydantic_core import PydanticCustomError

        try:
            t_end = to_si(duration, TIME, str(base.data.get("units", "SI")))
        except PydanticCustomError as exc:
            raise CaseError([f"{option}: {duration!r}: {exc.message()}"]) from None
    coords = [Coordinate(k.text, f.dim, [None] * f.size) for f in design.factors
              for k in f.keys]
    plan = StudyPlan(design, base, [], coords, duration=t_end)
    found: dict[str, tuple[int, str]] = {}
    notes: set[str] = set()
    for index in design.indices():
        try:
            case = case_at(base, design, index)
            window = plan_time(case, None, t_end, names=("--dt", option), by="`tetherdyn sweep`")
            _record(plan, case, index)
        except CaseError as exc:
            plan.digests.append("")
            for m in exc.messages:
                n, where = found.get(m, (0, design.describe(index)))
                found[m] = (n + 1, where)
            continue
        if window.note:
            notes.add(window.note)
        plan.digests.append(case_digest(case, window))
        plan.windows.add((window.time_step, window.n_steps, _shape_interval(case, window)))
    if found:
        raise CaseError(_problems(found), source=str(base.source))
    plan.notes = sorted(notes)
    return plan
