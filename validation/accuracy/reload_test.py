#!/usr/bin/python3
"""Reloading after a static hold against the inertial number (issues P4 / P7).

From the 30 % strain checkpoints of the layer study's density-scaling family
(validation/accuracy/layer_study.yaml, out/accuracy_layer: no healing, I from
3e-5 to 3e-3), each branch ramps the wall to rest over 300 contact times
t_c, holds 30 t_c, ramps back to 0.1 um/s over 300 t_c and slides 2 % strain.
The stop is static at every I (hold_ramp.json); the question is what the
reload does without any healing: a quasi-static layer reloads elastically to
its sliding strength, while a layer whose sliding strength is partly held up
by grain agitation (kinetic energy of the velocity fluctuations) loses it in
the hold and first weakens and compacts.

Writes validation/accuracy/reload.json and reload.png.

  /usr/bin/python3 validation/accuracy/reload_test.py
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

RAMP_TC, HOLD_TC, RELOAD_STRAIN = 300, 30, 0.02


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gouge", default=os.path.join(ROOT, "build", "bin", "gouge"))
    ap.add_argument("--study", default=os.path.join(ROOT, "out", "accuracy_layer"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "accuracy_reload"))
    ap.add_argument("--cases", default="I_3.6e16,base,I_3.6e14,I_3.6e13,I_3.6e12")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    index, params = gouge_h5.sweep_index(a.study)
    rows, curves = [], []
    for case in a.cases.split(","):
        r = index.get(case)
        if not r or r["status"] != "finished":
            print(f"skipping {case}: not finished in {a.study}")
            continue
        tc = gouge_h5.contact_time(os.path.join(a.study, case + ".h5"))
        ramp, hold = RAMP_TC * tc, HOLD_TC * tc
        prog = (f"[{{velocity: 0 m/s, duration: {ramp!r} s, ramp: {ramp!r} s}}, {{velocity: 0 m/s, duration: {hold!r} s}}, "
                f"{{velocity: 0.1 um/s, strain: {RELOAD_STRAIN}, ramp: {ramp!r} s}}]")
        out = os.path.join(a.out, case + ".h5")
        if not os.path.exists(out):
            cmd = [a.gouge, "run", os.path.join(ROOT, "scenes", "shear_basic.yaml"), "-q", "-o", out,
                   "--from", os.path.join(a.study, case + ".ckpt.h5"), "--set", f"engines.wall.program={prog}",
                   "--set", "output.writers=[]", "--set", "output.snapshot_every=0", "--set", "output.every=20"]
            for k in params:
                if r[k]:
                    cmd += ["--set", f"{k}={r[k]}"]
            subprocess.run(cmd, check=True)
        wall = float(gouge_h5.attrs(out).get("wall_seconds", float("nan")))  # the run's own
        s = gouge_h5.series(out)
        seg = s["wall.segment"].astype(int)
        seg[0] = 0
        i_stop, i_reload = int(np.argmax(seg >= 1)), int(np.argmax(seg >= 2))
        mu, e = s["friction"], s["shear_strain"]
        mu_stop = float(mu[i_stop])
        rel = e[i_reload:] - e[i_reload]
        m = mu[i_reload:]
        ke = s["kinetic_energy"]
        rows.append({"case": case, "t_c_s": tc, "mu_f_sliding": float(np.mean(mu[:max(i_stop // 4, 2)])),
                     "mu_f_at_stop": mu_stop,
                     "peak_first_0.5pc": float(np.max(m[rel <= 0.005]) - mu_stop),
                     "lowest_in_2pc": float(np.min(m) - mu_stop),
                     "strain_of_lowest": float(rel[np.argmax(-m)]),
                     "kinetic_energy_sliding": float(ke[0]), "kinetic_energy_at_stop": float(ke[i_stop]),
                     "volume_change_reload": float(s["volume_strain"][-1] - s["volume_strain"][i_reload]),
                     "wall_seconds": wall})
        curves.append((case, rel, m - mu_stop))
        print(rows[-1])
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 4.4))
    for case, x, y in curves:
        ax.plot(x * 100, y, lw=0.8, label=case)
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlabel("strain since the reload began (%)")
    ax.set_ylabel("µf − µf at the stop")
    ax.set_title("Reload after a static hold (no healing), 2000-disk layer, density-scaling family", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "reload.png"), dpi=110)
    with open(os.path.join(HERE, "reload.json"), "w") as f:
        json.dump({"ramp_t_c": RAMP_TC, "hold_t_c": HOLD_TC, "reload_strain": RELOAD_STRAIN, "rows": rows,
                   "command": "/usr/bin/python3 validation/accuracy/reload_test.py"}, f, indent=1)


if __name__ == "__main__":
    main()
