#!/usr/bin/python3
"""Writes the Figures 2-7 part of docs/reproduction.md from the committed
results in validation/morgan2002/: summary.json (the paper's healing rule;
analyze_fig3/5/7.py), holds_to_1000s/, divergence.json, static_dynamic/,
reset_sliding/ (the other rule) and cost.json. Every number in that part of
the report comes from here; rerun it after the analyses.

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
150 %, at a fixed inertial number; steady state 30–150 %; the paper's
healing rule, the age counted from contact formation;
[fig3_table.md](../validation/morgan2002/fig3_table.md),
[fig2_particles.png](../validation/morgan2002/fig2_particles.png),
[fig3_friction.png](../validation/morgan2002/fig3_friction.png),
[fig4_means.png](../validation/morgan2002/fig4_means.png)):

{FIG4_TABLE}

(Mean contact age: since the contact formed with healing; since its last
slip for the b = 0 controls, which were run with `reset: sliding`: at b = 0
the rule changes nothing but that column.)

- **Healing raises µf by about the paper's amount.** With b = 0.01 µf is
  {MU_H_FAST} at 0.1 µm/s against {MU_C_FAST} for the control, +{RISE_FAST}
  ({RISE_SE} SE of the difference); the mean peak before a stress drop at
  0.001 µm/s is {PK_H} ± {PK_H_SE} against {PK_C} ± {PK_C_SE}
  (`fig3_peak_mu_f_*`; the paper: ≈ 0.7 against 0.60–0.62). Our
  healed levels are higher than the paper's, and more so at lower
  velocity. With b = 0.03 µf reaches {MU_H03}.
- **Velocity weakening, not strengthening, at a fixed inertial number.**
  dµf/d ln V = {FI_H} with healing and {FI_C} for the control (± SE over
  packings, `fig4_dmu_dlnv_fixed_inertia`, `fig4_dmu_dlnv_control`). The
  contact ages grow a hundredfold from 0.1 to 0.001 µm/s (mean age
  {AGE_FAST} s to {AGE_SLOW} s) and, with no reset on slip, so does the
  friction of every contact (mean contact µ {MU_FAST} to {MU_SLOW}): the
  slower layer is the stronger one. The paper's velocity strengthening is
  not reproduced by healing; the only strengthening we find is the
  inertial one of a layer at a fixed mass (below).
- **What does follow the velocity as in the paper:** the sliding
  fraction, {SL_SLOW} → {SL_MID} → {SL_FAST} % from 0.001 to 0.1 µm/s
  with healing (control {SLC_SLOW} → {SLC_MID} → {SLC_FAST} %), the paper's
  Fig. 4c trend; the dilatancy over 30–150 % is {VOL_SLOW} → {VOL_FAST} %
  (control {VOL_C} %).
- **Stick-slip.** Stress drops larger than 0.05 in µf over 30–150 %: with
  healing {DR_FAST}, {DR_MID} and {DR_SLOW} at 0.1, 0.01 and 0.001 µm/s;
  the control {DRC_MIN}–{DRC_MAX} at every velocity ({DR_SLOW} ±
  {DR_SLOW_SE} against {DRC_SLOW} ± {DRC_SLOW_SE} at 0.001 µm/s,
  `fig3_stick_slip_events_slowest`). Healing adds drops, but they are not
  the paper's regular cycles: the loading strain before a drop is
  {LD_SLOW} of the drop's own strain at 0.001 µm/s and {LD_FAST} at
  0.1 µm/s (a stick-slip cycle would load slowly and drop suddenly, ≫ 1).
- **Localization.** Every run, control included, shears mostly in the top
  third of the layer (Fig. 2; the localization index {LOC_C} for the
  control and {LOC_H} with healing at 0.001 µm/s, 1 = all shear in one
  tenth of the layer). Healing localizes slightly more; the paper's
  distributed control is not reproduced. Whether the absolute frame of the
  local damping, which drags the grains the wall carries
  ([damping_frame.md](../validation/morgan2002/damping_frame.md)), causes
  it is not tested here.

**At a fixed grain mass.** The Figure 7 step down keeps the 0.1 µm/s
density while the wall goes to 0.001 µm/s, so the inertial number falls to
1e-5 ({FD_N} packings, 6 % strain each). Over the last 4 % of that leg, µf
is {FD_MU_H} with healing and {FD_MU_C} without (mean ± SE over
packings), the sliding fraction {FD_SL_H} % and {FD_SL_C} %. From the two
fixed-mass steps dµf/d ln V = {FD_DMU_H} with healing and {FD_DMU_C}
without (`fig4_dmu_dlnv_healing`, `fig4_dmu_dlnv_fixed_density_control`);
{FD_DMU_NINE}.
The accuracy study's density family (no healing, one packing,
[accuracy.md](accuracy.md) §3) gives the inertial part of a fixed-mass
series: µf rises from 0.566 at I = 3e-5 to 0.593 at 1e-3 and 0.624 at
1e-2, about +0.008 per e-fold of I, hence of V. **The paper's velocity
strengthening is not reproduced with healing** at either a fixed
inertial number or a fixed mass.

## Figures 5–6: slide-hold-slide

**Paper.** Holds of increasing duration at 138 % strain and 0.1 µm/s:
relaxation during the hold and the peak on reloading both grow with log
hold time; sliding contacts mirror friction; dilation is suppressed after
holds; branched runs decorrelate within ~5 % strain.

**Ours** ([fig5_table.md](../validation/morgan2002/fig5_table.md),
[fig5_holds.png](../validation/morgan2002/fig5_holds.png),
[fig6_healing.png](../validation/morgan2002/fig6_healing.png);
`variant_reset_never_holds.yaml`, `more_packings_holds.yaml`, the
control from `fig5_holds_static.yaml`): from the 138 % states of the
0.1 µm/s slides, the wall ramps to rest over 2755 s (1000 t_c, the ramp
that passes the static test on all three packings,
[accuracy.md](accuracy.md) §4.2), holds 0–10⁴ s, ramps back up over
2755 s and slides 5 %. Families: healing b = 0.01 and 0.03 (each from its
own slide) and the b = 0 control on nine packings (six holds, 0–10⁴ s),
and on packings 1–3 also the b = 0.01 state with its healing clock stopped
at the branch (the paired control: identical up to the branch, so the
difference is what aging during the hold adds) and ten holds
([holds_ten/fig5_table.md](../validation/morgan2002/holds_ten/fig5_table.md)).
The peak is the highest µf within the first 1.6 % of the reload (the ramp
up covers 1.5 %) minus µf at the stop.

- **Static holds**: the b = 0 pilot of this ramp
  ([accuracy.md](accuracy.md) §4.2, sampled every 2 steps) changes µf by
  at most {PILOT_1000} in the first 10 t_c after the stop on packings 1–3
  (the issue's test: ≤ 0.02). The control holds themselves,
  sampled every 50 steps, {STATIC_HOLDS}. Over 10⁴ s µf then relaxes by
  {REL_H10000} with b = 0.01 and by {REL_C10000} in the control (mean ± SE
  over packings).
- **β, the peak on reloading per decade of hold time** (holds ≥ 1 s, per
  packing, then mean ± SE over packings): {BETA_TABLE}
  {BETA_VERDICT}
- **But the growth is in the longest hold.** {SHORT_HOLDS}
- **Branched runs decorrelate within a few per cent strain**, as in the
  paper (~5 %). Against the zero hold of the same packing and family, the
  RMS difference of µf (0.25 % windows) reaches half of that between
  different packings after {DIVERGENCE}
  ([divergence_table.md](../validation/morgan2002/divergence_table.md),
  [divergence.png](../validation/morgan2002/divergence.png),
  `analyze_divergence.py`).

## Figure 7: velocity steps

**Paper.** ×100 steps between 0.1 and 0.001 µm/s branched from one state:
a direct increase on the step up, decaying to a higher mean value over
~6 % strain; a drop on the step down, climbing to a lower mean over 7–8 %.
Sliding contacts mirror friction.

**Ours** ([fig7_table.md](../validation/morgan2002/fig7_table.md),
[fig7_steps.png](../validation/morgan2002/fig7_steps.png),
[fig7_transients.png](../validation/morgan2002/fig7_transients.png);
`variant_reset_never_steps_*.yaml`, the control legs from `fig7_*.yaml`):
from the 138 % states of {FD_N} packings (nine with `--extended`, below), a step down then, from its end, a step back up, with healing and
without; the paired controls: the continuation at 0.1 µm/s (for the step
down) and the slow leg continued 1 % (`*_steps_stay.yaml`, for the step up).

{STEPS_TABLE}

- **Paired direct effects.** The unpaired direct effect (the extreme of µf
  within 0.5 % strain of the step, minus the mean before) is biased by the
  fluctuations of µf: the fixed-inertia steps without healing change
  nothing (the clock factor does nothing at b = 0) and still give
  {FIC_DIR_DOWN} (down) and {FIC_DIR_UP} (up). Against the branch from the
  same state that did not step, the same no-op steps give {FICP_DOWN} and
  {FICP_UP}: the pairing removes that floor.
- **Fixed mass** ({FD_N} packings, 6 % per leg): paired direct effects
  {FDP_DOWN} on the step down and {FDP_UP} on the step up with healing,
  {FDCP_DOWN} and {FDCP_UP} without: the paper's signs, mostly present
  without healing (the inertial ρ c dV of a density-scaled layer,
  accuracy.md §4.1); healing adds {FDP_ADD_DOWN} and {FDP_ADD_UP}. The
  evolution with healing is {FD_EV_DOWN} after the step down and
  {FD_EV_UP} after the step up; without healing {FDC_EV_DOWN} and
  {FDC_EV_UP}. The transients ([fig7_transients.png](../validation/morgan2002/fig7_transients.png);
  nine packings: [steps_nine/fig7_transients.png](../validation/morgan2002/steps_nine/fig7_transients.png))
  are not one exponential: after the step down µf recovers about linearly in
  log strain from ~3e-5 to ~1e-2; after the step up, with healing, it stays
  high for ~1 % strain and then falls within a few tenths of a per cent
  (the contacts formed at the slow rate being replaced). Slip length, the strain at which the packings' mean transient
  is back to 1/e of its extreme (jackknife error): {FD_SLE_DOWN} (down) and
  {FD_SLE_UP} (up) with healing, {FDC_SLE_DOWN} and {FDC_SLE_UP} without
  ("not determined": no transient stands out of the packings' scatter with
  each packing left out in turn); the paper's transients take ~6 % (up) and
  7–8 % (down).
- **Fixed inertia** ({FI_N} packings: the healing clock ×100 at 0.1 µm/s,
  then ×1, 10 % per leg): with healing the paired direct effects are
  {FIP_DOWN} and {FIP_UP}, the evolution {FI_EV_DOWN} (down) and {FI_EV_UP}
  (up), against {FIC_EV_DOWN} and {FIC_EV_UP} for the no-op steps; slip
  lengths {FI_SLE_DOWN} and {FI_SLE_UP}.
- {STEPS_VERDICT}

{STEPS_NINE}

## Static/dynamic friction

**Paper.** Option 1: a static friction that drops at once to a dynamic
one on slip and recovers at once when slip stops; "rapid strength loss
during dynamic slip, and instantaneous strength recovery", with no
strength evolution.

**Ours** (`scenes/morgan2002/shear_static_dynamic.yaml`: µs = 0.4, about
what a b = 0.01 contact reaches after 10⁴ s, and µd = 0.3, the healing
law's µ0; `variant_static_dynamic_*.yaml`, `analyze_static_dynamic.py`,
[static_dynamic/table.md](../validation/morgan2002/static_dynamic/table.md),
[static_dynamic/friction.png](../validation/morgan2002/static_dynamic/friction.png);
"with healing" there is b = 0.01 with the paper's rule):
{STATIC_DYNAMIC}

## The other healing rule: the age reset by slip

`contact_healing.reset: sliding` (the engine's default) restarts a
contact's age whenever it slips, so only contacts that stay stuck heal.
The same experiments with it (`fig3_slide.yaml`, `fig3_continue.yaml`,
`fig5_holds_static.yaml`, `fig7_*.yaml`;
[reset_sliding/fig3_table.md](../validation/morgan2002/reset_sliding/fig3_table.md),
[reset_sliding/fig5_table.md](../validation/morgan2002/reset_sliding/fig5_table.md),
[reset_sliding/fig7_table.md](../validation/morgan2002/reset_sliding/fig7_table.md)):
{SLIDING}

## Run time and the summary

{RUNTIME}

`validation/morgan2002/summary.json` has every key the issue asks for,
from the paper's rule (`healing_rule`); `reset_sliding/summary.json` has
the same keys for the other rule. The quick set (`run.sh --quick`, CI)
runs all of these experiments on a 450-disk layer in about 5 minutes and
checks that the fixed-inertia control has no rate dependence, that contact
ages scale with 1/V, and that holds keep (or, with the clock stopped,
freeze) the contact ages.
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


def holds_verdict(summary):
    """The hold test's verdict: healing β against the control (and against
    the stopped clock), whether it clears the issue's 3 SE, and whether the
    contacts healed."""
    d = summary.get("fig6_detail", {})
    if not d:
        return "not run yet."
    seps = {f: d.get(f"{f}_vs_control", {}).get("separation_in_se", float("nan")) for f in ("healing0.01", "healing0.03")}
    pf = d.get("healing0.01_vs_frozen0.01", {})
    passed = [f for f, v in seps.items() if np.isfinite(v) and v >= 3]
    gain = d.get("healing0.01", {}).get("mu_gain_longest_hold", float("nan"))
    text = (f"Healing against the control: {seps['healing0.01']:+.1f} SE (b = 0.01), "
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
                     " β is even below the control's by 3 SE or more.")
    if np.isfinite(gain):
        text += (f" The contacts heal: over the longest hold the mean contact friction rises by {gain:+.3f} with "
                 "b = 0.01" + (", but the layer's reload peak does not follow." if not passed else "."))
    return text


def short_holds(summary):
    """β over the holds up to 1000 s (holds_to_1000s/summary.json): where
    the growth is."""
    d = (summary or {}).get("fig6_detail", {})
    c = d.get("control", {}).get("peak", {})
    parts = []
    for fam, b in (("healing0.01", "0.01"), ("healing0.03", "0.03")):
        h = d.get(fam, {}).get("peak", {})
        if h.get("packings"):
            sep = d.get(f"{fam}_vs_control", {}).get("separation_in_se", float("nan"))
            parts.append(f"{f4(h['beta'])} ± {f4(h['beta_se'], False)} with b = {b} ({sep:+.1f} SE)")
    if not parts or not c.get("packings"):
        return "Not analysed yet."
    return ("Over the holds 1–1000 s alone β = " + " and ".join(parts) + f", the control {f4(c['beta'])} ± "
            f"{f4(c['beta_se'], False)} ([holds_to_1000s/fig5_table.md]"
            "(../validation/morgan2002/holds_to_1000s/fig5_table.md)). With the age counted from formation a "
            "contact is already of the order of 10⁴ s old at the stop (the mean age at 0.1 µm/s in the table "
            "above, plus the 2755 s ramp), so a hold t_h adds b ln(1 + t_h/age) to its µ: nothing measurable "
            "until t_h approaches that age. The paper's log-linear growth from holds of 1 s is not reproduced; "
            "ours is the onset of the same law at long holds.")


def fig4_rows(t):
    rows = ["| V (µm/s) | b | µf | sliding (%) | Δ volume 30-150 % (%) | mean contact age (s) | mean contact µ | "
            "drops > 0.05 | mean peak µf |", "|---|---|---|---|---|---|---|---|---|"]
    keys = [(vel, b) for vel in ("0.1", "0.01", "0.001") for b in ("0.01", "0")] + [("0.1", "0.03")]
    for vel, b in keys:
        r = t.get(f"v{vel}_b{b}")
        if r:
            rows.append(f"| {vel} | {b} | {r['friction']:.3f} ± {r['friction_se']:.3f} | "
                        f"{100 * r['sliding_fraction']:.1f} ± {100 * r['sliding_fraction_se']:.1f} | "
                        f"{100 * r['volume_strain_change']:.2f} ± {100 * r['volume_strain_change_se']:.2f} | "
                        f"{r['mean_age']:.3g} | {r['mean_mu']:.3f} | {r['drops']:.0f} ± {r['drops_se']:.0f} | "
                        f"{r['peak_mu_f']:.3f} |")
    return "\n".join(rows)


def sliding_rule(r, nan=float("nan")):
    """The age-reset-by-slip rule's results in one paragraph."""
    t = r.get("fig4_table", {})
    if not t:
        return "Not analysed yet."
    g = lambda key, field="friction": t.get(key, {}).get(field, nan)  # noqa: E731
    d = r.get("fig6_detail", {})
    betas = []
    for fam, label in (("healing0.01", "b = 0.01"), ("healing0.03", "b = 0.03"), ("control", "control"),
                       ("frozen0.01", "clock stopped")):
        pk = d.get(fam, {}).get("peak", {})
        if pk.get("packings"):
            betas.append(f"{label} {f4(pk.get('beta'))} ± {f4(pk.get('beta_se'), False)}")
    t7 = r.get("fig7_table", {})
    q = lambda k, f: t7.get(k, {}).get(f, nan)  # noqa: E731
    return (f"µf with b = 0.01 {f3(g('v0.1_b0.01'))}/{f3(g('v0.01_b0.01'))}/{f3(g('v0.001_b0.01'))} at 0.1/0.01/0.001 "
            f"µm/s against {f3(g('v0.1_b0'))}/{f3(g('v0.01_b0'))}/{f3(g('v0.001_b0'))} for the control (three packings, "
            f"30–150 %): healing raises µf by less than 0.01, where the paper's rule raises it by 0.1. The mean peak "
            f"before a drop at 0.001 µm/s {f3(r.get('fig3_peak_mu_f_healing'))} ± "
            f"{f3(r.get('fig3_peak_mu_f_healing_se'))} against {f3(r.get('fig3_peak_mu_f_control'))}. dµf/d ln V at a "
            f"fixed inertial number {f4(r.get('fig4_dmu_dlnv_fixed_inertia'))} ± "
            f"{f4(r.get('fig4_dmu_dlnv_fixed_inertia_se'), False)} (control {f4(r.get('fig4_dmu_dlnv_control'))} ± "
            f"{f4(r.get('fig4_dmu_dlnv_control_se'), False)}), at a fixed mass {f4(r.get('fig4_dmu_dlnv_healing'))} ± "
            f"{f4(r.get('fig4_dmu_dlnv_healing_se'), False)}: no rate dependence. The contacts age a hundredfold "
            f"from 0.1 to 0.001 µm/s (mean age {g('v0.1_b0.01', 'mean_age'):.3g} to {g('v0.001_b0.01', 'mean_age'):.3g} s), "
            "but those that limit the layer's strength are the sliding ones, whose age slip keeps resetting. Static "
            f"holds (three packings, ten holds): β = {'; '.join(betas)} per decade: "
            "**no hold healing** (the contacts heal during a hold, but the reload peak does not follow). Fixed-mass "
            f"steps: direct {f3(q('fixed_density_b0.01_down', 'direct'), True)} (down) and "
            f"{f3(q('fixed_density_b0.01_up', 'direct'), True)} (up), evolution "
            f"{f3(q('fixed_density_b0.01_down', 'evolution'), True)} ± {f3(q('fixed_density_b0.01_down', 'evolution_se'))} "
            f"and {f3(q('fixed_density_b0.01_up', 'evolution'), True)} ± {f3(q('fixed_density_b0.01_up', 'evolution_se'))}: "
            "within their scatter. At a fixed mass (I ≈ 1e-5) this rule does lock the contacts (the sliding fraction "
            f"falls to {100 * q('fixed_density_b0.01_down', 'sliding_late'):.1f} % against "
            f"{100 * q('fixed_density_b0_down', 'sliding_late'):.1f} % without healing), but µf rises only within its "
            "scatter over the 6 % legs. So with the age reset by slip, none of the paper's healing effects "
            "(higher friction, hold healing, rate dependence) appears at the layer scale.")


def static_dynamic_text(sdy):
    """Static/dynamic friction (analyze_static_dynamic.py) in one paragraph."""
    if sdy.get("slides", {}).get("static_dynamic_v0.1"):
        sl = sdy["slides"]
        row = lambda law, v, k: sl.get(f"{law}_v{v}", {}).get(k, float("nan"))  # noqa: E731
        hs, hc = sdy["holds"]["static_dynamic"], sdy["holds"]["control"]
        return (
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
        return "Not run yet."


def steps_verdict(q, n=3):
    """What the steps show: effects beyond their errors and the noise floor
    (q: the nine packings' table when --extended has run, else the three's)."""
    def z(key, field):
        x, se = q(key, field), q(key, field + "_se")
        return x / se if np.isfinite(x) and np.isfinite(se) and se > 0 else float("nan")
    zd, zu = z("fixed_density_b0.01_down", "evolution"), z("fixed_density_b0.01_up", "evolution")
    down, up = q("fixed_density_b0.01_down", "evolution"), q("fixed_density_b0.01_up", "evolution")
    resolved = [d for d, zz in (("down", zd), ("up", zu)) if abs(zz) >= 2]
    text = (f"With healing at a fixed mass ({n} packings) the evolution is " +
            ("resolved (≥ 2 SE) on the step " + " and ".join(resolved) if resolved else
             f"not resolved on either step ({zd:+.1f} and {zu:+.1f} SE)") + "; ")
    if down > 0 > up:
        text += ("its signs are those of velocity weakening (higher after the step down, lower after the step "
                 "up), the opposite of the paper's steady-state response, as the fixed-mass slope above. ")
    elif up > 0 > down:
        text += "its signs follow the velocity, as the paper's do. "
    else:
        text += "its signs do not form a steady-state trend. "
    sl = [(d, q(f"fixed_density_b0.01_{d}", "slip_strain_ensemble"), q(f"fixed_density_b0.01_{d}", "slip_strain_ensemble_se"))
          for d in ("down", "up")]
    det = [f"{x:.4f} ± {se:.4f} strain on the step {d}" for d, x, se in sl if np.isfinite(x) and np.isfinite(se)]
    und = [d for d, x, se in sl if not (np.isfinite(x) and np.isfinite(se))]
    slip_text = ("The slip length with healing is " + " and ".join(det) if det else "")
    paper = {"down": 0.075, "up": 0.06}  # the paper's transients: 7-8 % down, ~6 % up
    ratios = [f"{paper[d] / x:.0f}× ({d})" for d, x, se in sl if np.isfinite(x) and np.isfinite(se)]
    if ratios:
        slip_text += ", shorter than the paper's ~6 % (up) and 7–8 % (down) by " + " and ".join(ratios)
    if und:
        slip_text += ("; " if det else "The slip length with healing is ") + "not determined on the step " + " and ".join(und)
    return text + ("The direct effects have the paper's signs but appear without healing too (inertia), so **the "
                   "paper's rate-and-state-like response (a direct increase decaying to a higher level on the step "
                   "up) is not reproduced**. " + slip_text + ".")


def steps_nine(r):
    """Figure 7 on nine packings (run.sh --extended: packings 4-9 added by
    more_packings_steps_*.yaml), from steps_nine/summary.json."""
    t = r.get("fig7_table", {})
    if not t:
        return ("**Nine packings** (`run.sh --extended`, steps_nine/): not run yet.")
    q = lambda k, f: t.get(k, {}).get(f, float("nan"))  # noqa: E731
    qs = lambda k, f, sign=True: f"{f3(q(k, f), sign)} ± {f3(q(k, f + '_se'))}"  # noqa: E731

    def slip(k):
        x, se = q(k, "slip_strain_ensemble"), q(k, "slip_strain_ensemble_se")
        if not (np.isfinite(x) and np.isfinite(se)):
            return "not determined"
        return f"{x:.4f} ± {se:.4f} strain ({q(k, 'slip_diameters_ensemble'):.2f} ± {q(k, 'slip_diameters_ensemble_se'):.2f} grain diameters)"

    def z(k, f):
        x, se = q(k, f), q(k, f + "_se")
        return f"{x / se:+.1f} SE" if np.isfinite(x) and np.isfinite(se) and se > 0 else "n/a"
    h, c = "fixed_density_b0.01", "fixed_density_b0"
    n = t.get(f"{h}_down", {}).get("branches", 0)
    add = {d: (q(f"{h}_{d}", "direct_paired") - q(f"{c}_{d}", "direct_paired"),
               float(np.hypot(q(f"{h}_{d}", "direct_paired_se"), q(f"{c}_{d}", "direct_paired_se")))) for d in ("down", "up")}
    dmu, dmu_se = r.get("fig4_dmu_dlnv_healing"), r.get("fig4_dmu_dlnv_healing_se")
    dmc, dmc_se = r.get("fig4_dmu_dlnv_fixed_density_control"), r.get("fig4_dmu_dlnv_fixed_density_control_se")
    return (f"**Nine packings** (`run.sh --extended`: packings 4–9 from `more_packings_steps_*.yaml` with 1–3; "
            f"[steps_nine/fig7_table.md](../validation/morgan2002/steps_nine/fig7_table.md), "
            f"[steps_nine/fig7_transients.png](../validation/morgan2002/steps_nine/fig7_transients.png), "
            f"[steps_nine/fig7_steps.png](../validation/morgan2002/steps_nine/fig7_steps.png)), {n} branches per step "
            f"at a fixed mass: paired direct effects {qs(h + '_down', 'direct_paired')} (down) and "
            f"{qs(h + '_up', 'direct_paired')} (up) with healing, {qs(c + '_down', 'direct_paired')} and "
            f"{qs(c + '_up', 'direct_paired')} without (healing adds {f3(add['down'][0], True)} ± {f3(add['down'][1])} "
            f"and {f3(add['up'][0], True)} ± {f3(add['up'][1])}); evolution {qs(h + '_down', 'evolution')} "
            f"({z(h + '_down', 'evolution')}) after the step down and {qs(h + '_up', 'evolution')} "
            f"({z(h + '_up', 'evolution')}) after the step up with healing, {qs(c + '_down', 'evolution')} and "
            f"{qs(c + '_up', 'evolution')} without; dµf/d ln V at a fixed mass from the evolution "
            f"{f4(dmu)} ± {f4(dmu_se, False)} with healing, {f4(dmc)} ± {f4(dmc_se, False)} without. Slip lengths with "
            f"healing: {slip(h + '_down')} (down) and {slip(h + '_up')} (up); without: {slip(c + '_down')} and "
            f"{slip(c + '_up')}. After `--extended`, summary.json's `fig7_*` keys and the fixed-mass "
            f"`fig4_dmu_dlnv_healing`, `fig4_dmu_dlnv_fixed_density_control` are these nine packings' "
            f"(`fig7_packings`; merge_fig7_nine.py), the full set's three under `fig7_three_packings`.")


def static_holds(by_packing):
    """The static test on every packing's control holds (µf within 0.02 of
    the stop over the first 10 t_c)."""
    if not by_packing:
        return "were not measured"
    over = {k: x for k, x in by_packing.items() if x > 0.02}
    worst = max(by_packing.values())
    if not over:
        return f"change µf by at most {worst:.3f} in the first 10 t_c on all {len(by_packing)} packings"
    rest = max(x for k, x in by_packing.items() if k not in over) if len(over) < len(by_packing) else float("nan")
    return (f"change µf by at most {rest:.3f} in the first 10 t_c on {len(by_packing) - len(over)} of the "
            f"{len(by_packing)} packings, but by " + ", ".join(f"{x:.3f} on packing {k}" for k, x in sorted(over.items())) +
            ": above the 0.02 of the test there, so those holds are not quite static")


def runtime_text(s):
    rt = s.get("runtime_s", {})
    cost = load(os.path.join(HERE, "cost.json"))
    text = ""
    if cost.get("full_set_hours_two_cores"):
        r = cost["rates_steps_per_s"]
        text = (f"**The full set takes about {cost['full_set_hours_two_cores']:.2f} h on this two-core machine** "
                f"({cost['full_set_core_hours']:.2f} core-hours; `--extended` adds "
                f"{cost['extended_extra_hours_two_cores']:.2f} h), estimated by `cost.py` from the steps every "
                "committed case took (a rerun takes the same steps: same inputs, same bits) and the rates of one "
                f"uncontended case of each kind, measured at commit {cost.get('measured_at_commit', '?')}: "
                + ", ".join(f"{k} {r[k]:.0f} steps/s" for k in ("base", "control", "healing", "static_dynamic")) +
                f", two cases at once {r.get('pair_slowdown', 1):.2f}× the time of one "
                "([cost.json](../validation/morgan2002/cost.json)). Not an end-to-end timed run: the cases were "
                "run over several sessions, most of them sharing the cores with other work. ")
        for sweep, r in sorted(cost.get("reruns", {}).items()):
            text += (f"Checked on `{sweep}.yaml` run again from scratch (`check_rerun.py`): {r['identical']} of "
                     f"{r['cases']} cases identical to the committed outputs bit for bit, in {r['wall_s'] / 60:.0f} "
                     f"min against {r['predicted_wall_s'] / 60:.0f} min estimated "
                     f"({r['measured_over_predicted']:.2f}×). ")
    if rt:
        text += ("The cases' own wall times (`runtime_s`, summed, inflated by that sharing): " +
                 ", ".join(f"{k} {rt[k] / 3600:.2f} h" for k in sorted(rt)) + ".")
    return text or "No run times recorded."


def main():
    s = load(os.path.join(HERE, "summary.json"))
    nan = float("nan")
    t = s.get("fig4_table", {})
    g = lambda key, field="friction": t.get(key, {}).get(field, nan)  # noqa: E731
    gse = lambda key, field="friction": t.get(key, {}).get(field + "_se", nan)  # noqa: E731
    v = {"FIG4_TABLE": fig4_rows(t)}
    v["MU_H_FAST"] = f"{f3(g('v0.1_b0.01'))} ± {f3(gse('v0.1_b0.01'))}"
    v["MU_C_FAST"] = f"{f3(g('v0.1_b0'))} ± {f3(gse('v0.1_b0'))}"
    rise, rise_se = g("v0.1_b0.01") - g("v0.1_b0"), float(np.hypot(gse("v0.1_b0.01"), gse("v0.1_b0")))
    v["RISE_FAST"], v["RISE_SE"] = f"{rise:.3f}", f"{rise / rise_se:.0f}"
    v["MU_H03"] = f"{f3(g('v0.1_b0.03'))} ± {f3(gse('v0.1_b0.03'))}"
    v["FI_H"] = f"{f4(s.get('fig4_dmu_dlnv_fixed_inertia'))} ± {f4(s.get('fig4_dmu_dlnv_fixed_inertia_se'), False)}"
    v["FI_C"] = f"{f4(s.get('fig4_dmu_dlnv_control'))} ± {f4(s.get('fig4_dmu_dlnv_control_se'), False)}"
    v["AGE_FAST"], v["AGE_SLOW"] = f"{g('v0.1_b0.01', 'mean_age'):.3g}", f"{g('v0.001_b0.01', 'mean_age'):.3g}"
    v["MU_FAST"], v["MU_SLOW"] = f3(g("v0.1_b0.01", "mean_mu")), f3(g("v0.001_b0.01", "mean_mu"))
    for tag, vel in (("SLOW", "0.001"), ("MID", "0.01"), ("FAST", "0.1")):
        v[f"SL_{tag}"] = f"{100 * g(f'v{vel}_b0.01', 'sliding_fraction'):.1f}"
        v[f"DR_{tag}"] = f"{g(f'v{vel}_b0.01', 'drops'):.0f}"
        v[f"SLC_{tag}"] = f"{100 * g(f'v{vel}_b0', 'sliding_fraction'):.1f}"
    v["VOL_SLOW"], v["VOL_FAST"] = (f"{100 * g('v0.001_b0.01', 'volume_strain_change'):.2f}",
                                    f"{100 * g('v0.1_b0.01', 'volume_strain_change'):.2f}")
    v["VOL_C"] = "/".join(f"{100 * g(f'v{x}_b0', 'volume_strain_change'):.2f}" for x in ("0.001", "0.01", "0.1"))
    dc = [g(f"v{x}_b0", "drops") for x in ("0.1", "0.01", "0.001")]
    v["DRC_MIN"], v["DRC_MAX"], v["DRC_SLOW"] = f"{min(dc):.0f}", f"{max(dc):.0f}", f"{g('v0.001_b0', 'drops'):.0f}"
    v["DR_SLOW_SE"], v["DRC_SLOW_SE"] = f"{g('v0.001_b0.01', 'drops_se'):.0f}", f"{g('v0.001_b0', 'drops_se'):.0f}"
    v["LD_SLOW"], v["LD_FAST"] = f"{g('v0.001_b0.01', 'load_to_drop_ratio'):.2f}", f"{g('v0.1_b0.01', 'load_to_drop_ratio'):.2f}"
    v["PK_H"], v["PK_H_SE"] = f3(s.get("fig3_peak_mu_f_healing")), f3(s.get("fig3_peak_mu_f_healing_se"))
    v["PK_C"], v["PK_C_SE"] = f3(s.get("fig3_peak_mu_f_control")), f3(s.get("fig3_peak_mu_f_control_se"))
    v["LOC_C"], v["LOC_H"] = f"{g('v0.001_b0', 'localization'):.2f}", f"{g('v0.001_b0.01', 'localization'):.2f}"
    # The fixed-mass legs (Figure 7's steps down), the full set's three
    # packings (after --extended, summary.json's fig7 keys are the nine's and
    # the three's are under fig7_three_packings).
    s3 = s.get("fig7_three_packings") or s
    t7 = s3.get("fig7_table", {})
    q = lambda k, f: t7.get(k, {}).get(f, nan)  # noqa: E731
    qs = lambda k, f, sign=True: f"{f3(q(k, f), sign)} ± {f3(q(k, f + '_se'))}"  # noqa: E731
    fdh, fdc = "fixed_density_b0.01_down", "fixed_density_b0_down"
    v["FD_N"] = str(t7.get(fdh, {}).get("branches", 0))
    v["FD_SL_H"] = f"{100 * q(fdh, 'sliding_late'):.1f} ± {100 * q(fdh, 'sliding_late_se'):.1f}"
    v["FD_SL_C"] = f"{100 * q(fdc, 'sliding_late'):.1f} ± {100 * q(fdc, 'sliding_late_se'):.1f}"
    v["FD_MU_H"], v["FD_MU_C"] = qs(fdh, "mu_late", False), qs(fdc, "mu_late", False)
    v["FD_DMU_H"] = f"{f4(s3.get('fig4_dmu_dlnv_healing'))} ± {f4(s3.get('fig4_dmu_dlnv_healing_se'), False)}"
    v["FD_DMU_C"] = (f"{f4(s3.get('fig4_dmu_dlnv_fixed_density_control'))} ± "
                     f"{f4(s3.get('fig4_dmu_dlnv_fixed_density_control_se'), False)}")
    # Holds.
    d = s.get("fig6_detail", {})
    beta_rows = []
    for fam, label in (("healing0.01", "healing b 0.01"), ("healing0.03", "healing b 0.03"), ("control", "control b 0"),
                       ("frozen0.01", "b 0.01, clock stopped at the branch")):
        r = d.get(fam, {}).get("peak", {})
        rr = d.get(fam, {}).get("relax", {})
        if r.get("packings"):
            beta_rows.append(f"{label} {f4(r.get('beta'))} ± {f4(r.get('beta_se'), False)} ({r.get('packings')} packings; "
                             f"relaxation {f4(rr.get('beta'))} ± {f4(rr.get('beta_se'), False)})")
    v["BETA_TABLE"] = "; ".join(beta_rows) + "."
    v["BETA_VERDICT"] = holds_verdict(s)
    v["STATIC_HOLDS"] = static_holds(d.get("control", {}).get("max_change_10_t_c_by_packing", {}))
    pilot = load(os.path.join(ROOT, "validation", "accuracy", "hold_ramp.json")).get("rows", [])
    worst = lambda tc: max((r["max_change_10_t_c"] for r in pilot if r["ramp_t_c"] == tc), default=nan)  # noqa: E731
    v["PILOT_1000"] = f"{worst(1000):.3f}"
    tab5 = {}
    path5 = os.path.join(HERE, "fig5_table.md")
    if os.path.exists(path5):
        for line in open(path5):
            parts = [p.strip() for p in line.split("|")]
            if len(parts) > 7 and parts[2] == "10000":
                tab5[parts[1]] = parts[6]
    v["REL_H10000"], v["REL_C10000"] = tab5.get("healing0.01", "n/a"), tab5.get("control", "n/a")
    v["SHORT_HOLDS"] = short_holds(load(os.path.join(HERE, "holds_to_1000s", "summary.json")))
    # Steps.
    path7 = os.path.join(HERE, "fig7_table.md")
    srows = [line.rstrip("\n") for line in open(path7) if line.startswith("|")] if os.path.exists(path7) else []
    v["STEPS_TABLE"] = "\n".join(srows).replace(" ± nan", "")
    def slip(k):
        x, se = q(k, "slip_strain_ensemble"), q(k, "slip_strain_ensemble_se")
        if not np.isfinite(x):
            return "not determined"
        d, dse = q(k, "slip_diameters_ensemble"), q(k, "slip_diameters_ensemble_se")
        return (f"{x:.4f} ± {se:.4f} strain ({d:.2f} ± {dse:.2f} grain diameters)" if np.isfinite(se)
                else f"{x:.4f} strain ({d:.2f} grain diameters, one packing)")
    for tag, dirn in (("DOWN", "down"), ("UP", "up")):
        h, c = f"fixed_density_b0.01_{dirn}", f"fixed_density_b0_{dirn}"
        v[f"FDP_{tag}"], v[f"FDCP_{tag}"] = qs(h, "direct_paired"), qs(c, "direct_paired")
        v[f"FD_EV_{tag}"], v[f"FDC_EV_{tag}"] = qs(h, "evolution"), qs(c, "evolution")
        v[f"FD_SLE_{tag}"], v[f"FDC_SLE_{tag}"] = slip(h), slip(c)
        add = q(h, "direct_paired") - q(c, "direct_paired")
        add_se = float(np.hypot(q(h, "direct_paired_se"), q(c, "direct_paired_se")))
        v[f"FDP_ADD_{tag}"] = (f"{f3(add, True)} ± {f3(add_se)} ({abs(add) / add_se:.1f} SE)" if np.isfinite(add_se) and add_se > 0
                               else f3(add, True))
        k, kc = f"fixed_inertia_b0.01_{dirn}", f"fixed_inertia_b0_{dirn}"
        v[f"FIP_{tag}"], v[f"FI_EV_{tag}"], v[f"FI_SLE_{tag}"] = qs(k, "direct_paired"), qs(k, "evolution"), slip(k)
        v[f"FIC_EV_{tag}"], v[f"FIC_DIR_{tag}"], v[f"FICP_{tag}"] = qs(kc, "evolution"), qs(kc, "direct"), qs(kc, "direct_paired")
    v["FI_N"] = str(t7.get("fixed_inertia_b0.01_down", {}).get("branches", 0))
    nine = load(os.path.join(HERE, "steps_nine", "summary.json"))
    t9 = nine.get("fig7_table", {})
    if t9:
        v["STEPS_VERDICT"] = steps_verdict(lambda k, f: t9.get(k, {}).get(f, nan),
                                           t9.get("fixed_density_b0.01_down", {}).get("branches", 0))
    else:
        v["STEPS_VERDICT"] = steps_verdict(q)
    v["STEPS_NINE"] = steps_nine(nine)
    v["FD_DMU_NINE"] = (f"on nine packings (`--extended`, Figure 7 below) {f4(nine.get('fig4_dmu_dlnv_healing'))} ± "
                        f"{f4(nine.get('fig4_dmu_dlnv_healing_se'), False)} with healing and "
                        f"{f4(nine.get('fig4_dmu_dlnv_fixed_density_control'))} ± "
                        f"{f4(nine.get('fig4_dmu_dlnv_fixed_density_control_se'), False)} without"
                        if nine.get("fig4_dmu_dlnv_healing") is not None else "nine packings: not run yet")
    # The divergence of branches (the static holds of packings 1-3).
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
    v["STATIC_DYNAMIC"] = static_dynamic_text(load(os.path.join(HERE, "static_dynamic", "summary.json")))
    v["SLIDING"] = sliding_rule(load(os.path.join(HERE, "reset_sliding", "summary.json")))
    v["RUNTIME"] = runtime_text(s)
    text = TEMPLATE.format(**v)
    doc = open(DOC).read()
    a, b = doc.index(BEGIN), doc.index(END)
    open(DOC, "w").write(doc[:a + len(BEGIN)] + "\n" + text + doc[b:])
    print("wrote", DOC)


if __name__ == "__main__":
    main()
