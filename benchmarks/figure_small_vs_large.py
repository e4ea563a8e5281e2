"""Figure for docs/theory/small-angle.md: pitch amplitude against wave slope, both formulations.

Run: ``python benchmarks/figure_small_vs_large.py [--quick]``
(writes docs/figures/small_vs_large_angle.png).

The thesis's sphere case (tests/_peers/coupling_cases.py, T 4 s, 3.44 m depth,
k = 0.31 1/m) in Airy waves of increasing height; 16 s runs (3 s ramp), amplitudes as half the
range over the last 8 s; tolerances 1e-5 so that the iteration errors do not show. Left: pitch
amplitude [deg] of the small-angle and large-angle formulations against the wave slope k H / 2
[deg]; right: their difference (max |pitch_small - pitch_large| over the window, relative to
the large-angle range) and the same for heave and surge.
"""

import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from _root import ROOT  # the repository root, put on sys.path for tests._peers

# isort: split
from tests._peers.coupling_cases import thesis_sphere

from tetherdyn.coupling import (
    CoupledOptions,
    SmallAngleOptions,
    simulate_coupled,
    simulate_small_angle,
)
from tetherdyn.statics import solve_equilibrium
from tetherdyn.waves.dispersion import wave_number


def main(quick: bool) -> None:
    heights = [0.1, 0.3, 0.8] if quick else [0.05, 0.1, 0.2, 0.35, 0.5, 0.65, 0.8, 1.0]
    dur = 16.0
    s0 = thesis_sphere(height=0.1)
    depth = float(s0.kernel_env[1][0])
    k = float(wave_number(2 * math.pi / 4.0, depth, float(s0.kernel_env[1][1])))
    rows = []
    for h in heights:
        s = thesis_sphere(height=h, period=4.0, ramp=3.0)
        eq = solve_equilibrium(s)
        kw = {"tol": 1e-5, "coupling_tol": 1e-5, "shape_interval": 4.0}
        sa = simulate_small_angle(s, 0.066, dur, SmallAngleOptions(**kw), initial=eq)
        la = simulate_coupled(s, 0.066, dur, CoupledOptions(substeps=40, **kw), initial=eq)
        n = len(sa.time) // 2
        amp = [0.5 * np.degrees(np.ptp(r.rotation_vector[n:, 1])) for r in (sa, la)]
        diff = {}
        for name, a, b in (("pitch", sa.rotation_vector[n:, 1], la.rotation_vector[n:, 1]),
                           ("heave", sa.position[n:, 2], la.position[n:, 2]),
                           ("surge", sa.position[n:, 0], la.position[n:, 0])):
            diff[name] = np.max(np.abs(a - b)) / np.ptp(b)
        slope = math.degrees(0.5 * k * h)
        rows.append((slope, amp[0], amp[1], diff))
        print(f"H {h:.2f} m, slope {slope:.2f} deg: pitch {amp[0]:.3f} / {amp[1]:.3f} deg, "
              f"differences {', '.join(f'{a} {100 * b:.2f} %' for a, b in diff.items())}; "
              f"{sa.message} | {la.message}")
    sl = np.array([r[0] for r in rows])
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
    ax[0].plot(sl, [r[1] for r in rows], "o-", label="small angle (2.19, Newmark)")
    ax[0].plot(sl, [r[2] for r in rows], "s--", label="large angle (Euler parameters)")
    ax[0].set_xlabel("wave slope kH/2 [deg]")
    ax[0].set_ylabel("pitch amplitude [deg]")
    ax[0].legend(fontsize=8)
    ax[0].grid(alpha=0.3)
    for name, mk in (("pitch", "o-"), ("heave", "^-"), ("surge", "v-")):
        ax[1].plot(sl, [100 * r[3][name] for r in rows], mk, label=name)
    ax[1].axhline(2.0, color="k", lw=0.8, ls=":")
    ax[1].set_xlabel("wave slope kH/2 [deg]")
    ax[1].set_ylabel("max |small - large| / range [%]")
    ax[1].legend(fontsize=8)
    ax[1].grid(alpha=0.3)
    fig.suptitle("Thesis sphere, T = 4 s: small- vs large-angle formulation", fontsize=10)
    fig.tight_layout()
    out = ROOT / "docs/figures/small_vs_large_angle.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main("--quick" in sys.argv)
