#!/usr/bin/python3
"""Picture of the particles of a gouge snapshot, coloured by velocity along x
(normalised by the wall velocity) or by rotation; walls in grey.

    /usr/bin/python3 validation/lib/plot_particles.py out/shear_basic.h5 -o pic.png [--snapshot -1] [--color vx|theta|group]
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import PatchCollection
from matplotlib.patches import Circle

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gouge_h5  # noqa: E402


def draw(ax, snap, color="vx", title=None):
    x, y, r = snap["x"], snap["y"], snap["radius"]
    L = snap["period_x"]
    groups = np.array(snap["groups"])[snap["group"]]
    wall = np.array([g.endswith("wall") for g in groups])
    xw = np.mod(x, L)  # positions are unwrapped: fold into the cell for the picture
    if color == "vx":
        v = snap["vx"]
        vwall = np.max(np.abs(v[wall])) if wall.any() else np.max(np.abs(v))
        values = v / vwall if vwall > 0 else v
        cmap, vmin, vmax, label = "coolwarm", -0.2, 1.2, "vx / wall velocity"
    elif color == "theta":
        values = snap["theta"]
        lim = np.percentile(np.abs(values[~wall]), 95) if (~wall).any() else 1
        cmap, vmin, vmax, label = "PuOr", -lim, lim, "rotation [rad]"
    else:
        values = snap["group"].astype(float)
        cmap, vmin, vmax, label = "tab10", 0, 9, "group"
    patches, vals = [], []
    for xi, yi, ri, vi, wi in zip(xw, y, r, values, wall):
        for shift in (-L, 0.0, L):  # periodic images near the edges
            if 0 <= xi + shift + ri and xi + shift - ri <= L:
                patches.append(Circle((xi + shift, yi), ri))
                vals.append(np.nan if wi else vi)
    pc = PatchCollection(patches, cmap=cmap, linewidths=0)
    pc.set_array(np.ma.masked_invalid(vals))
    pc.set_clim(vmin, vmax)
    pc.cmap.set_bad("0.55")
    ax.add_collection(pc)
    ax.set_xlim(0, L)
    ax.set_ylim(y.min() - r.max(), y.max() + r.max())
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(title, fontsize=9)
    return pc, label


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("h5")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--snapshot", type=int, default=-1)
    ap.add_argument("--color", default="vx", choices=["vx", "theta", "group"])
    a = ap.parse_args()
    snap = gouge_h5.snapshot(a.h5, a.snapshot)
    fig, ax = plt.subplots(figsize=(5, 6))
    pc, label = draw(ax, snap, a.color, f"step {snap['step']}, t = {snap['time']:.4g} s")
    fig.colorbar(pc, ax=ax, label=label, shrink=0.7)
    fig.savefig(a.output, dpi=150, bbox_inches="tight")


if __name__ == "__main__":
    main()
