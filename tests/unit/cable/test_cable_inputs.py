"""Bad inputs raise InputError naming the field; force ends satisfy global equilibrium."""

from __future__ import annotations

import numpy as np
import pytest

from tetherdyn.cable import (
    ElasticLaw,
    FixedEnd,
    ForceEnd,
    LineRunOptions,
    LineType,
    PolynomialLaw,
    Seabed,
    TableLaw,
    simulate_line,
    solve_line_statics,
)
from tetherdyn.errors import InputError
from tetherdyn.waves.field import empty_env

ENV = empty_env(100.0, 1025.0, 9.81)
LT = LineType(0.05, 10.0, 1.2, 0.02, 1.0, law=ElasticLaw(1e8))
A = FixedEnd([0.0, 0.0, -100.0])
B = FixedEnd([60.0, 0.0, -20.0])


def _field(exc):
    return exc.value.field


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"diameter": 0.0}, "line_type.diameter"),
        ({"diameter": -1.0}, "line_type.diameter"),
        ({"mass_per_length": 0.0}, "line_type.mass_per_length"),
        ({"cdn": -0.1}, "line_type.cdn"),
    ],
)
def test_bad_line_type(kwargs, field):
    base = {"diameter": 0.05, "mass_per_length": 10.0, "cdn": 1.2, "cdt": 0.0, "can": 1.0}
    base.update(kwargs)
    with pytest.raises(InputError) as exc:
        LineType(**base)
    assert _field(exc) == field


def test_bad_laws():
    with pytest.raises(InputError) as exc:
        TableLaw([0.0, 0.01, 0.02], [0.0, 100.0, 90.0])
    assert _field(exc) == "law.tension"
    with pytest.raises(InputError) as exc:
        TableLaw([0.0, 0.02, 0.01], [0.0, 100.0, 200.0])
    assert _field(exc) == "law.strain"
    with pytest.raises(InputError) as exc:
        PolynomialLaw((1e6, -1e8, 0.0))  # dT/deps < 0 before 100 % strain
    assert _field(exc) == "law.coeffs"
    with pytest.raises(InputError) as exc:
        ElasticLaw(0.0)
    assert _field(exc) == "law.ea"


def test_bad_line_inputs():
    with pytest.raises(InputError) as exc:
        solve_line_statics(LT, -5.0, ENV, A, B)
    assert _field(exc) == "length"
    with pytest.raises(InputError) as exc:
        solve_line_statics(LT, 120.0, ENV, A, B, n_points=2)
    assert _field(exc) == "n_points"
    with pytest.raises(InputError) as exc:  # anchor below the seabed
        solve_line_statics(LT, 120.0, ENV, FixedEnd([0, 0, -101.0]), B, seabed=Seabed(1e5))
    assert _field(exc) == "start.position"
    with pytest.raises(InputError) as exc:  # below the water depth without a seabed model
        solve_line_statics(LT, 120.0, ENV, A, FixedEnd([0, 0, -100.5]))
    assert _field(exc) == "end.position"
    # ends 100 m apart: a 40 m linear-elastic line would need > 100 % strain
    with pytest.raises(InputError) as exc:
        solve_line_statics(LT, 40.0, ENV, A, B)
    assert _field(exc) == "length"
    # a table law reaches at most its last strain (5 %): 95 m cannot span 100 m
    lt_tab = LineType(0.05, 10.0, 1.2, 0.0, 1.0, law=TableLaw([0.01, 0.05], [1e5, 1e6]))
    with pytest.raises(InputError) as exc:
        solve_line_statics(lt_tab, 95.0, ENV, A, B)
    assert _field(exc) == "length"
    with pytest.raises(InputError) as exc:
        solve_line_statics(LT, 120.0, ENV, ForceEnd([0, 0, 1.0]), ForceEnd([0, 0, 1.0]))
    assert _field(exc) == "start, end"


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"dt": 0.0}, "dt"),
        ({"dt": -1.0}, "dt"),
        ({"alpha": 0.4}, "alpha"),
        ({"alpha": 1.5}, "alpha"),
        ({"n_points": 2}, "n_points"),
    ],
)
def test_bad_dynamics_inputs(kwargs, field):
    args = {"dt": 0.1, "duration": 1.0}
    options = {k: v for k, v in kwargs.items() if k not in args}
    args.update({k: v for k, v in kwargs.items() if k in args})
    with pytest.raises(InputError) as exc:
        simulate_line(LT, 120.0, ENV, A, B, **args, options=LineRunOptions(**options))
    assert _field(exc) == field


def test_force_end_global_equilibrium():
    # a line hanging from a fixed point with a known force F on its free lower end: in statics
    # the whole line is in equilibrium, so the force on the fixed attachment is -T(L) =
    # F - w L e_z... with sign: sum of external forces on the line = 0:
    # F (on the line at s = 0) + T(L) (attachment on the line) - w L e_z = 0
    lt = LineType(0.05, 10.0, 0.0, 0.0, 0.0, law=ElasticLaw(1e8))
    w = lt.weight(1025.0, 9.81)
    f = np.array([300.0, -100.0, -500.0])
    st = solve_line_statics(lt, 50.0, ENV, ForceEnd(f), FixedEnd([0.0, 0.0, -10.0]))
    assert st.converged
    t_l = -st.end_force_end
    # exact global balance; 1e-9 relative to the load: the solver tolerance
    np.testing.assert_allclose(
        f + t_l - np.array([0, 0, w * 50.0]), 0.0, atol=1e-9 * (np.linalg.norm(f) + w * 50.0)
    )
    # and at the free end T(0) = -F exactly (boundary condition)
    np.testing.assert_allclose(st.end_force_start, -f, rtol=1e-12)
