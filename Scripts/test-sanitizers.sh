#!/usr/bin/env bash
# Builds the ASan+UBSan configuration (Scripts/build-sanitizers.sh) and runs its tests that
# need no OpenGL and no Python: the kernel, VTK module and CLI tests and the fuzz targets.
# Any sanitizer report fails the test that made it (third-party suppressions in
# Testing/Sanitizers/).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "${root}/Scripts/build-sanitizers.sh"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=${root}/Testing/Sanitizers/ubsan.supp"
export LSAN_OPTIONS="suppressions=${root}/Testing/Sanitizers/lsan.supp"
# Left out: the tests whose inputs are benchmark-sized (100k-facet CAD meshes and scans in both
# kernels, a million primitives, ...), tens of minutes each under the sanitizers; the smaller
# tests and the fuzz targets run the same code.
heavy='TestDegenerateCorpus|TestNaryBooleanIdentities|TestTreeOptimizer|TestSceneJSON|TestLeafSize'
ctest --test-dir "${root}/build-asan" --output-on-failure -j2 -L 'kernel|vtk|fuzz' -LE 'gl|python|peers' \
  -E "${heavy}" --no-tests=error
