# Runs, inside YADE, the scene a gouge run describes, and writes the same
# HDF5 series layout, so one comparison script reads both codes.
#
#   yade -n -x validation/yade/yade_scene.py EXPORT.h5 OUT.h5 [--steps N] [--every K] [--per-step]
#   yade -jT -n -x validation/yade/yade_scene.py EXPORT.h5 OUT.json --bench W M [--bench-state FILE]
#     (validation/bench/: W untimed steps, then M timed ones; no measurement;
#      OUT.json gets the stepping time, per-engine times, memory, and the
#      pairs and touching contacts at the start and end of the timed steps.
#      --bench-state: with W > 0, the state after the W steps is saved to
#      FILE (O.save) and, with M = 0, that is all; with W = 0 the timed steps
#      start from FILE (O.load): one warm-up per layer, as bench.py does)
#
# EXPORT.h5 is a gouge output of the scene run for 0 steps (validation/yade/run.sh
# makes it): every parameter in SI under /parameters and the particles in
# /snapshots/0. The YADE scene is the identical one (docs/validation-yade.md):
#   - spheres kept in the x-y plane (blockedDOFs zXY, plus Z without rotation),
#     with state.mass and state.inertia set to gouge's disk values;
#   - constant kn: each body gets its own FrictMat with young = kn/r, so
#     Ip2_FrictMat_FrictMat_FrictPhys's 2 ka kb/(ka + kb) with ka = E r gives kn
#     for every pair; gouge's `young` E: young = E for every body (YADE's own
#     size-dependent stiffness); poisson = ks/kn; frictionAngle = atan(µ);
#   - Cundall local damping = newton.damping (rotations fixed or free);
#   - periodic along x (the cell is periodic in all axes in YADE: y and z are
#     made much longer than the layer);
#   - rough walls as clumps of their disks: the base fixed, the top with the
#     shear velocity along x and, in gouge's normal_control: force mode, free
#     along y under a ForceEngine load with the clump's mass set to wall_mass;
#     under gouge's servo, its normal velocity set every step by a PyRunner
#     that computes gouge's servo law (servo() below);
#   - --per-step also records every body's force and torque and every real
#     contact's normal and shear force, for compare_parity.py.
import sys
import math

import h5py
import yade
import numpy as np
from yade import *  # noqa: F401,F403  (YADE's classes)
from yade import utils

args = sys.argv[1:]
export, out = args[0], args[1]
steps = None
every = None
per_step = "--per-step" in args
# --perturb: Young's moduli one ulp up, to measure how fast YADE departs from
# itself (the chaos horizon two correct codes can hope to agree to).
perturb = "--perturb" in args
if "--steps" in args:
    steps = int(args[args.index("--steps") + 1])
if "--every" in args:
    every = int(args[args.index("--every") + 1])
bench = None
if "--bench" in args:
    i = args.index("--bench")
    bench = (int(args[i + 1]), int(args[i + 2]))
bench_state = args[args.index("--bench-state") + 1] if "--bench-state" in args else None

def text(v):
    return v.decode() if isinstance(v, bytes) else v

# Everything needed, copied out of the export into plain values.
with h5py.File(export, "r") as f:
    par = f["parameters"]
    by_type = {}
    for name in par["engines"]:
        g = par["engines"][name]
        d = {k: (text(v) if isinstance(v, (bytes, str)) else v) for k, v in g.attrs.items()}
        if "program" in g:
            d["program"] = [dict(g["program"][i].attrs) for i in sorted(g["program"], key=int)]
        by_type[d["type"]] = d
    dt = float(f["derived"].attrs["dt"])
    period_x = float(par["scene/domain"].attrs["period_x"])
    every_default = int(par["scene/output"].attrs["every"])
    groups = [text(g) for g in f["groups"][:]]
    P = {k: f["snapshots/0/particles"][k][:] for k in f["snapshots/0/particles"]}

def untranslatable(by_type, P, groups, bench):
    """What this translation cannot reproduce in YADE, one line each: the run
    refuses rather than compare unlike scenes. (--bench only times the
    stepping: a servo is run as a fixed-height wall there, said so.)"""
    known = {"force_resetter", "verlet_collider", "cundall_strack", "newton", "wall_controller", "body_force"}
    out = ["engine '%s' has no counterpart here" % t for t in sorted(by_type) if t not in known]
    law, newton, wallc = by_type.get("cundall_strack"), by_type.get("newton", {}), by_type.get("wall_controller")
    if law is None:
        out.append("no cundall_strack contact law")
    else:
        if "kn" not in law and "young" not in law:
            out.append("cundall_strack: neither kn nor young is given")
        if "restitution" in law:
            out.append("cundall_strack.restitution (viscous damping): not translated")
    rolling = float(newton.get("rolling", 1))
    if rolling not in (0.0, 1.0):
        out.append("newton.rolling = %g: YADE has free (1) or fixed (0) rotations only" % rolling)
    if "rotational_damping" in newton and float(newton["rotational_damping"]) != float(newton.get("damping", 0)):
        out.append("newton.rotational_damping differs from newton.damping: YADE damps every DOF alike")
    if text(newton.get("damping_frame", "absolute")) != "absolute":
        out.append("newton.damping_frame = %s: YADE's local damping is absolute" % text(newton["damping_frame"]))
    bf = by_type.get("body_force")
    if bf is not None:
        if any(float(c) != 0 for c in bf.get("force", [0, 0])):
            out.append("body_force.force: only an acceleration (gravity) is translated")
        g = text(bf.get("group", ""))
        if g:
            # YADE's gravity acts on every body: equivalent only if all the
            # others are blocked in x and y.
            others = [i for i in range(len(P["x"])) if groups[P["group"][i]] != g and (int(P["blocked_dofs"][i]) & 3) != 3]
            if others:
                out.append("body_force.group = %s: YADE's gravity would also act on %d free particles outside it" % (g, len(others)))
    if wallc is not None:
        if text(wallc.get("normal_control", "servo")) == "force" and float(wallc.get("wall_damping", 0)) != float(newton.get("damping", 0)):
            out.append("wall_controller.wall_damping = %g: YADE damps the wall clump with newton.damping (%g)"
                       % (float(wallc["wall_damping"]), float(newton.get("damping", 0))))
        prog = wallc.get("program", [])
        if len(prog) != 1 or float(prog[0].get("ramp", 0) or 0) > 0:
            out.append("wall_controller.program: only one constant-velocity segment is translated (%d given)" % len(prog))
    return out


problems = untranslatable(by_type, P, groups, bench is not None)
if problems:
    sys.exit("yade_scene.py: %s cannot be run identically in YADE:\n  " % export + "\n  ".join(problems))
if bench and by_type.get("wall_controller") and text(by_type["wall_controller"].get("normal_control", "servo")) != "force":
    print("yade_scene.py: note: --bench runs the servo-controlled wall at a fixed height (timing only)")
law = by_type["cundall_strack"]
# Constant kn: young = kn/r per body; gouge's young: YADE's own E per body.
kn = float(law["kn"]) if "kn" in law else None
young_all = float(law["young"]) if "young" in law else None
ks_ratio = float(law["ks_ratio"])
mu = float(law["friction"])
newton = by_type["newton"]
damping = float(newton["damping"])
rolling = float(newton["rolling"])
rolling_group = newton["rolling_group"]
wallc = by_type.get("wall_controller")
# A body force's acceleration becomes YADE's gravity (it acts on every free
# DOF, before the local damping, as in gouge).
gravity = (0.0, 0.0)
if "body_force" in by_type:
    acc = by_type["body_force"]["acceleration"]
    gravity = (float(acc[0]), float(acc[1]))
skin = float(by_type["verlet_collider"]["skin"]) if "skin" in by_type.get("verlet_collider", {}) else None
if every is None:
    every = every_default

n = len(P["x"])
y_shift = 0.0
if period_x > 0:
    O.periodic = True
    span_y = P["y"].max() - P["y"].min() + 4 * P["radius"].max()
    zlen = 20 * P["radius"].max()
    O.cell.hSize = Matrix3(period_x, 0, 0, 0, 10 * span_y, 0, 0, 0, zlen)
    y_shift = 5 * span_y - 0.5 * (P["y"].max() + P["y"].min())  # centre the layer in the tall cell

ids = []
for i in range(n):
    r = float(P["radius"][i])
    # One material per body: ka = E r = kn for every pair (constant kn), or
    # the scene's E, whose pair stiffness 2 Ea ra Eb rb/(Ea ra + Eb rb) is
    # gouge's 2 E r1 r2/(r1 + r2).
    young = kn / r if kn is not None else young_all
    if perturb:
        young = float(np.nextafter(young, np.inf))
    mat = O.materials.append(FrictMat(young=young, poisson=ks_ratio, frictionAngle=math.atan(mu), density=1000))
    b = utils.sphere((float(P["x"][i]), float(P["y"][i]) + y_shift, 0.0), r, material=mat, color=(0.5, 0.5, 0.5))
    b.state.mass = float(P["mass"][i])
    I = float(P["inertia"][i])
    b.state.inertia = Vector3(I, I, I)
    b.state.vel = Vector3(float(P["vx"][i]), float(P["vy"][i]), 0)
    b.state.angVel = Vector3(0, 0, float(P["omega"][i]))
    ids.append(O.bodies.append(b))

def letters(mask):
    s = ""
    for bit, ch in ((1, "x"), (2, "y"), (4, "z"), (8, "X"), (16, "Y"), (32, "Z")):
        if mask & bit:
            s += ch
    return s

group_of = [groups[g] for g in P["group"]]
wall_name = base_name = None
if wallc is not None:
    wall_name = wallc["wall"]
    base_name = wallc["base"]
free = []
for i, b in enumerate(ids):
    body = O.bodies[b]
    mask = int(P["blocked_dofs"][i])
    dofs = "zXY" + letters(mask & ~(4 | 8 | 16))
    if rolling == 0.0 and (rolling_group == "" or group_of[i] == rolling_group) and "Z" not in dofs:
        dofs += "Z"  # gouge's rolling = 0: rotations fixed
    body.state.blockedDOFs = dofs
    if group_of[i] not in (wall_name, base_name):
        free.append(b)

# Rough walls: clumps of their disks.
top = base = None
wall_members = {}
force_engine = []
if wallc is not None:
    for name in (base_name, wall_name):
        members = [ids[i] for i in range(n) if group_of[i] == name]
        wall_members[name] = members
    base = O.bodies.clump(wall_members[base_name])
    top = O.bodies.clump(wall_members[wall_name])
    O.bodies[base].state.blockedDOFs = "xyzXYZ"
    O.bodies[base].state.vel = Vector3(0, 0, 0)
    v_shear = float(wallc["program"][0]["velocity"])
    thickness_t = float(wallc["thickness"])
    sigma = float(wallc["normal_stress"])
    mode = wallc["normal_control"]
    direction = 1.0 if np.mean(P["y"][[i for i in range(n) if group_of[i] == wall_name]]) > np.mean(
        P["y"][[i for i in range(n) if group_of[i] == base_name]]) else -1.0
    if mode == "force":
        O.bodies[top].state.blockedDOFs = "xzXYZ"
        O.bodies[top].state.mass = float(wallc["wall_mass"])
        load = sigma * period_x * thickness_t
        force_engine = [ForceEngine(ids=[top], force=Vector3(0, -direction * load, 0))]
    else:
        # The servo: both DOFs imposed, the normal velocity set every step by
        # servo() below (gouge's law); with --bench the wall only shears.
        O.bodies[top].state.blockedDOFs = "xyzXYZ"
    O.bodies[top].state.vel = Vector3(v_shear, 0, 0)
    # YADE copies a clump's velocity to its members only at the end of a
    # step: give the members the wall velocity at t = 0 too.
    for m in wall_members[wall_name]:
        O.bodies[m].state.vel = Vector3(v_shear, 0, 0)

# gouge's servo (wall_controller.cpp, without a dashpot: restitution is
# refused above), run where gouge runs it, after the law and before the
# integrator: N = direction * (the y force on the wall's disks), K = the sum
# of kn over the real contacts joining the wall to the layer, and the wall's
# normal velocity v = clamp(gain (N - σn L t)/(K dt), ±vmax), -vmax when the
# wall touches nothing. Only the order of the two sums differs from gouge's.
servo_engine = []
if wallc is not None and mode != "force" and bench is None:
    servo_gain = float(wallc["servo_gain"])
    servo_vmax = float(wallc["max_normal_velocity"])
    servo_target = sigma * period_x * thickness_t
    servo_members = set(wall_members[wall_name])

    def servo():
        fy = 0.0
        for m in wall_members[wall_name]:
            fy += O.forces.f(m)[1]
        N = direction * fy
        K = 0.0
        for m in wall_members[wall_name]:
            for it in O.bodies[m].intrs():
                if it.isReal and ((it.id1 in servo_members) != (it.id2 in servo_members)):
                    K += it.phys.kn
        v = servo_gain * (N - servo_target) / (K * O.dt) if K > 0 else -servo_vmax
        v = min(max(v, -servo_vmax), servo_vmax)
        O.bodies[top].state.vel = Vector3(v_shear, direction * v, 0)

    servo_engine = [PyRunner(command="servo()", iterPeriod=1, initRun=True)]

collider = InsertionSortCollider([Bo1_Sphere_Aabb()])
if skin is not None:
    collider.verletDist = skin
O.engines = [
    ForceResetter(),
    collider,
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
] + force_engine + servo_engine + [NewtonIntegrator(damping=damping, gravity=(gravity[0], gravity[1], 0))]
O.dt = dt

# ---- measurements, with gouge's definitions ---------------------------------
def wall_force(name):
    fx = fy = 0.0
    for m in wall_members[name]:
        F = O.forces.f(m)
        fx += F[0]
        fy += F[1]
    return fx, fy

def mean_y(name):
    return float(np.mean([O.bodies[m].state.pos[1] for m in wall_members[name]]))

def mean_r(name):
    return float(np.mean([O.bodies[m].shape.radius for m in wall_members[name]]))

rows = {k: [] for k in ["time", "step", "friction", "friction_bottom", "normal_stress", "shear_stress", "layer_thickness",
                        "volume_strain", "shear_strain", "sliding_fraction", "coordination", "kinetic_energy"]}
h0 = x0 = None
if wallc is not None:
    h0 = direction * (mean_y(wall_name) - mean_y(base_name)) - mean_r(wall_name) - mean_r(base_name)
    x0 = float(np.mean([O.bodies[m].state.pos[0] for m in wall_members[wall_name]]))

per = {k: [] for k in ["x", "y", "vx", "vy", "omega", "fx", "fy", "torque"]} if per_step else None
# Per step, the real contacts: the pair of body ids (the gouge uids), the
# normal and the shear force magnitudes, flat, with each step's first row.
per_contacts = {k: [] for k in ["start", "id1", "id2", "fn", "fs"]} if per_step else None

def record(step, time):
    rows["time"].append(time)
    rows["step"].append(float(step))
    if wallc is not None:
        fx, fy = wall_force(wall_name)
        bx, by = wall_force(base_name)
        N = direction * fy
        area = period_x * thickness_t
        rows["friction"].append(-fx / N if N != 0 else float("nan"))
        Nb = -direction * by
        rows["friction_bottom"].append(bx / Nb if Nb != 0 else float("nan"))
        rows["normal_stress"].append(N / area)
        rows["shear_stress"].append(-fx / area)
        h = direction * (mean_y(wall_name) - mean_y(base_name)) - mean_r(wall_name) - mean_r(base_name)
        rows["layer_thickness"].append(h)
        rows["volume_strain"].append((h - h0) / h0)
        xw = float(np.mean([O.bodies[m].state.pos[0] for m in wall_members[wall_name]]))
        rows["shear_strain"].append((xw - x0) / h0)
    else:
        for k in ("friction", "friction_bottom", "normal_stress", "shear_stress", "layer_thickness", "volume_strain",
                  "shear_strain"):
            rows[k].append(float("nan"))
    freeset = set(free)
    real = sliding = 0
    gouge_contacts = 0.0
    for it in O.interactions:
        if not it.isReal:
            continue
        a, b = it.id1 in freeset, it.id2 in freeset
        if not (a or b):
            continue
        real += 1
        gouge_contacts += 2.0 if (a and b) else 1.0
        fn = it.phys.normalForce.norm()
        fs = it.phys.shearForce.norm()
        if fn > 0 and fs >= (1 - 1e-6) * fn * it.phys.tangensOfFrictionAngle:
            sliding += 1
    rows["sliding_fraction"].append(sliding / real if real else float("nan"))
    rows["coordination"].append(gouge_contacts / len(free) if free else float("nan"))
    ke = 0.0
    for b in free:
        s = O.bodies[b].state
        ke += 0.5 * s.mass * s.vel.squaredNorm() + 0.5 * s.inertia[2] * s.angVel[2] ** 2
    rows["kinetic_energy"].append(ke)

# Which bodies gouge's body_force acts on (its group, or every particle).
bf_group = text(by_type["body_force"].get("group", "")) if "body_force" in by_type else ""
gravity_on = {b: (1.0 if bf_group in ("", group_of[i]) else 0.0) for i, b in enumerate(ids)}

def record_state(initial=False):
    for k in per:
        per[k].append([])
    for b in ids:
        s = O.bodies[b].state
        per["x"][-1].append(s.pos[0])
        per["y"][-1].append(s.pos[1] - y_shift)
        per["vx"][-1].append(s.vel[0])
        per["vy"][-1].append(s.vel[1])
        per["omega"][-1].append(s.angVel[2])
        # gouge's force column holds the body force too; YADE's gravity is an
        # acceleration of the integrator, not in O.forces: added here.
        F, T = O.forces.f(b), O.forces.t(b)
        g = 0.0 if initial else gravity_on[b]  # no force is computed before the first step
        per["fx"][-1].append(F[0] + s.mass * gravity[0] * g)
        per["fy"][-1].append(F[1] + s.mass * gravity[1] * g)
        per["torque"][-1].append(T[2])
    per_contacts["start"].append(len(per_contacts["id1"]))
    for it in O.interactions:
        if not it.isReal or it.id1 >= n or it.id2 >= n:
            continue
        per_contacts["id1"].append(min(it.id1, it.id2))
        per_contacts["id2"].append(max(it.id1, it.id2))
        per_contacts["fn"].append(it.phys.normalForce.norm())
        per_contacts["fs"].append(it.phys.shearForce.norm())

if steps is None:
    # The wall program's strain, as gouge measures it (h0 at the start).
    strain = float(wallc["program"][0]["strain"])
    steps = int(math.ceil(strain * h0 / (v_shear * dt)))

import time as _time

if bench is not None:
    import json
    import resource
    warm, timed = bench
    if warm > 0:
        O.run(warm, True)
        if bench_state:
            O.save(bench_state)
        if timed == 0:
            print("yade_scene: bench warmed %d steps into %s" % (warm, bench_state))
            sys.exit(0)
    elif bench_state:
        O.load(bench_state)
    O.timingEnabled = True
    contacts_start = sum(1 for it in O.interactions if it.isReal)
    pairs_start = len(O.interactions)
    before = {e.label or type(e).__name__: e.execTime for e in O.engines}
    t0 = _time.time()
    O.run(timed, True)
    seconds = _time.time() - t0
    engines = {e.label or type(e).__name__: (e.execTime - before[e.label or type(e).__name__]) * 1e-9 for e in O.engines}
    with open("/proc/self/statm") as f:
        rss = int(f.read().split()[1]) * resource.getpagesize()
    result = {"code": "yade " + str(yade.config.version), "threads": O.numThreads, "particles": len(ids),
              "contacts": sum(1 for it in O.interactions if it.isReal), "pairs": len(O.interactions),
              "contacts_start": contacts_start, "pairs_start": pairs_start,
              "steps": timed, "warmup_steps": warm, "seconds": seconds, "engines": engines, "rss_bytes": rss,
              "peak_rss_bytes": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024}
    with open(out, "w") as f:
        json.dump(result, f)
    print("yade_scene: bench %d steps in %.3f s (%d bodies, %d threads)" % (timed, seconds, len(ids), O.numThreads))
    sys.exit(0)
# Recorders run inside YADE's engine loop (after NewtonIntegrator), not as
# O.run(1) calls from here, which cost milliseconds each. Inside a PyRunner
# the step is not yet counted: the state is that after step O.iter + 1.
def record_after_step():
    record(step=O.iter + 1, time=O.time + O.dt)
def record_state_after_step():
    record_state()
runners = [PyRunner(command="record_after_step()", iterPeriod=every, initRun=False)]
if per_step:
    runners.append(PyRunner(command="record_state_after_step()", iterPeriod=1, initRun=True))
O.engines = O.engines + runners
record(step=0, time=0.0)
if per_step:
    record_state(initial=True)
t0 = _time.time()
O.run(steps, True)
if int(rows["step"][-1]) != O.iter:
    record(step=O.iter, time=O.time)
wall_seconds = _time.time() - t0

with h5py.File(out, "w") as g:
    g.attrs["format"] = "gouge-output"
    g.attrs["code"] = "yade " + str(yade.config.version)
    g.attrs["wall_seconds"] = wall_seconds
    g.attrs["threads"] = O.numThreads
    g.attrs["status"] = "finished"
    s = g.create_group("series")
    for k, v in rows.items():
        s[k] = np.array(v, dtype=float)
    if per_step:
        st = g.create_group("per_step")
        for k, v in per.items():
            st[k] = np.array(v, dtype=float)
        sc = st.create_group("contacts")
        for k, v in per_contacts.items():
            sc[k] = np.array(v, dtype=np.int64 if k in ("start", "id1", "id2") else float)
print("yade_scene: %d steps in %.1f s (%d bodies, %d threads) -> %s" % (steps, wall_seconds, len(ids), O.numThreads, out))
