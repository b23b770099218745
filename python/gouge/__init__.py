"""gouge: read a gouge run's HDF5 output in Python.

    import gouge
    run = gouge.open("out/shear_basic.h5")
    run.series["friction"], run.series["shear_strain"]   # numpy arrays
    run.snapshot(-1)["x"]                                  # the last snapshot's particles, uid order

Pure Python over h5py and numpy (pandas optional: run.frame()). Plots:
`python3 -m gouge.plot OUT.h5 friction` or `gouge plot ...`.
"""
from .output import Run, Snapshot, datasets, file_attrs, open  # noqa: F401  (gouge.open shadows the builtin inside the package only)
from .stats import block_mean, mean_se  # noqa: F401
from .sweep import finished, sweep_index  # noqa: F401

__all__ = ["open", "Run", "Snapshot", "datasets", "file_attrs", "block_mean", "mean_se", "sweep_index", "finished"]
