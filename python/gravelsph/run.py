"""A run folder as `gravelsph run` writes it (docs/output.md)."""
import pathlib
import tomllib

from .errors import MissingFileError, NotARunError
from .series import Series
from .snapshots import Snapshots


def read_toml(path):
    """A TOML file as a dict; raises MissingFileError without it, ValueError naming it when it is not TOML."""
    path = pathlib.Path(path)
    if not path.is_file():
        raise MissingFileError(f"{path}: no such file")
    try:
        with path.open("rb") as f:
            return tomllib.load(f)
    except tomllib.TOMLDecodeError as e:
        raise ValueError(f"{path}: {e}") from None


class Run:
    """A run folder: its case, summaries, series and snapshots. The series and snapshots are read when first used.

    case      resolved.toml: every parameter of the run, defaults included (dict)
    summary   summary.toml: what the run measured about itself (dict); None while it runs or after a kill
    analysis  analysis/summary.toml: what `gravelsph analyse` found (dict); None before the analysis
    series    the CSV tables by name: "diagnostics", "probes", "open_channel", "front", "standing_wave",
              "analysis/profiles", "analysis/series", whichever the run has (pandas DataFrames)
    snapshots the snapshots in time order (a sequence of Snapshot)
    """

    def __init__(self, path):
        self.path = pathlib.Path(path)
        if not self.path.exists():
            raise NotARunError(f"{self.path}: no such folder")
        if not self.path.is_dir():
            raise NotARunError(f"{self.path}: not a folder (a run folder is what `gravelsph run` writes)")
        if not (self.path / "resolved.toml").is_file():
            raise NotARunError(f"{self.path}: not a gravelsph run folder: it has no resolved.toml (a run folder "
                               "holds case.toml, resolved.toml, log.txt, diagnostics.csv and particles.xdmf)")
        self.case = read_toml(self.path / "resolved.toml")
        self.summary = self._optional_toml("summary.toml")
        self.analysis = self._optional_toml("analysis/summary.toml")
        self.series = Series(self.path)
        self._snapshots = None

    def __repr__(self):
        return f"Run({str(self.path)!r})"

    def _optional_toml(self, name):
        path = self.path / name
        return read_toml(path) if path.is_file() else None

    @property
    def snapshots(self):
        if self._snapshots is None:
            self._snapshots = Snapshots(self.path / "particles.xdmf")
        return self._snapshots

    @property
    def name(self):
        return self.case["case"]["name"]


def load_run(path):
    """The run folder at path; raises NotARunError for a path that is not one."""
    return Run(path)
