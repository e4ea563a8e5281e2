"""The public names at the top of the package: light to import, each resolving to its module's
object, and ``load_case`` / ``run`` reporting input errors as the command line does.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

import tetherdyn
from tetherdyn.cli.main import main

INIT = Path(tetherdyn.__file__)
#: Heavy dependencies ``import tetherdyn`` must not load (``tetherdyn --help`` stays fast).
HEAVY = ("numba", "scipy", "pint", "numpy", "xarray", "pydantic", "netCDF4", "yaml")


def test_import_loads_no_heavy_dependency():
    code = ("import sys, tetherdyn; "
            f"print(sorted(m for m in {HEAVY!r} if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == "[]"


def _type_checking_imports() -> dict[str, str]:
    """Name -> module of the imports under ``if TYPE_CHECKING:`` in ``tetherdyn/__init__.py``."""
    tree = ast.parse(INIT.read_text())
    block = next(n for n in tree.body if isinstance(n, ast.If)
                 and isinstance(n.test, ast.Name) and n.test.id == "TYPE_CHECKING")
    return {a.name: imp.module for imp in block.body if isinstance(imp, ast.ImportFrom)
            for a in imp.names if imp.module is not None}


def test_public_names_agree_and_resolve():
    exports = tetherdyn._EXPORTS
    assert set(tetherdyn.__all__) == {"__version__", *exports}
    assert _type_checking_imports() == exports
    for name, module in exports.items():
        value = getattr(tetherdyn, name)
        assert value is getattr(sys.modules[module], name), name
        assert name in dir(tetherdyn)


def test_the_names_a_script_needs_are_at_the_top():
    # issue 24, part 6: the case API, the host-code API, one line, and the result types
    for name in ("load_case", "run", "resume", "open_result", "Mooring", "simulate_line",
                 "solve_line_statics", "simulate_buoy", "simulate_coupled", "CaseRun",
                 "LineRun", "LineStatics", "BuoyRun", "CoupledRun"):
        assert name in tetherdyn.__all__, name
    assert isinstance(tetherdyn.CaseRun, type) and isinstance(tetherdyn.Mooring, type)


def test_unknown_name_is_an_attribute_error():
    with pytest.raises(AttributeError, match="no attribute 'simulate_everything'"):
        tetherdyn.simulate_everything  # noqa: B018


def test_load_case_takes_a_name_or_a_path():
    from tetherdyn.io.case import example_path

    by_name = tetherdyn.load_case("chain_catenary")
    assert by_name.source == example_path("chain_catenary").resolve()
    assert tetherdyn.load_case(example_path("chain_catenary")).lines[0].name == \
        by_name.lines[0].name
    with pytest.raises(tetherdyn.CaseError, match="no such file or bundled example"):
        tetherdyn.load_case("chain_catenery")


def test_run_reports_input_errors():
    with pytest.raises(tetherdyn.CaseError) as info:
        tetherdyn.run("osu_sphere_test5", duration="0.01 s")
    assert info.value.messages == ["duration: 0.01 s: must be at least one time step (0.066 s)"]
    with pytest.raises(tetherdyn.CaseError) as info:
        tetherdyn.run("osu_sphere_test5", duration="3 m")
    (msg,) = info.value.messages
    assert msg.startswith("duration: '3 m': ")


def test_command_line_keeps_its_option_names(tmp_path: Path, capsys):
    code = main(["run", "osu_sphere_test5", "-o", str(tmp_path / "x.nc"),
                 "--duration", "0.01 s", "--no-progress"])
    assert code == 2
    assert "--duration: 0.01 s: must be at least one time step (0.066 s)" in \
        capsys.readouterr().err
    assert not (tmp_path / "x.nc").exists()
