#!/usr/bin/env bash
# Builds toricut.  Usage: scripts/build.sh [native|wasm|all]   (default: all)
#   native: Release build into build/ (CLI `build/toricut`, libraries, tests)
#   wasm:   emscripten Release build into build-wasm/ (target toricut_wasm), then
#           copies toricut_core.js + toricut_core.wasm into web/wasm/
# Overrides: TORICUT_BUILD_DIR, TORICUT_WASM_BUILD_DIR, TORICUT_JOBS, TORICUT_KEEP_GOING=1.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
what=${1:-all}
build=${TORICUT_BUILD_DIR:-build}
buildWasm=${TORICUT_WASM_BUILD_DIR:-build-wasm}
jobs=${TORICUT_JOBS:-$(nproc)}

buildNative() {
  echo "== native build ($build)"
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
  # TORICUT_KEEP_GOING=1 (scripts/test.sh): build every target that can be
  # built, so one broken test file does not hide the results of all the others.
  if [ "${TORICUT_KEEP_GOING:-0}" = 1 ]; then
    cmake --build "$build" -j"$jobs" -- -k
  else
    cmake --build "$build" -j"$jobs"
  fi
}

buildWasmModule() {
  echo "== wasm build ($buildWasm)"
  # Debian's emscripten 3.1.6 runs its JS optimiser under the system node and
  # needs the Debian-packaged acorn (else "Cannot find module 'acorn'" at -O2+).
  export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}
  emcmake cmake -S . -B "$buildWasm" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$buildWasm" --target toricut_wasm -j"$jobs"
  mkdir -p web/wasm
  cp "$buildWasm/wasm/toricut_core.js" "$buildWasm/wasm/toricut_core.wasm" web/wasm/
  echo "copied toricut_core.js + toricut_core.wasm to web/wasm/"
}

case "$what" in
  native) buildNative ;;
  wasm) buildWasmModule ;;
  all) buildNative; buildWasmModule ;;
  *) echo "usage: $0 [native|wasm|all]" >&2; exit 2 ;;
esac
