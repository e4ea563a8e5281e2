"""Runaway detection of a coupled run: buoy motion faster than its inputs can drive.

A moored or free buoy is a passive system: the sea, the current, the wind and the user's
loads put energy in, drag and radiation take it out. Its speeds are therefore bounded by the
speeds of what drives it, plus what its initial state holds. :func:`runaway_bounds` turns a
run's inputs into two **speed scales** (docs/theory/coupling.md, "Runaway detection"),

.. math:: V_d = U_w + U_c + U_a + \\sqrt{2 W_d / m}, \\qquad
          V_0 = |\\mathbf v_0| + R\\,|\\boldsymbol\\omega_0| + \\sqrt{2 W_0 / m},

.. math:: W_d = L \\sum_j |\\mathbf F_j|_{max}
              + \\pi \\sum_j |\\mathbf r_j|\\,|\\mathbf F_j|_{max}, \\qquad
          W_0 = 2R\\,|\\mathbf F_0| + \\pi\\,|\\mathbf M_0|,

with U_w the largest wave-particle speed at the surface, U_c the largest current speed, U_a
the largest wind speed (wind drag vanishes when the buoy moves with the wind), W_d a bound of
the work of the concentrated loads F_j (at r_j from G) over the reach L (the longest leg plus
2 R, the depth plus 2 R for a free buoy: a load can push a soft mooring far) and half a turn;
v_0 and omega_0 the initial velocities, R the buoy's size (the larger of its largest radius
and half its height), m its mass, and W_0 a bound of the work of the initial static imbalance
(net force F_0 and moment M_0 on the buoy at rest at t = 0): a buoy started off its
equilibrium by delta, with a linear restoring force, gets F_0 delta / 2 from it, which
2 R |F_0| bounds for offsets up to 4 R.

A run is a **runaway** when the speed of G exceeds ``margin * V_d + 3 V_0`` or its angular
speed exceeds that over R (the spin that moves the buoy's rim at that speed). The margin
(:data:`MARGIN`, 10, i.e. 100 times the energy the inputs supply at the buoy's scale) keeps
resonant responses, whose speeds are a few times the fluid's, far from the bound; the initial
state's energy cannot grow without input, so its factor (:data:`INITIAL_MARGIN`, 3, i.e. 9 on
the energy) covers only the estimate of W_0 (offsets up to 36 R). In calm water, from rest at
equilibrium, the bound is a small speed: motion beyond it is energy that grew with no input
(an unstable scheme or model), caught long before it overflows.

The check runs on every block of output rows (:func:`first_runaway`); the run ends at the
first row beyond the bound, which is kept with the rows before it, and the rows the block
computed after it are dropped, with their events and their steps in the run's counts of
unconverged and retried steps (loop status runaway; an event ``buoy_speed_runaway`` or
``buoy_spin_runaway`` with that row's time and value).

The linear-wave bound is the particle speed at the still-water level; with ``extrapolation``
or no stretching the speed above it under a crest is larger by at most a factor
:math:`e^{k\\eta}` per component, which the margin covers for non-breaking seas.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from tetherdyn.buoy.spec import BuoySpec
from tetherdyn.coupling.system import CoupledSystem
from tetherdyn.enums import Event, WaveKind, event_name
from tetherdyn.waves.field import (
    C_SPEED,
    DEPTH,
    F_OMEGA,
    RAMP,
    WAVE_KIND,
    G,
    PackedEnv,
    elevation,
    wave_point,
)

__all__ = ["INITIAL_MARGIN", "MARGIN", "RunawayBounds", "first_runaway", "fluid_speed_scale",
           "runaway_bounds", "system_bounds"]

#: Factor on the inputs' speed scale beyond which motion is a runaway [-] (module docstring).
MARGIN = 10.0
#: Factor on the initial state's speed scale [-]: the energy of the initial state cannot grow
#: without input, so a factor of 3 (9 on the energy) covers only the bound's own estimate of it.
INITIAL_MARGIN = 3.0
#: Floor of the speed scale, as a fraction of sqrt(g R) [-]: keeps the bound positive for a
#: buoy at rest in calm water with an exact equilibrium (1e-3 of the speed of a fall over R).
FLOOR = 1e-3
#: Samples per period of a Fourier (stream-function) wave when its crest speed is found.
FOURIER_SAMPLES = 64

SPEED_KIND = event_name(Event.BUOY_SPEED_RUNAWAY)
SPIN_KIND = event_name(Event.BUOY_SPIN_RUNAWAY)


@dataclass(frozen=True)
class RunawayBounds:
    """Speed and spin beyond which a coupled run is a runaway (module docstring).

    Attributes
    ----------
    speed : float
        Bound of the speed of G [m/s]: ``margin * driven + INITIAL_MARGIN * initial``.
    spin : float
        Bound of the angular speed |omega| [rad/s]: ``speed / R``.
    driven : float
        Speed scale of what drives the buoy: sea, wind and loads [m/s].
    initial : float
        Speed scale of the initial state's energy [m/s].
    margin : float
        Factor on ``driven`` [-].
    """

    speed: float
    spin: float
    driven: float
    initial: float
    margin: float = MARGIN

    def describe(self) -> str:
        """What the speed bound is made of, in words."""
        return (f"{self.margin:g} x the {self.driven:.3g} m/s the sea, wind and loads can "
                f"drive + {INITIAL_MARGIN:g} x the {self.initial:.3g} m/s of the initial "
                "state's energy")


def fluid_speed_scale(env: PackedEnv, x: float, y: float) -> float:
    """Largest fluid speed the sea can have at the surface above (x, y) [m/s], waves + current.

    A sum of linear components: :math:`\\sum_i a_i\\,\\omega_i\\coth(k_i h)`, the surface
    particle speed of every component in phase (an upper bound of the linear kinematics with
    Wheeler stretching, and of the sea state's actual maximum). A Fourier wave: the largest
    particle speed just below its surface over one period, sampled at
    :data:`FOURIER_SAMPLES` times after the ramp. The current: its largest speed.
    """
    ipar, rpar = env.ipar, env.rpar
    h = float(rpar[DEPTH])
    u_w = 0.0
    kind = int(ipar[WAVE_KIND])
    if kind == WaveKind.LINEAR_SUM and env.comp.shape[0]:
        a, om, k = env.comp[:, 0], env.comp[:, 1], env.comp[:, 2]
        kh = np.maximum(k * h, 1e-12)
        u_w = float(np.sum(np.abs(a) * om / np.tanh(kh)))
    elif kind == WaveKind.FOURIER and rpar[F_OMEGA] > 0.0:
        period = 2.0 * math.pi / float(rpar[F_OMEGA])
        t0 = float(rpar[RAMP])
        for j in range(FOURIER_SAMPLES):
            t = t0 + j * period / FOURIER_SAMPLES
            z = float(elevation(env, x, y, t)) - 1e-9 * (1.0 + h)
            _, ux, uy, uz, _, _, _ = wave_point(env, x, y, z, t)
            u_w = max(u_w, math.sqrt(ux * ux + uy * uy + uz * uz))
    u_c = abs(float(rpar[C_SPEED]))
    if env.current.shape[0]:
        u_c = max(u_c, float(np.max(np.abs(env.current[:, 1]))))
    return u_w + u_c


def _load_bounds(buoy: BuoySpec) -> tuple[float, float, float]:
    """(largest wind speed [m/s], sum of the concentrated loads' largest force [N] and of
    their largest moment about G [N m]) of a buoy."""
    u_a = max((float(np.linalg.norm(w.velocity)) for w in buoy.wind_loads), default=0.0)
    force = moment = 0.0
    for ld in buoy.concentrated_loads:
        if ld.time == "table" and ld.table is not None and len(ld.table):
            fmax = float(np.max(np.linalg.norm(np.asarray(ld.table)[:, 1:4], axis=1)))
        else:
            fmax = float(np.linalg.norm(ld.force)) + float(np.linalg.norm(ld.amplitude))
        force += fmax
        moment += float(np.linalg.norm(ld.point)) * fmax
    return u_a, force, moment


def runaway_bounds(buoy: BuoySpec, env: PackedEnv, leg_lengths: Iterable[float],
                   position: NDArray[np.float64], velocity: NDArray[np.float64],
                   omega: NDArray[np.float64], residual: NDArray[np.float64],
                   margin: float = MARGIN) -> RunawayBounds:
    """The :class:`RunawayBounds` of a run (module docstring).

    Parameters
    ----------
    buoy : BuoySpec
    env : PackedEnv
    leg_lengths : iterable of float
        Unstretched lengths of the legs [m] (none: a free buoy, reach = depth).
    position, velocity, omega : (3,) float
        Initial position of G [m], its velocity [m/s] and the angular velocity [rad/s].
    residual : (6,) float
        Net force [N] and moment about G [N m] on the buoy at rest at t = 0.
    margin : float
        Factor on the driven speed scale (default :data:`MARGIN`).
    """
    size = max(float(buoy.shape.max_radius), 0.5 * float(buoy.shape.height))
    depth = float(env.rpar[DEPTH])
    lengths = [float(x) for x in leg_lengths]
    reach = (max(lengths) if lengths else depth) + 2.0 * size
    u_a, f_loads, m_loads = _load_bounds(buoy)
    res = np.asarray(residual, dtype=np.float64)
    mass = float(buoy.mass)
    driven = (fluid_speed_scale(env, float(position[0]), float(position[1])) + u_a
              + math.sqrt(2.0 * (f_loads * reach + m_loads * math.pi) / mass))
    work0 = 2.0 * size * float(np.linalg.norm(res[0:3])) + math.pi * float(
        np.linalg.norm(res[3:6]))
    initial = (float(np.linalg.norm(velocity)) + size * float(np.linalg.norm(omega))
               + math.sqrt(2.0 * work0 / mass))
    initial = max(initial, FLOOR * math.sqrt(float(env.rpar[G]) * size))
    speed = margin * driven + INITIAL_MARGIN * initial
    return RunawayBounds(speed, speed / size, driven, initial, margin)


def system_bounds(system: CoupledSystem, margin: float | None, env: PackedEnv,
                  position: NDArray[np.float64], velocity: NDArray[np.float64],
                  omega: NDArray[np.float64], residual: NDArray[np.float64]
                  ) -> RunawayBounds | None:
    """:func:`runaway_bounds` of a coupled system's run (its buoy and legs), or ``None`` when
    ``margin`` is ``None`` (the run's ``runaway_margin``: no check)."""
    if margin is None:
        return None
    return runaway_bounds(system.buoy, env, [float(lg.length) for lg in system.legs], position,
                          velocity, omega, residual, float(margin))


def first_runaway(bounds: RunawayBounds, time: NDArray[np.float64],
                  velocity: NDArray[np.float64], omega: NDArray[np.float64]
                  ) -> tuple[float, str, float, str] | None:
    """The first row of a block whose speed or spin exceeds ``bounds``, or ``None``.

    Returns ``(time [s], event kind, value, message)``; the speed is checked first at a row
    where both exceed. Non-finite rows are left to the loop's own check.
    """
    speed = np.linalg.norm(velocity, axis=1)
    spin = np.linalg.norm(omega, axis=1)
    over = (speed > bounds.speed) | (spin > bounds.spin)
    idx = np.flatnonzero(over)
    if idx.size == 0:
        return None
    i = int(idx[0])
    t = float(time[i])
    if speed[i] > bounds.speed:
        return (t, SPEED_KIND, float(speed[i]),
                f"buoy speed {speed[i]:.4g} m/s beyond its bound {bounds.speed:.4g} m/s "
                f"({bounds.describe()}): runaway")
    return (t, SPIN_KIND, float(spin[i]),
            f"buoy angular speed {spin[i]:.4g} rad/s beyond its bound {bounds.spin:.4g} rad/s "
            f"(the spin that moves its rim at {bounds.speed:.4g} m/s: {bounds.describe()}): "
            "runaway")
