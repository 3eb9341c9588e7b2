#!/usr/bin/env bash
# Runs every benchmark suite and writes what it measured:
#   bench/results/<suite>*.csv   raw figures, one row per measurement
#   bench/results/summary.csv    one row per headline figure: suite,figure,value,unit,note
#   docs/perf/*.png              charts (matplotlib, Debian's /usr/bin/python3)
#   docs/PERFORMANCE.md          its summary block is rewritten from summary.csv
#
#   bench/run.sh [--quick] [SUITE...]     e.g. bench/run.sh --quick accuracy png
#
# A suite is bench/suite_<name>.sh. It is run from the repository root with these in the
# environment: HELIO_BUILD (Release build folder), HELIO_BIN, HELIO_RESULTS, HELIO_PERF
# (chart folder), HELIO_QUICK (1 for --quick), HELIO_PY (Python with numpy + matplotlib), and
# the functions of bench/lib.sh. --quick must keep the whole run under 3 minutes here.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
quick=0
suites=()
for a in "$@"; do
  case "$a" in
    --quick) quick=1 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    -*) echo "bench/run.sh: unknown option $a (try --help)" >&2; exit 2 ;;
    *) suites+=("$a") ;;
  esac
done
source "$root/scripts/deps.sh"
helio_install_deps || { echo "bench/run.sh: could not install the build dependencies" >&2; exit 1; }
source "$root/bench/lib.sh"
bench_install_extras || { echo "bench/run.sh: could not install the benchmark-only packages" >&2; exit 1; }

export HELIO_BUILD="$root/build" HELIO_BIN="$root/build/bin" HELIO_RESULTS="$root/bench/results" \
  HELIO_PERF="$root/docs/perf" HELIO_QUICK="$quick"
HELIO_PY="$(bench_find_python)" || exit 1
export HELIO_PY
echo "bench: building (Release) ..."
cmake -S "$root" -B "$HELIO_BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$HELIO_BUILD" -j2 >/dev/null
mkdir -p "$HELIO_RESULTS" "$HELIO_PERF"

if [ ${#suites[@]} -eq 0 ]; then
  for f in "$root"/bench/suite_*.sh; do n="$(basename "$f" .sh)"; suites+=("${n#suite_}"); done
fi
summary="$HELIO_RESULTS/summary.csv"
[ -f "$summary" ] || echo "suite,figure,value,unit,note" > "$summary"
start=$(date +%s)
failed=()
commit="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
git -C "$root" diff --quiet HEAD -- . ':!bench/results' ':!docs' 2>/dev/null || commit="$commit + uncommitted changes"
for s in "${suites[@]}"; do
  f="$root/bench/suite_$s.sh"
  [ -f "$f" ] || { echo "bench/run.sh: no suite \"$s\" (bench/suite_$s.sh)" >&2; exit 2; }
  bench_summary_clear "$s"
  t0=$(date +%s)
  echo "bench: suite $s ..."
  if (cd "$root" && HELIO_SUITE="$s" bash "$f"); then
    echo "bench: suite $s done in $(( $(date +%s) - t0 )) s"
    bench_run_stamp "$s" "$commit" "$quick"
  else
    echo "bench: suite $s FAILED after $(( $(date +%s) - t0 )) s" >&2
    failed+=("$s")
  fi
done
"$HELIO_PY" "$root/bench/summary.py" "$summary" "$root/docs/PERFORMANCE.md" --runs "$HELIO_RESULTS/summary_runs.csv"
echo "bench: all suites in $(( $(date +%s) - start )) s"
[ ${#failed[@]} -eq 0 ] || { echo "bench: failed suites: ${failed[*]}" >&2; exit 1; }
