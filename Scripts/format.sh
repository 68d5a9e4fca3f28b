#!/usr/bin/env bash
# Applies the project's .clang-format (VTK's style) to every tracked C++ file, or with
# --check lists the files it would change and fails if there are any (the Style.Format test).
#   Scripts/format.sh [--check]
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
format="${CLANG_FORMAT:-clang-format-14}"
command -v "${format}" > /dev/null || { echo "format: ${format} not found (Scripts/setup.sh installs it)" >&2; exit 1; }
cd "${root}"
mapfile -t files < <(git ls-files '*.h' '*.cxx')
if [[ "${1:-}" == "--check" ]]; then
  unformatted=()
  for file in "${files[@]}"; do
    "${format}" --dry-run --Werror "${file}" > /dev/null 2>&1 || unformatted+=("${file}")
  done
  ((${#unformatted[@]} == 0)) && exit 0
  printf 'not formatted (run Scripts/format.sh): %s\n' "${unformatted[@]}" >&2
  exit 1
fi
"${format}" -i "${files[@]}"
