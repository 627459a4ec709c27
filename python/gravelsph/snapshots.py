"""The particle snapshots of a run: the HDF5 files listed, with their times, in particles.xdmf.

Each file holds /position (N x 3, rows x, 0, z: the flow is in the x-z plane), one dataset per particle field
(scalars of N values, vectors of N x 3 like position, integer fields such as kind, and the persistent particle
id), each with a "unit" attribute, the resolved case as the text dataset /case, and root attributes time,
time_unit, step, gravelsph_version, gravelsph_commit and kind_legend. Files of older versions lack some of these.
"""
import collections.abc
import pathlib
import tomllib
import xml.etree.ElementTree as ET

import h5py
import numpy as np

from .errors import MissingFileError


def _text(value):
    """An HDF5 string (bytes in fixed-length storage) as str; other values unchanged."""
    if isinstance(value, (bytes, np.bytes_)):
        return value.decode()
    if isinstance(value, np.generic):
        return value.item()
    return value


class Snapshot:
    """One snapshot file. Its fields are read when first used and then kept."""

    def __init__(self, path, time):
        self.path = pathlib.Path(path)
        self.time = time  # s, as the index lists it
        self._meta = None
        self._arrays = {}

    def __repr__(self):
        return f"Snapshot({str(self.path)!r}, time={self.time!r})"

    def _file(self):
        if not self.path.is_file():
            raise MissingFileError(f"{self.path}: the snapshot that the index lists is missing")
        return h5py.File(self.path, "r")

    def _read_meta(self):
        if self._meta is None:
            with self._file() as f:
                units = {name: _text(f[name].attrs.get("unit", "")) for name in f if name != "case"}
                attributes = {name: _text(value) for name, value in f.attrs.items()}
                case_text = _text(f["case"][()]) if "case" in f else None
            self._meta = units, attributes, case_text
        return self._meta

    @property
    def fields(self):
        """The names of the particle arrays: position, the fields and id."""
        return tuple(self._read_meta()[0])

    @property
    def units(self):
        """The unit of each particle array by name ("" for kind and id)."""
        return dict(self._read_meta()[0])

    @property
    def attributes(self):
        """The file's root attributes: time, time_unit, step, gravelsph_version, ..."""
        return dict(self._read_meta()[1])

    @property
    def step(self):
        return int(self.attributes["step"])

    @property
    def time_unit(self):
        return self.attributes.get("time_unit", "s")

    @property
    def case_text(self):
        """The case the run ran with, as TOML text."""
        return self._read_meta()[2]

    @property
    def case(self):
        """The case the run ran with, as a dict."""
        return tomllib.loads(self.case_text)

    def __contains__(self, name):
        return name in self._read_meta()[0]

    def __getitem__(self, name):
        """The array of a field by name: N values, or N x 3 for position and the vectors."""
        if name not in self._arrays:
            if name not in self:
                raise KeyError(f"{self.path}: no field {name!r}; it has {', '.join(self.fields)}")
            with self._file() as f:
                self._arrays[name] = f[name][()]
        return self._arrays[name]

    @property
    def x(self):
        """The streamwise coordinate of each particle [m]."""
        return self["position"][:, 0]

    @property
    def z(self):
        """The vertical coordinate of each particle [m]."""
        return self["position"][:, 2]

    def __len__(self):
        """The number of particles."""
        return len(self["position"]) if "position" in self else 0


class Snapshots(collections.abc.Sequence):
    """The snapshots of a run in the order of its index, particles.xdmf."""

    def __init__(self, index):
        self.index = pathlib.Path(index)
        if not self.index.is_file():
            raise MissingFileError(f"{self.index}: no snapshot index (the run wrote no snapshot)")
        try:
            root = ET.parse(self.index).getroot()
        except ET.ParseError as e:
            raise ValueError(f"{self.index}: not an XDMF index: {e}") from None
        # Each snapshot is a grid of the temporal collection, named after its file, that starts with its time.
        self._items = []
        for grid in root.iterfind("Domain/Grid/Grid"):
            time = grid.find("Time")
            if time is None or not grid.get("Name"):
                continue
            self._items.append(Snapshot(self.index.parent / (grid.get("Name") + ".h5"), float(time.get("Value"))))

    def __getitem__(self, k):
        return self._items[k]

    def __len__(self):
        return len(self._items)

    @property
    def times(self):
        """The time of each snapshot [s]."""
        return np.array([s.time for s in self._items])

    def nearest(self, time):
        """The snapshot nearest a time [s]."""
        if not self._items:
            raise IndexError(f"{self.index}: lists no snapshot")
        return self._items[int(np.argmin(np.abs(self.times - time)))]
