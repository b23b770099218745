#!/usr/bin/python3
"""Interleaved A/B timing of two gouge builds on the benchmark layer: the
way every kernel change in docs/performance.md was decided.

    ab.py BUILD_A BUILD_B [--size 1e4] [--rounds 5] [--threads 1] [--steps N] [--out out/bench/ab]
          [--set KEY=VALUE ...] [--set-b KEY=VALUE ...] [--env-b VAR=VALUE ...]

Builds are build directories (their bin/gouge). Cuts the layer of --size
disks from out/bench/source.h5 (make it with validation/bench/run.sh), steps
it --warm untimed steps with build A into a checkpoint both builds resume
(with --warm-each, each build its own), then
runs A and B alternately (ABBA...) for --rounds rounds, each N timed steps
(default: 3e7 particle-steps, at least 200). Prints the median stepping time
and time by engine of each build and B/A. Both builds must read the same
checkpoint version. One-thread runs are pinned to --cpu (cores of a shared
VM need not be equally fast). Run nothing else meanwhile. --set overrides
the scene for every run of both builds; --set-b for B's timed runs only
(a speed setting, which a checkpoint lets differ); --env-b sets an environment
variable for B's timed runs only (a run-time switch A/B'd within one build:
then BUILD_A and BUILD_B may be the same directory).

Before the speed-up, it says whether the two builds computed the same thing:
the last A and B runs' snapshots and series compared bit for bit
(same_bits.py), or the first dataset and element where they differ. A build
that changes rounding on purpose is then reported as such, not as the same
result faster. --warm sets the untimed steps: 20000 by default, as bench.py,
because the cut layer starts without its contact history and spends ~10^4
steps unjammed (a third of its contacts): a change timed there is timed on
a different load (three commit messages of 2026-12-17 quote such A/B
runs; docs/performance.md says which).
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys

import h5py

import bench_layer
import same_bits

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
ap = argparse.ArgumentParser()
ap.add_argument("a")
ap.add_argument("b")
ap.add_argument("--size", default="1e4")
ap.add_argument("--rounds", type=int, default=5)
ap.add_argument("--threads", type=int, default=1)
ap.add_argument("--steps", type=int, default=0)
ap.add_argument("--warm", type=int, default=20000)
ap.add_argument("--out", default=os.path.join(root, "out", "bench", "ab"))
ap.add_argument("--warm-each", action="store_true", help="each build warms up its own state (for a change to "
                "what the warm-up leaves, e.g. the particles' order, which B would otherwise only take at its next sort)")
ap.add_argument("--dropped", default="", help="comma-separated datasets (contact columns) B no longer writes: "
                "not a difference (same_bits.py)")
ap.add_argument("--env-b", action="append", default=[], metavar="VAR=VALUE",
                help="an environment variable set for B's timed runs only (a run-time switch A/B'd in one build)")
ap.add_argument("--set", action="append", default=[], dest="sets", metavar="KEY=VALUE",
                help="a scene override for every run of both builds (gouge run --set)")
ap.add_argument("--set-b", action="append", default=[], metavar="KEY=VALUE",
                help="a scene override for B's timed runs only: a speed setting (gouge describe marks them), which "
                "may differ from the warm-up's checkpoint")
ap.add_argument("--cpu", default="0", help="CPU one-thread runs are pinned to (taskset); 'none': no pinning")
args = ap.parse_args()
os.makedirs(args.out, exist_ok=True)
source = os.path.join(root, "out", "bench", "source.h5")
if not os.path.exists(source):
    sys.exit("ab.py: %s is missing; run validation/bench/run.sh first" % source)
scene = os.path.join(here, "layer.yaml")


def run(cmd, env=None):
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit("ab.py: failed (%d): %s\n%s" % (r.returncode, " ".join(cmd), r.stderr[-2000:]))
    return r.stdout


n = int(float(args.size))
layer = os.path.join(args.out, "layer_%s.h5" % args.size)
count, _, sets = bench_layer.cut(source, n, layer)
for kv in args.sets:
    sets += ["--set", kv]
steps = args.steps or max(200, int(3e7 / count))
warms = {}
for side, build in (("A", args.a), ("B", args.b)) if args.warm_each else (("A", args.a),):
    warms[side] = os.path.join(args.out, "warm_%s%s.h5" % (args.size, "_" + side if args.warm_each else ""))
    run([os.path.join(build, "bin", "gouge"), "run", scene, "--quiet", "-o", warms[side], "--set",
         "run.steps=%d" % args.warm] + sets)
warms.setdefault("B", warms["A"])
warm_timings = {side: dict(h5py.File(w, "r")["timing"].attrs) for side, w in warms.items()}

env_b = dict(os.environ)
for kv in args.env_b:
    if "=" not in kv:
        sys.exit("ab.py: --env-b takes VAR=VALUE, not %r" % kv)
    k, v = kv.split("=", 1)
    env_b[k] = v
times = {"A": [], "B": []}
for r in range(args.rounds):
    for side in ("AB" if r % 2 == 0 else "BA"):
        build = args.a if side == "A" else args.b
        out = os.path.join(args.out, "run_%s.h5" % side)
        warm, warm_timing = warms[side], warm_timings[side]
        shutil.copyfile(warm, out)
        pin = ["taskset", "-c", args.cpu] if args.threads == 1 and args.cpu != "none" else []
        run(pin + [os.path.join(build, "bin", "gouge"), "run", scene, "--quiet", "-o", out, "--threads", str(args.threads),
             "--resume", warm.replace(".h5", ".ckpt.h5"), "--set", "run.steps=%d" % (args.warm + steps)] + sets
            + (sum((["--set", kv] for kv in args.set_b), []) if side == "B" else []),
            env=env_b if side == "B" else None)
        t = dict(h5py.File(out, "r")["timing"].attrs)
        # Engine times accumulate across a resume: take off the warm-up's.
        times[side].append({k: float(v) - (float(warm_timing.get(k, 0.0)) if k != "stepping_seconds" else 0.0)
                             for k, v in t.items() if k.endswith("seconds")})
        print("round %d  %s  %.3f s" % (r, side, times[side][-1]["stepping_seconds"]),
              flush=True)
diff = same_bits.first_difference(os.path.join(args.out, "run_A.h5"), os.path.join(args.out, "run_B.h5"),
                                  tuple(x for x in args.dropped.split(",") if x))
print("results: " + ("the same bits (snapshots and series of the last A and B runs)" if diff is None
                     else "DIFFERENT: " + diff))
print("%s disks, %d thread(s), %d steps, %d rounds (medians, s)" % (count, args.threads, steps, args.rounds))
for k in sorted(times["A"][0]):
    a = statistics.median(x[k] for x in times["A"])
    b = statistics.median(x[k] for x in times["B"])
    print("  %-26s A %8.3f   B %8.3f   B/A %.3f" % (k, a, b, b / a if a else float("nan")))
