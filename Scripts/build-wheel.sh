#!/usr/bin/env bash
# Builds the wheel of the pip package (pyproject.toml: the VTK-free kernels as `vtkcsg`) with
# the python3 on PATH, and makes it self-contained with auditwheel repair (the libraries it
# links, oneTBB among them, copied in; the manylinux tag of this glibc):
#   Scripts/build-wheel.sh [OUT]      (default wheelhouse/; prints the wheel's path)
# Its tools live in a venv of their own (WHEEL_VENV, default build/wheel-venv).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$(mkdir -p "${1:-${root}/wheelhouse}" && cd "${1:-${root}/wheelhouse}" && pwd)"
venv="${WHEEL_VENV:-${root}/build/wheel-venv}"
if [[ ! -x "${venv}/bin/python" ]]; then
  python3 -m venv "${venv}"
fi
pip=("${venv}/bin/python" -m pip --disable-pip-version-check)
"${pip[@]}" install --quiet auditwheel patchelf
rm -rf "${out}/raw" "${out}"/vtkcsg-*.whl
"${pip[@]}" wheel --quiet --no-deps "${root}" -w "${out}/raw"
PATH="${venv}/bin:${PATH}" "${venv}/bin/auditwheel" repair --wheel-dir "${out}" "${out}"/raw/vtkcsg-*.whl \
  > "${out}/auditwheel.log" 2>&1 || { cat "${out}/auditwheel.log" >&2; exit 1; }
rm -rf "${out}/raw"
ls "${out}"/vtkcsg-*manylinux*.whl
