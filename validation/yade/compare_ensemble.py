#!/usr/bin/python3
"""An ensemble of starting packings, each sheared in gouge and in YADE
(validation/yade/run_ensemble.sh): per-run mean steady µf (block-averaged
standard errors), dilatancy, sliding fraction and run time, then ensemble
statistics per code and the comparison of the two codes.

    compare_ensemble.py out/validation/yade/ensemble [TAG] [--tol T]
Reads seed<S>_mu<µ>_roll<r>.gouge.h5 and .yade.h5; a seed counts when both
files exist and are closed (root attr `status` starting with `finished`).
Writes validation/yade/ensemble[_TAG]_table.md and ensemble[_TAG].png (one
pair per case; the case name is added to the file names when there are
several cases).

Realizations differ: two chaotic runs from different packings (or even from
the same one) need not reach the same steady µf within their block standard
errors. The honest error of an ensemble mean is therefore the spread between
packings, std / sqrt(n) over the n per-packing means. The codes agree when
the difference of ensemble means is within max(0.02, 2 × combined SE), the
criterion of the single-packing comparison (compare_layers.py). The paired
comparison takes gouge − YADE packing by packing. With --tol T (issue P5b:
0.015) the codes agree when the difference is within T itself, and the line
says whether the ensemble resolves T (2 × combined SE below T) or not.
"""
import glob
import os
import re
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "lib"))
import gouge_h5  # noqa: E402

STEADY = 0.1
CODES = ("gouge", "yade")
LABEL = {"gouge": "gouge", "yade": "YADE"}
COLOR = {"gouge": "C0", "yade": "C1"}
NAME = re.compile(r"seed(\d+)_(mu[0-9.]+_roll\d+)\.(gouge|yade)\.h5$")


def complete(path):
    """Why `path` cannot be used yet, or None when it is a closed run."""
    if not os.path.isfile(path):
        return "missing"
    try:
        with h5py.File(path, "r") as f:
            status = f.attrs.get("status", b"")
            status = status.decode() if isinstance(status, bytes) else str(status)
            if "series" not in f:
                return "no /series"
    except OSError as e:  # still being written, or truncated
        return f"unreadable ({e.__class__.__name__})"
    return None if status.startswith("finished") else f"status '{status}'"


def summary(path):
    s = gouge_h5.series(path)
    a = gouge_h5.attrs(path)
    w = s["shear_strain"] > STEADY
    return {"mu": gouge_h5.block_mean(s["friction"][w]), "dilatancy": float(s["volume_strain"][-1]),
            "sliding": gouge_h5.block_mean(s["sliding_fraction"][w])[0], "seconds": float(a["wall_seconds"]),
            "steps": int(s["step"][-1]), "series": s}


def find_runs(d):
    """{case: {seed: {code: summary}}} for the seeds whose two files are complete."""
    names = {}
    for p in glob.glob(os.path.join(d, "seed*_mu*_roll*.*.h5")):
        m = NAME.search(os.path.basename(p))
        if m:
            names.setdefault(m.group(2), set()).add(int(m.group(1)))
    runs = {}
    for case, seeds in sorted(names.items()):
        for seed in sorted(seeds):
            paths = {c: os.path.join(d, f"seed{seed}_{case}.{c}.h5") for c in CODES}
            why = {c: complete(p) for c, p in paths.items()}
            if any(why.values()):
                print(f"skipping seed {seed} {case}: " + ", ".join(f"{c} {w}" for c, w in why.items() if w))
                continue
            runs.setdefault(case, {})[seed] = {c: summary(p) for c, p in paths.items()}
            # More gouge realizations of the packing, when they are there:
            # NAME.gouge_<tag>.h5 (run_realizations.sh: unsorted rows; or an
            # older build): the same scene, another summation order.
            # And YADE's: NAME.yade_<tag>.h5 (yade_scene.py --perturb: E one ulp higher).
            for code in CODES:
                extra = {}
                for q in sorted(glob.glob(os.path.join(d, f"seed{seed}_{case}.{code}_*.h5"))):
                    tag = os.path.basename(q)[len(f"seed{seed}_{case}.{code}_"):-3]
                    if not tag.endswith(".ckpt") and complete(q) is None:
                        extra[tag] = summary(q)
                runs[case][seed][code + "_realizations"] = extra
    return runs


def mean_se(values):
    """Mean over packings and its standard error std / sqrt(n) (nan for n < 2)."""
    v = np.asarray(values, dtype=float)
    se = float(v.std(ddof=1) / np.sqrt(len(v))) if len(v) > 1 else float("nan")
    return float(v.mean()), se


def ensemble(seeds):
    """Per code: ensemble mean ± SE of µf, dilatancy, sliding, seconds; and the paired differences."""
    e = {}
    for c in CODES:
        r = [seeds[s][c] for s in seeds]
        e[c] = {"mu": mean_se([x["mu"][0] for x in r]), "dilatancy": mean_se([x["dilatancy"] for x in r]),
                "sliding": mean_se([x["sliding"] for x in r]), "seconds": mean_se([x["seconds"] for x in r]),
                "block_se": float(np.mean([x["mu"][1] for x in r])),
                "spread": float(np.std([x["mu"][0] for x in r], ddof=1)) if len(r) > 1 else float("nan")}
    e["paired_mu"] = mean_se([seeds[s]["gouge"]["mu"][0] - seeds[s]["yade"]["mu"][0] for s in seeds])
    e["paired_dilatancy"] = mean_se([seeds[s]["gouge"]["dilatancy"] - seeds[s]["yade"]["dilatancy"] for s in seeds])
    return e


FIXED_TOL = float(sys.argv[sys.argv.index("--tol") + 1]) if "--tol" in sys.argv else None


def verdict(diff, se, what, tolerance=True):
    """A line comparing `diff` with its combined standard error `se`
    (µf: against the tolerance; dilatancy, in %: the number of SE only)."""
    n_se = abs(diff) / se if se > 0 else float("nan")
    if not tolerance:
        return f"{what}: difference {100*diff:+.3f} %, combined SE {100*se:.3f} % ({n_se:.1f} SE)"
    if FIXED_TOL is not None:
        ok = "✓ within" if abs(diff) <= FIXED_TOL else "✗ outside"
        res = ("resolves it" if 2 * se < FIXED_TOL else "does not resolve it") if np.isfinite(se) else "needs 2 packings"
        return (f"{what}: difference {diff:+.3f}, combined SE {se:.3f} ({n_se:.1f} SE): {ok} {FIXED_TOL:g}; "
                f"2 SE = {2 * se:.3f}, so the ensemble {res}")
    tol = max(0.02, 2 * se) if np.isfinite(se) else float("nan")
    ok = "✓ agree" if abs(diff) <= tol else ("✗ differ" if np.isfinite(tol) else "? (needs 2 packings)")
    return f"{what}: difference {diff:+.3f}, combined SE {se:.3f} ({n_se:.1f} SE), tolerance max(0.02, 2 SE) = {tol:.3f}: {ok}"


def pct(m, se=None):
    return f"{100*m:.2f} %" if se is None or not np.isfinite(se) else f"{100*m:.2f} ± {100*se:.2f} %"


def pm(m, se):
    return f"{m:.3f} ± {se:.3f}" if np.isfinite(se) else f"{m:.3f}"


def table(case, seeds, e):
    n = len(seeds)
    lines = [f"Ensemble {case}: {n} packing{'s' if n != 1 else ''}, steady window shear strain > {STEADY}; "
             "µf ± block SE per run, ensemble ± std/sqrt(n) between packings.", "",
             "| seed | µf gouge | µf YADE | difference | dilatancy gouge / YADE | sliding gouge / YADE | run time gouge / YADE (ratio) | steps |",
             "|---|---|---|---|---|---|---|---|"]
    for s, r in seeds.items():
        g, y = r["gouge"], r["yade"]
        lines.append(f"| {s} | {pm(*g['mu'])} | {pm(*y['mu'])} | {g['mu'][0] - y['mu'][0]:+.3f} | "
                     f"{pct(g['dilatancy'])} / {pct(y['dilatancy'])} | {100*g['sliding']:.1f} % / {100*y['sliding']:.1f} % | "
                     f"{g['seconds']:.0f} s / {y['seconds']:.0f} s ({y['seconds'] / g['seconds']:.1f}×) | {g['steps']} |")
    g, y = e["gouge"], e["yade"]
    lines.append(f"| ensemble mean (n = {n}) | {pm(*g['mu'])} | {pm(*y['mu'])} | {g['mu'][0] - y['mu'][0]:+.3f} | "
                 f"{pct(*g['dilatancy'])} / {pct(*y['dilatancy'])} | {100*g['sliding'][0]:.1f} % / {100*y['sliding'][0]:.1f} % | "
                 f"{g['seconds'][0]:.0f} s / {y['seconds'][0]:.0f} s ({y['seconds'][0] / g['seconds'][0]:.1f}×) | |")
    lines.append(f"| paired gouge − YADE | | | {pm(*e['paired_mu'])} | {pct(*e['paired_dilatancy'])} | | | |")
    lines.append("")
    for c in CODES:
        lines.append(f"- {LABEL[c]}: spread of µf between packings (std) {e[c]['spread']:.3f}; "
                     f"mean block SE of one run {e[c]['block_se']:.3f}")
    se_mu = np.hypot(g["mu"][1], y["mu"][1])
    se_dil = np.hypot(g["dilatancy"][1], y["dilatancy"][1])
    lines.append("- " + verdict(g["mu"][0] - y["mu"][0], se_mu, "µf, ensemble means"))
    lines.append("- " + verdict(e["paired_mu"][0], e["paired_mu"][1], "µf, paired (gouge − YADE per packing)"))
    controlled = [x for x in seeds if seeds[x].get("gouge_realizations") or seeds[x].get("yade_realizations")]
    if controlled:
        # Each code's realizations of each packing (its run, and the same
        # scene with another summation order or E one ulp higher): what runs
        # of one scene that differ only by round-off differ by, set beside
        # the codes' difference.
        mus = {c: {x: [seeds[x][c]["mu"][0]] + [r["mu"][0] for r in seeds[x][c + "_realizations"].values()]
                   for x in controlled} for c in CODES}
        for c in CODES:
            tags = sorted({t for x in controlled for t in seeds[x][c + "_realizations"]})
            within = [np.var(v, ddof=1) for v in mus[c].values() if len(v) > 1]
            spread = float(np.sqrt(np.mean(within))) if within else float("nan")
            lines.append(f"- {LABEL[c]} realizations ({len(controlled)} packings; the run"
                         + (", and the same scene with " + ", ".join(tags) if tags else " only") + "): µf per packing "
                         + "; ".join(f"{x}: " + " / ".join(f"{m:.3f}" for m in mus[c][x]) for x in controlled)
                         + f"; spread within a packing (pooled std) {spread:.3f}")
        both = [float(np.mean(mus["gouge"][x])) - float(np.mean(mus["yade"][x])) for x in controlled]
        lines.append("- " + verdict(*mean_se(both), "µf, paired, the mean of gouge's realizations − the mean of YADE's"))
    lines.append("- " + verdict(g["dilatancy"][0] - y["dilatancy"][0], se_dil, "dilatancy, ensemble means", tolerance=False))
    lines.append("- " + verdict(e["paired_dilatancy"][0], e["paired_dilatancy"][1], "dilatancy, paired", tolerance=False))
    return lines


def figure(case, seeds, e, path):
    n = len(seeds)
    fig = plt.figure(figsize=(max(12, 3.6 * n), 7.5), layout="constrained")
    top, bottom = fig.subfigures(2, 1)
    axs = top.subplots(1, n, squeeze=False, sharey=True)[0]
    for ax, (s, r) in zip(axs, seeds.items()):
        for c in CODES:
            ax.plot(r[c]["series"]["shear_strain"], r[c]["series"]["friction"], lw=0.6, color=COLOR[c], label=LABEL[c])
            ax.axhline(r[c]["mu"][0], color=COLOR[c], ls="--", lw=0.8)
        ax.axvline(STEADY, color="0.6", lw=0.6, ls=":")
        ax.set_title(f"seed {s}", fontsize=9)
        ax.set_xlabel("shear strain")
    axs[0].set_ylabel("µf (top wall)")
    axs[0].legend(fontsize=8)
    top.suptitle(case.replace("_", ", ").replace("roll0", "no rolling").replace("roll1", "free rolling"), fontsize=10)
    a_mu, a_dil, a_hist = bottom.subplots(1, 3)
    x = np.arange(n)
    for k, c in enumerate(CODES):
        off = (k - 0.5) * 0.2
        a_mu.errorbar(x + off, [seeds[s][c]["mu"][0] for s in seeds], yerr=[seeds[s][c]["mu"][1] for s in seeds],
                      fmt="o", color=COLOR[c], capsize=3, label=LABEL[c])
        a_dil.plot(x + off, [100 * seeds[s][c]["dilatancy"] for s in seeds], "o", color=COLOR[c], label=LABEL[c])
        for ax, key, scale in ((a_mu, "mu", 1), (a_dil, "dilatancy", 100)):
            m, se = e[c][key]
            ax.axhline(scale * m, color=COLOR[c], lw=0.8)
            if np.isfinite(se):
                ax.axhspan(scale * (m - se), scale * (m + se), color=COLOR[c], alpha=0.15, lw=0)
        v = np.concatenate([seeds[s][c]["series"]["friction"][seeds[s][c]["series"]["shear_strain"] > STEADY] for s in seeds])
        a_hist.hist(v[np.isfinite(v)], bins=50, histtype="step", density=True, color=COLOR[c], label=LABEL[c])
    for ax in (a_mu, a_dil):
        ax.set_xticks(x, [str(s) for s in seeds])
        ax.set_xlabel("packing seed")
        ax.set_xlim(-0.5, n - 0.5)
    a_mu.set_ylabel("steady µf ± block SE")
    a_mu.set_title("lines, bands: ensemble mean ± SE", fontsize=8)
    a_dil.set_ylabel("dilatancy at the end (%)")
    a_hist.set_xlabel(f"µf, strain > {STEADY}, all packings pooled")
    for ax in (a_mu, a_dil, a_hist):
        ax.legend(fontsize=8)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    d = sys.argv[1]
    args = [a for i, a in enumerate(sys.argv) if a != "--tol" and (i == 0 or sys.argv[i - 1] != "--tol")]
    tag = "_" + args[2] if len(args) > 2 else ""
    runs = find_runs(d)
    if not runs:
        print(f"compare_ensemble: no complete seed pair in {d}")
        return 1
    out = []
    for case, seeds in runs.items():
        e = ensemble(seeds)
        name = f"ensemble{tag}" + (f"_{case}" if len(runs) > 1 else "")
        figure(case, seeds, e, os.path.join(here, name + ".png"))
        lines = table(case, seeds, e)
        open(os.path.join(here, name + "_table.md"), "w").write("\n".join(lines) + "\n")
        out += lines + [""]
    print("\n".join(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
