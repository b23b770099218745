#!/usr/bin/env bash
# validation/lib/study.py end to end on the three falling disks: a sweep of
# one-at-a-time variants, errors against each family's reference, the table
# and the work-precision plot. The errors must behave as the physics says:
# zero for the reference, growing with the damping added, shrinking as dt
# is refined (local damping makes the leapfrog first order).
set -euo pipefail
src=$1 gouge=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 "$src/validation/lib/study.py" "$src/scenes/falling_disks.yaml" --out "$work/s" --gouge "$gouge" \
  --vary engines.newton.damping=0,0.3 --vary time.dt=0.25ms,2ms --realize time.dt=1.0000001ms \
  --set output.writers=[] --set run.time=1s --window time:0.5:1 --mean kinetic_energy -j 2 > "$work/log"
test -s "$work/s/study_work_precision.png"
test -s "$work/s/study.csv"
/usr/bin/python3 - "$work/s/study.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
err = {f: {row["case"]: row["kinetic_energy_error"] for row in F["rows"]} for f, F in r["families"].items()}
d, t = err["engines.newton.damping"], err["time.dt"]
assert d["damping=0"] == 0 and 0 < d["base"] < d["damping=0.3"], d
assert t["dt=0.25ms"] == 0 and 0 < t["base"] < t["dt=2ms"], t
# dt 1 ms against 2 ms from the 0.25 ms reference: first order within 30 %
ratio = t["dt=2ms"] / t["base"]
assert 1.5 < ratio < 2.6, ratio
s = r["realization_scatter_std"]["kinetic_energy"]
assert s < 1e-3 * t["base"], s   # a 1e-7 change of dt moves the answer by round-off only
print("study selftest ok:", d, t, "first-order ratio", round(ratio, 2))
PY
