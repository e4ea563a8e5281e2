"""The thesis's cases (chapters 4 and 5): runs, the figures of docs/validation/thesis-cases.md.

Run from the repository root::

    python docs/figures/thesis_cases.py --run                 # every case (about 40 min warm)
    python docs/figures/thesis_cases.py --run osu_disc_test60 # some cases
    python docs/figures/thesis_cases.py                       # figures and table from the .nc
    python docs/figures/thesis_cases.py --sweep disc_ca62.nc  # a C_A62 sweep's pitch (fig. 4.18)

Each case is run as ``tetherdyn run CASE -o DIR/CASE.nc`` (DIR: ``--dir``, default
``thesis_runs``), the bundled example as shipped; ``CASE+small_angle`` runs its copy with
``solver.formulation: small_angle`` (the thesis's KBLDYNML), ``CASE+parabolic`` with
``solver.force_interpolation: parabolic`` (the thesis's, 3.7). Without ``--run`` the script reads
the results already in DIR. It prints, per case, the solver health and the measures that
docs/validation/thesis-cases.md quotes (US units, like the thesis), writes them to
``DIR/measures.json``, and with ``--figures`` draws, like the thesis's figures, the last 50 s
(regular waves) of heave, surge, pitch, tether and bottom tension (dynamic parts: mean
removed, thesis 4.3), or the Welch spectra of the last 99 s (irregular waves, thesis 4.7: Hann
window, 512-sample blocks, 50 % overlap) into ``docs/figures/thesis_<case>.png``.
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

FT, LBF = 0.3048, 4.4482216152605

REGULAR = [
    "osu_disc_test59", "osu_disc_test60", "osu_disc_test60_table42", "osu_disc_test61",
    "osu_disc_test61_table42",
    "osu_sphere_test5", "osu_sphere_test5_computed", "osu_sphere_test6",
    "osu_sphere_test6_computed", "osu_sphere_test70",
    "osu_spar_test44", "osu_spar_test44_table42", "osu_spar_test45", "osu_spar_test50",
    "osu_spar_test50_table42",
]
# the thesis ran its first coefficients with both formulations (4.4.1, 4.5.1, 4.6.1)
SMALL_ANGLE = [
    "osu_disc_test59", "osu_disc_test60_table42", "osu_disc_test61_table42",
    "osu_sphere_test5_computed", "osu_sphere_test6_computed", "osu_sphere_test70",
    "osu_spar_test44_table42", "osu_spar_test45", "osu_spar_test50_table42",
]
IRREGULAR = ["osu_sphere_test65_irregular", "osu_spar_test48_irregular"]
TWO_LEG = ["two_leg_disc_0deg", "two_leg_disc_45deg", "two_leg_disc_90deg"]
# the thesis's parabolic force interpolation, where it reports sub-harmonic or low-frequency
# pitch (4.5.1, 4.6.2)
PARABOLIC = ["osu_sphere_test5_computed", "osu_spar_test50"]
ALL = (REGULAR + [f"{c}+small_angle" for c in SMALL_ANGLE] + [f"{c}+parabolic" for c in PARABOLIC]
       + IRREGULAR + TWO_LEG)


def run_case(name: str, folder: Path) -> dict:
    """``tetherdyn run`` of ``name`` into ``folder``; wall time and the printed summary."""
    from tetherdyn.io.case import example_path

    case, _, variant = name.partition("+")
    src = str(example_path(case))
    if variant:
        # small_angle: the formulation; parabolic: the thesis's force interpolation (3.7)
        old, new = (("  formulation: large_angle", f"  formulation: {variant}")
                    if variant == "small_angle" else
                    ("  force_interpolation: auto", f"  force_interpolation: {variant}"))
        text = example_path(case).read_text(encoding="utf-8")
        assert old in text, (case, old)
        copy = folder / f"{case}_{variant}.yaml"
        copy.write_text(text.replace(old, new), encoding="utf-8")
        src = str(copy)
    out = folder / f"{name.replace('+', '_')}.nc"
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "tetherdyn", "run", src, "-o", str(out),
                           "--force", "--no-progress"], capture_output=True, text=True)
    wall = time.perf_counter() - t0
    log = out.with_suffix(".log")
    log.write_text(proc.stdout + proc.stderr, encoding="utf-8")
    info = {"exit_code": proc.returncode, "wall_s": round(wall, 1)}
    out.with_suffix(".run.json").write_text(json.dumps(info), encoding="utf-8")
    return info


def _window(ds, seconds: float):
    t = ds["time"].values
    return ds.isel(time=np.nonzero(t >= t[-1] - seconds - 1e-9)[0])


def _amp(x: np.ndarray) -> float:
    """Half the peak-to-peak range."""
    return 0.5 * float(np.ptp(x))


def _slope_at_buoy(ds, w) -> np.ndarray:
    """Wave slope d eta / dx [rad] at the buoy's initial horizontal position, over ``w``."""
    import tetherdyn
    from tetherdyn.io.case import build_environment

    # the bundled example of that name (a small-angle copy has the same sea)
    env = build_environment(tetherdyn.load_case(str(ds.attrs["case_name"])))
    t = np.ascontiguousarray(w["time"].values)
    x0 = float(ds["position"].isel(time=0).sel(component="x"))
    y0 = float(ds["position"].isel(time=0).sel(component="y"))
    dx = 0.005
    n = t.size
    e1 = env.elevation(np.full(n, x0 + dx), np.full(n, y0), t)
    e0 = env.elevation(np.full(n, x0 - dx), np.full(n, y0), t)
    return (np.asarray(e1) - np.asarray(e0)) / (2 * dx)


def _spectrum_peaks(x: np.ndarray, dt: float, n: int = 2) -> list[float]:
    """Frequencies [Hz] of the ``n`` largest local maxima of the Welch spectrum (f > 0)."""
    from tetherdyn.analysis.spectra import welch_spectrum

    sp = welch_spectrum(x, dt)
    f, s = sp.frequency, sp.density
    idx = [i for i in range(1, len(f) - 1) if s[i] >= s[i - 1] and s[i] >= s[i + 1]]
    idx.sort(key=lambda i: -s[i])
    return [round(float(f[i]), 3) for i in idx[:n]]


def measures(path: Path) -> dict:
    """The measures the validation page quotes, from one results file (US units)."""
    from tetherdyn.io.netcdf import open_result

    ds = open_result(path)
    info_path = path.with_suffix(".run.json")
    m: dict = json.loads(info_path.read_text()) if info_path.exists() else {}
    m["status"] = str(ds.attrs["status"])
    m["steps"] = int(ds.sizes["time"])
    m["not_converged"] = int(ds["not_converged"].sum())
    m["line_failed"] = int((ds["line_status"] != 0).sum())
    m["max_coupling_iterations"] = int(ds["coupling_iterations"].max())
    m["events"] = json.loads(ds.attrs["event_counts"]) if "event_counts" in ds.attrs else {}
    irregular = "irregular" in path.stem
    two_leg = path.stem.startswith("two_leg")
    w = _window(ds, 99.0 if irregular else 50.0)
    heave, surge = w["heave"].values / FT, w["surge"].values / FT
    pitch = np.degrees(w["pitch"].values)
    eta = w["wave_elevation"].values / FT
    m["heave_amp_ft"] = round(_amp(heave), 3)
    m["surge_amp_ft"] = round(_amp(surge), 3)
    m["pitch_amp_deg"] = round(_amp(pitch), 2)
    m["pitch_max_deg"] = round(float(pitch.max() - pitch.mean()), 2)
    m["pitch_min_deg"] = round(float(pitch.min() - pitch.mean()), 2)
    m["wave_amp_ft"] = round(_amp(eta), 3)
    for var in ("roll", "yaw"):
        m[f"{var}_amp_deg"] = round(_amp(np.degrees(w[var].values)), 3)
    ten = w["tension"].values / LBF                         # (time, leg, end)
    legs = [str(x) for x in ds["leg"].values]
    for j, leg in enumerate(legs):
        for k, end in enumerate(("start", "terminal")):
            key = f"{leg}_{'bottom' if end == 'start' else 'buoy'}"
            m[f"{key}_static_lbf"] = round(float(ds["tension"].values[0, j, k]) / LBF, 3)
            m[f"{key}_range_lbf"] = round(float(np.ptp(ten[:, j, k])), 3)
            m[f"{key}_min_lbf"] = round(float(ten[:, j, k].min()), 3)
    if two_leg and len(legs) == 2:
        # amplitude and phase (deg, against the wave elevation at the buoy) of the buoy's motion
        # in the legs' plane and of each leg's tension at the buoy, at the wave frequency (a
        # Fourier coefficient over the window's whole periods): where the legs differ
        tt = w["time"].values
        fw = 1.0 / 8.0 if "period" not in ds.attrs else float(ds.attrs["period"])
        n_per = int((tt[-1] - tt[0]) * fw)
        keep = tt >= tt[-1] - n_per / fw - 1e-9
        tt = tt[keep]
        basis = np.exp(-2j * np.pi * fw * tt)

        def coef(x: np.ndarray) -> complex:
            x = x[keep] - x[keep].mean()
            return complex(2.0 * np.mean(x * basis))

        ref = coef(eta)
        pairs = {"sway_ft": w["sway"].values / FT, "surge_ft": w["surge"].values / FT,
                 "heave_ft": heave, "roll_deg": np.degrees(w["roll"].values)}
        for j, leg in enumerate(legs):
            pairs[f"{leg}_tension_lbf"] = ten[:, j, 1]
        for key, x in pairs.items():
            c = coef(x)
            m[f"first_harmonic_{key}"] = [round(abs(c), 3),
                                          round(float(np.degrees(np.angle(c / ref))), 1)]
        r0, r1 = m[f"{legs[0]}_buoy_range_lbf"], m[f"{legs[1]}_buoy_range_lbf"]
        m["leg_range_ratio"] = round(r0 / r1, 3)
    if not two_leg:
        try:
            slope = np.degrees(np.arctan(_slope_at_buoy(ds, w)))
            m["wave_slope_max_deg"] = round(float(np.max(np.abs(slope))), 2)
        except Exception as exc:  # the slope is a derived measure; report why it is missing
            m["wave_slope_error"] = repr(exc)
    dt = float(np.mean(np.diff(w["time"].values)))
    if irregular:
        for name, x in (("heave", heave), ("surge", surge), ("pitch", pitch), ("eta", eta),
                        ("buoy_tension", ten[:, 0, 1]), ("bottom_tension", ten[:, 0, 0])):
            m[f"{name}_peaks_hz"] = _spectrum_peaks(x, dt)
    else:
        # share of the pitch variance below 3/4 of the wave frequency (a sub-harmonic or a
        # low-frequency part, thesis 4.5.1, 4.6.2): Hann-windowed periodogram of the window
        f = np.fft.rfftfreq(pitch.size, dt)
        hann = np.hanning(pitch.size)
        p_pitch = np.abs(np.fft.rfft((pitch - pitch.mean()) * hann)) ** 2
        p_eta = np.abs(np.fft.rfft((eta - eta.mean()) * hann)) ** 2
        fw = float(f[np.argmax(p_eta)])
        m["wave_peak_hz"] = round(fw, 3)
        m["pitch_peak_hz"] = round(float(f[np.argmax(p_pitch)]), 3)
        m["pitch_low_share"] = round(float(p_pitch[f < 0.75 * fw].sum() / p_pitch.sum()), 4)
        # and above 1.5 times it (harmonics, a pitch resonance), with its largest peak
        high = f > 1.5 * fw
        m["pitch_high_share"] = round(float(p_pitch[high].sum() / p_pitch.sum()), 4)
        m["pitch_high_peak_hz"] = round(float(f[high][np.argmax(p_pitch[high])]), 3)
        # steady state (thesis 4.2.1: "within couple of seconds after the ramping"): the time
        # after the 30 s ramp from which every wave period's heave and pitch ranges stay
        # within 2 % of their range over the last 50 s
        tt = ds["time"].values
        period = 1.0 / fw
        settled = 30.0
        for var, final in (("heave", 2 * m["heave_amp_ft"] * FT),
                           ("pitch", math.radians(2 * m["pitch_amp_deg"]))):
            x = ds[var].values
            t_ok = 30.0
            for t0 in np.arange(30.0, tt[-1] - period, period):
                sel = (tt >= t0) & (tt < t0 + period)
                if abs(np.ptp(x[sel]) - final) > 0.02 * final:
                    t_ok = t0 + period
            settled = max(settled, t_ok)
        m["settled_s"] = round(float(settled), 1)
    return m


def figure(path: Path, out: Path) -> None:
    """Thesis-style figure of one case: last 50 s histories, or spectra (irregular)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from tetherdyn.analysis.spectra import welch_spectrum
    from tetherdyn.io.netcdf import open_result

    ds = open_result(path)
    irregular = "irregular" in path.stem
    w = _window(ds, 99.0 if irregular else 50.0)
    t = w["time"].values
    legs = [str(x) for x in ds["leg"].values]
    ten = w["tension"].values / LBF
    series = [("heave [ft]", w["heave"].values / FT), ("surge [ft]", w["surge"].values / FT),
              ("pitch [deg]", np.degrees(w["pitch"].values))]
    if path.stem.startswith("two_leg"):
        series.append(("roll [deg]", np.degrees(w["roll"].values)))
    for j, leg in enumerate(legs):
        series.append((f"{leg} tension at buoy [lbf]", ten[:, j, 1]))
        series.append((f"{leg} tension at bottom [lbf]", ten[:, j, 0]))
    fig, axes = plt.subplots(len(series), 1, figsize=(7.0, 1.55 * len(series)), sharex=True)
    dt = float(np.mean(np.diff(t)))
    for ax, (label, x) in zip(axes, series, strict=True):
        x = x - x.mean()
        if irregular:
            sp = welch_spectrum(x, dt)
            ax.plot(sp.frequency, sp.density, lw=1.0)
            ax.set_xlim(0.0, 2.0)
            ax.set_ylabel(label.replace(" [", "\n[").replace("]", "]^2/Hz"), fontsize=7)
        else:
            ax.plot(t, x, lw=0.9)
            ax.set_ylabel(label.replace(" [", "\n["), fontsize=7)
        ax.grid(alpha=0.3)
        ax.tick_params(labelsize=7)
    axes[-1].set_xlabel("frequency [Hz]" if irregular else "time [s]", fontsize=8)
    fig.suptitle(f"{path.stem}: " + ("spectral densities, last 99 s" if irregular
                                     else "dynamic parts (mean removed), last 50 s"), fontsize=9)
    fig.tight_layout()
    _save_small(fig, out, dpi=64)
    plt.close(fig)


def _save_small(fig, out: Path, dpi: int) -> None:
    """Save ``fig`` as a PNG with a 64-colour palette (a few tens of kB: line plots)."""
    import io

    from PIL import Image

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    buf.seek(0)
    Image.open(buf).convert("RGB").quantize(colors=64).save(out, optimize=True)


def sweep_table(paths: list[Path], out: Path | None) -> None:
    """Pitch amplitude over the last 50 s against C_A62 (``buoy.added_mass.C_A26``) of the
    sweep files ``paths`` (``tetherdyn sweep``, thesis figure 4.18); the figure to ``out``."""
    import xarray as xr

    key = "buoy.added_mass.C_A26"
    curves = []
    for path in paths:
        ds = xr.open_dataset(path, decode_times=False, decode_timedelta=False)
        t = ds["time"].values
        sel = t >= t[-1] - 50.0 - 1e-9
        rows = []
        for i, c in enumerate(ds[key].values):
            pitch = np.degrees(ds["pitch"].isel({key: i}).values[sel])
            status = str(ds["case_status"].isel({key: i}).values)
            amp = 0.5 * float(np.nanmax(pitch) - np.nanmin(pitch))
            rows.append((float(c), amp, status))
            sys.stdout.write(f"{path.name}: C_A62 {float(c):+.3f}: pitch amplitude {amp:.2f} deg"
                             f" ({status})\n")
        curves.append((path.stem, rows))
    if out is None:
        return
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5.5, 3.4))
    for label, rows in curves:
        ax.plot([r[0] for r in rows], [r[1] for r in rows], "o-", label=label)
    ax.set_xlabel("C_A62 (tetherdyn's C_A26)")
    ax.set_ylabel("pitch amplitude, last 50 s [deg]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    _save_small(fig, out, dpi=90)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("cases", nargs="*", help=f"cases (default all): {', '.join(ALL)}")
    p.add_argument("--run", action="store_true", help="run the cases (else read DIR)")
    p.add_argument("--dir", default="thesis_runs", help="folder of the results files")
    p.add_argument("--figures", action="store_true", help="write docs/figures/thesis_*.png")
    p.add_argument("--sweep", nargs="+", type=Path, help="sweep files over C_A26: the table "
                   "(and with --figures docs/figures/thesis_ca62_sweep.png), then stop")
    args = p.parse_args(argv)
    if args.sweep:
        fig = Path(__file__).parent / "thesis_ca62_sweep.png" if args.figures else None
        sweep_table(args.sweep, fig)
        return 0
    folder = Path(args.dir)
    folder.mkdir(parents=True, exist_ok=True)
    names = args.cases or ALL
    table_path = folder / "measures.json"
    table = json.loads(table_path.read_text()) if table_path.exists() else {}
    for name in names:
        if args.run:
            run_case(name, folder)
        nc = folder / f"{name.replace('+', '_')}.nc"
        if not nc.exists():
            sys.stdout.write(f"{name}: no results file {nc} (run with --run)\n")
            continue
        table[name] = measures(nc)
        sys.stdout.write(f"{name} {json.dumps(table[name])}\n")
        sys.stdout.flush()
        if args.figures and "+" not in name:
            figure(nc, Path(__file__).parent / f"thesis_{name}.png")
        table_path.write_text(json.dumps(table, indent=1), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
