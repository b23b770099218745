#!/usr/bin/python3
"""Step-by-step parity of a gouge run (a snapshot every step) and the YADE
run of the same scene (yade_scene.py --per-step): per step, the largest
relative difference of
  - the state: positions, velocities and spins;
  - the forces: each particle's force (x, y) and torque;
  - the contacts: the set of real contacts (pairs of uids), and each one's
    normal and shear force magnitudes (when both records hold contacts);
and the horizon, the first step where any of them exceeds the tolerance (a
contact present in one code only counts as an infinite difference).

    compare_parity.py GOUGE.h5 YADE.h5 [--tol 1e-9] [--radii EXPORT.h5]
Prints one JSON line. Two YADE records (the round-off horizon) need the radii
of the gouge export named by --radii.
"""
import json
import sys

import h5py
import numpy as np

STATE = ["x", "y", "vx", "vy", "omega"]
FORCES = ["fx", "fy", "torque"]

gpath, ypath = sys.argv[1], sys.argv[2]
tol = float(sys.argv[sys.argv.index("--tol") + 1]) if "--tol" in sys.argv else 1e-9


def load(path):
    """Per-step particle arrays and per-step contact dicts {(uid1, uid2): (fn, fs)}
    (None when the record has no contacts) of a gouge output or a YADE per_step record."""
    with h5py.File(path, "r") as f:
        if "per_step" in f:
            g = f["per_step"]
            d = {k: g[k][:] for k in STATE + FORCES if k in g}
            contacts = None
            if "contacts" in g:
                c = {k: g["contacts"][k][:] for k in g["contacts"]}
                ends = list(c["start"][1:]) + [len(c["id1"])]
                contacts = [{(int(c["id1"][j]), int(c["id2"][j])): (c["fn"][j], c["fs"][j]) for j in range(a, b)}
                            for a, b in zip(c["start"], ends)]
        else:
            names = sorted(f["snapshots"], key=int)
            snaps = [f["snapshots"][n] for n in names]
            d = {k: np.array([s["particles"][k][:] for s in snaps]) for k in STATE + FORCES + ["radius"]
                 if k in snaps[0]["particles"]}
            contacts = None
            if "contacts" in snaps[0]:
                contacts = []
                for s in snaps:
                    c = {k: s["contacts"][k][:] for k in ("id1", "id2", "real", "fn", "fs_x", "fs_y")}
                    keep = c["real"] > 0
                    a, b = np.minimum(c["id1"], c["id2"])[keep], np.maximum(c["id1"], c["id2"])[keep]
                    fn, fs = np.abs(c["fn"][keep]), np.hypot(c["fs_x"], c["fs_y"])[keep]
                    contacts.append({(int(i), int(j)): (x, y) for i, j, x, y in zip(a, b, fn, fs)})
        return d, contacts, float(f.attrs["wall_seconds"])


G, Gc, gw = load(gpath)
with h5py.File(gpath if "radius" in G else sys.argv[sys.argv.index("--radii") + 1], "r") as f:
    # Two YADE runs: the radii from the gouge export named by --radii.
    G["radius"] = np.array([f["snapshots/0/particles/radius"][:]])
    fixed = (f["snapshots/0/particles/blocked_dofs"][:] & 3) == 3
Y, Yc, yw = load(ypath)
# Pairs of two particles blocked in x and y (a fixed floor, a wall's own
# disks) exert forces on nothing that moves: gouge does not make them, YADE
# does (two floor disks side by side touch to round-off).
for rec in (Gc, Yc):
    for t, c in enumerate(rec or []):
        rec[t] = {k: v for k, v in c.items() if not (fixed[k[0]] and fixed[k[1]])}
# Same length or no comparison: comparing up to the shorter record would
# pass a run that stopped early.
if len(G["x"]) != len(Y["x"]):
    sys.exit(f"compare_parity: {gpath} holds {len(G['x'])} states and {ypath} {len(Y['x'])}: "
             "the two records must cover the same steps")
steps = len(G["x"])
r = G["radius"][0]


def worst_of(keys):
    """Per step, the largest relative difference over `keys` (both records
    must hold them). Positions are relative to the particle size (a coordinate
    of 0 has no relative scale), everything else to the largest magnitude of
    that quantity over the whole run."""
    w = np.zeros(steps)
    for k in keys:
        a, b = G[k], Y[k]
        scale = np.broadcast_to(r, a.shape) if k in ("x", "y") else max(float(np.max(np.abs(a))), 1e-300)
        w = np.maximum(w, np.max(np.abs(a - b) / scale, axis=1))
    return w


parts = {"state": worst_of(STATE)}
missing = [k for k in FORCES if k not in G or k not in Y]
if not missing:
    parts["forces"] = worst_of(FORCES)
if Gc is not None and Yc is not None:
    # Both forces relative to the largest normal force of the run: a shear
    # force is at most µ fn, and in a head-on collision it is round-off.
    fn_scale = max([max((v[0] for v in s.values()), default=0.0) for s in Gc] + [1e-300])
    fs_scale = fn_scale
    w = np.zeros(steps)
    for t in range(steps):
        if Gc[t].keys() != Yc[t].keys():
            w[t] = np.inf
            continue
        for key, (fn, fs) in Gc[t].items():
            yn, ys = Yc[t][key]
            w[t] = max(w[t], abs(fn - yn) / fn_scale, abs(fs - ys) / fs_scale)
    parts["contacts"] = w
worst = np.max(np.array(list(parts.values())), axis=0)


def horizon(w):
    o = np.nonzero(w > tol)[0]
    return int(o[0]) if len(o) else None


result = {"scene": gpath, "steps": int(steps - 1), "max_rel_diff": float(worst.max()),
          "horizon": horizon(worst), "tolerance": tol,
          "compared": sorted(parts), "gouge_seconds": gw, "yade_seconds": yw}
for k, w in parts.items():
    result[k] = {"max_rel_diff": float(w.max()), "horizon": horizon(w)}
# The difference's growth, for chaotic scenes (parity_table.py): the largest
# difference in each window of CURVE_EVERY steps.
CURVE_EVERY = 100
result["curve_every"] = CURVE_EVERY
result["curve"] = [float(worst[i:i + CURVE_EVERY].max()) for i in range(0, steps, CURVE_EVERY)]
if Gc is not None and Yc is not None:
    result["contacts"]["max_count"] = max(len(s) for s in Gc)
print(json.dumps(result))
