#!/usr/bin/python3
"""Draw one snapshot of a gravelsph run: particles coloured by a field.

usage: plot_snapshot.py RUN_DIR [--index K | --time T] [--field pressure] [--out FILE.png]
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


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", type=pathlib.Path)
    ap.add_argument("--index", type=int, default=-1, help="snapshot index (default: the last)")
    ap.add_argument("--time", type=float, help="the snapshot nearest this time (s)")
    ap.add_argument("--field", default="pressure")
    ap.add_argument("--out", type=pathlib.Path)
    a = ap.parse_args()
    try:
        snaps = gravelsph.load_run(a.run).snapshots
    except (gravelsph.NotARunError, gravelsph.MissingFileError) as e:
        sys.exit(f"plot_snapshot.py: {e}")
    if not snaps:
        sys.exit(f"{a.run}: no snapshots")
    snap = snaps.nearest(a.time) if a.time is not None else snaps[a.index]
    t = snap.time
    if a.field not in snap:
        sys.exit(f"plot_snapshot.py: {snap.path} has no field {a.field!r}; it has {', '.join(snap.fields)}")
    pos, kind, data, unit = snap["position"], snap["kind"], snap[a.field], snap.units[a.field]
    if data.ndim == 2:
        data = np.linalg.norm(data, axis=1)
    fluid = kind == 0
    fig, ax = plt.subplots(figsize=(10, 5))
    ax.scatter(pos[~fluid, 0], pos[~fluid, 2], s=1, c="0.6", marker="s", linewidths=0)
    sc = ax.scatter(pos[fluid, 0], pos[fluid, 2], s=2, c=data[fluid], cmap="viridis", linewidths=0)
    fig.colorbar(sc, ax=ax, label=f"{a.field} [{unit}]")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    ax.set_title(f"{a.run.name}: t = {t:.4g} s")
    out = a.out or a.run / f"{a.field}_t{t:.4f}.png"
    fig.savefig(out, dpi=150, bbox_inches="tight")
    print(out)


if __name__ == "__main__":
    main()
