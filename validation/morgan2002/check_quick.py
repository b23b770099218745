#!/usr/bin/python3
"""Checks on the quick set's summary (run.sh --quick): the keys are there,
and the physics holds even on a 450-disk layer: mu_f at mu_p 0.3 without
rolling in Morgan's band (0.45-0.75 here: a small layer over 20 % strain
scatters), free rolling well below no rolling at every mu_p, and mu_f rising
with mu_p without rolling."""
import json
import os
import sys

import h5py
import numpy as np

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

# Figures 2-7 in small (one packing, 25 % strain, holds 0/100/1000/10000 s).
for key in ("fig3_stick_slip_events_slowest", "fig3_peak_mu_f_control", "fig3_peak_mu_f_healing",
            "fig4_dmu_dlnv_fixed_inertia", "fig4_dmu_dlnv_control", "fig6_beta_healing", "fig6_beta_control",
            "fig7_fixed_inertia_slip_length_strain_up", "fig7_fixed_inertia_slip_length_strain_down"):
    assert key in s and s[key] is not None and s[key] == s[key], f"{key} missing or not a number: {s.get(key)}"
t = s["fig4_table"]
# At a fixed inertial number the control is one run slowed down 100x in time:
# no rate dependence beyond the noise of a small layer.
assert abs(s["fig4_dmu_dlnv_control"]) < 0.02, f"fixed-inertia control rate dependence {s['fig4_dmu_dlnv_control']:.4f}"
# The healing clock runs in physical time: contacts 100x slower are ~100x older.
ratio = t["v0.001_b0.01"]["mean_age"] / t["v0.1_b0.01"]["mean_age"]
assert 20 < ratio < 1000, f"mean contact age ratio 0.001/0.1 um/s = {ratio:.1f}"
assert t["v0.001_b0.01"]["mean_mu"] > t["v0.1_b0.01"]["mean_mu"] > 0.3, "healed friction not growing with age"
# Holds branch with the contact ages: over the 10000 s hold they grow by a
# good part of it (the contacts that stay static), and not at all with the
# healing clock stopped at the branch. (Whether a hold is static is checked
# on the full layer, validation/accuracy/hold_ramp.py: a 450-disk layer
# relaxes more.)
gain = s["fig6_detail"]["healing0.01"]["age_gain_longest_hold"]
assert gain > 5000, f"mean contact age grew by {gain:.0f} s over a 10000 s hold"
# With the clock stopped the mean age still moves as contacts open, form or
# slip and reset (by 2 % of the healing run's gain in one trajectory of this
# small layer, under the old 1 % bound in those before), so the clocks are
# checked contact by contact, from the branch's snapshot to the run's last:
# every contact in both keeps its age to the microsecond or was reset to
# zero (frozen), or gained exactly the time between them, or less after a
# reset (healing).
def persisting_ages(case):
    with h5py.File(os.path.join(os.path.dirname(sys.argv[1]), "holds", case + ".h5"), "r") as h:
        snaps = sorted(h["snapshots"], key=int)
        first, last = h["snapshots"][snaps[0]], h["snapshots"][snaps[-1]]
        ages = []
        for snap in (first, last):
            c = snap["contacts"]
            real = c["real"][:] > 0
            keys = zip(*(c[k][:][real] for k in ("id1", "id2", "shift_x", "shift_y")))
            ages.append(dict(zip(keys, c["age"][:][real])))
        span = float(last.attrs["time"] - first.attrs["time"])
    both = sorted(set(ages[0]) & set(ages[1]))
    return np.array([ages[0][k] for k in both]), np.array([ages[1][k] for k in both]), span


a0, a1, span = persisting_ages("frozen0.01_seed1_hold10000")
kept = np.abs(a1 - a0) <= 1e-6
assert len(a0) > 100 and np.all(kept | (a1 <= 1e-6)), (
    f"with the healing clock stopped {np.sum(~kept & (a1 > 1e-6))} of {len(a0)} contacts aged "
    f"(largest change {np.max(np.abs(a1 - a0)):.3g} s over {span:.0f} s)")
assert kept.mean() > 0.5, f"only {kept.sum()} of {len(a0)} contacts kept their age with the clock stopped"
a0, a1, span = persisting_ages("healing0.01_seed1_hold10000")
full = np.abs((a1 - a0) - span) <= 1e-6 * span
assert np.all(a1 <= span * (1 + 1e-9) + a0 * full), "a contact aged more than the time that passed"
assert full.mean() > 0.1, f"only {full.sum()} of {len(a0)} contacts aged through the whole {span:.0f} s"
for key in ("fig2_4", "fig5_6", "fig7"):
    assert s["runtime_s"][key] > 0, key
print("quick set Figures 2-7 ok: dmu/dlnV fixed inertia healing %.4f, control %.4f; age ratio %.0f; beta %.4f / %.4f"
      % (s["fig4_dmu_dlnv_fixed_inertia"], s["fig4_dmu_dlnv_control"], ratio, s["fig6_beta_healing"],
         s["fig6_beta_control"]))
