#!/usr/bin/env bash
# Creates the Python environment of the benchmark's peer (manifold3d), idempotently.
# Uses the python3 on PATH (not Debian's /usr/bin/python3, which is kept for VTK).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
venv="${root}/build/peers-venv"
if [[ ! -x "${venv}/bin/python" ]]; then
  python3 -m venv "${venv}"
fi
"${venv}/bin/python" -m pip install --quiet --disable-pip-version-check manifold3d==4.0.0 numpy
"${venv}/bin/python" -c "from importlib.metadata import version as v; print('manifold3d', v('manifold3d'), 'numpy', v('numpy'))"
