#!/usr/bin/python3
"""gouge study: error against run time for the settings a study chooses.

Varies one setting at a time around a scene, runs the variants as a
`gouge sweep` (independent processes, resumable), measures each variant's
error against its family's reference and its run time, and writes a table
(CSV and JSON) and a work-precision plot (error against run time, log-log,
one curve per varied setting).

  /usr/bin/python3 validation/lib/study.py SCENE --out DIR \
      --vary time.dt_safety=0.1,0.2,0.8 --vary engines.newton.damping=0,0.1 \
      [--realize time.dt_safety=0.5000000005,0.4999999995] \
      [--set key=value ...] [--window shear_strain:0.1:0.3] \
      [--mean friction --mean sliding_fraction] [--change volume_strain] \
      [--reference first|FILE.h5] [-j N] [--gouge build/bin/gouge]

Each --vary family's first value is its reference (list the most converged
setting first: smallest dt, smallest I, ...) unless --reference gives an
output file (a YADE run, a finer gouge run) that every case is compared
with. The unvaried scene is the case `base`, a point of every family;
--realize adds round-off realizations of it, whose scatter is the noise
floor a systematic error must exceed. Metrics: the mean of each --mean
series and the change of each --change series over the window, and the RMS
difference of the first --mean series' curve over it.
"""
import argparse
import csv
import json
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gouge_h5  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def measure(path, window, means, changes):
    """Steady-state numbers of one run over window = (series, lo, hi)."""
    s = gouge_h5.series(path)
    x = s[window[0]]
    w = (x >= window[1]) & (x <= window[2])
    out = {m: float(np.mean(s[m][w])) for m in means}
    out.update({c: float(np.interp(window[2], x, s[c]) - np.interp(window[1], x, s[c])) for c in changes})
    grid = np.linspace(window[1], window[2], 200)
    out["_curve"] = np.interp(grid, x, s[means[0]])
    return out


def analyze(out_dir, families, realizations, window, means, changes, reference_file=None):
    """families: {name: [case, ...]} with the reference first. Returns the
    result dict (also written to out_dir/study.json and study.csv)."""
    wall = {}
    with open(os.path.join(out_dir, "index.csv")) as f:
        for row in csv.DictReader(f):
            if row["status"] == "finished":
                wall[row["case"]] = float(row["wall_seconds"])
    m = {c: measure(os.path.join(out_dir, c + ".h5"), window, means, changes) for c in wall}
    keys = means + changes
    ext = measure(reference_file, window, means, changes) if reference_file else None
    real = [c for c in realizations if c in m]
    noise = {}
    if len(real) > 1:
        noise = {k: float(np.std([m[c][k] for c in real], ddof=1)) for k in keys}
        noise["curve_rms"] = float(np.sqrt(np.mean([np.mean((m[c]["_curve"] - m[real[0]]["_curve"]) ** 2)
                                                    for c in real[1:]])))
    result = {"window": list(window), "realizations": real, "realization_scatter_std": noise,
              "reference": reference_file or "first case of each family", "families": {}}

    # A point's round-off realizations are the cases named <case>_r1, _r2, ...
    # (the base's are `realizations`): a point is their mean, with their
    # scatter, so a reader can tell a systematic error from noise point by point.
    def group(c):
        if c == (realizations[0] if realizations else None):
            return real
        return [c] + sorted(x for x in m if x.startswith(c + "_r") and x[len(c) + 2:].isdigit())

    def point(c):
        g = group(c)
        p = {k: float(np.mean([m[x][k] for x in g])) for k in keys}
        p.update({k + "_scatter": float(np.std([m[x][k] for x in g], ddof=1)) if len(g) > 1 else float("nan")
                  for k in keys})
        p["_n"], p["_curve"], p["_wall"] = len(g), m[c]["_curve"], float(np.mean([wall[x] for x in g]))
        return p

    for fam, cases in families.items():
        present = [c for c in cases if c in m]
        if not present:
            continue
        ref = ext if ext else point(present[0])  # the most converged case that has run
        rows = []
        for c in present:
            pc = point(c)
            r = {"case": c, "wall_s": pc["_wall"], "realizations": pc["_n"]}
            for k in keys:
                r[k] = pc[k]
                r[k + "_scatter"] = pc[k + "_scatter"]
                r[k + "_error"] = abs(pc[k] - ref[k])
                # The error's standard error: both points' scatter over their realizations.
                r[k + "_error_se"] = float(np.hypot(pc[k + "_scatter"] / np.sqrt(pc["_n"]),
                                                    ref.get(k + "_scatter", 0.0) / np.sqrt(ref.get("_n", 1))))
            r["curve_rms_error"] = float(np.sqrt(np.mean((pc["_curve"] - ref["_curve"]) ** 2)))
            rows.append(r)
        result["families"][fam] = {"reference": "file" if ext else present[0], "rows": rows}
    with open(os.path.join(out_dir, "study.json"), "w") as f:
        json.dump(result, f, indent=1)
    with open(os.path.join(out_dir, "study.csv"), "w", newline="") as f:
        w = csv.writer(f)
        cols = ["wall_s"] + [k for key in keys for k in (key, key + "_error")] + ["curve_rms_error"]
        w.writerow(["family", "case"] + cols)
        for fam, F in result["families"].items():
            for r in F["rows"]:
                w.writerow([fam, r["case"]] + [r[c] for c in cols])
    return result


def plot(result, keys, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(keys), figsize=(4.7 * len(keys), 4.2), squeeze=False)
    noise = result["realization_scatter_std"]
    for ax, k in zip(axes[0], keys):
        for fam, F in result["families"].items():
            rows = [r for r in F["rows"] if r["case"] != F["reference"]]
            if not rows:
                continue
            err = [max(r[k + "_error"], 1e-6) for r in rows]
            se = [r.get(k + "_error_se", float("nan")) for r in rows]
            line, = ax.loglog([r["wall_s"] for r in rows], err, "o-", label=fam)
            if any(np.isfinite(se)):  # each point's standard error from its realizations
                ax.errorbar([r["wall_s"] for r in rows], err, yerr=[min(e, x) if np.isfinite(x) else 0 for e, x in zip(err, se)],
                            fmt="none", ecolor=line.get_color(), elinewidth=0.8, capsize=2)
            for r in rows:
                ax.annotate(r["case"], (r["wall_s"], max(r[k + "_error"], 1e-6)), fontsize=6)
        if k in noise:
            ax.axhline(noise[k], color="k", ls="--", lw=1, label="realization scatter (std)")
        ax.set_xlabel("run time (s)")
        ax.set_ylabel(f"|{k} - reference|")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def case_name(key, value):
    return key.split(".")[-1] + "=" + str(value).replace(" ", "").replace("/", "_")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene")
    ap.add_argument("--out", required=True)
    ap.add_argument("--vary", action="append", default=[], help="KEY=v1,v2,... (first: the reference)")
    ap.add_argument("--realize", default="", help="KEY=v1,v2: round-off realizations of the base case")
    ap.add_argument("--set", action="append", default=[], dest="sets")
    ap.add_argument("--window", default="shear_strain:0.1:0.3")
    ap.add_argument("--mean", action="append", default=[])
    ap.add_argument("--change", action="append", default=[])
    ap.add_argument("--reference", default="first")
    ap.add_argument("-j", type=int, default=1)
    ap.add_argument("--gouge", default=os.path.join(ROOT, "build", "bin", "gouge"))
    a = ap.parse_args()
    means = a.mean or ["friction"]
    w = a.window.split(":")
    window = (w[0], float(w[1]), float(w[2]))
    os.makedirs(a.out, exist_ok=True)

    cases = [{"name": "base"}]
    families, realizations = {}, ["base"]
    for v in a.vary:
        key, values = v.split("=", 1)
        fam = []
        for val in values.split(","):
            cases.append({"name": case_name(key, val), "set": {key: val}})
            fam.append(case_name(key, val))
        families[key] = fam[:1] + ["base"] + fam[1:]
    if a.realize:
        key, values = a.realize.split("=", 1)
        for k, val in enumerate(values.split(",")):
            cases.append({"name": f"base_r{k + 1}", "set": {key: val}})
            realizations.append(f"base_r{k + 1}")
    sweep = os.path.join(a.out, "study_sweep.yaml")
    with open(sweep, "w") as f:
        json.dump({"sweep": 1, "scene": os.path.abspath(a.scene), "output_dir": os.path.abspath(a.out),
                   "set": a.sets, "cases": cases}, f, indent=1)  # JSON is YAML
    subprocess.run([a.gouge, "sweep", sweep, "-j", str(a.j)], check=True)
    ref = None if a.reference == "first" else os.path.abspath(a.reference)
    result = analyze(a.out, families, realizations, window, means, a.change, ref)
    plot(result, means + a.change, os.path.join(a.out, "study_work_precision.png"),
         f"{os.path.basename(a.scene)}: error against run time")
    for fam, F in result["families"].items():
        for r in F["rows"]:
            print(fam, r["case"], f"{r['wall_s']:.2f} s",
                  " ".join(f"{k} {r[k]:.4g} (err {r[k + '_error']:.2g})" for k in means + a.change))


if __name__ == "__main__":
    main()
