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

# Drop disks that overlap across the seam (x near new_period vs x near 0).
r = Q["radius"]
near_end = np.where(Q["x"] > new_period - 3 * r.max())[0]
near_start = np.where(Q["x"] < 3 * r.max())[0]
drop = np.zeros(len(r), bool)
for i in near_end:
    if drop[i]:
        continue
    dx = Q["x"][near_start] + new_period - Q["x"][i]
    dy = Q["y"][near_start] - Q["y"][i]
    overlap = r[near_start] + r[i] - np.hypot(dx, dy)
    if np.any(overlap > 0.1 * np.minimum(r[near_start], r[i])):
        drop[i] = True
Q = {k: v[~drop] for k, v in Q.items()}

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
