"""Reading gouge HDF5 outputs: series, snapshots and block-averaged means.

Uses Debian's /usr/bin/python3 with python3-h5py and python3-numpy.
"""
import h5py
import numpy as np


def series(path):
    """All /series datasets of a run as a dict of numpy arrays."""
    with h5py.File(path, "r") as f:
        return {k: f["series"][k][:] for k in f["series"]}


def attrs(path):
    with h5py.File(path, "r") as f:
        return {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}


def datasets(path):
    """Every dataset of a file, by its path in the file (for bit-for-bit comparisons)."""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                out[name] = obj[()]
        f.visititems(visit)
    return out


def snapshot(path, index=-1):
    """Particle columns (and group names) of snapshot `index` (-1: last)."""
    with h5py.File(path, "r") as f:
        names = sorted(f["snapshots"], key=int)
        g = f["snapshots"][names[index]]
        out = {k: g["particles"][k][:] for k in g["particles"]}
        out["step"] = int(g.attrs["step"])
        out["time"] = float(g.attrs["time"])
        out["groups"] = [n.decode() if isinstance(n, bytes) else n for n in f["groups"][:]]
        out["period_x"] = float(f["parameters/scene/domain"].attrs["period_x"])
        return out


def block_mean(x, blocks=10):
    """Mean and standard error from `blocks` contiguous block means.

    Samples of a sheared layer are strongly correlated (and stick-slip makes
    them more so): the standard error of the raw samples is far too small.
    Blocks must be longer than the correlation (slip-event) spacing; with
    10 blocks over 80 % strain each spans 8 % strain here.
    """
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    n = len(x) // blocks
    if n < 2:
        return float(np.mean(x)), float("nan")
    m = x[: n * blocks].reshape(blocks, n).mean(axis=1)
    return float(m.mean()), float(m.std(ddof=1) / np.sqrt(blocks))


def finished(path):
    """Whether the sweep case that writes `path` (<case>.h5) has finished:
    its status file <case>.status says so. A running case's file is locked
    by the writer and its series incomplete."""
    import json
    import os
    status = os.path.splitext(path)[0] + ".status"
    if not os.path.exists(path) or not os.path.exists(status):
        return False
    with open(status) as f:
        return json.load(f).get("state") == "finished"


def mean_se(values):
    """Mean and standard error of the finite values (over packings, say);
    the SE is NaN with fewer than two."""
    v = np.array([x for x in values if x is not None and np.isfinite(x)], dtype=float)
    if len(v) < 2:
        return (float(v[0]) if len(v) else float("nan")), float("nan")
    return float(v.mean()), float(v.std(ddof=1) / np.sqrt(len(v)))


def contact_time(path, kn=None):
    """The contact response time t_c = pi sqrt(m / kn) of a run: m the mean
    gouge-grain mass of its first snapshot (after density scaling), kn the
    run's (/derived) unless given."""
    import math
    snap = snapshot(path, 0)
    gouge = np.array([snap["groups"][g] == "gouge" for g in snap["group"]])
    if kn is None:
        with h5py.File(path, "r") as f:
            kn = float(f["derived"].attrs["kn"])
    return math.pi * math.sqrt(float(np.mean(snap["mass"][gouge])) / kn)


def sweep_index(study):
    """A sweep's index.csv as {case: row} and the parameter columns (the
    key.path ones)."""
    import csv
    import os
    with open(os.path.join(study, "index.csv")) as f:
        index = {r["case"]: r for r in csv.DictReader(f)}
    return index, [k for k in next(iter(index.values())) if "." in k]
