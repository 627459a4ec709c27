#!/usr/bin/python3
"""The report of an open-channel run: RUN_DIR/report/report.md with its figures as PNG files beside it.

Reads, through the gravelsph package (python/gravelsph, `load_run`), the run's resolved.toml, summary.toml,
snapshots and open_channel.csv and what `gravelsph analyse` wrote (analysis/summary.toml, profiles.csv,
series.csv). The report opens with a verdict on the run against the criteria
of Kazemi et al. (2020), Section 5.1, sets its fits beside the paper's Tables 3-5 when its inputs are one of the
paper's tests (the analysis's paper.test) and says there are no paper figures otherwise, gives the run's cost and draws
the run's versions of the paper's Figs. 5-9, 12/13, 18 and 23-24 and of its mass bookkeeping. A figure whose
inputs are missing is left out with a note; a missing resolved.toml, summary.toml or analysis/summary.toml stops
the report.

usage: report.py RUN_DIR
"""
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "python"))
import gravelsph  # noqa: E402

KAPPA = 0.41  # von Karman constant of Eq. (9)
STEADY_LIMIT = 0.02  # Section 5.1: changes in depth and depth-averaged velocity
UNIFORM_LIMIT = 0.02  # Section 5.1: difference of the depth-averaged velocity over the measuring zone
DISCHARGE_LIMIT = 0.05
MASS_LIMIT = 1e-9  # largest |mass balance| relative to the fluid mass
SNAPSHOT_PANELS = 4
REQUIRED = ("resolved.toml", "summary.toml", "analysis/summary.toml")

# The paper's values by Table 1's test id, shown only for a run whose inputs are that test's (the analysis's
# paper.test): Table 3 (SPH RMSE of u [m/s] and du/dz [1/s] against the experiment in the roughness layer, then in
# the free flow), Table 4 ((z_d - z_t)/Delta_s and R^2 of the experiment, then of SPH), Table 5 (SPH R^2 of the
# lower, upper part).
PAPER = {
    "B1-Q90": ((0.106, 1.49, 0.058, 1.09), (0.44, 0.997, 0.68, 0.983), (0.985, 0.926)),
    "B1-Q120": ((0.115, 2.22, 0.066, 0.98), (0.45, 0.998, 0.65, 0.985), (0.983, 0.923)),
    "B1-Q150": ((0.113, 2.51, 0.074, 0.82), (0.47, 0.995, 0.63, 0.985), (0.994, 0.972)),
    "B1-Q180": ((0.118, 2.31, 0.072, 0.98), (0.47, 0.989, 0.63, 0.988), (0.996, 0.987)),
    "B2-Q90": ((0.062, 2.11, 0.025, 0.48), (0.56, 0.997, 0.63, 0.999), (0.994, 0.958)),
    "B2-Q150": ((0.119, 1.78, 0.041, 1.07), (0.48, 0.991, 0.69, 0.996), (0.987, 0.953)),
    "B2-Q220": ((0.150, 2.97, 0.056, 1.13), (0.54, 0.987, 0.72, 0.993), (0.990, 0.950)),
    "B2-Q250": ((0.176, 3.28, 0.057, 1.52), (0.52, 0.976, 0.76, 0.984), (0.989, 0.951)),
}

# Streamwise stations drawn on the flume: label, key in [zone].
STATIONS = (("$X^{in}$", "x_in"), ("$X_1^{tr}$", "x_1"), ("$X_2^{tr}$", "x_2"), ("$X_l^s$", "x_l"),
            ("$X_r^s$", "x_r"), ("$X^{out}$", "x_out"))
ZONE_STATIONS = (("$X_l^s$", "x_l"), ("$X_m^s$", "x_m"), ("$X_r^s$", "x_r"))
LEVELS = (("$z_t$", "z_t"), ("$z_a$", "z_a"), ("$z_c$", "z_c"))


class Missing(Exception):
    """An input of a figure is missing: the report notes it in place of the figure."""


class Run:
    """A run folder with its parameters, its own summary and its analysis."""

    def __init__(self, path):
        self.path = path
        self.out = path / "report"
        self.data = gravelsph.load_run(path)
        self.case, self.cost, self.analysis = self.data.case, self.data.summary, self.data.analysis
        bed, flow = self.case["bed"], self.case["flow"]
        self.case_levels = {"z_t": bed["trough"], "z_c": bed["crest"], "z_a": 0.5 * (bed["trough"] + bed["crest"]),
                            "z_b": bed["trough"] - bed["porous_thickness"], "z_ws": flow["water_surface"]}

    def get(self, key):
        """The analysis value at "table.key"; None if it is absent or NaN."""
        table, name = key.split(".")
        value = self.analysis.get(table, {}).get(name)
        return None if isinstance(value, float) and math.isnan(value) else value

    def need(self, *keys):
        """The analysis values at keys; raises Missing naming those that are absent."""
        values = [self.get(k) for k in keys]
        absent = [k for k, v in zip(keys, values) if v is None]
        if absent:
            raise Missing(f"analysis/summary.toml lacks {', '.join(absent)}")
        return values

    def level(self, name):
        """A height of [zone] (z_b, z_t, z_a, z_c, z_ws), or the case's value where the analysis lacks it."""
        value = self.get(f"zone.{name}")
        return self.case_levels[name] if value is None else value

    def file(self, name):
        """The path of an input file of the run; raises Missing if there is none."""
        path = self.path / name
        if not path.is_file():
            raise Missing(f"{name} is missing")
        return path

    def csv(self, name):
        """A table of the run (a DataFrame); raises Missing if there is none."""
        self.file(name)
        return self.data.series[name.removesuffix(".csv")]

    def paper_test(self):
        """Table 1's id of the paper's test whose inputs this run has ("B1-Q90"), or None."""
        return self.get("paper.test") or None

    def unit_discharge(self):
        """q = Q / W, the case's discharge per unit width [m^2/s]."""
        return self.case["flow"]["discharge"] / self.case["flow"]["flume_width"]

    def stations(self, which):
        """(label, x) of the stations of [zone] that the analysis gives."""
        return [(label, self.get(f"zone.{key}")) for label, key in which if self.get(f"zone.{key}") is not None]


def fmt(value, spec=".3g", scale=1.0):
    """value * scale formatted, or "n/a" when there is none."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "n/a"
    return f"{value * scale:{spec}}"


def percent(value, spec=".2f"):
    """A fraction as a percentage, or "n/a"."""
    return "n/a" if fmt(value) == "n/a" else f"{value * 100:{spec}} %"


def mark(passed):
    return "n/a" if passed is None else ("✓" if passed else "✗")


def below(value, limit):
    """Whether |value| < limit; None without a value."""
    return None if value is None else abs(value) < limit


# ---------------------------------------------------------------- report text


def verdict(run):
    """The Verdict table: one line per check against the paper's criteria."""
    steady_from, depth_change, u_change = (run.get(f"steadiness.{k}") for k in
                                           ("steady_from", "depth_change", "velocity_change"))
    if steady_from is None:
        since = "start of steady flow n/a"
    else:
        since = "never steady" if steady_from < 0 else f"steady since t = {steady_from:.3g} s"
    changes = None if depth_change is None or u_change is None else max(abs(depth_change), abs(u_change))
    # The changes against the criterion and the analysis's own verdict (steady before the window starts).
    # The flow's series settled (steadiness.flow_steady) and so did the outlet wall (steadiness.steady).
    checks = [c for c in (below(changes, STEADY_LIMIT), run.get("steadiness.flow_steady"),
                          run.get("steadiness.steady")) if c is not None]
    steady = all(checks) if checks else None
    wall_settled = run.get("outlet_wall.settled")
    uniform = run.get("uniformity.difference")
    ubar = ", ".join(fmt(run.get(f"uniformity.ubar_{x}"), ".4f") for x in ("x_l", "x_m", "x_r"))
    error = run.get("flow.discharge_error")
    mass = largest_mass_imbalance(run)
    rows = [
        (mark(steady), "Steady",
         f"{since} (window from {fmt(run.get('run.window_start'))} s); last 5 s before the window end: "
         f"depth {percent(depth_change)}, ū {percent(u_change)}; outlet wall "
         f"{'n/a' if wall_settled is None else ('settled' if wall_settled else 'still moving')}",
         f"< {STEADY_LIMIT:.0%} change in depth and ū at $X_m$, from before the window, with the outlet wall settled"),
        (mark(wall_settled), "Outlet wall", wall_text(run),
         "$H_{ow}$ fixed over the window (the paper tunes it by trial, Section 5.1)"),
        (mark(below(uniform, UNIFORM_LIMIT)), "Uniform",
         f"ū at $X_l$, $X_m$, $X_r$ = {ubar} m/s: difference {percent(uniform)}",
         f"< {UNIFORM_LIMIT:.0%} difference over the zone"),
        (mark(below(error, DISCHARGE_LIMIT)), "Discharge",
         f"q at $X_m$ = {fmt(run.get('flow.discharge_x_m'), '.4f')} m²/s against q = Q/W = "
         f"{run.unit_discharge():.4f} m²/s: error {percent(error, '+.2f')}", f"< {DISCHARGE_LIMIT:.0%}"),
        ("–", "Surface", surface_text(run),
         "parallel to the bed (H_ow adjusted until it is, Section 5.1)"),
        ("–", "Depth", depth_text(run),
         "not stated; the paper's H_ow was 90-100 % of the experiment's depth" if run.paper_test() else
         "none: the paper has no test with this run's inputs"),
        (mark(below(mass, MASS_LIMIT)), "Mass balance",
         f"largest \\|mass balance\\| / fluid mass = {fmt(mass, '.2e')}", f"< {MASS_LIMIT:.0e}"),
        ("–", "Pressure noise", f"RMS of p − p_hydrostatic = {percent(run.get('noise.pressure'))} of "
         "$\\rho g (z_{ws} - z_b)$", "none in the paper"),
        ("–", "Velocity scatter",
         f"RMS of particle u about the grid profile = {fmt(run.get('noise.velocity'), '.2f')} $u_*$",
         "none in the paper"),
    ]
    return table(("", "Check", "This run", "Paper's criterion"), rows)


def surface_text(run):
    """The time-mean surface's fall over the measuring zone against the bed slope."""
    fall, slope, bed = (run.get(f"flow.{k}") for k in ("surface_fall", "surface_slope", "bed_slope"))
    if fall is None or slope is None:
        return "n/a"
    text = (f"{'rises' if fall < 0 else 'falls'} {abs(fall) * 1e3:.1f} mm from $X_l$ to $X_r$: slope "
            f"{slope:.2g} relative to the bed")
    return text + (f", {slope / bed:.2g} times the bed slope $S_0$ = {bed:.2g}" if bed else "")


def wall_text(run):
    """The outlet wall over the window: fixed, settled when its control froze, or still moving."""
    control, start, end, change, frozen_at, settled, last, last_at = (run.get(f"outlet_wall.{k}") for k in (
        "control", "height_start", "height_end", "change", "frozen_at", "settled", "last_change", "last_change_at"))
    if control is None or end is None:
        return "n/a"
    if control == "fixed":
        return f"fixed at $H_{{ow}}$ = {end:.4f} m"
    if settled:
        return f"settled: its control froze at t = {frozen_at:.3g} s, $H_{{ow}}$ = {end:.4f} m"
    moved = (f"its last change {fmt(last, '+.1f', 1e3)} mm at t = {last_at:.3g} s" if last_at is not None and
             last_at >= 0 else "unchanged so far")
    return (f"still moving: its control had not frozen by the window's start; $H_{{ow}}$ changed by "
            f"{fmt(change, '+.1f', 1e3)} mm over the window, from {fmt(start, '.4f')} to {end:.4f} m; {moved}")


def depth_text(run):
    """The depth at X_m against the column model's normal depth and, for a paper test, the experiment's."""
    depth, column, measured = (run.get(f"flow.{k}") for k in ("depth", "column_depth", "experiment_depth"))
    if depth is None:
        return "n/a"
    text = f"$z_{{ws}} - z_b$ at $X_m$ = {depth:.4f} m"
    if column:
        text += f"; the column model's normal depth for this q: {column:.4f} m ({depth / column:.0%})"
    else:
        text += "; the column model carries this q at no depth"
    if run.paper_test() and measured:
        text += f"; the experiment's depth ({run.paper_test()}, Table 1): {measured:.4f} m ({depth / measured:.0%})"
    return text


def largest_mass_imbalance(run):
    """max |mass_balance| / fluid_mass over open_channel.csv; None without the file."""
    try:
        d = run.csv("open_channel.csv")
    except Missing:
        return None
    return float(np.nanmax(np.abs(d["mass_balance [kg/m]"]) / d["fluid_mass [kg/m]"]))


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return lines + ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]


def paper_tables(run):
    """Tables 3-5 of the paper for this run, with the paper's values for its case."""
    test = run.paper_test()
    paper = PAPER.get(test) if test else None
    rmse_keys = ("u_roughness", "dudz_roughness", "u_free", "dudz_free")
    rows3 = [[f"this run, SPH against {run.get('rmse.reference') or 'n/a'}"]
             + [fmt(run.get(f"rmse.{k}")) for k in rmse_keys]]
    rows4 = [["this run", fmt(run.get("log_law.relative_z_d"), ".2f"), fmt(run.get("log_law.r2"), ".3f"),
              fmt(run.get("log_law.z_d"), ".4f"), fmt(run.get("log_law.u_star"), ".4f"),
              fmt(run.get("log_law.points"), ",.0f")]]
    rows5 = [[f"this run, {label}"] + [fmt(run.get(f"{table}.{k}"), ".3f") for k in ("r2_lower", "r2_upper", "r2")]
             + [fmt(run.get(f"{table}.{k}"), ".3g") for k in ("alpha", "beta")]
             for table, label in (("sigmoid", "Eq. (10)"), ("sigmoid_cubic", "X + X³ in place of X"))]
    if paper:
        rmse, log_law, sigmoid = paper
        rows3.append([f"paper ({test}), SPH against the experiment"] + [f"{v:g}" for v in rmse])
        rows4.append([f"paper ({test}), experiment", f"{log_law[0]:.2f}", f"{log_law[1]:.3f}", "", "", ""])
        rows4.append([f"paper ({test}), SPH", f"{log_law[2]:.2f}", f"{log_law[3]:.3f}", "", "", ""])
        rows5.append([f"paper ({test}), SPH", f"{sigmoid[0]:.3f}", f"{sigmoid[1]:.3f}", "", "", ""])
    if paper:
        note = [f"This run has the inputs of the paper's test {test} (Table 1; {run.get('paper.tolerance')}): the "
                "paper's rows are its figures for that test.", ""]
    else:
        note = ["No paper figures for this case: its inputs (bed levels, slope, discharge, water surface) are none of "
                f"the paper's Table 1 tests ({run.get('paper.tolerance') or 'n/a'}). Only this run's figures are shown.",
                ""]
    if run.get("rmse.reference_kind") == "column_model":
        note += ["This run's RMSE is against the column model (the 1D double-averaged balance at the run's own "
                 "water surface), not against measured profiles" + ("; the paper's is against the experiment."
                                                                    if paper else "."), ""]
    return [
        "## Velocity profile against the paper", "", *note,
        "**Table 3.** RMSE of u and du/dz at $X_m$ in the roughness layer ($z_a \\le z \\le z_c$) and the free flow "
        "($z > z_c$).", "",
        *table(("", "u, roughness [m/s]", "du/dz, roughness [1/s]", "u, free flow [m/s]", "du/dz, free flow [1/s]"),
               rows3), "",
        "**Table 4.** Zero-plane displacement of the log law (Eq. 9) fitted above the crest; "
        "$\\Delta_s = z_c - z_t$.", "",
        *table(("", "$(z_d - z_t)/\\Delta_s$", "R²", "$z_d$ [m]", "$u_*$ [m/s]", "points"), rows4), "",
        "**Table 5.** R² of the sigmoid (Eq. 10) in the lower ($z_t \\le z \\le z_a$) and upper "
        "($z_a < z \\le z_c$) parts of the roughness layer, and of the sigmoid with $X + X^3$ in place of X that "
        "Section 5.3 proposes for a longer linear middle part.", "",
        *table(("", "R² lower", "R² upper", "R² all", "α", "β"), rows5), "",
    ]


def cost(run):
    """The run's cost from its summary.toml."""
    c = run.cost
    wall = c.get("wall_seconds")
    rows = [("scheme", c.get("scheme", "n/a")), ("particles", fmt(c.get("particles"), ",.0f")),
            ("threads", fmt(c.get("threads"), ",.0f")), ("steps", fmt(c.get("steps"), ",.0f")),
            ("simulated time", f"{fmt(c.get('end_time'), '.4g')} s"),
            ("wall time", f"{fmt(wall, '.1f')} s ({fmt(wall, '.2f', 1 / 3600)} h)"),
            ("particle-steps per second", f"{fmt(c.get('particle_steps_per_second'), '.3g', 1e-6)} M"),
            ("largest density variation, fluid", percent(c.get("max_density_variation"))),
            ("largest density variation, walls", percent(c.get("max_wall_density_variation")))]
    return ["## Cost", "", *table(("Cost", ""), rows), ""]


def markdown(run, figures):
    name, description = run.case["case"]["name"], run.case["case"].get("description", "")
    window = (f"averaged over t = {fmt(run.get('run.window_start'))} to {fmt(run.get('run.window_end'))} s "
              f"({fmt(run.get('run.snapshots'), ',.0f')} snapshot{'' if run.get('run.snapshots') == 1 else 's'})")
    flow = run.case["flow"]
    title = (f"# Run report: {name}, Q = {flow['discharge'] * 1e3:.4g} l/s (q = {run.unit_discharge():.4f} m²/s), "
             f"$z_{{ws}}$ = {flow['water_surface']:.4f} m")
    if run.paper_test():
        about = f"{description} This run is the paper's test {run.paper_test()} (Table 1)."
    else:
        about = (f"Not one of the paper's tests. The case file's description, written for its own inputs: "
                 f"\"{description}\"")
    lines = [title, "", about, "",
             f"Run folder `{run.path}`; scheme {run.case['numerics']['scheme']}, "
             f"l0 = {run.case['numerics']['particle_spacing'] * 1000:g} mm; profiles {window}.", "",
             "## Verdict", "", *verdict(run), "", *paper_tables(run), *cost(run), "## Figures", ""]
    for entry in figures:
        if isinstance(entry, Missing):
            lines += [f"*Not drawn: {entry}.*", ""]
        else:
            png, caption = entry
            lines += [f"![{png}]({png})", "", caption, ""]
    return "\n".join(lines)


# ---------------------------------------------------------------- figures


def save(fig, run, png):
    fig.savefig(run.out / png, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return png


def load(snapshot):
    """A snapshot's particle positions, kinds and fields u, pressure, porosity, with its time."""
    return {"x": snapshot.x, "z": snapshot.z, "u": snapshot["velocity"][:, 0], "pressure": snapshot["pressure"],
            "porosity": snapshot["porosity"], "kind": snapshot["kind"], "time": float(snapshot.attributes["time"])}


def select(snap, field, keep):
    """The particles of a snapshot where keep holds, with the field to colour them by."""
    return {"x": snap["x"][keep], "z": snap["z"][keep], "value": snap[field][keep], "time": snap["time"]}


def snapshot_list(run):
    if not (run.path / "particles.xdmf").is_file():
        raise Missing("particles.xdmf is missing")
    snaps = run.data.snapshots
    if not snaps:
        raise Missing("particles.xdmf lists no snapshot")
    return snaps


def spread(items, n):
    """Up to n items spread evenly from the first to the last."""
    return [items[i] for i in sorted(set(np.linspace(0, len(items) - 1, min(n, len(items))).round().astype(int)))]


def particle_figure(frames, label, cmap, spacing, stations, width=13.0, limits=None):
    """One equal-aspect panel per frame, particles coloured by the frame's value on a shared colour bar, the stations
    drawn as vertical lines (labelled on the top panel)."""
    x = np.concatenate([f["x"] for f in frames])
    z = np.concatenate([f["z"] for f in frames])
    values = np.concatenate([f["value"] for f in frames])
    pad = 2 * spacing
    xlim, zlim = (x.min() - pad, x.max() + pad), (z.min() - pad, z.max() + pad)
    panel = (width - 1.5) * (zlim[1] - zlim[0]) / (xlim[1] - xlim[0])
    fig, axes = plt.subplots(len(frames), 1, figsize=(width, len(frames) * (panel + 0.55) + 0.5), squeeze=False)
    axes = axes[:, 0]
    lo, hi = limits or np.nanpercentile(values, [0.5, 99.5])
    for k, (ax, f) in enumerate(zip(axes, frames)):
        sc = ax.scatter(f["x"], f["z"], c=f["value"], s=1, cmap=cmap, vmin=lo, vmax=hi, linewidths=0)
        ax.set(xlim=xlim, ylim=zlim, aspect="equal", ylabel="z [m]")
        ax.text(0.995, 0.96, f"t = {f['time']:.2f} s", transform=ax.transAxes, ha="right", va="top", fontsize=9,
                bbox={"fc": "white", "ec": "none", "alpha": 0.8})
        draw_stations(ax, stations, labelled=k == 0)
    axes[-1].set_xlabel("x [m]")
    fig.colorbar(sc, ax=axes, label=label, fraction=0.03, pad=0.01)
    size = marker_size(fig, axes[0], spacing)
    for ax in axes:
        ax.collections[0].set_sizes([size])
    return fig, axes


def draw_stations(ax, stations, labelled):
    for label, x in stations:
        ax.axvline(x, color="k", lw=0.7, ls="--")
        if labelled:
            ax.text(x, 1.02, label, transform=ax.get_xaxis_transform(), ha="center", va="bottom", fontsize=9)


def draw_levels(ax, run, names=LEVELS):
    """Dashed horizontal lines at the bed levels (z_t, z_a, z_c), labelled inside the right-hand end."""
    for label, key in names:
        z = run.level(key)
        ax.axhline(z, color="0.4", lw=0.8, ls="--")
        ax.text(0.99, z, label, transform=ax.get_yaxis_transform(), ha="right", va="bottom", fontsize=8, color="0.3")


def marker_size(fig, ax, spacing):
    """The scatter size [pt^2] of a disc 0.9 particle spacings across on an equal-aspect axis."""
    ax.apply_aspect()
    points_per_metre = ax.get_position().width * fig.get_figwidth() * 72 / np.diff(ax.get_xlim())[0]
    return max((0.9 * spacing * points_per_metre) ** 2, 0.3)


def particle_spacing(run):
    return run.case["numerics"]["particle_spacing"]


def flume_snapshots(run):
    """Figs. 5 and 6: u and p over the whole flume at up to four times."""
    chosen = [load(snapshot) for snapshot in spread(snapshot_list(run), SNAPSHOT_PANELS)]
    times = ", ".join(f"{s['time']:.2f}" for s in chosen)
    entries = []
    for field, label, cmap, paper, png in (("u", "u [m/s]", "viridis", "Fig. 5", "fig05_velocity.png"),
                                           ("pressure", "p [Pa]", "plasma", "Fig. 6", "fig06_pressure.png")):
        frames = [select(s, field, np.isin(s["kind"], (0, 2))) for s in chosen]
        fig, _ = particle_figure(frames, label, cmap, particle_spacing(run), run.stations(STATIONS))
        name = "streamwise velocity u" if field == "u" else "pressure p"
        entries.append((save(fig, run, png),
                        f"**{paper} (paper's {paper}).** Development of the flow: fluid and inflow particles coloured "
                        f"by {name} at t = {times} s. Dashed: the inflow line, the ends of the inflow transition "
                        "zone, the measuring zone and the outflow line. The colour scale spans the 0.5 to 99.5 "
                        "percentiles."))
    return entries


def porosity_snapshot(run):
    """Fig. 7: porosity of the particles at the last snapshot, the measuring zone marked."""
    snap = load(snapshot_list(run)[-1])
    frame = select(snap, "porosity", np.isin(snap["kind"], (0, 2)))
    fig, axes = particle_figure([frame], "porosity φ [-]", "cividis", particle_spacing(run),
                                run.stations(ZONE_STATIONS), limits=(np.nanmin(frame["value"]), 1.0))
    if run.get("zone.x_l") is not None and run.get("zone.x_r") is not None:
        axes[0].axvspan(run.get("zone.x_l"), run.get("zone.x_r"), color="tab:red", alpha=0.12, lw=0)
    return [(save(fig, run, "fig07_porosity.png"),
             f"**Fig. 7 (paper's Fig. 7).** Porosity of the fluid and inflow particles at t = {snap['time']:.2f} s; "
             "the measuring zone $X_l^s$ to $X_r^s$ is shaded, its mid-section $X_m^s$ dashed.")]


def zone_snapshot(run):
    """Fig. 9: the fluid particles in the measuring zone at the last snapshot, coloured by u and by p."""
    x_l, x_r = run.need("zone.x_l", "zone.x_r")
    snap = load(snapshot_list(run)[-1])
    keep = (snap["kind"] == 0) & (snap["x"] >= x_l) & (snap["x"] <= x_r)
    entries = []
    for part, field, label, cmap in (("a", "u", "u [m/s]", "viridis"), ("b", "pressure", "p [Pa]", "plasma")):
        fig, axes = particle_figure([select(snap, field, keep)], label, cmap, particle_spacing(run),
                                    run.stations(ZONE_STATIONS[1:2]), width=9.0)
        draw_levels(axes[0], run, LEVELS[::2])
        name = "streamwise velocity u" if field == "u" else "pressure p"
        entries.append((save(fig, run, f"fig09{part}_zone_{field}.png"),
                        f"**Fig. 9 ({part}) (paper's Fig. 9{part}).** Fluid particles in the measuring zone "
                        f"({x_l:.3f} to {x_r:.3f} m) at t = {snap['time']:.2f} s coloured by {name}; dashed: "
                        "the roughness trough $z_t$ and crest $z_c$ and the mid-section $X_m^s$."))
    return entries


def window(ax, run):
    """Shade the averaging window and mark the start of steady flow on a time axis."""
    start, end = run.get("run.window_start"), run.get("run.window_end")
    if start is not None and end is not None:
        ax.axvspan(start, end, color="tab:green", alpha=0.12, lw=0, label="averaging window")
    steady_from = run.get("steadiness.steady_from")
    if steady_from is not None and steady_from >= 0:
        ax.axvline(steady_from, color="tab:green", lw=0.8, ls=":", label="steady from")


def band(ax, t, values, run, limit):
    """Dotted lines ±limit about the mean over the averaging window."""
    start, end = run.get("run.window_start"), run.get("run.window_end")
    inside = np.isfinite(values) & (t >= (start if start is not None else -np.inf)) & (
        t <= (end if end is not None else np.inf))
    if inside.any():
        mean = np.mean(values[inside])
        for sign in (-1, 1):
            ax.axhline(mean * (1 + sign * limit), color="0.5", lw=0.7, ls=":")


def steadiness(run):
    """Fig. 8 (left): depth, depth-averaged velocity and discharge at X_m against time."""
    d = run.csv("analysis/series.csv")
    t = d["time [s]"]
    q = run.unit_discharge()
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    panels = (("depth_x_m [m]", "depth at $X_m$ [m]", STEADY_LIMIT), ("ubar_x_m [m/s]", "ū at $X_m$ [m/s]",
              STEADY_LIMIT), ("discharge_x_m [m^2/s]", "q at $X_m$ [m²/s]", DISCHARGE_LIMIT))
    for ax, (column, label, limit) in zip(axes, panels):
        ax.plot(t, d[column], "-o", ms=2, lw=1)
        window(ax, run)
        ax.set_ylabel(label)
        if column.startswith("discharge"):
            ax.axhline(q, color="k", lw=0.8, label="q = Q/W")
            for sign in (-1, 1):
                ax.axhline(q * (1 + sign * limit), color="0.5", lw=0.7, ls=":")
        else:
            band(ax, t, d[column], run, limit)
    axes[0].legend(fontsize=8)
    axes[2].legend(fontsize=8)
    axes[-1].set_xlabel("t [s]")
    return [(save(fig, run, "fig08a_steadiness.png"),
             "**Fig. 8 (a) (after the paper's Fig. 8a).** Steadiness at the mid-section $X_m^s$: flow depth, "
             "depth-averaged velocity ū and discharge per unit width against time. Shaded: the averaging window; "
             f"dotted: ±{STEADY_LIMIT:.0%} about the window's mean (depth, ū) and ±{DISCHARGE_LIMIT:.0%} about "
             "q = Q/W.")]


def profiles(run):
    d = run.csv("analysis/profiles.csv")
    return d, d["z [m]"]


def uniformity(run):
    """Fig. 8 (right): the time-averaged u profiles at X_l, X_m and X_r."""
    d, z = profiles(run)
    fig, ax = plt.subplots(figsize=(5, 6))
    for column, label in (("u_x_l [m/s]", "$X_l^s$"), ("u [m/s]", "$X_m^s$"), ("u_x_r [m/s]", "$X_r^s$")):
        ax.plot(d[column], z, label=label)
    draw_levels(ax, run, LEVELS[::2])
    ax.set(xlabel="u [m/s]", ylabel="z [m]", title=f"difference {percent(run.get('uniformity.difference'))}")
    ax.legend()
    return [(save(fig, run, "fig08b_uniformity.png"),
             "**Fig. 8 (b) (paper's Fig. 8b).** Uniformity: streamwise velocity at $X_l^s$, $X_m^s$ and $X_r^s$ "
             "averaged over the window; dashed, the bounds $z_t$ and $z_c$ of the roughness layer.")]


def plot_reference(ax, d, z, column, label):
    if np.isfinite(d[column]).any():
        ax.plot(d[column], z, "k.", ms=4, label=label)


def stress_balance(run, z):
    """rho g S0 (z_ws - z) for z_c < z <= z_ws: the total stress of uniform flow."""
    fluid = run.case["fluid"]
    z_ws = run.level("z_ws")
    above = z[(z > run.level("z_c")) & (z <= z_ws)]
    return above, fluid["density"] * fluid["gravity"] * fluid["bed_slope"] * (z_ws - above)


def velocity_profiles(run):
    """Figs. 12/13: u, du/dz and the shear stresses at X_m with the reference profile."""
    d, z = profiles(run)
    reference = run.get("rmse.reference") or "reference"
    fig, axes = plt.subplots(1, 3, figsize=(13, 6), sharey=True)
    axes[0].plot(d["u [m/s]"], z, label="SPH")
    plot_reference(axes[0], d, z, "u_reference [m/s]", reference)
    axes[1].plot(d["dudz [1/s]"], z, label="SPH")
    plot_reference(axes[1], d, z, "dudz_reference [1/s]", reference)
    for column, label in (("resolved_stress [Pa]", "resolved"), ("modelled_stress [Pa]", "modelled"),
                          ("total_stress [Pa]", "total")):
        axes[2].plot(d[column], z, label=label)
    axes[2].plot(*stress_balance(run, z)[::-1], "k--", lw=1, label=r"$\rho g S_0 (z_{ws} - z)$")
    for ax, label in zip(axes, ("u [m/s]", "du/dz [1/s]", "shear stress [Pa]")):
        ax.axhline(run.level("z_ws"), color="tab:blue", lw=0.6, ls=":")
        draw_levels(ax, run)
        ax.set_xlabel(label)
        ax.legend(fontsize=8)
    axes[0].set_ylabel("z [m]")
    figure = {"B1": "Fig. 12", "B2": "Fig. 13"}.get((run.paper_test() or "")[:2], "Figs. 12/13")
    return [(save(fig, run, "fig12_profiles.png"),
             f"**{figure} (paper's {figure}).** Time-averaged profiles at $X_m^s$: streamwise velocity, its "
             f"gradient and the resolved, modelled and total shear stress, with the reference ({reference}; dots) "
             f"and, above the crest, the total stress of uniform flow $\\rho g S_0 (z_{{ws}} - z)$ with $z_{{ws}}$ = "
             f"{run.level('z_ws'):.4f} m (dotted). Dashed: $z_t$, $z_a$, $z_c$.")]


def log_law(run):
    """Fig. 18: u/u_* against ln((z - z_d)/(z_c - z_d)) above the crest with the fitted Eq. (9)."""
    z_d, u_star = run.need("log_law.z_d", "log_law.u_star")
    d, z = profiles(run)
    u, z_c = d["u [m/s]"], run.level("z_c")
    finite = np.isfinite(u)
    u_c = np.interp(z_c, z[finite], u[finite])
    above = finite & (z > z_c)
    if not above.any():
        raise Missing("analysis/profiles.csv has no u above z_c")
    x = np.log((z[above] - z_d) / (z_c - z_d))
    fig, ax = plt.subplots(figsize=(6, 5))
    ax.plot(x, u[above] / u_star, "o", ms=3, label="SPH, $z > z_c$")
    line = np.linspace(0.0, x.max(), 50)
    ax.plot(line, u_c / u_star + line / KAPPA, "k-", lw=1,
            label=f"Eq. (9), κ = {KAPPA}: R² = {fmt(run.get('log_law.r2'), '.3f')}")
    ax.set(xlabel=r"$\ln((z - z_d) / (z_c - z_d))$", ylabel=r"$u / u_*$")
    ax.legend()
    return [(save(fig, run, "fig18_log_law.png"),
             f"**Fig. 18 (paper's Fig. 18).** Log law above the roughness crest: $u/u_*$ at $X_m^s$ against "
             f"$\\ln((z - z_d)/(z_c - z_d))$ with Eq. (9), $z_d$ = {z_d:.4f} m ($(z_d - z_t)/\\Delta_s$ = "
             f"{fmt(run.get('log_law.relative_z_d'), '.2f')}), $u_*$ = {u_star:.4f} m/s, $u_c$ = {u_c:.4f} m/s.")]


def sigmoid(run):
    """Figs. 23-24: u/u_* and du/dz in the roughness layer against X = (z - z_a)/Delta_s with Eq. (10)."""
    alpha, beta, u_star = run.need("sigmoid.alpha", "sigmoid.beta", "log_law.u_star")
    d, z = profiles(run)
    z_t, z_a, z_c = (run.level(k) for k in ("z_t", "z_a", "z_c"))
    delta_s = z_c - z_t
    layer = (z >= z_t) & (z <= z_c)
    x = (z[layer] - z_a) / delta_s
    curve = np.linspace(-0.5, 0.5, 101)
    e = np.exp(-beta * curve)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    axes[0].plot(x, d["u [m/s]"][layer] / u_star, "o", ms=3, label="SPH")
    axes[0].plot(curve, alpha / (1 + e), "k-", lw=1,
                 label=f"Eq. (10): R² lower {fmt(run.get('sigmoid.r2_lower'), '.3f')}, "
                       f"upper {fmt(run.get('sigmoid.r2_upper'), '.3f')}")
    axes[1].plot(x, d["dudz [1/s]"][layer], "o", ms=3, label="SPH")
    axes[1].plot(curve, u_star * alpha * beta * e / (1 + e) ** 2 / delta_s, "k-", lw=1, label="derivative of Eq. (10)")
    if run.get("sigmoid_cubic.alpha") is not None and run.get("sigmoid_cubic.beta") is not None:
        # The variant of Section 5.3: X + X^3 in place of X; its gradient carries the factor 1 + 3 X^2.
        a3, b3 = run.get("sigmoid_cubic.alpha"), run.get("sigmoid_cubic.beta")
        e3 = np.exp(-b3 * (curve + curve ** 3))
        axes[0].plot(curve, a3 / (1 + e3), "k--", lw=1,
                     label=f"X + X³: R² lower {fmt(run.get('sigmoid_cubic.r2_lower'), '.3f')}, "
                           f"upper {fmt(run.get('sigmoid_cubic.r2_upper'), '.3f')}")
        axes[1].plot(curve, u_star * a3 * b3 * (1 + 3 * curve ** 2) * e3 / (1 + e3) ** 2 / delta_s, "k--", lw=1,
                     label="derivative, X + X³")
    for ax, label in zip(axes, (r"$u / u_*$", "du/dz [1/s]")):
        ax.axvline(0.0, color="0.4", lw=0.8, ls="--")
        ax.set(xlabel=r"$X = (z - z_a) / \Delta_s$", ylabel=label)
        ax.legend(fontsize=8)
    return [(save(fig, run, "fig23_sigmoid.png"),
             f"**Figs. 23-24 (paper's Figs. 23 and 24).** Sigmoid in the roughness layer ($z_t \\le z \\le z_c$) at "
             f"$X_m^s$: $u/u_*$ (left) and du/dz (right) against $X = (z - z_a)/\\Delta_s$ with Eq. (10), "
             f"α = {alpha:.3g}, β = {beta:.3g}, $u_*$ = {u_star:.4f} m/s (the log-law fit's), and its derivative "
             r"$u_* \alpha \beta e^{-\beta X} / (1 + e^{-\beta X})^2 / \Delta_s$; dashed, the sigmoid with $X + X^3$ in place "
             r"of X (Section 5.3) where it was fitted. Vertical dashed line: X = 0 at $z_a$.")]


def bookkeeping(run):
    """The mass bookkeeping of the open boundaries and the outflow wall height against time."""
    d = run.csv("open_channel.csv")
    t = d["time [s]"]
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for column, label in (("mass_in [kg/m]", "in"), ("mass_out [kg/m]", "out"), ("mass_back [kg/m]", "back"),
                          ("fluid_mass [kg/m]", "held")):
        axes[0].plot(t, d[column], label=label)
    axes[0].set_ylabel("mass [kg/m]")
    axes[0].legend(fontsize=8)
    axes[1].semilogy(t, np.abs(d["mass_balance [kg/m]"]) / d["fluid_mass [kg/m]"])
    axes[1].axhline(MASS_LIMIT, color="tab:red", lw=0.8, ls="--", label=f"{MASS_LIMIT:.0e}")
    axes[1].set_ylabel("|mass balance| / held")
    axes[1].legend(fontsize=8)
    axes[2].plot(t, d["wall_height [m]"], label="$H_{ow}$")
    measured = run.get("flow.experiment_depth") if run.paper_test() else None
    if measured:
        axes[2].axhspan(0.9 * measured, measured, color="0.85", label="90-100 % of the experiment's depth")
    column = run.get("flow.column_depth")
    if column:
        axes[2].axhline(column, color="k", lw=0.8, ls=":", label="column model's normal depth")
    axes[2].set(xlabel="t [s]", ylabel="outflow wall height [m]")
    axes[2].legend(fontsize=8)
    return [(save(fig, run, "bookkeeping.png"),
             "**Bookkeeping (no paper figure).** Fluid mass that entered, left and came back through the open "
             "boundaries, and the mass held, per unit width; the mass balance relative to the held mass; and the "
             "height of the outflow's imaginary wall above $z_b$ with the column model's normal depth for the run's "
             "discharge and, for a paper test, the paper's range (90 to 100 % of the experiment's $z_{ws} - z_b$, "
             "Section 5.1).")]


FIGURES = (("Figs. 5 and 6 (snapshots)", flume_snapshots), ("Fig. 7 (porosity)", porosity_snapshot),
           ("Fig. 8 (a) (steadiness)", steadiness), ("Fig. 8 (b) (uniformity)", uniformity),
           ("Fig. 9 (measuring zone)", zone_snapshot), ("Figs. 12/13 (profiles)", velocity_profiles),
           ("Fig. 18 (log law)", log_law), ("Figs. 23-24 (sigmoid)", sigmoid), ("Bookkeeping", bookkeeping))


def draw(run, name, figure):
    """The (png, caption) entries of a figure, or the Missing that kept it from being drawn."""
    try:
        return figure(run)
    except Missing as missing:
        return [Missing(f"{name}: {missing}")]


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: report.py RUN_DIR")
    path = pathlib.Path(sys.argv[1])
    if not path.is_dir():
        sys.exit(f"report.py: {path} is not a folder")
    for name in REQUIRED:
        if not (path / name).is_file():
            hint = f" (run `gravelsph analyse {path}` first)" if name.startswith("analysis") else ""
            sys.exit(f"report.py: {path / name} is missing{hint}")
    run = Run(path)
    run.out.mkdir(exist_ok=True)
    entries = [entry for name, figure in FIGURES for entry in draw(run, name, figure)]
    report = run.out / "report.md"
    report.write_text(markdown(run, entries))


if __name__ == "__main__":
    main()
