"""The CSV tables of a run folder: diagnostics.csv, probes.csv, the case's own series and analysis/*.csv.

Each is a header line of column names with their units in brackets ("time [s]"), after optional comment lines
starting with '#', then rows of numbers; an empty cell or "nan" is a missing value.
"""
import collections.abc
import pathlib

import pandas as pd

from .errors import MissingFileError


def read_csv(path):
    """A gravelsph CSV table as a DataFrame with the file's column names; numbers parsed exactly as written."""
    path = pathlib.Path(path)
    if not path.is_file():
        raise MissingFileError(f"{path}: no such file")
    return pd.read_csv(path, comment="#", float_precision="round_trip")


class Series(collections.abc.Mapping):
    """The tables of a run by name, the path below the run folder without ".csv" ("diagnostics",
    "analysis/profiles"), each read on first use."""

    def __init__(self, folder):
        self._folder = pathlib.Path(folder)
        self._tables = {}

    def _files(self):
        files = sorted(self._folder.glob("*.csv")) + sorted(self._folder.glob("analysis/*.csv"))
        return {p.relative_to(self._folder).with_suffix("").as_posix(): p for p in files}

    def __getitem__(self, name):
        if name not in self._tables:
            files = self._files()
            if name not in files:
                raise KeyError(f"{self._folder}: no {name}.csv; the run has {', '.join(files) or 'no CSV table'}")
            self._tables[name] = read_csv(files[name])
        return self._tables[name]

    def __iter__(self):
        return iter(self._files())

    def __len__(self):
        return len(self._files())

    def __contains__(self, name):
        return name in self._files()
