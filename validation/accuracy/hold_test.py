#!/usr/bin/python3
"""The hold test of issue P4/P7: is a hold static?

Each case of validation/accuracy/layer_study.yaml ends at 30 % strain with a
checkpoint. From it, this branches (`gouge run --from`) a hold without
healing: the wall's shear velocity drops to 0, the servo keeps sigma_n. If
the grains' inertia unloads the contacts, mu_f relaxes at once; a static
hold keeps mu_f within 0.02 of its value at the stop over the first 10
contact response times t_c = pi sqrt(m/kn) (m: the mean gouge-grain mass
after density scaling).

Writes validation/accuracy/hold.json and hold_relaxation.png.

  /usr/bin/python3 validation/accuracy/hold_test.py [--cases base,I_3.6e14,...]
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
import gouge_h5  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
TOLERANCE = 0.02
N_TC = 10


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gouge", default=os.path.join(ROOT, "build", "bin", "gouge"))
    ap.add_argument("--study", default=os.path.join(ROOT, "out", "accuracy_layer"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "accuracy_hold"))
    ap.add_argument("--cases", default="I_3.6e17,I_3.6e16,base,I_3.6e14,I_3.6e13,I_3.6e12,damping0,damping0.2,kappa1e4")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    index, params = gouge_h5.sweep_index(a.study)
    rows = []
    for case in a.cases.split(","):
        r = index.get(case)
        if not r or r["status"] != "finished":
            print(f"skipping {case}: not finished in {a.study}")
            continue
        sets = ["output.writers=[]", "output.snapshot_every=0", "output.every=1"]
        sets += [f"{k}={r[k]}" for k in params if r[k]]
        base = gouge_h5.series(os.path.join(a.study, case + ".h5"))
        import h5py
        with h5py.File(os.path.join(a.study, case + ".h5"), "r") as f:
            dt = float(f["derived"].attrs["dt"])
            kn = float(f["derived"].attrs["kn"])
        out = os.path.join(a.out, case + ".h5")
        # 50 t_c of hold; t_c is known only from the masses, so take 3000 steps.
        cmd = [a.gouge, "run", os.path.join(ROOT, "scenes", "shear_basic.yaml"), "-q", "-o", out,
               "--from", os.path.join(a.study, case + ".ckpt.h5"),
               "--set", f"engines.wall.program=[{{velocity: 0 m/s, duration: {3000 * dt!r} s}}]"]
        for s in sets:
            cmd += ["--set", s]
        subprocess.run(cmd, check=True)
        tc = gouge_h5.contact_time(out, kn)
        s = gouge_h5.series(out)
        t = s["time"] - s["time"][0]
        mu = s["friction"]
        mu0 = mu[0]
        within = t <= N_TC * tc
        drop = float(np.max(np.abs(mu[within] - mu0)))
        rows.append({
            "case": case, "inertial_number": float(index[case].get("inertial_number") or np.nan),
            "inertial_number_sliding": float(np.nanmean(base["inertial_number"][-20:])),
            "dt": dt, "t_c": tc, "steps_per_t_c": tc / dt, "mu_f_at_stop": float(mu0),
            "max_change_in_10_tc": drop, "mu_f_after_10_tc": float(np.interp(N_TC * tc, t, mu)),
            "mu_f_after_50_tc": float(np.interp(50 * tc, t, mu)) if t[-1] >= 50 * tc else float("nan"),
            "static": drop <= TOLERANCE,
        })
        print(rows[-1])
        rows[-1]["_curve"] = (t / tc, mu - mu0)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(13, 4.4))
    for r in rows:
        x, y = r.pop("_curve")
        ax.plot(x, y, label=f"{r['case']} (I = {r['inertial_number_sliding']:.1e})")
    ax.axvline(N_TC, color="k", ls=":", lw=1)
    ax.axhspan(-TOLERANCE, TOLERANCE, color="g", alpha=0.15, label="±0.02: static")
    ax.set_xlim(0, 50)
    ax.set_xlabel("time since the stop / t_c")
    ax.set_ylabel("mu_f - mu_f at the stop")
    ax.legend(fontsize=7)
    ax.set_title("Hold without healing from 30 % strain (branched): is it static?")
    # The relaxation against the inertial number (the density-scaling family):
    # a power law, extrapolated to where the hold would pass the test.
    fam = [r for r in rows if r["case"].startswith("I_") or r["case"] == "base"]
    fit = {}
    if len(fam) >= 3:
        I = np.array([r["inertial_number_sliding"] for r in fam])
        d = np.array([r["max_change_in_10_tc"] for r in fam])
        slope, icpt = np.polyfit(np.log(I), np.log(d), 1)
        fit = {"exponent": float(slope), "prefactor": float(np.exp(icpt)),
               "I_for_tolerance": float(np.exp((np.log(TOLERANCE) - icpt) / slope))}
        ax2.loglog(I, d, "o", label="max |mu_f - mu_f at stop|, first 10 t_c")
        xx = np.logspace(np.log10(min(I.min(), fit["I_for_tolerance"])), np.log10(I.max()), 50)
        ax2.loglog(xx, fit["prefactor"] * xx ** slope, "--",
                   label=f"fit: {fit['prefactor']:.3g} I^{slope:.2f}; 0.02 at I = {fit['I_for_tolerance']:.1e}")
        ax2.axhline(TOLERANCE, color="g", lw=1)
        ax2.set_xlabel("inertial number I while sliding")
        ax2.set_ylabel("relaxation in 10 t_c")
        ax2.legend(fontsize=7)
        ax2.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "hold_relaxation.png"), dpi=110)
    with open(os.path.join(HERE, "hold.json"), "w") as f:
        json.dump({"tolerance": TOLERANCE, "window_t_c": N_TC, "rows": rows, "fit_against_I": fit,
                   "command": "/usr/bin/python3 validation/accuracy/hold_test.py"}, f, indent=1)


if __name__ == "__main__":
    main()
