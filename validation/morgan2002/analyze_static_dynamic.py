#!/usr/bin/python3
"""The static/dynamic friction variant (the paper's option 1) beside the
no-healing control and log-time healing.

Slides (variant_static_dynamic_slide.yaml: µs 0.4, µd 0.3, 0.1 and 0.001
um/s at a fixed inertial number, three packings) against the b = 0 and
b = 0.01 slides of fig3_slide.yaml over the same 30-138 % window, and the
static holds (variant_static_dynamic_holds.yaml, 1000 t_c ramps) against
fig5_holds_static.yaml's control, measured as analyze_fig5.py measures them.

Writes validation/morgan2002/static_dynamic/{summary.json, table.md, friction.png}.

  /usr/bin/python3 validation/morgan2002/analyze_static_dynamic.py [--out out/morgan2002]
"""
import argparse
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "validation", "lib"))
sys.path.insert(0, HERE)
import gouge_h5  # noqa: E402
import analyze_fig3 as fig3  # noqa: E402
import analyze_fig5 as fig5  # noqa: E402

SEEDS = (1, 2, 3)
VELOCITIES = ("0.1", "0.001")
WINDOW = (0.3, 1.38)
HOLDS = (0, 10, 100, 1000, 10000)
DEST = os.path.join(HERE, "static_dynamic")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "morgan2002"))
    a = ap.parse_args()
    fig3.STEADY = WINDOW
    fig5.RAMP_S, fig5.PEAK_WINDOW, fig5.PEAK_WINDOW_WIDE = 2755.0, 0.016, 0.031
    # Slides: the variant and the two references, over 30-138 %.
    laws = {"static_dynamic": (os.path.join(a.out, "static_dynamic", "slide"), "seed{s}_v{v}"),
            "control": (os.path.join(a.out, "slide"), "seed{s}_v{v}_b0"),
            # healing: the paper's rule (the age since the contact formed)
            "healing0.01": (os.path.join(a.out, "reset_never", "slide"), "seed{s}_v{v}_b0.01")}
    slides, table = {}, {}
    for law, (d, pattern) in laws.items():
        for v in VELOCITIES:
            rows = []
            for s in SEEDS:
                p = os.path.join(d, pattern.format(s=s, v=v) + ".h5")
                if gouge_h5.finished(p):
                    ser = gouge_h5.series(p)
                    slides[(law, v, s)] = ser
                    rows.append({**fig3.steady_means(ser), **fig3.events(ser, WINDOW),
                                 "wall_seconds": float(gouge_h5.attrs(p).get("wall_seconds", 0))})
            if rows:
                row = {"packings": len(rows)}
                for key in ("friction", "sliding_fraction", "volume_strain_change", "mean_mu", "drops", "peak_mu_f",
                            "load_to_drop_ratio"):
                    row[key], row[key + "_se"] = gouge_h5.mean_se([r.get(key, np.nan) for r in rows])
                row["wall_seconds"] = float(sum(r["wall_seconds"] for r in rows))
                table[f"{law}_v{v}"] = row

    def dmu_dlnv(law):
        per = {}
        for (lw, v, s), ser in slides.items():
            if lw == law:
                per.setdefault(s, []).append((float(v), fig3.steady_means(ser)["friction"]))
        return fig3.slope_over_packings(per)[:2]

    # Holds: β of the reload peak per packing, then over packings.
    holds = {}
    for law, d, pattern in (("static_dynamic", os.path.join(a.out, "static_dynamic", "holds_static"),
                             "static_dynamic_seed{s}_hold{h}"),
                            ("control", os.path.join(a.out, "holds_static"), "control_seed{s}_hold{h}")):
        for s in SEEDS:
            for h in HOLDS:
                p = os.path.join(d, pattern.format(s=s, h=h) + ".h5")
                if gouge_h5.finished(p):
                    holds[(law, s, h)] = fig5.measure(p, h)
    betas = {}
    for law in ("static_dynamic", "control"):
        per = []
        for s in SEEDS:
            pts = [(h, holds[(law, s, h)]["peak"]) for h in HOLDS if h > 0 and (law, s, h) in holds]
            if len(pts) >= 3:
                per.append(fig5.fit_beta(pts)[0])
        m, se = gouge_h5.mean_se(per)
        peak0 = [holds[(law, s, 0)]["peak"] for s in SEEDS if (law, s, 0) in holds]
        betas[law] = {"beta": m, "beta_se": se, "packings": len(per),
                      "peak_hold0": gouge_h5.mean_se(peak0)[0] if peak0 else float("nan"),
                      "max_change_10_t_c": float(max([c["change_10_t_c"] for k, c in holds.items()
                                                      if k[0] == law and k[2] >= 10 * fig5.T_C] or [np.nan]))}
    sd, c = betas["static_dynamic"], betas["control"]
    summary = {"mu_static": 0.4, "mu_dynamic": 0.3, "window": list(WINDOW), "slides": table, "holds": betas,
               "dmu_dlnv": dict(zip(("static_dynamic", "static_dynamic_se"), dmu_dlnv("static_dynamic"))),
               "dmu_dlnv_control": dict(zip(("control", "control_se"), dmu_dlnv("control"))),
               "beta_separation_se": float((sd["beta"] - c["beta"]) / np.hypot(sd["beta_se"], c["beta_se"]))}
    os.makedirs(DEST, exist_ok=True)
    with open(os.path.join(DEST, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1, sort_keys=True)

    lines = ["Static/dynamic friction (µs 0.4, µd 0.3) against the b = 0 control and healing b = 0.01 (µ0 0.3), "
             f"slides over {100 * WINDOW[0]:.0f}–{100 * WINDOW[1]:.0f} % strain at a fixed inertial number. "
             "Means ± SE over packings.", "",
             "| law | V (µm/s) | packings | µf | sliding (%) | Δ volume (%) | mean contact µ | drops > 0.05 | "
             "mean peak µf | load/drop strain |", "|---|---|---|---|---|---|---|---|---|---|"]
    for law in laws:
        for v in VELOCITIES:
            r = table.get(f"{law}_v{v}")
            if r:
                lines.append(f"| {law} | {v} | {r['packings']} | {r['friction']:.3f} ± {r['friction_se']:.3f} | "
                             f"{100 * r['sliding_fraction']:.1f} ± {100 * r['sliding_fraction_se']:.1f} | "
                             f"{100 * r['volume_strain_change']:.2f} ± {100 * r['volume_strain_change_se']:.2f} | "
                             f"{r['mean_mu']:.3f} | {r['drops']:.0f} ± {r['drops_se']:.0f} | {r['peak_mu_f']:.3f} | "
                             f"{r['load_to_drop_ratio']:.2f} |")
    lines += ["", "Static holds (1000 t_c ramps) from the 138 % states at 0.1 µm/s, reload peak within 1.6 %:", "",
              "| law | packings | β per decade | peak at hold 0 − µf at stop | largest change in 10 t_c |",
              "|---|---|---|---|---|"]
    for law, r in betas.items():
        lines.append(f"| {law} | {r['packings']} | {r['beta']:+.4f} ± {r['beta_se']:.4f} | {r['peak_hold0']:+.3f} | "
                     f"{r['max_change_10_t_c']:.3f} |")
    lines += ["", f"dµf/d ln V: static/dynamic {summary['dmu_dlnv']['static_dynamic']:+.4f} ± "
              f"{summary['dmu_dlnv']['static_dynamic_se']:.4f}, control {summary['dmu_dlnv_control']['control']:+.4f} ± "
              f"{summary['dmu_dlnv_control']['control_se']:.4f}; β static/dynamic − control: "
              f"{summary['beta_separation_se']:+.1f} SE."]
    with open(os.path.join(DEST, "table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.4))
    for (law, color) in (("control", "0.6"), ("healing0.01", "k"), ("static_dynamic", "C1")):
        ser = slides.get((law, "0.001", 1))
        if ser is not None:
            axes[0].plot(100 * ser["shear_strain"], ser["friction"], color=color, lw=0.5, label=law)
    axes[0].set_xlabel("shear strain (%)")
    axes[0].set_ylabel("µf (top wall)")
    axes[0].set_title("0.001 µm/s (fixed inertia), packing 1", fontsize=9)
    axes[0].legend(fontsize=7)
    for law, color in (("control", "0.6"), ("static_dynamic", "C1")):
        pts = [(h, holds[(law, s, h)]["peak"]) for s in SEEDS for h in HOLDS if h > 0 and (law, s, h) in holds]
        if pts:
            axes[1].semilogx([p[0] for p in pts], [p[1] for p in pts], "o", color=color, ms=4,
                             label=f"{law}: β = {betas[law]['beta']:+.4f} ± {betas[law]['beta_se']:.4f}")
    axes[1].set_xlabel("hold time (s)")
    axes[1].set_ylabel("peak µf on reloading − µf at the stop")
    axes[1].set_title("static holds, 3 packings", fontsize=9)
    axes[1].legend(fontsize=7)
    axes[1].grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(os.path.join(DEST, "friction.png"), dpi=110)


if __name__ == "__main__":
    main()
