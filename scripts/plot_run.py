#!/usr/bin/python3
"""Plots of a gravelsph run folder, written into the folder as PNG files:

  diagnostics.png   energies, largest density variation, neighbours against time
  probes.png        pressure at the probe points (if the case has probes)
  dam_break.png     surge front and column height against Martin & Moyce (1952) (dam-break cases)
  snapshot.png      the last snapshot, particles coloured by pressure

usage: plot_run.py RUN_DIR
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
REFERENCE = HERE.parent / "data" / "reference"
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "python"))
import gravelsph  # noqa: E402
import plot_snapshot  # noqa: E402


def read_reference(name):
    return gravelsph.read_csv(REFERENCE / name)


def plot_diagnostics(run):
    d = run.series["diagnostics"]
    t = d["time [s]"]
    fig, ax = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    ek, ep = d["kinetic_energy [J/m]"], d["potential_energy [J/m]"]
    ax[0].plot(t, ek - ek[0], label="kinetic")
    ax[0].plot(t, ep - ep[0], label="potential")
    ax[0].plot(t, ek + ep - ek[0] - ep[0], label="total")
    ax[0].set_ylabel("energy change [J/m]")
    ax[0].legend()
    ax[1].plot(t, 100 * d["max_density_variation [-]"])
    ax[1].axhline(1.0, color="k", lw=0.8, ls="--")
    ax[1].set_ylabel("max |rho/rho0 - 1| [%]")
    ax[2].plot(t, d["mean_neighbours"])
    ax[2].set_ylabel("mean neighbours")
    ax[2].set_xlabel("t [s]")
    fig.savefig(run.path / "diagnostics.png", dpi=120, bbox_inches="tight")
    plt.close(fig)


def plot_probes(run):
    d = run.series["probes"]
    fig, ax = plt.subplots(figsize=(8, 4))
    t = d["time [s]"]
    for name in d.columns.drop("time [s]"):
        ax.plot(t, d[name], label=name)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("pressure [Pa]")
    ax.legend()
    fig.savefig(run.path / "probes.png", dpi=120, bbox_inches="tight")
    plt.close(fig)


def plot_dam_break(run, a, g):
    d = run.series["front"]
    t = d["time [s]"].to_numpy()
    front = read_reference("martin_moyce_1952_table2_front_n2eq2_a2p25in.csv")
    height = read_reference("martin_moyce_1952_table6_column_height_n2eq2_a2p25in.csv")
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    ax[0].plot(t * np.sqrt(2 * g / a), d["front [m]"] / a, label="gravelsph")
    ax[0].plot(front["T_ocellaris"], front["Z"], "o", label="Martin & Moyce (1952), Table 2")
    ax[0].set_xlabel("T = t sqrt(2g/a)")
    ax[0].set_ylabel("Z = front / a")
    ax[0].set_xlim(0, max(4.0, t[-1] * np.sqrt(2 * g / a)))
    ax[0].legend()
    ax[1].plot(t * np.sqrt(g / a), d["column_height [m]"] / (2 * a), label="gravelsph")
    ax[1].plot(height["tau_eq_t_sqrt_g_over_a"], height["H_eq_height_over_n2a"], "o", label="Martin & Moyce (1952), Table 6")
    ax[1].set_xlabel("tau = t sqrt(g/a)")
    ax[1].set_ylabel("H = column height / 2a")
    ax[1].set_xlim(0, t[-1] * np.sqrt(g / a))
    ax[1].legend()
    fig.suptitle(run.path.name)
    fig.savefig(run.path / "dam_break.png", dpi=120, bbox_inches="tight")
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    try:
        run = gravelsph.load_run(sys.argv[1])
    except gravelsph.NotARunError as e:
        sys.exit(f"plot_run.py: {e}")
    plot_diagnostics(run)
    if "probes" in run.series:
        plot_probes(run)
    if "front" in run.series:
        plot_dam_break(run, float(run.case["geometry"]["column_width"]), float(run.case["fluid"]["gravity"]))
    sys.argv = [sys.argv[0], str(run.path), "--out", str(run.path / "snapshot.png")]
    plot_snapshot.main()


if __name__ == "__main__":
    main()
