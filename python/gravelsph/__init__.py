"""Reading gravelsph run folders into Python.

    import gravelsph
    run = gravelsph.load_run("runs/b1_q90")
    run.case["numerics"]["particle_spacing"]     # resolved.toml, every parameter of the run
    run.summary["wall_seconds"]                  # summary.toml (None while the run has not ended)
    run.analysis["flow"]["depth"]                # analysis/summary.toml (None before `gravelsph analyse`)
    d = run.series["diagnostics"]                # diagnostics.csv as a pandas DataFrame, "time [s]", ...
    run.series["analysis/profiles"]              # analysis/profiles.csv
    snap = run.snapshots[-1]                     # the last snapshot, read when its fields are used
    snap["pressure"], snap.units["pressure"]     # a numpy array and its unit, "Pa"

docs/output.md describes every file of a run folder, its columns and the keys of the summaries.
"""
from .errors import MissingFileError, NotARunError
from .run import Run, load_run
from .series import read_csv
from .snapshots import Snapshot, Snapshots

__all__ = ["MissingFileError", "NotARunError", "Run", "Snapshot", "Snapshots", "load_run", "read_csv"]
