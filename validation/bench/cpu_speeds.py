#!/usr/bin/python3
"""Whether the machine's CPUs are equally fast: the same one-thread gouge
run (the benchmark layer cut to --size disks, resumed from a warmed-up
checkpoint) pinned to CPU 0 alone, to CPU 1 alone, and on both at once,
--rounds times. On a shared VM one vCPU may run slower than the other for
a whole session, which bounds what two threads can gain over a
one-thread run pinned to the faster one.

    cpu_speeds.py [--build build] [--size 2e3] [--steps 30000] [--rounds 3] [--out out/bench/cpu_speeds]

Needs out/bench/source.h5 (validation/bench/run.sh makes it). Prints
wall-clock seconds per run.
"""
import argparse
import os
import shutil
import subprocess
import sys
import time

import bench_layer

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
ap = argparse.ArgumentParser()
ap.add_argument("--build", default=os.path.join(root, "build"))
ap.add_argument("--size", default="2e3")
ap.add_argument("--steps", type=int, default=30000)
ap.add_argument("--rounds", type=int, default=3)
ap.add_argument("--out", default=os.path.join(root, "out", "bench", "cpu_speeds"))
args = ap.parse_args()
os.makedirs(args.out, exist_ok=True)
source = os.path.join(root, "out", "bench", "source.h5")
if not os.path.exists(source):
    sys.exit("cpu_speeds.py: %s is missing; run validation/bench/run.sh first" % source)
gouge = os.path.join(args.build, "bin", "gouge")
scene = os.path.join(here, "layer.yaml")
count, _, sets = bench_layer.cut(source, int(float(args.size)), os.path.join(args.out, "layer.h5"))
warm = os.path.join(args.out, "warm.h5")
subprocess.run([gouge, "run", scene, "--quiet", "-o", warm, "--set", "run.steps=20000"] + sets, check=True)


def command(cpu, out):
    shutil.copyfile(warm, out)
    return ["taskset", "-c", str(cpu), gouge, "run", scene, "--quiet", "-o", out, "--threads", "1",
            "--resume", warm.replace(".h5", ".ckpt.h5"), "--set", "run.steps=%d" % (20000 + args.steps)] + sets


runs = [os.path.join(args.out, "run_%d.h5" % c) for c in (0, 1)]
print("%d disks, %d steps per run" % (count, args.steps))
for r in range(args.rounds):
    for cpu in (0, 1):
        t = time.time()
        subprocess.run(command(cpu, runs[cpu]), check=True)
        print("round %d  CPU %d alone   %.2f s" % (r, cpu, time.time() - t), flush=True)
    t = time.time()
    procs = [subprocess.Popen(command(cpu, runs[cpu])) for cpu in (0, 1)]
    ends = [None, None]
    while None in ends:  # each run's own end, whichever finishes first
        for k, p in enumerate(procs):
            if ends[k] is None and p.poll() is not None:
                if p.returncode != 0:
                    sys.exit("cpu_speeds.py: a run failed")
                ends[k] = time.time() - t
        time.sleep(0.01)
    print("round %d  both at once  CPU 0 %.2f s, CPU 1 %.2f s" % (r, ends[0], ends[1]), flush=True)
