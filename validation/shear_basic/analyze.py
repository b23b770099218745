#!/usr/bin/python3
"""The shear_basic study: µf, volume strain and sliding fraction of the
2000-disk layer with no rolling and with free rolling, against the bands of
issue P2 (µp = 0.3: 0.5-0.7 without rolling, 0.2-0.35 with free rolling) and
the energy balance. Writes figures and report.md next to this file.

    bash validation/shear_basic/run.sh          # runs both cases, then this
    /usr/bin/python3 validation/shear_basic/analyze.py NOROLL.h5 ROLL.h5
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "lib"))
import gouge_h5  # noqa: E402
import plot_particles  # noqa: E402

STEADY = 0.2  # shear strain after which the layer is taken as steady
BANDS = {"no rolling (0 %)": (0.5, 0.7), "free rolling (100 %)": (0.2, 0.35)}


def summarize(path):
    s = gouge_h5.series(path)
    a = gouge_h5.attrs(path)
    st = s["shear_strain"]
    ss = st > STEADY
    out = {"wall_seconds": float(a["wall_seconds"]), "status": a["status"], "steps": int(s["step"][-1])}
    for k in ["friction", "friction_bottom", "volume_strain", "sliding_fraction", "coordination", "porosity",
              "inertial_number", "localization"]:
        out[k] = gouge_h5.block_mean(s[k][ss])
    w = s["work_in"][-1] - s["work_in"][0]
    out["residual_final"] = s["energy_residual"][-1] / w
    late = st > 0.05
    out["residual_max"] = float(np.nanmax(np.abs(s["energy_residual"][late] / (s["work_in"][late] - s["work_in"][0]))))
    out["series"] = s
    return out


def main():
    paths = sys.argv[1:3]
    names = list(BANDS)
    res = {n: summarize(p) for n, p in zip(names, paths)}

    fig, ax = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    for n, r in res.items():
        s = r["series"]
        ax[0].plot(s["shear_strain"], s["friction"], lw=0.8, label=f"{n}, top wall")
        ax[0].plot(s["shear_strain"], s["friction_bottom"], lw=0.8, alpha=0.6, label=f"{n}, bottom wall")
        ax[1].plot(s["shear_strain"], 100 * s["volume_strain"], lw=0.8, label=n)
        ax[2].plot(s["shear_strain"], 100 * s["sliding_fraction"], lw=0.8, label=n)
    for lo, hi in BANDS.values():
        ax[0].axhspan(lo, hi, color="0.9", zorder=0)
    ax[0].set_ylabel("µf = τ/σn")
    ax[1].set_ylabel("volume strain [%]")
    ax[2].set_ylabel("sliding contacts [%]")
    ax[2].set_xlabel("shear strain")
    ax[0].legend(fontsize=7, ncol=2)
    ax[0].set_title("2000 disks, µp = 0.3, σn = 40 MPa, 0.1 µm/s (grey: issue P2 bands)", fontsize=9)
    fig.savefig(os.path.join(here, "friction.png"), dpi=130, bbox_inches="tight")

    fig, axs = plt.subplots(1, 2, figsize=(8, 5.5))
    for axp, (n, p) in zip(axs, zip(names, paths)):
        pc, label = plot_particles.draw(axp, gouge_h5.snapshot(p, -1), "vx", f"{n}, 100 % strain")
    fig.colorbar(pc, ax=axs, label=label, shrink=0.6)
    fig.savefig(os.path.join(here, "particles.png"), dpi=130, bbox_inches="tight")

    lines = ["# shear_basic: µf with and without rolling", "",
             "Scene `scenes/shear_basic.yaml` (2000 disks from `scenes/packings/layer_2000.txt`, µp = 0.3,",
             "σn = 40 MPa held by the servo (gain 1), 0.1 µm/s, κ = 2000, I ≈ 1e-3, local damping 0.02) sheared to 100 % strain, with",
             "`engines.newton.rolling` 0 (rotations fixed) and 1 (free rolling). Means over strain > "
             f"{STEADY} with block-averaged standard errors (10 blocks). Produced by `bash validation/shear_basic/run.sh`.", "",
             "| case | µf top | µf bottom | band | volume strain | sliding | coordination | localization | energy residual (end, max after 5 %) | run time |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    ok = True
    for n, r in res.items():
        lo, hi = BANDS[n]
        mu, se = r["friction"]
        inside = lo <= mu <= hi and abs(r["residual_final"]) < 0.01
        ok &= inside
        lines.append(
            f"| {n} | {mu:.3f} ± {se:.3f} | {r['friction_bottom'][0]:.3f} ± {r['friction_bottom'][1]:.3f} | "
            f"{lo}-{hi} {'✓' if lo <= mu <= hi else '✗'} | {100*r['volume_strain'][0]:.2f} % | "
            f"{100*r['sliding_fraction'][0]:.1f} % | {r['coordination'][0]:.2f} | {r['localization'][0]:.2f} | "
            f"{100*r['residual_final']:.2f} %, {100*r['residual_max']:.2f} % | {r['wall_seconds']:.0f} s ({r['steps']} steps) |")
    lines += ["", "± are block-averaged standard errors of this one run. Realizations that differ only at",
              "round-off level (builds that start the wall one step later, add the forces in another order or form",
              "the contact normal with one division instead of two) gave, at the top wall, µf 0.283, 0.253 and",
              "0.271 with free rolling and 0.603 and 0.627 without: up to five such errors apart. Stick-slip",
              "correlates the samples over more than a block, so compare several realizations before reading",
              "differences of a few hundredths.",
              "", "![friction](friction.png)", "", "![particles](particles.png)", "",
              "The top/bottom difference is the bias of Cundall's local damping, which acts on absolute",
              "velocities and drags on grains moving with the top wall; it shrinks with the damping coefficient",
              "(0.1 gave 0.60/0.55 without rolling, 0.02 gives the values above)."]
    open(os.path.join(here, "report.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines[8:10 + len(res)]))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
