#!/usr/bin/python3
"""How fast branched runs forget each other (Morgan 2002, Figs. 5-6: branched
runs "decorrelate within ~5 % strain").

The holds of a family (fig5_holds.yaml or fig5_holds_static.yaml) branch
from one 138 % state and differ only by the time spent at rest, so after
the reload each hold T is a perturbed copy of the zero hold. For each
packing, family and hold T > 0, against the zero hold of the same packing
and family, as a function of the strain e since the reload began:

  D(e)      the RMS difference of µf over a window of WINDOW strain at e;
  D_unc     the same between zero holds of different packings (runs that
            share nothing), as one RMS over the whole reload: the level of
            two uncorrelated layers;
  e_d       the decorrelation strain, the first e at which D reaches half
            of D_unc (NaN if it never does within the reload).

Writes divergence.json, divergence_table.md and divergence.png into --dest
(default validation/morgan2002/).

  /usr/bin/python3 validation/morgan2002/analyze_divergence.py [--holds DIR] [--dest DIR] [--ramp 2755]
"""
import argparse
import itertools
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "validation", "lib"))
import gouge_h5  # noqa: E402

SEEDS = (1, 2, 3)
HOLDS = (1, 3, 10, 30, 100, 300, 1000, 3000, 10000)
FAMILIES = ("healing0.01", "healing0.03", "control", "frozen0.01")
WINDOW = 0.0025     # strain window of the RMS difference
GRID_STEP = 0.0005  # strain between evaluation points
THRESHOLD = 0.5     # decorrelated when D reaches this fraction of D_unc


def reload_curve(path, hold):
    """µf against strain since the reload began (segment 2 after a hold, 1 without)."""
    s = gouge_h5.series(path)
    seg = s["wall.segment"].astype(int)
    seg[0] = 0  # sample 0 shows the slide's program
    first = int(np.argmax(seg >= (2 if hold > 0 else 1)))
    e = s["shear_strain"][first:] - s["shear_strain"][first]
    return e, s["friction"][first:]


def windowed_rms(e1, m1, e2, m2, grid):
    """RMS of m1 - m2 (interpolated onto a fine common strain grid) over
    windows of WINDOW centred on each grid point."""
    hi = min(e1[-1], e2[-1])
    fine = np.arange(0.0, hi, GRID_STEP / 10)
    d = np.interp(fine, e1, m1) - np.interp(fine, e2, m2)
    out = []
    for g in grid:
        w = (fine >= g - WINDOW / 2) & (fine < g + WINDOW / 2)
        out.append(float(np.sqrt(np.mean(d[w] ** 2))) if w.sum() > 5 and g + WINDOW / 2 <= hi else np.nan)
    return np.array(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--holds", default=os.path.join(ROOT, "out", "morgan2002", "holds_static"))
    ap.add_argument("--dest", default=HERE)
    ap.add_argument("--ramp", type=float, default=2755.0, help="the reload ramp, s (for the label only)")
    a = ap.parse_args()
    curves = {}
    for fam, seed, hold in itertools.product(FAMILIES, SEEDS, (0,) + HOLDS):
        p = os.path.join(a.holds, f"{fam}_seed{seed}_hold{hold}.h5")
        if gouge_h5.finished(p):
            curves[(fam, seed, hold)] = reload_curve(p, hold)
    if not curves:
        sys.exit(f"no finished holds in {a.holds}")
    top = min(c[0][-1] for c in curves.values())
    grid = np.arange(WINDOW / 2, top - WINDOW / 2, GRID_STEP)
    result = {"window": WINDOW, "threshold": THRESHOLD, "holds_dir": os.path.relpath(a.holds, ROOT),
              "grid": [round(float(g), 5) for g in grid], "families": {}}
    lines = [f"Branched holds (reload ramp {a.ramp:g} s) against the zero hold of the same packing and family: "
             f"the strain since the reload began at which the RMS difference of µf (windows of {100 * WINDOW:g} %) "
             f"first reaches {THRESHOLD:g} of that between different packings. Median over packings and holds "
             "[range]; n pairs; never: pairs that stay below within the reload.", "",
             "| family | D_unc | holds | decorrelation strain (%) | n | never | D in the first window / D_unc |",
             "|---|---|---|---|---|---|---|"]
    for fam in FAMILIES:
        zeros = [curves[(fam, s, 0)] for s in SEEDS if (fam, s, 0) in curves]
        if len(zeros) < 2:
            continue
        # One level for the whole reload: windows of two uncorrelated runs
        # scatter (they agree by chance here and there).
        per_window = np.array([windowed_rms(*x, *y, grid) for x, y in itertools.combinations(zeros, 2)])
        unc = float(np.sqrt(np.nanmean(per_window ** 2)))
        fam_res = {"d_unc": unc, "pairs": {}}
        for group, holds in (("short (1-30 s)", (1, 3, 10, 30)), ("long (100-10000 s)", (100, 300, 1000, 3000, 10000))):
            eds, starts, never = [], [], 0
            for seed, hold in itertools.product(SEEDS, holds):
                if (fam, seed, hold) not in curves or (fam, seed, 0) not in curves:
                    continue
                d = windowed_rms(*curves[(fam, seed, hold)], *curves[(fam, seed, 0)], grid)
                frac = d / unc
                above = np.flatnonzero(frac >= THRESHOLD)
                ed = float(grid[above[0]]) if above.size else float("nan")
                fam_res["pairs"][f"seed{seed}_hold{hold}"] = {"decorrelation_strain": ed,
                                                              "d_over_unc": [round(float(x), 3) for x in frac]}
                starts.append(float(frac[0]))
                if np.isfinite(ed):
                    eds.append(ed)
                else:
                    never += 1
            if eds or never:
                med = f"{100 * np.median(eds):.2f} [{100 * min(eds):.2f}–{100 * max(eds):.2f}]" if eds else "—"
                lines.append(f"| {fam} | {unc:.3f} | {group} | {med} | {len(eds) + never} | {never} | "
                             f"{np.median(starts):.2f} |")
                fam_res[group] = {"median": float(np.median(eds)) if eds else float("nan"), "n": len(eds) + never,
                                  "never": never}
        result["families"][fam] = fam_res
    os.makedirs(a.dest, exist_ok=True)
    with open(os.path.join(a.dest, "divergence.json"), "w") as f:
        json.dump(result, f)
    with open(os.path.join(a.dest, "divergence_table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.4), sharey=True)
    cmap = plt.get_cmap("viridis")
    for ax, fam in zip(axes, ("control", "healing0.01")):
        r = result["families"].get(fam)
        if not r:
            continue
        for j, hold in enumerate(HOLDS):
            for seed in SEEDS:
                p = r["pairs"].get(f"seed{seed}_hold{hold}")
                if p:
                    ax.plot(100 * grid, p["d_over_unc"], color=cmap(j / (len(HOLDS) - 1)), lw=0.7,
                            label=f"{hold} s" if seed == SEEDS[0] else None)
        ax.axhline(THRESHOLD, color="k", ls="--", lw=0.8)
        ax.axhline(1.0, color="0.5", ls=":", lw=0.8)
        ax.set_xlabel("strain since the reload began (%)")
        ax.set_title(f"{fam}: branches against the zero hold", fontsize=9)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("RMS µf difference / that between packings")
    axes[0].legend(fontsize=6, ncol=2, title="hold", title_fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(a.dest, "divergence.png"), dpi=110)


if __name__ == "__main__":
    main()
