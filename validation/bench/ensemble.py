#!/usr/bin/python3
"""Ensemble throughput: what a parameter sweep gets out of this 2-core
machine. Two independent runs of the same layer at once, one per core (each
one thread, pinned to CPU 0 and CPU 1), against one run alone, for gouge and
for LAMMPS, interleaved over rounds; medians.

    ensemble.py [--size 2e3] [--rounds 3] [--out out/bench] [--record NAME]

Needs bench.py's prepared layer of that size in OUT (run bench.py with
--sizes 2e3 first): gouge resumes its warm checkpoint, LAMMPS reads its warm
restart, so every run starts from the same warmed-up state as the
benchmark's. Throughput = the sum over the batch's runs of disks x timed
steps / that run's own stepping seconds (its timed loop, which overlaps the
other run's: startup, a second for LAMMPS's launcher, would otherwise count
against short runs); the batch's wall time is kept too. Writes OUT/ensemble.json and
OUT/ensemble.png (and with --record, both into validation/bench/results/NAME/).
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import time

import h5py

import bench_layer

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
gouge = os.path.join(root, os.environ.get("GOUGE_BUILD_DIR", "build"), "bin", "gouge")
scene = os.path.join(here, "layer.yaml")
ap = argparse.ArgumentParser()
ap.add_argument("--size", default="2e3")
ap.add_argument("--rounds", type=int, default=3)
ap.add_argument("--work", type=float, default=1e8, help="particle-steps per run (long enough that the runs' stepping overlaps)")
ap.add_argument("--out", default=os.path.join(root, "out", "bench"))
ap.add_argument("--record", metavar="NAME")
args = ap.parse_args()
out = os.path.abspath(args.out)
n = int(float(args.size))
tag = bench_layer.tag(n)
warm = os.path.join(out, "warm_%s.h5" % tag)
export = os.path.join(out, "export_%s.h5" % tag)
lammps_state = os.path.join(out, "lammps_warm_%s.restart" % tag)
for f in (warm, export, lammps_state):
    if not os.path.exists(f):
        sys.exit("ensemble.py: %s is missing: run bench.py --sizes %s --codes gouge,lammps --out %s first" % (f, args.size, out))
count, _, sets = bench_layer.cut(bench_layer.source(out), n, os.path.join(out, "layer_%s.h5" % tag))
warm_steps = int(h5py.File(warm, "r")["timing"].attrs["steps"])
timed = max(200, int(args.work / count))


def gouge_cmd(k, cpu):
    name = os.path.join(out, "ens_gouge_%d_%d.h5" % (k, cpu))
    shutil.copyfile(warm, name)
    return name, ["taskset", "-c", str(cpu), gouge, "run", scene, "--quiet", "-o", name, "--threads", "1", "--resume",
                  warm.replace(".h5", ".ckpt.h5"), "--set", "run.steps=%d" % (warm_steps + timed)] + sets


def lammps_cmd(k, cpu):
    name = os.path.join(out, "ens_lammps_%d_%d.json" % (k, cpu))
    return name, ["taskset", "-c", str(cpu), "/usr/bin/python3", os.path.join(here, "lammps_bench.py"), "time", export,
                  lammps_state, name, str(timed), "1"]


def batch(code, cpus, k):
    """Runs one run per CPU in cpus at once; returns wall seconds and each run's own stepping seconds."""
    make = gouge_cmd if code == "gouge" else lammps_cmd
    jobs = [make(k, c) for c in cpus]
    t0 = time.time()
    procs = [subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for _, cmd in jobs]
    for p in procs:
        o, err = p.communicate()
        if p.returncode != 0:
            sys.exit("ensemble.py: %s run failed:\n%s" % (code, err[-2000:]))
    wall = time.time() - t0
    own = []
    for name, _ in jobs:
        if code == "gouge":
            own.append(float(h5py.File(name, "r")["timing"].attrs["stepping_seconds"]))
            for ext in ("", ".ckpt.h5"):
                f = name if not ext else name.replace(".h5", ext)
                os.path.exists(f) and os.remove(f)
        else:
            own.append(json.load(open(name))["seconds"])
            os.remove(name)
    return wall, own


rows = []
plan = [(c, cpus) for c in ("gouge", "lammps") for cpus in ((0,), (0, 1))]
for k in range(args.rounds):
    for code, cpus in plan[k % len(plan):] + plan[:k % len(plan)]:
        wall, own = batch(code, cpus, k)
        rows.append({"code": code, "runs": len(cpus), "round": k, "wall_seconds": wall, "stepping_seconds": own,
                     "wall_throughput": count * timed * len(cpus) / wall,
                     "throughput": sum(count * timed / s for s in own)})
        print("round %d %-6s %d run(s): %.3g particle-steps/s (wall %.2f s; stepping %s s)" % (
            k, code, len(cpus), rows[-1]["throughput"], wall, ", ".join("%.2f" % s for s in own)), flush=True)

summary = {}
for code in ("gouge", "lammps"):
    for r in (1, 2):
        sel = [x for x in rows if x["code"] == code and x["runs"] == r]
        summary["%s_%d" % (code, r)] = {"throughput": statistics.median(x["throughput"] for x in sel),
                                        "wall_throughput": statistics.median(x["wall_throughput"] for x in sel)}
commit = subprocess.run(["git", "-C", root, "rev-parse", "--short=12", "HEAD"], capture_output=True, text=True).stdout.strip()
result = {"size": count, "timed_steps": timed, "warm_steps": warm_steps, "rounds": args.rounds, "commit": commit,
          "gouge_build_commit": h5py.File(warm, "r").attrs.get("git_commit", "?"), "summary": summary, "runs": rows,
          "date": time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime()), "command": "ensemble.py " + " ".join(sys.argv[1:])}
if isinstance(result["gouge_build_commit"], bytes):
    result["gouge_build_commit"] = result["gouge_build_commit"].decode()
lines = ["%d disks, %d timed steps per run, %d rounds (medians of the runs' summed particle-steps/s):" % (
    count, timed, args.rounds)]
for code in ("gouge", "lammps"):
    one, two = summary["%s_1" % code]["throughput"], summary["%s_2" % code]["throughput"]
    lines.append("- %s: one run alone %.3g, two at once %.3g (x%.2f)" % (code, one, two, two / one))
lines.append("- two at once, gouge / LAMMPS = %.2f" % (summary["gouge_2"]["throughput"] / summary["lammps_2"]["throughput"]))
print("\n".join(lines))
result["text"] = lines
json.dump(result, open(os.path.join(out, "ensemble.json"), "w"), indent=1)

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
fig, ax = plt.subplots(figsize=(5.5, 3.6))
labels = ["one run\n(1 core)", "two runs at once\n(2 cores)"]
xs = [0, 1]
for j, (code, color) in enumerate((("gouge", "tab:blue"), ("lammps", "tab:orange"))):
    vals = [summary["%s_%d" % (code, r)]["throughput"] / 1e6 for r in (1, 2)]
    bars = ax.bar([x + (j - 0.5) * 0.38 for x in xs], vals, 0.36, label=code if code == "gouge" else "LAMMPS", color=color)
    for b, v in zip(bars, vals):
        ax.text(b.get_x() + b.get_width() / 2, v, "%.1f" % v, ha="center", va="bottom", fontsize=8)
ax.set_xticks(xs)
ax.set_xticklabels(labels)
ax.set_ylabel("throughput (million particle-steps/s)")
ax.set_title("%d-disk sheared layer, %s" % (count, "ensemble of independent runs"), fontsize=9)
ax.legend(frameon=False)
fig.tight_layout()
fig.savefig(os.path.join(out, "ensemble.png"), dpi=130)
if args.record:
    dest = os.path.join(here, "results", args.record)
    os.makedirs(dest, exist_ok=True)
    shutil.copyfile(os.path.join(out, "ensemble.json"), os.path.join(dest, "ensemble.json"))
    shutil.copyfile(os.path.join(out, "ensemble.png"), os.path.join(dest, "ensemble.png"))
    print("ensemble.py: recorded in %s" % os.path.relpath(dest, root))
