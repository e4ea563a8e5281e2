"""Figures of a coupled run: time histories, line-shape snapshots and response spectra (PNG).

:func:`save_result_figures` writes the three figures an engineer looks at first:

* ``<stem>_time_histories.png``: stacked panels of heave, surge, pitch and the tension at both
  ends of every leg, against time, each labelled with its units (the variables' ``units``
  attributes: SI, or US after :func:`tetherdyn.io.result_units.in_units`; rotations in
  degrees);
* ``<stem>_line_shapes.png``: x-z elevation of every leg at a few snapshot times;
* ``<stem>_spectra.png``: Welch spectra (:func:`tetherdyn.analysis.spectra.welch_spectrum`,
  thesis 4.7) of heave, surge, pitch and the terminal-end tensions.

Matplotlib's object API only (no pyplot: no global state).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from tetherdyn.analysis.spectra import welch_spectrum

__all__ = ["plot_time_histories", "plot_line_shapes", "plot_spectra", "save_result_figures"]

_DEG = 180.0 / np.pi
#: (variable, scale): rotations shown in degrees.
_MOTIONS = (("heave", 1.0), ("surge", 1.0), ("pitch", _DEG))


def _units(ds: Any, name: str) -> str:
    """The unit a figure shows ``name`` in: its ``units`` attribute (``m``, ``ft`` after
    :func:`tetherdyn.io.result_units.in_units`), rotations in degrees."""
    units = str(ds[name].attrs.get("units", "")) if name in ds.variables else ""
    return "deg" if units == "rad" else units


def _motions(ds: Any) -> list[tuple[str, str, float]]:
    """``(variable, unit, scale)`` of the motions ``ds`` has."""
    return [(name, _units(ds, name), scale) for name, scale in _MOTIONS
            if name in ds.data_vars]


def _title(ds: Any) -> str:
    name = ds.attrs.get("case_name") or "run"
    status = ds.attrs.get("status", "")
    return f"{name}" + (f" ({status})" if status and status != "complete" else "")


def plot_time_histories(ds: Any, path: str | Path, *, dpi: int = 110) -> Path:
    """Stacked time histories: heave, surge, pitch, then the tensions of every leg end."""
    from matplotlib.figure import Figure

    motions = _motions(ds)
    has_t = "tension" in ds.data_vars and ds.sizes.get("leg", 0) > 0
    n = len(motions) + (2 if has_t else 0)
    fig = Figure(figsize=(9.0, 2.0 * max(n, 1) + 0.8), layout="constrained")
    axes: Any = np.atleast_1d(fig.subplots(max(n, 1), 1, sharex=True, squeeze=False)[:, 0])
    t = ds["time"].values
    for ax, (name, unit, scale) in zip(axes, motions, strict=False):
        ax.plot(t, ds[name].values * scale, lw=1.0)
        ax.set_ylabel(f"{name} [{unit}]")
    if has_t:
        units = _units(ds, "tension") or "N"
        for ax, end in zip(axes[len(motions):], ("terminal", "start"), strict=True):
            for leg in ds["leg"].values:
                ax.plot(t, ds["tension"].sel(leg=leg, end=end).values, lw=1.0, label=str(leg))
            kind = _end_kind(ds, end)
            ax.set_ylabel(f"tension at {kind} [{units}]")
            ax.legend(loc="upper right", fontsize="small", ncol=4)
    for ax in axes:
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    what = "buoy motions and line tensions" if motions else "line tensions"
    fig.suptitle(f"{_title(ds)}: {what}")
    p = Path(path)
    fig.savefig(p, dpi=dpi)
    return p


def _end_kind(ds: Any, end: str) -> str:
    var = "leg_terminal_kind" if end == "terminal" else "leg_start_kind"
    kinds = sorted({str(k) for k in ds[var].values}) if var in ds else []
    return f"{end} ({'/'.join(kinds)})" if kinds else end


def _snapshot_indices(n: int, k: int) -> list[int]:
    if n <= k:
        return list(range(n))
    return sorted({int(round(x)) for x in np.linspace(0, n - 1, k)})


def plot_line_shapes(ds: Any, path: str | Path, *, n_snapshots: int = 5,
                     dpi: int = 110) -> Path:
    """x-z elevation of every leg at up to ``n_snapshots`` snapshot times (from first to last)."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(8.0, 6.0), layout="constrained")
    ax: Any = fig.subplots(1, 1)
    if "shape_position" in ds.data_vars and ds.sizes.get("shape_time", 0) > 0:
        st = ds["shape_time"].values
        idx = _snapshot_indices(st.size, n_snapshots)
        cmap = _colormap()
        for j, i in enumerate(idx):
            color = cmap(j / max(len(idx) - 1, 1))
            for k, leg in enumerate(ds["leg"].values):
                xyz = ds["shape_position"].isel(shape_time=i, leg=k).values
                ok = np.all(np.isfinite(xyz), axis=1)
                ax.plot(xyz[ok, 0], xyz[ok, 2], "-", color=color, lw=1.2,
                        label=f"t = {st[i]:.3g} s" if k == 0 else None)
                if j == 0 and ok.any():
                    ax.annotate(str(leg), (xyz[ok, 0][0], xyz[ok, 2][0]), fontsize="small")
        ax.legend(loc="best", fontsize="small")
    else:
        ax.text(0.5, 0.5, "no line shapes in this result", ha="center", va="center",
                transform=ax.transAxes)
    ax.axhline(0.0, color="tab:blue", lw=0.8, ls="--")  # still-water level
    length = _units(ds, "shape_position") or "m"
    ax.set_xlabel(f"x [{length}]")
    ax.set_ylabel(f"z [{length}] (up from the still-water level)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    fig.suptitle(_title(ds) + ": line shapes (x-z elevation)")
    p = Path(path)
    fig.savefig(p, dpi=dpi)
    return p


def _colormap() -> Any:
    from matplotlib import colormaps

    return colormaps["viridis"]


def plot_spectra(ds: Any, path: str | Path, *, dpi: int = 110) -> Path:
    """Welch spectra of heave, surge, pitch and the terminal-end tension of every leg."""
    from matplotlib.figure import Figure

    t = ds["time"].values
    dt = float(np.median(np.diff(t))) if t.size > 1 else 1.0
    series: list[tuple[str, str, np.ndarray]] = []
    for name, unit, scale in _motions(ds):
        series.append((name, unit, ds[name].values * scale))
    if "tension" in ds.data_vars:
        for leg in ds["leg"].values:
            series.append((f"tension {leg} (terminal)", _units(ds, "tension"),
                           ds["tension"].sel(leg=leg, end="terminal").values))
    fig = Figure(figsize=(9.0, 2.2 * max(len(series), 1) + 0.8), layout="constrained")
    axes: Any = fig.subplots(max(len(series), 1), 1, squeeze=False)[:, 0]
    for ax, (name, unit, x) in zip(axes, series, strict=False):
        x = np.asarray(x, dtype=float)
        if x.size >= 8 and np.all(np.isfinite(x)):
            sp = welch_spectrum(x, dt)
            ax.semilogy(sp.frequency[1:], np.maximum(sp.density[1:], 1e-300), lw=1.0)
            ax.set_title(f"{name}: {sp.n_blocks} blocks of {sp.block_size}", fontsize="small")
        else:
            ax.text(0.5, 0.5, f"{name}: too few finite samples", ha="center",
                    transform=ax.transAxes)
        ax.set_ylabel(f"S [{unit}²/Hz]")
        ax.grid(True, which="both", alpha=0.3)
    axes[-1].set_xlabel("frequency [Hz]")
    fig.suptitle(_title(ds) + ": response spectra (Welch, Hann, 50 % overlap)")
    p = Path(path)
    fig.savefig(p, dpi=dpi)
    return p


def save_result_figures(ds: Any, out_dir: str | Path, stem: str = "result") -> list[Path]:
    """Write the time-history, line-shape and spectrum figures into ``out_dir``; their paths."""
    d = Path(out_dir)
    d.mkdir(parents=True, exist_ok=True)
    return [plot_time_histories(ds, d / f"{stem}_time_histories.png"),
            plot_line_shapes(ds, d / f"{stem}_line_shapes.png"),
            plot_spectra(ds, d / f"{stem}_spectra.png")]
