"""A changed kernel source is recompiled: :func:`tetherdyn._jit.invalidate_stale_cache`.

Numba checks a cached kernel only against its own source file. A kernel that calls a kernel of
another module carries the callee's machine code in its cache entry, so after an edit of the
callee alone Numba would load the caller's stale entry. ``tetherdyn._jit`` fingerprints every
kernel-bearing source file at import and drops all cache files when one changed.

Each test copies ``_jit.py`` into a small package of its own beside two kernel modules (a callee
and its caller), with its own ``NUMBA_CACHE_DIR``, and runs it in fresh processes: the caller
gives the callee's new result after the callee's source changes, and the stamp changes with it.
The same package without the fingerprint's call at import serves the stale result, which shows
that the test exercises the case the fingerprint exists for.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numba
import pytest

import tetherdyn._jit

pytestmark = pytest.mark.skipif(numba.config.DISABLE_JIT, reason="needs the JIT")

PACKAGE = "jit_cache_probe"

CALLEE = '''
from jit_cache_probe._jit import njit

@njit
def inner(x):
    return x + {increment}
'''

CALLER = '''
from jit_cache_probe._jit import njit
from jit_cache_probe.callee import inner

@njit
def outer(x):
    return 2.0 * inner(x)
'''

#: One process: import the package (the fingerprint is checked at import), call the caller, and
#: report its result and Numba's cache statistics for it.
PROBE = '''
import json
from jit_cache_probe.caller import outer
value = outer(1.0)
stats = outer.stats
print(json.dumps({"value": value, "hits": sum(stats.cache_hits.values()),
                  "misses": sum(stats.cache_misses.values())}))
'''


def _package(root: Path, fingerprint: bool) -> Path:
    """The probe package under ``root``: ``_jit.py`` (with or without its call at import), a
    callee returning x + 1 and its caller."""
    pkg = root / PACKAGE
    pkg.mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    source = Path(tetherdyn._jit.__file__).read_text()
    call = "\ninvalidate_stale_cache()\n"
    assert source.rstrip().endswith(call.strip())
    if not fingerprint:
        source = source.rstrip()[: -len(call.strip())] + "\n"
    (pkg / "_jit.py").write_text(source)
    (pkg / "callee.py").write_text(CALLEE.format(increment="1.0"))
    (pkg / "caller.py").write_text(CALLER)
    return pkg


def _run(root: Path, cache: Path) -> dict:
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_DISABLE_JIT"}
    env["PYTHONPATH"] = os.pathsep.join([str(root), env.get("PYTHONPATH", "")])
    env["NUMBA_CACHE_DIR"] = str(cache)
    p = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True, text=True,
                       timeout=300, check=False)
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout.strip().splitlines()[-1])


def _edit_callee(pkg: Path) -> None:
    """x + 1 becomes x + 3 (the same length: only the content and the time change)."""
    f = pkg / "callee.py"
    f.write_text(CALLEE.format(increment="3.0"))
    st = f.stat()
    os.utime(f, ns=(st.st_atime_ns, st.st_mtime_ns + 10**9))


def _stamp(cache: Path) -> str:
    return (cache / "__pycache__" / "numba-sources.sha1").read_text()


def test_edited_callee_is_recompiled_and_the_stamp_changes(tmp_path: Path) -> None:
    root, cache = tmp_path / "src", tmp_path / "cache"
    pkg = _package(root, fingerprint=True)
    first = _run(root, cache)
    assert first == {"value": 4.0, "hits": 0, "misses": 1}
    stamp = _stamp(cache)
    again = _run(root, cache)  # nothing changed: the compiled code comes from the cache
    assert again == {"value": 4.0, "hits": 1, "misses": 0}
    assert _stamp(cache) == stamp
    _edit_callee(pkg)
    edited = _run(root, cache)
    assert edited["value"] == 8.0  # 2 (1 + 3): the new callee, compiled anew
    assert edited["misses"] == 1
    assert _stamp(cache) != stamp
    assert _run(root, cache) == {"value": 8.0, "hits": 1, "misses": 0}  # cached again


def test_without_the_fingerprint_the_stale_caller_runs(tmp_path: Path) -> None:
    root, cache = tmp_path / "src", tmp_path / "cache"
    pkg = _package(root, fingerprint=False)
    assert _run(root, cache)["value"] == 4.0
    _edit_callee(pkg)
    stale = _run(root, cache)
    assert stale == {"value": 4.0, "hits": 1, "misses": 0}  # the old callee's code
