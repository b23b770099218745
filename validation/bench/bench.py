#!/usr/bin/python3
"""The benchmark: dense sheared layers of 1e3 to 1e6 disks stepped by gouge,
YADE and LAMMPS on this machine, interleaved, with medians and ratios.

    bench.py [--sizes 1e3,1e4,1e5,1e6] [--rounds 3] [--codes gouge,yade,lammps]
             [--threads 1,2] [--out out/bench] [--big-rounds 1] [--cpu 0]

Per size: make_layer.py builds the layer from the sheared 2000-disk state
(out/bench/source.h5, made by run.sh); gouge exports it (0 steps) for the
other codes' translators, and runs WARM steps once, leaving a checkpoint.
Every timed run then starts from the same state and times TIMED steps after
WARM untimed ones: gouge resumes the checkpoint (its contact history
included), YADE and LAMMPS step WARM, then TIMED. Each round runs every
(code, threads) once per size, in a rotated order, so slow drifts of the
shared machine hit all codes alike; the table quotes medians over rounds.
One-thread runs of every code are pinned to the same CPU (--cpu).
Sizes of 1e6 and above run --big-rounds rounds (default 1).

Results: OUT/results.jsonl (every run), OUT/table.md (the summary), printed.
"""
import argparse
import json
import math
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
ap.add_argument("--sizes", default="1e3,1e4,1e5,1e6")
ap.add_argument("--rounds", type=int, default=3)
ap.add_argument("--big-rounds", type=int, default=1)
ap.add_argument("--codes", default="gouge,yade,lammps")
ap.add_argument("--threads", default="1,2")
ap.add_argument("--out", default=os.path.join(root, "out", "bench"))
ap.add_argument("--warm", type=int, default=200)
ap.add_argument("--work", type=float, default=3e7, help="particle-steps per timed run (TIMED = work/N, at least 200)")
ap.add_argument("--cpu", default="0",
                help="CPU every one-thread run is pinned to (taskset), the same for all codes; 'none': no pinning")
args = ap.parse_args()
sizes = [int(float(s)) for s in args.sizes.split(",")]
codes = args.codes.split(",")
threads = [int(t) for t in args.threads.split(",")]
out = os.path.abspath(args.out)
os.makedirs(out, exist_ok=True)
source = os.path.join(out, "source.h5")
if not os.path.exists(source):
    sys.exit("bench.py: %s is missing; run validation/bench/run.sh" % source)


def tag(n):
    e = int(round(math.log10(n)))
    return "1e%d" % e if 10 ** e == n else str(n)


def pinned(cmd, th):
    """A one-thread run pinned to --cpu, whatever the code: the cores of a
    shared VM need not be equally fast (this one's second vCPU ran 1.5x
    slower than its first), and mpirun binds LAMMPS's one rank to core 0
    by itself while an OpenMP or Python process lands where the scheduler
    puts it."""
    return (["taskset", "-c", args.cpu] + cmd) if th == 1 and args.cpu != "none" else cmd


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit("bench.py: failed (%d): %s\n%s\n%s" % (r.returncode, " ".join(cmd), r.stdout[-3000:], r.stderr[-3000:]))
    return r.stdout


def timing(path):
    with h5py.File(path, "r") as f:
        return dict(f["timing"].attrs)


# ---- preparation ---------------------------------------------------------
prep = {}
for n in sizes:
    t = tag(n)
    layer = os.path.join(out, "layer_%s.h5" % t)
    count, period, sets = bench_layer.cut(source, n, layer)
    timed = max(200, int(args.work / count))
    export = os.path.join(out, "export_%s.h5" % t)
    run([gouge, "run", scene, "--quiet", "-o", export, "--set", "run.steps=0"] + sets)
    warm = os.path.join(out, "warm_%s.h5" % t)
    run([gouge, "run", scene, "--quiet", "-o", warm, "--set", "run.steps=%d" % args.warm] + sets)
    prep[n] = dict(tag=t, count=count, period=period, sets=sets, export=export, warm=warm, timed=timed,
                   warm_timing=timing(warm))
    print("prepared %s: %d disks, period %.4g m, %d timed steps" % (t, count, period, timed), flush=True)


def run_gouge(n, th, k):
    p = prep[n]
    name = os.path.join(out, "run_gouge_%s_t%d_%d" % (p["tag"], th, k))
    shutil.copyfile(p["warm"], name + ".h5")
    run(pinned([gouge, "run", scene, "--quiet", "-o", name + ".h5", "--threads", str(th), "--resume",
                p["warm"].replace(".h5", ".ckpt.h5"), "--set", "run.steps=%d" % (args.warm + p["timed"])] + p["sets"], th))
    tm = timing(name + ".h5")
    w = p["warm_timing"]
    engines = {key[:-8]: float(tm[key]) - float(w.get(key, 0.0)) for key in tm if key.endswith(".seconds")}
    res = {"code": "gouge", "threads": th, "particles": int(tm["particles"]), "steps": int(tm["steps"]),
           "seconds": float(tm["stepping_seconds"]), "engines": engines, "pairs": int(tm["contacts"]),
           "contacts": int(tm.get("real_contacts", -1)), "rss_bytes": int(tm["rss_bytes"]),
           "peak_rss_bytes": int(tm["peak_rss_bytes"]),
           "table_bytes": int(tm["particle_row_bytes"]) * int(tm["particles"]) + int(tm["contact_row_bytes"]) * int(tm["contacts"])}
    for ext in (".h5", ".ckpt.h5"):
        if os.path.exists(name + ext):
            os.remove(name + ext)
    return res


def run_yade(n, th, k):
    p = prep[n]
    js = os.path.join(out, "run_yade_%s_t%d_%d.json" % (p["tag"], th, k))
    run(pinned(["yade", "-j%d" % th, "-n", "-x", os.path.join(root, "validation", "yade", "yade_scene.py"), p["export"],
                js, "--bench", str(args.warm), str(p["timed"])], th))
    return json.load(open(js))


def run_lammps(n, th, k):
    p = prep[n]
    js = os.path.join(out, "run_lammps_%s_t%d_%d.json" % (p["tag"], th, k))
    run(pinned(["/usr/bin/python3", os.path.join(here, "lammps_bench.py"), p["export"], js, str(args.warm),
                str(p["timed"]), str(th)], th))
    return json.load(open(js))


runners = {"gouge": run_gouge, "yade": run_yade, "lammps": run_lammps}
combos = [(c, th) for c in codes for th in threads]
results_path = os.path.join(out, "results.jsonl")
results = []
with open(results_path, "a") as log:
    rounds = max(args.rounds, args.big_rounds)
    for k in range(rounds):
        for n in sizes:
            if k >= (args.big_rounds if n >= 1000000 else args.rounds):
                continue
            order = combos[k % len(combos):] + combos[:k % len(combos)]  # rotate: interleaved A/B/C
            for code, th in order:
                t0 = time.time()
                r = runners[code](n, th, k)
                r.update(size=n, round=k, code_name=code, stamp=time.strftime("%Y-%m-%dT%H:%M:%S"))
                r["particle_steps_per_s"] = r["particles"] * r["steps"] / r["seconds"]
                results.append(r)
                log.write(json.dumps(r) + "\n")
                log.flush()
                print("round %d  %-6s %s  %d thread(s): %.3g particle-steps/s  (%.1f s, %.0f s with setup)"
                      % (k, code, prep[n]["tag"], th, r["particle_steps_per_s"], r["seconds"], time.time() - t0),
                      flush=True)

# ---- summary -------------------------------------------------------------
def med(rows, key):
    return statistics.median([r[key] for r in rows])


lines = ["| disks | code | threads | particle-steps/s | contact-steps/s | ns per particle-step | bytes/particle | runs |",
         "|---|---|---|---|---|---|---|---|"]
summary = {}
for n in sizes:
    for code, th in combos:
        rows = [r for r in results if r["size"] == n and r["code_name"] == code and r["threads"] == th]
        if not rows:
            continue
        ps = med(rows, "particle_steps_per_s")
        contacts = rows[0].get("contacts") or rows[0].get("pairs") or 0
        cs = ps * contacts / rows[0]["particles"] if contacts and contacts > 0 else float("nan")
        mem = rows[0].get("rss_bytes") or rows[0].get("peak_rss_bytes_per_rank") or 0
        summary[(n, code, th)] = ps
        lines.append("| %d | %s | %d | %.3g | %.3g | %.1f | %.0f | %d |" % (
            rows[0]["particles"], code, th, ps, cs, 1e9 / ps, mem / rows[0]["particles"], len(rows)))
lines += ["", "Ratios of medians (particle-steps/s):", ""]
for n in sizes:
    for th in threads:
        g = summary.get((n, "gouge", th))
        for other in ("yade", "lammps"):
            o = summary.get((n, other, th))
            if g and o:
                lines.append("- %s disks, %d thread(s): gouge / %s = %.2f" % (tag(n), th, other, g / o))
    if summary.get((n, "gouge", 1)) and summary.get((n, "gouge", 2)):
        lines.append("- %s disks: gouge 2 threads / 1 thread = %.2f" % (tag(n), summary[(n, "gouge", 2)] / summary[(n, "gouge", 1)]))
if summary.get((10000, "gouge", 1)):
    for n in sizes:
        if n != 10000 and summary.get((n, "gouge", 1)):
            lines.append("- gouge cost per particle-step, %s / 1e4 disks (1 thread): %.2f" % (
                tag(n), summary[(10000, "gouge", 1)] / summary[(n, "gouge", 1)]))
lines += ["", "gouge time by engine (median run, 1 thread):", ""]
for n in sizes:
    rows = sorted([r for r in results if r["size"] == n and r["code_name"] == "gouge" and r["threads"] == 1],
                  key=lambda r: r["particle_steps_per_s"])
    if rows:
        r = rows[len(rows) // 2]
        tot = r["seconds"]
        lines.append("- %s: " % tag(n) + ", ".join("%s %.0f %%" % (e, 100 * s / tot) for e, s in r["engines"].items()))
text = "\n".join(lines) + "\n"
open(os.path.join(out, "table.md"), "w").write(text)
print(text)
