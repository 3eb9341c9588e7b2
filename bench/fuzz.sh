#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (build-fuzz/, -DHELIO_FUZZ=ON, ASan + UBSan) and runs
# each for SECONDS (default 60) from its committed seed corpus, then prints one line per fuzzer:
# executions, time, executions per second, corpus size, and whether it crashed.
#
#   bench/fuzz.sh [SECONDS] [--keep] [--only NAME]
#
#   proto_decode_fuzzer  the wire decoder        seeds: proto/fuzz/corpus
#   config_fuzzer        the TOML loader         seeds: sim_side/config/fuzz/corpus, examples/*.toml
#   npy_fuzzer           the demo's .npy reader  seeds: examples/fuzz/corpus
#
# New inputs go to a scratch corpus (build-fuzz/corpus/<fuzzer>), never into the repository;
# --keep merges the ones that add coverage into the committed corpus (libFuzzer -merge=1).
# A crash leaves its reproducer in build-fuzz/crashes/<fuzzer>/ and makes the script exit 1;
# copy it into the fuzzer's corpus folder once fixed, so the ctest replay keeps it fixed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds=60
keep=0
only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --keep) keep=1 ;;
    --only) only="$2"; shift ;;
    -h|--help) sed -n '2,16p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *[!0-9]*|"") echo "bench/fuzz.sh: unknown argument '$1' (SECONDS, --keep, --only NAME)" >&2; exit 2 ;;
    *) seconds="$1" ;;
  esac
  shift
done
source "$root/scripts/deps.sh"
helio_install_deps
# clang (libFuzzer) is needed here only, so it is not one of the build dependencies.
# Its runtime (libclang-rt-<version>-dev) is only a recommendation of Debian's clang.
fuzz_runtime_present() {
  local lib
  lib="$(clang++ -print-file-name=libclang_rt.fuzzer-x86_64.a 2>/dev/null || true)"
  [ -f "$lib" ] || ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1
}
if ! command -v clang++ >/dev/null || ! fuzz_runtime_present; then
  echo "fuzz: installing clang and its sanitizer/libFuzzer runtime"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq clang >/dev/null \
    || { echo "bench/fuzz.sh: could not install clang" >&2; exit 1; }
fi

build="$root/build-fuzz"
echo "fuzz: building in $build (clang, -DHELIO_FUZZ=ON)"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHELIO_FUZZ=ON \
  -DHELIO_BUILD_TESTS=OFF >/dev/null
targets=(proto_decode_fuzzer config_fuzzer npy_fuzzer)
[ -n "$only" ] && targets=("$only")
nice cmake --build "$build" -j"${HELIO_FUZZ_JOBS:-2}" --target "${targets[@]}" >/dev/null

# seeds_for NAME: the committed corpus folder first (merged into with --keep), then read-only seeds.
seeds_for() {
  case "$1" in
    proto_decode_fuzzer) echo "$root/proto/fuzz/corpus" ;;
    config_fuzzer) echo "$root/sim_side/config/fuzz/corpus $build/seeds/examples-toml" ;;
    npy_fuzzer) echo "$root/examples/fuzz/corpus" ;;
  esac
}
mkdir -p "$build/seeds/examples-toml"
cp "$root"/examples/*.toml "$build/seeds/examples-toml/"
# The dictionaries steer mutations towards the formats' own tokens.
dict_for() {
  case "$1" in
    config_fuzzer) echo "$root/sim_side/config/fuzz/toml.dict" ;;
    npy_fuzzer) echo "$root/examples/fuzz/npy.dict" ;;
    *) echo "" ;;
  esac
}

status=0
summary=()
for f in "${targets[@]}"; do
  read -r -a seeds <<< "$(seeds_for "$f")"
  scratch="$build/corpus/$f"
  crashes="$build/crashes/$f"
  mkdir -p "$scratch" "$crashes"
  log="$build/$f.log"
  dict="$(dict_for "$f")"
  args=(-max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$crashes/" -max_len=4096)
  [ -n "$dict" ] && args+=(-dict="$dict")
  echo "fuzz: $f for ${seconds} s"
  rc=0
  ASAN_OPTIONS="detect_leaks=1" "$build/bin/$f" "${args[@]}" "$scratch" "${seeds[@]}" > "$log" 2>&1 || rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  took=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  [ -z "$took" ] && took="$seconds"
  units=$(find "$scratch" -type f | wc -l)
  verdict="clean"
  if [ "$rc" -ne 0 ]; then
    verdict="CRASH (rc $rc, see $log and $crashes)"
    status=1
    grep -m3 -E "ERROR: |invariant broken|runtime error" "$log" || true
  fi
  per=$(( ${runs:-0} / (took > 0 ? took : 1) ))
  summary+=("$(printf '%-20s %12s executions in %4s s  (%7s/s)  corpus %5s  %s' "$f" "${runs:-?}" "$took" "$per" "$units" "$verdict")")
  if [ "$keep" -eq 1 ] && [ "$rc" -eq 0 ]; then
    "$build/bin/$f" -merge=1 "${seeds[0]}" "$scratch" >> "$log" 2>&1
    echo "fuzz: merged new coverage into ${seeds[0]#"$root"/}"
  fi
done
echo
echo "fuzz: summary (${seconds} s each; $(nproc) cores, shared with whatever else runs)"
printf '%s\n' "${summary[@]}"
exit $status
