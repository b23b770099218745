#!/usr/bin/python3
"""Runs the benchmark layer in LAMMPS and reports its stepping time.

    lammps_bench.py EXPORT.h5 OUT.json WARM TIMED [PROCS]

EXPORT.h5 is the gouge scene run for 0 steps (its /parameters, /derived and
/snapshots/0). The LAMMPS scene is the same layer, as close as LAMMPS's
granular package allows (docs/performance.md lists the differences):
  - atom_style sphere, dimension 2, fix enforce2d, fix nve/sphere disc (disk
    inertia ½ m r²), per-atom masses set to gouge's;
  - pair_style gran/hooke/history with gouge's kn, kt = ks, µ = µp; no Cundall
    local damping in LAMMPS, so a weak viscous normal damping (2 % of
    critical) stands in for it;
  - neighbor skin = gouge's Verlet skin, list checked every step (rebuild
    when a particle moved half the skin), as gouge and YADE do;
  - periodic along x; the walls' disks are frozen (fix setforce) and the top
    row moves at the shear velocity at fixed height (LAMMPS has no load-
    controlled rough wall without a rigid-body fix; the wall costs nothing
    next to the contacts in any of the codes).
PROCS > 1 runs MPI ranks (`mpirun -np PROCS`); the Debian build has no OPENMP
package. Only the TIMED run's "Loop time" is reported.
"""
import json
import math
import os
import re
import resource
import subprocess
import sys
import tempfile

import h5py
import numpy as np


def text(v):
    return v.decode() if isinstance(v, bytes) else v


export, out, warm, timed = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
procs = int(sys.argv[5]) if len(sys.argv) > 5 else 1
with h5py.File(export, "r") as f:
    par = f["parameters"]
    eng = {}
    for name in par["engines"]:
        d = {k: (text(v) if isinstance(v, (bytes, str)) else v) for k, v in par["engines"][name].attrs.items()}
        if "program" in par["engines"][name]:
            g = par["engines"][name]["program"]
            d["program"] = [dict(g[i].attrs) for i in sorted(g, key=int)]
        eng[d["type"]] = d
    dt = float(f["derived"].attrs["dt"])
    skin = float(f["derived"].attrs["skin"]) if "skin" in f["derived"].attrs else None
    period = float(par["scene/domain"].attrs["period_x"])
    groups = [text(g) for g in f["groups"][:]]
    P = {k: f["snapshots/0/particles"][k][:] for k in ("x", "y", "vx", "vy", "omega", "radius", "mass", "group")}
law = eng["cundall_strack"]
kn = float(law["kn"])
ks = kn * float(law["ks_ratio"])
mu = float(law["friction"])
wall = eng["wall_controller"]
v_shear = float(wall["program"][0]["velocity"])
if skin is None:
    skin = float(eng["verlet_collider"].get("skin_factor", 0.5)) * float(P["radius"].min())
n = len(P["x"])
# Types: 1 gouge, 2 base, 3 moving wall.
gid = {name: i for i, name in enumerate(groups)}
atype = np.ones(n, int)
atype[P["group"] == gid[wall["base"]]] = 2
atype[P["group"] == gid[wall["wall"]]] = 3
m_mean = float(np.mean(P["mass"][atype == 1]))
gamman = 0.02 * 2.0 * math.sqrt(kn / (0.5 * m_mean))  # 2 % of critical for a typical pair, 1/s

work = tempfile.mkdtemp(prefix="lammps_bench_", dir=os.path.dirname(os.path.abspath(out)))
r = P["radius"]
ylo, yhi = float((P["y"] - r).min() - 4 * r.max()), float((P["y"] + r).max() + 4 * r.max())
zh = 0.5 * float(r.max())
with open(os.path.join(work, "data.lmp"), "w") as d:
    d.write("gouge benchmark layer\n\n%d atoms\n3 atom types\n\n" % n)
    d.write("0 %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\nAtoms # sphere\n\n" % (period, ylo, yhi, -zh, zh))
    x = np.mod(P["x"], period)
    for i in range(n):
        # id type diameter density x y z; the density is overwritten below by the mass.
        d.write("%d %d %.17g 1000 %.17g %.17g 0\n" % (i + 1, atype[i], 2 * r[i], x[i], P["y"][i]))
    d.write("\nVelocities\n\n")
    for i in range(n):
        d.write("%d %.17g %.17g 0 0 0 %.17g\n" % (i + 1, P["vx"][i], P["vy"][i], P["omega"][i]))
# Masses per atom through an atom-style variable read from a file: gouge's
# disk masses exactly, whatever formula LAMMPS uses for density.
with open(os.path.join(work, "mass.txt"), "w") as mf:
    mf.write("%d\n" % n)
    mf.write("".join("%d %.17g\n" % (i + 1, m) for i, m in enumerate(P["mass"])))
inp = """units si
dimension 2
atom_style sphere
atom_modify map array sort 1000 {bin}
boundary p f p
processors * * 1
comm_modify vel yes
read_data data.lmp
variable m atomfile mass.txt
set group all mass v_m
pair_style gran/hooke/history {kn} {kt} {gn} 0 {mu} 0
pair_coeff * *
neighbor {skin} bin
neigh_modify delay 0 every 1 check yes exclude type 2 2 exclude type 3 3 exclude type 2 3
group gouge type 1
group base type 2
group top type 3
fix integrate gouge nve/sphere disc
fix base base setforce 0 0 0
velocity base set 0 0 0
fix top top move linear {v} 0 0
fix twod all enforce2d
timestep {dt}
thermo_style custom step atoms
thermo {thermo}
run {warm}
run {timed}
""".format(kn=kn, kt=ks, gn=gamman, mu=mu, skin=skin, v=v_shear, dt=dt, warm=warm, timed=timed,
           thermo=max(warm, timed), bin=2 * float(r.max()) + skin)
with open(os.path.join(work, "in.bench"), "w") as fi:
    fi.write(inp)
cmd = ["lmp", "-in", "in.bench", "-log", "log.lammps", "-screen", "none"]
if procs > 1:
    cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(procs)] + cmd
else:
    # Same launcher for both; no binding of its own, so that the CPU the
    # caller pinned it to (bench.py's taskset) is the one it runs on.
    cmd = ["mpirun", "--allow-run-as-root", "--bind-to", "none", "-np", "1"] + cmd
res = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
log = open(os.path.join(work, "log.lammps")).read() if os.path.exists(os.path.join(work, "log.lammps")) else ""
if res.returncode != 0:
    sys.exit("lammps_bench: lmp failed (%d) in %s:\n%s\n%s" % (res.returncode, work, res.stderr[-2000:], log[-3000:]))
loops = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", log)
if len(loops) < 2:
    sys.exit("lammps_bench: no timed run in %s/log.lammps" % work)
seconds, nprocs, steps, atoms = float(loops[-1][0]), int(loops[-1][1]), int(loops[-1][2]), int(loops[-1][3])
last = log[log.rfind("Loop time of"):]
split = {}
for name in ("Pair", "Neigh", "Comm", "Modify", "Output", "Other"):
    mm = re.search(r"^%s\s*\|\s*[0-9.eE+-]+\s*\|\s*([0-9.eE+-]+)\s*\|" % name, last, re.M)
    if mm:
        split[name] = float(mm.group(1))
mem = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = [0-9.]+ \| ([0-9.]+) \| [0-9.]+ Mbytes", log)
nb = re.search(r"Total # of neighbors = (\d+)", last)
peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024
result = {"code": "lammps " + (re.search(r"LAMMPS \(([^)]*)\)", log).group(1) if "LAMMPS (" in log else "?"),
          "threads": nprocs, "particles": atoms, "steps": steps, "warmup_steps": warm, "seconds": seconds,
          "engines": split, "pairs": int(nb.group(1)) if nb else None,
          "lammps_mbytes_per_rank": float(mem[-1]) if mem else None, "peak_rss_bytes_per_rank": peak}
with open(out, "w") as f:
    json.dump(result, f)
print("lammps_bench: %d steps in %.3f s (%d atoms, %d procs)" % (steps, seconds, atoms, nprocs))
