#!/usr/bin/env bash
# Memory: what heliograph keeps resident, measured as peak RSS (VmHWM).
#  - simulation side, one rank: bench-memory over local blocks of n^3 cells (and image sizes),
#    against one float32 copy of the block plus its tile; the OpenCL buffers kept between frames;
#  - field lines: the replicated coarse grid against render.fieldlines.bin;
#  - compositor root: helio-loadgen (64 emulated ranks) into one helio-compositor rank, against
#    image size and frames in flight.
#   results: bench/results/memory_sim.csv, memory_compositor.csv
#   charts:  docs/perf/memory_sim.png, memory_fieldlines.png, memory_compositor.png
set -euo pipefail
source bench/lib.sh
source bench/compositor_group.sh

if [ "${HELIO_QUICK:-0}" = 1 ]; then
  cells=(48 96); sim_size=256; size_cells=48; sizes=(512); fl_cells=48; bins=(8); sim_frames=2
  comp_sizes=(256); windows=(1 4); frames=3
else
  cells=(32 64 96 128 160 192 256); sim_size=512; size_cells=64; sizes=(256 1024 2048); fl_cells=128
  bins=(1 2 4 8 16); sim_frames=3
  comp_sizes=(256 512 1024); windows=(1 2 4 8); frames=10
fi
sim="$HELIO_RESULTS/memory_sim.csv"
comp="$HELIO_RESULTS/memory_compositor.csv"
cache="$HELIO_BUILD/bench-cache/memory"
work="$(mktemp -d "${TMPDIR:-/tmp}/helio-memory.XXXXXX")"
trap 'group_stop; rm -rf "$work"' EXIT

# Simulation side: "series" names what varies. The "cells" rows at size_cells and fl_cells
# double as a point of the image-size series and as the field-line scene without lines.
echo "series,$("$HELIO_BIN/bench-memory" --cells 16 --size 64 --frames 1 --header | head -1)" > "$sim"
row() { echo "$1,$("$HELIO_BIN/bench-memory" --frames "$sim_frames" "${@:2}")" >> "$sim"; }
for n in "${cells[@]}"; do row cells --cells "$n" --size "$sim_size"; done
for s in "${sizes[@]}"; do row size --cells "$size_cells" --size "$s"; done
for b in "${bins[@]}"; do row fieldlines --cells "$fl_cells" --size "$sim_size" --bin "$b"; done

# Compositor root: one rank, so the root holds every frame in flight. A fresh group per image
# size, windows ascending: memory the root keeps from a session is then never more than the
# next one needs, so each peak is its own.
rm -f "$comp"
for s in "${comp_sizes[@]}"; do
  group_start 1 "$work/group"
  for w in "${windows[@]}"; do
    "$HELIO_BIN/helio-loadgen" bench/scale_volume.toml --contact "$work/group/contact" --output-root "$work/group/out" \
      --compositor-log "$work/group/compositor.err" --cache "$cache" --ranks 64 --size "$s" --window "$w" \
      --frames "$frames" --tag "memory-s$s-w$w" > "$work/lg.csv"
    if [ -f "$comp" ]; then tail -n +2 "$work/lg.csv" >> "$comp"; else cp "$work/lg.csv" "$comp"; fi
  done
  group_stop
done

"$HELIO_PY" bench/charts/memory.py "$sim" "$comp" "$HELIO_PERF" --summary "$work/summary.txt"
while IFS='|' read -r figure value unit note; do
  bench_summary "$HELIO_SUITE" "$figure" "$value" "$unit" "$note"
done < "$work/summary.txt"
