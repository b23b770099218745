#!/usr/bin/python3
"""Writes the Figures 2-7 part of docs/reproduction.md from the committed
results: validation/morgan2002/summary.json (analyze_fig3/5/7.py),
holds_slow/summary.json, reset_never/summary.json, and the fixed-mass step
legs (out/morgan2002/steps_down, for the late means). Every number in that
part of the report comes from here; rerun it after the analyses.

  /usr/bin/python3 validation/morgan2002/write_report.py
"""
import json
import os
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))

DOC = os.path.join(ROOT, "docs", "reproduction.md")
BEGIN, END = "<!-- fig2_7:begin -->", "<!-- fig2_7:end -->"

TEMPLATE = """## Figures 2–4: constant velocity, 0.1 to 0.001 µm/s

**Paper.** Without healing the strain is distributed (Fig. 2b); with
healing it localizes (2c, d). At 0.001 µm/s with healing, repeated
stick-slip with consistent peaks (Fig. 3a, b); at 0.1 µm/s symmetric
oscillations instead (3c, d). Peak µf ≈ 0.60–0.62 in the control,
≈ 0.7 with healing. Mean µf, volume strain and the percentage of sliding
contacts all rise with log velocity (Fig. 4): velocity strengthening.

**Ours** (three packings, slides to 138 % plus their continuations to
150 %, at a fixed inertial number; steady state 30–150 %;
[fig3_table.md](../validation/morgan2002/fig3_table.md),
[fig2_particles.png](../validation/morgan2002/fig2_particles.png),
[fig3_friction.png](../validation/morgan2002/fig3_friction.png),
[fig4_means.png](../validation/morgan2002/fig4_means.png)):

{FIG4_TABLE}

- **Velocity dependence of µf at a fixed inertial number: none beyond the
  control's.** dµf/d ln V = {FI_H} with healing and {FI_C} for the control
  (± SE over packings, `fig4_dmu_dlnv_fixed_inertia`, `fig4_dmu_dlnv_control`).
  The control should have none by construction (one run slowed down in
  time); its slope is a small systematic that this study did not trace,
  or an underestimated error, and healing adds nothing to it. Not the
  servo's absolute velocity limit: it is never reached (largest |v_n|
  4.5e-8 m/s at 0.1 µm/s against 1e-6). But σn fluctuates differently at
  the three velocities (standard deviation 0.70 MPa at 0.1 µm/s, 0.93 at
  0.01 µm/s, packing 1), so the servo is the next suspect.
  The contact ages grow a hundredfold from 0.1 to 0.001 µm/s (mean age
  {AGE_FAST} s to {AGE_SLOW} s) and the mean contact friction with them ({MU_FAST}
  to {MU_SLOW}), but the layer's friction does not follow: the contacts that
  limit its strength are the sliding ones, and slipping resets their age to
  µ0 (`reset: sliding`).
- **What does follow the velocity with healing:** the sliding fraction,
  {SL_SLOW} → {SL_MID} → {SL_FAST} % from 0.001 to 0.1 µm/s (control
  {SLC_SLOW} → {SLC_MID} → {SLC_FAST} %), the paper's Fig. 4c trend, and the dilatancy over
  30–150 %, {VOL_SLOW} → {VOL_FAST} % (control {VOL_C} %, no trend).
- **Stick-slip.** Stress drops larger than 0.05 in µf over 30–150 %:
  with healing {DR_FAST}, {DR_MID} and {DR_SLOW} at 0.1, 0.01 and 0.001 µm/s;
  the control {DRC_MIN}–{DRC_MAX} at every velocity. Healing adds stress
  drops as the velocity falls ({DR_SLOW} ± {DR_SLOW_SE} against {DRC_SLOW} ±
  {DRC_SLOW_SE} at 0.001 µm/s). They are not the paper's regular cycles: the
  loading strain before a drop is {LD_SLOW} of the drop's own strain at 0.001
  µm/s and {LD_FAST} at 0.1 µm/s (a stick-slip cycle would load slowly and
  drop suddenly, ≫ 1). The mean peak before a drop: {PK_H} ± {PK_H_SE} with
  healing, {PK_C} ± {PK_C_SE} in the control at 0.001 µm/s
  (`fig3_peak_mu_f_*`); the paper's 0.6–0.62 against 0.7 is not seen at
  this inertial number.
- **Localization.** Every run, control included, shears mostly in the top
  third of the layer (Fig. 2; the localization index {LOC_C} for the
  control and {LOC_H} with healing at 0.001 µm/s, 1 = all shear in one tenth
  of the layer). The paper's distributed control is not reproduced. Whether
  the absolute frame of the local damping, which drags the grains the wall
  carries ([damping_frame.md](../validation/morgan2002/damping_frame.md)),
  causes it is not tested here.

**At a fixed grain mass the healing locks the contacts; µf rises within
its scatter.** The Figure 7 step down keeps the 0.1 µm/s density while the
wall goes to 0.001 µm/s, so the inertial number falls to 1e-5 ({FD_N}
packings, 6 % strain each). There, with healing, the sliding fraction over
the last 4 % falls to {FD_SL_H} % on every packing (control {FD_SL_C} %), and
µf is {FD_MU_H} (control {FD_MU_C}; mean ± SE over packings). The sliding
fraction is the robust signal: at I ≈ 1e-3 the grains' agitation keeps
contacts slipping and resetting their age, at I ≈ 1e-5 they stay stuck
long enough to heal. The rise of µf, {FD_MU_DIFF}, is about one standard
error: packing 1 alone gave 0.684 against 0.575 (the paper's "≈ 0.7
against 0.6"), packings 2 and 3 gave {FD_MU_23}. So the choice of
inertial number decides whether the contacts heal, and the fixed-inertia
technique (which makes the slow runs affordable) hides it; whether the
layer's friction follows needs longer slides than 6 %. A slide at
I = 1e-5 to 150 % would take about 9 h per case here.

**Velocity strengthening at a fixed mass.** From the two fixed-mass steps
({FD_N} packings): dµf/d ln V = {FD_DMU_H} with healing and {FD_DMU_C}
without (± SE over packings; `fig4_dmu_dlnv_healing`,
`fig4_dmu_dlnv_fixed_density_control`). Packing 1 alone had given −0.0185
with healing (velocity weakening); over three packings the healing slope
is indistinguishable from zero. The
accuracy study's density family (no healing, one packing,
[accuracy.md](accuracy.md) §3) gives the inertial part of a fixed-mass
series: µf rises from 0.566 at I = 3e-5 to 0.593 at 1e-3 and 0.624 at
1e-2, about +0.008 per e-fold of I, hence of V. **The paper's velocity
strengthening is not reproduced with healing**: at a fixed mass healing
adds no measurable rate dependence, and the only strengthening is the
inertial one of a density-scaled layer.

## Figures 5–6: slide-hold-slide

**Paper.** Holds of increasing duration at 138 % strain and 0.1 µm/s:
relaxation during the hold and the peak on reloading both grow with log
hold time; sliding contacts mirror friction; dilation is suppressed after
holds; branched runs decorrelate within ~5 % strain.

**Ours** ([fig5_table.md](../validation/morgan2002/fig5_table.md),
[fig5_holds.png](../validation/morgan2002/fig5_holds.png),
[fig6_healing.png](../validation/morgan2002/fig6_healing.png);
`fig5_holds_static.yaml`): from the 138 % states of the 0.1 µm/s slides,
the wall ramps to rest over 2755 s (1000 t_c, the ramp that passes the
static test on all three packings, [accuracy.md](accuracy.md) §4.2),
holds 0–10⁴ s (ten holds), ramps back up over 2755 s and slides 5 %. Four
families on three packings: healing b = 0.01 and 0.03 (each from its own
slide), the b = 0 control, and the b = 0.01 state with its healing clock
stopped at the branch (the paired control: identical up to the branch, so
the difference is what aging during the hold adds). The peak is the
highest µf within the first 1.6 % of the reload (the ramp up covers 1.5 %)
minus µf at the stop.

- **The holds are static**: the b = 0 pilot of this ramp
  ([accuracy.md](accuracy.md) §4.2, sampled every 2 steps) changes µf by
  at most {PILOT_1000} in the first 10 t_c after the stop on the three
  packings (the issue's test: ≤ 0.02); the control holds themselves,
  sampled every 50 steps (five samples per 10 t_c), give {STATIC_CHANGE}. Over the long holds µf then relaxes by {REL_H10000} over 10⁴ s
  with b = 0.01 and by {REL_C10000} in the control (mean ± SE over
  packings).
- **β, the peak on reloading per decade of hold time** (holds ≥ 1 s, per
  packing, then mean ± SE over packings): {BETA_TABLE}
  {BETA_VERDICT}
- **With the shorter ramps of 300 t_c** (830 s, `fig5_holds.yaml`, static on
  two packings of three in the pilot: {PILOT_300} on the third;
  [holds_300tc/fig5_table.md](../validation/morgan2002/holds_300tc/fig5_table.md),
  peak within 0.5 %): {HOLDS_300}
- **At I ≈ 1e-5 the holds are static, and healing still does not raise the
  reload peak beyond its controls.** Holds from the ends of the fixed-mass
  steps down ({SLOW_PACKINGS} packings, seven holds 0–10⁴ s, reloaded at
  0.001 µm/s, `fig5_holds_slow.yaml`,
  [holds_slow/fig5_table.md](../validation/morgan2002/holds_slow/fig5_table.md)):
  the largest change of µf in the first 10 t_c is {SLOW_STATIC}. β per decade
  (mean ± SE over packings): {SLOW_BETA_H} ± {SLOW_BETA_H_SE} with healing,
  {SLOW_BETA_C} ± {SLOW_BETA_C_SE} for the control, {SLOW_BETA_F} ±
  {SLOW_BETA_F_SE} with the clock stopped; healing against the control
  {SLOW_SEP_C} SE, paired against the stopped clock {SLOW_PAIRED} ±
  {SLOW_PAIRED_SE}. Packing 1 alone had shown β = +0.0066 ± 0.0025 (2.6
  regression SE); the other two packings do not repeat it. The reload peak
  with healing is large at every hold, zero included ({SLOW_PEAK0} at hold 0):
  the locked, healed contacts must break on reloading whatever the hold.
  **The issue's test fails at I ≈ 1e-5 too.**
- **Branched runs decorrelate within a few per cent strain**, as in the
  paper (~5 %). Against the zero hold of the same packing and family, the
  RMS difference of µf (0.25 % windows) reaches half of that between
  different packings after {DIVERGENCE}
  ([divergence_table.md](../validation/morgan2002/{DIV_DIR}divergence_table.md),
  [divergence.png](../validation/morgan2002/{DIV_DIR}divergence.png),
  `analyze_divergence.py`).

## Figure 7: velocity steps

**Paper.** ×100 steps between 0.1 and 0.001 µm/s branched from one state:
a direct increase on the step up, decaying to a higher mean value over
~6 % strain; a drop on the step down, climbing to a lower mean over 7–8 %.
Sliding contacts mirror friction.

**Ours** ([fig7_table.md](../validation/morgan2002/fig7_table.md),
[fig7_steps.png](../validation/morgan2002/fig7_steps.png)): from the
138 % states, a step down then, from its end, a step back up, with healing
and without; constant-velocity control: the continuation at 0.1 µm/s.

{STEPS_TABLE}

- **The direct effect's noise floor.** The direct effect is the extreme of
  a fluctuating µf within 0.5 % strain of the step, so it is biased even
  without a step. The fixed-inertia steps without healing are exact no-ops
  (the clock factor does nothing at b = 0) and measure that bias: {FIC_DIR_DOWN}
  (down) and {FIC_DIR_UP} (up), ± SE over packings.
- **Fixed mass** ({FD_N} packings, 6 % per leg): direct effects {FD_DIR_DOWN} on the
  step down and {FD_DIR_UP} on the step up with healing, {FDC_DIR_DOWN} and
  {FDC_DIR_UP} without, beyond that floor on the step down: the paper's signs,
  but present without healing, i.e. the inertial ρ c dV of a density-scaled
  layer (accuracy.md §4.1). The evolution with healing is {FD_EV_DOWN} after
  the step down and {FD_EV_UP} after the step up; without healing {FDC_EV_DOWN}
  and {FDC_EV_UP}: none is resolved beyond its scatter over packings (packing
  1 alone had suggested velocity weakening, +0.053 and −0.117). Fitted slip
  lengths {FD_SL_DOWN} (down) and {FD_SL_UP} strain (up); several fits end at the
  grid's bound (0.3) or below 0.01, so the slip length is not determined.
- **Fixed inertia** (three packings: the healing clock ×100 at 0.1 µm/s,
  then ×1, 10 % per leg): with healing the evolution is {FI_EV_DOWN} (down)
  and {FI_EV_UP} (up), against {FIC_EV_DOWN} and {FIC_EV_UP} for the no-op
  steps: not distinguishable from noise; slip-length fits {FI_SL_DOWN} and
  {FI_SL_UP} strain.
- So direct and evolution effects are measured in both steps with fitted
  slip lengths and their errors, but at a fixed mass the direct effect is
  inertia and the evolution is within its scatter, and at a fixed inertial
  number there is no measurable effect: **the paper's
  rate-and-state-like response (a direct increase decaying to a higher level
  on the step up) is not reproduced.**

## Static/dynamic friction

**Paper.** Option 1: a static friction that drops at once to a dynamic
one on slip and recovers at once when slip stops; "rapid strength loss
during dynamic slip, and instantaneous strength recovery", with no
strength evolution.

**Ours** (`scenes/morgan2002/shear_static_dynamic.yaml`: µs = 0.4, about
what a b = 0.01 contact reaches after 10⁴ s, and µd = 0.3, the healing
law's µ0; `variant_static_dynamic_*.yaml`, `analyze_static_dynamic.py`,
[static_dynamic/table.md](../validation/morgan2002/static_dynamic/table.md),
[static_dynamic/friction.png](../validation/morgan2002/static_dynamic/friction.png)):
{STATIC_DYNAMIC}

## The variant with the healing age counted from contact formation

Morgan tracks "contact duration". `contact_healing.reset: never` counts
the age from when the contact formed, so sliding contacts heal too
(`variant_reset_never_*.yaml`;
[reset_never/fig3_table.md](../validation/morgan2002/reset_never/fig3_table.md),
[reset_never/fig5_table.md](../validation/morgan2002/reset_never/fig5_table.md),
[reset_never/fig6_healing.png](../validation/morgan2002/reset_never/fig6_healing.png)).
{VARIANT}

## Run time and the summary

{RUNTIME}

`validation/morgan2002/summary.json` has every key the issue asks for. The
quick set (`run.sh --quick`, CI) runs all of these experiments on a
450-disk layer in about 5 minutes and checks that the fixed-inertia control
has no rate dependence, that contact ages scale with 1/V, and that holds
keep (or, with the clock stopped, freeze) the contact ages.
"""


def load(path):
    return json.load(open(path)) if os.path.exists(path) else {}


def f3(x, sign=False):
    if x is None or not np.isfinite(x):
        return "n/a"
    return f"{x:+.3f}" if sign else f"{x:.3f}"


def f4(x, sign=True):
    if x is None or not np.isfinite(x):
        return "n/a"
    return f"{x:+.4f}" if sign else f"{x:.4f}"


def holds_sentence(summary, control_from=None, verdict_only=False):
    """β of every family (mean ± SE over packings), the static test, and
    the issue's verdict (healing above its control by >= 3 SE); or the
    comparison with the controls and the verdict alone."""
    d = summary.get("fig6_detail", {})
    if not d:
        return "not run yet."
    parts = []
    for fam, label in (("healing0.01", "b = 0.01"), ("healing0.03", "b = 0.03"), ("control", "control b = 0"),
                       ("frozen0.01", "b = 0.01 with the clock stopped")):
        r = d.get(fam, {}).get("peak", {})
        if r and r.get("packings"):
            parts.append(f"{label} {f4(r.get('beta'))} ± {f4(r.get('beta_se'), False)}")
    static = d.get("control", {}).get("max_change_10_t_c", float("nan"))  # the b = 0 pilot
    seps = {f: d.get(f"{f}_vs_control", {}).get("separation_in_se", float("nan")) for f in ("healing0.01", "healing0.03")}
    pf = d.get("healing0.01_vs_frozen0.01", {})
    passed = [f for f, v in seps.items() if np.isfinite(v) and v >= 3]
    gain = d.get("healing0.01", {}).get("mu_gain_longest_hold", float("nan"))
    head = (f"β per decade (reload peak, mean ± SE over packings): {'; '.join(parts)}. The largest change of µf "
            f"in the first 10 t_c after the stop, without healing, is {static:.3f} (static: ≤ 0.02). " +
            (f"Over the longest hold the mean contact friction rises by {gain:+.3f} with b = 0.01. "
             if np.isfinite(gain) else ""))
    text = (("" if verdict_only else head) +
            f"Healing against the control{control_from or ''}: {seps['healing0.01']:+.1f} SE (b = 0.01), "
            f"{seps['healing0.03']:+.1f} SE (b = 0.03); paired against the stopped clock "
            f"{f4(pf.get('paired_beta'))} ± {f4(pf.get('paired_beta_se'), False)} "
            f"({pf.get('paired_separation_in_se', float('nan')):+.1f} SE). ")
    if passed:
        text += ("**The issue's test (healing β above its control by ≥ 3 SE) passes for " +
                 " and ".join("b = " + f.replace("healing", "") for f in passed) + ".**")
    else:
        text += "**The issue's test (healing β above its control by ≥ 3 SE) fails.**"
        below = [f for f, v in seps.items() if np.isfinite(v) and v <= -3]
        if below:
            text += (" With " + " and ".join("b = " + f.replace("healing", "") for f in below) +
                     " β is even below the control's by 3 SE or more (three packings: a t-test with two degrees "
                     "of freedom, so weak evidence either way).")
    if verdict_only and np.isfinite(gain):
        text += (f" The contacts do heal: over the longest hold the mean contact friction rises by {gain:+.3f} with "
                 "b = 0.01, but the layer's reload peak does not follow.")
    return text


def nine_packings(summary, short=None):
    """The hold test of reset: never on packings 1-9 (b 0.03 on all nine,
    b 0.01 on those that have it), if run; short: the same analysis without
    the longest hold."""
    d = summary.get("fig6_detail", {})
    c = d.get("control", {}).get("peak", {})
    if not c.get("packings"):
        return ""
    parts, passed = [], []
    for fam, b in (("healing0.03", "0.03"), ("healing0.01", "0.01")):
        h = d.get(fam, {}).get("peak", {})
        if not h.get("packings"):
            continue
        sep = d.get(f"{fam}_vs_control", {}).get("separation_in_se", float("nan"))
        parts.append(f"β = {f4(h['beta'])} ± {f4(h['beta_se'], False)} per decade with b = {b} ({h['packings']} "
                     f"packings, {sep:+.1f} SE above the control)")
        if sep >= 3:
            passed.append(b)
    return (f"\n\nOn nine packings (1–3 and 4–9 of `more_packings_*.yaml`, over the six holds 0–10⁴ s that all "
            f"of them have; "
            f"[reset_never_9/fig5_table.md](../validation/morgan2002/reset_never_9/fig5_table.md)): "
            + "; ".join(parts) + f"; the control {f4(c['beta'])} ± {f4(c['beta_se'], False)} ({c['packings']}). " +
            ("**The issue's test (≥ 3 SE) passes with the age counted from contact formation at b = "
             + " and ".join(passed) + ".**" if passed else "**The issue's test (≥ 3 SE) still fails.**")
            + short_holds(short))


def short_holds(summary):
    """β of b = 0.03 over the holds up to 1000 s: where the growth is."""
    d = (summary or {}).get("fig6_detail", {})
    h, c = d.get("healing0.03", {}).get("peak", {}), d.get("control", {}).get("peak", {})
    if not h.get("packings"):
        return ""
    sep = d.get("healing0.03_vs_control", {}).get("separation_in_se", float("nan"))
    return (f" But the growth is all in the longest hold: over the holds 1–1000 s alone β = {f4(h['beta'])} ± "
            f"{f4(h['beta_se'], False)} with b = 0.03 against {f4(c['beta'])} ± {f4(c['beta_se'], False)} "
            f"({sep:+.1f} SE; [reset_never_9/holds_to_1000s/fig5_table.md]"
            "(../validation/morgan2002/reset_never_9/holds_to_1000s/fig5_table.md)). With the age counted from "
            "formation a contact is already about 10⁴ s old at the stop (the mean age at 0.1 µm/s plus the "
            "ramp), so a hold t_h adds b ln(1 + t_h/age) to its µ: nothing measurable until t_h reaches the "
            "age. The paper's log-linear growth from 1 s is not reproduced; ours is the onset of that law.")


def main():
    s = load(os.path.join(HERE, "summary.json"))
    slow = load(os.path.join(HERE, "holds_slow", "summary.json"))
    var = load(os.path.join(HERE, "reset_never", "summary.json"))
    t = s.get("fig4_table", {})
    g = lambda key, field: t.get(key, {}).get(field, float("nan"))  # noqa: E731
    v = {}
    rows = ["| V (µm/s) | b | µf | sliding (%) | Δ volume 30-150 % (%) | mean contact age (s) | mean contact µ | "
            "drops > 0.05 | mean peak µf |", "|---|---|---|---|---|---|---|---|---|"]
    for vel in ("0.1", "0.01", "0.001"):
        for b in ("0.01", "0"):
            r = t.get(f"v{vel}_b{b}")
            if r:
                rows.append(f"| {vel} | {b} | {r['friction']:.3f} ± {r['friction_se']:.3f} | "
                            f"{100 * r['sliding_fraction']:.1f} ± {100 * r['sliding_fraction_se']:.1f} | "
                            f"{100 * r['volume_strain_change']:.2f} ± {100 * r['volume_strain_change_se']:.2f} | "
                            f"{r['mean_age']:.3g} | {r['mean_mu']:.3f} | {r['drops']:.0f} ± {r['drops_se']:.0f} | "
                            f"{r['peak_mu_f']:.3f} |")
    r03 = t.get("v0.1_b0.03")
    if r03:
        rows.append(f"| 0.1 | 0.03 | {r03['friction']:.3f} ± {r03['friction_se']:.3f} | "
                    f"{100 * r03['sliding_fraction']:.1f} ± {100 * r03['sliding_fraction_se']:.1f} | "
                    f"{100 * r03['volume_strain_change']:.2f} ± {100 * r03['volume_strain_change_se']:.2f} | "
                    f"{r03['mean_age']:.3g} | {r03['mean_mu']:.3f} | {r03['drops']:.0f} ± {r03['drops_se']:.0f} | "
                    f"{r03['peak_mu_f']:.3f} |")
    v["FIG4_TABLE"] = "\n".join(rows)
    v["FI_H"] = f"{f4(s.get('fig4_dmu_dlnv_fixed_inertia'))} ± {f4(s.get('fig4_dmu_dlnv_fixed_inertia_se'), False)}"
    v["FI_C"] = f"{f4(s.get('fig4_dmu_dlnv_control'))} ± {f4(s.get('fig4_dmu_dlnv_control_se'), False)}"
    v["AGE_FAST"], v["AGE_SLOW"] = f"{g('v0.1_b0.01', 'mean_age'):.3g}", f"{g('v0.001_b0.01', 'mean_age'):.3g}"
    v["MU_FAST"], v["MU_SLOW"] = f3(g("v0.1_b0.01", "mean_mu")), f3(g("v0.001_b0.01", "mean_mu"))
    for tag, vel in (("SLOW", "0.001"), ("MID", "0.01"), ("FAST", "0.1")):
        v[f"SL_{tag}"] = f"{100 * g(f'v{vel}_b0.01', 'sliding_fraction'):.1f}"
        v[f"DR_{tag}"] = f"{g(f'v{vel}_b0.01', 'drops'):.0f}"
    v["SLC_SLOW"], v["SLC_MID"], v["SLC_FAST"] = (f"{100 * g(f'v{x}_b0', 'sliding_fraction'):.1f}"
                                                  for x in ("0.001", "0.01", "0.1"))
    v["VOL_SLOW"], v["VOL_FAST"] = (f"{100 * g('v0.001_b0.01', 'volume_strain_change'):.2f}",
                                    f"{100 * g('v0.1_b0.01', 'volume_strain_change'):.2f}")
    v["VOL_C"] = "/".join(f"{100 * g(f'v{x}_b0', 'volume_strain_change'):.2f}" for x in ("0.001", "0.01", "0.1"))
    dc = [g(f"v{x}_b0", "drops") for x in ("0.1", "0.01", "0.001")]
    v["DRC_MIN"], v["DRC_MAX"] = f"{min(dc):.0f}", f"{max(dc):.0f}"
    v["DRC_SLOW"] = f"{g('v0.001_b0', 'drops'):.0f}"
    v["DR_SLOW_SE"], v["DRC_SLOW_SE"] = f"{g('v0.001_b0.01', 'drops_se'):.0f}", f"{g('v0.001_b0', 'drops_se'):.0f}"
    v["LD_SLOW"], v["LD_FAST"] = f"{g('v0.001_b0.01', 'load_to_drop_ratio'):.2f}", f"{g('v0.1_b0.01', 'load_to_drop_ratio'):.2f}"
    v["PK_H"], v["PK_H_SE"] = f3(s.get("fig3_peak_mu_f_healing")), f3(s.get("fig3_peak_mu_f_healing_se"))
    v["PK_C"], v["PK_C_SE"] = f3(s.get("fig3_peak_mu_f_control")), f3(s.get("fig3_peak_mu_f_control_se"))
    v["LOC_C"], v["LOC_H"] = f"{g('v0.001_b0', 'localization'):.2f}", f"{g('v0.001_b0.01', 'localization'):.2f}"
    br = s.get("fig7_branches", {})
    bget = lambda key, f: br.get(key, {}).get(f, float("nan"))  # noqa: E731
    t7 = s.get("fig7_table", {})
    fdh, fdc = t7.get("fixed_density_b0.01_down", {}), t7.get("fixed_density_b0_down", {})
    nan = float("nan")
    v["FD_N"] = str(fdh.get("branches", 0))
    v["FD_SL_H"] = f"{100 * fdh.get('sliding_late', nan):.1f} ± {100 * fdh.get('sliding_late_se', nan):.1f}"
    v["FD_SL_C"] = f"{100 * fdc.get('sliding_late', nan):.1f} ± {100 * fdc.get('sliding_late_se', nan):.1f}"
    v["FD_MU_H"] = f"{f3(fdh.get('mu_late'))} ± {f3(fdh.get('mu_late_se'))}"
    v["FD_MU_C"] = f"{f3(fdc.get('mu_late'))} ± {f3(fdc.get('mu_late_se'))}"
    v["FD_MU_DIFF"] = f"{f3(fdh.get('mu_late', nan) - fdc.get('mu_late', nan), True)} ± " \
                      f"{f3(float(np.hypot(fdh.get('mu_late_se', nan), fdc.get('mu_late_se', nan))))}"
    v["FD_MU_23"] = " and ".join(f3(bget(f"fixed_density_seed{k}_b0.01_down", "mu_late")) + " against " +
                                 f3(bget(f"fixed_density_seed{k}_b0_down", "mu_late")) for k in (2, 3))
    v["FD_DMU_H"] = f"{f4(s.get('fig4_dmu_dlnv_healing'))} ± {f4(s.get('fig4_dmu_dlnv_healing_se'), False)}"
    v["FD_DMU_C"] = f"{f4(s.get('fig4_dmu_dlnv_fixed_density_control'))} ± " \
                    f"{f4(s.get('fig4_dmu_dlnv_fixed_density_control_se'), False)}"
    # Holds.
    d = s.get("fig6_detail", {})
    beta_rows = []
    for fam, label in (("healing0.01", "healing b 0.01"), ("healing0.03", "healing b 0.03"), ("control", "control b 0"),
                       ("frozen0.01", "b 0.01, clock stopped at the branch")):
        r = d.get(fam, {}).get("peak", {})
        rr = d.get(fam, {}).get("relax", {})
        if r:
            beta_rows.append(f"{label} {f4(r.get('beta'))} ± {f4(r.get('beta_se'), False)} ({r.get('packings')} packings; "
                             f"relaxation {f4(rr.get('beta'))} ± {f4(rr.get('beta_se'), False)})")
    v["BETA_TABLE"] = "; ".join(beta_rows) + "."
    v["BETA_VERDICT"] = holds_sentence(s, verdict_only=True)
    v["STATIC_CHANGE"] = (f"{max(d.get(f, {}).get('max_change_10_t_c', float('nan')) for f in ('control', 'frozen0.01')):.3f}"
                          if d else "n/a")
    v["HOLDS_300"] = holds_sentence(load(os.path.join(HERE, "holds_300tc", "summary.json")))
    pilot = load(os.path.join(ROOT, "validation", "accuracy", "hold_ramp.json")).get("rows", [])
    worst = lambda tc: max((r["max_change_10_t_c"] for r in pilot if r["ramp_t_c"] == tc), default=nan)  # noqa: E731
    v["PILOT_1000"], v["PILOT_300"] = f"{worst(1000):.3f}", f"{worst(300):.3f}"
    v["SEP_C"] = f"{d.get('healing0.01_vs_control', {}).get('separation_in_se', float('nan')):+.1f}"
    pf = d.get("healing0.01_vs_frozen0.01", {})
    v["PAIRED"], v["PAIRED_SE"] = f4(pf.get("paired_beta")), f4(pf.get("paired_beta_se"), False)
    tab5 = {}
    path5 = os.path.join(HERE, "fig5_table.md")
    if os.path.exists(path5):
        for line in open(path5):
            parts = [p.strip() for p in line.split("|")]
            if len(parts) > 7 and parts[2] == "10000":
                tab5[parts[1]] = parts[6]
    v["REL_H10000"], v["REL_C10000"] = tab5.get("healing0.01", "n/a"), tab5.get("control", "n/a")
    sd = slow.get("fig6_detail", {})
    for tag, fam in (("H", "healing0.01"), ("C", "control"), ("F", "frozen0.01")):
        pk = sd.get(fam, {}).get("peak", {})
        v[f"SLOW_BETA_{tag}"], v[f"SLOW_BETA_{tag}_SE"] = f4(pk.get("beta")), f4(pk.get("beta_se"), False)
    v["SLOW_PACKINGS"] = str(sd.get("healing0.01", {}).get("peak", {}).get("packings", 0))
    v["SLOW_SEP_C"] = f"{sd.get('healing0.01_vs_control', {}).get('separation_in_se', nan):.1f}"
    spf = sd.get("healing0.01_vs_frozen0.01", {})
    v["SLOW_PAIRED"], v["SLOW_PAIRED_SE"] = f4(spf.get("paired_beta")), f4(spf.get("paired_beta_se"), False)
    v["SLOW_PEAK0"] = "n/a"
    path5s = os.path.join(HERE, "holds_slow", "fig5_table.md")
    if os.path.exists(path5s):
        for line in open(path5s):
            parts = [p.strip() for p in line.split("|")]
            if len(parts) > 7 and parts[1] == "healing0.01" and parts[2] == "0":
                v["SLOW_PEAK0"] = parts[7]
    v["SLOW_STATIC"] = f"≤ {max(sd.get(f, {}).get('max_change_10_t_c', float('nan')) for f in ('healing0.01', 'control', 'frozen0.01')):.3f}" if sd else "n/a"
    # Steps.
    # The table analyze_fig7.py wrote (one formatting of the rows, not two).
    path7 = os.path.join(HERE, "fig7_table.md")
    srows = [line.rstrip("\n") for line in open(path7) if line.startswith("|")] if os.path.exists(path7) else []
    v["STEPS_TABLE"] = "\n".join(srows).replace(" ± nan", "")
    q = lambda k, f: t7.get(k, {}).get(f, float("nan"))  # noqa: E731
    v["FD_DIR_DOWN"], v["FD_DIR_UP"] = f3(q("fixed_density_b0.01_down", "direct"), True), f3(q("fixed_density_b0.01_up", "direct"), True)
    v["FDC_DIR_DOWN"], v["FDC_DIR_UP"] = f3(q("fixed_density_b0_down", "direct"), True), f3(q("fixed_density_b0_up", "direct"), True)
    v["FD_EV_DOWN"], v["FD_EV_UP"] = f3(q("fixed_density_b0.01_down", "evolution"), True), f3(q("fixed_density_b0.01_up", "evolution"), True)
    v["FDC_EV_DOWN"], v["FDC_EV_UP"] = f3(q("fixed_density_b0_down", "evolution"), True), f3(q("fixed_density_b0_up", "evolution"), True)
    v["FD_SL_DOWN"], v["FD_SL_UP"] = f3(q("fixed_density_b0.01_down", "slip_strain")), f3(q("fixed_density_b0.01_up", "slip_strain"))
    for tag, dirn in (("DOWN", "down"), ("UP", "up")):
        k = f"fixed_inertia_b0.01_{dirn}"
        v[f"FI_EV_{tag}"] = f"{f3(q(k, 'evolution'), True)} ± {f3(q(k, 'evolution_se'))}"
        v[f"FI_SL_{tag}"] = f"{f3(q(k, 'slip_strain'))} ± {f3(q(k, 'slip_strain_se'))}"
        v[f"FI_SLD_{tag}"] = f"{q(k, 'slip_diameters'):.1f}"
        v[f"FIC_EV_{tag}"] = f"{f3(q(f'fixed_inertia_b0_{dirn}', 'evolution'), True)} ± {f3(q(f'fixed_inertia_b0_{dirn}', 'evolution_se'))}"
        v[f"FIC_DIR_{tag}"] = f"{f3(q(f'fixed_inertia_b0_{dirn}', 'direct'), True)} ± {f3(q(f'fixed_inertia_b0_{dirn}', 'direct_se'))}"
    # The divergence of branches (the static holds).
    div_dir = ""
    div = load(os.path.join(HERE, "divergence.json"))
    dparts = []
    for fam, label in (("control", "the control"), ("healing0.01", "b = 0.01"), ("healing0.03", "b = 0.03"),
                       ("frozen0.01", "the stopped clock")):
        r = div.get("families", {}).get(fam, {})
        sh, lo = r.get("short (1-30 s)", {}), r.get("long (100-10000 s)", {})
        if sh and lo:
            dparts.append(f"{100 * sh['median']:.1f} % (holds of 1-30 s) and {100 * lo['median']:.1f} % "
                          f"(100-10⁴ s) for {label}")
    v["DIVERGENCE"] = ("; ".join(dparts) + " (medians over packings and holds; the ranges are in the table)."
                       if dparts else "n/a.")
    v["DIV_DIR"] = div_dir
    # Static/dynamic friction.
    sdy = load(os.path.join(HERE, "static_dynamic", "summary.json"))
    if sdy.get("slides", {}).get("static_dynamic_v0.1"):
        sl = sdy["slides"]
        row = lambda law, v, k: sl.get(f"{law}_v{v}", {}).get(k, float("nan"))  # noqa: E731
        hs, hc = sdy["holds"]["static_dynamic"], sdy["holds"]["control"]
        v["STATIC_DYNAMIC"] = (
            f"over 30–138 % at 0.1 / 0.001 µm/s ({sl['static_dynamic_v0.1']['packings']} packings, fixed inertia), "
            f"µf {f3(row('static_dynamic', '0.1', 'friction'))} ± {f3(row('static_dynamic', '0.1', 'friction_se'))} / "
            f"{f3(row('static_dynamic', '0.001', 'friction'))} ± {f3(row('static_dynamic', '0.001', 'friction_se'))}, "
            f"against {f3(row('control', '0.1', 'friction'))} / {f3(row('control', '0.001', 'friction'))} for µ = 0.3 "
            f"everywhere (the b = 0 control) and {f3(row('healing0.01', '0.1', 'friction'))} / "
            f"{f3(row('healing0.01', '0.001', 'friction'))} with healing; sliding "
            f"{100 * row('static_dynamic', '0.1', 'sliding_fraction'):.1f} / "
            f"{100 * row('static_dynamic', '0.001', 'sliding_fraction'):.1f} % (control "
            f"{100 * row('control', '0.1', 'sliding_fraction'):.1f} / {100 * row('control', '0.001', 'sliding_fraction'):.1f} %); "
            f"stress drops > 0.05: {row('static_dynamic', '0.1', 'drops'):.0f} / {row('static_dynamic', '0.001', 'drops'):.0f} "
            f"(control {row('control', '0.1', 'drops'):.0f} / {row('control', '0.001', 'drops'):.0f}); "
            f"dµf/d ln V {f4(sdy['dmu_dlnv']['static_dynamic'])} ± {f4(sdy['dmu_dlnv']['static_dynamic_se'], False)}. "
            f"Static holds ({hs['packings']} packings, 0–10⁴ s): β = {f4(hs['beta'])} ± {f4(hs['beta_se'], False)} per "
            f"decade against {f4(hc['beta'])} ± {f4(hc['beta_se'], False)} for the control "
            f"({sdy['beta_separation_se']:+.1f} SE)" +
            (": with no time dependence at the contacts, the reload peak grows with the hold no more than the "
             "control's" if abs(sdy["beta_separation_se"]) < 2 else
             ": the reload peak's growth with the hold differs from the control's") +
            f" (peak at hold 0: {f3(hs['peak_hold0'], True)}, control {f3(hc['peak_hold0'], True)}).")
    else:
        v["STATIC_DYNAMIC"] = "Not run yet."
    # The variant.
    vt = var.get("fig4_table", {})
    if vt:
        fr = lambda key, f="friction": vt.get(key, {}).get(f, float("nan"))  # noqa: E731
        fse = lambda key, f="friction": vt.get(key, {}).get(f + "_se", float("nan"))  # noqa: E731
        vels = ("0.1", "0.01", "0.001")
        n_var = vt.get("v0.1_b0.01", {}).get("packings", "?")
        npk = lambda key: vt.get(key, {}).get("packings", 0)  # noqa: E731
        slope, slope_se = var.get("fig4_dmu_dlnv_fixed_inertia", nan), var.get("fig4_dmu_dlnv_fixed_inertia_se", nan)
        trend = (" (velocity weakening)" if slope + 2 * slope_se < 0 else
                 " (velocity strengthening)" if slope - 2 * slope_se > 0 else " (no resolved trend)")
        parts = [("µf " + "/".join(f"{f3(fr(f'v{x}_b0.01'))} ± {f3(fse(f'v{x}_b0.01'))} ({npk(f'v{x}_b0.01')})"
                                   for x in vels) +
                  " at 0.1/0.01/0.001 µm/s (packings in brackets) against " +
                  "/".join(f3(fr(f"v{x}_b0")) for x in vels) +
                  " for the b = 0 control (30-138 %, mean ± SE over packings)"),
                 f"with b = 0.03 at 0.1 µm/s {f3(fr('v0.1_b0.03'))} ± {f3(fse('v0.1_b0.03'))}",
                 ("mean peak µf before a drop " + "/".join(f3(fr(f"v{x}_b0.01", "peak_mu_f")) for x in vels) +
                  " against " + "/".join(f3(fr(f"v{x}_b0", "peak_mu_f")) for x in vels)),
                 f"dµf/d ln V {f4(slope)} ± {f4(slope_se, False)}{trend}",
                 "sliding " + "/".join(f"{100 * fr(f'v{x}_b0.01', 'sliding_fraction'):.1f}" for x in vels) + " %"]
        rise = fr("v0.1_b0.01") - fr("v0.1_b0")
        v["VARIANT"] = (f"Slides (up to {n_var} packings, I ≈ 1e-3, fixed inertia): " + "; ".join(parts) + ". "
                        f"**With the age counted from contact formation, healing raises µf by {rise:.2f} at "
                        "0.1 µm/s** (b = 0.01), the order of the paper's rise (peak µf 0.60-0.62 in the control, "
                        "≈ 0.7 with healing), where the reset-on-slip default raises it by less than 0.01; our "
                        "levels are higher than the paper's.\n\nStatic holds (1000 t_c ramps, against the b = 0 "
                        "control of `fig5_holds_static.yaml`): " + holds_sentence(var) + nine_packings(
                            load(os.path.join(HERE, "reset_never_9", "summary.json")),
                            load(os.path.join(HERE, "reset_never_9", "holds_to_1000s", "summary.json"))))
    else:
        v["VARIANT"] = "Not finished when this was written."
    rt = s.get("runtime_s", {})
    v["RUNTIME"] = ("Case run time from the committed outputs (`runtime_s`): " +
                    ", ".join(f"{k} {rt[k] / 3600:.2f} h" for k in sorted(rt)) +
                    f"; {sum(rt.values()) / 3600:.1f} h in all. Figure 1 ran alone (two cases on two cores); the "
                    "Figure 2-7 cases ran with up to seven sharing the two cores, so their times overstate the "
                    "cost by up to about 3x. Uncontended, a 138 % slide takes about 300 s (288 s measured with two "
                    "cases on two cores), a hold 15-60 s, the fixed-mass 6 % leg an estimated 1400 s (2840 s measured "
                    "while shared): the full set is about 3.5-4 h on two cores, over the 3 h "
                    "the issue asks for (Figure 1 alone is 77 min). run.sh also runs what session 7 added, about "
                    "2 h more on two cores (measured per case, core hours): the static holds (120 cases, 1.0 h), "
                    "reset: never on three packings (12 slides, 90 holds: 2.0 h with contention), packings 4-6 "
                    "(6 slides of ~250 s, 36 holds: 0.6 h) and static/dynamic friction (~0.5 h, not run yet).")
    text = TEMPLATE.format(**v)
    doc = open(DOC).read()
    a, b = doc.index(BEGIN), doc.index(END)
    open(DOC, "w").write(doc[:a + len(BEGIN)] + "\n" + text + doc[b:])
    print("wrote", DOC)


if __name__ == "__main__":
    main()
