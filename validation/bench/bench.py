#!/usr/bin/python3
"""The benchmark: dense sheared layers of 1e3 to 1e6 disks stepped by gouge,
YADE and LAMMPS on this machine, interleaved, with medians and ratios, and a
check that every code did the same work.

    bench.py [--sizes 1e3,1e4,1e5,1e6] [--rounds 3] [--codes gouge,yade,lammps]
             [--threads 1,2] [--out out/bench] [--big-rounds 1] [--cpu 0]
             [--warm 20000] [--big-warm 5000] [--record NAME]

Per size: make_layer.py builds the layer from the sheared 2000-disk state
(out/bench/source.h5, made by run.sh); gouge exports it (0 steps) for the
other codes' translators. Every code then steps it WARM untimed steps once
(gouge into a checkpoint, LAMMPS into a restart file, YADE into a saved
scene; sizes of 1e6 and above: --big-warm), and every timed run starts from
its code's warmed state and times TIMED steps. The warm-up is long because
no code but gouge can read a contact history, so each starts without one:
the layer first loses two thirds of its contacts and takes ~10^4 steps
under its load to jam again (docs/performance.md). Each round runs every
(code, threads) once per size, in a rotated order, so slow drifts of the
shared machine hit all codes alike; the table quotes medians over rounds.
One-thread runs of every code are pinned to the same CPU (--cpu).

Fairness: every timed run reports the pairs in its neighbour list and the
touching contacts at the start and the end of its timed steps; per size,
every code's median per disk must be within --tolerance (5 %) of gouge's,
else bench.py says which and exits with status 3 (after writing the
tables). Memory is measured the same way for every code: the peak resident
set of the job (each process under GNU time; LAMMPS's ranks summed), beside
each code's own end-of-stepping figure.

Results: OUT/results.jsonl (every run), OUT/table.md (the summary, naming
the commits and the machine), printed. --record NAME copies both, with the
run's description, to validation/bench/results/NAME/ (committed: every
figure in docs/performance.md points at one of them).
"""
import argparse
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import time

import h5py

import bench_layer

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
gouge = os.path.join(root, os.environ.get("GOUGE_BUILD_DIR", "build"), "bin", "gouge")
scene = os.path.join(here, "layer.yaml")

ap = argparse.ArgumentParser()
ap.add_argument("--sizes", default="1e3,1e4,1e5,1e6")
ap.add_argument("--rounds", type=int, default=3)
ap.add_argument("--big-rounds", type=int, default=1)
ap.add_argument("--codes", default="gouge,yade,lammps")
ap.add_argument("--threads", default="1,2")
ap.add_argument("--out", default=os.path.join(root, "out", "bench"))
ap.add_argument("--warm", type=int, default=20000, help="untimed steps before the timed ones (once per code and size)")
ap.add_argument("--big-warm", type=int, default=5000, help="--warm for sizes of 1e6 and above")
ap.add_argument("--work", type=float, default=3e7, help="particle-steps per timed run (TIMED = work/N, at least 200)")
ap.add_argument("--cpu", default="0",
                help="CPU every one-thread run is pinned to (taskset), the same for all codes; 'none': no pinning")
ap.add_argument("--tolerance", type=float, default=0.05,
                help="largest relative difference of pairs and contacts per disk between codes")
ap.add_argument("--record", metavar="NAME", help="copy the results to validation/bench/results/NAME/")
ap.add_argument("--summarize", metavar="RESULTS.jsonl",
                help="no runs: the tables of a results file (a recorded run's), with this version's summary")
args = ap.parse_args()
sizes = [int(float(s)) for s in args.sizes.split(",")]
codes = args.codes.split(",")
threads = [int(t) for t in args.threads.split(",")]
out = os.path.abspath(args.out)
os.makedirs(out, exist_ok=True)
source = bench_layer.source(out)
if not args.summarize and not os.path.exists(source):
    sys.exit("bench.py: %s is missing; run validation/bench/run.sh" % source)


tag = bench_layer.tag


def pinned(cmd, th):
    """A one-thread run pinned to --cpu, whatever the code: the cores of a
    shared VM need not be equally fast (this one's second vCPU ran 1.5x
    slower than its first), and mpirun binds LAMMPS's one rank to core 0
    by itself while an OpenMP or Python process lands where the scheduler
    puts it."""
    return (["taskset", "-c", args.cpu] + cmd) if th == 1 and args.cpu != "none" else cmd


def peak_rss(cmd, path):
    """cmd under GNU time, its peak resident set (KiB) into path: how every
    code's memory is measured (lammps_bench.py does it per rank)."""
    return ["/usr/bin/time", "-f", "%M", "-o", path] + cmd


def read_peak(path):
    return int(open(path).read().split()[-1]) * 1024


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit("bench.py: failed (%d): %s\n%s\n%s" % (r.returncode, " ".join(cmd), r.stdout[-3000:], r.stderr[-3000:]))
    return r.stdout


def timing(path):
    with h5py.File(path, "r") as f:
        return dict(f["timing"].attrs)


def git(*a):
    r = subprocess.run(["git", "-C", root] + list(a), capture_output=True, text=True)
    return r.stdout.strip() if r.returncode == 0 else "?"


def describe():
    """What the results were measured with: commits, versions, machine."""
    with h5py.File(prep[sizes[0]]["export"], "r") as f:
        build_commit = f.attrs.get("git_commit", "?")
        simd = f.attrs.get("simd", "?")
    cpu = "?"
    if os.path.exists("/proc/cpuinfo"):
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    return {"repository_commit": git("rev-parse", "--short=12", "HEAD") + ("-dirty" if git("status", "--porcelain", "--untracked-files=no") else ""),
            "gouge_build_commit": build_commit if isinstance(build_commit, str) else build_commit.decode(),
            "gouge_simd": simd if isinstance(simd, str) else simd.decode(),
            "cpu": cpu, "cores": os.cpu_count(), "kernel": platform.release(),
            "command": "bench.py " + " ".join(sys.argv[1:]), "date": time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime()),
            "warm_steps": args.warm, "big_warm_steps": args.big_warm, "tolerance": args.tolerance}


# ---- preparation ---------------------------------------------------------
prep = {}
for n in ([] if args.summarize else sizes):
    t = tag(n)
    layer = os.path.join(out, "layer_%s.h5" % t)
    count, period, sets = bench_layer.cut(source, n, layer)
    timed = max(200, int(args.work / count))
    warm_steps = args.big_warm if n >= 1000000 else args.warm
    export = os.path.join(out, "export_%s.h5" % t)
    run([gouge, "run", scene, "--quiet", "-o", export, "--set", "run.steps=0"] + sets)
    warm = os.path.join(out, "warm_%s.h5" % t)
    run([gouge, "run", scene, "--quiet", "-o", warm, "--set", "run.steps=%d" % warm_steps] + sets)
    p = dict(tag=t, count=count, period=period, sets=sets, export=export, warm=warm, timed=timed, warm_steps=warm_steps,
             warm_timing=timing(warm))
    if "lammps" in codes:
        p["lammps_state"] = os.path.join(out, "lammps_warm_%s.restart" % t)
        run(pinned(["/usr/bin/python3", os.path.join(here, "lammps_bench.py"), "warm", export, p["lammps_state"],
                    str(warm_steps)], 1))
    if "yade" in codes:
        p["yade_state"] = os.path.join(out, "yade_warm_%s.yade.gz" % t)
        run(pinned(["yade", "-n", "-x", os.path.join(root, "validation", "yade", "yade_scene.py"), export,
                    os.path.join(out, "yade_warm_%s.json" % t), "--bench", str(warm_steps), "0", "--bench-state",
                    p["yade_state"]], 1))
    prep[n] = p
    print("prepared %s: %d disks, period %.4g m, %d warm-up steps, %d timed steps" % (t, count, period, warm_steps, timed),
          flush=True)


def core_to_core_ns():
    """The two vCPUs' cache-line round trip now (gouge_microbench's
    BM_CoreToCoreRoundTrip), or None without the benchmark binary: on a VM
    it changes by 3-6x as the host moves the vCPUs, and decides what a
    second thread gains (docs/performance.md, "Two threads on this VM")."""
    micro = os.path.join(os.path.dirname(gouge), "gouge_microbench")
    if not os.path.exists(micro):
        return None
    out_json = subprocess.run([micro, "--benchmark_filter=CoreToCore", "--benchmark_format=json"],
                              capture_output=True, text=True)
    try:
        return float(json.loads(out_json.stdout)["benchmarks"][0]["real_time"])
    except (ValueError, KeyError, IndexError):
        return None


def run_gouge(n, th, k):
    p = prep[n]
    name = os.path.join(out, "run_gouge_%s_t%d_%d" % (p["tag"], th, k))
    shutil.copyfile(p["warm"], name + ".h5")
    run(peak_rss(pinned([gouge, "run", scene, "--quiet", "-o", name + ".h5", "--threads", str(th), "--resume",
                         p["warm"].replace(".h5", ".ckpt.h5"), "--set",
                         "run.steps=%d" % (p["warm_steps"] + p["timed"])] + p["sets"], th), name + ".peak"))
    tm = timing(name + ".h5")
    w = p["warm_timing"]
    engines = {key[:-8]: float(tm[key]) - float(w.get(key, 0.0)) for key in tm if key.endswith(".seconds")}
    res = {"code": "gouge", "threads": th, "particles": int(tm["particles"]), "steps": int(tm["steps"]),
           "seconds": float(tm["stepping_seconds"]), "engines": engines, "pairs": int(tm["contacts"]),
           "contacts": int(tm.get("real_contacts", -1)), "contacts_start": int(w.get("real_contacts", -1)),
           "rss_bytes": int(tm["rss_bytes"]), "own_peak_rss_bytes": int(tm["peak_rss_bytes"]),
           "peak_rss_bytes": read_peak(name + ".peak"),
           "table_bytes": int(tm["particle_row_bytes"]) * int(tm["particles"]) + int(tm["contact_row_bytes"]) * int(tm["contacts"])}
    for ext in (".h5", ".ckpt.h5", ".peak"):
        if os.path.exists(name + ext):
            os.remove(name + ext)
    return res


def run_yade(n, th, k):
    p = prep[n]
    js = os.path.join(out, "run_yade_%s_t%d_%d.json" % (p["tag"], th, k))
    run(peak_rss(pinned(["yade", "-j%d" % th, "-n", "-x", os.path.join(root, "validation", "yade", "yade_scene.py"),
                         p["export"], js, "--bench", "0", str(p["timed"]), "--bench-state", p["yade_state"]], th),
                 js + ".peak"))
    res = json.load(open(js))
    res["own_peak_rss_bytes"] = res.pop("peak_rss_bytes", None)
    res["peak_rss_bytes"] = read_peak(js + ".peak")
    return res


def run_lammps(n, th, k):
    p = prep[n]
    js = os.path.join(out, "run_lammps_%s_t%d_%d.json" % (p["tag"], th, k))
    run(pinned(["/usr/bin/python3", os.path.join(here, "lammps_bench.py"), "time", p["export"], p["lammps_state"], js,
                str(p["timed"]), str(th)], th))
    return json.load(open(js))


runners = {"gouge": run_gouge, "yade": run_yade, "lammps": run_lammps}
combos = [(c, th) for c in codes for th in threads]
results_path = os.path.join(out, "results.jsonl")
if args.summarize:
    lines_in = [json.loads(l) for l in open(args.summarize) if l.strip()]
    about = next(l["run"] for l in lines_in if "run" in l)
    results = [l for l in lines_in if "run" not in l]
    sizes = sorted({r["size"] for r in results})
    codes = [c for c in ("gouge", "yade", "lammps") if any(r["code_name"] == c for r in results)]
    threads = sorted({r["threads"] for r in results})
    combos = [(c, th) for c in codes for th in threads]
else:
    about = describe()
    results = []
with open(os.devnull if args.summarize else results_path, "a") as log:
    log.write(json.dumps({"run": about}) + "\n")
    rounds = 0 if args.summarize else max(args.rounds, args.big_rounds)
    for k in range(rounds):
        for n in sizes:
            if k >= (args.big_rounds if n >= 1000000 else args.rounds):
                continue
            order = combos[k % len(combos):] + combos[:k % len(combos)]  # rotate: interleaved A/B/C
            for code, th in order:
                t0 = time.time()
                c2c = core_to_core_ns() if th > 1 else None
                r = runners[code](n, th, k)
                r["core_to_core_ns"] = c2c
                r.update(size=n, round=k, code_name=code, stamp=time.strftime("%Y-%m-%dT%H:%M:%S"))
                r["particle_steps_per_s"] = r["particles"] * r["steps"] / r["seconds"]
                results.append(r)
                log.write(json.dumps(r) + "\n")
                log.flush()
                print("round %d  %-6s %s  %d thread(s): %.3g particle-steps/s  (%.1f s, %.0f s with setup)"
                      % (k, code, prep[n]["tag"], th, r["particle_steps_per_s"], r["seconds"], time.time() - t0),
                      flush=True)


# ---- summary -------------------------------------------------------------
def med(rows, key):
    vals = [r[key] for r in rows if r.get(key) is not None]
    return statistics.median(vals) if vals else None


def per_disk(rows, key):
    v = med(rows, key)
    return v / rows[0]["particles"] if v is not None and v >= 0 else None


lines = ["Measured %s on %s (%d cores), repository at %s, gouge built at %s (SIMD %s); `%s`." % (
    about["date"], about["cpu"], about["cores"], about["repository_commit"], about["gouge_build_commit"],
    about["gouge_simd"], about["command"]), "",
    "| disks | code | threads | particle-steps/s | ns per particle-step | pairs/disk | contacts/disk (start, end) | peak RSS, B/disk | own figure, B/disk | runs |",
    "|---|---|---|---|---|---|---|---|---|---|"]
summary, work = {}, {}
for n in sizes:
    for code, th in combos:
        rows = [r for r in results if r["size"] == n and r["code_name"] == code and r["threads"] == th]
        if not rows:
            continue
        ps = med(rows, "particle_steps_per_s")
        summary[(n, code, th)] = ps
        w = {"pairs": per_disk(rows, "pairs"), "contacts_start": per_disk(rows, "contacts_start"),
             "contacts": per_disk(rows, "contacts")}
        work[(n, code, th)] = w
        own = med(rows, "rss_bytes") or (med(rows, "lammps_mbytes_per_rank") or 0) * 1e6 * th
        fmt = lambda v: "%.3f" % v if v is not None else "?"
        lines.append("| %d | %s | %d | %.3g | %.1f | %s | %s, %s | %.0f | %.0f | %d |" % (
            rows[0]["particles"], code, th, ps, 1e9 / ps, fmt(w["pairs"]), fmt(w["contacts_start"]), fmt(w["contacts"]),
            (med(rows, "peak_rss_bytes") or 0) / rows[0]["particles"], own / rows[0]["particles"], len(rows)))
def round_ratio_median(num, den):
    """The median over rounds of num's speed over den's within each round
    (num, den: (size, code, threads)): a ratio of medians can pair runs from
    different phases of the shared machine; this one pairs each round's own."""
    paired = []
    for k in sorted({r["round"] for r in results}):
        a = [r for r in results if (r["size"], r["code_name"], r["threads"]) == num and r["round"] == k]
        b = [r for r in results if (r["size"], r["code_name"], r["threads"]) == den and r["round"] == k]
        if a and b:
            paired.append(a[0]["particle_steps_per_s"] / b[0]["particle_steps_per_s"])
    return "%.2f" % statistics.median(paired) if paired else "?"


lines += ["", "Ratios of medians (particle-steps/s), and in brackets the median over rounds of the ratio within each"
          " round (the codes of one round ran minutes apart, so a slow phase of the shared machine hits both):", ""]
for n in sizes:
    for th in threads:
        g = summary.get((n, "gouge", th))
        for other in ("yade", "lammps"):
            o = summary.get((n, other, th))
            if g and o:
                paired = []
                for k in sorted({r["round"] for r in results if r["size"] == n}):
                    a = [r for r in results if r["size"] == n and r["round"] == k and r["threads"] == th and r["code_name"] == "gouge"]
                    b = [r for r in results if r["size"] == n and r["round"] == k and r["threads"] == th and r["code_name"] == other]
                    if a and b:
                        paired.append(a[0]["particle_steps_per_s"] / b[0]["particle_steps_per_s"])
                lines.append("- %s disks, %d thread(s): gouge / %s = %.2f [%s]" % (
                    tag(n), th, other, g / o, "%.2f" % statistics.median(paired) if paired else "?"))
    for code in codes:
        if summary.get((n, code, 1)) and summary.get((n, code, 2)):
            lines.append("- %s disks: %s 2 threads / 1 thread = %.2f [%s]" % (
                tag(n), code, summary[(n, code, 2)] / summary[(n, code, 1)],
                round_ratio_median((n, code, 2), (n, code, 1))))
if summary.get((10000, "gouge", 1)):
    for n in sizes:
        if n != 10000 and summary.get((n, "gouge", 1)):
            lines.append("- gouge cost per particle-step, %s / 1e4 disks (1 thread): %.2f [%s]" % (
                tag(n), summary[(10000, "gouge", 1)] / summary[(n, "gouge", 1)],
                round_ratio_median((10000, "gouge", 1), (n, "gouge", 1))))

# Fairness: the same work per disk in every code's timed runs.
unfair = []
lines += ["", "Fairness (same work: per disk, each code's median against gouge's, at most %.0f %% apart):" % (100 * args.tolerance), ""]
for (n, code, th), w in sorted(work.items()):
    ref = work.get((n, "gouge", th))
    if code == "gouge" or not ref:
        continue
    for key in ("pairs", "contacts_start", "contacts"):
        if w[key] is None or ref[key] is None:
            unfair.append("%s %s %d thread(s): no %s" % (tag(n), code, th, key))
            continue
        d = w[key] / ref[key] - 1
        ok = abs(d) <= args.tolerance
        lines.append("- %s disks, %d thread(s), %s: %s %.3f, gouge %.3f (%+.1f %%) %s" % (
            tag(n), th, key, code, w[key], ref[key], 100 * d, "ok" if ok else "**DIFFERENT WORK**"))
        if not ok:
            unfair.append("%s %s %d thread(s): %s per disk %.3f against gouge's %.3f" % (tag(n), code, th, key, w[key], ref[key]))
c2c = [(r["round"], tag(r["size"]), r["code_name"], r["core_to_core_ns"]) for r in results if r.get("core_to_core_ns")]
if c2c:
    lines += ["", "The vCPUs' cache-line round trip just before each two-thread run (gouge_microbench, ns; "
              "78-177 and 429-578 were both seen on the AMD EPYC VM):", ""]
    lines.append("- " + ", ".join("round %d %s %s %.0f" % c for c in c2c))
lines += ["", "gouge time by engine (median run, 1 thread):", ""]
for n in sizes:
    rows = sorted([r for r in results if r["size"] == n and r["code_name"] == "gouge" and r["threads"] == 1],
                  key=lambda r: r["particle_steps_per_s"])
    if rows:
        r = rows[len(rows) // 2]
        tot = r["seconds"]
        lines.append("- %s: " % tag(n) + ", ".join("%s %.0f %%" % (e, 100 * s / tot) for e, s in r["engines"].items()))
text = "\n".join(lines) + "\n"
open(os.path.join(out, "table.md"), "w").write(text)
print(text)
if args.record and not args.summarize:
    dest = os.path.join(here, "results", args.record)
    os.makedirs(dest, exist_ok=True)
    with open(os.path.join(dest, "results.jsonl"), "w") as f:
        f.write(json.dumps({"run": about}) + "\n")
        for r in results:
            f.write(json.dumps(r) + "\n")
    open(os.path.join(dest, "table.md"), "w").write(text)
    print("bench.py: recorded in %s" % os.path.relpath(dest, root))
if unfair:
    print("bench.py: the codes did not do the same work:\n  " + "\n  ".join(unfair), file=sys.stderr)
    sys.exit(3)
