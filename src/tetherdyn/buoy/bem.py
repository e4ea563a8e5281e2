"""Optional boundary-element added mass with Capytaine 3 (``pip install tetherdyn[bem]``).

Beyond the thesis: the zero- or infinite-frequency added-mass matrix of any axisymmetric hull
floating at a given draft (free surface at z = 0, infinite depth), or of the whole hull in
unbounded fluid, from a rotation-symmetric panel mesh of its meridian profile (ecosystem.md
section 3.3). Capytaine is imported inside the functions (the physics layer never imports
xarray itself; Capytaine uses it internally). Results are cached in an ``.npz`` file (the model
layer puts it next to the case file), one entry per hash of the inputs.

Limits solved
-------------
With :math:`\\phi_z = K\\phi` on z = 0, :math:`K = \\omega^2/g`:

* ``"zero"`` (:math:`K = 0`): :math:`\\phi_z = 0`, a rigid wall; the fluid is the lower half of
  the hull's mirror double body with the image moving as the mirror image (even reflection).
* ``"infinite"`` (:math:`K \\to \\infty`): :math:`\\phi = 0` on z = 0 (odd reflection).

Both are well posed for the source (indirect) formulation, so no lid is needed. Added mass is
real and damping zero in both limits.

Mesh
----
Constant-panel (Nemoh-type) discretisation: the profile points lie on the exact hull (inscribed
polyline) and each piece is revolved ``n_theta`` times. The added mass of a sphere converges
about linearly in the panel size and over-predicts: on a floating hemisphere at the default
48 (around) x 24 (along) panels, surge(0) +2.7 %, heave(0) +1.1 %, heave(inf) +1.7 %,
surge(inf) +3.2 % against Hulme (1982); about 135 %/n_theta for the transverse modes of
spheroids (tests/verification/buoy/test_added_mass_capytaine.py; ecosystem.md 3.3 reports
the same slow convergence of surge for a cylinder). Refine both counts for better than 1 %.

References
----------
M. Ancellin and F. Dias, "Capytaine: a Python-based linear potential flow solver", J. Open
Source Softw. 4(36) 1341, 2019, doi:10.21105/joss.01341.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import tempfile
from importlib import metadata

import numpy as np

from tetherdyn.buoy.geometry import cumulative
from tetherdyn.buoy.shapes import Profile, Shape, Sphere, Spheroid, VerticalCylinder
from tetherdyn.errors import ConvergenceError, InputError

#: Capytaine's rigid-body dof names in tetherdyn's order x', y', z', rx', ry', rz'.
DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
_SCHEMA = "tetherdyn-bem-1"


# ----------------------------------------------------------------------------- profiles


def _polyline(zeta_r: list[tuple[float, float]], n: int) -> np.ndarray:
    """Subdivide a polyline (zeta, r) into about ``n`` pieces of equal length [m]."""
    p = np.asarray(zeta_r, dtype=float)
    seg = np.hypot(np.diff(p[:, 0]), np.diff(p[:, 1]))
    total = float(np.sum(seg))
    out = [p[0]]
    for j, s in enumerate(seg):
        if s <= 0.0:
            continue
        m = max(1, math.ceil(n * s / total - 1e-9))
        for k in range(1, m + 1):
            out.append(p[j] + (p[j + 1] - p[j]) * (k / m))
    return np.array(out)


def hull_profile(shape: Shape, top: float, n: int, close_top: bool = False) -> np.ndarray:
    """Meridian points ``(zeta, r)`` of the hull from the keel up to ``zeta = top`` [m].

    Spheres and spheroids are sampled uniformly in the polar angle (points on the exact
    surface); cylinders and :class:`~tetherdyn.buoy.shapes.Profile` hulls keep their vertices
    (so steps and kinks stay exact) and each straight piece is split into pieces of about
    1/n of the profile length. A flat keel is closed on the axis; with ``close_top`` a flat
    top is closed too.

    Parameters
    ----------
    shape : Shape
        Hull.
    top : float
        Upper end, 0 < top <= H [m].
    n : int
        Number of pieces along the profile (about) [-].
    close_top : bool
        Add the flat top disc (whole hull in unbounded fluid).

    Returns
    -------
    (m, 2) array
        ``zeta`` [m] and ``r`` [m], in order along the meridian.
    """
    if isinstance(shape, (Sphere, Spheroid)):
        a = shape.max_radius
        c = 0.5 * shape.height
        th_top = math.acos(min(max(1.0 - top / c, -1.0), 1.0))
        th = np.linspace(0.0, th_top, n + 1)
        zeta = c * (1.0 - np.cos(th))
        r = a * np.sin(th)
        zeta[0], r[0] = 0.0, 0.0
        zeta[-1] = top
        if th_top >= math.pi - 1e-12:
            zeta[-1], r[-1] = shape.height, 0.0
        pts = np.column_stack([zeta, r])
        if close_top and r[-1] > 0.0:  # a truncated spheroid: flat top disc
            disc = _polyline([(top, float(r[-1])), (top, 0.0)], max(2, n // 4))
            pts = np.vstack([pts, disc[1:]])
        return pts
    if isinstance(shape, VerticalCylinder):
        rad = shape.radius
        corners = [(0.0, 0.0), (0.0, rad), (top, rad)]
        if close_top:
            corners.append((top, 0.0))
        return _polyline(corners, n)
    if isinstance(shape, Profile):
        zeta, r = shape.zeta, shape.r
        corners = [] if r[0] == 0.0 else [(0.0, 0.0)]
        corners += [(float(z), float(ri)) for z, ri in zip(zeta, r, strict=True) if z < top]
        corners.append((top, shape.radius_at(top)))
        if close_top and corners[-1][1] > 0.0:
            corners.append((top, 0.0))
        return _polyline(corners, n)
    raise InputError(
        "buoy.shape", type(shape).__name__, "Sphere, Spheroid, VerticalCylinder or Profile"
    )


def wetted_profile(shape: Shape, draft: float, n: int = 24) -> np.ndarray:
    """Points ``(r, 0, z)`` of the wetted profile, keel at z = -draft, waterline at z = 0 [m].

    Parameters
    ----------
    shape : Shape
        Hull.
    draft : float
        Immersion h from the keel, 0 < h <= H [m].
    n : int
        Number of panels along the wetted profile (about) [-].

    Returns
    -------
    (m, 3) array
        Profile points [m], ordered from the keel (on the axis) to the waterline.
    """
    hgt = shape.height
    if not (0.0 < draft <= hgt):
        raise InputError("buoy.added_mass.draft", draft, f"0 < draft <= hull height {hgt:.6g} m")
    zr = hull_profile(shape, draft, n)
    return np.column_stack([zr[:, 1], np.zeros(len(zr)), zr[:, 0] - draft])


# ----------------------------------------------------------------------------- cache


def _capytaine_version() -> str:
    try:
        version = metadata.version("capytaine")
    except metadata.PackageNotFoundError as exc:  # pragma: no cover - only without the extra
        raise ImportError(
            "added_mass source 'capytaine' needs Capytaine >= 3: pip install 'tetherdyn[bem]'"
        ) from exc
    if int(version.split(".")[0]) < 3:  # pragma: no cover - only with an old install
        raise ImportError(f"added_mass source 'capytaine' needs Capytaine >= 3, found {version}")
    return version


def cache_key(pts: np.ndarray, rotation_z: float, n_theta: int, limit: str) -> str:
    """SHA-256 of everything a result depends on (profile, draft and rotation centre, mesh
    resolution, frequency limit, Capytaine version), as hex [-]."""
    h = hashlib.sha256()
    head = json.dumps(
        {
            "schema": _SCHEMA,
            "capytaine": _capytaine_version(),
            "limit": limit,
            "n_theta": int(n_theta),
            "rotation_z": float(rotation_z).hex(),
        },
        sort_keys=True,
    )
    h.update(head.encode())
    h.update(np.ascontiguousarray(pts, dtype="<f8").tobytes())
    return h.hexdigest()[:40]


def _cache_read(path: str | None, key: str) -> tuple[np.ndarray, float] | None:
    if path is None or not os.path.exists(path):
        return None
    try:
        with np.load(path) as f:
            if f"A_{key}" not in f.files:
                return None
            return np.array(f[f"A_{key}"]), float(f[f"V_{key}"])
    except (OSError, ValueError) as exc:
        raise InputError(
            "buoy.added_mass.cache_file", path, f"a readable .npz cache ({exc})"
        ) from exc


def _cache_write(path: str, key: str, a: np.ndarray, vol: float, info: dict) -> None:
    """Add one entry (``A_<key>``, ``V_<key>``, ``M_<key>``) to the cache, atomically."""
    entries: dict = {}
    if os.path.exists(path):
        with np.load(path) as f:
            entries = {k: np.array(f[k]) for k in f.files}
    entries[f"A_{key}"] = a
    entries[f"V_{key}"] = np.float64(vol)
    entries[f"M_{key}"] = np.array(json.dumps(info, sort_keys=True))
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".bem-", suffix=".npz", dir=folder)
    try:
        with os.fdopen(fd, "wb") as fh:
            np.savez(fh, **entries)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


# ----------------------------------------------------------------------------- solver


def _check_resolution(n_theta: int, n_profile: int) -> None:
    if int(n_theta) != n_theta or n_theta < 8:
        raise InputError("buoy.added_mass.n_theta", n_theta, "an integer >= 8 (panels around)")
    if int(n_profile) != n_profile or n_profile < 4:
        raise InputError("buoy.added_mass.n_profile", n_profile, "an integer >= 4 (panels along)")


def _solve(pts: np.ndarray, rotation_z: float, n_theta: int, limit: str) -> np.ndarray:
    """6x6 added mass per unit density [m^3, m^4, m^5] of the revolved profile ``pts``.

    ``limit``: ``"zero"`` / ``"infinite"`` (free surface at z = 0, infinite depth) or
    ``"unbounded"`` (no free surface). Rotations are about (0, 0, rotation_z).
    """
    import capytaine as cpt

    mesh = cpt.RotationSymmetricMesh.from_profile_points(pts, n=int(n_theta))
    body = cpt.FloatingBody(
        mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, rotation_z))
    )
    free_surface = np.inf if limit == "unbounded" else 0.0
    omega = np.inf if limit == "infinite" else 0.0  # unbounded: any frequency, no waves
    solver = cpt.BEMSolver()
    a = np.zeros((6, 6))
    for i, dof in enumerate(DOFS):
        if dof == "Yaw":  # axisymmetric hull: yaw moves no fluid (zero normal velocity)
            continue
        pb = cpt.RadiationProblem(
            body=body,
            omega=omega,
            radiating_dof=dof,
            rho=1.0,
            free_surface=free_surface,
            water_depth=np.inf,
        )
        res = solver.solve(pb, keep_details=False)
        for j, other in enumerate(DOFS):
            a[i, j] = res.added_mass[other]
    return 0.5 * (a + a.T)


def _run(
    pts: np.ndarray,
    rotation_z: float,
    n_theta: int,
    limit: str,
    vol: float,
    cache_path: str | None,
    info: dict,
) -> tuple[np.ndarray, float]:
    key = cache_key(pts, rotation_z, n_theta, limit)
    hit = _cache_read(cache_path, key)
    if hit is not None:
        return hit
    a = _solve(pts, rotation_z, n_theta, limit)
    if not np.all(np.isfinite(a)):
        raise ConvergenceError(f"capytaine BEM ({info}) returned a non-finite added mass")
    if cache_path is not None:
        _cache_write(cache_path, key, a, vol, {**info, "capytaine": _capytaine_version()})
    return a, vol


def capytaine_added_mass(
    shape: Shape,
    keel_z: float,
    draft: float,
    frequency: str = "zero",
    n_theta: int = 48,
    n_profile: int = 24,
    cache_path: str | None = None,
) -> tuple[np.ndarray, float]:
    """Added-mass matrix about G (per unit density) of a floating hull, and its wetted volume.

    Infinite depth, free surface at z = 0, the hull upright with its keel at z = -draft. The
    radiation problem of each rigid-body mode is solved at :math:`\\omega = 0` or
    :math:`\\omega = \\infty` (module notes) with rotations about G; then

    .. math:: A_{ij} = \\frac{1}{\\omega^2}\\,\\mathrm{Re} \\int_{S_w} p_j\\, n_i\\, dS,
              \\qquad A \\leftarrow \\tfrac12 (A + A^T)

    Parameters
    ----------
    shape : Shape
        Hull.
    keel_z : float
        Keel position z'_K relative to G [m].
    draft : float
        Immersion h from the keel, 0 < h <= H [m].
    frequency : {"zero", "infinite"}
        Radiation frequency limit.
    n_theta, n_profile : int
        Panels around (>= 8) and along the wetted profile (about, >= 4) [-].
    cache_path : str or None
        ``.npz`` cache file; an entry is reused when the profile, draft, G, mesh resolution,
        frequency and Capytaine version all match.

    Returns
    -------
    (A, V) : ((6, 6) array [m^3, m^4 (= m^3 m), m^5], float [m^3])
        A / rho about G in body axes (x', y', z', rx', ry', rz'), and the exact wetted volume.

    Raises
    ------
    ImportError
        If Capytaine >= 3 is not installed.
    InputError
        Bad draft, frequency or resolution; unreadable cache file.
    """
    if frequency not in ("zero", "infinite"):
        raise InputError("buoy.added_mass.frequency", frequency, "'zero' or 'infinite'")
    _check_resolution(n_theta, n_profile)
    pts = wetted_profile(shape, draft, n_profile)
    kind, sr, prof = shape.pack()
    vol = float(cumulative(kind, sr, prof, draft)[0])
    z_g = -draft - keel_z  # G in the BEM frame (waterline at z = 0)
    info = {
        "shape": repr(shape),
        "draft": draft,
        "keel_z": keel_z,
        "frequency": frequency,
        "n_theta": n_theta,
        "n_profile": n_profile,
    }
    return _run(pts, z_g, n_theta, frequency, vol, cache_path, info)


def capytaine_added_mass_unbounded(
    shape: Shape,
    keel_z: float,
    n_theta: int = 48,
    n_profile: int = 48,
    cache_path: str | None = None,
) -> tuple[np.ndarray, float]:
    """Added-mass matrix about G (per unit density) of the whole hull in unbounded fluid.

    The deep-submergence limit (no free surface), the reference of Lamb's closed forms
    (validation-refs 4.1). Parameters and returns as :func:`capytaine_added_mass`, with
    ``n_profile`` panels along the whole meridian and V the hull volume [m^3].
    """
    _check_resolution(n_theta, n_profile)
    zr = hull_profile(shape, shape.height, n_profile, close_top=True)
    pts = np.column_stack([zr[:, 1], np.zeros(len(zr)), zr[:, 0] + keel_z])  # G at the origin
    info = {
        "shape": repr(shape),
        "keel_z": keel_z,
        "frequency": "unbounded",
        "n_theta": n_theta,
        "n_profile": n_profile,
    }
    return _run(pts, 0.0, n_theta, "unbounded", shape.volume, cache_path, info)
