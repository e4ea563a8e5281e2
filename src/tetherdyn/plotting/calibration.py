"""The figure of a calibration: measured against simulated, target by target (PNG).

:func:`plot_fit` draws one panel per target of a fit (:func:`tetherdyn.calibrate`): the measured
series (points), the simulation at the start (dashed) and at the fitted values (line), against
the measured time; rotations in degrees. The title gives the fitted values with their confidence
intervals, each panel its normalized RMS residual. Matplotlib's object API only (no pyplot).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["plot_fit"]

_DEG = 180.0 / np.pi


def _scale(units: str) -> tuple[float, str]:
    """Plotting scale and unit label of a target in SI (radians shown in degrees)."""
    if units == "rad":
        return _DEG, "deg"
    return 1.0, units


def _title(ds: Any) -> str:
    units = json.loads(str(ds.attrs.get("units_of_parameter", "[]"))) or [""] * ds.sizes[
        "parameter"]
    parts = []
    for name, v, lo, hi, u in zip(ds["parameter"].values, ds["value"].values,
                                  ds["ci_lower"].values, ds["ci_upper"].values, units,
                                  strict=True):
        unit = "" if u in ("", "(case units)") else f" {u}"
        parts.append(f"{name} = {v:.4g}{unit} [{lo:.4g}, {hi:.4g}]")
    level = float(ds.attrs.get("confidence", 0.95))
    return "; ".join(parts) + f"  ({level:.0%} intervals)"


def plot_fit(ds: Any, path: str | Path, *, dpi: int = 110) -> Path:
    """Write the measured and simulated series of a fit to ``path`` (PNG); returns it."""
    from matplotlib.figure import Figure

    targets = [str(t) for t in ds["target"].values]
    fig = Figure(figsize=(9.0, 2.2 * len(targets) + 1.0), layout="constrained")
    axes: Any = np.atleast_1d(fig.subplots(len(targets), 1, sharex=True, squeeze=False)[:, 0])
    t = ds["time"].values
    nrms = dict(zip(targets, ds["normalized_rms_residual"].values, strict=True))
    for ax, target in zip(axes, targets, strict=True):
        scale, unit = _scale(str(ds[f"{target}_measured"].attrs.get("units", "")))
        ax.plot(t, ds[f"{target}_measured"].values * scale, ".", ms=3, color="k",
                label="measured")
        ax.plot(t, ds[f"{target}_initial"].values * scale, "--", lw=1.0, color="0.5",
                label="start")
        ax.plot(t, ds[f"{target}_fitted"].values * scale, lw=1.2, color="C0", label="fitted")
        ax.set_ylabel(f"{target} [{unit}]")
        ax.set_title(f"RMS residual {nrms[target]:.3g} of the measured std", fontsize="small",
                     loc="right")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="upper left", fontsize="small", ncol=3)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(_title(ds), fontsize="small")
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(p, dpi=dpi)
    return p
