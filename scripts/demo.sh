#!/usr/bin/env bash
# The main job, from a fresh Debian 12 machine: install what is needed, build, and
# triangulate a torus trimmed by Data/disk-with-holes.vtp, writing out/torus.vtp and
# out/torus.png.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/install-deps.sh"
"$here/scripts/build.sh"
mkdir -p "$here/out"
xvfb-run -a "$here/build/bin/lattice-triangulate" \
  --surface torus --trims "$here/Data/disk-with-holes.vtp" --normalized-trims \
  --resolution 96 64 -o "$here/out/torus.vtp" --screenshot "$here/out/torus.png" --stats
echo "wrote $here/out/torus.vtp and $here/out/torus.png"
