"""The arrays a coupled block kernel writes its results into, and the state it carries.

Named tuples of NumPy arrays (field access compiles like indexing). ``rows`` is the number of
output rows of a block (its steps, plus the initial state in the first block), L the legs
(at least one slot), p the most output points of a leg, m the shape snapshots of the block.
"""

from __future__ import annotations

from collections import namedtuple

import numpy as np

#: Slots of the ``counters`` (N_K,) int array both coupled kernels carry: steps done, buoy
#: steps taken (the large-angle ABM4 start), events logged into the block's log (the scaffold
#: resets it before each block, :func:`tetherdyn.coupling.scaffold.run_blocks`; may exceed the
#: log's capacity), steps accepted without convergence, status
#: (:class:`tetherdyn.enums.StepStatus`), retried steps and the Jacobian-reuse flag (small
#: angle).
K_STEP, K_TAKEN, K_NEV, K_NBAD, K_STATUS, K_NRETRY, K_JACOK = 0, 1, 2, 3, 4, 5, 6
N_K = 8

__all__ = ["CoupledRows", "CoupledState", "EventArrays", "ShapeRows", "SmallAngleRows",
           "SmallAngleState"]

EventArrays = namedtuple("EventArrays", "time leg kind value")
EventArrays.__doc__ = """Event log of a block of steps, capacity n: time (n,) [s], leg (n,) int
(-1: the buoy or the coupling iteration), kind (n,) int (:class:`tetherdyn.enums.Event`), value
(n,) (coupling error, line residual, minimum tension [N] or a count)."""

ShapeRows = namedtuple("ShapeRows", "time position tension velocity")
ShapeRows.__doc__ = """Line-shape snapshots of a block: time (m,) [s], position (m, L, p, 3)
[m], tension magnitude (m, L, p) [N], velocity (m, L, p, 3) [m/s]; nan-padded."""

CoupledRows = namedtuple("CoupledRows",
                         "time y acc eta ten cit cerr bit bbad lit lres lst")
CoupledRows.__doc__ = """Per-step outputs of the large-angle kernel: time (rows,) [s]; y (rows,
13) buoy state (r [m], Euler parameters, v [m/s], omega' body [rad/s]); acc (rows, 6) (r''
global [m/s^2], omega' rate body [rad/s^2]); eta (rows,) elevation at G [m]; ten (rows, L, 2, 3)
tension vector at the anchor and the buoy [N]; cit (rows,) buoy-line iterations; cerr (rows,)
last relative change; bit (rows,) buoy corrector passes; bbad (rows,) unconverged sub-steps;
lit (rows, L) line Newton iterations; lres (rows, L) line residual; lst (rows, L) line status
(:class:`tetherdyn.enums.LineStatus`)."""

SmallAngleRows = namedtuple("SmallAngleRows",
                            "time x v a eta ten cit cerr jev retry lit lres lst")
SmallAngleRows.__doc__ = """Per-step outputs of the small-angle kernel: time (rows,) [s]; x, v,
a (rows, 6) X = (x_G [m], theta [rad]) and its Newmark rates; eta (rows,) [m]; ten (rows, L, 2,
3) [N]; cit (rows,) buoy Newton iterations; cerr (rows,) last error; jev (rows,) Jacobian
evaluations; retry (rows,) 1 if the step was retried; lit, lres, lst (rows, L) as in
:data:`CoupledRows`."""

CoupledState = namedtuple("CoupledState", "y acc f0 fhist fbuoy slack counters")
CoupledState.__doc__ = """What the large-angle kernel carries between blocks (updated in place):
y (13,) buoy state at the last accepted time; acc (6,) its accelerations; f0 (13,) its
derivative; fhist (4, 13) ABM4 history; fbuoy (3, L, 3) forces on the buoy at t_n-1, t_n and
the latest iterate [N]; slack (L,) slack flags; counters (see ``K_*`` of
:mod:`tetherdyn.coupling.kernel`)."""

SmallAngleState = namedtuple("SmallAngleState", "x v a slack counters jac")
SmallAngleState.__doc__ = """What the small-angle kernel carries between blocks (updated in
place): x, v, a (6,) X and its Newmark rates; slack (L,) slack flags; counters (see ``K_*`` of
:mod:`tetherdyn.coupling.small_angle_kernel`); jac (6, 6) the reused Jacobian."""


def coupled_rows(rows: int, legs: int) -> CoupledRows:
    """Zeroed :data:`CoupledRows` for ``rows`` rows and ``legs`` leg slots."""
    z, i8 = np.zeros, np.int64
    return CoupledRows(z(rows), z((rows, 13)), z((rows, 6)), z(rows), z((rows, legs, 2, 3)),
                       z(rows, i8), z(rows), z(rows, i8), z(rows, i8), z((rows, legs), i8),
                       z((rows, legs)), z((rows, legs), i8))


def small_angle_rows(rows: int, legs: int) -> SmallAngleRows:
    """Zeroed :data:`SmallAngleRows` for ``rows`` rows and ``legs`` leg slots."""
    z, i8 = np.zeros, np.int64
    return SmallAngleRows(z(rows), z((rows, 6)), z((rows, 6)), z((rows, 6)), z(rows),
                          z((rows, legs, 2, 3)), z(rows, i8), z(rows), z(rows, i8),
                          z(rows, i8), z((rows, legs), i8), z((rows, legs)),
                          z((rows, legs), i8))
