#!/usr/bin/python3
"""Error against run time of the sheared layer (issue P7), from the sweep
validation/accuracy/layer_study.yaml, analysed with validation/lib/study.py.

For each family (dt safety factor, inertial number through density scaling,
stiffness number kappa, local damping) the reference is the family's most
converged member (smallest dt, smallest I, stiffest contacts, no damping).
The error of a case is the difference of its steady-state numbers (10-30 %
strain) from the reference's: mean mu_f (top wall), mean sliding fraction,
the volume strain gained from 10 to 30 % (dilatancy), and the RMS difference
of the mu_f(strain) curves. The realization scatter (the baseline and two
round-off realizations of it) is the noise floor: a difference below it is
not a measured error.

Writes validation/accuracy/layer.json, layer_table.md and
layer_work_precision.png.

  /usr/bin/python3 validation/accuracy/analyze_layer.py [out/accuracy_layer]
"""
import json
import os
import sys

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "validation", "lib"))
import study  # noqa: E402

FAMILIES = {  # the reference first; the derived number that labels the cases
    "dt_safety": (["dt0.1", "dt0.2", "base", "dt0.8"], "dt/dt_crit"),
    "inertial_number": (["I_3.6e11", "I_3.6e12", "I_3.6e13", "I_3.6e14", "base", "I_3.6e16", "I_3.6e17"], "inertial_number"),
    "stiffness_number": (["kappa1e5", "kappa1e4", "base", "kappa1e3"], "stiffness_number"),
    "damping": (["damping0", "base", "damping0.1", "damping0.2"], "damping"),
}
REALIZATIONS = ["base", "base_r1", "base_r2"]
MEANS, CHANGES = ["friction", "sliding_fraction"], ["volume_strain"]


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "out", "accuracy_layer")
    result = study.analyze(out, {f: c for f, (c, _) in FAMILIES.items()}, REALIZATIONS,
                           ("shear_strain", 0.1, 0.3), MEANS, CHANGES)
    for fam, F in result["families"].items():
        label = FAMILIES[fam][1]
        F["label"] = label
        for r in F["rows"]:
            with h5py.File(os.path.join(out, r["case"] + ".h5"), "r") as f:
                r[label] = float(f["derived"].attrs[label])
            r["cost_s_per_unit_strain"] = r["wall_s"] / 0.3
    result["command"] = ("build/bin/gouge sweep validation/accuracy/layer_study.yaml -j 2 && "
                         "/usr/bin/python3 validation/accuracy/analyze_layer.py")
    with open(os.path.join(HERE, "layer.json"), "w") as f:
        json.dump(result, f, indent=1)
    lines = ["Each point: the mean over its realizations (n: the case and its round-off realizations <case>_r1, _r2) "
             "± their standard deviation; err: |point - reference| ± its standard error.", "",
             "| family | case | setting | n | wall s | mu_f | err | sliding | err | dilatancy 10-30 % | err | mu_f curve RMS |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]

    def pm(r, k, digits):
        sc, se = r[k + "_scatter"], r[k + "_error_se"]
        v = f"{r[k]:.{digits}f}" + (f" ± {sc:.{digits}f}" if sc == sc else "")
        e = f"{r[k + '_error']:.{digits}f}" + (f" ± {se:.{digits}f}" if se == se else "")
        return v, e

    for fam, F in result["families"].items():
        for r in F["rows"]:
            ref = " (reference)" if r["case"] == F["reference"] else ""
            (mu, emu), (sl, esl), (vo, evo) = pm(r, "friction", 3), pm(r, "sliding_fraction", 3), pm(r, "volume_strain", 4)
            lines.append(f"| {fam} | {r['case']}{ref} | {F['label']} = {r[F['label']]:.3g} | {r['realizations']} | "
                         f"{r['wall_s']:.0f} | {mu} | {emu} | {sl} | {esl} | {vo} | {evo} | {r['curve_rms_error']:.3f} |")
    noise = result["realization_scatter_std"]
    lines += ["", "Realization scatter, std over " + ", ".join(result["realizations"]) + ": " +
              ", ".join(f"{k} {v:.4f}" for k, v in noise.items())]
    with open(os.path.join(HERE, "layer_table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    study.plot(result, MEANS + CHANGES, os.path.join(HERE, "layer_work_precision.png"),
               "2000-disk layer: error of steady-state numbers (10-30 % strain) against run time")


if __name__ == "__main__":
    main()
