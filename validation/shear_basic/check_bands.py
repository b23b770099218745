#!/usr/bin/python3
"""CI self-test of a short sheared layer: mean µf over a strain window inside
a band, and the energy residual under a bound.

    check_bands.py OUT.h5 --lo 0.5 --hi 0.7 --from 0.1 [--residual 0.01]
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"))
import gouge_h5  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("h5")
ap.add_argument("--lo", type=float, required=True)
ap.add_argument("--hi", type=float, required=True)
ap.add_argument("--from", dest="start", type=float, required=True)
ap.add_argument("--residual", type=float, default=0.01)
a = ap.parse_args()
s = gouge_h5.series(a.h5)
w = s["shear_strain"] > a.start
mu = float(np.nanmean(s["friction"][w]))
res = float(s["energy_residual"][-1] / (s["work_in"][-1] - s["work_in"][0]))
ok = a.lo <= mu <= a.hi and abs(res) < a.residual
print(f"{a.h5}: mean friction {mu:.3f} (band {a.lo}-{a.hi}) over strain > {a.start}, "
      f"energy residual {100*res:.3f} % of wall work (bound {100*a.residual:.1f} %): {'ok' if ok else 'FAIL'}")
sys.exit(0 if ok else 1)
