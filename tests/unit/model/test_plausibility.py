"""Physical plausibility of a case before a run (issue #25, defects 3, 4 and 6): errors where no
result can be right, warnings where a result is suspect, each with its key path and value.

One row of :data:`ROWS` per defect: a bundled example with one change, the severity, the key
path and the value the message must name (in SI, as the messages give it). Then the checks
that are not made on a case mapping (values that bypass the schema, a wave record, the static
solver's guard, the message formatting) and the bundled examples, which must pass clean.

References: issue #25 (the defects and the rules); the message format of the case-file
specification (key path, value, what is allowed; physics values in SI); Williams (1981) and
Fenton (1990) for the highest steady waves (:func:`tetherdyn.model.environment.breaking_height`).
"""

from __future__ import annotations

import copy
import logging
import math
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from tetherdyn.errors import InputError
from tetherdyn.io.case import (
    CaseError,
    build_environment,
    example_names,
    example_path,
    load_case,
    validate_case,
)
from tetherdyn.io.errors import plain_numbers
from tetherdyn.model.case import Case
from tetherdyn.model.checks import (
    Problem,
    case_problems,
    case_warnings,
    check_case,
    format_input_error,
)
from tetherdyn.model.compile import compile_environment, record_problems
from tetherdyn.model.compile_lines import compile_line
from tetherdyn.model.environment import breaking_height

FT = 0.3048
EXAMPLES = example_path("osu_sphere_test5").parent


def _example(name: str) -> dict[str, Any]:
    return yaml.safe_load(example_path(name).read_text(encoding="utf-8"))


def _set(data: dict[str, Any], path: str, value: Any) -> None:
    """Set ``data[a][b][0][c] = value`` for ``path = "a.b.0.c"``."""
    keys = path.split(".")
    node: Any = data
    for k in keys[:-1]:
        node = node[int(k)] if k.isdigit() else node[k]
    node[int(keys[-1]) if keys[-1].isdigit() else keys[-1]] = value


def _changed(name: str, **changes: Any) -> dict[str, Any]:
    data = _example(name)
    for path, value in changes.items():
        _set(data, path.replace("__", "."), value)
    return data


def _problems(data: dict[str, Any]) -> list[Problem]:
    """Every problem of a case mapping: the schema's and the checks' errors, or the checks'
    errors and warnings when the case validates."""
    try:
        case = validate_case(copy.deepcopy(data), base_dir=EXAMPLES)
    except CaseError as exc:
        return [Problem("error", m.split(": ", 1)[0], m) for m in exc.messages]
    return check_case(case)


SPHERE = "osu_sphere_test5"  # US units: a 13.5 in sphere on a 2.42 ft rubber tether
CHAIN = "chain_catenary"  # SI: 250 m chain from an anchor to a surging fairlead


def _hanging(data: dict[str, Any]) -> dict[str, Any]:
    """The sphere, 5 slug, hanging from a fixed point 5 ft above the water."""
    data["buoy"]["mass"] = 5.0
    data["lines"][0]["start"] = {"kind": "fixed", "position": [0, 0, 5]}
    return data


#: (id, case mapping, severity, key path, text the message must hold: the value)
ROWS: list[tuple[str, Callable[[], dict[str, Any]], str, str, str]] = [
    # 6: an anchor above the water (-10.3 ft read as +10.3 ft)
    ("anchor above the water", lambda: _changed(SPHERE, lines__0__start__position=[0, 0, 10.3]),
     "error", "lines[0].start.position", "z = 3.13944 m"),
    ("anchor below the seabed", lambda: _changed(CHAIN, lines__0__start__position=[-220, 0, -120]),
     "error", "lines[0].start.position", "[-220, 0, -120]"),
    # 6: a leg shorter than its anchor-fairlead distance (9.74 ft apart)
    ("leg too short for its law", lambda: _changed(SPHERE, lines__0__length=0.3),
     "error", "lines[0].length", "0.09144 (SI)"),
    ("leg too short for any pull",
     lambda: _changed(SPHERE, lines__0__length=9.0,
                      line_types__rubber_tube__law={"kind": "elastic", "ea": 1e6}),
     "error", "lines[0].length", "2.7432 (SI)"),
    ("leg stretched beyond its pull",
     lambda: _changed(SPHERE, lines__0__length=9.0,
                      line_types__rubber_tube__law={"kind": "elastic", "ea": 4500}),
     "warning", "lines[0].length", "2.7432 (SI)"),
    # 6: EA 1e18
    ("EA 1e18", lambda: _changed(CHAIN, line_types__chain__law={"kind": "elastic", "ea": 1e18}),
     "warning", "line_types.chain.law.ea", "1e+18"),
    ("polynomial c1 1e18",
     lambda: _changed(SPHERE, line_types__rubber_tube__law={
         "kind": "polynomial", "coefficients": [1e18], "max_strain": 5.0},
         lines__0__start={"kind": "fixed", "position": [0, 0, -2.98]}),
     "warning", "line_types.rubber_tube.law.coefficients", "4.44822e+18"),
    # 6: dt longer than the wave period, or than a quarter of it
    ("dt longer than the wave period", lambda: _changed(SPHERE, solver__time_step=5.0),
     "warning", "solver.time_step", "5 (SI)"),
    ("dt over a quarter of a surge period", lambda: _changed(CHAIN, solver__time_step=3.0),
     "warning", "solver.time_step", "lines[0].end.period"),
    # 6: a buoy of 1e-6 slug
    ("buoy of 1e-6 slug", lambda: _changed(SPHERE, buoy__mass=1e-6),
     "warning", "buoy.mass", "1.45939e-05 (SI)"),
    # 4: a buoy heavier than its buoyancy
    ("buoy that sinks", lambda: _changed(SPHERE, buoy__mass=5.0),
     "error", "buoy.mass", "72.9695 (SI): the buoy sinks"),
    ("heavy buoy hanging from a line", lambda: _hanging(_example(SPHERE)),
     "warning", "buoy.mass", "hangs from lines[0]"),
    # 3: NaN and inf in loads, and 6: the key of a NaN position
    ("NaN in a concentrated load",
     lambda: _changed(SPHERE, buoy__concentrated_loads=[
         {"kind": "constant", "point": [0, 0, 0], "force": [math.nan, 0, 0]}]),
     "error", "buoy.concentrated_loads[0].force", "nan"),
    ("inf in a wind load",
     lambda: _changed(SPHERE, buoy__wind_loads=[
         {"point": [0, 0, 1], "velocity": [math.inf, 0, 0], "area": 0.1}]),
     "error", "buoy.wind_loads[0].velocity", "inf"),
    ("NaN anchor position", lambda: _changed(SPHERE, lines__0__start__position=[0, 0, math.nan]),
     "error", "lines[0].start.position", "nan"),
    ("NaN buoy position", lambda: _changed(SPHERE, buoy__initial_position=[0, 0, math.nan]),
     "error", "buoy.initial_position", "nan"),
    # 6: a stream-function wave beyond the breaking limit (3.444 m, 3 s: H_max 1.668 m)
    ("breaking stream-function wave", lambda: _changed(SPHERE, environment__waves__height=5.6),
     "error", "environment.waves.height", "1.70688 (SI)"),
]


@pytest.mark.parametrize(("case", "severity", "key", "value"), [r[1:] for r in ROWS],
                         ids=[r[0] for r in ROWS])
def test_plausibility_row(case, severity, key, value):
    found = _problems(case())
    hits = [p for p in found if p.message.startswith(key) and p.severity == severity]
    assert hits, f"no {severity} at {key}: {[str(p) for p in found]}"
    assert any(value in p.message for p in hits), [p.message for p in hits]
    assert not any("np.float64" in p.message or "end.position" in p.message for p in found)
    if severity == "warning":  # a warning alone: the case runs
        assert not [p for p in found if p.severity == "error"]


# -- values that bypass the schema (set after validation; a case built in Python) -------------

def _valid(name: str = SPHERE, **changes: Any) -> Case:
    return validate_case(_changed(name, **changes), base_dir=EXAMPLES)


@pytest.mark.parametrize(("where", "key"), [
    (lambda c: c.lines[0].start, "lines[0].start.position"),
    (lambda c: c.buoy, "buoy.initial_position"),
])
def test_nonfinite_position_named_by_its_key(where, key):
    case = _valid()
    obj = where(case)
    name = "position" if key.endswith(".position") else "initial_position"
    object.__setattr__(obj, name, (0.0, 0.0, math.nan))  # past the schema
    (p,) = check_case(case)
    assert (p.severity, p.key) == ("error", key)
    assert p.message.startswith(f"{key}: [0, 0, nan] (SI): must be finite numbers")
    with pytest.raises(InputError) as exc:  # the compiler names the key too, not end.position
        compile_line(case, 0)
    assert exc.value.field == key


def test_nonfinite_load_past_the_schema():
    case = _valid(buoy__concentrated_loads=[
        {"kind": "sinusoidal", "point": [0, 0, 0], "amplitude": [1, 0, 0], "period": 2.0}])
    object.__setattr__(case.buoy.concentrated_loads[0], "amplitude", (math.inf, 0.0, 0.0))
    (p,) = check_case(case)
    assert p.key == "buoy.concentrated_loads[0].amplitude" and "[inf, 0, 0]" in p.message


# -- the warnings' channel --------------------------------------------------------------------

def test_warnings_are_logged_and_do_not_refuse_the_case(caplog):
    data = _changed(SPHERE, solver__time_step=5.0, buoy__mass=1e-6)
    with caplog.at_level(logging.WARNING, logger="tetherdyn.checks"):
        case = validate_case(data, base_dir=EXAMPLES)  # what load_case, check and run do
    logged = [r.getMessage() for r in caplog.records if r.name == "tetherdyn.checks"]
    assert logged == [f"warning: {m}" for m in case_warnings(case)]
    assert [m.split(":")[1] for m in logged] == [" buoy.mass", " solver.time_step"]
    assert case_problems(case) == []


# -- the stream-function breaking limit -------------------------------------------------------

@pytest.mark.parametrize(("depth", "period"), [(3.444, 3.0), (10.0, 10.0), (100.0, 6.0)])
def test_breaking_limit_is_williams_at_the_linear_length(depth, period):
    from tetherdyn.waves.dispersion import wave_length

    hmax, length = breaking_height(period, depth, 9.81)
    assert length == pytest.approx(float(wave_length(period, depth, 9.81)), rel=1e-12)
    kd = 2 * math.pi * depth / length
    miche = 0.142 * length * math.tanh(kd)
    assert 0.89 * miche < hmax <= 1.0 * miche  # Fenton's fit is at or below Miche's form
    if kd > 3:  # deep water: H/L -> 0.1412 (Williams 1981)
        assert hmax / length == pytest.approx(0.141, abs=0.002)
    env = {"depth": depth, "gravity": 9.81,
           "waves": {"kind": "stream_function", "height": 0.85 * hmax, "period": period}}
    validate_case({"environment": env})  # 85 % of the quoted limit is accepted
    env["waves"]["height"] = 1.01 * hmax
    with pytest.raises(CaseError) as exc:
        validate_case({"environment": env})
    (m,) = exc.value.messages
    assert m.startswith(f"environment.waves.height: {1.01 * hmax:g} (SI): a height at most "
                        f"the breaking limit H_max = {hmax:.4g} m")
    assert "Williams 1981" in m and "H/H_max = 1.01" in m


@pytest.mark.slow
def test_stream_function_wave_at_85_percent_of_the_limit_is_solved():
    hmax, _ = breaking_height(10.0, 10.0, 9.81)
    case = validate_case({"environment": {"depth": 10.0, "gravity": 9.81, "waves": {
        "kind": "stream_function", "height": 0.85 * hmax, "period": 10.0}}})
    env = build_environment(case)  # about 15 s: raschii's Newton iterations
    assert env.period == pytest.approx(10.0, rel=1e-9)


# -- a wave record --------------------------------------------------------------------------

def _record_case(tmp_path: Path, sample: str, depth: float = 11.3) -> Case:
    rows = (EXAMPLES / "record_example.csv").read_text(encoding="utf-8").splitlines()
    first = next(i for i, r in enumerate(rows) if r[:1].isdigit())
    t = rows[first + 20].split(",")[0]
    rows[first + 20] = f"{t},{sample}"
    (tmp_path / "record.csv").write_text("\n".join(rows) + "\n", encoding="utf-8")
    data = _changed("record_example", environment__waves__file="record.csv",
                    environment__depth=depth)
    return validate_case(data, base_dir=tmp_path)


def test_record_sample_of_1e300_is_an_error(tmp_path):
    case = _record_case(tmp_path, "1e300")
    with pytest.raises(CaseError) as exc:
        build_environment(case)
    (m,) = exc.value.messages
    assert m.startswith("environment.waves.file: 3.048e+299 (SI): a record whose samples stay "
                        "within the depth (3.44424 m)")
    assert "at t = 1.25 s" in m


def test_record_spike_in_deep_water_is_a_warning(tmp_path, caplog):
    case = _record_case(tmp_path, "300", depth=3000.0)  # 300 ft: 91 m, Hs about 1 ft
    with caplog.at_level(logging.WARNING, logger="tetherdyn.checks"):
        build_environment(case)
    (m,) = [r.getMessage() for r in caplog.records if r.name == "tetherdyn.checks"]
    assert m.startswith("warning: environment.waves.file: 91.44 (SI): the sample at t = 1.25 s")
    assert "more than 100 significant wave heights" in m


def test_record_nan_sample_is_an_error(tmp_path):
    case = _record_case(tmp_path, "nan")
    with pytest.raises(CaseError) as exc:
        build_environment(case)
    assert exc.value.messages[0].startswith("environment.waves.file: 'record.csv'")


def test_record_problems_of_a_clean_record():
    t = np.arange(512) * 0.1
    eta = 0.5 * np.sin(2 * np.pi * t / 4.0)
    assert record_problems(t, eta, 10.0) == []
    env = validate_case({"environment": {"depth": 10.0}}).environment
    compile_environment(env)  # still water: nothing to check


# -- the static solver's guard ------------------------------------------------------------------

def test_sinking_buoy_fails_fast_in_the_static_solve():
    from tetherdyn.model.system import compile_system
    from tetherdyn.statics import solve_equilibrium

    case = _valid(environment__waves={"kind": "none"})
    case.buoy.mass = 50.0  # kg (an assignment is SI): 491 N against 212 N of buoyancy
    system = compile_system(case)
    for _ in range(2):  # the first call may compile the load kernel
        t0 = time.perf_counter()
        with pytest.raises(InputError) as exc:
            solve_equilibrium(system)
        elapsed = time.perf_counter() - t0
    assert elapsed < 1.0
    assert exc.value.field == "buoy.mass"
    assert "it sinks" in exc.value.allowed and "-278.2" in exc.value.allowed


# -- message formatting -----------------------------------------------------------------------

def test_numpy_scalars_are_plain_numbers_in_messages():
    exc = CaseError(["environment.waves.height: 2 (SI): solver failed (Got max(eta)/depth = "
                     "np.float64(2.0134) in iteration np.int64(5), np.True_)"])
    assert exc.messages == ["environment.waves.height: 2 (SI): solver failed (Got "
                            "max(eta)/depth = 2.0134 in iteration 5, true)"]
    assert plain_numbers("np.float64(-1.5e-05)") == "-1.5e-05"
    m = format_input_error(InputError("buoy.initial_position",
                                      np.array([0.0, np.float64(1.5), np.nan]), "finite"))
    assert m == "buoy.initial_position: [0, 1.5, nan] (SI): finite"


# -- the bundled examples ---------------------------------------------------------------------

@pytest.mark.parametrize("name", example_names())
def test_bundled_examples_pass_clean(name):
    # no warning either: none of the examples is suspect (their time steps are 1-10 % of the
    # shortest forcing period, their taut tethers carry a tenth of the pull the buoy can give)
    case = load_case(name)
    assert check_case(case) == []
