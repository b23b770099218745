#!/usr/bin/python3
"""Checks on the quick set's summary (run.sh --quick): the keys are there,
and the physics holds even on a 450-disk layer: mu_f at mu_p 0.3 without
rolling in Morgan's band (0.45-0.75 here: a small layer over 20 % strain
scatters), free rolling well below no rolling at every mu_p, and mu_f rising
with mu_p without rolling."""
import json
import sys

s = json.load(open(sys.argv[1]))
assert s["quick"] is True, "not the quick set"
f = s["fig1_mu_f"]
no, free = {mu: f[mu]["0"] for mu in f}, {mu: f[mu]["100"] for mu in f}
assert 0.45 <= no["0.3"] <= 0.75, f"mu_f(mu_p 0.3, no rolling) = {no['0.3']:.3f}"
for mu in f:
    assert free[mu] < no[mu] - 0.05, f"mu_p {mu}: free rolling {free[mu]:.3f} not below no rolling {no[mu]:.3f}"
assert no["0.1"] < no["0.3"] < no["0.8"], f"no rolling not rising with mu_p: {no}"
assert s["runtime_s"]["fig1"] > 0
print("quick set ok:", {mu: (round(no[mu], 3), round(free[mu], 3)) for mu in sorted(f, key=float)})
