#!/usr/bin/env bash
# Installs every Debian bookworm package vtkCSG needs; does nothing when all are present.
set -euo pipefail

packages=(
  cmake ninja-build g++
  libvtk9-dev python3-vtk9
  libtbb-dev libglu1-mesa-dev
  libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev
  libpolyclipping-dev                  # Clipper: OpenSCAD's 2D shapes, as OpenSCAD does them
  libharfbuzz-dev libfreetype-dev libfontconfig-dev  # text(), with the libraries OpenSCAD uses
  fonts-liberation2                    # and its default font, Liberation Sans
  nlohmann-json3-dev
  libopencv-dev
  libopenvdb-dev libboost-iostreams-dev  # Debian's FindOpenVDB.cmake also asks for Boost.Iostreams
  libpcl-dev                           # point clouds: PCD I/O (vtkcsg crop)
  python3-numpy python3-venv           # Install.Coexist: a venv of Debian's python3
  xvfb xauth
  libegl-dev libopengl-dev libx11-dev  # csgEglBenchmark (headless EGL), vtkcsg's display check
  libopencsg-dev libglew-dev           # the OpenCSG peer of csgRayTracingBenchmark
  clang-14 libfuzzer-14-dev libclang-rt-14-dev  # the sanitizer build and its fuzz targets
  clang-format-14                      # Scripts/format.sh, the Style.Format test
  openscad                             # evaluates .scad programs (vtkCSGTreeReader); benchmark peer
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "${package}" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("${package}")
  fi
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

sudo=()
if ((EUID != 0)); then
  sudo=(sudo)
fi
echo "setup: installing ${missing[*]}"
"${sudo[@]}" apt-get update
DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
