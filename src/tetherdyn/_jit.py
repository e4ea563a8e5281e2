"""The one place that decides the Numba policy.

Every compiled kernel in tetherdyn is decorated with :func:`njit` from this module:
nopython mode, ``cache=True`` (compiled code is kept next to the sources, so the second run of a
process starts warm), and **no fastmath** (results must be reproducible bit for bit and IEEE
semantics are needed for NaN detection).

Set the documented environment variable ``NUMBA_DISABLE_JIT=1`` to run every kernel as plain
Python (used in CI for coverage and to check that the kernels are valid Python).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeVar, cast

import numba

F = TypeVar("F", bound=Callable[..., Any])

#: Options applied to every kernel. ``error_model='numpy'`` makes 1/0 give inf instead of raising,
#: so kernels check for non-finite values explicitly and report them as events.
JIT_OPTIONS: dict[str, Any] = {"cache": True, "fastmath": False, "error_model": "numpy"}


def njit(func: F) -> F:
    """Compile ``func`` in nopython mode with the project's policy (:data:`JIT_OPTIONS`)."""
    return cast(F, numba.njit(**JIT_OPTIONS)(func))


def njit_nocache(func: F) -> F:
    """Compile ``func`` like :func:`njit` but without on-disk caching.

    Only for kernels that take another compiled function as an argument (generic integrator
    drivers used in tests): Numba can never hit its cache for those, and would write a new cache
    file in every process.
    """
    return cast(F, numba.njit(**{**JIT_OPTIONS, "cache": False})(func))
