#!/usr/bin/python3
"""The convergence study of the paper's Section 5.4 (Fig. 16), as one command.

usage: convergence.py [CASE] [--spacings 0.009 0.007 0.005 0.003] [--threads N] [--out DIR]
                      [--reference CSV] [--set KEY=VALUE ...]

Runs CASE (default cases/b1_q90.toml) once per particle spacing l0 (each in DIR/l0_<mm>mm, skipped if
that run already finished, so that an interrupted study continues where it stopped), analyses each run
with `gravelsph analyse` against the same reference (a measured profile, or by default the column model
at each run's own depth), and computes for each the mean relative error of the time-averaged velocity
profile and of its gradient at X_m,
    Er = mean over reference points of |f_SPH - f_ref| / |f_ref|,
over the roughness layer and free flow (z_t <= z below the surface; gradients from z_a up, as in the
paper's Table 3). The convergence rate is the least-squares slope of log Er against log l0.
Writes DIR/convergence.csv, DIR/convergence.md and DIR/convergence.png (Er against l0, log-log).

The paper's spacings at its 45 s of flow take days here (docs/performance.md); a quick look:
    convergence.py --spacings 0.02 0.015 0.01 --set numerics.end_time=20 \\
        --set analysis.window_start=10 --set analysis.window_end=20
"""
import argparse
import pathlib
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent  # the source tree, or P/share/gravelsph of an installed program
sys.path.insert(0, str(ROOT / "python"))
import gravelsph  # noqa: E402

# The program of the source tree's build, or the installed P/bin/gravelsph.
GRAVELSPH = next((p for p in (ROOT / "build" / "gravelsph", ROOT.parent.parent / "bin" / "gravelsph") if p.is_file()),
                 ROOT / "build" / "gravelsph")


def run_once(case, l0, folder, threads, overrides):
    """Runs the case at spacing l0 into folder unless a finished run is there already."""
    try:
        s = gravelsph.load_run(folder).summary
    except gravelsph.NotARunError:
        s = None
    if s is not None and not s.get("failed") and not s.get("interrupted"):
        return
    cmd = [str(GRAVELSPH), "run", str(case), "--out", str(folder), "--overwrite",
           "--set", f"numerics.particle_spacing={l0}"]
    if threads:
        cmd += ["--threads", str(threads)]
    for o in overrides:
        cmd += ["--set", o]
    print("running:", " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True)


def analyse(folder, reference):
    cmd = [str(GRAVELSPH), "analyse", str(folder)]
    if reference:
        cmd += ["--reference", str(reference)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def mean_relative_error(z, model, z_ref, ref, lo, hi):
    """Er of model(z) (linearly interpolated) against ref at the reference points in [lo, hi]."""
    ok = np.isfinite(model)
    z, model = z[ok], model[ok]
    sel = np.isfinite(ref) & (z_ref >= max(lo, z.min())) & (z_ref <= min(hi, z.max())) & (np.abs(ref) > 1e-9)
    if not sel.any():
        return np.nan
    m = np.interp(z_ref[sel], z, model)
    return float(np.mean(np.abs(m - ref[sel]) / np.abs(ref[sel])))


def errors(folder):
    run = gravelsph.load_run(folder)
    zone = run.analysis["zone"]
    p = run.series["analysis/profiles"]
    z = p["z [m]"]
    # The reference as the analysis sampled it on the grid (column model or measured profile).
    er_u = mean_relative_error(z, p["u [m/s]"], z, p["u_reference [m/s]"], zone["z_t"], zone["z_ws"])
    er_g = mean_relative_error(z, p["dudz [1/s]"], z, p["dudz_reference [1/s]"], zone["z_a"], zone["z_ws"])
    return er_u, er_g


def rate(l0, er):
    """Least-squares slope of log Er against log l0 (NaN with fewer than two usable points)."""
    l0, er = np.asarray(l0, dtype=float), np.asarray(er, dtype=float)
    ok = np.isfinite(er) & (er > 0)
    if ok.sum() < 2:
        return np.nan
    return float(np.polyfit(np.log(l0[ok]), np.log(er[ok]), 1)[0])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case", nargs="?", default=str(ROOT / "cases" / "b1_q90.toml"))
    ap.add_argument("--spacings", type=float, nargs="+", default=[0.009, 0.007, 0.005, 0.003])
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--out", default=None)
    ap.add_argument("--reference", default=None, help="measured profile CSV (z [m], u [m/s][, dudz [1/s]])")
    ap.add_argument("--set", dest="overrides", action="append", default=[], help="override a case parameter")
    args = ap.parse_args()
    case = pathlib.Path(args.case)
    out = pathlib.Path(args.out or ROOT / "runs" / f"convergence_{case.stem}")
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for l0 in sorted(args.spacings, reverse=True):
        folder = out / f"l0_{1000 * l0:g}mm"
        run_once(case, l0, folder, args.threads, args.overrides)
        analyse(folder, args.reference)
        er_u, er_g = errors(folder)
        rows.append((l0, er_u, er_g))
        print(f"l0 = {1000 * l0:g} mm: Er(u) = {er_u:.4f}, Er(du/dz) = {er_g:.4f}", flush=True)
    l0s = [r[0] for r in rows]
    rate_u, rate_g = rate(l0s, [r[1] for r in rows]), rate(l0s, [r[2] for r in rows])
    with open(out / "convergence.csv", "w") as f:
        f.write("l0 [m],Er_u [-],Er_dudz [-]\n")
        for r in rows:
            f.write(f"{r[0]:.6g},{r[1]:.6g},{r[2]:.6g}\n")
    md = [f"# Convergence study of {case.name} (paper Section 5.4, Fig. 16)", "",
          "| l0 [mm] | Er of u | Er of du/dz |", "|---|---|---|"]
    md += [f"| {1000 * r[0]:g} | {r[1]:.4f} | {r[2]:.4f} |" for r in rows]
    md += ["", f"Convergence rate (slope of log Er against log l0): u {rate_u:.2f}, du/dz {rate_g:.2f} "
           "(paper: about 0.9 for both).", "", "![Er against l0](convergence.png)", ""]
    (out / "convergence.md").write_text("\n".join(md))
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.loglog([1000 * l for l in l0s], [r[1] for r in rows], "o-", label=f"u (rate {rate_u:.2f})")
    ax.loglog([1000 * l for l in l0s], [r[2] for r in rows], "s-", label=f"du/dz (rate {rate_g:.2f})")
    ax.set_xlabel("l0 [mm]")
    ax.set_ylabel("mean relative error Er")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "convergence.png", dpi=120)
    print(out / "convergence.md")


if __name__ == "__main__":
    main()
