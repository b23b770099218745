#!/usr/bin/python3
"""Sheared layers in gouge and YADE from one starting packing: mean steady µf
(block-averaged standard errors), dilatancy, sliding fraction, the µf
distributions side by side, and run times.

    compare_layers.py out/validation/yade/layers [TAG]
Writes validation/yade/layers[_TAG].png and layers[_TAG]_table.md.
"""
import glob
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "lib"))
import gouge_h5  # noqa: E402

STEADY = 0.1


def summary(path):
    s = gouge_h5.series(path)
    a = gouge_h5.attrs(path)
    w = s["shear_strain"] > STEADY
    return {"mu": gouge_h5.block_mean(s["friction"][w]), "mu_bottom": gouge_h5.block_mean(s["friction_bottom"][w]),
            "dilatancy": float(s["volume_strain"][-1]), "sliding": gouge_h5.block_mean(s["sliding_fraction"][w]),
            "seconds": float(a["wall_seconds"]), "steps": int(s["step"][-1]), "series": s}


d = sys.argv[1]
tag = "_" + sys.argv[2] if len(sys.argv) > 2 else ""
cases = sorted({re.sub(r"\.(gouge|yade)\.h5$", "", os.path.basename(p))
                for p in glob.glob(os.path.join(d, "mu*_roll*.gouge.h5")) + glob.glob(os.path.join(d, "mu*_roll*.yade.h5"))})
rows = []
fig, axs = plt.subplots(2, max(1, len(cases)), figsize=(5 * max(1, len(cases)), 7), squeeze=False)
for c, case in enumerate(cases):
    g = summary(os.path.join(d, case + ".gouge.h5"))
    y = summary(os.path.join(d, case + ".yade.h5"))
    diff = g["mu"][0] - y["mu"][0]
    tol = max(0.02, 2 * np.hypot(g["mu"][1], y["mu"][1]))
    rows.append((case, g, y, diff, tol))
    ax = axs[0][c]
    for name, r in (("gouge", g), ("YADE", y)):
        ax.plot(r["series"]["shear_strain"], r["series"]["friction"], lw=0.8, label=name)
    ax.set_title(case.replace("_", ", ").replace("roll0", "no rolling").replace("roll1", "free rolling"), fontsize=9)
    ax.set_xlabel("shear strain")
    ax.set_ylabel("µf (top wall)")
    ax.legend(fontsize=8)
    ax = axs[1][c]
    bins = np.linspace(0, 1, 41)
    for name, r in (("gouge", g), ("YADE", y)):
        s = r["series"]
        v = s["friction"][s["shear_strain"] > STEADY]
        ax.hist(v[np.isfinite(v)], bins=bins, histtype="step", density=True, label=name)
    ax.set_xlabel(f"µf, strain > {STEADY}")
    ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(here, f"layers{tag}.png"), dpi=120)

lines = ["| case | µf gouge | µf YADE | difference | tolerance max(0.02, 2 SE) | dilatancy gouge / YADE | sliding gouge / YADE | run time gouge / YADE |",
         "|---|---|---|---|---|---|---|---|"]
for case, g, y, diff, tol in rows:
    lines.append(f"| {case} | {g['mu'][0]:.3f} ± {g['mu'][1]:.3f} | {y['mu'][0]:.3f} ± {y['mu'][1]:.3f} | {diff:+.3f} "
                 f"{'✓' if abs(diff) <= tol else '✗'} | {tol:.3f} | {100*g['dilatancy']:.2f} % / {100*y['dilatancy']:.2f} % | "
                 f"{100*g['sliding'][0]:.1f} % / {100*y['sliding'][0]:.1f} % | {g['seconds']:.0f} s / {y['seconds']:.0f} s ({g['steps']} steps) |")
open(os.path.join(here, f"layers{tag}_table.md"), "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
