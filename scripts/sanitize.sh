#!/usr/bin/env bash
# Builds heliograph twice more, with AddressSanitizer + UndefinedBehaviorSanitizer and with
# ThreadSanitizer, each in its own folder (build-asan, build-tsan), and runs the test suite in
# each. A finding stops the process that hit it (halt_on_error, exit 86), and every report is
# also written to build-<kind>/sanitizer-reports/; the script exits 1 on a failed test or on any
# report there. Clean means "100% tests passed" and "no sanitizer reports" for both.
#
#   scripts/sanitize.sh                 both, build + test
#   scripts/sanitize.sh asan|tsan       one of them
#   scripts/sanitize.sh --build-only    build, no tests (same with one kind: tsan --build-only)
#   HELIO_SANITIZE_JOBS=2 HELIO_SANITIZE_CTEST="-R config" scripts/sanitize.sh asan
#
# Suppressions for uninstrumented libraries (Open MPI, ZeroMQ) live in scripts/sanitizers/,
# one file per tool, each entry with the reason it is there.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/deps.sh"
helio_install_deps

kinds=()
build_only=0
for a in "$@"; do
  case "$a" in
    asan|tsan) kinds+=("$a") ;;
    --build-only) build_only=1 ;;
    -h|--help) sed -n '2,14p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "sanitize.sh: unknown argument '$a' (asan, tsan, --build-only)" >&2; exit 2 ;;
  esac
done
[ ${#kinds[@]} -eq 0 ] && kinds=(asan tsan)
jobs="${HELIO_SANITIZE_JOBS:-2}"
supp="$root/scripts/sanitizers"

# -O1 keeps the run fast enough for the MPI and daemon tests; assertions stay on (no NDEBUG).
flags_for() {
  case "$1" in
    asan) echo "-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined" ;;
    tsan) echo "-O1 -g -fno-omit-frame-pointer -fsanitize=thread" ;;
  esac
}

# Every process a test starts (mpiexec children, the daemon, helio-tap) inherits these. Each
# report goes to its own file under $reports (log_path), so one from a child whose output a
# test discards, or from a test that passes on its output alone, is still seen.
export_options_for() {
  local log="log_path=$reports/$1"
  case "$1" in
    asan)
      # Full allocation stacks (fast_unwind_on_malloc=0): Open MPI has no frame pointers, and
      # the leak suppressions name its functions, which a frame-pointer walk never reaches.
      export ASAN_OPTIONS="$log:detect_leaks=1:halt_on_error=1:exitcode=86:fast_unwind_on_malloc=0:strict_string_checks=1:detect_stack_use_after_return=1"
      export UBSAN_OPTIONS="$log:print_stacktrace=1:halt_on_error=1:exitcode=86:suppressions=$supp/ubsan.supp"
      export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
      ;;
    tsan)
      export TSAN_OPTIONS="$log:halt_on_error=1:exitcode=86:second_deadlock_stack=1:suppressions=$supp/tsan.supp:print_suppressions=0"
      ;;
  esac
}

status=0
for kind in "${kinds[@]}"; do
  dir="$root/build-$kind"
  f="$(flags_for "$kind")"
  echo "== $kind: configure + build in $dir (-j$jobs)"
  cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Sanitize \
    -DCMAKE_C_FLAGS_SANITIZE="$f" -DCMAKE_CXX_FLAGS_SANITIZE="$f" \
    -DCMAKE_EXE_LINKER_FLAGS_SANITIZE="${f#-O1 -g }" -DCMAKE_SHARED_LINKER_FLAGS_SANITIZE="${f#-O1 -g }" >/dev/null
  nice cmake --build "$dir" -j"$jobs"
  [ "$build_only" -eq 1 ] && continue
  echo "== $kind: ctest"
  reports="$dir/sanitizer-reports"
  rm -rf "$reports"
  mkdir -p "$reports"
  (
    export_options_for "$kind"
    # Open MPI unloads its components in MPI_Finalize; kept loaded, their frames in a report
    # have names instead of "<unknown module>".
    export OMPI_MCA_mca_base_component_disable_dlclose=1
    cd "$dir"
    # install_and_find_package builds an outside project against the installed (here:
    # instrumented) libraries without the sanitizer flags, so it cannot link; it tests the
    # packaging, which the ordinary build covers.
    # shellcheck disable=SC2086  # extra ctest arguments are words on purpose
    ctest --output-on-failure -j"$jobs" --timeout 900 -E '^install_and_find_package$' ${HELIO_SANITIZE_CTEST:-}
  ) || status=1
  found=$(find "$reports" -type f | wc -l)
  if [ "$found" -gt 0 ]; then
    echo "== $kind: $found sanitizer report(s) in $reports:"
    for r in "$reports"/*; do echo "--- $r"; head -60 "$r"; done
    status=1
  else
    echo "== $kind: no sanitizer reports"
  fi
done
exit $status
