"""Runaway detection (tetherdyn.coupling.runaway): the speed the inputs can drive, and a run
whose energy grows with no input stopped at the first row beyond its bound, with time and value.

References: linear wave theory (the surface particle speed (H/2) omega coth(kh) with
omega^2 = g k tanh(kh)), Fenton's FOURIER output for the stream-function wave (validation-refs
5.3), and energy conservation of an undamped free decay (its speed cannot grow).
"""

import json
import math
from collections import Counter

import numpy as np
import pytest
from scipy.optimize import brentq
from tests._peers.coupling_cases import submerged_sphere

from tetherdyn.buoy.rigid_body import I_R, I_V, I_W
from tetherdyn.coupling import CoupledOptions, run_coupled, simulate_coupled
from tetherdyn.coupling.results import UNCONVERGED_KINDS
from tetherdyn.coupling.runaway import MARGIN, fluid_speed_scale, runaway_bounds
from tetherdyn.enums import StepStatus
from tetherdyn.errors import InputError
from tetherdyn.io.health import run_health
from tetherdyn.io.netcdf import ResultWriter, open_result
from tetherdyn.model.system import result_layout
from tetherdyn.statics import solve_equilibrium
from tetherdyn.waves import AiryWave, StreamFunctionWave, make_environment


def test_airy_surface_speed_is_linear_theory():
    # closed form: u = (H/2) omega coth(kh) at the surface, k from the dispersion relation
    # solved here independently; only round-off separates the two (1e-12)
    h, g, height, period = 11.3 * 0.3048, 9.81, 0.762, 3.0
    omega = 2 * math.pi / period
    k = brentq(lambda kk: g * kk * math.tanh(kk * h) - omega**2, 1e-6, 100.0, xtol=1e-15)
    env = make_environment(depth=h, rho=1025.0, g=g, waves=AiryWave(height=height, period=period))
    expected = 0.5 * height * omega / math.tanh(k * h)
    assert fluid_speed_scale(env.kernel, 0.0, 0.0) == pytest.approx(expected, rel=1e-9)


def test_stream_function_crest_speed_is_fouriers():
    # FOURIER's test wave (H/d 0.3, T sqrt(g/d) 10): u at the crest 0.2247 sqrt(g d), printed to
    # 4 decimals (+-1e-4). The scale is the largest speed just below the surface over a period;
    # for this wave that is the crest's, and no phase's speed is 3 % above it (the vertical
    # velocity is largest where the horizontal one has dropped).
    d, g = 10.0, 9.81
    env = make_environment(depth=d, rho=1025.0, g=g,
                           waves=StreamFunctionWave(height=0.3 * d,
                                                    period=10.0 * math.sqrt(d / g), order=20))
    u = fluid_speed_scale(env.kernel, 0.0, 0.0) / math.sqrt(g * d)
    assert 0.2247 - 1e-4 <= u <= 1.03 * 0.2247


@pytest.fixture(scope="module")
def offset_sphere():
    """The undamped submerged sphere on its taut tether (no drag), 0.2 m off its equilibrium."""
    s = submerged_sphere()
    eq = solve_equilibrium(s)
    y0 = eq.buoy_state.copy()
    y0[0] += 0.2
    return s, y0


def _options(interp, margin=MARGIN):
    return CoupledOptions(substeps=20, shape_interval=8.0, force_interpolation=interp,
                          runaway_margin=margin)


def test_energy_growth_with_no_input_stops_the_run(offset_sphere):
    # In still water with no drag, the free decay's energy is that of its 0.2 m offset; the
    # thesis's parabolic force interpolation amplifies every undamped mode (1.03 per step at
    # omega dt = 1.2, docs/theory/coupling.md), the linear one is neutral. The parabolic run
    # must stop as a runaway at the first row faster than its bound, the linear run must not
    # (same bound: no false alarm over 60 s), and the bound must hold the true free decay.
    s, y0 = offset_sphere
    lin = simulate_coupled(s, 0.2, 60.0, initial=y0, options=_options("linear"))
    assert lin.status == StepStatus.OK
    para = simulate_coupled(s, 0.2, 60.0, initial=y0, options=_options("parabolic"))
    assert para.status == StepStatus.RUNAWAY
    hit = [e for e in para.events if e.kind in ("buoy_speed_runaway", "buoy_spin_runaway")]
    assert len(hit) == 1
    speed = np.linalg.norm(para.velocity, axis=1)
    spin = np.linalg.norm(para.omega_body, axis=1)
    bounds = runaway_bounds(s.buoy, s.kernel_env, [lg.length for lg in s.legs],
                            y0[I_R:I_R + 3], y0[I_V:I_V + 3], y0[I_W:I_W + 3],
                            para.initial_residual)
    over = (speed > bounds.speed) | (spin > bounds.spin)
    # the run ends at its first row beyond the bound, which is the event's time and value
    assert over[-1] and not over[:-1].any()
    assert hit[0].time == pytest.approx(para.time[-1], abs=1e-9)
    value = speed[-1] if hit[0].kind == "buoy_speed_runaway" else spin[-1]
    assert hit[0].value == pytest.approx(value, rel=1e-12)
    assert f"{hit[0].time:.6g}" in para.message and "runaway" in para.message
    # energy conservation: the linear run's speed stays at the free decay's (omega delta,
    # 0.12 m/s measured), well inside the bound, which starts from that energy
    lin_speed = np.linalg.norm(lin.velocity, axis=1).max()
    assert lin_speed < bounds.speed / 10.0
    # the parabolic run grew by more than the bound's factor before it stopped: at 1.03 per
    # step (dt 0.2 s) a factor 10 in speed takes ln 10 / ln 1.03 = 78 steps, 15.6 s, so a stop
    # before 8 s would be a false alarm on the decay's first oscillations
    assert para.time[-1] > 8.0 and speed.max() > 10.0 * lin_speed


def test_counts_of_a_runaway_run_are_those_of_its_file(offset_sphere, tmp_path):
    # One buoy-line iteration per step: every step is accepted unconverged, with a
    # coupling_not_converged event. The runaway cuts its block after the runaway row, so the
    # run's unconverged count and event counts must be those of the rows the file keeps, not
    # of the block's steps after the cut (which the kernel also counted).
    s, y0 = offset_sphere
    options = CoupledOptions(substeps=20, shape_interval=8.0, force_interpolation="parabolic",
                             coupling_max_iter=1)
    path = tmp_path / "runaway.nc"
    writer = ResultWriter(path, result_layout(s))
    summary = run_coupled(s, 0.2, 60.0, options, initial=y0, on_chunk=writer.append)
    health = run_health(summary)
    writer.close("complete_unconverged", {"n_unconverged": health.n_unconverged})
    assert summary.status == StepStatus.RUNAWAY
    ds = open_result(path)
    kinds = [str(k) for k in ds["event_kind"].values]
    file_counts = Counter(kinds)
    failed_at = {float(t) for t, k in zip(ds["event_time"].values, kinds, strict=True)
                 if k in UNCONVERGED_KINDS}
    # the cut is inside a block, after the run's first blocks (steps to drop exist)
    assert ds.sizes["time"] - 1 == summary.n_steps and summary.n_steps > 100
    assert ds["event_time"].values.max() == pytest.approx(float(ds["time"][-1]), abs=1e-9)
    assert health.n_unconverged == len(failed_at) == summary.n_unconverged
    assert ds.attrs["n_unconverged"] == len(failed_at)
    assert dict(summary.event_counts) == dict(file_counts)
    assert json.loads(ds.attrs["event_counts"]) == dict(file_counts)
    assert file_counts["coupling_not_converged"] == len(failed_at)


def test_no_check_runs_to_the_end(offset_sphere):
    # runaway_margin None: no check, the parabolic run goes on past the time it stops above
    # (its growth is slow enough to stay finite over 36 s)
    s, y0 = offset_sphere
    run = simulate_coupled(s, 0.2, 36.0, initial=y0, options=_options("parabolic", None))
    assert run.status == StepStatus.OK and run.time[-1] == pytest.approx(36.0)


@pytest.mark.parametrize("margin", [1.0, 0.5, float("nan"), float("inf"), "10"])
def test_margin_must_be_a_factor_above_one(margin):
    with pytest.raises(InputError, match="runaway_margin"):
        CoupledOptions(runaway_margin=margin)
