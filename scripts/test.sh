#!/usr/bin/env bash
# Sets up, builds and runs every test:
#   setup -> format check (scripts/format.sh --check) -> native build (build/) -> ctest
#   -> WASM build (build-wasm/, copied to web/wasm/)
#   -> node --test tests/node -> bench smoke -> node --test tests/web (when it holds *.test.mjs)
#   -> fuzz smoke (scripts/fuzz.sh 30: each libFuzzer harness 30 s, build-fuzz/)
#   -> sanitizers (scripts/sanitize.sh: ctest under ASan + UBSan, build-asan/)
# Every step runs even after an earlier one failed (the native tests of every
# target that built; not the Node tests of a failed WASM build, which would test
# a stale module); the exit code is non-zero if anything failed.
# Usage: scripts/test.sh [--no-setup]      Overrides: see scripts/build.sh.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
build=${TORICUT_BUILD_DIR:-build}
export TORICUT_BUILD_DIR=$build
jobs=${TORICUT_JOBS:-$(nproc)}
# ctest -E regex of tests left out of the sanitizer run (TORICUT_ASAN_EXCLUDE overrides, "" runs all).
# The 70-hole field and the engine GLB (tens of seconds natively) run in the native ctest
# step; under ASan they would take minutes and test nothing the smaller cases do not.
asanExclude="AFieldOfSeventyHoles|RealMeshAssembly.*engine_glb"
runSetup=1
for arg in "$@"; do
  case "$arg" in
    --no-setup) runSetup=0 ;;
    *) echo "usage: $0 [--no-setup]" >&2; exit 2 ;;
  esac
done

logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT
failed=()
recap=()
passed=0; failedTests=0; skipped=0
start=$SECONDS

# step NAME COMMAND...: runs it, records the outcome and its duration.
step() {
  local name=$1; shift
  local t0=$SECONDS
  echo
  echo "==== $name"
  "$@"
  local rc=$?
  local took=$((SECONDS - t0))
  if [ $rc -eq 0 ]; then recap+=("ok      $name (${took}s)"); else recap+=("FAILED  $name (${took}s, exit $rc)"); failed+=("$name"); fi
  return $rc
}

# countCtest LOG: adds the counts of ctest's "N% tests passed" line in LOG to the totals.
countCtest() {
  local line
  line=$(grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$1" | tail -1)
  if [ -n "$line" ]; then
    local failedN total
    failedN=$(sed -E 's/.* ([0-9]+) tests? failed out of ([0-9]+).*/\1/' <<<"$line")
    total=$(sed -E 's/.* failed out of ([0-9]+).*/\1/' <<<"$line")
    passed=$((passed + total - failedN)); failedTests=$((failedTests + failedN))
  fi
}

runCtest() {
  ctest --test-dir "$build" --output-on-failure -j"$jobs" 2>&1 | tee "$logs/ctest.log"
  local rc=${PIPESTATUS[0]}
  countCtest "$logs/ctest.log"
  return $rc
}

# runNode LABEL DIR: node's test runner over DIR/*.test.mjs, counts added to the totals.
runNode() {
  local label=$1 dir=$2
  node --test "$dir"/ 2>&1 | tee "$logs/$label.log"
  local rc=${PIPESTATUS[0]}
  local n
  n=$(grep -E '^# pass [0-9]+' "$logs/$label.log" | tail -1 | awk '{print $3}'); passed=$((passed + ${n:-0}))
  n=$(grep -E '^# fail [0-9]+' "$logs/$label.log" | tail -1 | awk '{print $3}'); failedTests=$((failedTests + ${n:-0}))
  n=$(grep -E '^# cancelled [0-9]+' "$logs/$label.log" | tail -1 | awk '{print $3}'); failedTests=$((failedTests + ${n:-0}))
  n=$(grep -E '^# skipped [0-9]+' "$logs/$label.log" | tail -1 | awk '{print $3}'); skipped=$((skipped + ${n:-0}))
  return $rc
}

if [ $runSetup -eq 1 ]; then
  step "setup" bash scripts/setup.sh || { echo "setup failed: cannot build or test" >&2; exit 1; }
fi

# The C++ sources as .clang-format has them (scripts/format.sh applies it).
step "format" bash scripts/format.sh --check

# A failed native build still runs the tests of every target that did build
# (make -k); the failed build alone makes the run fail.
step "native build" env TORICUT_KEEP_GOING=1 bash scripts/build.sh native
if [ -f "$build/CTestTestfile.cmake" ]; then
  step "ctest" runCtest
else
  recap+=("SKIPPED ctest (no native build)")
fi

if step "wasm build" bash scripts/build.sh wasm; then
  step "node tests" runNode node tests/node
else
  recap+=("SKIPPED node tests (wasm build failed)")
fi

# Benchmarks are not tests, but a tiny case keeps the bench command from rotting.
if [ -x "$build/toricut" ] && [ -f web/wasm/toricut_core.js ]; then
  step "bench smoke" node scripts/bench.mjs --quick
fi

if compgen -G "tests/web/*.test.mjs" >/dev/null; then
  step "web tests" runNode web tests/web
else
  recap+=("none    web tests (no tests/web/*.test.mjs yet)")
fi

# Robustness (docs/robustness.md): every libFuzzer harness for 30 s
# (clang, build-fuzz/; TORICUT_FUZZ_SECONDS overrides), then the native tests
# under ASan + UBSan (build-asan/; their counts are added to the totals).
runFuzzSmoke() {
  TORICUT_JOBS=$jobs bash scripts/fuzz.sh "${TORICUT_FUZZ_SECONDS:-30}" 2>&1 | tee "$logs/fuzz.log"
  return "${PIPESTATUS[0]}"
}
runSanitizers() {
  TORICUT_JOBS=$jobs TORICUT_ASAN_EXCLUDE=${TORICUT_ASAN_EXCLUDE-$asanExclude} bash scripts/sanitize.sh 2>&1 |
    tee "$logs/asan.log"
  local rc=${PIPESTATUS[0]}
  countCtest "$logs/asan.log"
  return $rc
}
step "fuzz smoke" runFuzzSmoke
step "sanitizers" runSanitizers

echo
echo "==== summary ($((SECONDS - start))s)"
for line in "${recap[@]}"; do echo "  $line"; done
[ -f "$logs/ctest.log" ] && grep -E '^[0-9]+% tests passed' "$logs/ctest.log" | sed 's/^/  ctest: /'
[ -f "$logs/asan.log" ] && grep -E '^[0-9]+% tests passed' "$logs/asan.log" | sed 's/^/  sanitizers ctest: /'
[ -f "$logs/fuzz.log" ] && echo "  fuzz smoke: $(grep -cE '^== fuzz_' "$logs/fuzz.log") harnesses, $(awk '/^stat::number_of_executed_units/ {n += $2} END {print n + 0}' "$logs/fuzz.log") executions"
for label in node web; do
  if [ -f "$logs/$label.log" ]; then
    echo "  node --test tests/$label: $(grep -E '^# (tests|pass|fail|skipped) ' "$logs/$label.log" | tr '\n' ' ')"
  fi
done
echo "total: $passed passed, $failedTests failed, $skipped skipped"
if [ ${#failed[@]} -gt 0 ]; then
  echo "FAILED: ${failed[*]}"
  exit 1
fi
exit 0
