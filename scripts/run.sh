#!/usr/bin/env bash
# One command for a newcomer: set up, build (native + WASM) and serve the page
# (web/, with the sample gallery) on http://127.0.0.1:8080/ (PORT=N to change).
# Before the page exists it shows the CLI instead: generate a torus and diagnose it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/setup.sh
if [ -f web/index.html ]; then
  npm start   # scripts/build.sh all, then node scripts/serve.mjs
else
  bash scripts/build.sh native
  echo "web/index.html does not exist yet; showing the CLI instead:"
  build/toricut generate torus -o /tmp/x.obj
  build/toricut info /tmp/x.obj
fi
