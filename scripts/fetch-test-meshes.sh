#!/usr/bin/env bash
# Real meshes for the tests: Debian's libcgal-demo ships data/meshes/*.off
# (genus 1..133, boundaries, non-manifold and badly oriented ones). Fetched
# with apt-get download (no install needed) and cached in .cache/cgal.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dest=$root/.cache/cgal
if [ -f "$dest/data/meshes/cheese.off" ]; then exit 0; fi
mkdir -p "$dest/deb"
cd "$dest/deb"
if ! ls libcgal-demo_*.deb >/dev/null 2>&1; then
  apt-get download libcgal-demo >/dev/null 2>&1 || { apt-get update -qq && apt-get download libcgal-demo; }
fi
rm -rf x && mkdir x && dpkg -x libcgal-demo_*.deb x
tar -xzf x/usr/share/doc/libcgal-dev/data.tar.gz -C "$dest" data/meshes
rm -rf x
echo "libcgal-demo meshes in $dest/data/meshes"
