#!/usr/bin/env bash
# The fuzzers (issue P8): builds the libFuzzer targets of tests/fuzz with
# clang, ASan and UBSan in ./build-san (the tree scripts/sanitize.sh tests),
# then runs each for a fixed time from a seed corpus taken from the
# repository, after replaying every input that once crashed it
# (tests/fuzz/regressions/<target>/, committed with the fix).
#
#   bash scripts/fuzz.sh            # 45 s per target (CI)
#   FUZZ_SECONDS=3600 bash scripts/fuzz.sh   # a longer hunt
#
# A finding stops its target, leaves the input in build-san/fuzz/<target>/
# (crash-*, timeout-*, oom-*) and fails the script. Reproduce one with
#   build-san/bin/<target> build-san/fuzz/<target>/crash-...
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${GOUGE_SAN_BUILD_DIR:-build-san}
seconds=${FUZZ_SECONDS:-45}
bash scripts/sanitize.sh --build-only
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

# Seed corpora from the repository.
seed() {  # seed TARGET: prints the seed directory, filled
  local d=$build/fuzz/$1/seeds
  rm -rf "$d"; mkdir -p "$d"
  case $1 in
    fuzz_scene)
      for f in scenes/*.yaml scenes/*/*.yaml; do cp "$f" "$d/$(echo "$f" | tr / _)"; done ;;
    fuzz_packing)  # the first lines of each packing (libFuzzer's -max_len bounds an input)
      for f in scenes/packings/*.txt scenes/morgan2002/packings/*.txt; do head -40 "$f" > "$d/$(echo "$f" | tr / _)"; done ;;
    fuzz_set) cp tests/fuzz/seeds/set/* "$d/" ;;
    fuzz_checkpoint) cp tests/fuzz/seeds/checkpoint/* "$d/" ;;
  esac
  echo "$d"
}

status=0
for target in fuzz_scene fuzz_set fuzz_packing fuzz_checkpoint; do
  work=$build/fuzz/$target
  mkdir -p "$work/corpus"
  bin=$root/$build/bin/$target
  reg=tests/fuzz/regressions/$target
  if [ -d "$reg" ] && [ -n "$(ls -A "$reg")" ]; then
    echo "fuzz: $target: replaying $(ls "$reg" | wc -l) regression input(s)"
    "$bin" -runs=0 "$reg"/* >"$work/regressions.log" 2>&1 || { echo "fuzz: $target: a regression input fails again:"; tail -30 "$work/regressions.log"; status=1; continue; }
  fi
  seeds=$(seed $target)
  echo "fuzz: $target: ${seconds} s"
  if (cd "$work" && "$bin" -max_total_time="$seconds" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 corpus "$root/$seeds" >run.log 2>&1); then
    grep -E "^(Done|stat::number_of_executed_units|stat::new_units_added)" "$work/run.log" | sed "s/^/fuzz: $target: /"
  else
    echo "fuzz: $target: FINDING (input in $work):"
    grep -A25 -E "ERROR|deadly|Timeout|out-of-memory" "$work/run.log" | head -40
    status=1
  fi
done
exit $status
