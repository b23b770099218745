#!/usr/bin/python3
"""A dense sheared layer of about N disks, for the benchmark.

    make_layer.py SOURCE.h5 N OUT.h5

SOURCE.h5 is a gouge output of the 2000-disk layer sheared into its steady
state (validation/bench/run.sh makes it); its last snapshot, periodic along x,
is repeated along x and cut at the period that holds about N disks. Disks
that would overlap their neighbours across the new seam by more than a tenth
of a radius are dropped, so the cut leaves a thin seam of looser packing and
no violent contact. The particles are then put in a random order (seeded), as
a packing generator leaves them: the codes get the same unsorted input, and
whether a code sorts its particles in space shows in its speed.

Writes OUT.h5 in gouge's output layout (/groups, /snapshots/0/particles), the
input of a `hdf5_snapshot` packing, and prints "n period_x wall_scale".
"""
import sys

import h5py
import numpy as np

src, n_target, out = sys.argv[1], int(float(sys.argv[2])), sys.argv[3]
with h5py.File(src, "r") as f:
    period = float(f["parameters/scene/domain"].attrs["period_x"])
    groups = [g.decode() if isinstance(g, bytes) else g for g in f["groups"][:]]
    snaps = f["snapshots"]
    last = snaps[max(snaps, key=int)]["particles"]
    P = {k: last[k][:] for k in ("x", "y", "vx", "vy", "omega", "theta", "radius", "mass", "inertia", "group",
                                 "blocked_dofs")}

gouge_id = groups.index("gouge")
n_src = len(P["x"])
n_gouge_src = int(np.sum(P["group"] == gouge_id))
# Period holding about n_target disks (walls included, in proportion).
scale = n_target / n_src
new_period = period * scale
tiles = int(np.ceil(scale)) + 1
x_wrapped = np.mod(P["x"], period)
parts = []
for t in range(tiles):
    xs = x_wrapped + t * period
    keep = xs < new_period
    parts.append({k: (xs[keep] if k == "x" else v[keep]) for k, v in P.items()})
Q = {k: np.concatenate([p[k] for p in parts]) for k in P}

# Drop the layer's disks that overlap across the seam (x near new_period vs x
# near 0). A wall's disks all stay: a wall cut open at the seam lets a small
# disk through (a source made on 2026-12-18 left the base of the 1e4 layer
# open by 230 um, wider than its smallest disk, 150 um, and LAMMPS lost the
# disk that went through it), and two disks of one wall never interact
# (gouge pairs no two kinematic disks; LAMMPS's neigh_modify exclude), so
# their overlap across the seam is inert. A layer disk that overlaps a wall
# disk across the seam goes instead.
r = Q["radius"]
wall = Q["group"] != gouge_id
near_end = np.where(Q["x"] > new_period - 3 * r.max())[0]
near_start = np.where(Q["x"] < 3 * r.max())[0]
drop = np.zeros(len(r), bool)


def hits(i):
    """The disks near the start that disk i (near the end) overlaps across the seam."""
    dx = Q["x"][near_start] + new_period - Q["x"][i]
    dy = Q["y"][near_start] - Q["y"][i]
    overlap = r[near_start] + r[i] - np.hypot(dx, dy)
    return near_start[(overlap > 0.1 * np.minimum(r[near_start], r[i])) & ~drop[near_start]]


for i in near_end[wall[near_end]]:  # the walls first: they keep their disks
    j = hits(i)
    drop[j[~wall[j]]] = True
for i in near_end[~wall[near_end]]:
    if len(hits(i)):
        drop[i] = True
Q = {k: v[~drop] for k, v in Q.items()}
wall = wall[~drop]

# Check what the cut must keep: no wall open wider than the layer's smallest
# disk anywhere along the period (a wall of the source may already overlap
# its own disks; it must not have a hole).
d_min = 2 * float(Q["radius"][~wall].min())
for gi in np.unique(Q["group"][wall]):
    on = np.where(Q["group"] == gi)[0]
    on = on[np.argsort(Q["x"][on])]
    xs, rs = Q["x"][on], Q["radius"][on]
    gap = np.diff(np.r_[xs, xs[0] + new_period]) - rs - np.roll(rs, -1)
    k = int(np.argmax(gap))
    if gap[k] >= d_min:
        sys.exit("make_layer.py: the cut leaves wall '%s' open by %.3g m at x = %.6g m, wider than the layer's smallest "
                 "disk (%.3g m)" % (groups[gi], gap[k], xs[k], d_min))

order = np.random.default_rng(12345).permutation(len(Q["x"]))
Q = {k: v[order] for k, v in Q.items()}

with h5py.File(out, "w") as g:
    g.attrs["format"] = "gouge-output"
    g.attrs["source"] = src
    g["groups"] = np.array(groups, dtype=h5py.string_dtype())
    s = g.create_group("snapshots/0")
    s.attrs["step"] = 0
    s.attrs["time"] = 0.0
    p = s.create_group("particles")
    for k, v in Q.items():
        p[k] = v
print(len(Q["x"]), repr(new_period), repr(new_period / period))
