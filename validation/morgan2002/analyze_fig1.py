#!/usr/bin/python3
"""Figure 1 of Morgan (2002) from the sweep validation/morgan2002/fig1.yaml:
steady mu_f (mean over 15-40 % strain) against mu_p for each rolling
fraction, with its error over the packings that have finished (standard
error of the packing means; with one packing, the block standard error of
that run, marked).

Writes the fig1_* keys of validation/morgan2002/summary.json (other keys are
kept), fig1_friction.png and fig1_table.md beside it.

  /usr/bin/python3 validation/morgan2002/analyze_fig1.py [out/morgan2002/fig1]
      [--summary PATH] [--quick] [--window 0.15:0.4]
"""
import argparse
import csv
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "validation", "lib"))
import gouge_h5  # noqa: E402

LO, HI = 0.15, 0.40
BASE = {"engines.cundall_strack.friction": "0.3", "engines.newton.rolling": "0",
        "engines.newton.rolling_method": "damping"}


def steady(path, LO, HI):
    s = gouge_h5.series(path)
    w = (s["shear_strain"] >= LO) & (s["shear_strain"] <= HI)
    mean, se = gouge_h5.block_mean(s["friction"][w], blocks=5)
    wall_work = s["work_in"][w][-1] - s["work_in"][w][0]
    damp = s["newton.damping_dissipation"][w][-1] - s["newton.damping_dissipation"][w][0]
    return {"top": mean, "top_block_se": se, "bottom": float(np.nanmean(s["friction_bottom"][w])),
            "sliding": float(np.mean(s["sliding_fraction"][w])),
            "damping_share": float(damp / wall_work) if wall_work else float("nan")}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", nargs="?", default=os.path.join(ROOT, "out", "morgan2002", "fig1"))
    ap.add_argument("--summary", default=os.path.join(HERE, "summary.json"))
    ap.add_argument("--quick", action="store_true", help="the quick set (run.sh --quick)")
    ap.add_argument("--window", default=f"{LO}:{HI}", help="steady-state shear strain window")
    a = ap.parse_args()
    out = a.out
    lo, hi = (float(x) for x in a.window.split(":"))
    dest = os.path.dirname(os.path.abspath(a.summary))
    groups = {}  # (method, mu_p, rolling) -> list of per-packing results
    wall = []
    with open(os.path.join(out, "index.csv")) as f:
        for row in csv.DictReader(f):
            if row["status"] != "finished":
                continue
            p = {k: (row.get(k) or BASE.get(k, "")) for k in BASE}
            key = (p["engines.newton.rolling_method"], float(p["engines.cundall_strack.friction"]),
                   float(p["engines.newton.rolling"]))
            r = steady(os.path.join(out, row["file"]), lo, hi)
            r["packing"] = row.get("particles.0.file") or "seed1"
            groups.setdefault(key, []).append(r)
            wall.append(float(row["wall_seconds"]))
    table = {}
    for (method, mu, roll), rs in sorted(groups.items()):
        tops = np.array([r["top"] for r in rs])
        n = len(rs)
        se = float(np.std(tops, ddof=1) / np.sqrt(n)) if n > 1 else rs[0]["top_block_se"]
        table.setdefault(method, {}).setdefault(f"{mu:g}", {})[f"{100 * roll:g}"] = {
            "mu_f": float(tops.mean()), "mu_f_se": se, "se_from": "packings" if n > 1 else "blocks of one run",
            "packings": n, "mu_f_bottom": float(np.mean([r["bottom"] for r in rs])),
            "sliding_fraction": float(np.mean([r["sliding"] for r in rs])),
            "damping_dissipation_share": float(np.mean([r["damping_share"] for r in rs]))}

    summary_path = a.summary
    summary = json.load(open(summary_path)) if os.path.exists(summary_path) else {}
    fig1 = table.get("damping", {})
    summary["fig1_mu_f"] = {mu: {roll: v["mu_f"] for roll, v in d.items()} for mu, d in fig1.items()}
    summary["fig1_mu_f_se"] = {mu: {roll: v["mu_f_se"] for roll, v in d.items()} for mu, d in fig1.items()}
    summary["fig1_detail"] = table
    summary.setdefault("runtime_s", {})["fig1"] = float(np.sum(wall))
    summary["fig1_cases_finished"] = len(wall)
    summary["quick"] = a.quick
    summary["fig1_strain_window"] = [lo, hi]
    with open(summary_path, "w") as f:
        json.dump(summary, f, indent=1, sort_keys=True)

    lines = ["| rolling method | µp | rolling % | µf (top) | SE | from | packings | µf bottom | sliding | damping / work |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for method, d in table.items():
        for mu, dd in d.items():
            for roll, v in sorted(dd.items(), key=lambda kv: -float(kv[0])):
                lines.append(f"| {method} | {mu} | {roll} | {v['mu_f']:.3f} | {v['mu_f_se']:.3f} | {v['se_from']} | "
                             f"{v['packings']} | {v['mu_f_bottom']:.3f} | {v['sliding_fraction']:.3f} | "
                             f"{v['damping_dissipation_share']:.3f} |")
    with open(os.path.join(dest, "fig1_table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 4.5))
    rolls = sorted({r for d in fig1.values() for r in d}, key=lambda r: -float(r))
    for roll in rolls:
        mus = sorted((float(mu) for mu in fig1 if roll in fig1[mu]))
        y = [fig1[f"{m:g}"][roll]["mu_f"] for m in mus]
        e = [fig1[f"{m:g}"][roll]["mu_f_se"] for m in mus]
        ax.errorbar(mus, y, yerr=e, marker="o", capsize=3, label=f"{roll} % rolling")
    ax.set_xlabel("interparticle friction µp")
    ax.set_ylabel("bulk friction µf (top wall)")
    ax.set_title(f"Fig. 1: µf against µp ({lo:.0%}-{hi:.0%} strain)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    for method, d in table.items():
        if "0.3" not in d:
            continue
        rs = sorted(d["0.3"], key=float)
        ax2.errorbar([float(r) for r in rs], [d["0.3"][r]["mu_f"] for r in rs],
                     yerr=[d["0.3"][r]["mu_f_se"] for r in rs], marker="o", capsize=3, label=f"rolling by {method}")
    ax2.set_xlabel("rolling %")
    ax2.set_ylabel("µf at µp = 0.3")
    ax2.set_title("the two ways of restricting rolling")
    ax2.legend(fontsize=8)
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(dest, "fig1_friction.png"), dpi=110)


if __name__ == "__main__":
    main()
