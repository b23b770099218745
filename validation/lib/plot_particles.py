#!/usr/bin/python3
"""Picture of the particles of a gouge snapshot, coloured by velocity along x
(normalised by the wall velocity) or by rotation; walls in grey. The
drawing is the gouge Python package's (python/gouge/plot.py), which
`gouge plot --particles` also uses; this keeps the scripts' old name.

    /usr/bin/python3 validation/lib/plot_particles.py out/shear_basic.h5 -o pic.png [--snapshot -1] [--color vx|theta|group]
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from gouge.plot import draw_particles  # noqa: E402


def draw(ax, snap, color="vx", title=None):
    pc, label = draw_particles(ax, snap, color)
    if title:
        ax.set_title(title, fontsize=9)
    return pc, label


if __name__ == "__main__":
    from gouge.plot import main
    sys.exit(main(["--particles"] + sys.argv[1:]))
