#!/usr/bin/python3
"""Figures 2-4 of Morgan (2002) from the fig3_slide + fig3_continue sweeps.

Each case is a slide to 138 % strain (out/morgan2002/slide/<case>.h5) and its
continuation to 150 % (out/morgan2002/continue/<case>.h5); the two series are
joined. Cases: seed{1,2,3}_v{0.1,0.01,0.001}_b{0.01,0}, at a fixed inertial
number (density scale ∝ 1/V²), and seed*_v0.1_b0.03.

Writes, in validation/morgan2002/:
  fig2_particles.png   particles coloured by displacement, localization sidebars
  fig3_friction.png    µf and volume strain against strain, with zooms
  fig4_means.png       steady-state means against velocity, with errors
  fig3_table.md        per-velocity means and event statistics
and merges the fig3_*/fig4_* keys into summary.json.

  /usr/bin/python3 validation/morgan2002/analyze_fig3.py [--out DIR] [--summary PATH]
      [--seeds 1,2,3] [--velocities 0.1,0.01,0.001] [--window 0.3:1.5]

Figures and tables go beside the summary (the quick set: run.sh --quick).
"""
import argparse
import json
import os
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "validation", "lib"))
import gouge_h5  # noqa: E402

SEEDS = (1, 2, 3)
VELOCITIES = ("0.1", "0.01", "0.001")
STEADY = (0.3, 1.5)   # strain window of the steady-state means
DEST = HERE           # where the figures and tables go (beside the summary)
DROP = 0.05           # a stress drop counts when µf falls by more than this


def joined(out, name):
    """The slide's series followed by the continuation's (without its first
    sample, the branch point the slide already has)."""
    a = gouge_h5.series(os.path.join(out, "slide", name + ".h5"))
    path = os.path.join(out, "continue", name + ".h5")
    if not gouge_h5.finished(path):
        return a, False
    b = gouge_h5.series(path)
    return {k: np.concatenate([a[k], b[k][1:]]) for k in a if k in b}, True


def zigzag(x, y, threshold):
    """Turning points of y(x) whose reversals exceed `threshold`: alternating
    peaks and troughs, as indices."""
    pts = []
    i_ext, direction = 0, 0
    for i in range(1, len(y)):
        if direction >= 0:
            if y[i] > y[i_ext]:
                i_ext = i
            elif y[i_ext] - y[i] > threshold:
                pts.append(("peak", i_ext))
                i_ext, direction = i, -1
        if direction < 0:
            if y[i] < y[i_ext]:
                i_ext = i
            elif y[i] - y[i_ext] > threshold:
                pts.append(("trough", i_ext))
                i_ext, direction = i, 1
    return pts


def events(s, window):
    """Stress drops > DROP in the window: count, the mean peak µf, and the
    mean ratio of loading strain to drop strain per cycle (stick-slip: loading
    slow and drop sudden, ratio >> 1; oscillation: ratio ~ 1)."""
    e = s["shear_strain"]
    w = (e >= window[0]) & (e <= window[1])
    x, y = e[w], s["friction"][w]
    pts = zigzag(x, y, DROP)
    peaks, ratios, drops = [], [], []
    for k in range(1, len(pts) - 1):
        kind, i = pts[k]
        if kind != "peak" or pts[k - 1][0] != "trough" or pts[k + 1][0] != "trough":
            continue
        j0, j1 = pts[k - 1][1], pts[k + 1][1]
        rise, fall = x[i] - x[j0], x[j1] - x[i]
        peaks.append(y[i])
        drops.append(y[i] - y[j1])
        if fall > 0:
            ratios.append(rise / fall)
    n_drops = sum(1 for k, (kind, _) in enumerate(pts) if kind == "peak" and k + 1 < len(pts))
    return {"drops": n_drops, "peak_mu_f": float(np.mean(peaks)) if peaks else float("nan"),
            "mean_drop": float(np.mean(drops)) if drops else float("nan"),
            "load_to_drop_ratio": float(np.median(ratios)) if ratios else float("nan")}


def steady_means(s):
    e = s["shear_strain"]
    w = (e >= STEADY[0]) & (e <= STEADY[1])
    out = {}
    for key in ("friction", "friction_bottom", "volume_strain", "sliding_fraction", "localization", "mean_age",
                "mean_mu", "inertial_number"):
        if key in s:
            m, se = gouge_h5.block_mean(s[key][w])
            out[key] = float(m)
            out[key + "_block_se"] = float(se)
    # Volume strain is cumulative: report its mean rate over the window too.
    out["volume_strain_change"] = float(s["volume_strain"][w][-1] - s["volume_strain"][w][0])
    return out


def over_packings(values):
    m, se = gouge_h5.mean_se(values)
    return m, se, sum(1 for x in values if x is not None and np.isfinite(x))


def slope_over_packings(per_seed):
    """d(quantity)/d ln V fitted per packing (paired: one packing's three
    velocities share a start), then mean and SE over packings."""
    slopes = []
    for pts in per_seed.values():
        if len(pts) >= 2:
            lv = np.log([p[0] for p in pts])
            slopes.append(np.polyfit(lv, [p[1] for p in pts], 1)[0])
    return over_packings(slopes)


def displacement_field(out, name):
    """Per-particle x displacement from the start to the last snapshot, as the
    sum of minimum-image increments between successive snapshots (~0.1 strain
    apart, so no increment reaches half the period)."""
    import h5py
    snaps = []
    for part in ("slide", "continue"):
        path = os.path.join(out, part, name + ".h5")
        if not gouge_h5.finished(path):
            continue
        with h5py.File(path, "r") as f:
            keys = sorted(f["snapshots"], key=int)
            if part == "continue":
                keys = keys[1:]
            for k in keys:
                g = f["snapshots"][k]["particles"]
                order = np.argsort(g["uid"][:])
                snaps.append({c: g[c][:][order] for c in ("x", "y", "radius", "group")})
            period = float(f["parameters/scene/domain"].attrs["period_x"])
            groups = [n.decode() if isinstance(n, bytes) else n for n in f["groups"][:]]
    ux = np.zeros(len(snaps[0]["x"]))
    for a, b in zip(snaps[:-1], snaps[1:]):
        d = b["x"] - a["x"]
        ux += d - period * np.round(d / period)
    return snaps[0], snaps[-1], ux, period, groups


def main():
    global SEEDS, VELOCITIES, STEADY, DEST
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "morgan2002"))
    ap.add_argument("--summary", default=os.path.join(HERE, "summary.json"))
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--velocities", default=",".join(VELOCITIES))
    ap.add_argument("--window", default=f"{STEADY[0]}:{STEADY[1]}")
    a = ap.parse_args()
    SEEDS = tuple(int(x) for x in a.seeds.split(","))
    VELOCITIES = tuple(a.velocities.split(","))
    STEADY = tuple(float(x) for x in a.window.split(":"))
    DEST = os.path.dirname(os.path.abspath(a.summary))

    runs = {}
    complete = True
    for seed in SEEDS:
        for v in VELOCITIES:
            for b in ("0.01", "0"):
                name = f"seed{seed}_v{v}_b{b}"
                if not gouge_h5.finished(os.path.join(a.out, "slide", name + ".h5")):
                    complete = False
                    continue
                s, cont = joined(a.out, name)
                complete &= cont
                runs[name] = {"series": s, "seed": seed, "v": float(v), "b": b,
                              "means": steady_means(s), "events": events(s, STEADY)}
        name = f"seed{seed}_v0.1_b0.03"
        if gouge_h5.finished(os.path.join(a.out, "slide", name + ".h5")):
            s, cont = joined(a.out, name)
            runs[name] = {"series": s, "seed": seed, "v": 0.1, "b": "0.03", "means": steady_means(s),
                          "events": events(s, STEADY)}
    print(f"{len(runs)} cases; continuations {'complete' if complete else 'INCOMPLETE'}")

    # Per (velocity, b): means over packings.
    table = {}
    for v in VELOCITIES:
        for b in ("0.01", "0", "0.03"):
            rr = [r for r in runs.values() if r["v"] == float(v) and r["b"] == b]
            if not rr:
                continue
            row = {"packings": len(rr)}
            for key in ("friction", "friction_bottom", "volume_strain", "volume_strain_change", "sliding_fraction",
                        "localization", "mean_age", "mean_mu", "inertial_number"):
                row[key], row[key + "_se"], _ = over_packings([r["means"].get(key, np.nan) for r in rr])
            for key in ("drops", "peak_mu_f", "mean_drop", "load_to_drop_ratio"):
                row[key], row[key + "_se"], _ = over_packings([r["events"][key] for r in rr])
            table[f"v{v}_b{b}"] = row

    def slope(b, key):
        per = {}
        for r in runs.values():
            if r["b"] == b:
                per.setdefault(r["seed"], []).append((r["v"], r["means"][key]))
        return slope_over_packings(per)

    summary = json.load(open(a.summary)) if os.path.exists(a.summary) else {}
    sl_h, sl_h_se, n_h = slope("0.01", "friction")
    sl_c, sl_c_se, n_c = slope("0", "friction")
    slow_h = table.get("v0.001_b0.01", {})
    slow_c = table.get("v0.001_b0", {})
    # The healing rule of the healing runs, as their outputs record it.
    rules = set()
    for name, r in runs.items():
        if r["b"] != "0":
            with h5py.File(os.path.join(a.out, "slide", name + ".h5"), "r") as f:
                g = f["parameters/engines/contact_healing"].attrs
                rules.add(g["reset"].decode() if isinstance(g["reset"], bytes) else str(g["reset"]))
    summary.update({
        "healing_rule": ",".join(sorted(rules)),
        "fig3_cases": len(runs),
        "fig3_complete": bool(complete and len(runs) == 21),
        "fig3_packings": list(SEEDS),
        "fig3_strain_window": list(STEADY),
        "fig3_stick_slip_events_slowest": slow_h.get("drops"),
        "fig3_stick_slip_events_slowest_se": slow_h.get("drops_se"),
        "fig3_stick_slip_events_slowest_control": slow_c.get("drops"),
        "fig3_load_to_drop_ratio_slowest": slow_h.get("load_to_drop_ratio"),
        "fig3_load_to_drop_ratio_fastest": table.get("v0.1_b0.01", {}).get("load_to_drop_ratio"),
        "fig3_peak_mu_f_control": slow_c.get("peak_mu_f"),
        "fig3_peak_mu_f_control_se": slow_c.get("peak_mu_f_se"),
        "fig3_peak_mu_f_healing": slow_h.get("peak_mu_f"),
        "fig3_peak_mu_f_healing_se": slow_h.get("peak_mu_f_se"),
        # At a fixed inertial number: the healing-driven part alone.
        "fig4_dmu_dlnv_fixed_inertia": sl_h,
        "fig4_dmu_dlnv_fixed_inertia_se": sl_h_se,
        "fig4_dmu_dlnv_control": sl_c,
        "fig4_dmu_dlnv_control_se": sl_c_se,
        "fig4_dvolume_dlnv_fixed_inertia": slope("0.01", "volume_strain_change")[0],
        "fig4_dsliding_dlnv_fixed_inertia": slope("0.01", "sliding_fraction")[0],
        "fig4_table": table,
    })
    summary.setdefault("runtime_s", {})
    wall = 0.0
    for part in ("slide", "continue"):
        for r in runs:
            p = os.path.join(a.out, part, r + ".h5")
            if gouge_h5.finished(p):
                wall += float(gouge_h5.attrs(p).get("wall_seconds", 0))
    summary["runtime_s"]["fig2_4"] = wall
    with open(a.summary, "w") as f:
        json.dump(summary, f, indent=1, sort_keys=True)

    with open(os.path.join(DEST, "fig3_table.md"), "w") as f:
        f.write(f"Steady state {STEADY[0]:g}-{STEADY[1]:g} strain; means ± SE over packings "
                "(fixed inertial number I ~ 1e-3: density scale ∝ 1/V²).\n\n")
        f.write("| V (µm/s) | b | packings | µf top | µf bottom | Δ volume strain | sliding | localization | "
                f"mean age (s) | drops > {DROP} | mean peak µf | loading/drop strain |\n")
        f.write("|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for key, r in table.items():
            v, b = key[1:].split("_b")
            f.write(f"| {v} | {b} | {r['packings']} | {r['friction']:.3f} ± {r['friction_se']:.3f} | "
                    f"{r['friction_bottom']:.3f} | {r['volume_strain_change']:.4f} ± {r['volume_strain_change_se']:.4f} | "
                    f"{r['sliding_fraction']:.3f} ± {r['sliding_fraction_se']:.3f} | {r['localization']:.2f} | "
                    f"{r['mean_age']:.3g} | {r['drops']:.1f} ± {r['drops_se']:.1f} | {r['peak_mu_f']:.3f} | "
                    f"{r['load_to_drop_ratio']:.2f} |\n")

    plots(a, runs, table)


def plots(a, runs, table):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # Figure 3: µf and volume strain against strain, 0.001 and 0.1 um/s.
    fig, axes = plt.subplots(2, 2, figsize=(13, 7.5))
    zoom = (STEADY[1] - 0.5 * (STEADY[1] - STEADY[0]), STEADY[1] - 0.4 * (STEADY[1] - STEADY[0]))
    for row, v in enumerate((VELOCITIES[-1], VELOCITIES[0])):
        for b, color in (("0", "0.6"), ("0.01", "k")):
            r = runs.get(f"seed{SEEDS[0]}_v{v}_b{b}")
            if not r:
                continue
            s = r["series"]
            for col, (lo, hi) in enumerate(((0, STEADY[1]), zoom)):
                ax = axes[row, col]
                w = (s["shear_strain"] >= lo) & (s["shear_strain"] <= hi)
                ax.plot(s["shear_strain"][w], s["friction"][w], color=color, lw=0.6,
                        label=f"µf, {'healing b 0.01' if b != '0' else 'control b 0'}")
                ax2 = ax.twinx() if not hasattr(ax, "_vol") else ax._vol
                ax._vol = ax2
                ax2.plot(s["shear_strain"][w], s["volume_strain"][w] * 100, color=color, lw=0.6, ls=":")
                ax2.set_ylabel("volume strain (%, dotted)")
                ax.set_xlabel("shear strain")
                ax.set_ylabel("µf (top wall)")
                ax.set_title(f"{'(a)' if row == 0 and col == 0 else '(b)' if row == 0 else '(c)' if col == 0 else '(d)'} "
                             f"V = {v} µm/s, packing {SEEDS[0]}{'' if col == 0 else ', zoom'}")
    axes[0, 0].legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(os.path.join(DEST, "fig3_friction.png"), dpi=110)
    plt.close(fig)

    # Figure 4: steady means against velocity.
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    for b, color, label in (("0.01", "k", "healing b 0.01"), ("0", "0.55", "control b 0"), ("0.03", "C3", "healing b 0.03")):
        vs, rows = [], []
        for v in VELOCITIES:
            r = table.get(f"v{v}_b{b}")
            if r:
                vs.append(float(v))
                rows.append(r)
        if not rows:
            continue
        for ax, key, scale in zip(axes, ("friction", "volume_strain_change", "sliding_fraction"), (1, 100, 100)):
            ax.errorbar(vs, [r[key] * scale for r in rows], yerr=[np.nan_to_num(r[key + "_se"]) * scale for r in rows], fmt="o-",
                        color=color, capsize=3, label=label)
            for rr in runs.values():
                if rr["b"] == b:
                    ax.plot(rr["v"], rr["means"][key] * scale, ".", color=color, alpha=0.4)
    win = f"{STEADY[0] * 100:.0f}-{STEADY[1] * 100:.0f} %"
    for ax, yl in zip(axes, ("(a) mean µf", f"(b) volume strain change, {win} (%)", "(c) sliding contacts (%)")):
        ax.set_xscale("log")
        ax.set_xlabel("wall velocity (µm/s)")
        ax.set_ylabel(yl)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle(f"Steady state {win} strain at a fixed inertial number (I ~ 1e-3); dots: packings; bars: SE")
    fig.tight_layout()
    fig.savefig(os.path.join(DEST, "fig4_means.png"), dpi=110)
    plt.close(fig)

    # Figure 2: particles coloured by x displacement, with sidebars.
    slow, mid = VELOCITIES[-1], VELOCITIES[len(VELOCITIES) // 2]
    end = f"{STEADY[1] * 100:.0f} %"
    panels = [(f"seed{SEEDS[0]}_v{slow}_b0", "initial", "(a) initial configuration"),
              (f"seed{SEEDS[0]}_v{slow}_b0", "final", f"(b) control, {slow} µm/s, {end}"),
              (f"seed{SEEDS[0]}_v{slow}_b0.01", "final", f"(c) healing, {slow} µm/s, {end}"),
              (f"seed{SEEDS[0]}_v{mid}_b0.01", "final", f"(d) healing, {mid} µm/s, {end}")]
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle
    # Panels about as tall as wide (the layer is ~9.5 mm by the period), the
    # sidebars sharing the panel's height axis.
    aspect = 1.0
    first_slide = os.path.join(a.out, "slide", panels[0][0] + ".h5")
    if gouge_h5.finished(first_slide):
        snap0 = gouge_h5.snapshot(first_slide, 0)
        aspect = (np.ptp(snap0["y"]) + 4e-4) / snap0["period_x"]
    fig = plt.figure(figsize=(15, 0.8 + 3.0 * aspect))
    gs = fig.add_gridspec(1, 8, width_ratios=[3, 0.7] * 4, wspace=0.08)
    for k, (name, which, title) in enumerate(panels):
        if not gouge_h5.finished(os.path.join(a.out, "slide", name + ".h5")):
            continue
        first, last, ux, period, groups = displacement_field(a.out, name)
        snap = first if which == "initial" else last
        ax = fig.add_subplot(gs[0, 2 * k])
        side = fig.add_subplot(gs[0, 2 * k + 1], sharey=ax)
        wall_disp = np.max(ux)
        c = np.zeros_like(ux) if which == "initial" else ux / wall_disp
        x = np.mod(snap["x"], period)
        patches = [Circle((xi * 1e3, yi * 1e3), ri * 1e3) for xi, yi, ri in zip(x, snap["y"], snap["radius"])]
        pc = PatchCollection(patches, cmap="viridis", lw=0)
        pc.set_array(c)
        pc.set_clim(0, 1)
        ax.add_collection(pc)
        ax.set_xlim(0, period * 1e3)
        ax.set_ylim(snap["y"].min() * 1e3 - 0.2, snap["y"].max() * 1e3 + 0.2)
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("x (mm)")
        if k == 0:
            ax.set_ylabel("y (mm)")
        # Sidebar: mean x displacement of the gouge against height, against
        # the uniform (affine) profile; a step is a localized slip zone.
        gouge = np.array([groups[g] == "gouge" for g in snap["group"]])
        y0 = first["y"][gouge]
        bins = np.linspace(y0.min(), y0.max(), 31)
        idx = np.clip(np.digitize(y0, bins) - 1, 0, len(bins) - 2)
        prof = np.array([np.mean(ux[gouge][idx == i]) if np.any(idx == i) else np.nan for i in range(len(bins) - 1)])
        yc = 0.5 * (bins[1:] + bins[:-1]) * 1e3
        if which != "initial":
            side.plot(prof / wall_disp, yc, "k-")
            side.plot(np.linspace(0, 1, 2), [yc[0], yc[-1]], "k:", lw=0.8)
        side.set_xlim(-0.05, 1.05)
        side.tick_params(labelleft=False)
        side.set_xlabel("u_x / wall", fontsize=8)
    fig.suptitle("Particles coloured by x displacement since the start (fraction of the wall's); sidebars: mean "
                 "displacement against height (dotted: uniform shear)", fontsize=10)
    fig.savefig(os.path.join(DEST, "fig2_particles.png"), dpi=110, bbox_inches="tight")
    plt.close(fig)


if __name__ == "__main__":
    main()
