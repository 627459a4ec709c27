#!/usr/bin/python3
"""The comparison report of a study: STUDY_DIR/report.md with its figures as PNG files beside it.

`gravelsph study` writes STUDY_DIR/table.csv (one row per variant: its status, cost, noise figures, RMSE, fits,
mass drift and the standing wave's period and energy decay) and calls this script, which turns the table into
Markdown (only the columns some variant has a value in) and overlays the variants' series: the time-averaged
velocity profiles at X_m (analysis/profiles.csv), the pressure at the first probe (probes.csv) and the energy
(diagnostics.csv) against time. A figure no variant has inputs for is left out with a note.

usage: study_report.py STUDY_DIR [--title TITLE]
"""
import argparse
import csv
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "python"))
import gravelsph  # noqa: E402

TEXT_COLUMNS = ("variant", "status", "case", "geometry", "scheme")
# Columns shown as percentages, and the digits of the others.
PERCENT = {"max_density_variation [-]", "max_wall_density_variation [-]", "mass_drift [-]", "pressure_noise [-]", "velocity_noise [-]",
           "period_error [-]", "mechanical_energy_loss [-]", "uniformity [-]", "discharge_error [-]"}


def read_table(path):
    with path.open() as f:
        return list(csv.DictReader(f))


def number(text):
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return None if math.isnan(value) else value


def cell(column, text):
    value = number(text)
    if value is None:
        return "" if column not in TEXT_COLUMNS else text
    if column in PERCENT:
        return f"{100 * value:.3g} %"
    if column == "steps":
        return f"{value:.0f}"
    if column == "wall_seconds [s]":
        return f"{value:.1f}"
    return f"{value:.4g}"


def markdown_table(rows):
    """The table with the text columns and every numeric column that some variant has a value in."""
    columns = list(rows[0].keys()) if rows else list(TEXT_COLUMNS)
    shown = [c for c in columns if c in TEXT_COLUMNS or any(number(r[c]) is not None for r in rows)]
    lines = ["| " + " | ".join(shown) + " |", "|" + "---|" * len(shown)]
    for r in rows:
        lines.append("| " + " | ".join(cell(c, r[c]) for c in shown) + " |")
    return lines


def variant_run(study, variant):
    """The run folder of a variant; None if it has none (a variant that failed before it started)."""
    try:
        return gravelsph.load_run(study / variant)
    except gravelsph.NotARunError:
        return None


def series(study, variant, name):
    """A table of a variant's run by name ("probes", "analysis/profiles"); None if it lacks it."""
    run = variant_run(study, variant)
    return run.series[name] if run is not None and name in run.series else None


def plot_profiles(study, rows, ax):
    drawn = 0
    for r in rows:
        p = series(study, r["variant"], "analysis/profiles")
        if p is None or "u [m/s]" not in p:
            continue
        ax.plot(p["u [m/s]"], p["z [m]"], label=r["variant"])
        drawn += 1
    if drawn:
        ref = series(study, rows[0]["variant"], "analysis/profiles")
        if ref is not None and "u_reference [m/s]" in ref:
            ax.plot(ref["u_reference [m/s]"], ref["z [m]"], "k--", label="reference")
        ax.set_xlabel("time-averaged u at $X_m$ [m/s]")
        ax.set_ylabel("z [m]")
    return drawn, ("**Velocity profiles.** The time-averaged streamwise velocity at $X_m$ over each variant's "
                   "averaging window (`analysis/profiles.csv`), with the first variant's reference profile (the "
                   "column model at its depth, or the measured one).")


def plot_probe(study, rows, ax):
    drawn, label = 0, None
    for r in rows:
        p = series(study, r["variant"], "probes")
        if p is None:
            continue
        names = [n for n in p if n != "time [s]"]
        if not names:
            continue
        label = names[0]
        ax.plot(p["time [s]"], p[names[0]], lw=0.8, label=r["variant"])
        drawn += 1
    if drawn:
        ax.set_xlabel("t [s]")
        ax.set_ylabel("pressure [Pa]")
    return drawn, (f"**Pressure at the first probe** ({label}), the kernel average of the fluid particles' "
                   "pressure (`probes.csv`).")


def plot_energy(study, rows, ax):
    """Mechanical energy change E(t) - E(0) over the linear wave energy for standing waves, otherwise the kinetic
    energy."""
    drawn, relative = 0, False
    for r in rows:
        d = series(study, r["variant"], "diagnostics")
        if d is None or "total_energy [J/m]" not in d:
            continue
        t = d["time [s]"]
        wave = wave_energy(variant_run(study, r["variant"])) if r["geometry"] == "standing_wave" else None
        if wave:
            relative = True
            line, = ax.plot(t, (d["total_energy [J/m]"] - d["total_energy [J/m]"][0]) / wave,
                            label=f"{r['variant']}: E - E(0)")
            ax.plot(t, d["kinetic_energy [J/m]"] / wave, lw=0.6, color=line.get_color(), label=f"{r['variant']}: kinetic")
        else:
            ax.plot(t, d["kinetic_energy [J/m]"], label=r["variant"])
        drawn += 1
    if drawn:
        ax.set_xlabel("t [s]")
        ax.set_ylabel("energy / $\\rho g A^2 L / 4$" if relative else "kinetic energy [J/m]")
    caption = ("**Energy.** From `diagnostics.csv`: for a standing wave the change of the mechanical energy "
               "(kinetic + potential, potential zero at z = 0) since the start and the kinetic energy, both over "
               "the linear wave energy $\\rho g A^2 L/4$; otherwise the kinetic energy of the fluid.")
    return drawn, caption


def wave_energy(run):
    """The linear wave energy rho g A^2 L / 4 of a standing-wave run's analysis; None without one."""
    if run.analysis is None:
        return None
    return run.analysis.get("theory", {}).get("wave_energy")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study", type=pathlib.Path)
    parser.add_argument("--title", default=None)
    args = parser.parse_args()
    study = args.study
    rows = read_table(study / "table.csv")
    title = args.title or study.name
    lines = [f"# Study {title}", "",
             f"{len(rows)} variant{'' if len(rows) == 1 else 's'}; {sum(r['status'] == 'finished' for r in rows)} "
             "finished. Each variant's run "
             "folder is `<variant>/` beside this report and its run's output `logs/<variant>.log`. Noise figures, "
             "RMSE and fits come from `gravelsph analyse` (open channel: `analysis/summary.toml`, Sections 5.1, "
             "5.3-5.5); the standing wave's period and energy decay rates from its own analysis, against linear "
             "theory and the viscous rates (bulk, and with the walls' Stokes layers). mass_drift is the largest "
             "|mass balance| over the fluid mass for an open channel, otherwise the change of the fluid mass.", ""]
    lines += markdown_table(rows) + [""]
    for name, plot in (("profiles", plot_profiles), ("probe", plot_probe), ("energy", plot_energy)):
        fig, ax = plt.subplots(figsize=(7, 4.5))
        drawn, caption = plot(study, rows, ax)
        if drawn:
            ax.legend(fontsize=7)
            png = f"study_{name}.png"
            fig.savefig(study / png, dpi=110, bbox_inches="tight")
            lines += [f"![{png}]({png})", "", caption, ""]
        else:
            lines += [f"*No {name} figure: no variant has its inputs.*", ""]
        plt.close(fig)
    (study / "report.md").write_text("\n".join(lines))


if __name__ == "__main__":
    main()
