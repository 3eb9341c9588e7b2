#!/usr/bin/env bash
# The peers: heliograph, VTK's CPU ray caster and yt's volume renderer on the same field,
# camera, transfer function and background, each image judged against the double-precision
# reference renderer (bench/peers/README.md says how the conventions were matched).
#   1. a constant field (64^3): every tool's colour is known in closed form, so this checks
#      that the conventions (cell-centred data, opacity per unit length, premultiplied
#      colour, background, pixel centres) were matched before the real comparison;
#   2. the 256^3 blobs field: time (warm, best of a few) and error at comparable sampling,
#      and in the full run a few sampling settings per tool (time against accuracy).
# Writes bench/results/peers_{images,times}.csv and docs/perf/peers_*.png.
set -euo pipefail
source bench/lib.sh
work="$HELIO_BUILD/peers"
# Quick: the comparable settings only, one timed frame after the warm-up, no new-data timing.
if [ "$HELIO_QUICK" = 1 ]; then
  image=128; const_image=64; ours=400; vtk=400; yt=1; frames=1; vtk_new=(); yt_new=()
else
  # Best of 6 frames for heliograph and VTK (best of 2 put one heliograph setting 15% high in
  # a run); yt's frames take seconds, so best of 2 there.
  image=512; const_image=256; ours=200,400,800,1600; vtk=200,400,800,1600; yt=1,2; frames=6; yt_frames=2
  vtk_new=(--newdata 400); yt_new=(--newdata 1)
fi
yt_frames=${yt_frames:-$frames}
for m in vtk yt; do
  "$HELIO_PY" -c "import $m" 2>/dev/null || {
    echo "suite peers: $HELIO_PY cannot import $m (bench/lib.sh's HELIO_BENCH_PACKAGES installs it)" >&2; exit 1; }
done
# VTK's render window needs an X display; Xvfb provides one where there is none.
xrun=()
if [ -z "${DISPLAY:-}" ]; then
  command -v xvfb-run >/dev/null || { echo "suite peers: no DISPLAY and no xvfb-run (install xvfb)" >&2; exit 1; }
  xrun=(xvfb-run -a)
fi
rm -rf "$work"
mkdir -p "$work/constant" "$work/blobs"
"$HELIO_BIN/bench-peers" --dir "$work/constant" --field constant --cells 64 --image "$const_image" \
  --samples "$ours" --ref-samples 400 --frames 1 > "$work/constant/times_heliograph.csv"
"$HELIO_BIN/bench-peers" --dir "$work/blobs" --field blobs --cells 256 --image "$image" \
  --samples "$ours" --ref-samples 4000 --frames "$frames" > "$work/blobs/times_heliograph.csv"
# One process per peer for both fields (their start-up is seconds); new-data timing only on
# the blobs field, at the comparable setting.
"${xrun[@]}" "$HELIO_PY" bench/peers/vtk_peer.py "$work/constant" "$work/blobs" --samples "$vtk" \
  --frames "$frames" "${vtk_new[@]}" >/dev/null
"$HELIO_PY" bench/peers/yt_peer.py "$work/constant" "$work/blobs" --samples "$yt" --frames "$yt_frames" \
  "${yt_new[@]}" >/dev/null
"$HELIO_PY" bench/peers/compare.py "$HELIO_RESULTS/peers_images.csv" "$HELIO_RESULTS/peers_times.csv" \
  "$work/constant" "$work/blobs"
"$HELIO_PY" bench/charts/peers.py "$HELIO_RESULTS" "$work" "$HELIO_PERF" > "$work/headline.txt"
while IFS='|' read -r figure value unit note; do
  bench_summary "$HELIO_SUITE" "$figure" "$value" "$unit" "$note"
done < "$work/headline.txt"
cat "$work/headline.txt"
