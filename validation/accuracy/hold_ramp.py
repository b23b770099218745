#!/usr/bin/python3
"""Does a ramped stop make the hold static? (issues P4 / P7)

The hold test (hold_test.py) stops the wall at once: a velocity jump dV
radiates a shear wave whose stress jump is the layer's impedance times dV,
rho c dV, and density scaling makes rho c large, so mu_f falls by 0.65 within
10 contact response times at I ~ 1e-3. Here the stop is a linear ramp of the
wall velocity to 0 over R contact times t_c (velocity program key `ramp`),
then a hold without healing. The hold is static when mu_f stays within 0.02
of its value at the end of the ramp (the stop) over the next 10 t_c.

Each branch starts (`gouge run --from`) from the 138 % states of the
Figure 2-4 slides at 0.1 um/s (validation/morgan2002/fig3_slide.yaml,
out/morgan2002/slide/seed*_v0.1_b0.ckpt.h5), with healing off (b = 0) in the
hold. Writes validation/accuracy/hold_ramp.json and hold_ramp.png.

  /usr/bin/python3 validation/accuracy/hold_ramp.py [--ramps 0,30,100,300,1000] [--seeds 1,2,3]
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "validation", "lib"))
import gouge_h5  # noqa: E402

TOLERANCE = 0.02
N_TC = 10
HOLD_TC = 50


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gouge", default=os.path.join(ROOT, "build", "bin", "gouge"))
    ap.add_argument("--slide", default=os.path.join(ROOT, "out", "morgan2002", "slide"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "accuracy_hold_ramp"))
    ap.add_argument("--ramps", default="0,30,100,300,1000", help="ramp lengths in contact times t_c")
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--kn", type=float, default=4e11, help="the scene's kn (N/m), for t_c")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    ramps = [float(r) for r in a.ramps.split(",")]
    rows, curves = [], []
    for seed in a.seeds.split(","):
        ck = os.path.join(a.slide, f"seed{seed}_v0.1_b0.ckpt.h5")
        if not os.path.exists(ck):
            print(f"skipping seed {seed}: {ck} is missing (run fig3_slide.yaml first)")
            continue
        tc = None
        for R in ramps:
            out = os.path.join(a.out, f"seed{seed}_ramp{R:g}.h5")
            if tc is None:
                tc = gouge_h5.contact_time(os.path.join(a.slide, f"seed{seed}_v0.1_b0.h5"), a.kn)
            hold = HOLD_TC * tc
            prog = (f"[{{velocity: 0 m/s, duration: {hold!r} s}}]" if R == 0 else
                    f"[{{velocity: 0 m/s, duration: {R * tc!r} s, ramp: {R * tc!r} s}}, "
                    f"{{velocity: 0 m/s, duration: {hold!r} s}}]")
            if not os.path.exists(out):
                subprocess.run([a.gouge, "run", os.path.join(ROOT, "scenes", "morgan2002", "shear.yaml"), "-q",
                                "-o", out, "--from", ck,
                                "--set", f"particles.0.file=scenes/morgan2002/packings/seed{seed}.txt",
                                "--set", "engines.contact_healing.b=0",
                                "--set", f"engines.wall.program={prog}",
                                "--set", "output.every=2", "--set", "output.snapshot_every=0"],
                               check=True, cwd=ROOT)
            wall = float(gouge_h5.attrs(out).get("wall_seconds", float("nan")))  # the run's own
            s = gouge_h5.series(out)
            t = (s["time"] - s["time"][0]) / tc
            mu = s["friction"]
            i_stop = int(np.searchsorted(t, R))
            mu_stop = float(mu[i_stop])
            w = (t >= t[i_stop]) & (t <= t[i_stop] + N_TC)
            change = float(np.max(np.abs(mu[w] - mu_stop)))
            rows.append({"seed": int(seed), "ramp_t_c": R, "t_c_s": tc, "ramp_s": R * tc,
                         "ramp_strain": float(s["shear_strain"][i_stop] - s["shear_strain"][0]),
                         "mu_f_before": float(mu[0]), "mu_f_at_stop": mu_stop,
                         "max_change_10_t_c": change, "mu_f_end_of_hold": float(mu[-1]),
                         "static": change <= TOLERANCE, "wall_seconds": wall})
            curves.append((int(seed), R, t - t[i_stop], mu - mu_stop))
            print(rows[-1])

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(13, 4.4))
    colors = {R: c for R, c in zip(ramps, plt.rcParams["axes.prop_cycle"].by_key()["color"])}
    for seed, R, x, y in curves:
        ax.plot(x, y, color=colors[R], lw=0.8, label=f"ramp {R:g} t_c" if seed == curves[0][0] else None)
    ax.axvspan(0, N_TC, color="0.9")
    ax.axhspan(-TOLERANCE, TOLERANCE, color="g", alpha=0.15, label="±0.02 of µf at the stop")
    ax.set_xlim(-5, HOLD_TC)
    ax.set_ylim(-0.8, 0.3)
    ax.set_xlabel("time since the stop / t_c")
    ax.set_ylabel("µf − µf at the stop")
    ax.set_title("Holds without healing from 138 % strain, 3 packings")
    ax.legend(fontsize=7)
    for seed in sorted({r["seed"] for r in rows}):
        rr = [r for r in rows if r["seed"] == seed]
        ax2.semilogy([max(r["ramp_t_c"], 3) for r in rr], [r["max_change_10_t_c"] for r in rr], "o-",
                     label=f"packing {seed}")
    ax2.axhline(TOLERANCE, color="g", lw=1)
    ax2.set_xscale("log")
    ax2.set_xlabel("ramp length / t_c (0 plotted at 3)")
    ax2.set_ylabel("max |µf − µf at the stop|, first 10 t_c")
    ax2.grid(True, which="both", alpha=0.3)
    ax2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "hold_ramp.png"), dpi=110)
    with open(os.path.join(HERE, "hold_ramp.json"), "w") as f:
        json.dump({"tolerance": TOLERANCE, "window_t_c": N_TC, "rows": rows,
                   "command": "/usr/bin/python3 validation/accuracy/hold_ramp.py"}, f, indent=1)


if __name__ == "__main__":
    main()
