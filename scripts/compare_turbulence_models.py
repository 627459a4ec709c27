#!/usr/bin/python3
"""The paper's Fig. 11: the three-layer mixing-length model against the standard Smagorinsky model.

usage: compare_turbulence_models.py CASE [--set key=value]... [--out DIR] [--from T0] [--gravelsph EXE]

Runs the uniform-channel CASE twice, with turbulence.model = mixing_length and = smagorinsky (C_s = 0.15,
filter width l0), side by side on the machine's cores, solves the column model of the same case, and
draws DIR/turbulence_models.png: the time-averaged velocity and the resolved, modelled and total shear
stresses of both runs (scripts/compare_column.py explains each), with the column model's profile.
Prints each run's velocity RMS against the column model and its free-flow total-stress deviation.
Runs that already finished in DIR are reused (delete DIR/<model> to redo one).
"""
import argparse
import os
import pathlib
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "python"))
import gravelsph  # noqa: E402
from compare_column import channel_profiles, compare  # noqa: E402

MODELS = ("mixing_length", "smagorinsky")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", type=pathlib.Path)
    ap.add_argument("--set", action="append", default=[], help="case override passed to gravelsph (repeatable)")
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("runs/turbulence_models"))
    ap.add_argument("--from", dest="t0", type=float, default=None, help="start of the averaging window (s)")
    ap.add_argument("--gravelsph", default=str(pathlib.Path(__file__).resolve().parent.parent / "build/gravelsph"))
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    sets = [x for s in a.set for x in ("--set", s)]
    threads = max(1, (os.cpu_count() or 2) // len(MODELS))
    procs = {}
    for model in MODELS:
        run = a.out / model
        try:
            summary = gravelsph.load_run(run).summary or {}
        except gravelsph.NotARunError:
            summary = {}
        if summary.get("interrupted") is False and not summary.get("failed"):
            print(f"{run}: finished earlier, reused")
            continue
        cmd = [a.gravelsph, "run", str(a.case), *sets, "--set", f'turbulence.model="{model}"', "--out", str(run),
               "--threads", str(threads), "--overwrite"]
        print(" ".join(cmd))
        procs[model] = subprocess.Popen(cmd, stdout=open(a.out / f"{model}.out", "w"), stderr=subprocess.STDOUT)
    failed = [m for m, p in procs.items() if p.wait() != 0]
    if failed:
        raise SystemExit(f"gravelsph failed for {', '.join(failed)}: see {a.out}/<model>.out")
    column = a.out / "column.csv"
    subprocess.run([a.gravelsph, "column", str(a.case), *sets, "--out", str(column)], check=True,
                   stdout=subprocess.DEVNULL)
    col = gravelsph.read_csv(column)
    fig, ax = plt.subplots(1, 2, figsize=(11, 5), sharey=True)
    ax[0].plot(col["u [m/s]"], col["z [m]"], "k-", label="column model (mixing length)")
    ax[1].plot(col["stress [Pa]"], col["z [m]"], "k-", label="column model (mixing length)")
    for model, colour in zip(MODELS, ("C0", "C3")):
        p = channel_profiles(a.out / model, a.t0)
        c = compare(p, col)
        print(f"{model}: u RMS against the column model {100 * c['rms_u']:.1f} % of the surface velocity; "
              f"free-flow total stress within {100 * c['stress_max']:.1f} % (RMS {100 * c['stress_rms']:.1f} %)")
        ax[0].plot(p["u"], p["z"], "o", ms=3, color=colour, label=f"SPH, {model}")
        ax[1].plot(p["modelled"], p["z"], "x", ms=3, color=colour, label=f"modelled, {model}")
        ax[1].plot(p["resolved"], p["z"], ".", color=colour, alpha=0.5, label=f"resolved, {model}")
        ax[1].plot(c["total"], p["z"], "-", color=colour, label=f"total, {model}")
    ax[0].set_xlabel("u [m/s]")
    ax[0].set_ylabel("z [m]")
    ax[1].set_xlabel("shear stress [Pa]")
    ax[1].set_xlim(-0.5, 1.6 * max(col["stress [Pa]"]))
    for a_ in ax:
        a_.axhline(p["z_t"], color="grey", lw=0.5, ls=":")
        a_.axhline(p["z_c"], color="grey", lw=0.5, ls=":")
        a_.legend(fontsize=7)
    fig.suptitle(f"{a.case.stem}: mixing length against Smagorinsky (paper Fig. 11)")
    fig.savefig(a.out / "turbulence_models.png", dpi=120, bbox_inches="tight")
    print(a.out / "turbulence_models.png")


if __name__ == "__main__":
    main()
