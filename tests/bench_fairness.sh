#!/usr/bin/env bash
# The benchmark's fairness check can fail: bench.py --summarize on two
# made-up records of one 1e3-disk layer, gouge and LAMMPS, the same except
# LAMMPS's touching contacts at the end of its timed run: 2 % fewer passes
# (exit 0, "ok"), 20 % fewer is "DIFFERENT WORK" (exit 3, naming the code).
#   bench_fairness.sh SOURCE_DIR
set -euo pipefail
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
record() {  # record FILE LAMMPS_CONTACTS
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
path, lammps_contacts = sys.argv[1], int(sys.argv[2])
about = {"date": "2026-12-17 00:00:00 UTC", "cpu": "test", "cores": 2, "repository_commit": "test",
         "gouge_build_commit": "test", "gouge_simd": "test", "command": "bench_fairness.sh"}
rows = []
for k in range(3):
    for code, contacts in (("gouge", 1440), ("lammps", lammps_contacts)):
        rows.append({"code": code, "code_name": code, "size": 1000, "round": k, "threads": 1, "particles": 969,
                     "steps": 1000, "seconds": 1.0, "particle_steps_per_s": 969e3, "pairs": 2350,
                     "contacts_start": 1430, "contacts": contacts, "engines": {}, "peak_rss_bytes": 2e7})
with open(path, "w") as f:
    f.write(json.dumps({"run": about}) + "\n")
    for r in rows:
        f.write(json.dumps(r) + "\n")
PY
}
record "$tmp/same.jsonl" 1411
record "$tmp/unequal.jsonl" 1152
/usr/bin/python3 "$src/validation/bench/bench.py" --summarize "$tmp/same.jsonl" --out "$tmp/a" > "$tmp/a.log" 2>&1 ||
  { echo "bench_fairness: 2 % apart was refused"; cat "$tmp/a.log"; exit 1; }
grep -q "contacts: lammps 1.456, gouge 1.486 (-2.0 %) ok" "$tmp/a/table.md" ||
  { echo "bench_fairness: no passed line for 2 % apart"; cat "$tmp/a/table.md"; exit 1; }
set +e
/usr/bin/python3 "$src/validation/bench/bench.py" --summarize "$tmp/unequal.jsonl" --out "$tmp/b" > "$tmp/b.log" 2>&1
rc=$?
set -e
[ $rc -eq 3 ] || { echo "bench_fairness: 20 % apart gave exit $rc, not 3"; cat "$tmp/b.log"; exit 1; }
grep -q "contacts: lammps 1.189, gouge 1.486 (-20.0 %) \*\*DIFFERENT WORK\*\*" "$tmp/b/table.md" ||
  { echo "bench_fairness: no DIFFERENT WORK line"; cat "$tmp/b/table.md"; exit 1; }
grep -q "1e3 lammps 1 thread(s): contacts per disk 1.189 against gouge's 1.486" "$tmp/b.log" ||
  { echo "bench_fairness: the refusal does not name the code"; cat "$tmp/b.log"; exit 1; }
echo "bench_fairness: 2 % apart passes, 20 % apart refused (exit 3)"
