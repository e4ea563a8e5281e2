"""The results' metadata table and the derived outputs, against closed forms of synthetic runs."""

from __future__ import annotations

import math

import numpy as np
import pytest
from tests._peers import results_synthetic as S

from tetherdyn.model.result import VARIABLES, VARIABLES_ATTRIBUTES, assemble

#: UDUNITS strings the results may use (the brief's list plus rad s-2 and N), and the CF form
#: of seconds from a reference date (CF section 4.4) that the time axes take.
UDUNITS = {"m", "m s-1", "m s-2", "rad", "rad s-1", "rad s-2", "N", "1", "s",
           "seconds since 1970-01-01 00:00:00"}


def test_every_table_entry_has_units_long_name_and_known_dims() -> None:
    dims = {"time", "component", "euler_parameter", "leg", "end", "node", "shape_time", "event"}
    for name, spec in VARIABLES.items():
        assert spec.units in UDUNITS, name
        assert spec.long_name.strip(), name
        assert set(spec.dims) <= dims, name
        assert VARIABLES_ATTRIBUTES[name]["units"] == spec.units


def test_every_variable_of_a_result_has_units_and_long_name() -> None:
    ds = assemble(S.chunks(200), S.layout())
    for name, var in ds.variables.items():
        assert var.attrs.get("units") in UDUNITS, name
        assert var.attrs.get("long_name"), name
    assert ds.attrs["status"] == "complete"
    assert ds.attrs["case_sha256"]


def test_derived_motions_match_closed_forms() -> None:
    ds = assemble(S.chunks(300), S.layout())
    t = ds["time"].values
    s, c = np.sin(S.OMEGA * t), np.cos(S.OMEGA * t)
    th = S.B_PITCH * s
    # rounding of the quaternion <-> angle conversions is 1e-15 rad; 1e-12 leaves margin
    tol = 1e-12
    np.testing.assert_allclose(ds["heave"], S.A_HEAVE * s, atol=tol)
    np.testing.assert_allclose(ds["surge"], 0.0, atol=tol)
    np.testing.assert_allclose(ds["pitch"], th, atol=tol)  # rotation about y: n phi = (0, th, 0)
    np.testing.assert_allclose(ds["tait_bryan_pitch"], th, atol=tol)
    np.testing.assert_allclose(ds["roll"], 0.0, atol=tol)
    np.testing.assert_allclose(ds["tait_bryan_yaw"], 0.0, atol=tol)
    # about the fixed axis y the global and body angular velocities coincide: th'
    np.testing.assert_allclose(ds["pitch_rate"], S.B_PITCH * S.OMEGA * c, atol=tol)
    np.testing.assert_allclose(ds["pitch_acceleration"], -S.B_PITCH * S.OMEGA**2 * s, atol=tol)
    np.testing.assert_allclose(ds["heave_velocity"], S.A_HEAVE * S.OMEGA * c, atol=tol)
    np.testing.assert_allclose(ds["position"].sel(component="z"), S.G0[2] + S.A_HEAVE * s,
                               atol=tol)
    # |(3, 0, 4)| = 5 N exactly (up to rounding)
    np.testing.assert_allclose(ds["tension"].sel(leg="aux", end="terminal"), 5.0, rtol=1e-15)
    np.testing.assert_allclose(ds["tension"].sel(leg="tether", end="terminal"),
                               S.T_MEAN + S.T_AMP * s, rtol=1e-14)


def test_rates_are_rotated_to_global_axes() -> None:
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(3)
    n = 20
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    wb = rng.normal(size=(n, 3))
    ab = rng.normal(size=(n, 3))
    ch = {"time": np.arange(n) * 0.1, "position": np.zeros((n, 3)), "quaternion": q,
          "omega_body": wb, "acceleration": np.column_stack([np.zeros((n, 3)), ab])}
    from tetherdyn.model.result import ResultLayout

    ds = assemble([ch], ResultLayout((), (), ()))
    rot = Rotation.from_quat(np.column_stack([q[:, 1:], q[:, 0]]))  # scipy: scalar last
    w = rot.apply(wb)
    a = rot.apply(ab)
    # scipy's independent rotation: agreement to rounding (1e-15 per component)
    for i, b in enumerate(("roll", "pitch", "yaw")):
        np.testing.assert_allclose(ds[f"{b}_rate"], w[:, i], atol=1e-13)
        np.testing.assert_allclose(ds[f"{b}_acceleration"], a[:, i], atol=1e-13)
    tb = rot.as_euler("ZYX")  # intrinsic z-y'-x'': yaw, pitch, roll
    np.testing.assert_allclose(ds["tait_bryan_yaw"], tb[:, 0], atol=1e-12)
    np.testing.assert_allclose(ds["tait_bryan_pitch"], tb[:, 1], atol=1e-12)
    np.testing.assert_allclose(ds["tait_bryan_roll"], tb[:, 2], atol=1e-12)
    rv = rot.as_rotvec()
    np.testing.assert_allclose(ds["roll"], rv[:, 0], atol=1e-12)
    np.testing.assert_allclose(ds["yaw"], rv[:, 2], atol=1e-12)


def test_unconverged_steps_are_flagged_from_events() -> None:
    ds = assemble(S.chunks(300), S.layout())
    k = np.arange(300)
    # the synthetic run flags the steps k % 97 == 50 (k = 50, 147, 244) by events
    np.testing.assert_array_equal(ds["not_converged"].values, (k % 97 == 50).astype(np.int8))
    assert list(ds["event_kind"].values) == ["coupling_not_converged"] * 3
    assert list(ds["event_leg"].values) == [""] * 3  # leg -1: the coupling, no line


def test_padding_past_a_legs_points_is_nan() -> None:
    ds = assemble(S.chunks(100), S.layout())
    aux = ds["shape_position"].sel(leg="aux")
    assert np.all(np.isnan(aux.isel(node=slice(3, None))))
    assert np.all(np.isfinite(aux.isel(node=slice(0, 3))))
    assert list(ds["leg_node_count"].values) == list(S.N_NODES)
    assert ds.sizes["shape_time"] == 10  # every 10th of 100 steps
    assert math.isclose(float(ds["node_arc_length"].sel(leg="aux", node=1)), 1.5)


def test_chunk_with_wrong_shape_is_rejected() -> None:
    ch = S.chunk(0, 5)
    ch["position"] = np.zeros((5, 2))
    with pytest.raises(ValueError, match="position"):
        assemble([ch], S.layout())
