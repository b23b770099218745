"""One-command plots of gouge runs (`gouge plot` runs this).

    python3 -m gouge.plot OUT.h5 [MORE.h5 ...] [SERIES ...] [--against shear_strain|time|step] [-o FILE.png]
        series against shear strain (or time, or step), one panel per series,
        the runs overlaid; default series: friction and volume_strain if
        present
    python3 -m gouge.plot --particles OUT.h5 [--snapshot K] [--color vx|theta|group] [-o FILE.png]
        the disks of one snapshot coloured by a column, with the
        localization sidebar: the layer's mean vx by height, over the wall
        velocity (the picture of Morgan's Figure 2)

Writes FILE.png (default: the first run's name with .png, or _particles.png).
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

from .output import open as open_run  # noqa: E402


def plot_series(paths, names, against, out):
    runs = [open_run(p) for p in paths]
    series = [r.series for r in runs]
    if not names:
        names = [n for n in ("friction", "volume_strain") if all(n in s for s in series)]
        if not names:
            names = [n for n in series[0] if n not in ("time", "step", against)][:2]
    for r, s in zip(runs, series):
        missing = [n for n in names + [against] if n not in s]
        if missing:
            sys.exit(f"gouge plot: {r.path} has no series {', '.join(missing)} (it has: {', '.join(sorted(s))})")
    units = runs[0].units()
    fig, axs = plt.subplots(len(names), 1, figsize=(7, 2.6 * len(names)), sharex=True, squeeze=False, layout="constrained")
    for ax, n in zip(axs[:, 0], names):
        for r, s in zip(runs, series):
            ax.plot(s[against], s[n], lw=0.8, label=os.path.basename(r.path))
        ax.set_ylabel(n + (f" [{units.get(n)}]" if units.get(n) else ""))
        ax.grid(alpha=0.3)
    axs[-1, 0].set_xlabel(against + (f" [{units.get(against)}]" if units.get(against) else ""))
    if len(runs) > 1:
        axs[0, 0].legend(fontsize=8)
    fig.savefig(out, dpi=130)
    plt.close(fig)
    return names


def draw_particles(ax, snap, color="vx"):
    """The disks of a snapshot, folded into the periodic cell (images drawn
    across the boundary), walls in grey; returns (collection, label)."""
    x, y, r = snap["x"], snap["y"], snap["radius"]
    L = snap["period_x"]
    names = np.array(snap["groups"])[snap["group"]]
    wall = np.array([g.endswith("wall") for g in names])
    xw = np.mod(x, L) if L > 0 else x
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
    shifts = (-L, 0.0, L) if L > 0 else (0.0,)
    for xi, yi, ri, vi, wi in zip(xw, y, r, values, wall):
        for shift in shifts:
            if L <= 0 or (0 <= xi + shift + ri and xi + shift - ri <= L):
                patches.append(Circle((xi + shift, yi), ri))
                vals.append(np.nan if wi else vi)
    pc = PatchCollection(patches, cmap=cmap, linewidths=0)
    pc.set_array(np.ma.masked_invalid(vals))
    pc.set_clim(vmin, vmax)
    pc.cmap.set_bad("0.55")
    ax.add_collection(pc)
    ax.set_xlim(0, L if L > 0 else x.max() + r.max())
    ax.set_ylim(y.min() - r.max(), y.max() + r.max())
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    return pc, label


def velocity_profile(snap, bins=20):
    """Mean vx of the layer's particles in `bins` bands of height, over the
    moving wall's velocity: (band centres, profile)."""
    names = np.array(snap["groups"])[snap["group"]]
    wall = np.array([g.endswith("wall") for g in names])
    y, vx = snap["y"][~wall], snap["vx"][~wall]
    vwall = np.max(np.abs(snap["vx"][wall])) if wall.any() else np.max(np.abs(vx))
    edges = np.linspace(y.min(), y.max(), bins + 1)
    k = np.clip(np.digitize(y, edges) - 1, 0, bins - 1)
    prof = np.array([vx[k == b].mean() if np.any(k == b) else np.nan for b in range(bins)])
    return 0.5 * (edges[1:] + edges[:-1]), prof / vwall if vwall > 0 else prof


def plot_particles(path, index, color, out):
    snap = open_run(path).snapshot(index)
    fig, (ax, side) = plt.subplots(1, 2, figsize=(6.2, 6), gridspec_kw={"width_ratios": [5, 1]}, sharey=True,
                                   layout="constrained")
    pc, label = draw_particles(ax, snap, color)
    ax.set_title(f"{os.path.basename(path)}: step {snap['step']}, t = {snap['time']:.4g} s", fontsize=9)
    yc, prof = velocity_profile(snap)
    side.plot(prof, yc, "k.-", lw=0.8, ms=3)
    side.set_xlim(-0.2, 1.2)
    side.set_xlabel("vx / wall", fontsize=8)
    side.set_title("localization", fontsize=8)
    side.tick_params(labelsize=7)
    fig.colorbar(pc, ax=ax, label=label, shrink=0.6, location="bottom")
    fig.savefig(out, dpi=150)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="gouge plot", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("items", nargs="+", help="output files (.h5), then series names")
    ap.add_argument("--against", default="shear_strain", help="the x axis series (default shear_strain)")
    ap.add_argument("-o", "--output", help="the PNG to write")
    ap.add_argument("--particles", action="store_true", help="draw the particles of one snapshot")
    ap.add_argument("--snapshot", type=int, default=-1, help="with --particles: the snapshot (default: the last)")
    ap.add_argument("--color", default="vx", choices=["vx", "theta", "group"], help="with --particles: the colour")
    a = ap.parse_args(argv)
    paths = [p for p in a.items if p.endswith(".h5") or os.path.isfile(p)]
    names = [n for n in a.items if n not in paths]
    if not paths:
        ap.error("give at least one output file (.h5)")
    for p in paths:
        if not os.path.isfile(p):
            ap.error(f"no such file: {p}")
    if a.particles:
        if len(paths) != 1 or names:
            ap.error("--particles draws one output file")
        out = a.output or os.path.splitext(paths[0])[0] + "_particles.png"
        plot_particles(paths[0], a.snapshot, a.color, out)
    else:
        out = a.output or os.path.splitext(paths[0])[0] + ".png"
        names = plot_series(paths, names, a.against, out)
    print(f"gouge plot: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
