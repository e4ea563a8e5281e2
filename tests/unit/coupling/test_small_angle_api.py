"""Small-angle coupled API: chunk format, blocking, input errors, symmetry of a two-leg
mooring, case dispatch through ``tetherdyn run``, the kernel as plain Python."""

import subprocess
import sys
from importlib import resources
from pathlib import Path

import numpy as np
import pytest
from tests._peers.coupling_cases import tethered_sphere, two_leg_disc

from tetherdyn.coupling import (
    CHUNK_KEYS,
    CoupledOptions,
    SmallAngleOptions,
    run_coupled,
    run_small_angle,
    simulate_small_angle,
)
from tetherdyn.enums import CableFormulation, StepStatus
from tetherdyn.errors import InputError
from tetherdyn.statics import solve_equilibrium

RHO, G = 1025.0, 9.81


def test_chunks_have_the_large_angle_format_and_join_to_one_run():
    s = tethered_sphere()
    y0 = solve_equilibrium(s).buoy_state.copy()
    y0[0] += 0.1
    y0[2] += 0.01
    one = simulate_small_angle(s, 0.05, 1.0, initial=y0,
                               options=SmallAngleOptions(block_seconds=100.0))
    chunks = []
    summ = run_small_angle(s, 0.05, 1.0, initial=y0, on_chunk=chunks.append,
                           options=SmallAngleOptions(block_seconds=1e-6))
    assert summ.status == 0 and len(chunks) > 2
    for ch in chunks:
        assert set(CHUNK_KEYS) <= set(ch)
    for key in CHUNK_KEYS:
        joined = np.concatenate([c[key] for c in chunks])
        assert joined.shape == getattr(one, key).shape, key
        # blocking carries the whole state between kernel calls: identical to the last bit
        np.testing.assert_array_equal(joined, getattr(one, key), err_msg=key)
    # the quaternion is the attitude of theta, a rotation (unit norm to round-off)
    np.testing.assert_allclose(np.linalg.norm(one.quaternion, axis=1), 1.0, rtol=1e-14)


@pytest.mark.parametrize("kw", [{"jacobian": "secant"}, {"jacobian_update": "never"},
                                {"relaxation": 0.0}, {"alpha": 0.4},
                                {"coupling_max_iter": 0}])
def test_bad_input_names_the_field(kw):
    with pytest.raises(InputError, match=next(iter(kw))):
        run_small_angle(tethered_sphere(), 0.05, 0.1, SmallAngleOptions(**kw))


def test_options_of_the_other_loop_are_refused():
    # the large-angle controls (substeps, scheme, starter) are no fields of SmallAngleOptions
    with pytest.raises(TypeError, match="substeps"):
        SmallAngleOptions(substeps=50)
    with pytest.raises(InputError, match="options"):
        run_small_angle(tethered_sphere(), 0.05, 0.1, CoupledOptions(substeps=50))
    with pytest.raises(InputError, match="options"):
        run_coupled(tethered_sphere(), 0.05, 0.1, SmallAngleOptions())


def test_two_leg_mooring_keeps_its_symmetry():
    s = two_leg_disc(height=0.4, ramp=3.0)
    # 4 s at dt 0.2 s as the large-angle two-leg test (the line solver fails later in this
    # case, events line_non_finite, in both formulations: reported to the cable layer)
    run = simulate_small_angle(s, 0.2, 4.0, initial=solve_equilibrium(s),
                               options=SmallAngleOptions(shape_interval=2.0, tol=1e-6))
    assert run.success and run.n_unconverged == 0 and not run.events, run.message
    # waves along +x, legs mirror images in y: sway, roll and yaw stay zero and the two legs
    # carry mirrored tensions (reference: the symmetry). Measured sway 2e-12 m, roll/yaw
    # 5e-12 rad, tension mismatch 7e-11 of the largest tension: the two legs' Newton paths
    # differ by round-off, amplified by the 1e-6 line tolerance; 1e-9 bounds leave margin
    assert np.max(np.abs(run.position[:, 1])) < 1e-9 * np.ptp(run.position[:, 0])
    assert np.max(np.abs(run.rotation_vector[:, [0, 2]])) < 1e-9
    ten = run.tension[:, :, 1, :]
    scale = np.max(np.abs(ten))
    np.testing.assert_allclose(ten[:, 0, [0, 2]], ten[:, 1, [0, 2]], atol=1e-9 * scale)
    np.testing.assert_allclose(ten[:, 0, 1], -ten[:, 1, 1], atol=1e-9 * scale)
    assert np.ptp(run.position[:, 0]) > 0.01  # it did move


def test_formulation_selects_the_loop():
    from tetherdyn.model.simulation import coupled_runner

    class _S:
        formulation = CableFormulation.SMALL_ANGLE

    assert coupled_runner(_S()) is run_small_angle
    _S.formulation = CableFormulation.LARGE_ANGLE
    assert coupled_runner(_S()) is run_coupled


def test_run_command_with_small_angle(tmp_path: Path):
    from tetherdyn.cli.main import main
    from tetherdyn.io.netcdf import open_result

    text = resources.files("tetherdyn.examples").joinpath("osu_sphere_test5.yaml").read_text()
    assert "formulation: large_angle" in text
    case = tmp_path / "sphere_small.yaml"
    case.write_text(text.replace("formulation: large_angle", "formulation: small_angle"))
    out = tmp_path / "sa.nc"
    code = main(["run", str(case), "-o", str(out), "--duration", "0.66 s", "--no-progress",
                 "--no-summary"])
    assert code == 0
    ds = open_result(out)
    assert ds.attrs["status"] == "complete" and ds.sizes["time"] == 11
    assert np.all(np.isfinite(ds["tension"].values))


def test_kernel_runs_as_plain_python(child_env):
    code = ("from tests._peers.coupling_cases import tethered_sphere\n"
            "from tetherdyn.coupling import simulate_small_angle\n"
            "r = simulate_small_angle(tethered_sphere(), 0.05, 0.1)\n"
            "assert r.success, r.message\n")
    env = dict(child_env, NUMBA_DISABLE_JIT="1")
    res = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         timeout=300)
    assert res.returncode == 0, res.stderr[-2000:]


def test_rotation_beyond_the_bound_stops_the_run_as_a_runaway():
    """A rotation past ``max_rotation`` stops the run with status runaway and an event at that
    time; the steps before it are kept. The sphere starts pitched 0.2 rad, above a bound of
    0.1 rad, so the first step trips it; with the default bound (90 deg) the same start runs on.
    """
    s = tethered_sphere()
    y0 = solve_equilibrium(s).buoy_state.copy()
    y0[3:7] = (np.cos(0.1), 0.0, np.sin(0.1), 0.0)  # Euler parameters of 0.2 rad about y
    run = simulate_small_angle(s, 0.05, 1.0, initial=y0,
                               options=SmallAngleOptions(max_rotation=0.1))
    assert run.status == int(StepStatus.RUNAWAY)
    assert "runaway" in run.message
    stop = [e for e in run.events if e.kind == "buoy_runaway"]
    assert len(stop) == 1 and stop[0].time == pytest.approx(0.05)
    # the event carries the rotation that tripped the bound: the last row's, above 0.1 rad
    theta_last = float(np.linalg.norm(run.rotation_vector[-1]))
    assert stop[0].value == pytest.approx(theta_last, rel=1e-12) and theta_last > 0.1
    assert run.time.size == 2  # t = 0 and the step that tripped it
    free = simulate_small_angle(s, 0.05, 0.5, initial=y0)
    assert free.status == 0 and free.time.size == 11
