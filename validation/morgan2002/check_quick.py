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
frozen = s["fig6_detail"]["frozen0.01"]["age_gain_longest_hold"]
# (The mean still moves a little as contacts open, close or slip and reset.)
assert abs(frozen) < 0.01 * gain, f"mean contact age changed by {frozen:.3g} s with the healing clock stopped"
for key in ("fig2_4", "fig5_6", "fig7"):
    assert s["runtime_s"][key] > 0, key
print("quick set Figures 2-7 ok: dmu/dlnV fixed inertia healing %.4f, control %.4f; age ratio %.0f; beta %.4f / %.4f"
      % (s["fig4_dmu_dlnv_fixed_inertia"], s["fig4_dmu_dlnv_control"], ratio, s["fig6_beta_healing"],
         s["fig6_beta_control"]))
