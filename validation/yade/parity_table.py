#!/usr/bin/python3
"""The table of the step-by-step parity runs (run_parity.sh): per scene, the
largest relative differences of gouge against YADE (state, particle forces
and torques, contact forces), the horizon at which gouge and YADE part by
more than the tolerance, and the horizon of YADE against itself with every
Young's modulus one ulp higher: the horizon two correct codes can hope to
reach in a chaotic scene.

    parity_table.py OUT_DIR [TABLE.md]   (default validation/yade/parity_table.md)

Verdict per scene:
  - "round-off": no step beyond the tolerance;
  - "round-off, chaotic": gouge and YADE part beyond the tolerance, as a
    chaotic scene's round-off does: their difference starts small (below
    EARLY over the first 100 steps) and then grows at the rate YADE's own
    difference from itself (every Young's modulus one ulp higher) grows at
    over the same steps: the slopes of log10 of the two differences, fitted
    over the steps where gouge's goes from 1e-9 to 1e-5, within a factor
    SLOPE_FACTOR. The codes add forces in other orders every step, a seed
    100-1000x larger than one ulp of E (and the servo divides the small
    force error by the stiffness, which amplifies it further), so they part
    earlier than YADE from itself;
  - "DIFFER": any other departure.
"""
import glob
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

EARLY = 1e-10
SLOPE_FACTOR = 1.5


def log_curve(r):
    return np.log10(np.maximum(np.asarray(r["curve"], dtype=float), 1e-30))


def growth(gy, yy):
    """Slopes (decades per 1000 steps) of both differences over the steps
    where gouge's grows from 1e-9 to 1e-5 (or to the end), or None."""
    if not gy.get("curve") or not (yy or {}).get("curve"):
        return None
    a, b, every = log_curve(gy), log_curve(yy), gy["curve_every"]
    lo = int(np.argmax(a > -9)) if np.any(a > -9) else None
    if lo is None:
        return None
    hi = int(np.argmax(a > -5)) if np.any(a > -5) else len(a)
    if hi - lo < 10 or len(b) < hi:
        return None
    t = np.arange(lo, hi) * every
    return np.polyfit(t, a[lo:hi], 1)[0] * 1000, np.polyfit(t, b[lo:hi], 1)[0] * 1000


def figure(curves, path):
    """log10 of the largest difference per 100 steps, gouge–YADE and
    YADE–YADE(E + 1 ulp), for the scenes that part."""
    n = len(curves)
    if n == 0:
        return
    fig, axs = plt.subplots(1, n, figsize=(3.6 * n, 3.4), sharey=True, layout="constrained", squeeze=False)
    for ax, (scene, gy, yy) in zip(axs[0], curves):
        t = np.arange(len(gy["curve"])) * gy["curve_every"]
        ax.semilogy(t, gy["curve"], color="C0", lw=1, label="gouge − YADE")
        ax.semilogy(t[: len(yy["curve"])], yy["curve"], color="C1", lw=1, label="YADE − YADE (E + 1 ulp)")
        ax.axhline(1e-9, color="0.5", lw=0.6, ls=":")
        ax.set_title(scene, fontsize=9)
        ax.set_xlabel("step")
        ax.set_ylim(1e-17, 10)
    axs[0][0].set_ylabel("largest relative difference")
    axs[0][0].legend(fontsize=7, loc="lower right")
    fig.savefig(path, dpi=110)
    plt.close(fig)


here = os.path.dirname(os.path.abspath(__file__))
d = sys.argv[1]
table = sys.argv[2] if len(sys.argv) > 2 else os.path.join(here, "parity_table.md")


def title(scene):
    path = os.path.join(here, "parity", scene + ".yaml")
    for line in open(path):
        if line.startswith("title:"):
            return line.split(":", 1)[1].strip().strip('"').removeprefix("parity: ")
    return ""


def fmt(x):
    return "—" if x is None else f"{x:.1e}"


rows, bad, curves = [], [], []
for p in sorted(glob.glob(os.path.join(d, "*.parity.json"))):
    scene = os.path.basename(p)[: -len(".parity.json")]
    gy = json.load(open(p))
    selfp = os.path.join(d, scene + ".self.json")
    yy = json.load(open(selfp)) if os.path.exists(selfp) else None
    hg, hy = gy["horizon"], (yy or {}).get("horizon")
    slopes = growth(gy, yy)
    early = gy["curve"][0] if gy.get("curve") else float("inf")
    rate = f"{slopes[0]:.2f} / {slopes[1]:.2f}" if slopes else "—"
    if hg is not None and yy:
        curves.append((scene, gy, yy))
    if hg is None:
        verdict = "round-off"
    elif early < EARLY and slopes and 1 / SLOPE_FACTOR <= slopes[0] / slopes[1] <= SLOPE_FACTOR:
        verdict = "round-off, chaotic"
    else:
        verdict = "DIFFER"
        bad.append(scene)
    part = lambda k: fmt(gy[k]["max_rel_diff"]) if k in gy else "not compared"
    rows.append(f"| `{scene}` | {title(scene)} | {gy['steps']} | {part('state')} | {part('forces')} | {part('contacts')} "
                f"| {gy.get('contacts', {}).get('max_count', '—')} | {hg if hg is not None else 'none'} "
                f"| {hy if hy is not None else ('none' if yy else '—')} | {rate} | {verdict} |")
lines = [
    "| scene | what it exercises | steps | state | forces, torques | contact forces | contacts (max) "
    "| horizon gouge–YADE | horizon YADE–YADE(E+1 ulp) | growth gouge–YADE / YADE–YADE (decades per 1000 steps, same steps) | verdict |",
    "|---|---|---|---|---|---|---|---|---|---|---|",
] + rows
open(table, "w").write("\n".join(lines) + "\n")
figure(curves, os.path.join(os.path.dirname(table), "parity_growth.png"))
print("\n".join(lines))
if bad:
    sys.exit("parity_table: gouge and YADE differ beyond round-off on: " + ", ".join(bad))
