#!/usr/bin/python3
"""Least-squares calibration of one closure parameter per bed against the flume's depths.

For each bed (B1: cases b1_q90, b1_q120, b1_q150, b1_q180; B2: b2_q90, b2_q150, b2_q220, b2_q250) and each
parameter KEY given, finds the value p that minimises sum_i (d_i(p) - D_i)^2, where d_i(p) is the column model's
normal depth for case i's discharge q = Q/B_w (`gravelsph column CASE --set KEY=p --discharge q`) and D_i the case's
depth z_ws - z_b (Table 1). The search: a scan of p over a factor of 32 either side of the bed file's value (within
p > 0), then a golden-section search in log p about the best point. Prints a Markdown table: the fitted value, the
RMS and largest depth error, and per case the value that carries the case's discharge at its own depth
(`gravelsph column CASE --fit KEY`).

usage: calibrate_beds.py GRAVELSPH KEY [KEY ...]
"""
import math
import pathlib
import re
import subprocess
import sys
import tomllib

ROOT = pathlib.Path(__file__).resolve().parent.parent
BEDS = {"B1": ("b1_q90", "b1_q120", "b1_q150", "b1_q180"), "B2": ("b2_q90", "b2_q150", "b2_q220", "b2_q250")}
SURFACE = re.compile(r"z_b = (-?[0-9.]+) m, z_ws = (-?[0-9.]+) m")


def case_file(case):
    return tomllib.loads((ROOT / "cases" / f"{case}.toml").read_text())


def toml_value(case, key):
    """The value of KEY in the case file or, where it gives none, in the bed file it includes."""
    data = case_file(case)
    bed = tomllib.loads((ROOT / "cases" / data["include"]).read_text()) if "include" in data else {}
    section, name = key.split(".")
    for source in (data, bed):
        if name in source.get(section, {}):
            return float(source[section][name])
    # The schema's default, from the parameter reference it generates (`gravelsph params`).
    for line in (ROOT / "docs" / "parameters.md").read_text().splitlines():
        cells = [c.strip().strip("`") for c in line.split("|")]
        if len(cells) > 3 and cells[1] == key:
            return float(cells[3])
    raise SystemExit(f"calibrate_beds.py: {case} gives no {key} and it has no default")


def case_flow(case):
    """The case's q = Q / B_w [m^2/s] and z_ws [m]."""
    data = case_file(case)
    return data["flow"]["discharge"] / data["flow"].get("flume_width", 0.9), data["flow"]["water_surface"]


def column_depth(program, case, key, value, q):
    """The column model's normal depth for q with KEY = value; None where it carries q at no depth."""
    out = subprocess.run([program, "column", str(ROOT / "cases" / f"{case}.toml"), "--set", f"{key}={value!r}",
                          "--discharge", repr(q), "--out", "/dev/null"], capture_output=True, text=True)
    match = SURFACE.search(out.stderr)
    if out.returncode != 0 or not match:
        return None
    z_b, z_ws = map(float, match.groups())
    return z_ws - z_b


def fitted_value(program, case, key):
    """The value of KEY that carries the case's discharge at its own depth; None when none does."""
    out = subprocess.run([program, "column", str(ROOT / "cases" / f"{case}.toml"), "--fit", key],
                         capture_output=True, text=True)
    return float(out.stdout.split("=")[1]) if out.returncode == 0 else None


def misfit(program, cases, key, value):
    """The depth errors d_i - D_i over the bed's cases; None if one has no depth."""
    errors = []
    for case in cases:
        q, z_ws = case_flow(case)
        depth = column_depth(program, case, key, value, q)
        if depth is None:
            return None
        z_b = toml_value(case, "bed.trough") - toml_value(case, "bed.porous_thickness")
        errors.append(depth - (z_ws - z_b))
    return errors


def least_squares(program, cases, key):
    start = toml_value(cases[0], key)
    cost = {}

    def sse(log_p):
        if log_p not in cost:
            e = misfit(program, cases, key, math.exp(log_p))
            cost[log_p] = math.inf if e is None else sum(x * x for x in e)
        return cost[log_p]

    grid = [math.log(start) + k * math.log(2.0) for k in range(-5, 6)]
    best = min(range(len(grid)), key=lambda k: sse(grid[k]))
    lo, hi = grid[max(best - 1, 0)], grid[min(best + 1, len(grid) - 1)]
    ratio = (math.sqrt(5) - 1) / 2
    a, b = hi - ratio * (hi - lo), lo + ratio * (hi - lo)
    while hi - lo > 1e-4:
        if sse(a) < sse(b):
            hi, b = b, a
            a = hi - ratio * (hi - lo)
        else:
            lo, a = a, b
            b = lo + ratio * (hi - lo)
    value = math.exp(0.5 * (lo + hi))
    return value, misfit(program, cases, key, value)


def rms(errors):
    return math.sqrt(sum(e * e for e in errors) / len(errors)) if errors else math.nan


def largest(errors):
    return max(abs(e) for e in errors) if errors else math.nan


def main():
    if len(sys.argv) < 3:
        sys.exit("usage: calibrate_beds.py GRAVELSPH KEY [KEY ...]")
    program, keys = sys.argv[1], sys.argv[2:]
    print("| bed | parameter | the bed's value | its RMS depth error [mm] | least-squares value | RMS depth error [mm] | "
          "largest [mm] | per case (--fit) |")
    print("|---|---|---|---|---|---|---|---|")
    for bed, cases in BEDS.items():
        for key in keys:
            value, errors = least_squares(program, cases, key)
            fits = {c: fitted_value(program, c, key) for c in cases}
            per_case = ", ".join(f"{c}: {'none' if v is None else f'{v:.4g}'}" for c, v in fits.items())
            start = toml_value(cases[0], key)
            print(f"| {bed} | `{key}` | {start:.4g} | {rms(misfit(program, cases, key, start)) * 1e3:.2f} | "
                  f"{value:.4g} | {rms(errors) * 1e3:.2f} | {largest(errors) * 1e3:.2f} | {per_case} |")


if __name__ == "__main__":
    main()
