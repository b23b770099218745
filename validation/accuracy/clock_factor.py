#!/usr/bin/python3
"""The healing-clock factor against the slow runs it stands for (issue P7).

Reads out/accuracy_clock (validation/accuracy/clock_factor.yaml: 0.1 um/s,
density scale 3.6e15, healing clock x10 and x100) and the fixed-inertia
slides of validation/morgan2002/fig3_slide.yaml at 0.01 and 0.001 um/s
(out/morgan2002/slide). Over 30-60 % strain it compares mean µf, the sliding
fraction and the mean contact age, per packing; the error is the mean
difference over the three packings with its standard error, beside the run
time of each method. A fixed-density comparison (the wall really at
0.001 um/s, I 1e-5) comes from the Figure 7 step-down legs, which is where
the clock factor's error is the inertial one.

Writes validation/accuracy/clock_factor.json and clock_factor.png.

  /usr/bin/python3 validation/accuracy/clock_factor.py
"""
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "validation", "lib"))
import gouge_h5  # noqa: E402

WINDOW = (0.3, 0.6)
KEYS = ("friction", "sliding_fraction", "mean_age", "volume_strain")


def window_means(path):
    s = gouge_h5.series(path)
    e = s["shear_strain"]
    w = (e >= WINDOW[0]) & (e <= WINDOW[1])
    out = {k: float(np.mean(s[k][w])) for k in KEYS if k in s}
    out["volume_strain"] = float(s["volume_strain"][w][-1] - s["volume_strain"][w][0])
    # Run time per unit strain of the part compared.
    out["wall_seconds"] = float(gouge_h5.attrs(path).get("wall_seconds", np.nan))
    out["strain"] = float(e[-1] - e[0])
    return out, s


def main():
    clock_dir = os.path.join(ROOT, "out", "accuracy_clock")
    slide_dir = os.path.join(ROOT, "out", "morgan2002", "slide")
    rows, curves = [], {}
    for f, v in ((10, "0.01"), (100, "0.001")):
        for seed in (1, 2, 3):
            pc = os.path.join(clock_dir, f"file=scenes_morgan2002_packings_seed{seed}.txt,clock_factor={f}.h5")
            ps = os.path.join(slide_dir, f"seed{seed}_v{v}_b0.01.h5")
            if not (gouge_h5.finished(pc) and gouge_h5.finished(ps)):
                print("not finished:", pc if not gouge_h5.finished(pc) else ps)
                continue
            mc, sc = window_means(pc)
            ms, ss = window_means(ps)
            rows.append({"clock_factor": f, "slow_velocity_um_s": float(v), "seed": seed,
                         "clock": mc, "slow_fixed_inertia": ms,
                         "difference": {k: mc[k] - ms[k] for k in KEYS if k in mc and k in ms}})
            curves[(f, seed)] = (sc, ss)
    summary = {}
    for f in (10, 100):
        rr = [r for r in rows if r["clock_factor"] == f]
        if not rr:
            continue
        d = {}
        for k in KEYS:
            vals = np.array([r["difference"][k] for r in rr])
            ref = np.array([r["slow_fixed_inertia"][k] for r in rr])
            d[k] = {"mean_difference": float(vals.mean()),
                    "se": float(vals.std(ddof=1) / np.sqrt(len(vals))) if len(vals) > 1 else float("nan"),
                    "reference_mean": float(ref.mean()),
                    "reference_scatter_se": float(ref.std(ddof=1) / np.sqrt(len(ref))) if len(ref) > 1 else float("nan")}
        cost_clock = np.mean([r["clock"]["wall_seconds"] / r["clock"]["strain"] for r in rr])
        cost_slow = np.mean([r["slow_fixed_inertia"]["wall_seconds"] / r["slow_fixed_inertia"]["strain"] for r in rr])
        summary[f"x{f}"] = {"packings": len(rr), "differences": d, "wall_s_per_strain_clock": float(cost_clock),
                            "wall_s_per_strain_slow_fixed_inertia": float(cost_slow)}
    # The inertial error: the Figure 7 step-down legs (packing 1, 10 % strain
    # after the step): clock x100 against the wall at 0.001 um/s, late 4 %.
    fd = os.path.join(ROOT, "out", "morgan2002", "steps_down", "fixed_density_seed1_b0.01.h5")
    fi = os.path.join(ROOT, "out", "morgan2002", "steps_down", "fixed_inertia_seed1_b0.01.h5")
    if gouge_h5.finished(fd) and gouge_h5.finished(fi):
        late = {}
        for name, p in (("fixed_density", fd), ("clock_x100", fi)):
            s = gouge_h5.series(p)
            w = s["shear_strain"] >= s["shear_strain"][-1] - 0.04
            late[name] = {k: float(np.mean(s[k][w])) for k in ("friction", "sliding_fraction", "mean_age")}
            late[name]["wall_seconds"] = float(gouge_h5.attrs(p).get("wall_seconds", np.nan))
        late["difference_friction"] = late["clock_x100"]["friction"] - late["fixed_density"]["friction"]
        summary["against_fixed_density_0.001"] = late
    with open(os.path.join(HERE, "clock_factor.json"), "w") as f:
        json.dump({"window": WINDOW, "summary": summary, "rows": rows,
                   "command": "/usr/bin/python3 validation/accuracy/clock_factor.py"}, f, indent=1)
    print(json.dumps(summary, indent=1))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.2))
    for ax, f, v in zip(axes, (10, 100), ("0.01", "0.001")):
        c = curves.get((f, 1))
        if not c:
            continue
        sc, ss = c
        ax.plot(ss["shear_strain"], ss["friction"], color="k", lw=0.6, label=f"{v} µm/s, density ×{f * f}")
        ax.plot(sc["shear_strain"], sc["friction"], color="C1", lw=0.6, label=f"0.1 µm/s, healing clock ×{f}")
        ax.axvspan(*WINDOW, color="0.92")
        ax.set_xlim(0, 0.65)
        ax.set_xlabel("shear strain")
        ax.set_ylabel("µf")
        ax.set_title(f"packing 1: clock ×{f} against the run {f}× slower at fixed inertia")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "clock_factor.png"), dpi=110)


if __name__ == "__main__":
    main()
