"""Banded Gaussian elimination with partial (row) pivoting (kernel).

The multiple-shooting Newton matrix of :mod:`tetherdyn.cable.shooting` has lower and upper
bandwidth :data:`KL` = :data:`KU` = 8 (6 unknowns per node; 3 boundary rows first, 6 continuity
rows per segment, 3 boundary rows last). Row pivoting widens the upper band to KL + KU, so each
row is stored in a window of :data:`W` = 2 KL + KU + 1 columns starting at column ``i - KL``:
``A[i, c - i + KL]`` holds the entry in column ``c``. Cost O(n KL (KL + KU)), i.e. O(N) in the
number of segments. Structured LU with row pivoting is the stable way to solve multiple-shooting
systems (Ascher, Mattheij & Russell 1995, *Numerical Solution of Boundary Value Problems for
ODEs*, SIAM, sec. 4.3 and 7.2; https://doi.org/10.1137/1.9781611971231).
"""

from __future__ import annotations

from tetherdyn._jit import njit

KL = 8
KU = 8
W = 2 * KL + KU + 1


@njit
def band_factor(a, piv, n):
    """LU-factorize A in place (row-window storage above), LINPACK ``dgbfa`` style.

    Step k swaps row k with the pivot row ``piv[k]`` (columns k .. k + KL + KU) and stores the
    multipliers of rows k+1 .. k+KL in column k of those rows. Returns ``True`` on success,
    ``False`` if a pivot is zero or not finite (singular system).
    """
    for k in range(n):
        # pivot search in column k, rows k .. k+KL
        p = k
        best = abs(a[k, KL])
        last = min(k + KL, n - 1)
        for r in range(k + 1, last + 1):
            v = abs(a[r, k - r + KL])
            if v > best:
                best = v
                p = r
        if not (best > 0.0) or best != best or best == float("inf"):
            return False
        piv[k] = p
        cmax = min(k + KL + KU, n - 1)
        if p != k:
            for c in range(k, cmax + 1):
                tmp = a[k, c - k + KL]
                a[k, c - k + KL] = a[p, c - p + KL]
                a[p, c - p + KL] = tmp
        d = a[k, KL]
        for r in range(k + 1, last + 1):
            f = a[r, k - r + KL] / d
            a[r, k - r + KL] = f
            if f != 0.0:
                for c in range(k + 1, cmax + 1):
                    a[r, c - r + KL] -= f * a[k, c - k + KL]
    return True


@njit
def band_apply(a, piv, b, n):
    """Solve with the factors of :func:`band_factor`: b becomes A^-1 b (``dgbsl`` style)."""
    for k in range(n):
        p = piv[k]
        if p != k:
            tmp = b[k]
            b[k] = b[p]
            b[p] = tmp
        bk = b[k]
        if bk != 0.0:
            last = min(k + KL, n - 1)
            for r in range(k + 1, last + 1):
                b[r] -= a[r, k - r + KL] * bk
    for k in range(n - 1, -1, -1):
        acc = b[k]
        cmax = min(k + KL + KU, n - 1)
        for c in range(k + 1, cmax + 1):
            acc -= a[k, c - k + KL] * b[c]
        b[k] = acc / a[k, KL]


@njit
def band_solve(a, b, n, piv):
    """Solve A x = b in place (b becomes x, A its factors); ``piv`` int64 (n,) scratch.

    Returns ``True`` on success, ``False`` if a pivot is zero or not finite (singular system).
    """
    if not band_factor(a, piv, n):
        return False
    band_apply(a, piv, b, n)
    return True
