"""``tetherdyn waves CASE --at X,Y,Z --duration S``: the sea of a case at one point."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from tetherdyn.cli._common import CASE_HELP, ensure_parent, load, quantity_option

if TYPE_CHECKING:  # pragma: no cover
    from tetherdyn.analysis.spectra import Spectrum
    from tetherdyn.analysis.wave_point import WavePointSeries
    from tetherdyn.model.case import Case

#: Samples per characteristic wave period for the default time step.
SAMPLES_PER_PERIOD = 40
#: Most samples of a series (10^7: about 0.6 GB for its time, elevation, velocity and
#: acceleration in float64).
MAX_SAMPLES = 10**7


def _period(case: Case) -> float | None:
    from tetherdyn.model.environment import (
        AiryWaves,
        JonswapSea,
        PiersonMoskowitzSea,
        Stokes5Waves,
        StreamFunctionWaves,
    )

    w = case.environment.waves
    if isinstance(w, AiryWaves | StreamFunctionWaves | Stokes5Waves):
        return w.period
    if isinstance(w, JonswapSea | PiersonMoskowitzSea):
        return w.tp
    return None


def _point(text: str, system: str) -> tuple[float, float, float]:
    from tetherdyn.io.errors import CaseError
    from tetherdyn.model.units import LENGTH

    parts = [p.strip() for p in text.split(",")]
    if len(parts) != 3:
        raise CaseError([f"--at: {text!r}: expected three comma-separated coordinates X,Y,Z "
                         "(bare numbers in the case's length unit, or with units: '0,0,-2 ft')"])
    x, y, z = (quantity_option(p, LENGTH, system, "--at") for p in parts)
    return x, y, z


def write_csv(path: Path, s: WavePointSeries) -> None:
    """Time series as CSV (SI, units in the header)."""
    with ensure_parent(path).open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["time [s]", "elevation [m]", "u [m/s]", "v [m/s]", "w [m/s]",
                    "ax [m/s^2]", "ay [m/s^2]", "az [m/s^2]"])
        for i in range(s.time.size):
            w.writerow([f"{s.time[i]:.6g}", f"{s.elevation[i]:.8g}",
                        *(f"{v:.8g}" for v in s.velocity[i]),
                        *(f"{a:.8g}" for a in s.acceleration[i])])


def summary(case: Case, s: WavePointSeries, spec: Spectrum | None, start: float) -> str:
    """A few lines: Hs from m0, Tp, max/min elevation after ``start``."""
    import numpy as np

    keep = s.time >= start
    eta = s.elevation[keep] if np.any(keep) else s.elevation
    speed = np.linalg.norm(s.velocity[keep] if np.any(keep) else s.velocity, axis=1)
    lines = [f"case: {case.name or (case.source.stem if case.source else '')}  "
             f"waves: {case.environment.waves.kind}",
             f"point (x, y, z) = ({s.point[0]:.4g}, {s.point[1]:.4g}, {s.point[2]:.4g}) m; "
             f"{s.time.size} samples, dt = {s.time[1] - s.time[0]:.4g} s; "
             f"statistics over t >= {start:.4g} s"]
    if spec is not None:
        lines.append(f"Hs (4 sqrt(m0)) = {spec.hm0:.4g} m   Tp = {spec.peak_period:.4g} s   "
                     f"(Welch: {spec.n_blocks} blocks of {spec.block_size} samples)")
    lines.append(f"max eta = {eta.max():.4g} m   min eta = {eta.min():.4g} m   "
                 f"max |u| = {speed.max():.4g} m/s")
    return "\n".join(lines)


def waves(
    case: Annotated[str, typer.Argument(help=CASE_HELP)],
    at: Annotated[str, typer.Option("--at", help="Point X,Y,Z, z up from the still-water level "
                                    "(case units, or with units: '0 m,0 m,-1 m').")],
    duration: Annotated[str, typer.Option(help="Length of the series (case units or '130 s').")],
    dt: Annotated[str | None, typer.Option(help="Time step (default: period/40).")] = None,
    plot: Annotated[Path | None, typer.Option(help="Write the 4-panel figure (PNG).")] = None,
    csv_out: Annotated[Path | None, typer.Option("--csv", help="Write the series (CSV, SI).")]
    = None,
) -> None:
    """Elevation, fluid velocity and acceleration at a point, and the elevation spectrum."""
    import numpy as np

    from tetherdyn.analysis.wave_point import elevation_spectrum, sample_point
    from tetherdyn.io.case import build_environment
    from tetherdyn.io.errors import CaseError
    from tetherdyn.model.units import TIME

    c = load(case)
    env = build_environment(c)
    point = _point(at, c.units)
    t_end = quantity_option(duration, TIME, c.units, "--duration")
    if not t_end > 0.0:
        raise CaseError([f"--duration: {duration!r}: must be > 0"])
    period = _period(c)
    step = (quantity_option(dt, TIME, c.units, "--dt") if dt is not None
            else (period / SAMPLES_PER_PERIOD if period else 0.05))
    if not 0.0 < step <= t_end / 8.0:
        raise CaseError([f"--dt: {step:g} s: must be > 0 and at most duration/8"])
    if t_end / step > MAX_SAMPLES:
        raise CaseError([f"--duration: {t_end:g} s at --dt {step:g} s is {t_end / step:.3g} "
                         f"samples; at most {MAX_SAMPLES:.0e} are written (a longer --dt or a "
                         "shorter --duration)"])
    t = np.arange(0.0, t_end + 0.5 * step, step)
    series = sample_point(env, point, t)
    ramp = float(getattr(c.environment.waves, "ramp", 0.0))
    start = ramp if ramp < t_end - 16 * step else 0.0
    spec = elevation_spectrum(series, start)
    typer.echo(summary(c, series, spec, start))
    if csv_out is not None:
        write_csv(csv_out, series)
        typer.echo(f"wrote {csv_out}")
    if plot is not None:
        from tetherdyn.plotting.waves import plot_wave_point

        plot_wave_point(plot, series.time, series.elevation, series.velocity,
                        series.acceleration, spec, point=point,
                        title=f"{c.name or ''} ({c.environment.waves.kind})")
        typer.echo(f"wrote {plot}")


def register(app: typer.Typer) -> None:
    """Add the command to ``app``."""
    app.command("waves")(waves)
