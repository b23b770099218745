#!/usr/bin/env bash
# The sanitizer job (issue P8): builds gouge with clang and
# -fsanitize=address,undefined (every error halts, leaks included) in
# ./build-san, the libFuzzer targets with it (coverage-instrumented, see
# scripts/fuzz.sh), and runs the test suite there. Run after
# scripts/setup.sh (which installs the other dependencies); CI runs it
# after the main tests.
#
#   bash scripts/sanitize.sh               # build + test
#   bash scripts/sanitize.sh --build-only  # build (scripts/fuzz.sh)
#
# Left out of the sanitized suite, with the reason:
#   yade_parity, bench_smoke   their time is YADE's and LAMMPS's, not gouge's
#   morgan2002_quick           ~65 s in Release, ~10 min instrumented; the same
#                              code paths (walls, healing, branches, sweeps)
#                              run in test_branch, test_contact_memory and sweep_*
#   restart_matrix             ~40 runs of the 2000-disk layer; the sanitized
#                              suite resumes and branches in test_output,
#                              test_branch, test_runner and sweep_resume
#   hertz_mindlin_example      a timing comparison of two laws, which says
#                              nothing instrumented (563 s of the sanitized
#                              suite's 1523 on the AMD EPYC machine, which
#                              put CI over 40 minutes); the example plugin's
#                              build, loading and physics run in the main suite
#   shear_layer_no_rolling,    the 2000-disk layer sheared to 25 % strain, for
#   shear_layer_free_rolling   its friction band: ~340 s each instrumented (CI
#                              at 2381 s of its 2400 on the AMD EPYC machine);
#                              the same layer and walls run for fewer steps in
#                              test_servo, test_collider, test_determinism and
#                              test_extreme, the rolling settings in
#                              test_contact_physics and test_damping_frame
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/apt_install.sh
apt_install clang libclang-rt-14-dev   # libFuzzer's and the sanitizers' runtimes
build=${GOUGE_SAN_BUILD_DIR:-build-san}
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DGOUGE_SANITIZE=address,undefined,fuzzer-no-link -DGOUGE_BUILD_FUZZERS=ON -DGOUGE_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j"$(nproc)"
[ "${1:-}" = "--build-only" ] && exit 0
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" -E '^(yade_parity|bench_smoke|morgan2002_quick|restart_matrix|hertz_mindlin_example|shear_layer_no_rolling|shear_layer_free_rolling)$'
