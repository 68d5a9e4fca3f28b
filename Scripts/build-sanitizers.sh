#!/usr/bin/env bash
# Builds vtkCSG with Clang 14 under AddressSanitizer and UndefinedBehaviorSanitizer, with the
# libFuzzer targets of Testing/Fuzz, into build-asan/ (kernels, VTK modules and CLI; no Python
# wrapping, no benchmarks); running it again is incremental. Its tests:
#   Scripts/test-sanitizers.sh
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "${root}/Scripts/setup.sh"

build="${root}/build-asan"
if [[ ! -f "${build}/build.ninja" ]]; then
  # fuzzer-no-link: coverage everywhere, so that the fuzz targets see into the kernels too.
  # Recoverable, so that UBSAN_OPTIONS can suppress third-party reports; halt_on_error=1 in
  # Scripts/test-sanitizers.sh makes any other one fatal.
  sanitizers="-fsanitize=address,undefined -fno-omit-frame-pointer"
  CC=clang-14 CXX=clang++-14 cmake -S "${root}" -B "${build}" -G Ninja \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=ON \
    -DVTKCSG_FUZZING=ON -DVTKCSG_WRAP_PYTHON=OFF -DVTKCSG_BUILD_BENCHMARKS=OFF -DVTKCSG_WARNINGS_AS_ERRORS=ON \
    "-DCMAKE_C_FLAGS=${sanitizers}" "-DCMAKE_CXX_FLAGS=${sanitizers} -fsanitize=fuzzer-no-link" \
    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" \
    "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined" \
    "-DCMAKE_MODULE_LINKER_FLAGS=-fsanitize=address,undefined"
fi
cmake --build "${build}"
