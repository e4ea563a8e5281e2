"""The waves figure: elevation, velocity, acceleration at a point, and the elevation spectrum."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from tetherdyn.analysis.spectra import Spectrum


def plot_wave_point(
    path: str | Path,
    time: np.ndarray,
    elevation: np.ndarray,
    velocity: np.ndarray,
    acceleration: np.ndarray,
    spectrum: Spectrum | None,
    *,
    point: tuple[float, float, float] = (0.0, 0.0, 0.0),
    title: str = "",
    dpi: int = 120,
) -> Path:
    """Write a 4-panel PNG: elevation, velocity components, acceleration components, spectrum.

    Parameters
    ----------
    path : path
        Output image file (PNG).
    time : ndarray, shape (n,)
        Time [s].
    elevation : ndarray, shape (n,)
        Free-surface elevation above the point [m].
    velocity, acceleration : ndarray, shape (n, 3)
        Fluid velocity [m/s] and acceleration [m/s^2] at the point (zero while it is in air).
    spectrum : Spectrum or None
        Elevation spectrum [m^2/Hz] over frequency [Hz].
    point : tuple
        Point (x, y, z) [m], for the labels.
    """
    from matplotlib.figure import Figure  # no pyplot: no global backend state, Agg for PNG

    fig = Figure(figsize=(9.0, 10.0), layout="constrained")
    axes: Any = fig.subplots(4, 1)
    x, y, z = point
    fig.suptitle(f"{title}\npoint x = {x:.3g} m, y = {y:.3g} m, z = {z:.3g} m".strip())
    axes[0].plot(time, elevation, lw=1.0)
    axes[0].set_ylabel("elevation η [m]")
    for i, name in enumerate("uvw"):
        axes[1].plot(time, velocity[:, i], lw=1.0, label=name)
    axes[1].set_ylabel("velocity [m/s]")
    for i, name in enumerate(("a_x", "a_y", "a_z")):
        axes[2].plot(time, acceleration[:, i], lw=1.0, label=name)
    axes[2].set_ylabel("acceleration [m/s²]")
    for ax in axes[:3]:
        ax.set_xlabel("time [s]")
        ax.grid(True, alpha=0.3)
    axes[1].legend(loc="upper right", ncol=3, fontsize="small")
    axes[2].legend(loc="upper right", ncol=3, fontsize="small")
    ax = axes[3]
    if spectrum is not None:
        ax.plot(spectrum.frequency, spectrum.density, lw=1.0)
        ax.set_title(f"Welch, Hann, {spectrum.n_blocks} blocks of {spectrum.block_size} samples, "
                     f"50 % overlap; Hm0 = {spectrum.hm0:.3g} m", fontsize="small")
        fp = 1.0 / spectrum.peak_period if np.isfinite(spectrum.peak_period) else 0.0
        f_top = float(spectrum.frequency[min(8, spectrum.frequency.size - 1)])
        ax.set_xlim(0.0, max(4.0 * fp, f_top))
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("elevation spectrum [m²/Hz]")
    ax.grid(True, alpha=0.3)
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=dpi)
    return out
