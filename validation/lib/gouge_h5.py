"""Reading gouge HDF5 outputs, for the scripts in validation/: the
functions they call, each a thin use of the gouge Python package
(python/gouge), so that the repository has one reader.

Uses Debian's /usr/bin/python3 with python3-h5py and python3-numpy.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import gouge  # noqa: E402
from gouge import block_mean, finished, mean_se, sweep_index  # noqa: E402,F401


def series(path):
    """All /series datasets of a run as a dict of numpy arrays."""
    return gouge.open(path).series


def attrs(path):
    """The root attributes of a file (an output or a checkpoint)."""
    return gouge.file_attrs(path)


def datasets(path):
    """Every dataset of a file (an output or a checkpoint), by its path in the file."""
    return gouge.datasets(path)


def snapshot(path, index=-1):
    """Particle columns (and group names, step, time, period_x) of snapshot `index` (-1: last)."""
    return gouge.open(path).snapshot(index)


def contact_time(path, kn=None):
    """The contact response time t_c = pi sqrt(m / kn) of a run: m the mean
    gouge-grain mass of its first snapshot (after density scaling), kn the
    run's (/derived) unless given."""
    import math

    import numpy as np
    run = gouge.open(path)
    snap = run.snapshot(0)
    if kn is None:
        kn = float(run.derived["kn"])
    return math.pi * math.sqrt(float(np.mean(snap["mass"][snap.group_mask("gouge")])) / kn)
