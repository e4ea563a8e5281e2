"""Coupled API: chunked runs equal one run; input errors; statics residual; calibration;
the kernel as plain Python (NUMBA_DISABLE_JIT=1)."""

import math
import subprocess
import sys

import numpy as np
import pytest
from tests._peers.coupling_cases import tethered_sphere

from tetherdyn.cable.properties import ElasticLaw, LineType
from tetherdyn.coupling import (
    CHUNK_KEYS,
    CoupledOptions,
    CoupledSystem,
    Leg,
    run_coupled,
    simulate_coupled,
)
from tetherdyn.errors import InputError
from tetherdyn.statics import calibrate, solve_equilibrium

RHO, G = 1025.0, 9.81


def test_chunks_join_to_the_single_run():
    s = tethered_sphere()
    eq = solve_equilibrium(s)
    y0 = eq.buoy_state.copy()
    y0[0] += 0.1
    ref = simulate_coupled(s, 0.1, 3.0, initial=y0,
                           options=CoupledOptions(substeps=10, block_seconds=1e3))
    chunks = []
    run_coupled(s, 0.1, 3.0, initial=y0, on_chunk=chunks.append,
                options=CoupledOptions(substeps=10, block_seconds=1e-6))
    assert len(chunks) > 2
    for k in CHUNK_KEYS:
        joined = np.concatenate([c[k] for c in chunks])
        # blocking only splits the loop: the carried state makes it bit-identical
        np.testing.assert_array_equal(joined, getattr(ref, k))
    assert [c["first_row"] for c in chunks] == list(np.cumsum([0] + [len(c["time"])
                                                                    for c in chunks])[:-1])


def test_static_equilibrium_balances_buoyancy():
    s = tethered_sphere()
    eq = solve_equilibrium(s)
    assert eq.converged
    vol = 4 / 3 * math.pi * 0.5**3
    # closed form: tension at the buoy = net buoyancy (rho V - M) g; 1e-9 = Newton tolerance
    assert eq.fairlead_tension[0] == pytest.approx((RHO * vol - 200.0) * G, rel=1e-9)
    # anchor tension smaller by the line's submerged weight w L (straight vertical line)
    w = (0.1 - RHO * math.pi * 0.01**2 / 4) * G
    assert eq.anchor_tension[0] == pytest.approx(eq.fairlead_tension[0] - w * 19.8, rel=1e-9)


def test_calibration_hits_the_draft():
    s = tethered_sphere()
    # the tether stretches by T/(EA/L): a target top depth fixes EA (closed form)
    cal = calibrate(s, draft=5.6)  # keel 5.6 m deep: G at -5.1 m, tether top at -5.6 m
    t0 = (RHO * 4 / 3 * math.pi * 0.5**3 - 200.0) * G
    stretched = 25.5 - 5.6
    w = (0.1 - RHO * math.pi * 0.01**2 / 4) * G
    # mean tension over the straight line t0 - w L/2 stretches L to the anchor distance
    ea_ref = (t0 - w * 19.8 / 2) * 19.8 / (stretched - 19.8)
    # 1e-6: Brent's tolerance on the factor and the statics tolerance
    assert cal.calibrated == pytest.approx(ea_ref, rel=1e-6)
    assert cal.equilibrium.draft == pytest.approx(5.6, abs=1e-7)


def test_input_errors_name_the_field():
    s = tethered_sphere()
    with pytest.raises(InputError, match="alpha"):
        simulate_coupled(s, 0.1, 1.0, options=CoupledOptions(alpha=0.3))
    with pytest.raises(InputError, match="substeps"):
        simulate_coupled(s, 0.1, 1.0, options=CoupledOptions(substeps=0))
    with pytest.raises(InputError, match="force_interpolation"):
        simulate_coupled(s, 0.1, 1.0, options=CoupledOptions(force_interpolation="cubic"))
    with pytest.raises(InputError, match="scheme"):
        simulate_coupled(s, 0.1, 1.0, options=CoupledOptions(line_scheme="bdf3"))
    with pytest.raises(InputError, match="attachment"):
        CoupledSystem(s.buoy, [Leg(s.legs[0].line_type, 19.8, (0, 0, -25.5), 3)], s.env)


def test_n_segments_sets_the_legs_shooting_segments():
    s = tethered_sphere()
    eq = solve_equilibrium(s)
    y0 = eq.buoy_state.copy()
    y0[2] += 0.05
    kw = dict(substeps=10, tol=1e-9, coupling_tol=1e-9)
    auto = simulate_coupled(s, 0.1, 1.0, CoupledOptions(**kw), initial=y0)
    single = simulate_coupled(s, 0.1, 1.0, CoupledOptions(n_segments=1, **kw), initial=y0)
    multi = simulate_coupled(s, 0.1, 1.0, CoupledOptions(n_segments=5, **kw), initial=y0)
    assert single.settings["leg_segments"] == [1]
    assert multi.settings["leg_segments"] == [5]
    # single and multiple shooting solve the same collocation equations; with the Newton
    # tolerances at 1e-9 the tensions agree to 1e-6 of their value (round-off of the longer
    # single-shooting transfer through the 19.8 m taut tether)
    for run in (single, multi):
        np.testing.assert_allclose(run.tension_magnitude, auto.tension_magnitude,
                                   rtol=1e-6)
    with pytest.raises(InputError, match="n_segments"):
        simulate_coupled(s, 0.1, 1.0, options=CoupledOptions(n_segments=11))


@pytest.mark.slow
def test_kernel_runs_as_plain_python(child_env):
    code = ("from tests._peers.coupling_cases import tethered_sphere; "
            "from tetherdyn.coupling import CoupledOptions, simulate_coupled; "
            "s = tethered_sphere(n_points=5); "
            "r = simulate_coupled(s, 0.2, 0.4, CoupledOptions(substeps=2)); "
            "assert r.success and r.time.size == 3, r.message; print('ok')"
            )
    env = dict(child_env, NUMBA_DISABLE_JIT="1")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0 and "ok" in out.stdout, out.stderr[-2000:]


def test_auto_force_interpolation_picks_consistent_for_heavy_legs():
    # (m + rho pi d^2/4 C_an) L / M: (0.1 + 1025 pi 0.01^2/4) 19.8 / 200 = 0.0179 for the light
    # tether (tangent), 50x the mass per length gives 0.50 + 0.0080 = 0.51 > 0.5 (consistent)
    from tetherdyn.coupling.simulate import legs_mass_ratio

    light = tethered_sphere()
    ratio = legs_mass_ratio(light, RHO)
    assert ratio == pytest.approx((0.1 + RHO * math.pi * 0.01**2 / 4) * 19.8 / 200.0, rel=1e-12)
    lt = LineType(diameter=0.01, mass_per_length=5.0, cdn=1.0, cdt=0.0, can=1.0,
                  law=ElasticLaw(3.7e5), weight_per_length=0.0)
    heavy = CoupledSystem(light.buoy, [Leg(lt, 19.8, (0.0, 0.0, -25.5), 0, 11)], light.env)
    y0 = solve_equilibrium(light).buoy_state
    chosen = {}
    for name, s in (("light", light), ("heavy", heavy)):
        run = simulate_coupled(s, 0.1, 0.2, initial=y0,
                               options=CoupledOptions(substeps=4, shape_interval=0.2))
        chosen[name] = (run.settings["force_interpolation"],
                        run.settings["force_interpolation_requested"])
    assert chosen == {"light": ("tangent", "auto"), "heavy": ("consistent", "auto")}
