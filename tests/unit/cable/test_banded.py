"""cable.banded: the multiple-shooting band solver against LAPACK (numpy.linalg.solve).

The matrices are random with bandwidths KL = KU = 8 and a weak diagonal, so that row pivoting
is exercised; the tolerance 1e-10 is round-off for condition numbers below ~1e4 (checked).
"""

import numpy as np

from tetherdyn.cable.banded import KL, KU, W, band_apply, band_factor, band_solve


def _banded(n, rng):
    dense = np.zeros((n, n))
    win = np.zeros((n, W))
    for i in range(n):
        for c in range(max(0, i - KL), min(n, i + KU + 1)):
            v = rng.normal()
            if c == i:
                v *= 0.05  # small pivots: the row interchanges are needed
            dense[i, c] = v
            win[i, c - i + KL] = v
    return dense, win


def test_solve_matches_lapack():
    rng = np.random.default_rng(7)
    for n in (6, 30, 126):
        dense, win = _banded(n, rng)
        assert np.linalg.cond(dense) < 1e4
        b = rng.normal(size=n)
        x = b.copy()
        assert band_solve(win, x, n, np.zeros(n, dtype=np.int64))
        np.testing.assert_allclose(x, np.linalg.solve(dense, b), rtol=0, atol=1e-10)


def test_one_factorization_serves_several_right_hand_sides():
    rng = np.random.default_rng(11)
    n = 48
    dense, win = _banded(n, rng)
    piv = np.zeros(n, dtype=np.int64)
    assert band_factor(win, piv, n)
    for _ in range(3):
        b = rng.normal(size=n)
        x = b.copy()
        band_apply(win, piv, x, n)
        np.testing.assert_allclose(x, np.linalg.solve(dense, b), rtol=0, atol=1e-10)


def test_singular_matrix_is_reported():
    rng = np.random.default_rng(3)
    n = 18
    _, win = _banded(n, rng)
    win[:, KL] = 0.0
    win[:, :KL] = 0.0  # column 0 (and every sub-diagonal) zero: no pivot in column 0
    assert not band_solve(win, np.ones(n), n, np.zeros(n, dtype=np.int64))
