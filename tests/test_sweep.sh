#!/bin/bash
# `gouge sweep` end to end: test_sweep.sh PART SOURCE_DIR GOUGE_BINARY
#   basic   4 cases at -j 2: all finished, index.csv, parameters in each .h5,
#           two cases at once (never three), a rerun skips all, a failing case
#           is reported and rerun once fixed
#   resume  SIGTERM to the sweep stops its children with checkpoints; the rerun
#           resumes them, and the result equals uninterrupted runs bit for bit;
#           the same for a sweep of branches (args: [--from, CKPT])
#   mpi     mpirun -np 2 ... --mpi: each rank runs its share (skipped, exit 77,
#           without mpirun); the rank arithmetic from the environment; --mpi refused without it
#   slurm   --slurm writes a job-array script (checked, and run as task 1), --dry-run, --list, --only
#   errors  bad sweep files and options: exit 2 with file:line and key
set -u
PART=$1
SRC=$(cd "$2" && pwd)
GOUGE=$(cd "$(dirname "$3")" && pwd)/$(basename "$3")
PY=/usr/bin/python3
WORK=$(mktemp -d "${TMPDIR:-/tmp}/gouge-sweep-test.XXXXXX")
[ -n "${GOUGE_KEEP_TEST_FILES:-}" ] || trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 1

fail() { echo "FAIL: $*"; exit 1; }
ok() { echo "ok: $*"; }
# Runs the python check in $1 (a file) with the remaining arguments.
pycheck() { "$PY" - "$@" || fail "python check failed (see above)"; }

# Common python helpers, prepended to every check.
cat > helpers.py <<'EOF'
import csv, glob, json, os, sys
import h5py, numpy as np
def die(msg):
    print("FAIL:", msg); sys.exit(1)
def status(outdir, name):
    with open(os.path.join(outdir, name + ".status")) as f:
        return json.load(f)
def index(outdir):
    with open(os.path.join(outdir, "index.csv"), newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]
EOF
export PYTHONPATH=$WORK

case "$PART" in

# ---------------------------------------------------------------------------
basic)
  cat > basic.yaml <<EOF
sweep: 1
scene: $SRC/scenes/falling_disks.yaml
output_dir: out/basic
set: [run.time=null, run.steps=300000, output.every=10000]
grid:
  engines.newton.damping: [0.1, 0.2, 0.3]
cases:
  - {name: moon, set: {engines.newton.damping: 0.05, engines.body_force.acceleration: [0 m/s^2, -1.62 m/s^2]}}
EOF
  "$GOUGE" sweep basic.yaml -j 2 > run1.log 2>&1
  rc=$?
  cat run1.log
  [ $rc -eq 0 ] || fail "sweep exit code $rc, expected 0"
  pycheck <<'EOF'
from helpers import *
out = "out/basic"
head, rows = index(out)
want_head = ["case", "engines.newton.damping", "engines.body_force.acceleration", "file", "status", "exit_code", "wall_seconds"]
if head != want_head: die("index header %r" % head)
names = [r[0] for r in rows]
if names != ["damping=0.1", "damping=0.2", "damping=0.3", "moon"]: die("case names/order %r" % names)
want = {"damping=0.1": (0.1, [0, -9.81]), "damping=0.2": (0.2, [0, -9.81]), "damping=0.3": (0.3, [0, -9.81]),
        "moon": (0.05, [0, -1.62])}
ke = {}
for r in rows:
    name, damp, acc, fname, st, code, wall = r
    if st != "finished" or code != "0": die("index row %r" % r)
    if fname != name + ".h5": die("file column %r" % fname)
    s = status(out, name)
    if s["state"] != "finished" or s["exit_code"] != 0 or s["attempts"] != 1 or s["resumed"]: die("status %r" % s)
    if abs(float(wall) - s["wall_seconds"]) > 0.001 or s["wall_seconds"] <= 0: die("wall_seconds %r vs %r" % (wall, s["wall_seconds"]))
    if float(damp) != want[name][0]: die("index damping of %s: %r" % (name, damp))
    if s["parameters"].get("engines.newton.damping") != damp: die("status parameters %r" % s["parameters"])
    if name == "moon" and acc != "[0 m/s^2, -1.62 m/s^2]": die("moon acceleration column %r" % acc)
    if name != "moon" and acc != "": die("grid case with an acceleration column %r" % acc)
    # The parameter as the run applied it, from the output's stored parameters.
    with h5py.File(os.path.join(out, fname), "r") as f:
        if f.attrs["status"] != "finished": die("%s: h5 status %r" % (name, f.attrs["status"]))
        d = f["parameters/engines/newton"].attrs["damping"]
        a = f["parameters/engines/body_force"].attrs["acceleration"]
        if d != want[name][0]: die("%s: stored damping %r" % (name, d))
        if not np.allclose(a, want[name][1], rtol=0, atol=1e-12): die("%s: stored acceleration %r" % (name, a))
        steps = f["series/step"][:]
        if steps[-1] != 300000: die("%s: last step %r" % (name, steps[-1]))
        if int(f.attrs["threads"]) != 1: die("threads %r" % f.attrs["threads"])
        ke[name] = f["series/kinetic_energy"][-1]
# The parameter changed the physics, not only the stored attribute.
if not (ke["damping=0.1"] > ke["damping=0.2"] > ke["damping=0.3"]): die("kinetic energy not ordered by damping: %r" % ke)
# -j 2: the first two cases ran at the same time, and never more than two.
ev = []
for n in names:
    s = status(out, n)
    ev += [(s["started_epoch"], 1), (s["ended_epoch"], -1)]
ev.sort(key=lambda e: (e[0], e[1]))
cur = peak = 0
for _, d in ev:
    cur += d; peak = max(peak, cur)
if peak != 2: die("peak number of cases at once was %d, expected 2" % peak)
print("ok: 4 cases finished; index, status files and stored parameters agree; peak concurrency 2")
EOF

  # A rerun skips every case and touches none of their files.
  stat -c '%n %Y %y' out/basic/*.h5 out/basic/*.log out/basic/*.status out/basic/*.ckpt.h5 > mtimes1
  sleep 1.1
  "$GOUGE" sweep basic.yaml -j 2 > run2.log 2>&1
  rc=$?
  cat run2.log
  [ $rc -eq 0 ] || fail "rerun exit code $rc"
  [ "$(grep -c 'finished before; skipped' run2.log)" -eq 4 ] || fail "rerun did not skip all 4 cases"
  grep -q 'started' run2.log && fail "rerun started a case"
  stat -c '%n %Y %y' out/basic/*.h5 out/basic/*.log out/basic/*.status out/basic/*.ckpt.h5 > mtimes2
  diff mtimes1 mtimes2 || fail "rerun changed files of finished cases"
  ok "rerun skipped all cases without touching their files"

  # A case that fails (an option `gouge run` does not know, which the sweep
  # passes verbatim): exit 1, status failed with the runner's exit code 2.
  cat >> basic.yaml <<'EOF'
  - {name: broken, set: {engines.newton.damping: 0.4}, args: [--no-such-option]}
EOF
  "$GOUGE" sweep basic.yaml -j 2 > run3.log 2>&1
  rc=$?
  cat run3.log
  [ $rc -eq 1 ] || fail "a failed case gave sweep exit code $rc, expected 1"
  grep -q "broken: failed (exit 2" run3.log || fail "failure not reported"
  grep -q "unknown option '--no-such-option'" run3.log || fail "the runner's error is not shown"
  [ "$(grep -c 'finished before; skipped' run3.log)" -eq 4 ] || fail "finished cases were not skipped"
  pycheck <<'EOF'
from helpers import *
s = status("out/basic", "broken")
if s["state"] != "failed" or s["exit_code"] != 2: die("broken status %r" % s)
head, rows = index("out/basic")
r = [r for r in rows if r[0] == "broken"][0]
if r[4:6] != ["failed", "2"]: die("index row %r" % r)
if [r[4] for r in rows].count("finished") != 4: die("index %r" % rows)
print("ok: the failed case is in its status file and the index")
EOF
  # Fixed, it is run again (and only it).
  sed -i 's/, args: \[--no-such-option\]//' basic.yaml
  "$GOUGE" sweep basic.yaml -j 2 > run4.log 2>&1
  rc=$?
  cat run4.log
  [ $rc -eq 0 ] || fail "fixed sweep exit code $rc"
  [ "$(grep -c 'started' run4.log)" -eq 1 ] || fail "expected exactly one case to start"
  pycheck <<'EOF'
from helpers import *
s = status("out/basic", "broken")
if s["state"] != "finished" or s["attempts"] != 2: die("broken after fix %r" % s)
with h5py.File("out/basic/broken.h5", "r") as f:
    if f["parameters/engines/newton"].attrs["damping"] != 0.4: die("damping of the rerun")
print("ok: the failed case was rerun and finished")
EOF
  ;;

# ---------------------------------------------------------------------------
resume)
  # 28 disks bouncing in a periodic box without damping: chaotic, so any
  # difference after a resume would grow and show.
  cat > box.yaml <<'EOF'
plugins: [integrator, collider, cundall_strack, body_force, packing, basic_measurements, csv_writer]
domain: {period_x: 8 mm}
time: {dt: 1 us}
particles:
  - {type: inline, group: floor, density: 1000 kg/m^3, unit: mm, blocked_dofs: xyZ,
     xyr: [[0.5, -0.6, 0.5], [1.5, -0.6, 0.5], [2.5, -0.6, 0.5], [3.5, -0.6, 0.5], [4.5, -0.6, 0.5],
           [5.5, -0.6, 0.5], [6.5, -0.6, 0.5], [7.5, -0.6, 0.5]]}
  - {type: random_disks, count: 20, x_range: [0 mm, 8 mm], y_range: [0 mm, 16 mm], r_min: 0.6 mm, r_max: 1.0 mm,
     seed: 3, density: 1000 kg/m^3}
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 1e5 N/m
    ks_ratio: 0.25
    friction: 0.5
  - type: body_force
    acceleration: [0 m/s^2, -200 m/s^2]
  - type: newton
    damping: 0
run: {steps: 10}
output: {every: 5000, snapshot_every: 100000, flush_interval: 0.2 s, measure: [{type: kinetic_energy}],
         writers: [{type: csv_series}]}
EOF
  cat > r.yaml <<'EOF'
sweep: 1
scene: box.yaml
output_dir: out/r
set: {run.steps: 600000}
grid:
  engines.cundall_strack.friction: [0.3, 0.6]
EOF
  sed 's#out/r#out/ref#' r.yaml > ref.yaml
  "$GOUGE" sweep r.yaml -j 2 > run1.log 2>&1 &
  pid=$!
  # Wait until both runs are stepping: their CSV copies of the series (flushed
  # every 0.2 s) have reached step 95000 (a header and 20 rows).
  rows() { [ -f "$1" ] && wc -l < "$1" || echo 0; }
  for _ in $(seq 300); do
    [ "$(rows "out/r/friction=0.3.csv")" -ge 21 ] && [ "$(rows "out/r/friction=0.6.csv")" -ge 21 ] && break
    sleep 0.1
  done
  kill -TERM $pid   # the sweep only: its children stop only if it forwards the signal
  wait $pid
  rc=$?
  cat run1.log
  [ $rc -eq 143 ] || fail "interrupted sweep exit code $rc, expected 143"
  grep -q "stopping 2 running case" run1.log || fail "the sweep did not report forwarding the signal"
  "$PY" - > steps.txt <<'EOF' || { cat steps.txt; fail "interrupted state"; }
from helpers import *
for n in ["friction=0.3", "friction=0.6"]:
    s = status("out/r", n)
    if s["state"] != "interrupted" or s["exit_code"] != 143: die("%s: status %r" % (n, s))
    if os.path.exists("/proc/%d" % s["pid"]): die("%s: child %d still running" % (n, s["pid"]))
    with h5py.File("out/r/%s.h5" % n, "r") as f:
        if f.attrs["status"] != "interrupted by signal 15": die("%s: h5 status %r" % (n, f.attrs["status"]))
    with h5py.File("out/r/%s.ckpt.h5" % n, "r") as f:
        step = int(f.attrs["step"])
    if not 0 < step < 600000: die("%s: checkpoint at step %d" % (n, step))
    print(n, step)
head, rows = index("out/r")
if [r[head.index("status")] for r in rows] != ["interrupted"] * 2: die("index %r" % rows)
EOF
  cat steps.txt
  ok "SIGTERM forwarded; both cases interrupted with checkpoints"

  "$GOUGE" sweep r.yaml -j 2 > run2.log 2>&1
  rc=$?
  cat run2.log
  [ $rc -eq 0 ] || fail "resumed sweep exit code $rc"
  [ "$(grep -c 'resuming' run2.log)" -eq 2 ] || fail "expected two resumed cases"
  grep -q "attempt 2, resumed from" "out/r/friction=0.3.log" || fail "the case log does not record the resume"
  "$GOUGE" sweep ref.yaml -j 2 > ref.log 2>&1 || { cat ref.log; fail "reference sweep failed"; }
  pycheck <<'EOF'
from helpers import *
ck = dict(l.split() for l in open("steps.txt"))
for n in ["friction=0.3", "friction=0.6"]:
    s = status("out/r", n)
    if s["state"] != "finished" or s["attempts"] != 2 or not s["resumed"]: die("%s: status %r" % (n, s))
    with h5py.File("out/r/%s.h5" % n, "r") as a, h5py.File("out/ref/%s.h5" % n, "r") as b:
        if int(a.attrs["resumed_at_step"]) != int(ck[n]): die("%s: resumed_at_step %r" % (n, a.attrs["resumed_at_step"]))
        if "resumed_at_step" in b.attrs: die("the reference was resumed")
        if a.attrs["status"] != "finished" or b.attrs["status"] != "finished": die("status")
        sa, sb = a["series"], b["series"]
        if sorted(sa) != sorted(sb): die("series names differ")
        for k in sa:
            x, y = sa[k][:], sb[k][:]
            if x.shape != y.shape or x.tobytes() != y.tobytes(): die("%s: series %s differs" % (n, k))
        if sorted(a["snapshots"], key=int) != sorted(b["snapshots"], key=int): die("%s: snapshot lists differ" % n)
        last = max(a["snapshots"], key=int)
        pa, pb = a["snapshots"][last]["particles"], b["snapshots"][last]["particles"]
        if a["snapshots"][last].attrs["step"] != 600000: die("last snapshot step")
        for k in pb:
            if pa[k][:].tobytes() != pb[k][:].tobytes(): die("%s: final %s differs" % (n, k))
        # Not trivially equal: the particles moved, and friction mattered.
        if np.array_equal(pb["x"][:], b["snapshots"]["0"]["particles"]["x"][:]): die("nothing moved")
        counts = (len(sb), len(pb), len(b["snapshots"]))
    print("ok: %s resumed at step %s equals the uninterrupted run bit for bit (%d series, %d particle columns, %d snapshots)"
          % ((n, ck[n]) + counts))
with h5py.File("out/ref/friction=0.3.h5", "r") as a, h5py.File("out/ref/friction=0.6.h5", "r") as b:
    if np.array_equal(a["series/kinetic_energy"][:], b["series/kinetic_energy"][:]): die("friction had no effect")
EOF

  # A sweep of branches (`args: [--from, CKPT]`): an interrupted branch is
  # resumed from its own checkpoint (gouge run takes --resume or --from, not
  # both), and ends as an uninterrupted branch does.
  "$GOUGE" run box.yaml -o base.h5 --set run.steps=50000 --quiet > base.log 2>&1 || { cat base.log; fail "base run"; }
  cat > b.yaml <<'EOF'
sweep: 1
scene: box.yaml
output_dir: out/b
args: [--from, base.ckpt.h5]
grid:
  run.steps: [450000]
EOF
  "$GOUGE" sweep b.yaml > brun1.log 2>&1 &
  pid=$!
  for _ in $(seq 300); do
    [ "$(rows "out/b/steps=450000.csv")" -ge 21 ] && break   # step 150000: 100000 steps after the branch point
    sleep 0.1
  done
  kill -TERM $pid
  wait $pid
  rc=$?
  cat brun1.log
  [ $rc -eq 143 ] || fail "interrupted branch sweep exit code $rc"
  "$GOUGE" sweep b.yaml > brun2.log 2>&1
  rc=$?
  cat brun2.log
  [ $rc -eq 0 ] || { cat "out/b/steps=450000.log"; fail "resumed branch sweep exit code $rc"; }
  grep -q "resuming" brun2.log || fail "the branch was not resumed"
  "$GOUGE" run box.yaml --from base.ckpt.h5 --set run.steps=450000 -o ref_b.h5 --quiet > ref_b.log 2>&1 || { cat ref_b.log; fail "reference branch"; }
  pycheck <<'EOF'
from helpers import *
s = status("out/b", "steps=450000")
if s["state"] != "finished" or not s["resumed"] or "--from" in s["command"]: die("branch status %r" % s)
if "--from" not in s["case_command"]: die("case_command %r" % s["case_command"])
with h5py.File("out/b/steps=450000.h5", "r") as a, h5py.File("ref_b.h5", "r") as b:
    if "branched_from" not in a.attrs or "resumed_at_step" not in a.attrs: die("attrs %r" % list(a.attrs))
    if not 50000 < int(a.attrs["resumed_at_step"]) < 450000: die("resumed at %r" % a.attrs["resumed_at_step"])
    for k in b["series"]:
        if a["series"][k][:].tobytes() != b["series"][k][:].tobytes(): die("branch: series %s differs" % k)
    la, lb = max(a["snapshots"], key=int), max(b["snapshots"], key=int)
    if la != lb or b["snapshots"][lb].attrs["step"] != 450000: die("branch snapshots")
    for k in b["snapshots"][lb]["particles"]:
        if a["snapshots"][la]["particles"][k][:].tobytes() != b["snapshots"][lb]["particles"][k][:].tobytes():
            die("branch: final %s differs" % k)
    print("ok: a branch (--from) interrupted at step %d resumed and equals the uninterrupted branch bit for bit"
          % int(a.attrs["resumed_at_step"]))
EOF
  ;;

# ---------------------------------------------------------------------------
mpi)
  cat > m.yaml <<EOF
sweep: 1
scene: $SRC/scenes/falling_disks.yaml
output_dir: out/m
grid:
  engines.newton.damping: [0.1, 0.2, 0.3, 0.4, 0.5]
EOF
  # --mpi without an MPI environment is refused.
  env -u OMPI_COMM_WORLD_RANK -u OMPI_COMM_WORLD_SIZE -u PMI_RANK -u PMI_SIZE -u PMIX_RANK -u PMIX_SIZE \
      -u SLURM_PROCID -u SLURM_NTASKS "$GOUGE" sweep m.yaml --mpi > nompi.log 2>&1
  rc=$?
  cat nompi.log
  [ $rc -eq 2 ] || fail "--mpi without a rank: exit $rc, expected 2"
  grep -q "'--mpi': no MPI rank in the environment" nompi.log || fail "no clear message"
  [ -e out/m ] && fail "--mpi without a rank created the output"
  # The share of a rank, from each environment the sweep reads.
  for envs in "OMPI_COMM_WORLD_RANK=1 OMPI_COMM_WORLD_SIZE=2" "PMI_RANK=1 PMI_SIZE=2" "SLURM_PROCID=1 SLURM_NTASKS=2"; do
    env -u OMPI_COMM_WORLD_RANK -u OMPI_COMM_WORLD_SIZE -u PMI_RANK -u PMI_SIZE -u PMIX_RANK -u PMIX_SIZE \
        -u SLURM_PROCID -u SLURM_NTASKS $envs "$GOUGE" sweep m.yaml --mpi --dry-run > share.log 2>&1 || fail "dry run with $envs"
    [ "$(grep '^# \[' share.log | cut -d' ' -f2 | tr '\n' ' ')" = "[1] [3] " ] || { cat share.log; fail "rank 1 of 2 ($envs) should take cases 1 and 3"; }
  done
  env OMPI_COMM_WORLD_RANK=0 OMPI_COMM_WORLD_SIZE=2 "$GOUGE" sweep m.yaml --mpi --dry-run > share.log 2>&1
  [ "$(grep '^# \[' share.log | cut -d' ' -f2 | tr '\n' ' ')" = "[0] [2] [4] " ] || { cat share.log; fail "rank 0 of 2 should take cases 0, 2, 4"; }
  ok "--mpi refused without a rank; shares by i % size == rank"

  if ! command -v mpirun > /dev/null; then
    echo "SKIP: mpirun is not installed (Debian package openmpi-bin); the mpirun part is not tested"
    exit 77
  fi
  extra=(--oversubscribe)
  [ "$(id -u)" -eq 0 ] && extra+=(--allow-run-as-root)
  timeout 120 mpirun "${extra[@]}" -np 2 "$GOUGE" sweep m.yaml --mpi > mpi.log 2>&1
  rc=$?
  cat mpi.log
  [ $rc -eq 0 ] || fail "mpirun sweep exit code $rc"
  pycheck <<'EOF'
from helpers import *
head, rows = index("out/m")
if len(rows) != 5 or any(r[head.index("status")] != "finished" for r in rows): die("index %r" % rows)
pids = {}
for i, r in enumerate(rows):
    s = status("out/m", r[0])
    if s["state"] != "finished" or s["index"] != i: die("status %r" % s)
    if s["ranks"] != 2 or s["rank"] != i % 2: die("case %d ran on rank %d of %d" % (i, s["rank"], s["ranks"]))
    pids.setdefault(s["rank"], set()).add(s["sweep_pid"])
    with h5py.File("out/m/%s.h5" % r[0], "r") as f:
        if abs(f["parameters/engines/newton"].attrs["damping"] - float(r[1])) > 0: die("damping of %s" % r[0])
if len(pids) != 2 or any(len(p) != 1 for p in pids.values()) or pids[0] == pids[1]: die("sweep processes per rank %r" % pids)
print("ok: mpirun -np 2: 5 cases finished, case i on rank i % 2, one sweep process per rank")
EOF
  grep -q "^\[rank 0/2\]" mpi.log && grep -q "^\[rank 1/2\]" mpi.log || fail "rank prefixes missing"
  ;;

# ---------------------------------------------------------------------------
slurm)
  cat > s.yaml <<EOF
sweep: 1
scene: $SRC/scenes/falling_disks.yaml
output_dir: out/s
threads: 2
set: [run.steps=500]
sbatch: [--time=01:00:00, --partition=short]
grid:
  engines.newton.damping: [0.1, 0.3, 0.5]
EOF
  # --dry-run prints the commands and creates nothing.
  "$GOUGE" sweep s.yaml --dry-run > dry.log 2>&1 || { cat dry.log; fail "dry run failed"; }
  cat dry.log
  [ -e out ] && fail "--dry-run created files"
  [ "$(grep -c "^$GOUGE run $SRC/scenes/falling_disks.yaml --set run.steps=500 --set engines.newton.damping=" dry.log)" -eq 3 ] ||
    fail "dry run does not show three gouge run commands"
  grep -q -- "--threads 2 -o $WORK/out/s/damping=0.3.h5 > $WORK/out/s/damping=0.3.log 2>&1" dry.log || fail "dry run: output/log/threads"
  ok "--dry-run prints the commands and runs nothing"

  "$GOUGE" sweep s.yaml --slurm > slurm.log 2>&1 || { cat slurm.log; fail "--slurm failed"; }
  cat slurm.log
  script=out/s/sweep.slurm
  [ -f $script ] || fail "no $script"
  cat $script
  for want in "#SBATCH --array=0-2" "#SBATCH --cpus-per-task=2" "#SBATCH --job-name=gouge-s" \
              "#SBATCH --output=$WORK/out/s/slurm-%A_%a.out" "#SBATCH --time=01:00:00" "#SBATCH --partition=short" \
              "cd $WORK" "exec $GOUGE sweep $WORK/s.yaml --case \$SLURM_ARRAY_TASK_ID"; do
    grep -qxF -- "$want" $script || fail "the script lacks the line: $want"
  done
  [ "$(grep -c '^#SBATCH --array' $script)" -eq 1 ] || fail "more than one --array"
  bash -n $script || fail "the script is not valid bash"
  ls out/s/*.h5 > /dev/null 2>&1 && fail "--slurm ran cases"
  "$GOUGE" sweep s.yaml --slurm --dry-run > printed.sh 2>&1 || fail "--slurm --dry-run"
  cmp printed.sh $script || fail "--slurm --dry-run differs from the written script"
  "$GOUGE" sweep s.yaml --slurm other/job.sh > /dev/null 2>&1 && cmp other/job.sh $script || fail "--slurm FILE"
  ok "--slurm writes the job-array script (and FILE, and --dry-run prints it)"

  # Run the script as Slurm runs array task 1, from another directory.
  mkdir elsewhere
  (cd elsewhere && SLURM_ARRAY_TASK_ID=1 bash "../$script") > task1.log 2>&1
  rc=$?
  cat task1.log
  [ $rc -eq 0 ] || fail "array task 1 exit code $rc"
  pycheck <<EOF
from helpers import *
head, rows = index("out/s")
st = [r[head.index("status")] for r in rows]
if st != ["pending", "finished", "pending"]: die("index statuses %r" % st)
if os.path.exists("out/s/damping=0.1.h5") or os.path.exists("out/s/damping=0.5.h5"): die("other cases ran")
with h5py.File("out/s/damping=0.3.h5", "r") as f:
    if f["parameters/engines/newton"].attrs["damping"] != 0.3 or int(f.attrs["threads"]) != 2: die("case 1 parameters")
print("ok: array task 1 ran case 1 only, with --threads 2")
EOF
  "$GOUGE" sweep s.yaml --list > list.log 2>&1 || fail "--list"
  cat list.log
  grep -Eq "^ +1  damping=0.3 +finished +0 " list.log || fail "--list does not show case 1 finished"
  grep -Eq "^ +2  damping=0.5 +pending " list.log || fail "--list does not show case 2 pending"
  # --case K out of range.
  "$GOUGE" sweep s.yaml --case 3 > c3.log 2>&1
  [ $? -eq 2 ] && grep -q "command line: '--case': case 3 does not exist: the sweep has 3 case(s), 0 to 2" c3.log || { cat c3.log; fail "--case 3"; }
  # --only PATTERN: a subset by name (any of several patterns), run and listed.
  "$GOUGE" sweep s.yaml --only 'damping=0.[15]' --list > only.log 2>&1 || { cat only.log; fail "--only --list"; }
  [ "$(grep -Ec '^ +[0-9]+  damping=' only.log)" = 2 ] && grep -Eq '^ +0  damping=0.1 ' only.log &&
    grep -Eq '^ +2  damping=0.5 ' only.log || { cat only.log; fail "--only lists the wrong cases"; }
  "$GOUGE" sweep s.yaml --only 'damping=0.5' --only 'nothing*' -j 2 > only_run.log 2>&1
  [ $? -eq 2 ] && grep -q "command line: '--only': no case of s.yaml is named like 'nothing\*'" only_run.log ||
    { cat only_run.log; fail "--only without a match"; }
  "$GOUGE" sweep s.yaml --only 'damping=0.5' -j 2 > only_run.log 2>&1 || { cat only_run.log; fail "--only run"; }
  grep -q "1 of 1 case(s) finished" only_run.log || { cat only_run.log; fail "--only ran more than its case"; }
  pycheck <<EOF
from helpers import *
head, rows = index("out/s")
st = [r[head.index("status")] for r in rows]
if st != ["pending", "finished", "finished"]: die("index statuses after --only %r" % st)
print("ok: --only ran its case only; the index lists every case")
EOF
  "$GOUGE" sweep s.yaml --only 'damping=0.1' --case 0 > oc.log 2>&1
  [ $? -eq 2 ] && grep -q "'--only': cannot be combined with --case" oc.log || { cat oc.log; fail "--only with --case"; }

  # Names: the shortest unique tail of each key; explicit names kept.
  cat > names.yaml <<EOF
sweep: 1
scene: $SRC/scenes/falling_disks.yaml
grid:
  engines.newton.damping: [0.1]
  engines.other.damping: [0.2 um/s, "[1, 2]"]
cases:
  - {set: {run.steps: 5}}
  - {name: mine, set: {run.steps: 6}}
EOF
  "$GOUGE" sweep names.yaml --list > names.log 2>&1 || { cat names.log; fail "--list names"; }
  cat names.log
  grep -q "output $WORK/out/names " names.log || fail "default output_dir out/<stem>"
  for n in "0  newton.damping=0.1,other.damping=0.2um_s " "1  newton.damping=0.1,other.damping=1_2 " "2  steps=5 " "3  mine "; do
    grep -q "^ *$n" names.log || fail "expected case $n"
  done
  ok "--list, --case range, --only and case names"
  ;;

# ---------------------------------------------------------------------------
errors)
  scene=$SRC/scenes/falling_disks.yaml
  # expect NAME EXPECTED_TEXT [gouge sweep arguments...]: exit 2, message has the text.
  expect() {
    local name=$1 want=$2
    shift 2
    "$GOUGE" sweep "$@" > "$name.log" 2>&1
    local rc=$?
    [ $rc -eq 2 ] || { cat "$name.log"; fail "$name: exit $rc, expected 2"; }
    grep -qF -- "$want" "$name.log" || { cat "$name.log"; fail "$name: message lacks: $want"; }
    echo "ok: $name: $(head -1 "$name.log")"
  }
  printf 'sweep: 1\nscene: %s\noutput_dir: out/e\ngrdi:\n  engines.newton.damping: [0.1]\n' "$scene" > unknown.yaml
  expect unknown_key "unknown.yaml:4:1: 'grdi': unknown key in sweep file; did you mean 'grid'?" unknown.yaml
  printf 'sweep: 1\nscene: nowhere.yaml\ngrid:\n  engines.newton.damping: [0.1]\n' > noscene.yaml
  expect missing_scene "noscene.yaml:2:8: 'scene': cannot open scene file 'nowhere.yaml'" noscene.yaml
  printf 'sweep: 1\ngrid:\n  engines.newton.damping: [0.1]\n' > noscenekey.yaml
  expect no_scene_key "'scene': missing required key in sweep file" noscenekey.yaml
  printf 'sweep: 1\nscene: %s\ngrid:\n  engines.newton.rolling: [0]\n  engines.newton.damping: []\n' "$scene" > empty.yaml
  expect empty_grid_list "empty.yaml:5:3: 'engines.newton.damping': empty list of values" empty.yaml
  printf 'sweep: 1\nscene: %s\ngrid:\n  engines.newton.damping: 0.1\n' "$scene" > scalar.yaml
  expect grid_not_a_list "scalar.yaml:4:27: 'engines.newton.damping': expected a list of values" scalar.yaml
  printf 'sweep: 1\nscene: %s\n' "$scene" > nocases.yaml
  expect no_cases "'grid': the sweep has no cases" nocases.yaml
  printf 'sweep: 2\nscene: %s\ngrid: {engines.newton.damping: [0.1]}\n' "$scene" > v2.yaml
  expect version "v2.yaml:1:8: 'sweep': unsupported sweep format version 2" v2.yaml
  printf 'sweep: 1\nscene: %s\ncases:\n  - {name: a, set: {run.steps: 1}}\n  - {name: a, set: {run.steps: 2}}\n' "$scene" > dup.yaml
  expect duplicate_name "dup.yaml:5:12: 'name': case name 'a' is used by cases 0 and 1" dup.yaml
  printf 'sweep: 1\nscene: %s\ncases:\n  - {name: a/b}\n' "$scene" > badname.yaml
  expect bad_name "badname.yaml:4:12: 'name': 'a/b' is not a usable case name" badname.yaml
  printf 'sweep: 1\nscene: %s\ncases:\n  - {nmae: a}\n' "$scene" > casekey.yaml
  expect case_unknown_key "casekey.yaml:4:6: 'nmae': unknown key in sweep case 0; did you mean 'name'?" casekey.yaml
  printf 'sweep: 1\nscene: %s\nargs: [-o, x.h5]\ngrid: {engines.newton.damping: [0.1]}\n' "$scene" > args.yaml
  expect own_args "args.yaml:3:8: 'args': '-o' is set by the sweep itself" args.yaml
  printf 'sweep: 1\nscene: %s\nset: [run.steps]\ngrid: {engines.newton.damping: [0.1]}\n' "$scene" > set.yaml
  expect set_syntax "set.yaml:3:7: 'set': expected key.path=value (as for --set), got 'run.steps'" set.yaml
  # Keys and values are checked against the scene before anything runs, and
  # reported at the sweep file's line.
  printf 'sweep: 1\nscene: %s\noutput_dir: out/e\ngrid:\n  engines.newton.dampnig: [0.1]\n' "$scene" > badkey.yaml
  expect grid_key_checked "badkey.yaml:5:28: 'engines.newton.dampnig': case 0 'dampnig=0.1': 'dampnig': unknown key in engine 'newton'; did you mean 'damping'?" badkey.yaml
  printf 'sweep: 1\nscene: %s\noutput_dir: out/e\ncases:\n  - name: hot\n    set:\n      engines.newton.damping: 1.5\n' "$scene" > badval.yaml
  expect value_checked "badval.yaml:7:31: 'engines.newton.damping': case 0 'hot': 'damping': '1.5' is out of bounds: expected 0 <= damping <= 1" badval.yaml
  printf 'sweep: 1\nscene: %s\noutput_dir: out/e\ngrid: {engines.newton.damping: [0.1]}\n' "$scene" > good.yaml
  expect jobs_zero "command line: '-j': expected a whole number from 1 to 1024, got '0'" good.yaml -j 0
  expect jobs_word "command line: '-j': expected a whole number from 1 to 1024, got 'two'" good.yaml -j two
  expect jobs_missing "command line: '-j': needs a value" good.yaml -j
  expect unknown_option "command line: '--bogus': unknown option of \`gouge sweep\`" good.yaml --bogus
  expect no_file "cannot open sweep file 'missing.yaml'" missing.yaml
  expect two_files "takes one sweep file, got 2" good.yaml good.yaml
  [ -e out ] && fail "a bad input started something (out/ exists)"
  # The same good file is accepted (so the checks above fail for their reason).
  "$GOUGE" sweep good.yaml --dry-run > good.log 2>&1 || { cat good.log; fail "good.yaml refused"; }
  ok "every bad input gave exit 2 with file:line and key; the good file passes"
  ;;

*)
  fail "unknown part '$PART'"
  ;;
esac
echo "PASS: sweep $PART"
