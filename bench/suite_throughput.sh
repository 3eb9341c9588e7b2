#!/usr/bin/env bash
# Throughput against the limit (issue #8, section 3):
#  - bench-throughput: ray-march samples/s and slice pixels/s against plain OpenMP loops over
#    the same data on the same cores -> bench/results/throughput_rates.csv
#  - helio-demo (turbulence volume, a frame every 10 steps, the state computed on every step;
#    2 ranks, and in the full run also 1) with rendering on and off: the time render() blocks
#    the step against the render's own time, the step loop's overhead, and the CPU-seconds a
#    frame costs (all ranks' process CPU time, on minus off, per frame)
#    -> bench/results/throughput_demo.csv
# Charts: docs/perf/throughput_rates.png, docs/perf/throughput_demo.png.
set -euo pipefail
source bench/lib.sh
work="$(mktemp -d /tmp/helio-bench-throughput-XXXXXX)"
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
root="$PWD"
rates="$HELIO_RESULTS/throughput_rates.csv"
demo_csv="$HELIO_RESULTS/throughput_demo.csv"

if [ "$HELIO_QUICK" = 1 ]; then
  "$HELIO_BIN/bench-throughput" --quick --frames 2 --csv "$rates"
  runs=("2 48 20 1")                  # ranks grid steps pairs
else
  "$HELIO_BIN/bench-throughput" --frames 4 --csv "$rates"
  runs=("2 96 30 2" "1 64 30 1")
fi

# The turbulence example on an n^3 grid, a frame (two scenes, 512^2) every 10 steps, with
# the whole state computed on every step; rendering on (true) or off (false).
demo_toml() {  # demo_toml N true|false
  local out="$work/demo_$1_$2.toml"
  sed -E -e "s/^(\s*)resolution(\s*)= \[128, 128, 128\]/\1resolution\2= [$1, $1, $1]/" \
         -e "s/^(\s*)interval_time(\s*)= 1.0.*/\1interval\2= 10/" \
         -e "s/^(\s*)enable(\s*)= true/\1enable\2= $2/" \
         -e "s/^\[demo\]/[demo]\n  compute_every_step = true/" \
         "$root/examples/turbulence_volume.toml" > "$out"
  grep -q "compute_every_step" "$out" && grep -q "interval *= 10" "$out" && grep -q "\[$1, $1, $1\]" "$out" || {
    echo "suite_throughput: could not derive the demo configuration from examples/turbulence_volume.toml" >&2
    return 1
  }
}

echo "run,ranks,render,grid,steps,frames,render_ms_median,blocked_ms_median,dropped,source_ms_median,blocked_cpu_ms_median,source_cpu_ms_median,wait_cpu_ms_median,own_cpu_ms_median,init_s,loop_s,finish_s,cpu_s,copy_ms,copy_cold_ms,scenes" > "$demo_csv"
run_demo() {  # run_demo INDEX RANKS N STEPS true|false
  local log="$work/demo_$1_$2_$3_$5.log"
  if ! (cd "$work" && mpiexec --oversubscribe -n "$2" "$HELIO_BIN/helio-demo" "demo_$3_$5.toml" --steps "$4" > "$log" 2>&1); then
    echo "suite_throughput: helio-demo failed ($2 ranks, $3^3, render = $5); log follows" >&2
    cat "$log" >&2
    return 1
  fi
  local s t
  s="$(grep -o 'frames=.*' "$log" | sed -E 's/frames=([0-9]+) render_ms_median=([0-9.]+) blocked_ms_median=([0-9.]+) dropped=([0-9]+) rejected=[0-9]+ source_ms_median=([0-9.]+) blocked_cpu_ms_median=([0-9.]+) source_cpu_ms_median=([0-9.]+) wait_cpu_ms_median=([0-9.]+) own_cpu_ms_median=(-?[0-9.]+).*/\1,\2,\3,\4,\5,\6,\7,\8,\9/')"
  t="$(grep -o 'steps=[0-9]* init_s=.*' "$log" | sed -E 's/steps=([0-9]+) init_s=([0-9.]+) loop_s=([0-9.]+) finish_s=([0-9.]+) cpu_s=([0-9.]+) copy_ms=([0-9.]+) copy_cold_ms=([0-9.]+) scenes=([0-9]+).*/\2,\3,\4,\5,\6,\7,\8/')"
  [ -n "$s" ] && [ -n "$t" ] || { echo "suite_throughput: no summary lines in the demo log" >&2; cat "$log" >&2; return 1; }
  echo "$1,$2,$5,$3^3,$4,$s,$t" >> "$demo_csv"
}
for r in "${runs[@]}"; do
  read -r ranks n steps pairs <<< "$r"
  demo_toml "$n" true
  demo_toml "$n" false
  # On and off take turns, so a change in the machine's load reaches both.
  for i in $(seq 1 "$pairs"); do
    run_demo "$i" "$ranks" "$n" "$steps" true
    run_demo "$i" "$ranks" "$n" "$steps" false
  done
done

"$HELIO_PY" bench/charts/throughput.py "$rates" "$demo_csv" "$HELIO_PERF" > "$work/headline"
while IFS='|' read -r figure value unit note; do
  bench_summary "$HELIO_SUITE" "$figure" "$value" "$unit" "$note"
done < "$work/headline"
