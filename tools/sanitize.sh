#!/usr/bin/env bash
# Builds ocpaudit with AddressSanitizer and UndefinedBehaviorSanitizer (gcc)
# in BUILD_DIR (default build-asan) and runs the default test set under them:
# ctest -LE 'slow|slurm', the test-command's selection (README.md).
#
# Usage: tools/sanitize.sh [BUILD_DIR] [extra ctest arguments ...]
#   JOBS (default 2) builds and tests in parallel; NICE (default 10) is the niceness;
#   TARGETS (default: all) the targets to build, for a partial run, e.g.
#   TARGETS=test_importers tools/sanitize.sh build-asan -R 'sandbox|codec|fuzz_regressions'.
#   TIMEOUT_SCALE (default 10) multiplies every test's TIMEOUT (OCPAUDIT_TEST_TIMEOUT_SCALE).
# Exit status: ctest's.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-asan}
[ $# -gt 0 ] && shift
jobs=${JOBS:-2}
nice=${NICE:-10}

# NOTE: -fno-sanitize-recover: UB fails the test it happens in, not a line in a
# log. -O1 -g: readable stacks at a cost in speed the suite can bear.
# NOTE: TIMEOUT_SCALE: the suite runs 7 to 30 times slower under the
# sanitizers (root CMakeLists.txt, OCPAUDIT_TEST_TIMEOUT_SCALE); each TIMEOUT
# is a hang guard at normal speed, so it is scaled, never removed.
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -O1 -g"
nice -n "$nice" cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS_RELEASE="$flags -DNDEBUG" -DCMAKE_C_FLAGS_RELEASE="$flags -DNDEBUG" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DOCPAUDIT_BUILD_BENCHMARKS=OFF -DOCPAUDIT_TEST_TIMEOUT_SCALE="${TIMEOUT_SCALE:-10}" \
  ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER}
targets=()
for t in ${TARGETS:-}; do targets+=(--target "$t"); done
nice -n "$nice" cmake --build "$build" -j"$jobs" "${targets[@]}"

# NOTE: allocator_may_return_null: an allocation beyond the sandbox's memory
# limit must come back as std::bad_alloc ("ran out of memory"), as it does
# without ASan, not as ASan's own out-of-memory abort.
export ASAN_OPTIONS=${ASAN_OPTIONS:-allocator_may_return_null=1:detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
nice -n "$nice" ctest --test-dir "$build" --output-on-failure -j"$jobs" -LE 'slow|slurm' "$@"
