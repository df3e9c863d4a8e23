#!/usr/bin/env bash
# The main job, from a fresh Debian 12 machine: install what is needed, build, and
# triangulate a torus trimmed by Data/disk-with-holes.vtp, writing out/torus.vtp and
# out/torus.png; then a CAD model (Data/box-with-hole.vtm, exact geometry saved from OCCT) into
# a watertight out/box-with-hole.stl.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/install-deps.sh"
"$here/scripts/build.sh"
mkdir -p "$here/out"
xvfb-run -a "$here/build/bin/lattice-triangulate" \
  --surface torus --trims "$here/Data/disk-with-holes.vtp" --normalized-trims \
  --resolution 96 64 -o "$here/out/torus.vtp" --screenshot "$here/out/torus.png" --stats
"$here/build/bin/lattice-triangulate" --input "$here/Data/box-with-hole.vtm" \
  --relative-tolerance 1e-3 -o "$here/out/box-with-hole.stl" --stats
echo "wrote $here/out/torus.vtp, $here/out/torus.png and $here/out/box-with-hole.stl"
