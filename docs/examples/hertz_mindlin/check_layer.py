#!/usr/bin/python3
"""Checks the Hertz-Mindlin example against the built-in law on the same layer.

  check_layer.py HERTZ.h5 BUILTIN.h5 [--timings HERTZ_S,... BUILTIN_S,...]

The sheared layer of scene.yaml run with hertz_mindlin and with
cundall_strack (same packing, same tangent stiffness at the typical
overlap): mu_f over 1-3 % strain within [0.4, 0.7] for both and within
0.05 of each other; the energy balance closed, |residual| < 1e-3 of the
work put in (energy_balance sums the law's own published elastic energy);
with --timings (seconds per step of interleaved runs), the median of the
Hertz law's at most 1.15 x the built-in law's.
"""
import statistics
import sys

import h5py
import numpy as np


def layer(path):
    with h5py.File(path, "r") as f:
        g, mu = f["series/shear_strain"][:], f["series/friction"][:]
        rel = f["series/energy_residual_relative"][:]
    w = g >= 0.01
    return float(np.mean(mu[w])), float(np.max(np.abs(rel[w]))), float(g[-1])


ok = True
(mu_h, res_h, g_h), (mu_c, res_c, _) = layer(sys.argv[1]), layer(sys.argv[2])
print(f"mu_f over 1-{100 * g_h:.0f} % strain: hertz_mindlin {mu_h:.3f}, cundall_strack {mu_c:.3f}")
print(f"max |energy residual| / work in: hertz_mindlin {res_h:.1e}, cundall_strack {res_c:.1e}")
ok &= 0.4 <= mu_h <= 0.7 and 0.4 <= mu_c <= 0.7 and abs(mu_h - mu_c) <= 0.05
ok &= res_h < 1e-3
if "--timings" in sys.argv:
    i = sys.argv.index("--timings")
    th = statistics.median(float(x) for x in sys.argv[i + 1].split(","))
    tc = statistics.median(float(x) for x in sys.argv[i + 2].split(","))
    print(f"seconds per step (median of interleaved runs): hertz_mindlin {th:.3e}, cundall_strack {tc:.3e}, "
          f"ratio {th / tc:.3f} (at most 1.15)")
    ok &= th <= 1.15 * tc
print("ok" if ok else "FAILED")
sys.exit(0 if ok else 1)
