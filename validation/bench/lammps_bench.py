#!/usr/bin/python3
"""Runs the benchmark layer in LAMMPS and reports its stepping time.

    lammps_bench.py warm EXPORT.h5 RESTART WARM                  # once per layer
    lammps_bench.py time EXPORT.h5 RESTART OUT.json TIMED [PROCS]

EXPORT.h5 is the gouge scene run for 0 steps (its /parameters, /derived and
/snapshots/0). The first form builds the layer, steps it WARM untimed steps
and writes a LAMMPS restart file (atoms, velocities and the contacts' shear
history); the second reads it and times TIMED steps, so that every timed run
of every code starts from its own warmed-up state (bench.py). The LAMMPS
scene is the same layer, as close as LAMMPS's granular package allows
(docs/performance.md lists the differences):
  - atom_style sphere, dimension 2, fix enforce2d, fix nve/sphere disc (disk
    inertia ½ m r²), per-atom masses set to gouge's;
  - pair_style gran/hooke/history with gouge's kn, kt = ks, µ = µp; no Cundall
    local damping in LAMMPS, so a weak viscous normal damping (2 % of
    critical) stands in for it;
  - neighbor skin = gouge's Verlet skin, list checked every step (rebuild
    when a particle moved half the skin), as gouge and YADE do;
  - periodic along x; the base's disks are frozen (fix setforce); the top
    wall's disks move together as gouge's free wall does: at the shear
    velocity along x (their x force zeroed), and along y under the normal
    load, each disk taking the wall's mean force plus its share of
    σn·Lx·thickness (fix aveforce), with the wall's mass shared equally so
    that the row moves as one body, and a viscous drag on the wall (a
    relaxation time of 1000 steps) in place of gouge's 2 % local damping of
    its wall. Held at a fixed height instead (as this script did before
    2026-12-17), the layer, which starts without its shear-force history in
    LAMMPS, unjams within a few hundred steps: 0.05 touching contacts per
    disk instead of 1.5, and a pair loop with almost nothing to do; undamped,
    the loaded wall rings and the contact count swings by a factor of four.
PROCS > 1 runs MPI ranks (`mpirun -np PROCS`); the Debian build has no OPENMP
package. Reported: the timed run's "Loop time" and what it worked on, which
bench.py compares across codes: the pairs in the neighbour list ("Total # of
neighbors") and the touching contacts at the start and at the end of the
timed run (`compute contact/atom`, summed and halved, evaluated by `run 0`
before and after it, so it costs the timed run nothing). Memory: every rank
runs under GNU time, and the job's peak resident set is the sum of the
ranks' peaks (the way bench.py measures every code's job), beside LAMMPS's
own per-rank allocation figure.
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

usage = ("usage: lammps_bench.py warm EXPORT.h5 RESTART WARM\n"
         "       lammps_bench.py time EXPORT.h5 RESTART OUT.json TIMED [PROCS]")
argv = sys.argv[1:]
if len(argv) == 4 and argv[0] == "warm":
    mode, export, restart, warm = argv[0], argv[1], argv[2], int(argv[3])
    out, timed, procs = None, 0, 1
elif len(argv) in (5, 6) and argv[0] == "time":
    mode, export, restart, out, timed = argv[0], argv[1], argv[2], argv[3], int(argv[4])
    procs, warm = int(argv[5]) if len(argv) > 5 else 1, 0
else:
    sys.exit(usage)


def text(v):
    return v.decode() if isinstance(v, bytes) else v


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
sigma_n = float(wall["normal_stress"])
wall_mass = float(wall["wall_mass"])
thickness = float(wall.get("thickness", 1.0))
if skin is None:
    skin = float(eng["verlet_collider"].get("skin_factor", 0.5)) * float(P["radius"].min())
n = len(P["x"])
# Types: 1 gouge, 2 base, 3 moving wall.
gid = {name: i for i, name in enumerate(groups)}
atype = np.ones(n, int)
atype[P["group"] == gid[wall["base"]]] = 2
atype[P["group"] == gid[wall["wall"]]] = 3
m_mean = float(np.mean(P["mass"][atype == 1]))
n_top = int(np.count_nonzero(atype == 3))
m_top = wall_mass / n_top
fy_top = -sigma_n * period * thickness / n_top  # each top disk's share of the load, N (downwards)
gamma_top = m_top / (1000 * dt)  # the wall's drag: a relaxation time of 1000 steps
gamman = 0.02 * 2.0 * math.sqrt(kn / (0.5 * m_mean))  # 2 % of critical for a typical pair, 1/s
r = P["radius"]

out_dir = os.path.dirname(os.path.abspath(restart))
work = tempfile.mkdtemp(prefix="lammps_bench_", dir=out_dir)
# Settings read_restart does not restore, and the fixes (never in a restart).
common = """units si
dimension 2
atom_style sphere
atom_modify map array sort 1000 {bin}
boundary p f p
processors * * 1
comm_modify vel yes
"""
physics = """neighbor {skin} bin
neigh_modify delay 0 every 1 check yes exclude type 2 2 exclude type 3 3 exclude type 2 3
fix integrate gouge nve/sphere disc
fix base base setforce 0 0 0
fix top_move top nve
fix top_damp top viscous {gt}
fix top_shear top setforce 0 NULL 0
fix top_load top aveforce NULL {fy} NULL
fix twod all enforce2d
timestep {dt}
compute touching all contact/atom
compute touching_sum all reduce sum c_touching
"""
count = """thermo_style custom step atoms c_touching_sum
run 0 post no
"""
if mode == "warm":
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
    # disk masses exactly, whatever formula LAMMPS uses for density; the top
    # wall's mass shared by its disks.
    with open(os.path.join(work, "mass.txt"), "w") as mf:
        mf.write("%d\n" % n)
        masses = np.where(atype == 3, m_top, P["mass"])
        mf.write("".join("%d %.17g\n" % (i + 1, m) for i, m in enumerate(masses)))
    script = common + """read_data data.lmp
variable m atomfile mass.txt
set group all mass v_m
pair_style gran/hooke/history {kn} {kt} {gn} 0 {mu} 0
pair_coeff * *
group gouge type 1
group base type 2
group top type 3
velocity base set 0 0 0
velocity top set {v} 0 0
""" + physics + """thermo_style custom step atoms
thermo {warm}
run {warm}
""" + count + """write_restart {restart}
"""
else:
    script = common + """read_restart {restart}
""" + physics + count + """thermo_style custom step atoms
thermo {timed}
run {timed}
""" + count
inp = script.format(kn=kn, kt=ks, gn=gamman, mu=mu, skin=skin, v=v_shear, dt=dt, fy=fy_top, gt=gamma_top,
                    warm=warm, timed=timed, bin=2 * float(r.max()) + skin, restart=os.path.abspath(restart))
with open(os.path.join(work, "in.bench"), "w") as fi:
    fi.write(inp)
# Each rank under GNU time: its peak resident set into peak.<rank>.
cmd = ["sh", "-c", 'exec /usr/bin/time -f %M -o "peak.${OMPI_COMM_WORLD_RANK:-0}" lmp -in in.bench -log log.lammps -screen none']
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

# The contact counts of the `run 0`s: their thermo lines are "step atoms count".
touching = [int(round(float(v) / 2)) for v in re.findall(r"^\s*\d+\s+\d+\s+([0-9.eE+-]+)\s*$", log, re.M)]
if mode == "warm":
    shutil.rmtree(work)
    print("lammps_bench: warmed %d steps into %s (%s touching contacts)" % (warm, restart, touching[-1] if touching else "?"))
    sys.exit(0)
loops = [l for l in re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", log)
         if int(l[2]) > 0]  # not the `run 0`s
if not loops or len(touching) < 2:
    sys.exit("lammps_bench: no timed run in %s/log.lammps" % work)
seconds, nprocs, steps, atoms = float(loops[-1][0]), int(loops[-1][1]), int(loops[-1][2]), int(loops[-1][3])
timed_at = [m.start() for m in re.finditer(r"Loop time of [0-9.eE+-]+ on \d+ procs for [1-9]\d* steps", log)][-1]
section = log[timed_at:log.find("Loop time of", timed_at + 1)]
split = {}
for name in ("Pair", "Neigh", "Comm", "Modify", "Output", "Other"):
    mm = re.search(r"^%s\s*\|\s*[0-9.eE+-]+\s*\|\s*([0-9.eE+-]+)\s*\|" % name, section, re.M)
    if mm:
        split[name] = float(mm.group(1))
mem = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = [0-9.]+ \| ([0-9.]+) \| [0-9.]+ Mbytes", log)
nb = re.search(r"Total # of neighbors = (\d+)", section)
peaks = []
for k in range(nprocs):
    pf = os.path.join(work, "peak.%d" % k)
    if os.path.exists(pf):
        peaks.append(int(open(pf).read().split()[-1]) * 1024)  # GNU time's %M is in KiB
result = {"code": "lammps " + (re.search(r"LAMMPS \(([^)]*)\)", log).group(1) if "LAMMPS (" in log else "?"),
          "threads": nprocs, "particles": atoms, "steps": steps, "seconds": seconds,
          "engines": split, "pairs": int(nb.group(1)) if nb else None,
          "contacts_start": touching[-2], "contacts": touching[-1],
          "lammps_mbytes_per_rank": float(mem[-1]) if mem else None,
          "peak_rss_bytes": sum(peaks) if len(peaks) == nprocs else None, "peak_rss_bytes_ranks": peaks}
with open(out, "w") as f:
    json.dump(result, f)
shutil.rmtree(work)
print("lammps_bench: %d steps in %.3f s (%d atoms, %d procs)" % (steps, seconds, atoms, nprocs))
