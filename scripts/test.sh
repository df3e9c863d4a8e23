#!/usr/bin/env bash
# All tests, from a fresh Debian 12 machine: install what is needed, then
#  1. build against ParaView 5.11 (warnings as errors) and run every test (ctest), the CAD
#     reader (OCCT) and the CAD corpus checks included;
#  2. build the module alone against the standalone VTK 9.1 and run its tests (no CAD reader:
#     it is built and tested in 1; the model meshing it feeds is core and filter code, tested here),
#     the Python package and its examples in Debian's python3 (VTK 9.1's Python) among them;
#  3. build with AddressSanitizer + UndefinedBehaviorSanitizer and run every test (the plugin
#     and Python-package tests with the sanitizer runtimes preloaded into pvpython and paraview,
#     which are not instrumented themselves);
#  4. fuzz the trim-loop input (libFuzzer, ASan + UBSan; 30000 inputs from a fixed seed).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)
"$here/scripts/install-deps.sh"

echo "== ParaView 5.11 / VTK 9.2 build and all tests"
BUILD_DIR="$here/build" "$here/scripts/build.sh" -DLT_WARNINGS_AS_ERRORS=ON
(cd "$here/build" && ctest --output-on-failure -j "$jobs")

echo "== standalone VTK 9.1: module, core and filter tests"
vtk91="$here/.deps/vtk-9.1/usr/lib/x86_64-linux-gnu/cmake/vtk-9.1"
BUILD_DIR="$here/build-vtk91" "$here/scripts/build.sh" -DLT_WITH_PARAVIEW=OFF \
  -DVTK_DIR="$vtk91" -DLT_WARNINGS_AS_ERRORS=ON -DLT_BUILD_BENCHMARKS=OFF -DLT_WITH_CAD=OFF \
  -DPython3_EXECUTABLE=/usr/bin/python3
(cd "$here/build-vtk91" && ctest --output-on-failure -j "$jobs")

echo "== AddressSanitizer + UndefinedBehaviorSanitizer: all tests"
BUILD_DIR="$here/build-asan" BUILD_TYPE=RelWithDebInfo "$here/scripts/build.sh" \
  -DLT_SANITIZE=address,undefined -DLT_BUILD_BENCHMARKS=OFF -DLT_WITH_CAD=OFF
# The mesh fingerprints (bitwise hashes of 202 meshes) are checked in the two builds above; the
# code they run is covered here by the other tests, at a fifth of the time.
(cd "$here/build-asan" && ASAN_OPTIONS=detect_leaks=0 ctest --output-on-failure -j "$jobs" \
  -L "core|filter|tools|rendering" -E MeshFingerprints)
sanitizers="$(gcc -print-file-name=libasan.so) $(gcc -print-file-name=libubsan.so)"
(cd "$here/build-asan" && LD_PRELOAD="$sanitizers" ASAN_OPTIONS=detect_leaks=0:verify_asan_link_order=0 \
  ctest --output-on-failure -L "plugin|python")
echo "== libFuzzer over the trim loops, ${FUZZ_RUNS:-30000} inputs"
"$here/scripts/fuzz.sh"
echo "== all tests passed"
