#!/usr/bin/env bash
# Scale: helio-loadgen plays N simulation ranks (1 ... 4096 subdomains of one 128^3 field, each
# its own connection, sim rank and order position) against helio-compositor groups of K ranks,
# checks every frame against the one-rank frame (rgba16f, within 1 LSB) and records composite
# time, latency to the PNG on disk, and bytes on the wire per active pixel against IceT's
# sparse-image bound.
#   results: bench/results/scale_runs.csv (one row per K and N), scale_frames.csv (per frame)
#   charts:  docs/perf/scale_composite.png, docs/perf/scale_bytes.png
# Quick: K = 1, N = 1, 8, 64 at 256^2. Full: K = 1, 2, 4, N = 1 ... 4096 at 512^2.
set -euo pipefail
source bench/lib.sh
source bench/compositor_group.sh

if [ "${HELIO_QUICK:-0}" = 1 ]; then
  ks=(1); ranks=1,8,64; size=256; frames=2
else
  ks=(1 2 4); ranks=1,8,64,512,4096; size=512; frames=6
fi
runs="$HELIO_RESULTS/scale_runs.csv"
per_frame="$HELIO_RESULTS/scale_frames.csv"
cache="$HELIO_BUILD/bench-cache/scale"
work="$(mktemp -d "${TMPDIR:-/tmp}/helio-scale.XXXXXX")"
trap 'group_stop; rm -rf "$work"' EXIT
rm -f "$runs" "$per_frame"

for k in "${ks[@]}"; do
  group_start "$k" "$work/k$k"
  out="$work/k$k.csv"
  # The loadgen exits 1 when a frame is off the one-rank frame by more than 1 LSB: the suite fails.
  "$HELIO_BIN/helio-loadgen" bench/scale_volume.toml --contact "$work/k$k/contact" --output-root "$work/k$k/out" \
    --compositor-log "$work/k$k/compositor.err" --cache "$cache" --ranks "$ranks" --size "$size" \
    --frames "$frames" --frames-csv "$per_frame" > "$out"
  group_stop
  if [ -f "$runs" ]; then tail -n +2 "$out" >> "$runs"; else cp "$out" "$runs"; fi
done

"$HELIO_PY" bench/charts/scale.py "$runs" "$per_frame" "$HELIO_PERF" --summary "$work/summary.txt"
while IFS='|' read -r figure value unit note; do
  bench_summary "$HELIO_SUITE" "$figure" "$value" "$unit" "$note"
done < "$work/summary.txt"
