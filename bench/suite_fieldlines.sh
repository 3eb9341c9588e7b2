#!/usr/bin/env bash
# Speed against accuracy of the field lines: [render.fieldlines] bin 1..16 and step_frac
# 0.1..1 on a dipole (analytic lines r = L sin^2 theta), 2D meridional and 3D Cartesian,
# against trace time and the memory of the replicated coarse grid (bench/bench_fieldlines.cpp).
# Writes bench/results/fieldlines.csv and docs/perf/fieldlines_*.png.
set -euo pipefail
source bench/lib.sh
args=(--csv "$HELIO_RESULTS/fieldlines.csv")
[ "$HELIO_QUICK" = 1 ] && args+=(--quick)
"$HELIO_BIN/bench-fieldlines" "${args[@]}"
headline="$HELIO_BUILD/fieldlines_headline.txt"
"$HELIO_PY" bench/charts/fieldlines.py "$HELIO_RESULTS/fieldlines.csv" "$HELIO_PERF" > "$headline"
while IFS='|' read -r figure value unit note; do
  bench_summary "$HELIO_SUITE" "$figure" "$value" "$unit" "$note"
done < "$headline"
cat "$headline"
