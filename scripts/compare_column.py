#!/usr/bin/python3
"""Time-averaged profiles of a uniform-channel run against the column model.

usage: compare_column.py RUN_DIR COLUMN_CSV [--from T0] [--bin DZ]

Bins the fluid particles of every snapshot from T0 on (default: the last quarter of the run) into
horizontal layers (default: one particle spacing l0) and averages over the window:
  - the streamwise velocity u, compared with the column model's u(z): RMS over the depth of
    (u_SPH - u_column) / u_surface;
  - the resolved shear stress -rho <u~ w~>, with u~, w~ the deviations of the particles' velocities
    from their layer's time-averaged velocity (paper Section 5.2, positive when it carries momentum
    downwards);
  - the modelled shear stress rho nu_t (du/dz + dw/dx) written by the turbulence closure;
  - their sum, the total shear stress, against rho g S0 (z_ws - z) in the free flow (z > z_c):
    the largest and the RMS deviation as a fraction of rho g S0 (z_ws - z_c).
The water surface z_ws is the trough plus the volume m / (rho phi) of the particles above it per
unit length. Writes
RUN_DIR/profiles.csv and draws RUN_DIR/column_comparison.png.
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "python"))
import gravelsph  # noqa: E402


def channel_profiles(run, t0=None, bin_height=None):
    """Time-averaged layer profiles of a uniform-channel run (see the module's docstring)."""
    loaded = gravelsph.load_run(run)
    case = loaded.case
    bin_height = bin_height or case["numerics"]["particle_spacing"]
    snaps = loaded.snapshots
    t_end = snaps[-1].time
    t0 = t0 if t0 is not None else 0.75 * t_end
    used = [s for s in snaps if s.time >= t0]
    if not used:
        raise SystemExit(f"{run}: no snapshot at or after t = {t0} s (the last is at {t_end} s)")
    samples, volumes = [], []
    for f in used:
        pos, vel, kind = f["position"], f["velocity"], f["kind"]
        vol = f["mass"] / (f["density"] * f["porosity"])
        stress = f["modelled_shear_stress"] if "modelled_shear_stress" in f else np.zeros(len(kind))
        m = kind == 0
        samples.append((pos[m, 2], vel[m, 0], vel[m, 2], stress[m]))
        volumes.append(np.sum(vol[m & (pos[:, 2] > case["bed"]["trough"])]))
    z_all = np.concatenate([s[0] for s in samples])
    edges = np.arange(z_all.min() - 1e-9, z_all.max() + bin_height, bin_height)
    nb = len(edges) - 1
    k = np.clip(np.digitize(z_all, edges) - 1, 0, nb - 1)
    u_all = np.concatenate([s[1] for s in samples])
    w_all = np.concatenate([s[2] for s in samples])
    t_all = np.concatenate([s[3] for s in samples])
    n = np.bincount(k, minlength=nb).astype(float)
    have = n > 0
    mean = lambda v: np.where(have, np.bincount(k, v, nb) / np.maximum(n, 1), np.nan)  # noqa: E731
    U, W = mean(u_all), mean(w_all)
    resolved = -case["fluid"]["density"] * mean((u_all - U[k]) * (w_all - W[k]))
    modelled = mean(t_all)
    rho, g, s0 = case["fluid"]["density"], case["fluid"]["gravity"], case["fluid"]["bed_slope"]
    # The surface from the volume the particles above the trough represent, m / (rho phi) each.
    L = case["geometry"]["channel_length"]
    z_ws = case["bed"]["trough"] + float(np.mean(volumes)) / L
    return {
        "z": 0.5 * (edges[1:] + edges[:-1])[have],
        "u": U[have],
        "resolved": resolved[have],
        "modelled": modelled[have],
        "count": n[have] / len(used),
        "z_ws": z_ws,
        "z_c": case["bed"]["crest"],
        "z_t": case["bed"]["trough"],
        "rho_g_s0": rho * g * s0 / np.sqrt(1.0 + s0 * s0),
        "snapshots": len(used),
        "bin": bin_height,
        "t0": t0,
        "has_modelled": "modelled_shear_stress" in used[0],
    }


def compare(p, col):
    """The velocity RMS against the column model and the free-flow total-stress deviation."""
    zc, uc = col["z [m]"].to_numpy(), col["u [m/s]"].to_numpy()
    inside = p["z"] <= zc[-1]
    surface = uc[-1]
    u_col = np.interp(p["z"], zc, uc)
    rms_u = np.sqrt(np.mean(((p["u"] - u_col)[inside] / surface) ** 2))
    total = p["resolved"] + p["modelled"]
    expected = p["rho_g_s0"] * (p["z_ws"] - p["z"])
    scale = p["rho_g_s0"] * (p["z_ws"] - p["z_c"])
    # the free flow, less the top layer, whose particles straddle the surface
    free = (p["z"] > p["z_c"]) & (p["z"] < p["z_ws"] - 1.5 * (p["z"][1] - p["z"][0]))
    dev = (total - expected)[free] / scale
    return {
        "rms_u": rms_u,
        "surface": surface,
        "u_col": u_col,
        "total": total,
        "expected": expected,
        "stress_max": np.max(np.abs(dev)),
        "stress_rms": np.sqrt(np.mean(dev**2)),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", type=pathlib.Path)
    ap.add_argument("column", type=pathlib.Path)
    ap.add_argument("--from", dest="t0", type=float, default=None, help="start of the averaging window (s)")
    ap.add_argument("--bin", type=float, default=None, help="layer height (m; default: the run's l0)")
    a = ap.parse_args()
    p = channel_profiles(a.run, a.t0, a.bin)
    col = gravelsph.read_csv(a.column)
    c = compare(p, col)
    print(f"{p['snapshots']} snapshot{'' if p['snapshots'] == 1 else 's'} from t = {p['t0']:.2f} s; "
          f"water surface at {p['z_ws']:.4f} m")
    print(f"RMS of (u_SPH - u_column) over the depth: {100 * c['rms_u']:.2f} % of the surface velocity "
          f"{c['surface']:.4f} m/s")
    if not p["has_modelled"]:
        print("the run has no modelled_shear_stress field: the total is the resolved stress alone")
    print(f"total shear stress in the free flow against rho g S0 (z_ws - z): largest deviation "
          f"{100 * c['stress_max']:.1f} %, RMS {100 * c['stress_rms']:.1f} % of rho g S0 (z_ws - z_c)")
    with open(a.run / "profiles.csv", "w") as f:
        f.write(f"# {a.run}: {p['snapshots']} snapshot{'' if p['snapshots'] == 1 else 's'} from t = {p['t0']:.3f} s, "
                f"layers of {p['bin']} m\n")
        f.write("z [m],u [m/s],u_column [m/s],resolved_stress [Pa],modelled_stress [Pa],total_stress [Pa],"
                "rho_g_S0_depth [Pa],particles_per_snapshot\n")
        for row in zip(p["z"], p["u"], c["u_col"], p["resolved"], p["modelled"], c["total"], c["expected"],
                       p["count"]):
            f.write(",".join(f"{v:.6g}" for v in row) + "\n")
    fig, ax = plt.subplots(1, 2, figsize=(11, 5), sharey=True)
    ax[0].plot(col["u [m/s]"], col["z [m]"], label="column model")
    ax[0].plot(p["u"], p["z"], "o", ms=3, label="SPH, time-averaged")
    ax[0].set_xlabel("u [m/s]")
    ax[0].set_ylabel("z [m]")
    ax[1].plot(col["stress [Pa]"], col["z [m]"], label="column model")
    ax[1].plot(p["resolved"], p["z"], ".", label="SPH resolved -rho<u~w~>")
    ax[1].plot(p["modelled"], p["z"], "x", ms=3, label="SPH modelled")
    ax[1].plot(c["total"], p["z"], "o", ms=3, label="SPH total")
    above = p["z"] > p["z_c"]
    ax[1].plot(c["expected"][above], p["z"][above], "k--", lw=0.8, label="rho g S0 (z_ws - z), free flow")
    ax[1].set_xlabel("shear stress [Pa]")
    ax[1].set_xlim(-0.5, 1.6 * max(np.max(col["stress [Pa]"]), np.max(c["expected"][above])))  # bed bursts off scale
    for a_ in ax:
        for zz, name in ((p["z_t"], "z_t"), (p["z_c"], "z_c")):
            a_.axhline(zz, color="grey", lw=0.5, ls=":")
        a_.legend(fontsize=8)
    fig.suptitle(f"{a.run.name}: u RMS deviation {100 * c['rms_u']:.1f} % of the surface velocity; "
                 f"free-flow stress within {100 * c['stress_max']:.0f} %")
    fig.savefig(a.run / "column_comparison.png", dpi=120, bbox_inches="tight")
    print(a.run / "profiles.csv")
    print(a.run / "column_comparison.png")


if __name__ == "__main__":
    main()
