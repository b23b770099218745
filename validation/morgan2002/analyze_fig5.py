#!/usr/bin/python3
"""Figures 5-6 of Morgan (2002): slide-hold-slide from the fig5_holds sweep.

Each case branches from a 138 % state of a 0.1 um/s slide
(out/morgan2002/slide/seed<k>_v0.1_b<B>.ckpt.h5): the wall ramps to rest
over --ramp seconds (830 s ~ 300 contact times in fig5_holds.yaml, 2755 s ~
1000 in fig5_holds_static.yaml; a sudden stop unloads the layer through the
shear wave it radiates, validation/accuracy/hold_ramp.json), holds for T,
ramps back to 0.1 um/s and slides 5 % strain. Segments: 0 ramp down, 1 hold (T > 0),
then the reload.

Families (validation/morgan2002/fig5_holds.yaml): healing0.01, healing0.03
(the b 0.01 / 0.03 slides held with their healing), control (the b 0 slide,
no healing anywhere) and frozen0.01 (the b 0.01 slide with its healing clock
stopped at the branch: the paired control).

Measured per case:
  mu_stop   µf at the end of the ramp down (the stop)
  relax     µf at the end of the hold minus mu_stop
  peak      the highest µf within the first --peak-window of strain of the
            reload (0.5 %: the 830 s ramp up covers ~0.46 %; 1.6 % for the
            2755 s ramp, which covers ~1.5 %), minus mu_stop: the strength at
            which the layer first yields; peak2 the same within
            --peak-window-wide (2 %; 3.1 % for the 2755 s ramp)
beta = d peak / d log10 T over T >= 1 s, per packing, then mean and SE over
packings (and a pooled regression over all points); healing against the
control and, paired per packing and hold, healing0.01 - frozen0.01.

Writes fig5_holds.png, fig6_healing.png, fig5_table.md and the fig6_* keys
of summary.json.

  /usr/bin/python3 validation/morgan2002/analyze_fig5.py [--holds DIR] [--summary PATH]
      [--seeds 1,2,3] [--hold-times 0,1,3,...] [--ramp 830] [--peak-window 0.005 --peak-window-wide 0.02]

Figures and tables go beside the summary (the quick set: run.sh --quick).
"""
import argparse
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "validation", "lib"))
import gouge_h5  # noqa: E402

SEEDS = (1, 2, 3)
HOLDS = (0, 1, 3, 10, 30, 100, 300, 1000, 3000, 10000)
PEAK_WINDOW = 0.005
PEAK_WINDOW_WIDE = 0.02
FAMILIES = ("healing0.01", "healing0.03", "control", "frozen0.01")
DEST = HERE
RAMP_S = 830  # the ramps of fig5_holds.yaml (make_branch_sweeps.py), s; --ramp
T_C = 2.76  # contact response time pi sqrt(m/kn) of the layer at density scale 3.6e15, s


def measure(path, hold):
    s = gouge_h5.series(path)
    # Sample 0 is the branch point: it shows the slide's quantities (its
    # program over, segment 1). The branch's segments: 0 ramp down, 1 hold
    # (hold > 0), then the reload (and one past it after the last step).
    seg = s["wall.segment"].astype(int)
    seg[0] = 0
    reload_segment = 2 if hold > 0 else 1
    t, mu, e = s["time"], s["friction"], s["shear_strain"]
    # The stop: the last sample at or before the end of the ramp down (samples
    # are 50 steps, 5.7 s, apart: the first one after it may already be in
    # the reload of a 1 s or 3 s hold).
    i_stop = max(int(np.searchsorted(t - t[0], RAMP_S * (1 + 1e-9), side="right")) - 1, 0)
    i_reload = int(np.argmax(seg >= reload_segment))   # first sample of the reload
    mu_stop = float(mu[i_stop])
    after = (t >= t[i_stop]) & (t <= t[i_stop] + 10 * T_C)
    reload = (seg >= reload_segment) & (e - e[i_reload] <= PEAK_WINDOW)
    i_peak = np.flatnonzero(reload)[np.argmax(mu[reload])]
    wide = (seg >= reload_segment) & (e - e[i_reload] <= PEAK_WINDOW_WIDE)
    return {
        "mu_f_before": float(mu[0]), "mu_stop": mu_stop,
        "change_10_t_c": float(np.max(np.abs(mu[after] - mu_stop))),
        "relax": float(mu[i_reload - 1] - mu_stop) if i_reload > i_stop else 0.0,
        "peak": float(mu[i_peak] - mu_stop), "peak_strain": float(e[i_peak] - e[i_reload]),
        "peak2": float(np.max(mu[wide]) - mu_stop),
        "min_reload": float(np.min(mu[wide]) - mu_stop),
        "sliding_stop": float(s["sliding_fraction"][i_stop]),
        "sliding_end_hold": float(s["sliding_fraction"][max(i_reload - 1, i_stop)]),
        "volume_change_reload": float(s["volume_strain"][-1] - s["volume_strain"][i_reload]),
        # Mean contact age gained over the hold (the healing clock at work;
        # 0 with the clock stopped).
        "age_gain_hold": float(s["mean_age"][max(i_reload - 1, i_stop)] - s["mean_age"][i_stop]) if "mean_age" in s else 0.0,
        # The mean contact friction gained over the hold: what healing does
        # at the contacts, to compare with what the layer's peak does.
        "mu_gain_hold": float(s["mean_mu"][max(i_reload - 1, i_stop)] - s["mean_mu"][i_stop]) if "mean_mu" in s else 0.0,
        "wall_seconds": float(gouge_h5.attrs(path).get("wall_seconds", 0)),
        "_series": s, "_i_stop": i_stop, "_i_reload": i_reload,
    }


def fit_beta(points):
    """Slope of y against log10 T and its regression standard error."""
    x = np.log10([p[0] for p in points])
    y = np.array([p[1] for p in points])
    if len(x) < 3:
        return float("nan"), float("nan")
    A = np.vstack([x, np.ones_like(x)]).T
    coef, res, *_ = np.linalg.lstsq(A, y, rcond=None)
    dof = len(x) - 2
    s2 = float(np.sum((y - A @ coef) ** 2) / dof)
    se = np.sqrt(s2 / np.sum((x - x.mean()) ** 2))
    return float(coef[0]), float(se)


def main():
    global SEEDS, HOLDS, DEST, RAMP_S, PEAK_WINDOW, PEAK_WINDOW_WIDE
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--holds", default=os.path.join(ROOT, "out", "morgan2002", "holds"))
    ap.add_argument("--summary", default=os.path.join(HERE, "summary.json"))
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--hold-times", default=",".join(str(h) for h in HOLDS))
    ap.add_argument("--ramp", type=float, default=RAMP_S, help="the ramps down and up of the sweep, s")
    ap.add_argument("--peak-window", type=float, default=PEAK_WINDOW,
                    help="strain after the reload starts within which the peak is taken (cover the ramp)")
    ap.add_argument("--peak-window-wide", type=float, default=PEAK_WINDOW_WIDE)
    ap.add_argument("--label", default="Slide-hold-slide at 138 % strain, 0.1 µm/s",
                    help="what the holds are, for the table's first line")
    a = ap.parse_args()
    SEEDS = tuple(int(x) for x in a.seeds.split(","))
    HOLDS = tuple(int(x) for x in a.hold_times.split(","))
    DEST = os.path.dirname(os.path.abspath(a.summary))
    RAMP_S, PEAK_WINDOW, PEAK_WINDOW_WIDE = a.ramp, a.peak_window, a.peak_window_wide
    cases = {}
    for fam in FAMILIES:
        for seed in SEEDS:
            for hold in HOLDS:
                p = os.path.join(a.holds, f"{fam}_seed{seed}_hold{hold}.h5")
                if gouge_h5.finished(p):
                    cases[(fam, seed, hold)] = measure(p, hold)
    print(f"{len(cases)} hold cases")

    def pts(fam, key, seeds=SEEDS):
        return [(h, cases[(fam, s_, h)][key]) for s_ in seeds for h in HOLDS if h > 0 and (fam, s_, h) in cases]

    results = {}
    for fam in FAMILIES:
        r = {}
        for key in ("peak", "peak2", "relax"):
            per_seed = [fit_beta(pts(fam, key, (s_,)))[0] for s_ in SEEDS if len(pts(fam, key, (s_,))) >= 3]
            m, se = gouge_h5.mean_se(per_seed)
            pb, pse = fit_beta(pts(fam, key)) if len(pts(fam, key)) >= 3 else (float("nan"), float("nan"))
            r[key] = {"beta": m, "beta_se": se, "packings": len(per_seed), "beta_pooled": pb, "beta_pooled_se": pse,
                      "points": len(pts(fam, key))}
        # Static holds: the change over the first 10 t_c after the stop (holds
        # of at least 10 t_c; a zero hold reloads at once).
        r["max_change_10_t_c"] = float(max([c["change_10_t_c"] for k, c in cases.items()
                                            if k[0] == fam and k[2] >= 10 * T_C] or [np.nan]))
        r["max_change_10_t_c_by_packing"] = {
            str(seed): float(max(c["change_10_t_c"] for k, c in cases.items() if k[0] == fam and k[1] == seed
                                 and k[2] >= 10 * T_C))
            for seed in SEEDS if any(k[0] == fam and k[1] == seed and k[2] >= 10 * T_C for k in cases)}
        longest = [c for k, c in cases.items() if k[0] == fam and k[2] == max(HOLDS)]
        r["age_gain_longest_hold"] = float(np.mean([c["age_gain_hold"] for c in longest])) if longest else float("nan")
        r["mu_gain_longest_hold"] = float(np.mean([c["mu_gain_hold"] for c in longest])) if longest else float("nan")
        results[fam] = r
    # Healing against its controls.
    for fam in ("healing0.01", "healing0.03"):
        for ctrl in ("control", "frozen0.01"):
            if ctrl == "frozen0.01" and fam != "healing0.01":
                continue
            h, c = results[fam]["peak"], results[ctrl]["peak"]
            sep = (h["beta"] - c["beta"]) / np.hypot(h["beta_se"], c["beta_se"])
            entry = {"separation_in_se": float(sep)}
            if ctrl == "frozen0.01":
                diffs = []
                for s_ in SEEDS:
                    d = [(hh, cases[(fam, s_, hh)]["peak"] - cases[(ctrl, s_, hh)]["peak"]) for hh in HOLDS
                         if hh > 0 and (fam, s_, hh) in cases and (ctrl, s_, hh) in cases]
                    if len(d) >= 3:
                        diffs.append(fit_beta(d)[0])
                m, se = gouge_h5.mean_se(diffs)
                entry.update({"paired_beta": m, "paired_beta_se": se, "packings": len(diffs),
                              "paired_separation_in_se": float(m / se) if se > 0 else float("nan")})
            results[f"{fam}_vs_{ctrl}"] = entry

    summary = json.load(open(a.summary)) if os.path.exists(a.summary) else {}
    h, c = results["healing0.01"]["peak"], results["control"]["peak"]
    summary.update({
        "fig6_beta_healing": h["beta"], "fig6_beta_healing_se": h["beta_se"],
        "fig6_beta_control": c["beta"], "fig6_beta_control_se": c["beta_se"],
        "fig6_beta_separation_se": results["healing0.01_vs_control"]["separation_in_se"],
        "fig6_beta_healing_b0.03": results["healing0.03"]["peak"]["beta"],
        "fig6_beta_healing_b0.03_se": results["healing0.03"]["peak"]["beta_se"],
        "fig6_paired_beta_vs_frozen": results["healing0.01_vs_frozen0.01"].get("paired_beta"),
        "fig6_paired_beta_vs_frozen_se": results["healing0.01_vs_frozen0.01"].get("paired_beta_se"),
        "fig6_detail": results,
        "fig6_cases": len(cases),
    })
    summary.setdefault("runtime_s", {})["fig5_6"] = float(sum(c["wall_seconds"] for c in cases.values()))
    with open(a.summary, "w") as f:
        json.dump(summary, f, indent=1, sort_keys=True)

    with open(os.path.join(DEST, "fig5_table.md"), "w") as f:
        w, ww = f"{100 * PEAK_WINDOW:g} %", f"{100 * PEAK_WINDOW_WIDE:g} %"
        f.write(f"{a.label}; ramps of {RAMP_S:g} s (~{round(RAMP_S / T_C, -2):.0f} t_c) down and up. Means ± SE over packings.\n\n")
        f.write("| family | hold (s) | packings | µf at stop | max change in 10 t_c | relaxation in hold | "
                f"peak ({w}) − µf at stop | peak ({ww}) − µf at stop | lowest µf in {ww} − µf at stop |\n"
                "|---|---|---|---|---|---|---|---|---|\n")
        for fam in FAMILIES:
            for hold in HOLDS:
                cc = [cases[(fam, s_, hold)] for s_ in SEEDS if (fam, s_, hold) in cases]
                if not cc:
                    continue
                col = {k: gouge_h5.mean_se([c[k] for c in cc])
                       for k in ("mu_stop", "relax", "peak", "peak2", "min_reload")}
                f.write(f"| {fam} | {hold} | {len(cc)} | {col['mu_stop'][0]:.3f} | "
                        f"{max(c['change_10_t_c'] for c in cc):.3f} | {col['relax'][0]:+.3f} ± {col['relax'][1]:.3f} | "
                        f"{col['peak'][0]:+.3f} ± {col['peak'][1]:.3f} | {col['peak2'][0]:+.3f} ± {col['peak2'][1]:.3f} | "
                        f"{col['min_reload'][0]:+.3f} ± {col['min_reload'][1]:.3f} |\n")
        f.write("\nβ = d(quantity)/d log10(hold time), holds ≥ 1 s; per packing, then mean ± SE over packings; "
                "pooled: one fit to all points ± its regression SE.\n\n"
                f"| family | β peak ({w}) | pooled | β peak ({ww}) | β relaxation |\n|---|---|---|---|---|\n")
        for fam in FAMILIES:
            r = results[fam]
            f.write(f"| {fam} | {r['peak']['beta']:+.4f} ± {r['peak']['beta_se']:.4f} ({r['peak']['packings']}) | "
                    f"{r['peak']['beta_pooled']:+.4f} ± {r['peak']['beta_pooled_se']:.4f} | "
                    f"{r['peak2']['beta']:+.4f} ± {r['peak2']['beta_se']:.4f} | "
                    f"{r['relax']['beta']:+.4f} ± {r['relax']['beta_se']:.4f} |\n")
        f.write("\n")
        for key, r in results.items():
            if "_vs_" in key:
                f.write(f"- {key.replace('_vs_', ' against ')}: β differs by {r['separation_in_se']:.1f} SE")
                if "paired_beta" in r:
                    f.write(f"; paired per packing and hold: Δβ = {r['paired_beta']:+.4f} ± {r['paired_beta_se']:.4f}"
                            f" ({r['paired_separation_in_se']:.1f} SE)")
                f.write("\n")
    plots(cases, results)


def plots(cases, results):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    cmap = plt.get_cmap("viridis")
    fig, axes = plt.subplots(2, 3, figsize=(15, 8))
    # The curves of the first healing family present (b 0.01 in the main set).
    shown = next((f for f in FAMILIES if f.startswith("healing") and any(k[0] == f for k in cases)), "healing0.01")
    for j, hold in enumerate(HOLDS):
        c = cases.get((shown, SEEDS[0], hold))
        if not c:
            continue
        s, i0 = c["_series"], c["_i_stop"]
        e = s["shear_strain"] - s["shear_strain"][0]
        color = cmap(j / (len(HOLDS) - 1))
        for ax, key, scale in zip(axes[0], ("friction", "sliding_fraction", "volume_strain"), (1, 100, 100)):
            ax.plot(e, s[key] * scale, color=color, lw=0.7, label=f"{hold} s")
        if hold in ([h for h in (100, 1000) if h in HOLDS] or list(HOLDS[-2:])):  # the paper's (d)-(f)
            t = s["time"] - s["time"][i0]
            for fam, ls in ((shown, "-"), ("frozen0.01", "--"), ("control", ":")):
                cc = cases.get((fam, SEEDS[0], hold))
                if not cc:
                    continue
                tt = cc["_series"]["time"] - cc["_series"]["time"][cc["_i_stop"]]
                for ax, key, scale in zip(axes[1], ("friction", "sliding_fraction", "volume_strain"), (1, 100, 100)):
                    ax.plot(tt, cc["_series"][key] * scale, color=color, lw=0.7, ls=ls, label=f"{hold} s, {fam}")
    for ax, yl in zip(axes[0], ("(a) µf", "(b) sliding contacts (%)", "(c) volume strain (%)")):
        ax.set_xlabel("shear strain since 138 %")
        ax.set_ylabel(yl)
    for ax, yl in zip(axes[1], ("(d) µf", "(e) sliding contacts (%)", "(f) volume strain (%)")):
        ax.set_xlabel("time since the stop (s)")
        ax.set_ylabel(yl)
        ax.set_xlim(-RAMP_S - 70, 4000)
    axes[0, 0].legend(fontsize=6, ncol=2, title=f"hold ({shown}, packing {SEEDS[0]})", title_fontsize=6)
    axes[1, 0].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(DEST, "fig5_holds.png"), dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(1, 2, figsize=(13, 4.6))
    styles = {"healing0.01": ("k", "healing b 0.01"), "healing0.03": ("C3", "healing b 0.03"),
              "control": ("0.6", "control b 0"), "frozen0.01": ("C0", "b 0.01, clock stopped at the branch")}
    for ax, key, title in zip(axes, ("peak", "relax"), (f"peak µf on reloading (first {100 * PEAK_WINDOW:g} %) − µf at the stop",
                                                        "µf at the end of the hold − µf at the stop")):
        for fam, (color, label) in styles.items():
            p = [(h, cases[(fam, s_, h)][key]) for s_ in SEEDS for h in HOLDS if h > 0 and (fam, s_, h) in cases]
            if not p:
                continue
            ax.semilogx([q[0] for q in p], [q[1] for q in p], "o", color=color, ms=3, alpha=0.7)
            r = results[fam][key]
            x = np.log10([q[0] for q in p])
            y = np.array([q[1] for q in p])
            if np.isfinite(r["beta_pooled"]):
                icpt = y.mean() - r["beta_pooled"] * x.mean()
                xx = np.array([0, 4])
                ax.semilogx(10 ** xx, icpt + r["beta_pooled"] * xx, "-", color=color,
                            label=f"{label}: β = {r['beta']:+.4f} ± {r['beta_se']:.4f}")
        ax.set_xlabel("hold time (s)")
        ax.set_ylabel(title, fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6)
    axes[0].set_title(f"Figure 6: healing on reloading, {len(SEEDS)} packings (dots), fits (lines)", fontsize=9)
    axes[1].set_title("relaxation during the hold", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(DEST, "fig6_healing.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
