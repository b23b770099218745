#!/usr/bin/python3
"""Reads a run's ParaView files with VTK (vtkXMLPolyDataReader) and checks
them against its HDF5 snapshots: every particle once (uid order) with its
radius, velocity, spin, group and displacement from the first snapshot; a
ghost copy exactly for each disk that crosses a periodic boundary, at its
image; one line per real contact, of the length of the pair's distance in
the periodic frame (below r1 + r2: the two disks touch) with its normal
force; the collections list every snapshot at its time.

    vtk_check.py RUN.h5 VTK_DIR
"""
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def read(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    if r.GetErrorCode() != 0:
        sys.exit(f"vtk_check: VTK cannot read {path}")
    return r.GetOutput()


def arr(pd, name, cells=False):
    a = (pd.GetCellData() if cells else pd.GetPointData()).GetArray(name)
    if a is None:
        sys.exit(f"vtk_check: no array {name}")
    return vtk_to_numpy(a)


h5path, d = sys.argv[1], sys.argv[2]
f = h5py.File(h5path, "r")
L = float(f["parameters/scene/domain"].attrs["period_x"])
snaps = sorted(f["snapshots"], key=int)
pvd = ET.parse(f"{d}/particles.pvd").getroot().find("Collection")
sets = pvd.findall("DataSet")
assert len(sets) == len(snaps), (len(sets), len(snaps))
x0 = f[f"snapshots/{snaps[0]}/particles/x"][:]
y0 = f[f"snapshots/{snaps[0]}/particles/y"][:]
groups = [g.decode() if isinstance(g, bytes) else g for g in f["groups"][:]]
checked_ghosts = checked_lines = 0
for k, ds in zip(snaps, sets):
    g = f[f"snapshots/{k}"]
    p = g["particles"]
    assert abs(float(ds.get("timestep")) - float(g.attrs["time"])) <= 1e-15 * max(1.0, abs(float(g.attrs["time"]))), k
    pd = read(f"{d}/{ds.get('file')}")
    n = len(p["x"])
    ghost = arr(pd, "ghost")
    real = ghost == 0
    assert real.sum() == n and np.all(real[:n]), (k, real.sum(), n)
    pts = vtk_to_numpy(pd.GetPoints().GetData())
    xw = p["x"][:] - L * np.floor(p["x"][:] / L)
    assert np.allclose(pts[:n, 0], xw, rtol=0, atol=1e-15) and np.array_equal(pts[:n, 1], p["y"][:]), k
    for name in ("radius", "omega"):
        assert np.array_equal(arr(pd, name)[:n], p[name][:]), (k, name)
    v = arr(pd, "velocity")
    assert np.array_equal(v[:n, 0], p["vx"][:]) and np.array_equal(v[:n, 1], p["vy"][:]), k
    assert np.array_equal(arr(pd, "uid")[:n], p["uid"][:]) and np.array_equal(arr(pd, "group")[:n], p["group"][:]), k
    disp = arr(pd, "displacement")
    assert np.array_equal(disp[:n, 0], p["x"][:] - x0) and np.array_equal(disp[:n, 1], p["y"][:] - y0), k
    # Ghosts: exactly the disks within a radius of x = 0 or x = L, at x ± L.
    r = p["radius"][:]
    crossing = np.nonzero((xw < r) | (xw > L - r))[0]
    gu = arr(pd, "uid")[n:]
    assert sorted(gu) == sorted(p["uid"][:][crossing]), (k, sorted(gu), crossing)
    for j, u in enumerate(gu):
        i = int(np.nonzero(p["uid"][:] == u)[0][0])
        assert abs(abs(pts[n + j, 0] - xw[i]) - L) < 1e-12 and pts[n + j, 1] == p["y"][i], (k, u)
        checked_ghosts += 1
    names = [pd.GetFieldData().GetAbstractArray(0).GetValue(i) for i in range(len(groups))]
    assert names == groups, (names, groups)
    # Contacts.
    c = g["contacts"]
    keep = (c["real"][:] > 0) & (c["id2"][:] >= 0)
    cd = read(f"{d}/{ds.get('file').replace('particles_', 'contacts_')}")
    assert cd.GetNumberOfLines() == keep.sum(), (k, cd.GetNumberOfLines(), keep.sum())
    assert np.array_equal(arr(cd, "fn", cells=True), c["fn"][:][keep]), k
    cp = vtk_to_numpy(cd.GetPoints().GetData()) if cd.GetNumberOfPoints() else np.zeros((0, 3))
    ids = np.array(list(zip(c["id1"][:][keep], c["id2"][:][keep])))
    for j, (a, b) in enumerate(ids):
        length = np.hypot(*(cp[2 * j + 1, :2] - cp[2 * j, :2]))
        assert length <= r[a] + r[b] + 1e-15 and length > 0.5 * (r[a] + r[b]), (k, a, b, length)
        checked_lines += 1
print(f"vtk_check: {len(snaps)} snapshots, {checked_ghosts} ghosts and {checked_lines} contact lines checked")
