"""Optional boundary-element added mass with Capytaine (``pip install tetherdyn[bem]``).

Beyond the thesis: zero- or infinite-frequency added mass of any axisymmetric hull at a given
draft, infinite water depth, from a rotation-symmetric panel mesh of the wetted profile
(ecosystem.md section 3.3). Capytaine is imported inside the function; results are cached in a
``.npz`` file keyed by a hash of the inputs (the model layer puts it next to the case file).
"""

from __future__ import annotations

import hashlib
import math
import os

import numpy as np

from tetherdyn.buoy.geometry import cumulative
from tetherdyn.buoy.shapes import Shape
from tetherdyn.errors import InputError

_DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")


def wetted_profile(shape: Shape, draft: float, n: int = 24) -> np.ndarray:
    """Points ``(r, 0, z)`` of the wetted profile, keel at z = -draft, waterline at z = 0 [m]."""
    hgt = shape.height
    if not (0.0 < draft <= hgt):
        raise InputError("buoy.added_mass.draft", draft, f"0 < draft <= hull height {hgt:.6g} m")
    prof = shape.to_profile(max(n, 8))
    zeta, r = prof.zeta, prof.r
    keep = zeta < draft
    pts_r = list(r[keep])
    pts_z = list(zeta[keep])
    pts_r.append(shape.radius_at(draft))
    pts_z.append(draft)
    if pts_r[0] > 0.0:  # flat bottom: start on the axis
        nb = max(4, n // 3)
        rb = np.linspace(0.0, pts_r[0], nb, endpoint=False)
        pts_r = list(rb) + pts_r
        pts_z = [0.0] * nb + pts_z
    return np.array([(ri, 0.0, zi - draft) for ri, zi in zip(pts_r, pts_z, strict=True)])


def capytaine_added_mass(
    shape: Shape,
    keel_z: float,
    draft: float,
    frequency: str = "zero",
    n_theta: int = 48,
    n_profile: int = 24,
    cache_path: str | None = None,
) -> tuple[np.ndarray, float]:
    """Added-mass matrix about G (per unit density) from Capytaine, and the wetted volume.

    Parameters
    ----------
    shape : Shape
        Hull.
    keel_z : float
        Keel position z'_K relative to G [m].
    draft : float
        Immersion h from the keel [m].
    frequency : {"zero", "infinite"}
        Radiation frequency limit (infinite depth supports both).
    n_theta, n_profile : int
        Panels around and along the profile.
    cache_path : str or None
        ``.npz`` cache file.

    Returns
    -------
    (A, V) : ((6, 6) array [m^3, m^4, m^5], float [m^3])
        A / rho about G in body axes (x', y', z', rx', ry', rz'), and the wetted volume.

    Raises
    ------
    ImportError
        If Capytaine is not installed.
    """
    if frequency not in ("zero", "infinite"):
        raise InputError("buoy.added_mass.frequency", frequency, "'zero' or 'infinite'")
    kind, sr, prof = shape.pack()
    vol = float(cumulative(kind, sr, prof, draft)[0])
    pts = wetted_profile(shape, draft, n_profile)
    key = hashlib.sha256(
        np.concatenate(
            [pts.ravel(), [keel_z, draft, n_theta, 0.0 if frequency == "zero" else 1.0]]
        ).tobytes()
    ).hexdigest()
    if cache_path is not None and os.path.exists(cache_path):
        with np.load(cache_path) as f:
            if str(f["key"]) == key:
                return np.array(f["added_mass"]), float(f["volume"])
    try:
        import capytaine as cpt
    except ImportError as exc:  # pragma: no cover - exercised only without the extra
        raise ImportError(
            "added_mass source 'capytaine' needs Capytaine: pip install 'tetherdyn[bem]'"
        ) from exc
    rho = 1000.0
    z_g = -draft - keel_z  # G in the BEM frame (waterline at z = 0)
    if hasattr(cpt, "RotationSymmetricMesh"):
        mesh = cpt.RotationSymmetricMesh.from_profile_points(pts, n=n_theta)
    else:  # capytaine 2.x
        mesh = cpt.AxialSymmetricMesh.from_profile(pts, nphi=n_theta)
    body = cpt.FloatingBody(
        mesh=mesh,
        dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, z_g)),
        center_of_mass=(0.0, 0.0, z_g),
    )
    omega = 0.0 if frequency == "zero" else np.inf
    pbs = [
        cpt.RadiationProblem(body=body, omega=omega, radiating_dof=d, rho=rho, water_depth=np.inf)
        for d in body.dofs
    ]
    res = cpt.BEMSolver().solve_all(pbs, progress_bar=False)
    a = np.zeros((6, 6))
    for rr in res:
        i = _DOFS.index(rr.radiating_dof)
        for dof, val in rr.added_masses.items():
            a[i, _DOFS.index(dof)] = float(np.real(val)) / rho
    a = 0.5 * (a + a.T)
    if cache_path is not None:
        np.savez(cache_path, key=key, added_mass=a, volume=vol)
    if not math.isfinite(float(np.sum(a))):
        raise InputError("buoy.added_mass", "capytaine", "a finite BEM result")
    return a, vol
