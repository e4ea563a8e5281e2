"""model/compile: case specs become the physics Environment (names -> objects, units -> SI).

References: raschii (Fenton's stream-function solver, run directly here) for the crest and
trough of the bundled OSU test-5 wave; the power-law current closed form; exact unit factors.
"""

from __future__ import annotations

import numpy as np
import pytest
import raschii

from tetherdyn.io.case import build_environment, example_path, load_case, validate_case
from tetherdyn.model.compile import compile_environment

FT = 0.3048  # exact
G_US = 32.2 * FT


def test_stream_function_case_crest_matches_raschii():
    case = load_case(example_path("osu_sphere_test5"))
    env = compile_environment(case)
    depth, height, period = 11.3 * FT, 2.5 * FT, 3.0
    n = env.fourier.order  # same number of Fourier modes as the compiled wave
    ref = raschii.FentonWave(height=height, depth=depth, period=period, N=n, g=G_US)
    crest_ref = float(ref.surface_elevation([0.0])[0]) - depth
    trough_ref = float(ref.surface_elevation([ref.length / 2])[0]) - depth
    ramp = case.environment.waves.ramp
    t = np.linspace(ramp + 2 * period, ramp + 3 * period, 4001)  # one period after the ramp
    eta = env.elevation(np.zeros_like(t), np.zeros_like(t), t)
    # 1e-6 relative: the wave layer also solves with raschii, so this checks the chain
    # case file (US units) -> SI -> physics object -> kernel; what differs is only how the
    # length is found for the period (its own iteration vs raschii's) and the sampled maximum
    # (dt = T/4000: ~(pi/4000)^2/2 ~ 3e-7 relative). Measured: ~1e-12.
    assert eta.max() == pytest.approx(crest_ref, rel=1e-6)
    assert eta.min() == pytest.approx(trough_ref, rel=1e-6)
    assert crest_ref > -trough_ref  # nonlinear: crest higher than trough is deep


def test_power_law_current_compiles_to_closed_form():
    data = {"environment": {"depth": 50.0, "current": {
        "kind": "power_law", "speed": "2 knot", "heading": 90, "exponent": "1/7"}}}
    env = compile_environment(validate_case(data))
    z = np.array([-45.0, -25.0, -5.0])
    k = env.kinematics(np.zeros(3), np.zeros(3), z, np.zeros(3))
    us = 2 * 1852.0 / 3600.0
    expected = us * ((z + 50.0) / 50.0) ** (1.0 / 7.0)
    # heading 90 deg: the current flows towards +y; 1e-12: closed form, float rounding only.
    np.testing.assert_allclose(k[:, 1], expected, rtol=1e-12)
    np.testing.assert_allclose(k[:, 0], 0.0, atol=1e-12 * us)


def test_record_case_is_read_in_its_units(tmp_path):
    t = np.arange(64) * 0.1
    eta_ft = 0.5 * np.cos(2 * np.pi * t / 1.6)
    (tmp_path / "r.csv").write_text("# test record\nt_s,eta_ft\n" + "".join(
        f"{float(a)!r},{float(b)!r}\n" for a, b in zip(t, eta_ft, strict=True)))
    data = {"units": "SI", "environment": {"depth": 3.0, "waves": {
        "kind": "record", "file": "r.csv", "time_column": "t_s", "elevation_column": "eta_ft",
        "units": {"time": "s", "elevation": "ft"}}}}
    case = validate_case(data, base_dir=tmp_path)
    from tetherdyn.io.record import read_record

    tt, ee = read_record(case.environment.waves, tmp_path)
    # exact factor 0.3048 m/ft; float rounding only
    np.testing.assert_allclose(ee, eta_ft * FT, rtol=1e-12)
    np.testing.assert_allclose(tt, t, rtol=1e-12)
    env = build_environment(case)
    assert env.components.shape[0] > 0
