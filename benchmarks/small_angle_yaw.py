"""Figures of docs/theory/small-angle.md, "The yaw of the sphere in a head sea".

Run: ``python benchmarks/small_angle_yaw.py [--growth-only | --spar]``
(``--spar``: the spar's yaw row along its orbit, docs/theory/small-angle.md, "The yaw of the
spar in a head sea"; :func:`spar_terms`).

1. Yaw stiffness along the pitching orbit (skipped with ``--growth-only``). The bundled
   ``osu_sphere_test5`` run small-angle with a 10 s ramp for 45 s, undisturbed (the motion
   stays in the x-z plane); at every step after 20 s the buoy's residual without the tether,
   :math:`R = \\mathcal M \\ddot X - F_{ext}`, is differentiated in theta_z (step 1e-6 rad;
   the tether's force and arm do not depend on theta_z for a tether on the axis). The mean
   over the window, k_zz, is the yaw's stiffness; with no other restoring, a negative k_zz
   grows a yaw at sqrt(-k_zz / I_yaw) (the yaw inertia has no added part). Done twice: with
   the attitude the loads use (a spin about the body axis, then the tilt) and with the exact
   rotation of theta (evaluated through the same kernels at the theta whose spin-then-tilt
   attitude is that rotation).
2. Growth of a seeded yaw (``--growth-only`` runs this alone, with APIs older than the
   spin-then-tilt attitude, so it also runs on a checkout from before it): a yaw rate of
   1e-6 rad/s at rest, the same case and ramp for 45 s in waves of 0.5 to 2.5 ft; the slope of
   log(max |roll| per 3 s) from 20 to 38 s, and the largest yaw.
"""

from __future__ import annotations

import sys
from dataclasses import replace

import numpy as np

from tetherdyn.coupling import simulate_small_angle
from tetherdyn.io.case import example_path, read_case_data, validate_case
from tetherdyn.model.simulation import prepare_run

NAME = "osu_sphere_test5"


def prepared(height: float = 2.5, ramp: float = 10.0):
    path = example_path(NAME)
    data = read_case_data(path)
    data["environment"]["waves"]["height"] = height
    data["environment"]["waves"]["ramp"] = f"{ramp} s"
    data["solver"]["formulation"] = "small_angle"
    return prepare_run(validate_case(data, base_dir=path.parent))


def run(pr, duration: float, yaw_rate: float = 0.0):
    y0 = np.array(pr.initial.buoy_state, dtype=np.float64)
    y0[12] += yaw_rate
    return simulate_small_angle(pr.system, pr.settings.time_step, duration,
                                replace(pr.options, shape_interval=duration), initial=y0)


def yaw_stiffness() -> None:
    from tetherdyn.buoy.params import pack_buoy
    from tetherdyn.buoy.time_loop import B_ADDED, body_array
    from tetherdyn.coupling import small_angle_kernel as S
    from tetherdyn.kinematics.orientation import quaternion_from_rotation_vector, to_small_angle

    pr = prepared()
    r = run(pr, 45.0)
    bp = pack_buoy(pr.system.buoy).bp
    body = body_array(bp)[:B_ADDED].copy()
    env = pr.system.kernel_env
    ws = S.make_workspace(1)
    i_yaw = float(body[9])

    def residual_z(x, v, a, t):  # (mass-matrix part, loads part) of R_z
        S.buoy_terms(bp, body, env, x, v, t, ws)
        return np.array([(ws.mass @ a)[5], -ws.loads[5]])

    def exact(x):  # the theta whose spin-then-tilt attitude is the exact rotation of x[3:6]
        y = x.copy()
        y[3:6] = to_small_angle(quaternion_from_rotation_vector(x[3:6]))
        return y

    h = 1e-6
    ks = {"spin then tilt": [], "exact rotation of theta": []}
    for i in np.nonzero(r.time >= 20.0)[0]:
        x = np.concatenate([r.position[i], r.rotation_vector[i]])
        v = np.concatenate([r.velocity[i], r.omega_body[i]])
        a = r.acceleration[i].copy()
        xp = x.copy()
        xp[5] += h
        t = float(r.time[i])
        ks["spin then tilt"].append((residual_z(xp, v, a, t) - residual_z(x, v, a, t)) / h)
        ks["exact rotation of theta"].append(
            (residual_z(exact(xp), v, a, t) - residual_z(exact(x), v, a, t)) / h)
    print(f"yaw inertia {i_yaw:.4f} kg m^2; pitch amplitude "
          f"{np.degrees(np.abs(r.rotation_vector[r.time >= 20.0, 1]).max()):.2f} deg")
    for name, parts in ks.items():
        k = np.sum(parts, axis=1)
        km = float(np.mean(k))
        mass, loads = np.mean(parts, axis=0)
        rate = f"{np.sqrt(-km / i_yaw):.3f} 1/s" if km < 0 else "none"
        print(f"{name:24s} k_zz mean {km: .3e} (mass matrix {mass: .2e}, loads {loads: .2e}),"
              f" range {np.min(k): .3e} .. {np.max(k): .3e} N m/rad; growth sqrt(-k_zz/I) "
              f"{rate}")


def growth() -> None:
    for height in (0.5, 1.0, 1.5, 2.0, 2.5):
        r = run(prepared(height), 45.0, yaw_rate=1e-6)
        t, roll, yaw = r.time, r.rotation_vector[:, 0], r.rotation_vector[:, 2]
        ts, es = [], []
        for a in np.arange(20.0, 38.0, 3.0):
            m = (t >= a) & (t < a + 3.0)
            if m.any():
                ts.append(a + 1.5)
                es.append(np.abs(roll[m]).max())
        rate = np.polyfit(ts, np.log(es), 1)[0] if len(ts) > 2 else float("nan")
        pitch = np.degrees(np.abs(r.rotation_vector[t >= 20.0, 1]).max())
        print(f"H {height} ft: pitch amplitude {pitch:.2f} deg, roll growth {rate:.3f} 1/s, "
              f"max |yaw| {np.abs(yaw).max():.2e} rad, status {r.status}, "
              f"{len(t) - 1} steps")


def spar_terms() -> None:
    """The spar's yaw row along its pitching orbit, with omega = theta' and with the fix.

    ``osu_spar_test44`` small-angle, 10 s ramp, 30 s; at every step from 15 s the buoy's
    residual without the tether is differentiated (1e-6) in theta_z, theta_z', theta_z'' and
    theta_x, theta_x''. "omega = theta'": M [x''; theta''] - N(omega = theta'), the yaw row
    (global z), the dynamics before the fix; "attitude rates": the residual as the kernels
    form it now (omega of the attitude, gyroscopic moment, rows B^T).
    """
    from tetherdyn.buoy.added_mass import added_mass_body, rotate_6x6
    from tetherdyn.buoy.loads import total_loads_into
    from tetherdyn.buoy.params import pack_buoy
    from tetherdyn.buoy.time_loop import B_ADDED, body_array
    from tetherdyn.coupling import small_angle_equations as E
    from tetherdyn.kinematics.euler_parameters import rotation_matrix_into
    from tetherdyn.kinematics.orientation import to_small_angle
    from tetherdyn.waves.field import RHO

    path = example_path("osu_spar_test44")
    data = read_case_data(path)
    data["environment"]["waves"]["ramp"] = "10 s"
    data["solver"]["formulation"] = "small_angle"
    pr = prepare_run(validate_case(data, base_dir=path.parent))
    r = run(pr, 30.0)
    bp = pack_buoy(pr.system.buoy).bp
    body = body_array(bp)[:B_ADDED].copy()
    env = pr.system.kernel_env
    ws = E.make_workspace(1)
    zf = np.zeros((bp.attach.shape[0], 3))
    out8, mb, mt = np.zeros(8), np.zeros((6, 6)), np.zeros((6, 6))

    def theta_prime_row(x, v, a, t):
        E.rotation_of(x[3], x[4], x[5], ws.quat, ws.rot)
        total_loads_into(bp, env, x[0:3], ws.rot, v[0:3], v[3:6], t, zf, out8)
        added_mass_body(bp, env.rpar[RHO], out8[6], mb)
        for i in range(3):
            mb[i, i] += body[0]
            mb[3 + i, 3:6] += body[1 + 3 * i:4 + 3 * i]
        rotate_6x6(mb, ws.rot, mt)
        return (mt @ a)[5] - out8[5]

    def attitude_row(x, v, a, t):
        E.buoy_terms(bp, body, env, x, v, t, ws)
        E.attitude_rates_into(x, v, a, ws.vel_kin, ws.acc_kin)
        rv = ws.mass @ ws.acc_kin - ws.loads
        E._add_gyroscopic(body, ws.rot, ws.vel_kin, rv)
        E.project_moments(x, rv)
        return rv[5]

    wiggles = {"theta_z": (0, 5), "theta_z'": (1, 5), "theta_z''": (2, 5), "theta_x": (0, 3),
               "theta_x''": (2, 3)}
    res = {f: {w: [] for w in wiggles} for f in ("omega = theta'", "attitude rates")}
    rot = np.zeros((3, 3))
    for i in np.nonzero(r.time >= 15.0)[0]:
        rotation_matrix_into(np.ascontiguousarray(r.quaternion[i]), rot)
        x = np.concatenate([r.position[i], to_small_angle(r.quaternion[i])])
        v = np.concatenate([r.velocity[i], rot @ r.omega_body[i]])
        a = np.concatenate([r.acceleration[i, 0:3], rot @ r.acceleration[i, 3:6]])
        t = float(r.time[i])
        for form, fun in (("omega = theta'", theta_prime_row), ("attitude rates", attitude_row)):
            base = fun(x, v, a, t)
            for w, (which, k) in wiggles.items():
                st = [x.copy(), v.copy(), a.copy()]
                st[which][k] += 1e-6
                res[form][w].append((fun(*st, t) - base) / 1e-6)
    print(f"spar: I_a {body[9]:.4f}, I_t {body[1]:.4f} kg m^2; pitch amplitude "
          f"{np.degrees(np.abs(r.rotation_vector[r.time >= 15.0, 1]).max()):.2f} deg, "
          f"max |yaw| {np.abs(r.rotation_vector[:, 2]).max():.1e} rad")
    for form, d in res.items():
        print(form)
        for w, vals in d.items():
            vals = np.array(vals)
            print(f"  dR_z/d{w:10s} mean {vals.mean(): .3e}, range {vals.min(): .3e} .. "
                  f"{vals.max(): .3e}")


if __name__ == "__main__":
    if "--spar" in sys.argv:
        spar_terms()
        sys.exit()
    if "--growth-only" not in sys.argv:
        yaw_stiffness()
    growth()
