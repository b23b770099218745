"""The benchmark layer of N disks, as both bench.py and ab.py run it: cut by
make_layer.py from the sheared 2000-disk state, and the --set options that
point validation/bench/layer.yaml at it (the packing file, the period, and
the top wall's mass, which scales with the period: 1e14 kg per 8 mm)."""
import math
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))


def source(out):
    """The layer every benchmark layer is cut from: OUT/source.h5, or, for an
    OUT without one, the one run.sh makes in out/bench/."""
    own = os.path.join(out, "source.h5")
    return own if os.path.exists(own) else os.path.abspath(os.path.join(here, "..", "..", "out", "bench", "source.h5"))


def cut(source, n, path):
    """Writes the layer to `path`; returns (disks, period in m, the --set options)."""
    r = subprocess.run(["/usr/bin/python3", os.path.join(here, "make_layer.py"), source, str(n), path],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("make_layer.py failed (%d):\n%s" % (r.returncode, r.stderr[-2000:]))
    count, period, wall_scale = r.stdout.split()
    sets = ["--set", "particles.hdf5_snapshot.file=" + path, "--set", "domain.period_x=%.17g m" % float(period),
            "--set", "engines.wall.wall_mass=%.17g kg" % (1e14 * float(wall_scale))]
    return int(count), float(period), sets


def tag(n):
    """A size's name in file names and tables: 1e4 for 10000, 1976 as itself."""
    e = int(round(math.log10(n)))
    return "1e%d" % e if 10 ** e == n else str(n)
