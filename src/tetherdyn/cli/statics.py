"""``tetherdyn statics CASE [-o shape.csv]``: static equilibrium of each line of a case.

Each line is solved on its own (:func:`tetherdyn.cable.solve_line_statics`) between its ends at
t = 0: anchors and fixed points where they are, moving ends at their t = 0 position, force ends
with their force, and ends on the buoy at the buoy's **initial** attachment points (the buoy is
held where the case puts it; its own equilibrium is not solved here). Waves are off; the
current loads the lines.

Printed per line: the force the line exerts on each end's attachment (vector and magnitude, in
N and, for a US case, also in lbf), the touchdown point, the Newton iterations. The shape
(s, x, y, z, tension at the output points, SI) goes to one CSV file with a ``line`` column.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from tetherdyn.cli._common import CASE_HELP, echo_err, ensure_parent, load

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np

    from tetherdyn.cable import LineStatics
    from tetherdyn.model.case import Case
    from tetherdyn.model.compile import CompiledLine

#: Exit code when a line's statics does not converge.
EXIT_NOT_CONVERGED = 1


@dataclass(frozen=True)
class LineResult:
    """Statics of one line of a case.

    Attributes
    ----------
    index : int
        Position of the line in ``lines``.
    line : CompiledLine
        The compiled line.
    statics : LineStatics
        The solution (SI).
    """

    index: int
    line: CompiledLine
    statics: LineStatics


def solve_statics(case: Case) -> list[LineResult]:
    """Static equilibrium of every line of ``case`` (SI).

    Raises
    ------
    CaseError
        A physics input error, with the line's key path (``lines[0].length: ...``).
    """
    from tetherdyn.cable import solve_line_statics
    from tetherdyn.errors import InputError
    from tetherdyn.io.case import build_environment
    from tetherdyn.io.errors import CaseError
    from tetherdyn.model.checks import format_input_error
    from tetherdyn.model.compile import compile_lines, compile_seabed, compile_solver

    env = build_environment(case)
    seabed = compile_seabed(case)
    settings = compile_solver(case)
    src = None if case.source is None else str(case.source)
    try:
        lines = compile_lines(case)
    except InputError as exc:
        raise CaseError([format_input_error(exc)], source=src) from None
    out = []
    for i, ln in enumerate(lines):
        try:
            st = solve_line_statics(ln.line_type, ln.length, env, ln.start, ln.end,
                                    n_points=ln.n_points, seabed=seabed,
                                    tol=settings.statics_tolerance,
                                    max_iter=settings.statics_max_iterations,
                                    guess=settings.statics_guess)
        except InputError as exc:
            field = exc.field if exc.field.startswith("lines[") else f"lines[{i}].{exc.field}"
            raise CaseError([format_input_error(InputError(field, exc.value, exc.allowed))],
                            source=src) from None
        out.append(LineResult(i, ln, st))
    return out


def _vec(v: np.ndarray, unit: float) -> str:
    return "(" + ", ".join(f"{x / unit + 0.0:.7g}" for x in v) + ")"


def _end_lines(label: str, f: np.ndarray, t: float, us: bool, n_per_lbf: float) -> list[str]:
    horiz = math.hypot(f[0], f[1])
    out = [f"  {label}: tension {t:.7g} N; force on the attachment {_vec(f, 1.0)} N "
           f"(horizontal {horiz:.7g} N)"]
    if us:
        pad = " " * (len(label) + 2)
        out.append(f"  {pad}= {t / n_per_lbf:.7g} lbf; {_vec(f, n_per_lbf)} lbf "
                   f"(horizontal {horiz / n_per_lbf:.7g} lbf)")
    return out


def touchdown_point(st: LineStatics) -> np.ndarray | None:
    """Position [m] at the touchdown arc length (``None`` if the line does not touch down)."""
    import numpy as np

    if not math.isfinite(st.touchdown_s):
        return None
    s = st.node_s if st.node_s.size else st.s
    y = st.node_state[:, 0:3] if st.node_s.size else st.position
    return np.array([np.interp(st.touchdown_s, s, y[:, k]) for k in range(3)])


def report(case: Case, results: list[LineResult]) -> str:
    """The text ``tetherdyn statics`` prints."""
    import numpy as np

    from tetherdyn.model.units import FORCE, LENGTH, to_si

    us = case.units == "US"
    n_per_lbf, m_per_ft = to_si(1.0, FORCE, "US"), to_si(1.0, LENGTH, "US")
    out = [f"case: {case.name or (case.source.stem if case.source else '')}  "
           f"({len(results)} line{'s' if len(results) != 1 else ''}; forces the line exerts on "
           "its attachments, SI" + (", and US on the next line)" if us else ")")]
    depth = case.environment.depth
    for r in results:
        st, spec = r.statics, case.lines[r.index]
        state = "converged" if st.converged else "NOT CONVERGED"
        out.append(f"line '{r.line.name}' (lines[{r.index}], L = {r.line.length:.6g} m, "
                   f"{r.line.n_points} points): {state} in {st.iterations} Newton iterations "
                   f"(residual {st.residual:.2g})")
        out += _end_lines(f"start ({spec.start.kind})", st.end_force_start, st.tension[0],
                          us, n_per_lbf)
        out += _end_lines(f"end ({spec.end.kind})", st.end_force_end, st.tension[-1], us,
                          n_per_lbf)
        p = touchdown_point(st)
        if case.environment.seabed is None:
            td = "no seabed contact modelled (environment.seabed not given)"
            if float(np.min(st.position[:, 2])) < -depth:
                td += f"; WARNING: the line goes below the bottom (z = -{depth:g} m)"
        elif p is None:
            lowest = float(np.min(st.position[:, 2]))
            td = "none (the line does not change contact with the seabed)"
            td += f"; lowest point z = {lowest:.6g} m"
        else:
            us_p = f"  [{_vec(p, m_per_ft)} ft]" if us else ""
            td = (f"s = {st.touchdown_s:.6g} m from the start, at {_vec(p, 1.0)} m{us_p}")
        out.append(f"  touchdown: {td}")
    return "\n".join(out)


def write_shape_csv(path: Path, results: list[LineResult]) -> None:
    """Shapes of every line in one CSV file (SI, a ``line`` column, units in the header)."""
    with ensure_parent(path).open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["line", "s [m]", "x [m]", "y [m]", "z [m]", "tension [N]"])
        for r in results:
            st = r.statics
            for i in range(st.s.size):
                w.writerow([r.line.name, f"{st.s[i]:.10g}",
                            *(f"{v:.10g}" for v in st.position[i]), f"{st.tension[i]:.10g}"])


def statics(
    case: Annotated[str, typer.Argument(help=CASE_HELP)],
    output: Annotated[Path | None, typer.Option(
        "--output", "-o", help="Write the shapes (line, s, x, y, z, tension; SI) to this CSV.")]
    = None,
) -> None:
    """Static equilibrium of each line: end forces, touchdown, shape (buoy held at its initial
    position)."""
    from tetherdyn.io.errors import CaseError

    c = load(case)
    if not c.lines:
        raise CaseError(["lines: []: the case has no lines to solve"],
                        source=None if c.source is None else str(c.source))
    results = solve_statics(c)
    typer.echo(report(c, results))
    if output is not None:
        write_shape_csv(output, results)
        typer.echo(f"wrote {output}")
    bad = [r.line.name for r in results if not r.statics.converged]
    if bad:
        echo_err(f"error: statics did not converge for line(s) {', '.join(bad)}")
        raise typer.Exit(EXIT_NOT_CONVERGED)


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("statics")(statics)
