#!/usr/bin/python3
"""Local damping in the absolute frame against the shear-flow frame
(newton.damping_frame, issue P4 item 8): the 2000-disk layer of
scenes/shear_basic.yaml sheared to 30 % at 0.1 um/s, at mu_p 0 (where
damping is the only dissipation) and 0.3. Reports mu_f at both walls, the
share of the wall work local damping dissipates and the sliding fraction,
over 10-30 % strain. Runs that already exist in out/flowdamp are reused.

Writes validation/morgan2002/damping_frame.json and damping_frame.md.

  /usr/bin/python3 validation/morgan2002/damping_frame.py [--gouge build/bin/gouge]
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

MEASURE = ("[{type: shear_layer}, {type: contact_stats}, {type: spin_energy}, {type: energy_balance}, "
           "{type: quantity, names: [newton.damping_dissipation]}]")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gouge", default=os.path.join(ROOT, "build", "bin", "gouge"))
    a = ap.parse_args()
    out = os.path.join(ROOT, "out", "flowdamp")
    os.makedirs(out, exist_ok=True)
    rows = []
    for mu in ("0", "0.3"):
        for frame in ("absolute", "shear_flow"):
            h5 = os.path.join(out, f"mu{mu}_{frame}.h5")
            if not os.path.exists(h5):
                subprocess.run([a.gouge, "run", os.path.join(ROOT, "scenes", "shear_basic.yaml"), "-q", "-o", h5,
                                "--set", "engines.wall.program=[{velocity: 0.1 um/s, strain: 0.3}]",
                                "--set", "output.writers=[]", "--set", "output.snapshot_every=0",
                                "--set", "output.every=200", "--set", f"engines.cundall_strack.friction={mu}",
                                "--set", f"engines.newton.damping_frame={frame}",
                                "--set", f"output.measure={MEASURE}"], check=True)
            s = gouge_h5.series(h5)
            w = s["shear_strain"] >= 0.1
            work = s["work_in"][w][-1] - s["work_in"][w][0]
            damp = s["newton.damping_dissipation"][w][-1] - s["newton.damping_dissipation"][w][0]
            rows.append({"mu_p": float(mu), "damping_frame": frame,
                         "mu_f_top": float(np.mean(s["friction"][w])),
                         "mu_f_bottom": float(np.nanmean(s["friction_bottom"][w])),
                         "damping_share_of_work": float(damp / work),
                         "sliding_fraction": float(np.mean(s["sliding_fraction"][w])),
                         "energy_residual_relative": float(s["energy_residual_relative"][-1])})
    with open(os.path.join(HERE, "damping_frame.json"), "w") as f:
        json.dump({"rows": rows, "strain_window": [0.1, 0.3],
                   "command": "/usr/bin/python3 validation/morgan2002/damping_frame.py"}, f, indent=1)
    lines = ["| µp | damping frame | µf top | µf bottom | damping / wall work | sliding | energy residual |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['mu_p']:g} | {r['damping_frame']} | {r['mu_f_top']:.3f} | {r['mu_f_bottom']:.3f} | "
                     f"{r['damping_share_of_work']:.3f} | {r['sliding_fraction']:.3f} | {r['energy_residual_relative']:.3g} |")
    with open(os.path.join(HERE, "damping_frame.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
