#!/usr/bin/python3
"""validation/bench/make_layer.py keeps the walls closed at the seam.

A synthetic periodic source (period 10 m: two walls of ten disks of radius
0.55 m a metre apart, overlapping their neighbours as a rough wall does, and
a grid of layer disks of radius 0.15-0.45 m between them) is cut to 237
disks: the new period, 23.465 m, puts the last wall disk 0.465 m from the
first one's image, overlapping it by 0.635 m. Dropping the wall disks that
overlap across the seam (what make_layer.py did until 2026-12-18) opened
the base by 0.6 m, wider than the smallest layer disk (0.3 m): the cut must
keep every wall disk, no layer disk may overlap a disk across the seam by
more than a tenth of its radius, and make_layer.py must refuse a source
whose wall already has a hole.

    make_layer_walls.py SOURCE_DIR
"""
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

make_layer = os.path.join(sys.argv[1], "validation", "bench", "make_layer.py")
tmp = tempfile.mkdtemp()
failures = []


def source(path, hole=False):
    x, y, r, g = [], [], [], []
    for i in range(10):
        for wy, gi in ((0.0, 1), (10.0, 2)):
            if hole and gi == 1 and i == 4:
                continue
            x.append(i + 0.0), y.append(wy), r.append(0.55), g.append(gi)
    rng = np.random.default_rng(1)
    for i in range(10):
        for j in range(8):
            x.append(i + 0.5), y.append(j + 1.5), r.append(rng.uniform(0.15, 0.45)), g.append(0)
    n = len(x)
    with h5py.File(path, "w") as f:
        f.create_group("parameters/scene/domain").attrs["period_x"] = 10.0
        f["groups"] = np.array(["gouge", "bottom_wall", "top_wall"], dtype=h5py.string_dtype())
        p = f.create_group("snapshots/0/particles")
        cols = dict(x=np.array(x), y=np.array(y), radius=np.array(r), group=np.array(g, np.int32),
                    blocked_dofs=np.where(np.array(g) > 0, 7, 0).astype(np.int32))
        for k in ("vx", "vy", "omega", "theta"):
            cols[k] = np.zeros(n)
        cols["mass"] = np.pi * cols["radius"] ** 2
        cols["inertia"] = 0.5 * cols["mass"] * cols["radius"] ** 2
        for k, v in cols.items():
            p[k] = v


src = os.path.join(tmp, "source.h5")
source(src)
out = os.path.join(tmp, "cut.h5")
run = subprocess.run(["/usr/bin/python3", make_layer, src, "237", out], capture_output=True, text=True)
if run.returncode != 0:
    failures.append("make_layer.py failed on a closed source: " + run.stderr.strip())
else:
    period = float(run.stdout.split()[1])
    with h5py.File(out, "r") as f:
        P = {k: f["snapshots/0/particles"][k][:] for k in ("x", "y", "radius", "group")}
    for gi in (1, 2):
        on = np.sort(P["x"][P["group"] == gi])
        if len(on) != 24:  # x = 0 .. 23 m, all below the period 23.465 m
            failures.append("wall %d has %d disks after the cut, not 24" % (gi, len(on)))
        spacing = np.diff(np.r_[on, on[0] + period])
        if spacing.max() - 1.1 >= 0.3:
            failures.append("wall %d is open by %.3g m" % (gi, spacing.max() - 1.1))
    x, y, r = P["x"], P["y"], P["radius"]
    for i in np.where(x > period - 2)[0]:
        for j in np.where(x < 2)[0]:
            overlap = r[i] + r[j] - np.hypot(x[j] + period - x[i], y[j] - y[i])
            if (P["group"][i] == 0 or P["group"][j] == 0) and overlap > 0.1 * min(r[i], r[j]):
                failures.append("disks at x = %.3g and %.3g overlap across the seam by %.3g m" % (x[i], x[j], overlap))

holed = os.path.join(tmp, "holed.h5")
source(holed, hole=True)
run = subprocess.run(["/usr/bin/python3", make_layer, holed, "237", out], capture_output=True, text=True)
if run.returncode == 0 or "open by" not in run.stderr:
    failures.append("make_layer.py accepted a source whose base wall has a hole (status %d: %s)" % (run.returncode, run.stderr.strip()))

for f in failures:
    print("make_layer_walls:", f)
sys.exit(1 if failures else 0)
