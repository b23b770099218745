#!/usr/bin/python3
"""Restart exactness and thread-count determinism (issue P8), on the real
runner: for every state a run carries (a sheared layer under the servo;
contact healing inside a hold after a segment boundary; static/dynamic
friction with a Young's-modulus, viscously damped law; rate-and-state
friction; a velocity program with ramps crossing segment boundaries;
disks on flat walls), a
continuous run of 2N steps on one thread is the reference, and each of

  split     N steps, then --resume to 2N                      (1 and 2 threads)
  sigterm   SIGTERM at a random moment, then --resume to 2N
  sigkill   kill -9 at a random moment (checkpoints every 0.2 s of wall
            time), then --resume from the last checkpoint
  threads   the continuous run on 2, 3 and 4 threads

must give the same bits: every dataset of the final checkpoint (particles,
contacts and their history, engine and controller states, published
quantities) and every series of the output. The random moments come from
a seed that is printed (--seed repeats a run).

  /usr/bin/python3 tests/restart/restart_matrix.py GOUGE [--case NAME] [--seed S] [--quick]
"""
import argparse
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "validation", "lib"))
from gouge_h5 import datasets  # noqa: E402
STEPS = 3000  # N: the split point; the runs go to 2N (per case below if not this)
COMMON = ["output.every=50", "output.snapshot_every=0", "output.writers=[]", "run.parallel_min_items=0"]
# name: (scene, --set overrides[, N])
CASES = {
    "layer": ("scenes/shear_basic.yaml", []),
    # 0.1 um/s for 300 s (about 900 steps), then at rest: the split at N
    # and most random stops fall inside the hold, with the contacts aging.
    "healing_hold": ("scenes/shear_healing.yaml",
                     ["engines.wall.program=[{velocity: 0.1 um/s, duration: 300 s}, {velocity: 0 m/s, duration: 1e9 s}]"]),
    "static_dynamic": ("tests/restart/static_dynamic.yaml", []),
    # The rate-and-state law costs ~30x cundall_strack per contact (its
    # implicit slip-rate solve): fewer steps.
    "rate_state": ("tests/restart/rate_state.yaml", [], 300),
    # Disks settling onto flat walls: the disk-wall contact path.
    "flat_walls": ("tests/restart/flat_walls.yaml", [], 30000),
    # Three segments with ramps, the boundaries near steps 600 and 1500.
    "program_ramps": ("scenes/shear_basic.yaml",
                      ["engines.wall.program=[{velocity: 0.1 um/s, duration: 200 s}, "
                       "{velocity: 0.5 um/s, duration: 300 s, ramp: 100 s}, {velocity: 0.05 um/s, duration: 1e9 s, ramp: 200 s}]"]),
}


class Runner:
    def __init__(self, gouge, work):
        self.gouge, self.work = gouge, work

    def args(self, case, name, steps, threads, extra=()):
        scene, sets = CASES[case][:2]
        out = os.path.join(self.work, f"{case}_{name}.h5")
        a = [self.gouge, "run", os.path.join(ROOT, scene), "-q", "-o", out, "--threads", str(threads),
             "--set", f"run.steps={steps}", "--set", f"output.checkpoint={out[:-3]}.ckpt.h5"]
        for s in COMMON + sets + list(extra):
            a += ["--set", s]
        return a, out

    def run(self, args, expect=0):
        r = subprocess.run(args, capture_output=True, text=True, timeout=600)
        if r.returncode != expect:
            raise RuntimeError(f"exit {r.returncode} (expected {expect}): {' '.join(args)}\n{r.stdout}{r.stderr}")
        return r


def differences(ref, other, what):
    """Names whose bits differ (NaN equal to NaN), or that one side lacks."""
    bad = []
    for k in sorted(set(ref) | set(other)):
        if k not in ref or k not in other:
            bad.append(f"{what} {k}: only in {'the reference' if k in ref else 'this run'}")
            continue
        a, b = np.asarray(ref[k]), np.asarray(other[k])
        if a.shape != b.shape:
            bad.append(f"{what} {k}: shape {b.shape}, reference {a.shape}")
        elif a.dtype.kind in "fiub" and a.tobytes() != b.tobytes():
            n = int(np.count_nonzero(a != b)) if a.dtype.kind != "f" else int(np.count_nonzero(~((a == b) | (np.isnan(a) & np.isnan(b)))))
            bad.append(f"{what} {k}: {n} of {a.size} values differ")
        elif a.dtype.kind not in "fiub" and a.tolist() != b.tolist():
            bad.append(f"{what} {k}: differs")
    return bad


def compare(ref_out, out):
    ckpt = lambda p: p[:-3] + ".ckpt.h5"  # noqa: E731
    series = lambda p: {k: v for k, v in datasets(p).items() if k.startswith("series/")}  # noqa: E731
    return differences(datasets(ckpt(ref_out)), datasets(ckpt(out)), "checkpoint") + \
        differences(series(ref_out), series(out), "output")


def steps(case):
    return CASES[case][2] if len(CASES[case]) > 2 else STEPS


def stop_at_random(runner, case, name, sig, rng, duration, extra=()):
    """Starts the 2N-step run, sends `sig` at a random moment, resumes."""
    args, out = runner.args(case, name, 2 * steps(case), 1, extra)
    ckpt = out[:-3] + ".ckpt.h5"
    delay = rng.uniform(0.15, 0.85) * duration
    for _ in range(4):  # a run that ends before the signal (or before its first checkpoint) tests nothing: again, sooner/later
        for f in (out, ckpt):
            if os.path.exists(f):
                os.remove(f)
        p = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        # The signal at `delay`, and for kill -9 not before the first
        # checkpoint is on disk (the run may be fast enough that a fixed
        # delay misses the window between it and the run's end: the
        # thread team's faster one-thread step made that window ~0.3 s).
        start = time.time()
        while p.poll() is None:
            if time.time() - start >= delay and (sig != signal.SIGKILL or os.path.exists(ckpt)):
                p.send_signal(sig)
                break
            time.sleep(0.005)
        _, err = p.communicate(timeout=600)
        if p.returncode == 0:
            delay /= 2
            continue
        expected = -sig if sig == signal.SIGKILL else 128 + sig
        if p.returncode not in (expected, -sig):
            raise RuntimeError(f"{name}: exit {p.returncode} after signal {sig}: {err.decode()}")
        if not os.path.exists(ckpt):
            delay *= 1.5
            continue
        runner.run(args + ["--resume", ckpt])
        return out, f"stopped at {delay:.2f} s"
    raise RuntimeError(f"{case} {name}: could not stop the run between its first checkpoint and its end")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("gouge")
    ap.add_argument("--case", action="append", choices=sorted(CASES))
    ap.add_argument("--seed", type=int, default=None)
    ap.add_argument("--keep", action="store_true", help="keep the run directory")
    a = ap.parse_args()
    seed = a.seed if a.seed is not None else int.from_bytes(os.urandom(4), "little")
    rng = random.Random(seed)
    print(f"restart matrix: seed {seed} (--seed {seed} repeats the random stops)")
    work = tempfile.mkdtemp(prefix="gouge_restart_")
    runner = Runner(os.path.abspath(a.gouge), work)
    failures, checks = [], 0
    try:
        for case in a.case or sorted(CASES):
            n = steps(case)
            t0 = time.time()
            args, ref = runner.args(case, "continuous", 2 * n, 1)
            runner.run(args)
            duration = time.time() - t0
            variants = []
            for threads in (1, 2):  # split at N, resume to 2N
                args, out = runner.args(case, f"split_t{threads}", n, threads)
                runner.run(args)
                args2, _ = runner.args(case, f"split_t{threads}", 2 * n, threads)
                runner.run(args2 + ["--resume", out[:-3] + ".ckpt.h5"])
                variants.append((f"split at {n}, {threads} thread(s)", out))
            out, how = stop_at_random(runner, case, "sigterm", signal.SIGTERM, rng, duration)
            variants.append((f"SIGTERM, {how}", out))
            out, how = stop_at_random(runner, case, "sigkill", signal.SIGKILL, rng, duration,
                                      ["output.checkpoint_interval=0.2 s", "output.flush_interval=0.2 s"])
            variants.append((f"kill -9, {how}", out))
            for threads in (2, 3, 4):
                args, out = runner.args(case, f"threads{threads}", 2 * n, threads)
                runner.run(args)
                variants.append((f"continuous on {threads} threads", out))
            if case == (a.case or sorted(CASES))[0]:
                # The comparison must be able to fail: a timestep 1e-9
                # smaller must differ somewhere.
                args, out = runner.args(case, "control", 2 * n, 1, ["time.dt_safety=0.4999999995"])
                runner.run(args)
                differ = compare(ref, out)
                if not differ:
                    failures.append(f"{case}: the control run (dt changed by 1e-9) compared equal")
                    print(f"FAIL {case}: the control run with dt changed by 1e-9 compared equal: the comparison is blind")
                else:
                    print(f"ok   {case}: a control run with dt changed by 1e-9 differs ({len(differ)} datasets)")
            for label, out in variants:
                checks += 1
                bad = compare(ref, out)
                print(f"{'ok  ' if not bad else 'FAIL'} {case}: {label}")
                for b in bad[:8]:
                    print("       " + b)
                if bad:
                    failures.append(f"{case}: {label}")
            print(f"     {case}: reference {duration:.1f} s for {2 * n} steps")
    finally:
        if a.keep:
            print("runs kept in", work)
        else:
            shutil.rmtree(work, ignore_errors=True)
    print(f"restart matrix: {checks - len(failures)} of {checks} comparisons bit-identical (seed {seed})")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
