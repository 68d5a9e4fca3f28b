#!/usr/bin/env bash
# Runs the libFuzzer targets of the sanitizer build (Scripts/build-sanitizers.sh) for as long
# as asked, each on its own corpus (build-asan/Testing/Fuzz/Corpus/<name>, seeded from
# Testing/Data/Fuzz/<name>); a crash leaves crash-* beside the corpus and stops that target.
#   Scripts/fuzz.sh [--seconds S | --runs N] [-flag=value...] [NAME...]
# names: Expression Boolean SceneJSON OpenSCAD Cameras MeshFile CloudFile (default all);
# -flag=value goes to libFuzzer as it is, e.g. -entropic=0, whose scheduling costs the Boolean
# target more than half its time (its many rare features), or -fork=2.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${root}/build-asan"
limit=(-max_total_time=60)
names=()
flags=()
while (($#)); do
  case "$1" in
    --seconds) limit=("-max_total_time=$2"); shift 2 ;;
    --runs) limit=("-runs=$2"); shift 2 ;;
    -*=*) flags+=("$1"); shift ;;
    *) names+=("$1"); shift ;;
  esac
done
((${#names[@]})) || names=(Expression Boolean SceneJSON OpenSCAD Cameras MeshFile CloudFile)

# As in Scripts/test-sanitizers.sh: any UBSan report is fatal, third-party ones suppressed.
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=${root}/Testing/Sanitizers/ubsan.supp"
# LeakSanitizer matches its suppressions on full stacks, which need the slow unwinder at every
# malloc (five times slower); long runs that set ASAN_OPTIONS=detect_leaks=0 keep the fast one.
unwind=":fast_unwind_on_malloc=0"
[[ "${ASAN_OPTIONS:-}" == *detect_leaks=0* ]] && unwind=""
export LSAN_OPTIONS="suppressions=${root}/Testing/Sanitizers/lsan.supp${unwind}"
status=0
for name in "${names[@]}"; do
  target="${build}/bin/csgFuzz${name}"
  [[ -x "${target}" ]] || { echo "fuzz: ${target} missing: run Scripts/build-sanitizers.sh" >&2; exit 1; }
  corpus="${build}/Testing/Fuzz/Corpus/${name}"
  mkdir -p "${corpus}"
  echo "== ${name}"
  (cd "${build}/Testing/Fuzz" && "${target}" "${limit[@]}" ${flags[@]+"${flags[@]}"} -max_len=4096 -print_final_stats=1 \
    "${corpus}" "${root}/Testing/Data/Fuzz/${name}" 2>&1 |
    grep -E "^(Done|stat::number_of_executed_units|stat::peak_rss_mb|==[0-9]+==ERROR|SUMMARY|property violated)" ) ||
    status=1
done
exit "${status}"
