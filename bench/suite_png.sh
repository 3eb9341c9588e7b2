#!/usr/bin/env bash
# PNG encoding (issue #8, section 2): zlib level x row filter x strategy, and the strip thread
# count, against speed (megapixels/s) and bytes, on 1024^2 crops of frames heliograph itself
# renders here (helio-demo: the islands heatmap with flux contours; in the full run also the
# turbulence volume). Writes bench/results/png_encode.csv and docs/perf/png_*.png.
set -euo pipefail
source bench/lib.sh
work="$(mktemp -d /tmp/helio-bench-png-XXXXXX)"
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
root="$PWD"

# render NAME TOML SIM: one frame (step 0) of the example at a 1024^2 region; prints the path
# of its density frame (the example's simulation name SIM picks the folder).
render() {
  sed -E 's/^(\s*)(width|height)(\s*)= 512/\1\2\3= 1024/' "$root/examples/$2" > "$work/$1.toml"
  if ! (cd "$work" && mpiexec --oversubscribe -n 2 "$HELIO_BIN/helio-demo" "$1.toml" --steps 0 > "$1.log" 2>&1); then
    echo "suite_png: helio-demo failed on $2 (log follows)" >&2
    cat "$work/$1.log" >&2
    return 1
  fi
  local png="$work/$3/renders/N_00000000.png"
  [ -f "$png" ] || { echo "suite_png: helio-demo wrote no $png" >&2; return 1; }
  echo "$png"
}

frames=("$(render islands islands_2d.toml islands_2d)")
[ "$HELIO_QUICK" = 1 ] || frames+=("$(render turbulence turbulence_volume.toml turbulence_volume)")

csv="$HELIO_RESULTS/png_encode.csv"
rm -f "$csv"
quick=()
[ "$HELIO_QUICK" = 1 ] && quick=(--quick)
for f in "${frames[@]}"; do
  name="$(basename "$(dirname "$(dirname "$f")")")"  # the CSV's image column: islands_2d.png, ...
  cp "$f" "$work/$name.png"
  "$HELIO_BIN/bench-png" --input "$work/$name.png" --threads 1,2,4,8 --csv "$csv" "${quick[@]}"
done
"$HELIO_PY" bench/charts/png.py "$csv" "$HELIO_PERF" > "$work/headline"
while IFS='|' read -r figure value unit note; do
  bench_summary "$HELIO_SUITE" "$figure" "$value" "$unit" "$note"
done < "$work/headline"
