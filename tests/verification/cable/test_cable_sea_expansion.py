"""A line in a 200-component sea: the local expansion of the sea changes nothing that matters.

The line is leg_1 of the bundled example ``three_leg_buoy_jonswap_current`` (120 m of 22 mm
chain in that example's JONSWAP sea, 200 components, with its sheared current and seabed), its
fairlead driven along the path of the coupled run (fixture ``three_leg_fairlead``:
``tests/regression/cable/data/three_leg_leg1_fairlead.csv``), for
the first 10 s. The reference is the same line with every evaluation of the sea done exactly
(the expansion switched off: radius 0), which tests/verification/waves checks against Airy
theory. Both runs use a Newton tolerance of 1e-8, so that what is compared is the sea and not
where each Newton stopped (at the default 1e-3 two runs that differ by round-off differ by up
to ~100 N here).
"""

from __future__ import annotations

import numpy as np

from tetherdyn.cable.ends import TabulatedMotion
from tetherdyn.cable.simulate import LineRunOptions, simulate_line
from tetherdyn.model.compile import compile_environment
from tetherdyn.model.compile_lines import compile_line, compile_seabed
from tetherdyn.waves.field import X_RADIUS


def test_end_tensions_with_and_without_the_expansion_agree(three_leg_case, three_leg_fairlead):
    case = three_leg_case
    leg = compile_line(case, 0)
    data = three_leg_fairlead
    drive = TabulatedMotion(data[:, 0], data[:, 1:4])
    env = compile_environment(case)
    assert env.kernel.rpar[X_RADIUS] > 0.0  # the example's sea is expanded
    exact = env.kernel._replace(rpar=env.kernel.rpar.copy())
    exact[1][X_RADIUS] = 0.0
    runs = [simulate_line(leg.line_type, leg.length, e, leg.start, drive, 0.2, 10.0,
                          seabed=compile_seabed(case),
                          options=LineRunOptions(n_points=leg.n_points, tol=1e-8))
            for e in (env.kernel, exact)]
    for name in ("tension_start_magnitude", "tension_end_magnitude"):
        a, b = (np.asarray(getattr(r, name)) for r in runs)
        # 1e-5 of the tension's range: the expansion is exact to 1e-4 of the sea's largest
        # velocity by construction and to ~1e-6 of the local one in practice
        # (tests/unit/waves/test_local_expansion.py); measured here ~2e-7 of the range.
        assert np.max(np.abs(a - b)) <= 1e-5 * np.ptp(b), name
        assert np.ptp(b) > 500.0  # the sea moves the line: a comparison of something
