#!/usr/bin/env bash
# Speed against accuracy of the 3D volume renderer: samples (with and without empty-space
# skipping), n_lut, early_term_alpha, and the rgba8 / rgba16f wire against the number of
# subdomains along a ray. bench-accuracy writes bench/results/accuracy_*.csv, then
# bench/charts/accuracy.py draws docs/perf/accuracy_*.png and prints the headline figures.
# Quick: a 128^3 field at 256^2, a few points per knob; full: 256^3 at 512^2 and 1024^2.
set -euo pipefail
source bench/lib.sh
quick=()
[ "${HELIO_QUICK:-0}" = 1 ] && quick=(--quick)
"$HELIO_BIN/bench-accuracy" "${quick[@]}" --out "$HELIO_RESULTS"
"$HELIO_PY" bench/charts/accuracy.py --results "$HELIO_RESULTS" --charts "$HELIO_PERF"
# One headline row per line: figure|value|unit|note.
while IFS='|' read -r figure value unit note; do
  bench_summary "$HELIO_SUITE" "$figure" "$value" "$unit" "$note"
done < <("$HELIO_PY" bench/charts/accuracy.py --results "$HELIO_RESULTS" --headlines)
