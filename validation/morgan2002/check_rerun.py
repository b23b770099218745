#!/usr/bin/python3
"""A sweep run again into another directory against the committed run: the
same bits, and its time against cost.py's estimate.

  /usr/bin/python3 validation/morgan2002/check_rerun.py SWEEP RERUN_DIR WALL_SECONDS [--jobs 2]

SWEEP names a sweep of the full set (e.g. fig1); RERUN_DIR holds the same
cases run again (the sweep file with another output_dir) and WALL_SECONDS is
how long that rerun took from start to end. Every series and snapshot
dataset of every case must equal the original's bit for bit (the run's wall
times and the like are attributes, not compared). Prints the result and
adds it to cost.json under "reruns".
"""
import argparse
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "lib"))
import cost  # noqa: E402
from gouge_h5 import datasets  # noqa: E402


def same(a, b):
    if a.shape != b.shape or a.dtype != b.dtype:
        return False
    if a.dtype.kind == "f":
        return np.array_equal(a.view(np.uint8), b.view(np.uint8))
    return np.array_equal(a, b)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep")
    ap.add_argument("rerun_dir")
    ap.add_argument("wall_seconds", type=float)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    out_dir, cases = cost.sweep_cases(a.sweep)
    prev = json.load(open(cost.OUT))
    rates = prev["rates_steps_per_s"]
    predicted, differ, compared = 0.0, [], 0
    for name, kind in cases:
        orig, new = os.path.join(out_dir, name + ".h5"), os.path.join(a.rerun_dir, name + ".h5")
        if not os.path.exists(new):
            differ.append(name + " (not rerun)")
            continue
        n = cost.steps_of(orig)
        predicted += n / rates[kind] * rates.get("pair_slowdown", 1.0)
        da, db = datasets(orig), datasets(new)
        bad = sorted(k for k in da if k not in db or not same(da[k], db[k]))
        compared += 1
        if bad:
            differ.append(f"{name}: {', '.join(bad[:4])}")
    predicted_wall = predicted / a.jobs
    result = {"cases": len(cases), "compared": compared, "identical": compared - len(differ),
              "differ": differ[:20], "wall_s": a.wall_seconds, "predicted_wall_s": predicted_wall,
              "measured_over_predicted": a.wall_seconds / predicted_wall if predicted_wall else None}
    prev.setdefault("reruns", {})[a.sweep] = result
    with open(cost.OUT, "w") as f:
        json.dump(prev, f, indent=1, sort_keys=True)
    print(f"{a.sweep}: {result['identical']} of {len(cases)} cases identical bit for bit; wall {a.wall_seconds:.0f} s "
          f"against {predicted_wall:.0f} s predicted ({result['measured_over_predicted']:.2f}x)")
    for d in differ[:20]:
        print("  differs:", d)
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
