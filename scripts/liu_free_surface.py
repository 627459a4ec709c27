#!/usr/bin/python3
"""The free surface of a run of cases/liu1999_porous_dam_break.toml against Liu et al. (1999):

For each measured profile (t = 0.35, 0.75, 1.15, 1.55, 1.95 s), the RMS over its points of the vertical
distance between the run's surface and the measured one, at the snapshots 0.1 s before to 0.1 s after the
profile's time. The run's surface at x is the highest fluid particle within 0.75 l0 of x plus l0/2 (the
layout's rule), which the snapshots alone give; tests/test_verification_liu_porous_dam_break.cpp uses the
fluid fraction's 1/2 contour instead.

usage: liu_free_surface.py RUN_DIR [L0]
"""
import pathlib
import sys

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "python"))
import gravelsph  # noqa: E402

DATA = HERE.parent / "data" / "reference" / "liu1999_lin1998_porous_dambreak_free_surface_olaflow.csv"
TANK = 0.89
TIMES = (0.35, 0.75, 1.15, 1.55, 1.95)


def main():
    run = pathlib.Path(sys.argv[1])
    l0 = float(sys.argv[2]) if len(sys.argv) > 2 else 0.01
    measured = np.loadtxt(DATA, delimiter=",", comments="#", skiprows=4)
    snapshots = {}
    for snap in gravelsph.load_run(run).snapshots:
        fluid = snap["kind"] == 0
        snapshots[round(float(snap.time), 2)] = (snap.x[fluid], snap.z[fluid])

    def surface(x, z, at):
        near = np.abs(x - at) < 0.75 * l0
        return z[near].max() + 0.5 * l0 if near.any() else 0.0

    for t in TIMES:
        profile = measured[np.abs(measured[:, 0] - t) < 1e-6]
        cells = []
        for shift in (-0.1, -0.05, 0.0, 0.05, 0.1):
            when = round(t + shift, 2)
            if when not in snapshots:
                continue
            x, z = snapshots[when]
            errors = [surface(x, z, np.clip(xm, 1.5 * l0, TANK - 1.5 * l0)) - zm for xm, zm in profile[:, 1:]]
            cells.append(f"{when:.2f} s: {np.sqrt(np.mean(np.square(errors))):.4f} m")
        print(f"profile at t = {t:.2f} s, RMS against the run at " + ", ".join(cells))


if __name__ == "__main__":
    main()
