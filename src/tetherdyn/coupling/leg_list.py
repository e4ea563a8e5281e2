"""The legs as the compiled coupled loops take them: a Numba typed list, built by cached kernels.

The coupled kernels (:mod:`tetherdyn.coupling.kernel`, :mod:`tetherdyn.coupling.
small_angle_kernel`) take the legs as a ``numba.typed.List`` of
:class:`~tetherdyn.cable.state.CompiledLeg` tuples, so that one compiled loop serves any
number of legs. A typed list filled from Python compiles the list's own methods for the item
type in every process, because Numba does not cache them: 3-6 s before every coupled run
(``benchmarks/profile_sphere.py``). Filled inside a cached kernel, that code is compiled once
and kept with the kernel, and building the list takes a few milliseconds.
"""

from __future__ import annotations

from typing import Any

from numba.typed import List

from tetherdyn._jit import njit
from tetherdyn.cable.state import CompiledLeg

__all__ = ["leg_list"]


@njit
def _start(item):
    """A typed list holding ``item``."""
    lst = List()
    lst.append(item)
    return lst


@njit
def _append(lst, item):
    lst.append(item)


def leg_list(items: list[CompiledLeg]) -> Any:
    """The typed list of ``items`` (at least one; all of the same types)."""
    if not items:
        raise ValueError("leg_list needs at least one leg")
    lst = _start(items[0])
    for it in items[1:]:
        _append(lst, it)
    return lst
