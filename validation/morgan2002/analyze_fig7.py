#!/usr/bin/python3
"""Figure 7 of Morgan (2002): x1/100 and x100 velocity steps.

From each 138 % state of a 0.1 um/s slide (out/morgan2002/slide), a step
down (fig7_down.yaml, 10 % strain; 6 % at a fixed mass) and from its end a
step back up (fig7_up.yaml, the same), and the slow leg continued
(fig7_stay.yaml, 1 %). Two kinds:
  fixed_inertia  the healing clock x100 at 0.1 um/s: exactly a step to
                 0.001 um/s with the density scaled by 1e4 (the inertial
                 number stays ~1e-3); only the contact ages feel the step
  fixed_density  the wall really goes to 0.001 um/s (I 1e-3 -> 1e-5)
each with healing (b 0.01) and without (b 0). Control at 0.1 um/s: the
continuation of the same slide to 158 % (out/morgan2002/continue); at
0.001 um/s and fixed inertia: the 0.001 um/s slide (its 30-150 % mean).

Per step, with µ_before the mean over the 2 % strain before the step:
  direct     the extreme of µf (max for up, min for down) within 0.5 %
             strain after the step, minus µ_before
  direct_paired  the extreme of µf(step) - µf(control) within 0.5 %, the
             control the run from the same state that did not step (the
             0.1 um/s continuation for a step down, the slow leg continued,
             steps_stay, for a step up): the shared fluctuations cancel
  evolution  the mean over the last 4 % of the leg minus µ_before
  slip length  slip_strain_ensemble: the strain at which the packings'
             mean transient has come back to 1/e of its extreme (efold_strain),
             error by the jackknife over packings, also in mean grain
             diameters (gamma h / d); slip_strain: a fit of
             c + A exp(-(g - g0)/gamma) to each leg, mean over packings
Errors: standard errors over packings (NaN with one packing).

  /usr/bin/python3 validation/morgan2002/analyze_fig7.py [--out DIR] [--summary PATH] [--seeds 1,2,3]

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
H_OVER_D = 9.0e-3 / 0.2e-3  # layer thickness / mean grain diameter
BEFORE, DIRECT, LATE = 0.02, 0.005, 0.04
GC_MIN, GC_MAX = 0.001, 0.3  # the slip lengths the fit can return
DEST = HERE


def fit_decay(g, mu, g0):
    """mu = c + A exp(-(g - g0)/gc): the gc of least squares (grid search,
    c and A linear), with its residual curve for an error estimate."""
    best = None
    for gc in np.logspace(np.log10(GC_MIN), np.log10(GC_MAX), 120):
        X = np.vstack([np.ones_like(g), np.exp(-(g - g0) / gc)]).T
        coef, *_ = np.linalg.lstsq(X, mu, rcond=None)
        r = float(np.sum((mu - X @ coef) ** 2))
        if best is None or r < best[0]:
            best = (r, gc, coef)
    return best[1], best[2]


def paired_direct(leg, control, direction):
    """The direct effect against the run that did not step: the extreme
    of mu_step - mu_control within DIRECT strain of the step, the control
    interpolated to the step leg's strains. The two start from one state
    and have not diverged yet, so the fluctuations they share cancel (a
    step that changes nothing gives exactly 0)."""
    if control is None:
        return float("nan")
    g, gc = leg["shear_strain"], control["shear_strain"]
    e0 = g[0]
    w = (g - e0 <= DIRECT) & (g <= gc[-1])
    if gc[0] > e0 + 1e-12 or gc[-1] < e0 + DIRECT * 0.99:
        return float("nan")
    d = leg["friction"][w] - np.interp(g[w], gc, control["friction"])
    return float(np.max(d) if direction == "up" else np.min(d))


def log_binned(legs, bins=40):
    """Each leg's mean in log-spaced bins of the strain since the step,
    over the bins every leg has a sample in: (bin centres, legs x bins)."""
    span = min(x[-1] for x, _ in legs)
    x0 = max(min(x[1] for x, _ in legs), span * 1e-4)
    edges = np.logspace(np.log10(x0), np.log10(span), bins + 1)
    rows = []
    for x, y in legs:
        k = np.digitize(x, edges) - 1
        rows.append([np.mean(y[k == i]) if np.any(k == i) else np.nan for i in range(bins)])
    rows = np.array(rows)
    ok = np.all(np.isfinite(rows), axis=0)
    return np.sqrt(edges[:-1] * edges[1:])[ok], rows[:, ok]


def efold_strain(legs, late=LATE, direct=DIRECT, bins=40):
    """The characteristic slip length of the packings' mean transient: the
    strain after the step at which mu - mu_late has come back to 1/e of
    its extreme within `direct` of the step (log-interpolated between
    log-spaced strain bins). No shape is assumed: the transients are not
    one exponential (a fast inertial part within 0.1 % and a slow
    recovery over ~1 %). mu_late is the mean transient's mean over the
    last `late` strain. Returns NaN when no extreme stands out (|A| less
    than twice the late part's scatter), the span of the legs when the
    transient has not decayed by their end."""
    span = min(x[-1] for x, _ in legs)
    xc, rows = log_binned(legs, bins)
    plateaus = np.array([np.mean(y[x >= span - late]) for x, y in legs])
    d = rows.mean(axis=0) - plateaus.mean()
    early = np.flatnonzero(xc <= direct)
    if len(early) == 0:
        return float("nan")
    k0 = early[np.argmax(np.abs(d[early]))]
    amp = d[k0]
    # Is there a transient? Its amplitude against the packings' scatter of it.
    per = rows[:, k0] - plateaus
    if len(legs) > 1 and abs(amp) < 2 * np.std(per, ddof=1) / np.sqrt(len(legs)):
        return float("nan")
    for k in range(k0 + 1, len(d)):
        if abs(d[k]) <= abs(amp) / np.e:
            # log-interpolate between bins k-1 and k
            f = (abs(d[k - 1]) - abs(amp) / np.e) / max(abs(d[k - 1]) - abs(d[k]), 1e-300)
            return float(np.exp(np.log(xc[k - 1]) + f * (np.log(xc[k]) - np.log(xc[k - 1]))))
    return float(span)


def ensemble_slip(legs):
    """efold_strain of the packings' legs with its jackknife error (leave
    one packing out)."""
    gc = efold_strain(legs)
    n = len(legs)
    out = {"slip_strain_ensemble": gc, "slip_diameters_ensemble": gc * H_OVER_D,
           "slip_strain_ensemble_se": float("nan"), "slip_diameters_ensemble_se": float("nan")}
    if n > 2:
        jk = np.array([efold_strain(legs[:i] + legs[i + 1:]) for i in range(n)])
        if np.all(np.isfinite(jk)):
            se = float(np.sqrt((n - 1) / n * np.sum((jk - jk.mean()) ** 2)))
            out.update({"slip_strain_ensemble_se": se, "slip_diameters_ensemble_se": se * H_OVER_D})
        else:
            # The transient does not stand out without one of the packings:
            # not determined (a no-op step's noise can pass the test once).
            out.update({"slip_strain_ensemble": float("nan"), "slip_diameters_ensemble": float("nan")})
    return out


def step_measures(before, leg, direction, control=None):
    e0 = leg["shear_strain"][0]
    wb = before["shear_strain"] >= before["shear_strain"][-1] - BEFORE
    mu_b = float(np.mean(before["friction"][wb]))
    g, mu = leg["shear_strain"], leg["friction"]
    wd = g - e0 <= DIRECT
    direct = float((np.max(mu[wd]) if direction == "up" else np.min(mu[wd])) - mu_b)
    wl = g >= g[-1] - LATE
    evolution = float(np.mean(mu[wl]) - mu_b)
    gc, coef = fit_decay(g, mu, e0)
    sl_b = float(np.mean(before["sliding_fraction"][wb]))
    return {"mu_before": mu_b, "direct": direct, "direct_paired": paired_direct(leg, control, direction),
            "evolution": evolution, "slip_strain": float(gc),
            "slip_diameters": float(gc * H_OVER_D), "fit_amplitude": float(coef[1]),
            "sliding_direct": float((np.max if direction == "up" else np.min)(leg["sliding_fraction"][wd]) - sl_b),
            "sliding_evolution": float(np.mean(leg["sliding_fraction"][wl]) - sl_b),
            "mu_late": float(np.mean(mu[wl])), "sliding_late": float(np.mean(leg["sliding_fraction"][wl])),
            "wall_seconds": float(leg.get("_wall_seconds", np.nan))}


def main():
    global SEEDS, DEST
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "morgan2002"))
    ap.add_argument("--summary", default=os.path.join(HERE, "summary.json"))
    ap.add_argument("--seeds", default="1,2,3")
    a = ap.parse_args()
    SEEDS = tuple(int(x) for x in a.seeds.split(","))
    DEST = os.path.dirname(os.path.abspath(a.summary))
    res, curves, legs = {}, {}, {}
    wall = 0.0
    for kind in ("fixed_inertia", "fixed_density"):
        for seed in SEEDS:
            for b in ("0.01", "0"):
                name = f"{kind}_seed{seed}_b{b}"
                pd = os.path.join(a.out, "steps_down", name + ".h5")
                pu = os.path.join(a.out, "steps_up", name + ".h5")
                ps = os.path.join(a.out, "slide", f"seed{seed}_v0.1_b{b}.h5")
                if not (gouge_h5.finished(pd) and gouge_h5.finished(pu) and gouge_h5.finished(ps)):
                    continue
                slide, down, up = gouge_h5.series(ps), gouge_h5.series(pd), gouge_h5.series(pu)
                wall += sum(float(gouge_h5.attrs(p).get("wall_seconds", 0)) for p in (pd, pu))
                down["_wall_seconds"] = gouge_h5.attrs(pd).get("wall_seconds", np.nan)
                up["_wall_seconds"] = gouge_h5.attrs(pu).get("wall_seconds", np.nan)
                # The paired controls: the 0.1 um/s continuation from the same
                # 138 % state (the step down's) and the slow leg continued at
                # its own velocity (the step up's, steps_stay).
                cont = os.path.join(a.out, "continue", f"seed{seed}_v0.1_b{b}.h5")
                cont = gouge_h5.series(cont) if gouge_h5.finished(cont) else None
                stay = os.path.join(a.out, "steps_stay", name + ".h5")
                stay = gouge_h5.series(stay) if gouge_h5.finished(stay) else None
                res[(kind, seed, b, "down")] = step_measures(slide, down, "down", cont)
                res[(kind, seed, b, "up")] = step_measures(down, up, "up", stay)
                curves[(kind, seed, b)] = (slide, down, up, cont)
                for d, leg in (("down", down), ("up", up)):
                    legs[(kind, seed, b, d)] = (leg["shear_strain"] - leg["shear_strain"][0],
                                                leg["friction"] - res[(kind, seed, b, d)]["mu_before"])
    print(f"{len(res)} steps")
    table = {}
    for kind in ("fixed_inertia", "fixed_density"):
        for b in ("0.01", "0"):
            for d in ("down", "up"):
                rr = [res[k] for k in res if k[0] == kind and k[2] == b and k[3] == d]
                if not rr:
                    continue
                row = {"branches": len(rr)}
                for key in rr[0]:
                    row[key], row[key + "_se"] = gouge_h5.mean_se([r[key] for r in rr])
                row.update(ensemble_slip([legs[k] for k in sorted(legs) if k[0] == kind and k[2] == b and k[3] == d]))
                table[f"{kind}_b{b}_{d}"] = row
    summary = json.load(open(a.summary)) if os.path.exists(a.summary) else {}
    fi_up, fi_down = table.get("fixed_inertia_b0.01_up", {}), table.get("fixed_inertia_b0.01_down", {})
    fd_up, fd_down = table.get("fixed_density_b0.01_up", {}), table.get("fixed_density_b0.01_down", {})
    summary.update({
        # The paper's steps are at a fixed mass: the fixed-density steps.
        **{f"fig7_{name}_{d}{se}": row.get(key + se)
           for d, row in (("up", fd_up), ("down", fd_down)) for se in ("", "_se")
           for name, key in (("slip_length_strain", "slip_strain_ensemble"),
                             ("slip_length_diameters", "slip_diameters_ensemble"),
                             ("direct", "direct"), ("direct_paired", "direct_paired"), ("evolution", "evolution"))},
        "fig7_fixed_inertia_slip_length_strain_up": fi_up.get("slip_strain_ensemble"),
        "fig7_fixed_inertia_slip_length_strain_up_se": fi_up.get("slip_strain_ensemble_se"),
        "fig7_fixed_inertia_slip_length_strain_down": fi_down.get("slip_strain_ensemble"),
        "fig7_fixed_inertia_slip_length_strain_down_se": fi_down.get("slip_strain_ensemble_se"),
        "fig7_table": table,
        # Every branch on its own (accuracy.md §4.4 quotes packing 1's).
        "fig7_branches": {f"{k[0]}_seed{k[1]}_b{k[2]}_{k[3]}": r for k, r in res.items()},
    })
    # The steady-state rate dependence at a fixed density (what the paper's
    # runs had): the evolution of the two x100 steps, per e-fold of velocity,
    # d mu / d ln V = (evolution up - evolution down) / (2 ln 100).
    for b, key in (("0.01", "fig4_dmu_dlnv_healing"), ("0", "fig4_dmu_dlnv_fixed_density_control")):
        up_, dn = table.get(f"fixed_density_b{b}_up"), table.get(f"fixed_density_b{b}_down")
        if up_ and dn:
            summary[key] = (up_["evolution"] - dn["evolution"]) / (2 * np.log(100))
            summary[key + "_se"] = float(np.hypot(up_["evolution_se"], dn["evolution_se"]) / (2 * np.log(100)))
            summary[key + "_branches"] = up_["branches"]
    for b, key in (("0.01", "fig7_dmu_dlnv_fixed_inertia_steps"), ("0", "fig7_dmu_dlnv_fixed_inertia_steps_control")):
        up_, dn = table.get(f"fixed_inertia_b{b}_up"), table.get(f"fixed_inertia_b{b}_down")
        if up_ and dn:
            summary[key] = (up_["evolution"] - dn["evolution"]) / (2 * np.log(100))
            summary[key + "_se"] = float(np.hypot(up_["evolution_se"], dn["evolution_se"]) / (2 * np.log(100)))
    with open(a.summary, "w") as f:
        json.dump(summary, f, indent=1, sort_keys=True)
    summary.setdefault("runtime_s", {})["fig7"] = wall
    with open(a.summary, "w") as f:
        json.dump(summary, f, indent=1, sort_keys=True)
    with open(os.path.join(DEST, "fig7_table.md"), "w") as f:
        f.write("Velocity steps at 138 % (down) and 144 % or 148 % (up) strain; µf changes relative to the mean over "
                "the 2 % before the step; direct, paired: against the branch from the same state that did not step; "
                "slip length: the strain at which the packings' mean transient is back to 1/e of its extreme "
                "(jackknife error; nan: no transient above the packings' scatter with every packing left out in turn); ± SE over packings (nan: one packing).\n\n")
        f.write("| kind | b | step | branches | direct | direct, paired | evolution | slip length (strain) | "
                "(grain diameters) | sliding: direct | sliding: evolution |\n|---|---|---|---|---|---|---|---|---|---|---|\n")
        for key, r in table.items():
            kind, rest = key.split("_b", 1)
            b, d = rest.split("_")
            f.write(f"| {kind} | {b} | {d} | {r['branches']} | {r['direct']:+.3f} ± {r['direct_se']:.3f} | "
                    f"{r['direct_paired']:+.3f} ± {r['direct_paired_se']:.3f} | "
                    f"{r['evolution']:+.3f} ± {r['evolution_se']:.3f} | "
                    f"{r['slip_strain_ensemble']:.4f} ± {r['slip_strain_ensemble_se']:.4f} | "
                    f"{r['slip_diameters_ensemble']:.2f} ± {r['slip_diameters_ensemble_se']:.2f} | "
                    f"{r['sliding_direct']:+.3f} | {r['sliding_evolution']:+.3f} |\n")
    plots(curves)
    plot_transients(legs)


def plots(curves):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(13, 7.5), sharex=True)
    for col, kind in enumerate(("fixed_density", "fixed_inertia")):
        for b, color in (("0.01", "k"), ("0", "0.6")):
            c = curves.get((kind, SEEDS[0], b))
            if not c:
                continue
            slide, down, up, cont = c
            w = slide["shear_strain"] >= 1.30
            for row, key in enumerate(("friction", "sliding_fraction")):
                ax = axes[row, col]
                sc = 100 if key == "sliding_fraction" else 1
                ax.plot(slide["shear_strain"][w], slide[key][w] * sc, color=color, lw=0.6)
                ax.plot(down["shear_strain"], down[key] * sc, color=color, lw=0.6, alpha=0.8, ls="-",
                        label=f"steps, b {b}" if row == 0 else None)
                ax.plot(up["shear_strain"], up[key] * sc, color=color, lw=0.6)
                if cont is not None:
                    ax.plot(cont["shear_strain"], cont[key] * sc, color="C0" if b != "0" else "C9", lw=0.5,
                            alpha=0.6, label=f"constant 0.1 µm/s, b {b}" if row == 0 else None)
                for e in (down["shear_strain"][0], up["shear_strain"][0]):
                    ax.axvline(e, color="r", lw=0.6, ls=":")
        axes[0, col].set_title(("(a) fixed density: 0.1 → 0.001 → 0.1 µm/s" if kind == "fixed_density" else
                                "(c) fixed inertia: healing clock ×100, then ×1"), fontsize=9)
        axes[0, col].set_ylabel("µf")
        axes[1, col].set_ylabel("sliding contacts (%)")
        axes[1, col].set_xlabel("shear strain")
        axes[0, col].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(DEST, "fig7_steps.png"), dpi=110)
    plt.close(fig)


def plot_transients(legs):
    """The packings' mean transient after each fixed-mass step (mu minus
    the mean over the 2 % before the step) against the strain since the
    step on a log axis, +- SE over packings, with healing and without."""
    if not any(k[0] == "fixed_density" for k in legs):
        return  # the quick set has none
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2))
    for col, d in enumerate(("down", "up")):
        ax = axes[col]
        for b, color in (("0.01", "k"), ("0", "0.55")):
            ll = [legs[k] for k in sorted(legs) if k[0] == "fixed_density" and k[2] == b and k[3] == d]
            if not ll:
                continue
            xc, rows = log_binned(ll)
            m = rows.mean(axis=0)
            se = rows.std(axis=0, ddof=1) / np.sqrt(len(ll)) if len(ll) > 1 else 0 * m
            ax.plot(xc, m, color=color, lw=1.2, label=f"b {b} ({len(ll)} packings)")
            ax.fill_between(xc, m - se, m + se, color=color, alpha=0.2, lw=0)
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xscale("log")
        ax.set_xlabel("shear strain since the step")
        ax.set_ylabel("µf − µf before the step")
        ax.set_title("fixed mass, 0.1 → 0.001 µm/s" if d == "down" else "fixed mass, 0.001 → 0.1 µm/s", fontsize=9)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(DEST, "fig7_transients.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
