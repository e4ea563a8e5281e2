"""The Numba policy of :mod:`tetherdyn._jit`: one compiled specialization per argument type.

Numba's own dispatcher compiles a callee once per literal constant it is called with from
compiled code (``g(x, True)`` and ``g(x, False)`` are two compilations, and so is everything
``g`` passes the flag on to); :class:`tetherdyn._jit.KernelDispatcher` types such calls with
plain types. The kernels are written to a module file because Numba caches only functions
defined in a file.
"""

from __future__ import annotations

import importlib.util
import sys

import numba
import pytest

pytestmark = pytest.mark.skipif(numba.config.DISABLE_JIT, reason="needs the JIT")

KERNELS = '''
from tetherdyn._jit import njit

@njit
def inner(x, flag, code):
    return x + code if flag else x - code

@njit
def middle(x, flag, code):
    return inner(x, flag, code)

@njit
def outer(x):
    return middle(x, True, 1) + middle(x, False, 2) + middle(x, x > 0.0, 3)
'''


def _load(tmp_path):
    path = tmp_path / "kernels_under_test.py"
    path.write_text(KERNELS)
    spec = importlib.util.spec_from_file_location("kernels_under_test", path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod
    spec.loader.exec_module(mod)
    return mod


def test_constants_do_not_multiply_compilations(tmp_path, monkeypatch) -> None:
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "cache"))
    mod = _load(tmp_path)
    # the branches are taken at run time, not compiled away: (1 + 1) + (1 - 2) + (1 + 3) and
    # (-1 + 1) + (-1 - 2) + (-1 - 3)
    assert mod.outer(1.0) == 5.0
    assert mod.outer(-1.0) == -7.0
    # three call sites with two literal flags and three literal codes: one compilation each
    assert len(mod.middle.signatures) == 1
    assert len(mod.inner.signatures) == 1
    assert str(mod.inner.signatures[0]) == "(float64, bool, int64)"


def test_kernels_compile_at_the_kernel_level_unless_numba_opt_is_set(tmp_path,
                                                                     monkeypatch) -> None:
    # KernelDispatcher compiles at KERNEL_OPT (a fifth less compile time, the same machine
    # results on the package's kernels: benchmarks/README.md) and gives Numba's own level
    # back afterwards; a user's NUMBA_OPT is left alone. Observed where LLVM's passes are
    # built: the level of the full module and function passes (the cheap pre-pass before
    # reference pruning runs at Numba's own fixed level)
    from numba.core import codegen

    from tetherdyn import _jit

    if not hasattr(codegen.CPUCodegen, "_pass_builder"):
        pytest.skip("this Numba builds its pass managers otherwise")
    levels: list[int] = []
    build = codegen.CPUCodegen._pass_builder

    def spy(self, **kwargs):
        if "opt" not in kwargs:  # the full passes take the configured level
            levels.append(int(numba.config.OPT))
        return build(self, **kwargs)

    monkeypatch.setattr(codegen.CPUCodegen, "_pass_builder", spy)
    monkeypatch.setattr(numba.config, "OPT", numba.config.OPT)  # restored after the test
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("NUMBA_OPT", raising=False)
    numba.core.config.reload_config()
    before = int(numba.config.OPT)
    assert _load(tmp_path).outer(1.0) == 5.0
    assert levels and set(levels) == {_jit.KERNEL_OPT}
    assert int(numba.config.OPT) == before
    levels.clear()
    monkeypatch.setenv("NUMBA_OPT", "2")
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "cache2"))  # not the level-1 code
    numba.core.config.reload_config()  # the kernels' caches are set up as they are defined
    assert _load(tmp_path).outer(2.0) == 8.0  # (2 + 1) + (2 - 2) + (2 + 3)
    assert levels and set(levels) == {2}


def test_the_optimization_level_is_part_of_the_cache_fingerprint(monkeypatch) -> None:
    # Numba's cache index does not record the level: code compiled at another one must not load
    from tetherdyn import _jit

    monkeypatch.delenv("NUMBA_OPT", raising=False)
    default = _jit._fingerprint()
    monkeypatch.setenv("NUMBA_OPT", "3")
    assert _jit._fingerprint() != default
    monkeypatch.setenv("NUMBA_OPT", str(_jit.KERNEL_OPT))
    assert _jit._fingerprint() == default
