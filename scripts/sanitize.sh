#!/usr/bin/env bash
# The AddressSanitizer + UndefinedBehaviorSanitizer job (issue P8): builds
# gouge with -fsanitize=address,undefined (every error halts) in
# ./build-asan and runs the test suite there. Run after scripts/setup.sh
# (which installs the dependencies); CI runs it after the main tests.
#
#   bash scripts/sanitize.sh
#
# Left out, with the reason:
#   yade_parity, bench_smoke   their time is YADE's and LAMMPS's, not gouge's
#   morgan2002_quick           ~65 s in Release, ~10 min instrumented; the same
#                              code paths (walls, healing, branches, sweeps)
#                              run in test_branch, test_contact_memory and sweep_*
set -euo pipefail
cd "$(dirname "$0")/.."
build=${GOUGE_ASAN_BUILD_DIR:-build-asan}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGOUGE_SANITIZE=address,undefined \
      -DGOUGE_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j"$(nproc)"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" -E '^(yade_parity|bench_smoke|morgan2002_quick)$'
