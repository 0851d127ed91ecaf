#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz) with clang + ASan + UBSan in
# build-fuzz and runs each for N seconds (default 30), one at a time (single process).
#   scripts/fuzz.sh [seconds] [harness ...]     e.g. scripts/fuzz.sh 600 read_ply
# Harnesses: read_obj read_gltf read_glb read_ply read_stl read_off api.
# Seeds: tests/corpus (the malformed corpus and regression inputs), small files
# of Debian's assimp-testmodels and a few libcgal-demo .off meshes when present.
# The growing corpus lives in build-fuzz/corpus/<harness>; crashes are written
# to build-fuzz/crashes/<harness>/ and the script exits non-zero if any harness
# found one. TORICUT_JOBS (default 2) sets the build's job count; the fuzzing
# itself is always one process.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-30}"
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(read_obj read_gltf read_glb read_ply read_stl read_off api)
build="${TORICUT_FUZZ_BUILD:-$root/build-fuzz}"
clangxx="${CLANGXX:-$(command -v clang++ || command -v clang++-14)}"

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$clangxx" \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DBUILD_TESTING=OFF -DTORICUT_FUZZ=ON >/dev/null
cmake --build "$build" -j"${TORICUT_JOBS:-2}" --target $(printf 'fuzz_%s ' "${harnesses[@]}")

assimp=/usr/share/assimp-testmodels
[ -d "$assimp" ] || assimp="$(dpkg -L assimp-testmodels 2>/dev/null | grep -m1 -E '/models$' || true)"
cgal="${TORICUT_CGAL_MESHES:-$root/.cache/cgal/data/meshes}"

# seed <harness> <dir>: small files whose extension fits the harness.
seed() {
  local h="$1" dir="$2" pattern
  case "$h" in
    read_obj) pattern='obj' ;; read_gltf) pattern='gltf' ;; read_glb) pattern='glb' ;;
    read_ply) pattern='ply' ;; read_stl) pattern='stl' ;; read_off) pattern='off' ;;
    api) pattern='obj|ply|stl|off|gltf|glb' ;;
  esac
  local limit=$([ "$h" = api ] && echo 4000 || echo 200000)
  local sources=("$root/tests/corpus")
  if [ -n "$assimp" ]; then sources+=("$assimp"); fi
  if [ "$h" = read_off ] || [ "$h" = api ]; then sources+=("$cgal"); fi
  for src in "${sources[@]}"; do
    [ -d "$src" ] || continue
    { find -L "$src" -type f -size -"${limit}"c 2>/dev/null | grep -iE "\.($pattern)$" || true; } | sort | head -300 |
      while read -r f; do
        if [ "$h" = api ]; then  # the api harness takes the format from the first byte
          case "${f,,}" in *.obj) b=0 ;; *.ply) b=1 ;; *.stl) b=2 ;; *.off) b=3 ;; *.gltf) b=4 ;; *.glb) b=5 ;; esac
          { printf "\\x0$b"; cat "$f"; } > "$dir/seed-$(printf '%s' "$f" | md5sum | cut -c1-16)"
        else
          cp "$f" "$dir/seed-$(printf '%s' "$f" | md5sum | cut -c1-16)"
        fi
      done
  done
}

status=0
for h in "${harnesses[@]}"; do
  corpus="$build/corpus/$h"; crashes="$build/crashes/$h"
  mkdir -p "$corpus" "$crashes"
  seed "$h" "$corpus"
  echo "== fuzz_$h: ${seconds}s, $(ls "$corpus" | wc -l) corpus files"
  set +e
  "$build/tests/fuzz/fuzz_$h" "$corpus" -max_total_time="$seconds" -rss_limit_mb=2560 \
    -timeout=20 -max_len=$([ "$h" = api ] && echo 4097 || echo 65536) -artifact_prefix="$crashes/" -print_final_stats=1 \
    2>"$build/fuzz_$h.log"
  rc=$?
  set -e
  grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb' "$build/fuzz_$h.log" || true
  if [ $rc -ne 0 ]; then
    echo "!! fuzz_$h failed (rc $rc), see $build/fuzz_$h.log and $crashes"; status=1
    grep -m3 -E 'ERROR|SUMMARY|runtime error' "$build/fuzz_$h.log" || true
  fi
done
exit $status
