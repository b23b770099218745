#!/usr/bin/python3
"""Slide-hold-slide: friction relaxation during holds and the peak on
reloading, against hold time, with contact healing and without.

    /usr/bin/python3 validation/slide_hold_slide/analyze.py out/validation/slide_hold_slide
"""
import glob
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


def measure(path):
    s = gouge_h5.series(path)
    seg = s["wall.segment"]
    mu = s["friction"]
    st = s["shear_strain"]
    t = s["time"]
    before = seg == 0
    hold = seg == 1
    after = seg >= 2
    i_hold = np.argmax(hold)              # first sample of the hold
    strain_hold = st[i_hold]
    mu_ss = float(np.mean(mu[before & (st > strain_hold - 0.05)]))  # steady value before the hold
    # The last sample before the wall stops: right after it, grains coasting
    # on their inertia (I ~ 1e-3) push the stopped wall and the shear stress
    # swings for a few hundred seconds.
    mu_start = float(mu[i_hold - 1])
    mu_end = float(mu[hold][-1])          # at the end of the hold
    window = after & (st <= strain_hold + 0.02)
    mu_peak = float(np.max(mu[window]))
    age_end = float(s["mean_age"][hold][-1])
    return dict(mu_ss=mu_ss, mu_start=mu_start, mu_end=mu_end, mu_peak=mu_peak, relax=mu_start - mu_end,
                peak=mu_peak - mu_ss, age=age_end, t=t, mu=mu, st=st, seg=seg, t_hold=t[i_hold],
                hold_t=t[hold] - t[i_hold], hold_mu=mu[hold] - mu_start,
                wall=float(gouge_h5.attrs(path)["wall_seconds"]))


def main():
    d = sys.argv[1]
    res = {}
    for p in sorted(glob.glob(os.path.join(d, "b*_at*_hold*.h5"))):
        if p.endswith(".ckpt.h5"):
            continue
        m = re.search(r"b([0-9.]+)_at([0-9.]+)_hold([0-9]+)\.h5$", p)
        res[(float(m.group(1)), float(m.group(2)), float(m.group(3)))] = measure(p)
    bs = sorted({k[0] for k in res}, reverse=True)
    ats = sorted({k[1] for k in res})
    holds = sorted({k[2] for k in res})

    def ens(b, h, key):
        v = np.array([res[(b, a, h)][key] for a in ats])
        return v.mean(), v.std(ddof=1) / np.sqrt(len(v)) if len(v) > 1 else float("nan")

    fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
    # (a) one ensemble member around the hold, all hold times
    a0 = ats[0]
    for b, ls in zip(bs, ["-", ":"]):
        for h, c in zip(holds, plt.cm.viridis(np.linspace(0, 0.85, len(holds)))):
            r = res[(b, a0, h)]
            xs = r["st"] - r["st"][r["seg"] == 1][0]
            win = (r["seg"] != 1) & (np.abs(xs) < 0.03)
            ax[0].plot(xs[win], r["mu"][win], ls, color=c, lw=0.9,
                       label=(f"hold {h:g} s" if b == bs[0] else None))
    ax[0].set_xlabel("shear strain relative to the hold")
    ax[0].set_ylabel("µf")
    ax[0].set_title(f"hold at {a0:g} strain (solid: healing b = 0.01; dotted: b = 0)", fontsize=9)
    ax[0].legend(fontsize=7)
    # (b) relaxation during the longest hold, against log time, ensemble mean
    hmax = holds[-1]
    for b, ls in zip(bs, ["-", ":"]):
        for a in ats:
            r = res[(b, a, hmax)]
            ok = r["hold_t"] > 0
            ax[1].semilogx(r["hold_t"][ok], r["hold_mu"][ok], ls, lw=0.8, color="C0" if b else "C3",
                           label=(("healing b = 0.01" if b else "no healing") if a == ats[0] else None))
    ax[1].set_xlabel("time since the wall stopped [s]")
    ax[1].set_ylabel("µf − µf at the stop")
    ax[1].set_title(f"relaxation during the {hmax:g} s holds ({len(ats)} per case)", fontsize=9)
    ax[1].legend(fontsize=7)
    # (c) peak and relaxation against hold time, ensemble means ± standard error
    for b, mk in zip(bs, ["o-", "s:"]):
        lab = "healing b = 0.01" if b else "no healing"
        m = [ens(b, h, "peak") for h in holds]
        ax[2].errorbar(holds, [x[0] for x in m], yerr=[x[1] for x in m], fmt=mk, capsize=3, label=f"peak − steady, {lab}")
        m = [ens(b, h, "relax") for h in holds]
        ax[2].errorbar(holds, [x[0] for x in m], yerr=[x[1] for x in m], fmt=mk, alpha=0.45, capsize=3,
                       label=f"relaxation, {lab}")
    ax[2].set_xscale("log")
    ax[2].set_xlabel("hold time [s]")
    ax[2].set_ylabel("Δµ")
    ax[2].legend(fontsize=7)
    ax[2].set_title(f"ensemble means of {len(ats)} holds ± standard error", fontsize=9)
    fig.savefig(os.path.join(here, "slide_hold_slide.png"), dpi=130, bbox_inches="tight")

    lines = ["# Slide-hold-slide with contact healing", "",
             "Scene `scenes/slide_hold_slide.yaml`: the 2000-disk layer (same packing as shear_basic, µ0 = 0.3, no rolling,",
             "σn = 40 MPa) sheared at 0.1 µm/s, held (wall shear velocity 0, normal stress held), then reloaded at",
             "0.1 µm/s. Healing: µ = µ0 + b ln(t/t0), t0 = 1 s, age reset by slip. Control: b = 0. Each hold time is",
             f"repeated at {len(ats)} points of the shear history ({', '.join(f'{a:g}' for a in ats)} strain): the layer",
             "stick-slips, and one hold says little. Δµ peak = max µf within 2 % strain of reloading minus the mean over",
             "the 5 % before the hold; relaxation = µf when the wall stops minus µf at the end of the hold.",
             "Produced by `bash validation/slide_hold_slide/run.sh`.", "",
             "| b | hold [s] | peak − steady | relaxation | mean contact age at end of hold [s] | run time per run [s] |",
             "|---|---|---|---|---|---|"]
    for b in bs:
        for h in holds:
            p, pe = ens(b, h, "peak")
            rl, rle = ens(b, h, "relax")
            age = np.mean([res[(b, a, h)]["age"] for a in ats])
            wall = np.mean([res[(b, a, h)]["wall"] for a in ats])
            lines.append(f"| {b:g} | {h:g} | {p:.3f} ± {pe:.3f} | {rl:.3f} ± {rle:.3f} | {age:.0f} | {wall:.0f} |")
    lines.append("")
    for b in bs:
        peaks = [ens(b, h, "peak")[0] for h in holds]
        slope = np.polyfit(np.log10(holds), peaks, 1)[0]
        lines.append(f"- b = {b:g}: β = dΔµ_peak / dlog10(t_hold) = {slope:.4f} per decade.")
    diff = [ens(bs[0], h, "peak")[0] - ens(bs[-1], h, "peak")[0] for h in holds]
    lines.append(f"- healing minus control, peak: {', '.join(f'{x:.3f}' for x in diff)} for holds of "
                 f"{', '.join(f'{h:g}' for h in holds)} s.")
    lines += ["", "What this shows and what it does not:", "",
              "- Friction relaxes during every hold and peaks above the steady value on reloading, the more the",
              "  longer the hold, with healing and without it alike. At b = 0.01 the healing runs are not",
              "  distinguishable from the control within these ensembles.",
              "- The hold is dominated by inertia: at an inertial number of 1e-3 the layer carries a kinetic energy",
              "  comparable to its elastic energy, and when the wall stops the grains near it coast on and push it, so",
              "  the wall's shear stress swings (even reverses) for a few hundred seconds before the layer settles. The",
              "  relaxation is then mostly this settling. A more quasi-static layer (smaller mass scaling, I ~ 1e-4, ten",
              "  times more steps) is the next step, with larger b and more holds per case.",
              "", "![slide-hold-slide](slide_hold_slide.png)"]
    open(os.path.join(here, "report.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines[10:]))


if __name__ == "__main__":
    main()
