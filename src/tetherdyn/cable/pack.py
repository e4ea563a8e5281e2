"""Compile a line (type, length, seabed, discretization) into the flat arrays kernels read.

``props`` is a :class:`tetherdyn.cable.state.LineProps` ``(rp, ip, table, sub_s, seg, outn)``:

* ``rp`` float64[N_RP] and ``ip`` int64[N_IP] -- properties, indices in
  :mod:`tetherdyn.cable.rhs` (``P_*``, ``I_*``); law codes from
  :class:`tetherdyn.enums.StrainLaw`;
* ``table`` float64[n, 2] -- (strain, tension) rows of a table law (a dummy row otherwise);
* ``sub_s`` float64[S+1] -- unstretched arc length of the S+1 substep nodes [m];
* ``seg`` int64[M+1] -- substep-node indices of the M+1 shooting-segment boundaries;
* ``outn`` int64[N+1] -- substep-node indices of the ``n_points`` = N+1 output points
  (evenly spaced in s, the thesis's "integration points").

**Layout rule** (:func:`make_layout`). The N intervals between output points are each split into
``n_i`` equal substeps and into shooting segments so that, with the growth-rate estimate
:math:`\\lambda_i` of the linearized spatial problem in interval i,

* :math:`\\lambda_i h_{sub} \\le` :data:`C_SUB` (= 2.5): the collocation step reproduces the
  fastest growing/decaying mode to about 20 % per substep (:math:`R(\\mp 2.5)` = 0.098 / 10.1
  against :math:`e^{\\mp 2.5}` = 0.082 / 12.2) -- these modes are boundary layers of width
  :math:`1/\\lambda` near the ends and contact points, where the physics is already a local
  detail; the method is A-stable, so larger values stay bounded;
* :math:`\\lambda_i L_{seg} \\le` :data:`C_SEG` (= 3): error amplification per segment at most
  :math:`e^3 \\approx 20`.

The estimate is :math:`\\lambda^2 = [m_{eff}/(\\alpha\\Delta t)^2 + c_b/(\\alpha\\Delta t) + k_b]
/T` (transverse waves, :math:`m_{eff} = m + \\rho A C_{An}`, tension T; seabed foundation terms
only in intervals in or near contact), together with the axial :math:`\\lambda^2 = (m + \\rho A
C_{At})/(EA_\\tau (\\alpha\\Delta t)^2)`, with :math:`EA_\\tau = EA + B_A/(\\alpha\\Delta t)`
the stiffness of the time-discrete law of internal damping
(:func:`tetherdyn.cable.rhs.damped_strain`; EA without); in statics only the foundation term
remains. The cost of one
Newton iteration is proportional to the number of substeps (each needs its stage Jacobians)
and hardly depends on the number of segments, so the automatic choice
always takes at least one segment per interval (the box-scheme limit that MODEL.md found robust
at every time step); ``n_segments`` overrides it (1 = the thesis's single shooting).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from tetherdyn.cable.properties import ElasticLaw, LineType, PolynomialLaw, Seabed
from tetherdyn.cable.rhs import (
    BED_DISTRIBUTED,
    BED_NODAL,
    I_BED,
    I_LAW,
    I_NINT,
    I_NSEG,
    I_NSUB,
    N_IP,
    N_RP,
    P_A1,
    P_A2,
    P_A3N,
    P_A3T,
    P_A4N,
    P_A4T,
    P_BA,
    P_BEDDEPTH,
    P_C1,
    P_C2,
    P_C3,
    P_CBED,
    P_D,
    P_DAMPDEPTH,
    P_EA,
    P_EMAX,
    P_KBED,
    P_L,
    P_LREF,
    P_M,
    P_MU,
    P_TANSLOPE,
    P_TFLOOR,
    P_TREF,
    P_TSLACK,
    P_VREF,
    P_W,
)
from tetherdyn.cable.state import LineProps
from tetherdyn.enums import StrainLaw
from tetherdyn.errors import InputError

C_SUB = 2.5
C_SEG = 3.0
#: Largest number of substep nodes accepted [-] (memory: per node 3 history rows of 9
#: floats and a 12 x 12 factorized collocation matrix).
MAX_NODES = 100_000
#: Slack floor of the tangent, as a fraction of the line's weight scale [-].
T_FLOOR_FRACTION = 1e-4
#: Tension below which a line counts as slack (event), fraction of the weight scale [-].
T_SLACK_FRACTION = 1e-2
#: Depth of the seabed-damping ramp as a fraction of the line's resting penetration w/k [-]
#: (:func:`tetherdyn.cable.rhs.damping_ramp`): a resting line feels the full damping. Measured
#: on the bundled multi-leg cases (each leg alone on its coupled fairlead path): 0.5 with a
#: linear ramp, 20 failed line steps; 1 or 2 with the smooth step, 1 (docs/theory/cable.md).
DAMPING_RAMP_FRACTION = 1.0


def line_arrays(
    line_type: LineType,
    length: float,
    rho: float,
    g: float,
    env_depth: float,
    seabed: Seabed | None,
    t_ref: float,
) -> tuple[NDArray[np.float64], NDArray[np.int64], NDArray[np.float64]]:
    """Float and integer property vectors and the law table of one line.

    Parameters
    ----------
    line_type : LineType
        Line properties.
    length : float
        Unstretched length L [m].
    rho, g : float
        Fluid density [kg/m^3] and gravity [m/s^2] of the environment.
    env_depth : float
        Water depth of the environment [m] (seabed depth unless ``seabed.depth`` is given).
    seabed : Seabed or None
        Seabed contact model; ``None``: no contact.
    t_ref : float
        Reference tension for scaling [N] (raised to at least the line weight |w| L).
    """
    rp = np.zeros(N_RP)
    ip = np.zeros(N_IP, dtype=np.int64)
    d = line_type.diameter
    area = math.pi * d * d / 4.0
    w = line_type.weight(rho, g)
    rp[P_L], rp[P_M], rp[P_W], rp[P_D] = length, line_type.mass_per_length, w, d
    rp[P_A1] = 0.5 * rho * d * line_type.cdn
    rp[P_A2] = 0.5 * rho * math.pi * d * line_type.cdt
    rp[P_A3N] = rho * area * (1.0 + line_type.can)
    rp[P_A4N] = rho * area * line_type.can
    rp[P_A3T] = rho * area * line_type.cat
    rp[P_A4T] = rho * area * line_type.cat
    law = line_type.law
    table = np.zeros((2, 2))
    if isinstance(law, ElasticLaw):
        ip[I_LAW] = StrainLaw.ELASTIC
        rp[P_EA] = law.ea
    elif isinstance(law, PolynomialLaw):
        ip[I_LAW] = StrainLaw.POLYNOMIAL
        rp[P_C1], rp[P_C2], rp[P_C3] = law.coeffs
        rp[P_EMAX] = law.max_strain
        rp[P_EA] = law.coeffs[0]
    else:
        ip[I_LAW] = StrainLaw.TABLE
        table = np.ascontiguousarray(np.column_stack((law.strain, law.tension)))
        rp[P_EA] = law.tangent_stiffness()
    rp[P_BA] = line_type.ba
    if seabed is not None:
        ip[I_BED] = BED_NODAL if seabed.contact == "nodal" else BED_DISTRIBUTED
        rp[P_KBED], rp[P_CBED] = seabed.stiffness, seabed.damping
        rp[P_MU], rp[P_VREF] = seabed.friction, seabed.friction_velocity
        rp[P_TANSLOPE] = math.tan(seabed.slope)
        rp[P_BEDDEPTH] = env_depth if seabed.depth is None else seabed.depth
        rp[P_DAMPDEPTH] = DAMPING_RAMP_FRACTION * max(w, 0.0) / seabed.stiffness
    weight_scale = max(abs(w) * length, line_type.mass_per_length * abs(g) * length)
    rp[P_LREF] = length
    set_tension_scale(rp, max(t_ref, weight_scale, 1e-6))
    return rp, ip, table


def set_tension_scale(rp: NDArray[np.float64], t_ref: float) -> None:
    """Set the reference tension [N], the slack floor and the slack-event threshold."""
    rp[P_TREF] = t_ref
    weight_scale = max(abs(rp[P_W]) * rp[P_L], 1e-3 * t_ref)
    rp[P_TFLOOR] = T_FLOOR_FRACTION * weight_scale
    rp[P_TSLACK] = T_SLACK_FRACTION * weight_scale


def growth_rates(
    rp: NDArray[np.float64],
    t_interval: NDArray[np.float64],
    contact: NDArray[np.bool_],
    dt: float | None,
    alpha: float,
    foundation: bool = True,
) -> NDArray[np.float64]:
    """Growth-rate estimate lambda_i [1/m] of the linearized spatial problem per interval.

    Parameters
    ----------
    rp : ndarray
        Packed float properties.
    t_interval : ndarray
        Smallest expected tension magnitude in each interval [N] (floored at the slack floor).
    contact : ndarray of bool
        Intervals in or near seabed contact.
    dt : float or None
        Time step [s]; ``None`` for statics.
    alpha : float
        Integration control [-].
    foundation : bool, optional
        Include the seabed foundation's terms in contact intervals. The nodal contact model
        lumps the foundation at the substep nodes, so its substeps need not resolve it (pass
        False for the substep rule), while a shooting segment still spans its growth (pass
        True for the segment rule).
    """
    t = np.maximum(t_interval, rp[P_TFLOOR])
    bed = contact & foundation
    lam2 = np.where(bed, rp[P_KBED], 0.0)
    if dt is not None:
        adt = alpha * dt
        meff = rp[P_M] + rp[P_A4N]
        lam2 = lam2 + meff / adt**2 + np.where(bed, rp[P_CBED] / adt, 0.0)
        lam_ax2 = (rp[P_M] + rp[P_A4T]) / ((rp[P_EA] + rp[P_BA] / adt) * adt**2)
        return np.sqrt(np.maximum(lam2 / t, lam_ax2))
    return np.sqrt(lam2 / t)


def make_layout(
    length: float,
    n_points: int,
    lam: NDArray[np.float64],
    n_segments: int | None = None,
    substeps: int | None = None,
    min_substeps: NDArray[np.int64] | None = None,
    lam_seg: NDArray[np.float64] | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.int64], NDArray[np.int64], NDArray[np.int64]]:
    """Substep nodes, segment boundaries and output nodes (rule in the module docstring).

    ``lam`` sizes the substeps, ``lam_seg`` (default ``lam``) the shooting segments. Returns
    ``(sub_s, seg, outn, n_sub)`` with ``n_sub`` the substeps per interval.
    """
    if lam_seg is None:
        lam_seg = lam
    n_int = n_points - 1
    h = length / n_int
    if substeps is not None:
        n_sub = np.full(n_int, int(substeps), dtype=np.int64)
    else:
        n_sub = np.maximum(1, np.ceil(lam * h / C_SUB - 1e-12)).astype(np.int64)
    if min_substeps is not None:
        n_sub = np.maximum(n_sub, min_substeps)
    total = int(n_sub.sum()) + 1
    if total > MAX_NODES:
        raise InputError("dt", None, f"a larger time step or a shorter line: resolving the "
                         f"spatial boundary layers would need {total} substep nodes "
                         f"(limit {MAX_NODES})")
    sub_s = [0.0]
    outn = [0]
    seg = [0]
    every = None
    if n_segments is not None:
        every = set(int(round(j * n_int / n_segments)) for j in range(1, n_segments + 1))
    for i in range(n_int):
        s0 = i * h
        k0 = len(sub_s) - 1
        ni = int(n_sub[i])
        for q in range(1, ni + 1):
            sub_s.append(s0 + h * q / ni if q < ni else (i + 1) * h)
        outn.append(len(sub_s) - 1)
        if every is None:
            ns = int(min(ni, max(1, math.ceil(lam_seg[i] * h / C_SEG - 1e-12))))
            for q in range(1, ns):
                seg.append(k0 + int(round(q * ni / ns)))
            seg.append(len(sub_s) - 1)
        elif (i + 1) in every:
            seg.append(len(sub_s) - 1)
    sub = np.asarray(sub_s)
    sub[-1] = length
    return sub, np.asarray(seg, dtype=np.int64), np.asarray(outn, dtype=np.int64), n_sub


def pack(
    rp: NDArray[np.float64],
    ip: NDArray[np.int64],
    table: NDArray[np.float64],
    sub_s: NDArray[np.float64],
    seg: NDArray[np.int64],
    outn: NDArray[np.int64],
) -> LineProps:
    """The :class:`~tetherdyn.cable.state.LineProps` the kernels take (copies ``rp`` and sets
    the layout counters)."""
    rp = np.array(rp, dtype=np.float64)
    ip = np.array(ip, dtype=np.int64)
    ip[I_NINT] = outn.size - 1
    ip[I_NSUB] = sub_s.size - 1
    ip[I_NSEG] = seg.size - 1
    return LineProps(rp, ip, np.ascontiguousarray(table, dtype=np.float64),
            np.ascontiguousarray(sub_s, dtype=np.float64), np.ascontiguousarray(seg),
            np.ascontiguousarray(outn))


def interval_stats(
    props: LineProps, ynode: NDArray[np.float64], seabed: Seabed | None, margin: float
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Smallest tension and seabed-contact flag per interval of a solved layout.

    An interval is "in contact" if one of its substep nodes is less than ``margin`` [m] above the
    seabed *and* rests on it or may come to rest on it: the tension's component normal to the
    seabed, |T . n|, is below the submerged weight of the whole line, w L (plus the slack
    floor). On a catenary |T . n| / w is the arc length to the touchdown point, at most the
    suspended length, so every node of a resting or touching-down line qualifies; a taut line
    whose anchor sits on the seabed is pulled off it by many times its weight (the taut
    benchmark line: 0.7 MN against 11 kN), and the foundation's substeps there would only cost.
    The neighbours of contact intervals are flagged too (the touchdown point moves).
    """
    rp, outn = props.rp, props.outn
    tm = np.linalg.norm(ynode[:, 3:6], axis=1)
    n_int = outn.size - 1
    tmin = np.array([tm[outn[i]:outn[i + 1] + 1].min() for i in range(n_int)])
    contact = np.zeros(n_int, dtype=bool)
    if seabed is not None:
        zb = -rp[P_BEDDEPTH] + rp[P_TANSLOPE] * ynode[:, 0]
        clear = ynode[:, 2] - zb
        normal = np.array([-rp[P_TANSLOPE], 0.0, 1.0]) / math.hypot(rp[P_TANSLOPE], 1.0)
        held_off = np.abs(ynode[:, 3:6] @ normal) >= abs(rp[P_W]) * rp[P_L] + rp[P_TFLOOR]
        near = (clear < margin) & ~held_off
        c = np.array([near[outn[i]:outn[i + 1] + 1].any() for i in range(n_int)])
        contact = c.copy()
        contact[1:] |= c[:-1]
        contact[:-1] |= c[1:]
    return tmin, contact
