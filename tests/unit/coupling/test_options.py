"""The solver options check their fields when made and hand the legs' step on."""

from __future__ import annotations

import dataclasses
import math

import pytest

from tetherdyn.cable.options import LineRunOptions, LineSolverOptions
from tetherdyn.coupling.options import CoupledOptions, SmallAngleOptions
from tetherdyn.errors import InputError


@pytest.mark.parametrize(
    ("cls", "field", "value"),
    [
        (LineRunOptions, "alpha", 0.4),
        (LineRunOptions, "alpha", math.nan),
        (LineRunOptions, "tol", 0.0),
        (LineRunOptions, "tol", math.inf),
        (LineRunOptions, "max_iter", 0),
        (LineRunOptions, "max_iter", 2.5),
        (LineRunOptions, "max_iter", True),
        (LineRunOptions, "scheme", "leapfrog"),
        (LineRunOptions, "n_segments", 0),
        (LineRunOptions, "n_segments", 41),
        (LineRunOptions, "substeps", 0),
        (LineRunOptions, "n_points", 2),
        (LineRunOptions, "output_interval", -1.0),
        (LineRunOptions, "error_estimate", 1),
        (CoupledOptions, "substeps", 0),
        (CoupledOptions, "scheme", "euler"),
        (CoupledOptions, "starter", "abm4"),
        (CoupledOptions, "line_scheme", "bdf3"),
        (CoupledOptions, "force_interpolation", "cubic"),
        (CoupledOptions, "coupling_tol", -1e-3),
        (CoupledOptions, "coupling_max_iter", 0),
        (CoupledOptions, "shape_interval", 0.0),
        (CoupledOptions, "block_seconds", 0.0),
        (SmallAngleOptions, "jacobian", "secant"),
        (SmallAngleOptions, "jacobian_update", "never"),
        (SmallAngleOptions, "relaxation", 1.5),
        (SmallAngleOptions, "retry", "yes"),
        (SmallAngleOptions, "max_rotation", 0.0),
    ],
)
def test_a_bad_field_is_an_input_error_naming_it(cls, field, value):
    with pytest.raises(InputError) as exc:
        cls(**{field: value})
    assert exc.value.field == field
    assert exc.value.value is value
    assert exc.value.allowed  # what is allowed, in words


def test_options_are_frozen_and_keyword_only():
    opt = CoupledOptions(substeps=20)
    with pytest.raises(dataclasses.FrozenInstanceError):
        opt.substeps = 10
    with pytest.raises(TypeError):
        LineRunOptions(0.5)
    assert dataclasses.replace(opt, substeps=10).substeps == 10


def test_the_legs_step_is_a_line_solver_options():
    line = CoupledOptions(alpha=0.6, tol=1e-5, max_iter=30, n_segments=2,
                          line_scheme="bdf2").line
    assert line == LineSolverOptions(alpha=0.6, tol=1e-5, max_iter=30, n_segments=2,
                                     scheme="bdf2")
    # the small-angle loop's legs always take the Newmark rule its equations are built on
    # (with the line's default, a seabed would have given them BDF2)
    assert SmallAngleOptions(alpha=0.7).line == LineSolverOptions(alpha=0.7, scheme="newmark")
    assert isinstance(LineRunOptions(), LineSolverOptions)


def test_coupling_controls_default_to_the_line_controls():
    opt = SmallAngleOptions(tol=1e-4, max_iter=20)
    assert (opt.coupling_tolerance, opt.coupling_iterations) == (1e-4, 20)
    opt = CoupledOptions(tol=1e-4, coupling_tol=1e-6, coupling_max_iter=5)
    assert (opt.coupling_tolerance, opt.coupling_iterations) == (1e-6, 5)
