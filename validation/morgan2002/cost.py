#!/usr/bin/python3
"""What the full set costs on this machine, from work done and a measured rate.

The per-case wall times in the sweeps' status files overstate the cost
whenever more cases than cores ran at once (sessions shared the machine), so
the full set's time is built from two things that do not depend on that:

  steps     the steps every finished case of a sweep took (its output's step
            series; the same steps on any rerun: same inputs, same bits)
  rate      steps per second of one uncontended case of each kind (Fig. 1's
            base layer, the b = 0 control, healing, static/dynamic friction),
            measured with --measure: each kind run for a fixed number of
            steps, one at a time, the median of --rounds

Cost of a sweep = sum over its cases of steps / rate(kind), times the
slowdown of two cases running at once (measured too); the full set on two
cores is half of that, or the longest case where a sweep has fewer cases
than that takes.
Writes validation/morgan2002/cost.json and prints a table.

  /usr/bin/python3 validation/morgan2002/cost.py --measure [--rounds 3]   # run nothing else meanwhile
  /usr/bin/python3 validation/morgan2002/cost.py                          # the table from cost.json's rates
"""
import argparse
import fnmatch
import glob
import json
import os
import re
import statistics
import subprocess
import sys
import time

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
OUT = os.path.join(HERE, "cost.json")

# The sweeps of run.sh's full set, with the case-name pattern run.sh gives
# them (--only; None: every case), and what --extended adds.
FULL = [("fig1", None), ("fig3_slide", "*_b0"), ("fig3_continue", "*_b0"), ("fig5_holds_static", "control_*"),
        ("fig7_down", "*_b0"), ("fig7_up", "*_b0"), ("fig7_stay", "*_b0"), ("variant_reset_never_slide", None),
        ("variant_reset_never_holds", None), ("variant_reset_never_continue", None),
        ("variant_reset_never_steps_down", None), ("variant_reset_never_steps_up", None),
        ("variant_reset_never_steps_stay", None), ("more_packings_slide", None), ("more_packings_holds", None),
        ("variant_static_dynamic_slide", None), ("variant_static_dynamic_holds", None)]
EXTENDED = [("fig3_slide", "!*_b0"), ("fig3_continue", "!*_b0"), ("fig5_holds_static", "!control_*"),
            ("fig7_down", "!*_b0"), ("fig7_up", "!*_b0"), ("fig7_stay", "!*_b0"), ("fig5_holds", None),
            ("fig5_holds_slow", None), ("fig1_kappa", None), ("more_packings_continue", None),
            ("more_packings_steps_down", None), ("more_packings_steps_up", None), ("more_packings_steps_stay", None)]


# One representative case per kind, run from a packing for a fixed number
# of steps (the wall program is long enough never to end first).
KINDS = {
    "base": ["scenes/morgan2002/base.yaml", "--set", "engines.newton.rolling=0.5"],
    "control": ["scenes/morgan2002/shear.yaml", "--set", "engines.contact_healing.b=0"],
    "healing": ["scenes/morgan2002/shear.yaml"],
    "static_dynamic": ["scenes/morgan2002/shear_static_dynamic.yaml"],
}


def kind_of(sweep, case_set):
    if sweep.startswith("fig1"):
        return "base"
    if "static_dynamic" in sweep:
        return "static_dynamic"
    b = str(case_set.get("engines.contact_healing.b", "0.01"))
    return "control" if float(b) == 0 else "healing"


def sweep_cases(sweep):
    """(output dir, [(case name, kind)]) of a sweep file, from `gouge sweep --list`."""
    path = os.path.join(HERE, sweep + ".yaml")
    text = open(path).read()
    out_dir = re.search(r"^output_dir:\s*(\S+)", text, re.M).group(1)
    out_dir = out_dir if os.path.isabs(out_dir) else os.path.join(ROOT, out_dir)
    cases = []
    for m in re.finditer(r"^\s+- \{name: ([^,]+), set: \{(.*)$", text, re.M):
        b = re.search(r"engines\.contact_healing\.b: ([0-9.e-]+)", m.group(2))
        cases.append((m.group(1), kind_of(sweep, {"engines.contact_healing.b": b.group(1)} if b else {})))
    if re.search(r"^grid:", text, re.M):  # a grid (fig1, with a few explicit cases): every output there
        cases = [(os.path.basename(p)[:-3], kind_of(sweep, {})) for p in sorted(glob.glob(out_dir + "/*.h5"))
                 if not p.endswith(".ckpt.h5")]
    return out_dir, cases


def steps_of(path):
    try:
        with h5py.File(path, "r") as f:
            st = f["series/step"][()]
            return int(st[-1] - st[0])
    except (OSError, KeyError):
        return None


def measure(rounds, steps):
    gouge = os.path.join(ROOT, "build", "bin", "gouge")
    tmp = os.path.join(ROOT, "out", "cost")
    os.makedirs(tmp, exist_ok=True)
    rates = {}
    for kind, args in KINDS.items():
        times = []
        for r in range(rounds):
            cmd = [gouge, "run", *args, "-q", "-o", os.path.join(tmp, f"{kind}.h5"),
                   "--set", "particles.0.file=scenes/morgan2002/packings/seed1.txt",
                   "--set", "output.snapshot_every=0", "--set", f"run.steps={steps}"]
            t0 = time.perf_counter()
            subprocess.run(cmd, cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
            times.append(time.perf_counter() - t0)
        rates[kind] = steps / statistics.median(times)
        print(f"{kind:15s} {rates[kind]:8.0f} steps/s (median of {rounds}: {', '.join(f'{t:.1f}' for t in times)} s)")
    # A sweep runs two cases at once on the two cores: does each run as fast
    # as alone? Two healing cases side by side against the rate above.
    pair = []
    for r in range(rounds):
        t0 = time.perf_counter()
        procs = [subprocess.Popen([gouge, "run", *KINDS["healing"], "-q", "-o", os.path.join(tmp, f"pair{k}.h5"),
                                   "--set", "particles.0.file=scenes/morgan2002/packings/seed1.txt",
                                   "--set", "output.snapshot_every=0", "--set", f"run.steps={steps}"],
                                  cwd=ROOT, stdout=subprocess.DEVNULL) for k in range(2)]
        if any(p.wait() for p in procs):
            sys.exit("a paired run failed")
        pair.append(time.perf_counter() - t0)
    rates["pair_slowdown"] = statistics.median(pair) * rates["healing"] / steps
    print(f"two healing cases at once: {rates['pair_slowdown']:.2f}x the time of one alone")
    return rates


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--measure", action="store_true")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--steps", type=int, default=60000)
    a = ap.parse_args()
    prev = json.load(open(OUT)) if os.path.exists(OUT) else {}
    if a.measure:
        rates = measure(a.rounds, a.steps)
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True,
                                text=True).stdout.strip()
        prev = {"rates_steps_per_s": rates, "measured_at_commit": commit, "rounds": a.rounds, "steps": a.steps}
    rates = prev.get("rates_steps_per_s")
    if not rates:
        sys.exit("no rates: run with --measure first (on a quiet machine)")
    table, totals = {}, {"full": [0.0, 0.0], "extended": [0.0, 0.0]}
    for part, sweeps in (("full", FULL), ("extended", EXTENDED)):
        for sweep, pattern in sweeps:
            out_dir, cases = sweep_cases(sweep)
            if pattern:
                keep = not pattern.startswith("!")
                cases = [c for c in cases if fnmatch.fnmatchcase(c[0], pattern.lstrip("!")) == keep]
            cpu, longest, missing, steps = 0.0, 0.0, 0, 0
            for name, kind in cases:
                n = steps_of(os.path.join(out_dir, name + ".h5"))
                if n is None:
                    missing += 1
                    continue
                steps += n
                cpu += n / rates[kind] * rates.get("pair_slowdown", 1.0)
                longest = max(longest, n / rates[kind] * rates.get("pair_slowdown", 1.0))
            label = sweep + (f" [{pattern}]" if pattern else "")
            table[f"{part}: {label}"] = {"cases": len(cases), "missing": missing, "steps": steps, "cpu_s": cpu,
                                         "longest_s": longest}
            # A -j 2 sweep: half its work, but never less than its longest case.
            totals[part][0] += max(cpu / 2, longest)
            totals[part][1] += cpu
            print(f"{part:8s} {label:44s} {len(cases):4d} cases ({missing} not run) {steps / 1e6:7.1f} M steps "
                  f"{cpu / 3600:6.2f} core-h")
    prev["sweeps"] = table
    prev["full_set_hours_two_cores"] = totals["full"][0] / 3600
    prev["full_set_core_hours"] = totals["full"][1] / 3600
    prev["extended_extra_hours_two_cores"] = totals["extended"][0] / 3600
    print(f"full set: {totals['full'][1] / 3600:.2f} core-h, {totals['full'][0] / 3600:.2f} h on two cores; "
          f"--extended adds {totals['extended'][0] / 3600:.2f} h")
    with open(OUT, "w") as f:
        json.dump(prev, f, indent=1, sort_keys=True)


if __name__ == "__main__":
    main()
