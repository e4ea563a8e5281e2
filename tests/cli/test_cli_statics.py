"""``tetherdyn statics``: line statics of a case, checked against independent references.

References:
* the bundled ``chain_catenary`` case has the geometry of worked example B of
  validation-refs.md section 1 (Irvine's elastic catenary with touchdown, C_B = 0): L = 250 m,
  w = 1000 N/m, EA = 5e8 N, X_F = 220 m, Z_F = 50 m -> H = 16 955.5207 N, V_F = 64 768.7450 N,
  L_B = 185.231 255 m; and MoorPy's catenary solver run side by side;
* the bundled OSU test-5 tether hangs vertically between its anchor and the buoy's keel, so
  its tension follows from T(s) = T_A + w s and the length condition
  integral_0^L (1 + eps(T(s))) ds = Z, solved here with scipy (brentq, quad) on the inverse of
  the tether's polynomial law.
"""

from __future__ import annotations

import csv
import re
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.integrate import quad
from scipy.optimize import brentq

from tetherdyn.cli.main import main

FT = 0.3048
LBF = 0.45359237 * 9.80665
H_B, V_B, T_B, LB_B = 16955.5207, 64768.7450, 66951.3257, 185.231255  # worked example B

_NUM = r"(-?[0-9.]+(?:e[-+]?\d+)?)"


def _end(out: str, which: str) -> tuple[float, np.ndarray]:
    m = re.search(rf"  {which} \([a-z]+\): tension {_NUM} N; force on the attachment "
                  rf"\({_NUM}, {_NUM}, {_NUM}\) N", out)
    assert m, out
    return float(m.group(1)), np.array([float(m.group(k)) for k in (2, 3, 4)])


def test_chain_catenary_matches_irvine_worked_example(tmp_path: Path, capsys):
    shape = tmp_path / "shape.csv"
    assert main(["statics", "chain_catenary", "-o", str(shape)]) == 0
    out = capsys.readouterr().out
    t_end, f_end = _end(out, "end")
    t_start, f_start = _end(out, "start")
    # Tolerance 2e-4 relative: the seabed is an elastic foundation (k = 1e6 N/m^2), not the
    # closed form's rigid plane: the resting chain sinks w/k = 1 mm and touchdown spreads over
    # sqrt(H/k) ~ 0.13 m, which moves the fairlead loads by O(1e-5) (measured 3.5e-5 on H,
    # 1.4e-5 on V); printing to 7 digits adds < 1e-6.
    assert -f_end[0] == pytest.approx(H_B, rel=2e-4)  # force on the fairlead points back
    assert abs(f_end[1]) < 1e-6 * H_B
    assert -f_end[2] == pytest.approx(V_B, rel=2e-4)
    assert t_end == pytest.approx(T_B, rel=2e-4)
    assert f_start[0] == pytest.approx(H_B, rel=2e-4)  # C_B = 0: the anchor holds H
    td = float(re.search(rf"touchdown: s = {_NUM} m", out).group(1))
    # 0.5 m: the foundation's transition length (~0.13 m) and the interpolation of the contact
    # between substep nodes (6.25 m intervals, refined near contact); measured 0.13 m.
    assert td == pytest.approx(LB_B, abs=0.5)
    rows = list(csv.reader(shape.open()))
    assert rows[0] == ["line", "s [m]", "x [m]", "y [m]", "z [m]", "tension [N]"]
    data = np.array([[float(v) for v in r[1:]] for r in rows[1:]])
    assert data.shape == (41, 5) and all(r[0] == "chain" for r in rows[1:])
    # ends where the case puts them (1e-9 m: the Newton solution meets the end conditions)
    np.testing.assert_allclose(data[0, 1:4], [-220, 0, -100], atol=1e-9)
    np.testing.assert_allclose(data[-1, 1:4], [0, 0, -50], atol=1e-9)
    assert data[-1, 4] == pytest.approx(T_B, rel=2e-4)  # as above


@pytest.mark.peer
def test_chain_catenary_matches_moorpy(capsys):
    catenary = pytest.importorskip("moorpy.Catenary").catenary
    f_ah, _, f_bh, f_bv, info = catenary(220.0, 50.0, 250.0, 5e8, 1000.0, CB=0.0)
    assert main(["statics", "chain_catenary"]) == 0
    _, f_end = _end(capsys.readouterr().out, "end")
    # 2e-4 relative: elastic foundation vs MoorPy's rigid seabed (see the test above).
    assert f_end[0] == pytest.approx(f_bh, rel=2e-4)
    assert f_end[2] == pytest.approx(f_bv, rel=2e-4)


def test_osu_tether_matches_vertical_line_quadrature(capsys):
    assert main(["statics", "osu_sphere_test5"]) == 0
    out = capsys.readouterr().out
    t_a, f_a = _end(out, "start")
    t_b, f_b = _end(out, "end")
    # Reference from the case file's own numbers (US, converted with exact factors).
    from tetherdyn.io.case import example_path

    case = yaml.safe_load(example_path("osu_sphere_test5").read_text())
    c1, c2, c3 = (c * LBF for c in case["line_types"]["rubber_tube"]["law"]["coefficients"])
    w = 0.00072 * LBF / FT
    length = 2.42 * FT
    z_anchor = -10.3 * FT
    keel = -6.75 * 0.0254  # G at z = 0, keel 6.75 in below it, attachment at the keel

    def strain(t):
        return brentq(lambda e: c1 * e + c2 * e**2 + c3 * e**3 - t, 0.0, 10.0, xtol=1e-15)

    def mismatch(t_a):
        return quad(lambda s: 1.0 + strain(t_a + w * s), 0.0, length, epsabs=1e-14)[0] - (
            keel - z_anchor)

    t_ref = brentq(mismatch, 1.0, 100.0, xtol=1e-12)
    # 1e-6 relative: RK4 over 30 intervals of a smooth integrand and a 1e-10 Newton tolerance
    # (error << 1e-8), plus 7 printed digits.
    assert t_a == pytest.approx(t_ref, rel=1e-6)
    assert t_b == pytest.approx(t_ref + w * length, rel=1e-6)
    np.testing.assert_allclose(f_a, [0, 0, t_ref], rtol=1e-6, atol=1e-9)  # vertical line
    m = re.search(rf"= {_NUM} lbf; \(0, 0, {_NUM}\) lbf", out)
    assert m and float(m.group(1)) == pytest.approx(t_ref / LBF, rel=1e-6)  # US shown too


def test_statics_errors_exit_2_without_traceback(tmp_path: Path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({
        "environment": {"depth": 100.0},
        "line_types": {"chain": {"diameter": 0.09, "mass_per_length": 100.0, "cdn": 1.0,
                                 "cdt": 0.1, "can": 1.0, "law": {"kind": "elastic", "ea": 1e9}}},
        "lines": [{"name": "x", "line_type": "chian", "length": 50.0,
                   "start": {"kind": "anchor", "position": [0, 0, -100]},
                   "end": {"kind": "fixed", "position": [10, 0, -60]}}]}))
    assert main(["statics", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    assert "lines[0].line_type: 'chian': unknown line type; did you mean 'chain'?" in err
    assert main(["statics", "north_sea_jonswap_current"]) == 2  # no lines
    assert "no lines" in capsys.readouterr().err
