#!/usr/bin/python3
"""Write the second-stage sweep files of the Morgan (2002) reproduction.

Every case here branches (`gouge run --from`) from a 138 % state written by
fig3_slide.yaml (out/morgan2002/slide/<case>.ckpt.h5), or from a first
branch, so one explicit case per branch: this script writes them, and the
files it writes are committed (run it again only to change the design).

  fig3_continue.yaml   each slide continued to 150 % strain (158 % at 0.1 um/s; Figures 2-4, 7)
  fig5_holds.yaml      slide-hold-slide (Figures 5-6), ramps of 300 t_c
  fig5_holds_static.yaml  the same with ramps of 1000 t_c, static on all three packings
  fig7_down.yaml       x1/100 velocity steps from 0.1 um/s (Figure 7)
  fig7_up.yaml         x100 steps back up, from the end of fig7_down
  fig7_stay.yaml       the ends of fig7_down continued at their velocity: the steps up's paired control
  fig5_holds_slow.yaml holds at I ~ 1e-5, from the ends of the fixed-density steps down
  variant_reset_never_{slide,holds,continue,steps_*}.yaml   the healing age from contact
                       formation (three packings): the slides, holds, continuations and steps
  variant_static_dynamic_{slide,holds}.yaml  static/dynamic friction, the paper's option 1 (three packings)
  more_packings_{slide,holds}.yaml   packings 4-9 for the hold test (b 0 control, reset: never b 0.03)
  more_packings_{continue,steps_*}.yaml   packings 4-9 for Figure 7 (b 0.01 and b 0)

  /usr/bin/python3 validation/morgan2002/make_branch_sweeps.py
  /usr/bin/python3 validation/morgan2002/make_branch_sweeps.py --quick DIR   # run.sh --quick

--quick writes the quick set's versions into DIR (not committed): its own
slide sweep (quick_slide.yaml: one 450-disk packing DIR/packing.txt on a 2 mm
period, 0.1 and 0.001 um/s, to 25 % strain) and short holds and steps from it.
"""
import argparse
import os

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
DEST = HERE                                 # where the sweep files go
SCENE = "../../scenes/morgan2002/shear.yaml"  # relative to DEST
OUT = "out/morgan2002"                      # the sweeps' output root (relative to the repository root)
SLIDE = OUT + "/slide"
SEEDS = (1, 2, 3)
# The healing rule of every case with healing (b > 0): the fig* files run
# the age reset by slip, set explicitly since the Morgan scene's own rule is
# the paper's (the age since the contact formed, reset: never); the
# variant_reset_never files run that; the quick set takes the scene's.
# The b 0 controls were run with reset: sliding too, and keep it: at b = 0
# the rule changes nothing but the contacts' age column, a diagnostic, and
# keeping it makes a rerun give the committed outputs' bits.
SLIP, NEVER = ", engines.contact_healing.reset: sliding", ", engines.contact_healing.reset: never"
RULE = SLIP


def rule(b):
    return RULE if b != "0" else (SLIP if RULE else "")


FAMILIES = (("healing0.01", "0.01", "0.01", ""), ("healing0.03", "0.03", "0.03", ""), ("control", "0", "0", ""),
            ("frozen0.01", "0.01", "0.01", ", engines.contact_healing.clock_factor: 1e-12"))
VELOCITIES = (("0.1", "3.6e15"), ("0.01", "3.6e17"), ("0.001", "3.6e19"))

# Holds: the stop and the reload are linear ramps over RAMP seconds, about
# 300 contact response times t_c = pi sqrt(m/kn) = 2.76 s of this layer at
# density scale 3.6e15: a sudden stop radiates a shear wave that unloads
# mu_f by ~0.65 (validation/accuracy/hold_ramp.json). The hold time is the
# time at rest between the two ramps; 0 is the paired baseline.
RAMP = 830
# 1000 t_c: the ramp that passes the static-hold test on all three packings
# (300 t_c misses it on packing 3 by 0.008; docs/accuracy.md section 4.2).
RAMP_STATIC = 2755
HOLDS = (0, 1, 3, 10, 30, 100, 300, 1000, 3000, 10000)
RELOAD_STRAIN = 0.05
STEP_STRAIN = 0.10
# At fixed density the slow leg costs 100x per unit strain (I 1e-5: ~47
# min per 6 % leg on one core): 6 % strain per leg (the paper's evolution
# takes 6-8 %). Packing 1 was run first (session 5), packings 2 and 3 after.
FIXED_DENSITY_SEEDS = (1, 2, 3)
FIXED_DENSITY_STEP_STRAIN = 0.06
STAY_STRAIN = 0.01


def packing(seed, density="3.6e15"):
    return f"particles.0.file: scenes/morgan2002/packings/seed{seed}.txt, particles.0.density_scale: {density}"


def sweep_head(output):
    return f"sweep: 1\nscene: {SCENE}\noutput_dir: {OUT}/{output}\nthreads: 1\n"


def header(title, lines):
    return "\n".join("# " + line if line else "#" for line in [title, ""] + lines) + "\n"


def write(name, text):
    with open(os.path.join(DEST, name), "w") as f:
        f.write(text)
    print("wrote", os.path.join(DEST, name))


def continue_sweep(filename="fig3_continue.yaml", out_root=None, bs=("0.01", "0"), title=None):
    """Each slide continued from its 138 % state to 150 % (158 % at 0.1 um/s).
    out_root and bs make the same sweep for a variant (its slides in
    out_root/slide, only the healing laws bs)."""
    out_root = out_root or OUT
    cases = []
    for seed in SEEDS:
        for v, dens in VELOCITIES:
            for b in bs:
                cases.append((seed, v, dens, b))
        cases.append((seed, "0.1", "3.6e15", "0.03"))
    out = header(title or "Figures 2-4, second stage: each slide of fig3_slide.yaml continued from its 138 % state to 150 %",
                 ["strain at the same velocity, density and healing law (an unchanged branch continues the run",
                  "bit for bit); the 0.1 um/s slides to 158 %, the control of the velocity steps (Figure 7).",
                  "The analysis joins the two parts. ~30-45 s per case.",
                  "",
                  f"  build/bin/gouge sweep validation/morgan2002/{filename} -j 2"])
    out += f"sweep: 1\nscene: {SCENE}\noutput_dir: {out_root}/continue\nthreads: 1\ncases:\n"
    for seed, v, dens, b in cases:
        name = f"seed{seed}_v{v}_b{b}"
        # The 0.1 um/s slides go on to 158 %: the constant-velocity control of the steps.
        strain = 0.20 if v == "0.1" else 0.12
        out += (f"  - {{name: {name}, set: {{{packing(seed, dens)}, engines.contact_healing.b: {b}{rule(b)}, "
                f"engines.wall.program: [{{velocity: {v} um/s, strain: {strain}}}]}}, "
                f"args: [--from, {out_root}/slide/{name}.ckpt.h5]}}\n")
    write(filename, out)


def hold_program(hold, velocity="0.1", reload_strain=None, ramp=None):
    ramp = ramp or RAMP
    segs = [f"{{velocity: 0 m/s, duration: {ramp} s, ramp: {ramp} s}}"]
    if hold > 0:
        segs.append(f"{{velocity: 0 m/s, duration: {hold} s}}")
    segs.append(f"{{velocity: {velocity} um/s, strain: {reload_strain or RELOAD_STRAIN}, ramp: {ramp} s}}")
    return "[" + ", ".join(segs) + "]"


def slow_holds():
    """Holds at a quasi-static inertial number: from the ends of the
    fixed-density step-down legs (6 % strain at 0.001 um/s with the 0.1 um/s
    density, I ~ 1e-5), reloaded at 0.001 um/s. The wall's velocity is 100x
    lower, so even a sudden stop would radiate only ~0.007 in mu_f; the
    ramps are kept for uniformity."""
    out = header("Holds at I ~ 1e-5: from the fixed-density step-down states (fig7_down.yaml)",
                 ["Ramp down over 830 s, hold 0-10000 s, ramp up over 830 s to 0.001 um/s, slide 0.4 % strain.",
                  "healing0.01 / frozen0.01 (clock stopped at the branch) from the b 0.01 state, control from the",
                  "b 0 state. ~130-380 s per case. Written by make_branch_sweeps.py.",
                  "",
                  "  build/bin/gouge sweep validation/morgan2002/fig5_holds_slow.yaml -j 2"])
    out += sweep_head("holds_slow") + "set: [output.snapshot_every=0, output.every=50]\ncases:\n"
    for family, b, extra in (("healing0.01", "0.01", ""), ("frozen0.01", "0.01", ", engines.contact_healing.clock_factor: 1e-12"),
                             ("control", "0", "")):
        for seed in FIXED_DENSITY_SEEDS:
            for hold in (0, 100, 1000, 10000, 10, 300, 3000):  # the last three added after the first four
                name = f"{family}_seed{seed}_hold{hold}"
                out += (f"  - {{name: {name}, set: {{{packing(seed)}, engines.contact_healing.b: {b}{extra}{rule(b)}, "
                        f"engines.wall.program: {hold_program(hold, '0.001', 0.004)}}}, "
                        f"args: [--from, {OUT}/steps_down/fixed_density_seed{seed}_b{b}.ckpt.h5]}}\n")
    write("fig5_holds_slow.yaml", out)


HOLD_FAMILIES_DOC = {
    "healing0.01": "the b 0.01 slide held with b 0.01",
    "healing0.03": "the b 0.03 slide held with b 0.03",
    "control": "the b 0 slide held with b 0: no healing anywhere",
    "frozen0.01": "the b 0.01 slide held with b 0.01 but its healing clock stopped at the branch\n"
                  "                (clock_factor 1e-12): the paired control, identical up to the branch, so\n"
                  "                healing0.01 - frozen0.01 is what aging during the hold and the reload adds",
}


def holds_sweep(filename="fig5_holds.yaml", title="Figures 5-6: slide-hold-slide from the 138 % states of the 0.1 um/s "
                "slides (fig3_slide.yaml)", ramp=RAMP, output="holds", families=None, note=(), cost="~20-60 s"):
    families = families or FAMILIES
    t_c = round(ramp / 2.755, -2)  # in contact response times t_c = 2.755 s
    lines = [f"Ramp down over {ramp} s (~{t_c:.0f} t_c), hold 0-10000 s, ramp up over {ramp} s, slide {RELOAD_STRAIN:g}",
             f"strain. Families (each from its own slide, {len(SEEDS)} packing(s), {len(HOLDS)} holds):"]
    for family, *_ in families:
        lines += [f"  {family:<14}{line}" if i == 0 else line
                  for i, line in enumerate(HOLD_FAMILIES_DOC[family].split("\n"))]
    lines += list(note)
    lines += [f"{cost} per case, {len(families) * len(SEEDS) * len(HOLDS)} cases. "
              "Written by make_branch_sweeps.py.", "",
              f"  build/bin/gouge sweep validation/morgan2002/{filename} -j 2"]
    out = header(title, lines)
    out += sweep_head(output) + "set: [output.snapshot_every=0, output.every=50]\ncases:\n"
    for family, slide_b, b, extra in families:
        for seed in SEEDS:
            for hold in HOLDS:
                name = f"{family}_seed{seed}_hold{hold}"
                out += (f"  - {{name: {name}, set: {{{packing(seed)}, engines.contact_healing.b: {b}{extra}{rule(b)}, "
                        f"engines.wall.program: {hold_program(hold, ramp=ramp)}}}, "
                        f"args: [--from, {SLIDE}/seed{seed}_v0.1_b{slide_b}.ckpt.h5]}}\n")
    write(filename, out)


def static_holds_sweep():
    """The holds of fig5_holds.yaml with 1000 t_c ramps; the control first,
    since the reset: never variant's holds share it."""
    order = ("control", "healing0.01", "frozen0.01", "healing0.03")
    holds_sweep("fig5_holds_static.yaml",
                "Figures 5-6 with static holds: the ramps of fig5_holds.yaml lengthened to 1000 t_c",
                ramp=RAMP_STATIC, output="holds_static", cost="~40-80 s",
                families=sorted(FAMILIES, key=lambda f: order.index(f[0])),
                note=["The 1000 t_c ramp is the one that passes the static-hold test (mu_f within 0.02 of the",
                      "stop over 10 t_c) on all three packings; 300 t_c passes on two (docs/accuracy.md 4.2)."])


def steps_sweeps(names=("fig7_down.yaml", "fig7_up.yaml"), out_root=None, bs=("0.01", "0"), title=""):
    """The x1/100 steps from the 0.1 um/s slides' 138 % states and the x100
    steps back up. out_root and bs make the same sweeps for a variant (its
    slides in out_root/slide, only the healing laws bs)."""
    out_root = out_root or OUT
    # Fixed inertia: at a fixed inertial number a run at V with density
    # 3.6e15 (0.1 um/s / V)^2 is the 0.1 um/s run slowed down in time, so a
    # x1/100 step is exactly a x100 change of the healing clock at 0.1 um/s
    # (docs/contact-laws.md, clock_factor). Fixed density: the wall really
    # slows down, the inertial number with it (I 1e-3 -> 1e-5).
    down = header(title + "Figure 7, steps down (x1/100) from the 138 % states of the 0.1 um/s slides",
                  [f"fixed_inertia: the healing clock x100 at 0.1 um/s (the same as 0.001 um/s at density x1e4),",
                   f"{STEP_STRAIN:g} strain; fixed_density: the wall at 0.001 um/s (100x the cost per strain:",
                   f"{FIXED_DENSITY_STEP_STRAIN:g} strain, ~10 min per leg). " +
                   ("Each with healing (b 0.01) and without (the b 0 slide)." if "0" in bs else
                    "Healing (b 0.01) only: the b 0 legs are fig7_down.yaml's."),
                   f"Written by make_branch_sweeps.py. {names[1]} steps back up from these.",
                   "",
                   f"  build/bin/gouge sweep validation/morgan2002/{names[0]} -j 2"])
    up = header(title + f"Figure 7, steps up (x100) from the ends of {names[0]}",
                [f"{STEP_STRAIN:g} strain (fixed density: {FIXED_DENSITY_STEP_STRAIN:g}) after the step, back at 0.1 um/s (or at",
                 "the clock of 0.1 um/s).",
                 "Written by make_branch_sweeps.py.",
                 "",
                 f"  build/bin/gouge sweep validation/morgan2002/{names[1]} -j 2"])
    # The paired control of the step up: the slow leg continued at its own
    # velocity (clock) for 1 % strain from the same state, so the direct
    # effect is the step leg minus this one while the two have not yet
    # diverged (the step down's paired control is the 0.1 um/s continuation).
    stay_name = names[0].replace("_down", "_stay")
    stay = header(title + f"Figure 7, the paired control of the steps up: the ends of {names[0]} continued",
                  [f"{STAY_STRAIN:g} strain at the slow leg's own velocity (or clock); the step up minus this is the direct",
                   "effect, free of the fluctuations both share. Fixed density ~2 min per case.",
                   "Written by make_branch_sweeps.py.",
                   "",
                   f"  build/bin/gouge sweep validation/morgan2002/{stay_name} -j 2"])
    head = lambda sub: f"sweep: 1\nscene: {SCENE}\noutput_dir: {out_root}/{sub}\nthreads: 1\ncases:\n"  # noqa: E731
    down += head("steps_down")
    up += head("steps_up")
    stay += head("steps_stay")
    # Fixed density: every packing's healing leg before the controls (the
    # -j 2 sweep then runs the healing legs, the most expensive cases, first).
    order = [("fixed_inertia", seed, b) for seed in SEEDS for b in bs]
    order += [("fixed_density", seed, b) for b in bs for seed in FIXED_DENSITY_SEEDS]
    for kind, seed, b in order:
        name = f"{kind}_seed{seed}_b{b}"
        if kind == "fixed_inertia":
            d_prog = f"[{{velocity: 0.1 um/s, strain: {STEP_STRAIN}}}]"
            d_extra = ", engines.contact_healing.clock_factor: 100"
            u_extra = ", engines.contact_healing.clock_factor: 1"
            u_prog = f"[{{velocity: 0.1 um/s, strain: {STEP_STRAIN}}}]"
        else:
            d_prog = f"[{{velocity: 0.001 um/s, strain: {FIXED_DENSITY_STEP_STRAIN}}}]"
            u_prog = f"[{{velocity: 0.1 um/s, strain: {FIXED_DENSITY_STEP_STRAIN}}}]"
            d_extra = u_extra = ""
        down += (f"  - {{name: {name}, set: {{{packing(seed)}, engines.contact_healing.b: {b}{d_extra}{rule(b)}, "
                 f"engines.wall.program: {d_prog}}}, args: [--from, {out_root}/slide/seed{seed}_v0.1_b{b}.ckpt.h5]}}\n")
        up += (f"  - {{name: {name}, set: {{{packing(seed)}, engines.contact_healing.b: {b}{u_extra}{rule(b)}, "
               f"engines.wall.program: {u_prog}}}, args: [--from, {out_root}/steps_down/{name}.ckpt.h5]}}\n")
        s_prog = d_prog.replace(f"strain: {d_prog.split('strain: ')[1].split('}')[0]}", f"strain: {STAY_STRAIN}")
        stay += (f"  - {{name: {name}, set: {{{packing(seed)}, engines.contact_healing.b: {b}{d_extra}{rule(b)}, "
                 f"engines.wall.program: {s_prog}}}, args: [--from, {out_root}/steps_down/{name}.ckpt.h5]}}\n")
    write(names[0], down)
    write(names[1], up)
    write(stay_name, stay)


def reset_never():
    """The healing age counted from when the contact formed (reset: never)
    instead of from its last slip (the default, reset: sliding): Morgan
    tracks "contact duration". Three packings: slides at the three
    velocities with b 0.01 and at 0.1 um/s with b 0.03, then the static
    holds (1000 t_c ramps) from the 0.1 um/s states. The b 0 controls are
    fig3_slide.yaml's and fig5_holds_static.yaml's: with b 0 the rule does
    nothing."""
    global OUT, SLIDE, FAMILIES, RULE
    OUT = "out/morgan2002/reset_never"
    SLIDE = OUT + "/slide"
    RULE = NEVER
    FAMILIES = tuple(f for f in FAMILIES if f[0] != "control")
    slide = header("Variant: the healing age counts from when the contact formed (contact_healing.reset: never)",
                   ["Slides of packings 1-3 at 0.1, 0.01 and 0.001 um/s (fixed inertia) to 138 % with b 0.01, and at",
                    "0.1 um/s with b 0.03. Packing 1's b 0.01 slides ran first (session 5).",
                    "Written by make_branch_sweeps.py; the holds from them: variant_reset_never_holds.yaml.",
                    "",
                    "  build/bin/gouge sweep validation/morgan2002/variant_reset_never_slide.yaml -j 2"])
    slide += sweep_head("slide") + "cases:\n"
    # The 0.1 um/s slides (the holds' branch points, cases 3-7) before the slower ones.
    cases = [(1, v, dens, "0.01") for v, dens in VELOCITIES]
    cases += [(seed, "0.1", "3.6e15", "0.01") for seed in SEEDS[1:]]
    cases += [(seed, "0.1", "3.6e15", "0.03") for seed in SEEDS]
    cases += [(seed, v, dens, "0.01") for seed in SEEDS[1:] for v, dens in VELOCITIES[1:]]
    for seed, v, dens, b in cases:
        slide += (f"  - {{name: seed{seed}_v{v}_b{b}, set: {{{packing(seed, dens)}, engines.contact_healing.b: {b}, "
                  f"engines.contact_healing.reset: never, engines.wall.program: [{{velocity: {v} um/s, strain: 1.38}}]}}}}\n")
    write("variant_reset_never_slide.yaml", slide)
    holds_sweep("variant_reset_never_holds.yaml",
                "Variant reset: never - the static holds of fig5_holds_static.yaml from variant_reset_never_slide.yaml",
                ramp=RAMP_STATIC, output="holds_static", cost="~40-80 s",
                note=["The b 0 control is fig5_holds_static.yaml's (the rule does nothing without healing)."])
    # Figures 2-4's continuations and Figure 7's steps with the rule: the
    # healing branches only (b 0 does not depend on it).
    continue_sweep("variant_reset_never_continue.yaml", out_root=OUT, bs=("0.01",),
                   title="Variant reset: never - the continuations of fig3_continue.yaml from variant_reset_never_slide.yaml")
    steps_sweeps(("variant_reset_never_steps_down.yaml", "variant_reset_never_steps_up.yaml"), out_root=OUT,
                 bs=("0.01",), title="Variant reset: never - ")


def static_dynamic():
    """The paper's option 1: static friction while stuck, dynamic while
    sliding (scenes/morgan2002/shear_static_dynamic.yaml, µs 0.4, µd 0.3),
    no time dependence. Slides at 0.1 and 0.001 um/s (fixed inertia) to
    138 % on three packings, then static holds (1000 t_c ramps) from the
    0.1 um/s states. The no-healing controls are fig3_slide.yaml's b 0
    slides and fig5_holds_static.yaml's control holds."""
    out = OUT + "/static_dynamic"
    scene = SCENE.replace("shear.yaml", "shear_static_dynamic.yaml")
    head = lambda sub: f"sweep: 1\nscene: {scene}\noutput_dir: {out}/{sub}\nthreads: 1\n"  # noqa: E731
    slide = header("Variant: static/dynamic friction (the paper's option 1), slides to 138 %",
                   ["Packings 1-3 at 0.1 and 0.001 um/s (fixed inertia), mu_s 0.4 / mu_d 0.3. ~300 s per case.",
                    "Written by make_branch_sweeps.py; the holds from them: variant_static_dynamic_holds.yaml.",
                    "",
                    "  build/bin/gouge sweep validation/morgan2002/variant_static_dynamic_slide.yaml -j 2"])
    slide += head("slide") + "cases:\n"
    for v, dens in (VELOCITIES[0], VELOCITIES[2]):
        for seed in SEEDS:
            slide += (f"  - {{name: seed{seed}_v{v}, set: {{{packing(seed, dens)}, "
                      f"engines.wall.program: [{{velocity: {v} um/s, strain: 1.38}}]}}}}\n")
    write("variant_static_dynamic_slide.yaml", slide)
    holds = header("Variant: static/dynamic friction, static holds from the 138 % states at 0.1 um/s",
                   [f"Ramp down over {RAMP_STATIC} s (~1000 t_c), hold 0-10000 s, ramp up over {RAMP_STATIC} s, "
                    f"slide {RELOAD_STRAIN:g} strain; three packings.",
                    "The no-healing control is fig5_holds_static.yaml's. ~40-80 s per case. Written by "
                    "make_branch_sweeps.py.", "",
                    "  build/bin/gouge sweep validation/morgan2002/variant_static_dynamic_holds.yaml -j 2"])
    holds += head("holds_static") + "set: [output.snapshot_every=0, output.every=50]\ncases:\n"
    for seed in SEEDS:
        for hold in (0, 10, 100, 1000, 10000):
            holds += (f"  - {{name: static_dynamic_seed{seed}_hold{hold}, set: {{{packing(seed)}, "
                      f"engines.wall.program: {hold_program(hold, ramp=RAMP_STATIC)}}}, "
                      f"args: [--from, {out}/slide/seed{seed}_v0.1.ckpt.h5]}}\n")
    write("variant_static_dynamic_holds.yaml", holds)


def more_packings():
    """Six more packings (seeds 4-9, consolidated as seeds 1-3 were) for
    the hold test of the variant that gives a positive beta: reset: never
    with b 0.03 (and 0.01) against the b 0 control, static holds (1000 t_c
    ramps), six holds each. Over three packings the b 0.03 beta was 2.4 SE
    above the control's, over six 2.8 SE; the issue's test asks for 3."""
    out = OUT + "/more_packings"
    head = lambda sub: f"sweep: 1\nscene: {SCENE}\noutput_dir: {out}/{sub}\nthreads: 1\n"  # noqa: E731
    seeds, holds = (4, 5, 6, 7, 8, 9), (0, 1, 10, 100, 1000, 10000)
    # healing0.01 was added after the first two (session 8): listed last, so
    # the earlier cases keep their numbers.
    families = (("control", "0", SLIP), ("healing0.03", "0.03", ", engines.contact_healing.reset: never"),
                ("healing0.01", "0.01", ", engines.contact_healing.reset: never"))
    slide = header("Packings 4-9 for the hold test: slides to 138 % at 0.1 um/s, b 0 and reset: never b 0.03 and 0.01",
                   ["Consolidate first: for s in 4 5 6 7 8 9: gouge run scenes/morgan2002/consolidate.yaml --set",
                    "particles.0.seed=$s -o out/morgan2002/consolidate_seed$s.h5, then copy its packing.txt to",
                    "scenes/morgan2002/packings/seed$s.txt. ~300 s per case. Written by make_branch_sweeps.py.",
                    "", "  build/bin/gouge sweep validation/morgan2002/more_packings_slide.yaml -j 2"])
    slide += head("slide") + "cases:\n"
    for seed in seeds:
        for family, b, extra in families:
            slide += (f"  - {{name: seed{seed}_v0.1_b{b}, set: {{{packing(seed)}, engines.contact_healing.b: {b}{extra}, "
                      f"engines.wall.program: [{{velocity: 0.1 um/s, strain: 1.38}}]}}}}\n")
    write("more_packings_slide.yaml", slide)
    hold = header("Packings 4-9: static holds (1000 t_c ramps) from more_packings_slide.yaml",
                  ["control (b 0), healing0.03 and healing0.01 (reset: never, b 0.03 and 0.01), holds 0-10000 s.",
                   "~30 s per case.",
                   "Written by make_branch_sweeps.py.", "",
                   "  build/bin/gouge sweep validation/morgan2002/more_packings_holds.yaml -j 2"])
    hold += head("holds_static") + "set: [output.snapshot_every=0, output.every=50]\ncases:\n"
    for family, b, extra in families:
        for seed in seeds:
            for h in holds:
                hold += (f"  - {{name: {family}_seed{seed}_hold{h}, set: {{{packing(seed)}, "
                         f"engines.contact_healing.b: {b}{extra}, engines.wall.program: {hold_program(h, ramp=RAMP_STATIC)}}}, "
                         f"args: [--from, {out}/slide/seed{seed}_v0.1_b{b}.ckpt.h5]}}\n")
    write("more_packings_holds.yaml", hold)
    more_packings_steps(out, seeds)


def more_packings_steps(out, seeds):
    """Figure 7 on packings 4-9: the steps of variant_reset_never_steps_*
    (b 0.01, the age from contact formation) and their b 0 controls, and
    the constant-velocity continuations, from more_packings_slide.yaml's
    138 % states. With packings 1-3 that makes nine per step; three left
    the evolution unresolved (+1.3 and -1.2 SE)."""
    global SEEDS, FIXED_DENSITY_SEEDS, RULE
    saved = SEEDS, FIXED_DENSITY_SEEDS, RULE
    SEEDS = FIXED_DENSITY_SEEDS = seeds
    RULE = NEVER
    steps_sweeps(("more_packings_steps_down.yaml", "more_packings_steps_up.yaml"), out_root=out,
                 bs=("0.01", "0"), title="Packings 4-9 - ")
    cont = header("Packings 4-9 - the 0.1 um/s slides of more_packings_slide.yaml continued from 138 % to 158 %",
                  ["at the same velocity and healing law: the constant-velocity control of the velocity steps.",
                   "~20 s per case. Written by make_branch_sweeps.py.", "",
                   "  build/bin/gouge sweep validation/morgan2002/more_packings_continue.yaml -j 2"])
    cont += f"sweep: 1\nscene: {SCENE}\noutput_dir: {out}/continue\nthreads: 1\ncases:\n"
    for seed in seeds:
        for b in ("0.01", "0"):
            name = f"seed{seed}_v0.1_b{b}"
            cont += (f"  - {{name: {name}, set: {{{packing(seed)}, engines.contact_healing.b: {b}{rule(b)}, "
                     f"engines.wall.program: [{{velocity: 0.1 um/s, strain: 0.2}}]}}, "
                     f"args: [--from, {out}/slide/{name}.ckpt.h5]}}\n")
    write("more_packings_continue.yaml", cont)
    SEEDS, FIXED_DENSITY_SEEDS, RULE = saved


def quick(dest):
    """The quick set: one 450-disk packing, two velocities, three holds, the
    fixed-inertia steps, all short."""
    global DEST, SCENE, OUT, SLIDE, SEEDS, HOLDS, RELOAD_STRAIN, STEP_STRAIN, FIXED_DENSITY_SEEDS, FAMILIES, RULE, packing
    DEST = OUT = os.path.abspath(dest)
    SCENE = os.path.join(ROOT, "scenes", "morgan2002", "shear.yaml")
    SLIDE = OUT + "/slide"
    SEEDS, HOLDS, RELOAD_STRAIN, STEP_STRAIN, FIXED_DENSITY_SEEDS = (1,), (0, 100, 1000, 10000), 0.02, 0.03, ()
    FAMILIES = tuple(f for f in FAMILIES if f[0] != "healing0.03")
    RULE = ""  # the scene's: the paper's rule

    def packing(seed, density="3.6e15"):  # noqa: F811 - the quick layer
        return f"particles.0.file: {OUT}/packing.txt, domain.period_x: 2 mm, particles.0.density_scale: {density}"
    slide = header("The quick set's slides (written by make_branch_sweeps.py --quick)", [])
    # Snapshots every 5 % strain: the wall moves 0.45 mm between two, less than
    # half the 2 mm period (the displacement field sums minimum images).
    slide += sweep_head("slide") + "set: [output.snapshot_every=39200]\ncases:\n"
    for v, dens in (("0.1", "3.6e15"), ("0.001", "3.6e19")):
        for b in ("0.01", "0"):
            slide += (f"  - {{name: seed1_v{v}_b{b}, set: {{{packing(1, dens)}, engines.contact_healing.b: {b}, "
                      f"engines.wall.program: [{{velocity: {v} um/s, strain: 0.25}}]}}}}\n")
    write("quick_slide.yaml", slide)
    holds_sweep()
    steps_sweeps()


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", metavar="DIR", help="write the quick set's sweep files into DIR")
    a = ap.parse_args()
    if a.quick:
        quick(a.quick)
    else:
        continue_sweep()
        holds_sweep()
        static_holds_sweep()
        steps_sweeps()
        slow_holds()
        static_dynamic()
        more_packings()
        reset_never()
