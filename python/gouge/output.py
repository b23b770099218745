"""A gouge run's HDF5 output (docs/output.md): series, snapshots, parameters,
derived numbers, the scene text. Everything is read lazily and the file is
open only while reading, so a run still being written can be read between
its flushes."""
import builtins
import os

import h5py
import numpy as np


def _text(v):
    return v.decode() if isinstance(v, bytes) else v


def _attrs(obj):
    return {k: (_text(v) if isinstance(v, (bytes, str)) else (v.item() if hasattr(v, "item") and np.ndim(v) == 0 else v))
            for k, v in obj.attrs.items()}


class Snapshot(dict):
    """One snapshot: particle columns in uid order (x, y, radius, vx, ...),
    plus `step`, `time`, `groups` (names by group index), `period_x`,
    `period_y`, and `contacts` (its contact columns, particles named by uid;
    empty if the run wrote none). Helpers: group_mask(name)."""

    def group_mask(self, name):
        """True for the particles of group `name`."""
        if name not in self["groups"]:
            raise KeyError(f"no group '{name}' (groups: {', '.join(self['groups'])})")
        return self["group"] == self["groups"].index(name)


class Run:
    """A gouge output file. `gouge.open(path)` makes one."""

    def __init__(self, path):
        self.path = os.fspath(path)
        with h5py.File(self.path, "r") as f:
            if "series" not in f:
                raise ValueError(f"{self.path} is not a gouge output (no /series)")

    def _file(self):
        return h5py.File(self.path, "r")

    @property
    def attrs(self):
        """The file's attributes (status, code version, wall_seconds, ...)."""
        with self._file() as f:
            return _attrs(f)

    @property
    def status(self):
        return str(self.attrs.get("status", ""))

    @property
    def series(self):
        """Every series as {name: numpy array}, one value per sample."""
        with self._file() as f:
            return {k: f["series"][k][:] for k in f["series"]}

    def units(self):
        """{series name: unit}."""
        with self._file() as f:
            return {k: _text(f["series"][k].attrs.get("unit", "")) for k in f["series"]}

    def frame(self):
        """The series as a pandas DataFrame (needs pandas)."""
        import pandas as pd
        return pd.DataFrame(self.series)

    @property
    def parameters(self):
        """Every parameter in SI as nested dicts: parameters["engines"]["newton"]["damping"]."""
        def walk(g):
            d = _attrs(g)
            for k, v in g.items():
                if isinstance(v, h5py.Group):
                    d[k] = walk(v)
            return d
        with self._file() as f:
            return walk(f["parameters"]) if "parameters" in f else {}

    @property
    def derived(self):
        """The derived numbers the run printed (dt, dt/dt_crit, κ, I, ...)."""
        with self._file() as f:
            return _attrs(f["derived"]) if "derived" in f else {}

    @property
    def scene_text(self):
        """The text of the top-level scene file."""
        return str(self.attrs.get("scene_text", ""))

    @property
    def scene_resolved(self):
        """The merged scene after includes, `set:` blocks and --set, as YAML."""
        return str(self.attrs.get("scene_resolved", ""))

    @property
    def snapshot_count(self):
        with self._file() as f:
            return len(f["snapshots"]) if "snapshots" in f else 0

    def snapshot(self, index=-1):
        """Snapshot `index` (negative: from the end) as a Snapshot."""
        with self._file() as f:
            if "snapshots" not in f or len(f["snapshots"]) == 0:
                raise IndexError(f"{self.path} has no snapshots")
            names = sorted(f["snapshots"], key=int)
            g = f["snapshots"][names[index]]
            s = Snapshot({k: g["particles"][k][:] for k in g["particles"]})
            s["index"] = int(names[index])
            s["step"] = int(g.attrs["step"])
            s["time"] = float(g.attrs["time"])
            s["groups"] = [_text(n) for n in f["groups"][:]]
            dom = f["parameters/scene/domain"].attrs
            s["period_x"] = float(dom.get("period_x", 0.0))
            s["period_y"] = float(dom.get("period_y", 0.0))
            s["contacts"] = {k: g["contacts"][k][:] for k in g["contacts"]} if "contacts" in g else {}
            return s

    def snapshots(self):
        """Every snapshot, in order (read one at a time)."""
        for i in range(self.snapshot_count):
            yield self.snapshot(i)

    def datasets(self):
        """Every dataset by its path in the file (for bit-for-bit comparisons)."""
        return datasets(self.path)

    def __repr__(self):
        return f"gouge.Run({self.path!r}, status={self.status!r})"


def open(path):  # noqa: A001  (gouge.open, as h5py.File or builtins.open)
    """The run written to `path` (a gouge HDF5 output)."""
    if not builtins.isinstance(path, (str, bytes, os.PathLike)):
        raise TypeError("gouge.open takes a path")
    return Run(path)


def datasets(path):
    """Every dataset of any HDF5 file (an output, a checkpoint) by its path
    in the file, for bit-for-bit comparisons."""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                out[name] = obj[()]
        f.visititems(visit)
    return out


def file_attrs(path):
    """The root attributes of any HDF5 file (an output, a checkpoint)."""
    with h5py.File(path, "r") as f:
        return _attrs(f)
