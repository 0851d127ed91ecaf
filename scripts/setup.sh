#!/usr/bin/env bash
# Idempotent set-up on Debian 12 (run as root, or as a user with sudo):
#   1. Debian packages the build and the tests need (only the missing ones;
#      `apt-get update` only when something is missing);
#   2. npm packages (`npm ci`) when node_modules is missing or older than package-lock.json;
#   3. the libcgal-demo test meshes (scripts/fetch-test-meshes.sh, cached in .cache/cgal).
# A second run on a set-up machine does nothing and takes a second or two.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

# chromium's recommended fonts and Mesa are listed explicitly (installed here with
# --no-install-recommends): the browser tests render text and WebGL headless.
# clang + libclang-rt-14-dev (libFuzzer, ASan/UBSan runtimes; only recommended
# by clang, so named here), llvm (llvm-symbolizer for readable crash stacks) and
# assimp-testmodels (seed inputs) are for scripts/fuzz.sh.
# libdraco-dev, libmeshoptimizer-dev: KHR_draco_mesh_compression and
# EXT_meshopt_compression in the native glTF reader (CMake option
# TORICUT_NATIVE_COMPRESSED_GLTF; docs/robustness.md).
packages=(cmake g++ make emscripten libeigen3-dev libboost-graph-dev libtinygltf-dev nlohmann-json3-dev libdraco-dev libmeshoptimizer-dev
          libgtest-dev chromium fonts-liberation libgl1-mesa-dri
          clang libclang-rt-14-dev llvm clang-format assimp-testmodels)
# Node.js and npm: this machine kind ships them (NodeSource build, npm bundled);
# fall back to Debian's only when a command is missing.
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg -s "$p" 2>/dev/null | grep -q '^Status: install ok installed'; then missing+=("$p"); fi
done

asRoot() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  asRoot apt-get update -qq
  asRoot env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  echo "setup: Debian packages installed"
else
  echo "setup: Debian packages present"
fi

# npm ci wipes and reinstalls node_modules; run it only when the lock file
# changed since the last install (npm records the tree in node_modules/.package-lock.json).
stamp=node_modules/.toricut-lock.sha256
want=$(sha256sum package-lock.json | cut -d' ' -f1)
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ] || [ ! -d node_modules/three ]; then
  echo "setup: npm ci"
  npm ci --no-audit --no-fund --loglevel=error
  echo "$want" >"$stamp"
else
  echo "setup: node_modules up to date"
fi

bash scripts/fetch-test-meshes.sh
echo "setup: test meshes in .cache/cgal/data/meshes ($(ls .cache/cgal/data/meshes | wc -l) files)"
