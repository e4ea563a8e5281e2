"""Synthetic chunks of a coupled run with closed-form motions (shared by the results tests).

Run as a script (``python tests/_peers/results_synthetic.py OUT.nc``) it streams chunks to
OUT.nc for ever, printing ``ready`` after the first chunk: the subprocess of the kill test.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

#: Motion parameters of the synthetic run: heave a sin(w t), pitch b sin(w t) about y.
A_HEAVE, B_PITCH, OMEGA = 0.2, 0.1, 2.0 * math.pi / 2.5
G0 = np.array([1.0, 2.0, -0.3])
T_MEAN, T_AMP = 50.0, 10.0
LEGS = ("tether", "aux")
N_NODES = (5, 3)


def layout():
    from tetherdyn.model.result import ResultLayout

    return ResultLayout(LEGS, ("anchor", "anchor"), ("buoy", "buoy"))


def chunk(i0: int, n: int, dt: float = 0.05, shapes_every: int = 10) -> dict:
    """Steps i0 .. i0+n-1 of the synthetic run, with closed-form kinematics."""
    k = np.arange(i0, i0 + n)
    t = k * dt
    s, c = np.sin(OMEGA * t), np.cos(OMEGA * t)
    pos = np.tile(G0, (n, 1))
    pos[:, 2] += A_HEAVE * s
    th = B_PITCH * s  # rotation about y by th: e = (cos th/2, 0, sin th/2, 0)
    q = np.column_stack([np.cos(th / 2), np.zeros(n), np.sin(th / 2), np.zeros(n)])
    vel = np.zeros((n, 3))
    vel[:, 2] = A_HEAVE * OMEGA * c
    wb = np.zeros((n, 3))
    wb[:, 1] = B_PITCH * OMEGA * c
    acc = np.zeros((n, 6))
    acc[:, 2] = -A_HEAVE * OMEGA**2 * s
    acc[:, 4] = -B_PITCH * OMEGA**2 * s
    f = np.zeros((n, 2, 2, 3))  # internal tension T, pointing from anchor (start) to buoy
    f[:, 0, 1, 2] = T_MEAN + T_AMP * s
    f[:, 0, 0, 2] = T_MEAN + T_AMP * s - 5.0
    f[:, 1, 1, 0] = 3.0
    f[:, 1, 1, 2] = 4.0  # |(3, 0, 4)| = 5 N
    f[:, 1, 0, 2] = 4.0
    out = {
        "time": t, "position": pos, "quaternion": q, "velocity": vel, "omega_body": wb,
        "acceleration": acc, "wave_elevation": 0.5 * s,
        "tension": f, "coupling_iterations": 2 + (k % 3),
        "line_iterations": np.column_stack([3 + (k % 2), 1 + 0 * k]),
        "line_residual": np.full((n, 2), 1e-8), "line_status": np.zeros((n, 2), int),
        "coupling_error": 1e-6 * (1 + (k % 5)),
        "buoy_corrector_iterations": 2 + 0 * k, "buoy_unconverged_substeps": 0 * k,
        "shape_s": np.array([np.linspace(0.0, 3.0, 5),
                             np.r_[np.linspace(0.0, 3.0, 3), np.nan, np.nan]]),
        "shape_n_points": np.array(N_NODES),
    }
    sel = k[k % shapes_every == 0]
    if sel.size:
        m = sel.size
        sp = np.zeros((m, 2, max(N_NODES), 3))
        for j, nn in enumerate(N_NODES):
            sp[:, j, :nn, 2] = np.linspace(-3.0, 0.0, nn)
            sp[:, j, :nn, 0] = j
        out["shape_time"] = sel * dt
        out["shape_position"] = sp
        out["shape_tension"] = np.full((m, 2, max(N_NODES)), T_MEAN)
        out["shape_velocity"] = np.zeros((m, 2, max(N_NODES), 3))
    bad = k[(k % 97) == 50]  # steps accepted without coupling convergence
    out["events"] = [(float(b * dt), -1, "coupling_not_converged", 1e-2, f"step {b}")
                     for b in bad]
    return out


def chunks(n_steps: int, size: int = 64, dt: float = 0.05) -> list[dict]:
    return [chunk(i, min(size, n_steps - i), dt) for i in range(0, n_steps, size)]


if __name__ == "__main__":
    import time

    from tetherdyn.io.netcdf import ResultWriter

    w = ResultWriter(Path(sys.argv[1]), layout())
    i = 0
    while True:
        w.append(chunk(i, 64))
        i += 64
        if i == 64:
            print("ready", flush=True)
        time.sleep(0.01)
