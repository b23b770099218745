#!/usr/bin/python3
"""Checks the anchor_spring example: oscillation period against 2π sqrt(m/k)."""
import math
import sys

import h5py
import numpy as np

path = sys.argv[1]
with h5py.File(path, "r") as f:
    t = f["series/time"][:]
    x = f["series/p0_x"][:]
    m = math.pi * 0.1**2 * 1000.0
    k = f["parameters/engines/anchor_spring"].attrs["stiffness"]
# Upward zero crossings of x, linearly interpolated.
idx = np.where((x[:-1] < 0) & (x[1:] >= 0))[0]
tc = t[idx] - x[idx] * (t[idx + 1] - t[idx]) / (x[idx + 1] - x[idx])
period = np.mean(np.diff(tc))
expected = 2 * math.pi * math.sqrt(m / k)
err = abs(period - expected) / expected
print(f"period {period:.6f} s, expected {expected:.6f} s, relative error {err:.2e}")
sys.exit(0 if len(tc) >= 3 and err < 5e-3 else 1)
