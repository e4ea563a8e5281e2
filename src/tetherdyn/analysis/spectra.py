"""Elevation (and response) spectra by Welch's method, as in the thesis (section 4.7).

The thesis compared irregular-wave responses through Welch spectra of 8 blocks of 512 samples,
Hann window, 50 % overlap. :func:`welch_spectrum` uses 512-sample blocks when the record holds at
least 8 of them (a longer record gives more blocks, hence a smoother estimate) and shorter blocks
otherwise, so that 8 half-overlapping blocks fit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Spectrum:
    """A one-sided spectral density estimate.

    Attributes
    ----------
    frequency : ndarray
        Frequencies [Hz].
    density : ndarray
        One-sided spectral density [unit^2/Hz], e.g. m^2/Hz for an elevation.
    block_size : int
        Samples per Welch block.
    n_blocks : int
        Number of (overlapping) blocks averaged.
    """

    frequency: np.ndarray
    density: np.ndarray
    block_size: int
    n_blocks: int

    def moment(self, n: int = 0) -> float:
        """Spectral moment :math:`m_n = \\int f^n S(f)\\,df` [unit^2 Hz^n] (trapezoidal rule)."""
        return float(np.trapezoid(self.frequency**n * self.density, self.frequency))

    @property
    def hm0(self) -> float:
        """Significant height from the zeroth moment, :math:`H_{m0} = 4\\sqrt{m_0}` [unit]."""
        return 4.0 * float(np.sqrt(max(self.moment(0), 0.0)))

    @property
    def peak_period(self) -> float:
        """Period of the spectral peak, :math:`T_p = 1/f_p` [s] (inf if the peak is at f = 0)."""
        i = int(np.argmax(self.density))
        f = float(self.frequency[i])
        return 1.0 / f if f > 0.0 else float("inf")


def welch_block_size(n_samples: int, n_blocks: int = 8, block_size: int = 512,
                     overlap: float = 0.5) -> int:
    """Samples per block: ``block_size`` if ``n_blocks`` overlapping blocks fit, else fewer.

    ``n_blocks`` blocks of ``L`` samples overlapping by ``overlap`` span
    ``L (1 + (n_blocks - 1)(1 - overlap))`` samples.
    """
    span = 1.0 + (n_blocks - 1) * (1.0 - overlap)
    if n_samples >= block_size * span:
        return block_size
    return max(8, min(n_samples, int(n_samples / span)))


def welch_spectrum(x: np.ndarray, dt: float, *, n_blocks: int = 8, block_size: int = 512,
                   overlap: float = 0.5, detrend: str = "constant") -> Spectrum:
    """One-sided spectral density of a uniformly sampled signal by Welch's method.

    Parameters
    ----------
    x : ndarray, shape (n,)
        Signal [unit], uniformly sampled.
    dt : float
        Sampling interval [s].
    n_blocks, block_size, overlap
        Welch parameters (thesis 4.7: 8 blocks of 512 samples, 50 % overlap); Hann window.
    detrend : str
        Passed to :func:`scipy.signal.welch` (the mean is removed by default).

    Returns
    -------
    Spectrum
        Density [unit^2/Hz] over frequency [Hz].
    """
    from scipy.signal import welch

    x = np.asarray(x, dtype=float)
    if x.ndim != 1 or x.size < 8:
        raise ValueError(f"need a 1-D signal of at least 8 samples, got shape {x.shape}")
    if not dt > 0.0:
        raise ValueError(f"dt must be > 0, got {dt}")
    nper = welch_block_size(x.size, n_blocks, block_size, overlap)
    nover = int(round(nper * overlap))
    f, s = welch(x, fs=1.0 / dt, window="hann", nperseg=nper, noverlap=nover,
                 detrend=detrend, scaling="density", return_onesided=True)
    used = 1 + (x.size - nper) // (nper - nover)
    return Spectrum(frequency=f, density=s, block_size=nper, n_blocks=used)
