#!/usr/bin/python3
"""Step-by-step parity of a gouge run (a snapshot every step) and the YADE
run of the same scene (yade_scene.py --per-step): the largest relative
difference per step of positions, velocities and spins, and the horizon (the
first step where it exceeds the tolerance).

    compare_parity.py GOUGE.h5 YADE.h5 [--tol 1e-9]
Prints one JSON line.
"""
import json
import sys

import h5py
import numpy as np

gpath, ypath = sys.argv[1], sys.argv[2]
tol = float(sys.argv[sys.argv.index("--tol") + 1]) if "--tol" in sys.argv else 1e-9
def load(path):
    """Per-step states: a gouge output (a snapshot every step) or a YADE per_step record."""
    with h5py.File(path, "r") as f:
        if "per_step" in f:
            d = {k: f["per_step"][k][:] for k in ["x", "y", "vx", "vy", "omega"]}
        else:
            names = sorted(f["snapshots"], key=int)
            d = {k: np.array([f["snapshots"][n]["particles"][k][:] for n in names])
                 for k in ["x", "y", "vx", "vy", "omega", "radius"]}
        return d, float(f.attrs["wall_seconds"])


G, gw = load(gpath)
if "radius" not in G:  # two YADE runs: take the radii from the gouge export named by --radii
    with h5py.File(sys.argv[sys.argv.index("--radii") + 1], "r") as f:
        G["radius"] = np.array([f["snapshots/0/particles/radius"][:]])
Y, yw = load(ypath)
# Same length or no comparison: comparing up to the shorter record would
# pass a run that stopped early.
if len(G["x"]) != len(Y["x"]):
    sys.exit(f"compare_parity: {gpath} holds {len(G['x'])} states and {ypath} {len(Y['x'])}: "
             "the two records must cover the same steps")
steps = len(G["x"])
r = G["radius"][0]
worst = np.zeros(steps)
for k in ["x", "y", "vx", "vy", "omega"]:
    a, b = G[k][:steps], Y[k][:steps]
    if k in ("x", "y"):
        # positions: relative to the particle size (a coordinate of 0 has no relative scale)
        scale = np.broadcast_to(r, a.shape)
    else:
        # velocities and spins: relative to the largest of that quantity over the whole run
        scale = max(float(np.max(np.abs(a))), 1e-300)
    worst = np.maximum(worst, np.max(np.abs(a - b) / scale, axis=1))
over = np.nonzero(worst > tol)[0]
print(json.dumps({"scene": gpath, "steps": int(steps - 1), "max_rel_diff": float(worst.max()),
                  "horizon": int(over[0]) if len(over) else None, "tolerance": tol,
                  "gouge_seconds": gw, "yade_seconds": yw}))
