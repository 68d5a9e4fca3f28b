#!/usr/bin/env bash
# Installs the dependencies, then configures (once) and builds vtkCSG into build/.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "${root}/Scripts/setup.sh"
# manifold3d, the peer of CLI.ManifoldPairsAgainstManifold3d, before configuring (the test is
# skipped without it): from PyPI, so a machine without it still builds.
bash "${root}/Testing/Benchmarks/setup_peers.sh" ||
  echo "build.sh: no peers' environment; CLI.ManifoldPairsAgainstManifold3d will be skipped" >&2

build="${root}/build"
if [[ ! -f "${build}/build.ninja" ]]; then
  cmake -S "${root}" -B "${build}" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON \
    -DVTKCSG_WARNINGS_AS_ERRORS=ON
fi
cmake --build "${build}"

# The ParaView plugin: the same modules against ParaView's own VTK, in build-paraview/.
bash "${root}/Scripts/build-paraview-plugin.sh"
