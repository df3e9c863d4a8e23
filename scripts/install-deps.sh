#!/usr/bin/env bash
# Installs everything the build and the tests need on a fresh Debian 12 machine.
# Idempotent: packages already present are skipped by apt; the private VTK 9.1 prefix is
# unpacked once. Run as root (or with sudo available).
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

# ParaView 5.11 (bundled VTK 9.2) and every third-party package its CMake config looks for.
packages=(
  cmake g++ clang clang-format libclang-rt-14-dev googletest libgtest-dev libbenchmark-dev
  xvfb xauth
  paraview paraview-dev python3-paraview
  libopenmpi-dev mpi-default-dev libutfcpp-dev libdouble-conversion-dev liblz4-dev libexpat1-dev
  zlib1g-dev libglew-dev libx11-dev libhdf5-mpi-dev libnetcdf-dev python3-mpi4py qtbase5-dev
  libqt5svg5-dev libqt5opengl5-dev qttools5-dev libeigen3-dev libxt-dev libjsoncpp-dev libpugixml-dev
  libprotobuf-dev protobuf-compiler libcgns-dev libfreetype-dev libpng-dev libjpeg-dev libtiff-dev
  liblzma-dev libxml2-dev libgl2ps-dev libogg-dev libtheora-dev libexodusii-dev libfmt-dev
  libcli11-dev nlohmann-json3-dev default-libmysqlclient-dev libavcodec-dev libavformat-dev
  libavutil-dev libswscale-dev libgdal-dev libproj-dev libpq-dev libtbb-dev
  libnetcdf-cxx-legacy-dev libxss-dev libxft-dev libglu1-mesa-dev libgl1-mesa-dev
  # Open CASCADE 7.6 for the CAD reader (IO/CAD): STEP, IGES, BREP, shape healing, XCAF.
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev
  libocct-data-exchange-dev libocct-ocaf-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${#missing[@]} Debian packages"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Standalone VTK 9.1 (libvtk9-dev) conflicts with python3-paraview through python3-vtk9, so it
# is unpacked into a private prefix instead of installed (see README, "Building against VTK 9.1").
vtk91_prefix="${VTK91_PREFIX:-$here/.deps/vtk-9.1}"
if [ "${WITH_VTK91:-1}" = "1" ] && [ ! -f "$vtk91_prefix/.unpacked" ]; then
  echo "install-deps: unpacking VTK 9.1 into $vtk91_prefix"
  mkdir -p "$vtk91_prefix/debs"
  (cd "$vtk91_prefix/debs" && apt-get download libvtk9-dev libvtk9.1 vtk9 python3-vtk9 >/dev/null)
  for deb in "$vtk91_prefix"/debs/*.deb; do dpkg -x "$deb" "$vtk91_prefix"; done
  rm -rf "$vtk91_prefix/debs"
  touch "$vtk91_prefix/.unpacked"
fi
echo "install-deps: done"
