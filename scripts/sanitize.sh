#!/usr/bin/env bash
# The native test suite under AddressSanitizer + UBSan (docs/robustness.md):
# configures build-asan with -DTORICUT_SANITIZE=ON (CMakeLists.txt), builds and
# runs ctest.
#   scripts/sanitize.sh                 every test
#   scripts/sanitize.sh io_ decompose_  only the test executables whose name matches (run directly)
# Any leak, out-of-bounds access or undefined behaviour fails the test.
# TORICUT_JOBS (or JOBS; default 2) sets the build and ctest job count;
# TORICUT_ASAN_EXCLUDE, a ctest -E regex, leaves tests out of the full run.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${TORICUT_ASAN_BUILD:-$root/build-asan}"
jobs="${TORICUT_JOBS:-${JOBS:-2}}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTORICUT_SANITIZE=ON >/dev/null
pattern=""
if [ $# -gt 0 ]; then
  pattern="$(IFS='|'; echo "$*")"
  # build only the test executables that match
  targets=$(cd "$root/tests/native" && ls *_test.cpp | sed 's/\.cpp$//' | grep -E "$pattern" || true)
  [ -n "$targets" ] || { echo "no test matches '$pattern'"; exit 1; }
  cmake --build "$build" -j"$jobs" --target $targets
  status=0
  for t in $targets; do
    echo "== $t"
    "$build/tests/native/$t" --gtest_brief=1 || status=1
  done
  exit $status
else
  cmake --build "$build" -j"$jobs"
  exclude=()
  [ -z "${TORICUT_ASAN_EXCLUDE:-}" ] || exclude=(-E "$TORICUT_ASAN_EXCLUDE")
  ctest --test-dir "$build" --output-on-failure -j"$jobs" "${exclude[@]}"
fi
