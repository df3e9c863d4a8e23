#!/bin/sh
# Makes the small CAD sample Data/box-with-hole.vtm and its folder of pieces Data/box-with-hole/:
# the exact geometry (model format, docs/model-format.md) of the 4 x 4 x 2 box with a radius 0.8
# hole that Testing/CAD's generator writes as box-with-hole.brep (7 faces: 6 planes and the
# cylinder, with a seam). It meshes without OCCT (Testing/Rendering's CAD image test uses it).
# Needs a build with OCCT: make-cad-models and lattice-triangulate in BUILD/bin.
#   usage: Data/make_cad_sample.sh [BUILD]      (default: the build folder next to Data/)
set -eu
data=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$data/../build}" && pwd)
for tool in make-cad-models lattice-triangulate; do
  if [ ! -x "$build/bin/$tool" ]; then
    echo "make_cad_sample.sh: no $build/bin/$tool (build the project with OCCT first)" >&2
    exit 1
  fi
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/bin/make-cad-models" "$tmp"
rm -rf "$data/box-with-hole" "$data/box-with-hole.vtm"
# Run in the temporary folder so that the model's SourceFile field is the bare file name.
(cd "$tmp" && "$build/bin/lattice-triangulate" --input box-with-hole.brep \
  --save-geometry "$data/box-with-hole.vtm")
du -sh "$data/box-with-hole.vtm" "$data/box-with-hole"
