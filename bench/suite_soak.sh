#!/usr/bin/env bash
# Soak: 2000 frames (300 with --quick) from 8 simulation ranks into 2 compositor ranks, small
# images (64x32 region), through tests/soak_e2e.sh. Writes bench/results/soak_rss.csv (RSS and
# descriptors of both sides, sampled through the run) and docs/perf/soak_rss.png; the suite
# fails when a frame is lost or memory or descriptors grow (the driver's and script's checks).
set -euo pipefail
source bench/lib.sh
frames=2000
[ "${HELIO_QUICK:-0}" = 1 ] && frames=300
csv="$HELIO_RESULTS/soak_rss.csv"
log="$HELIO_RESULTS/soak.log"
t0=$(date +%s)
set +e  # a failed soak still gets its chart and figures; its status is the suite's
bash tests/soak_e2e.sh "$HELIO_BIN" "$frames" "$csv" 2>&1 | grep -v "frame cycle" | tee "$log"
status=${PIPESTATUS[0]}
set -e
seconds=$(( $(date +%s) - t0 ))
"$HELIO_PY" bench/charts/soak.py "$csv" "$HELIO_PERF/soak_rss.png"
growth() {  # growth() COLUMN: last minus the warm-up sample (the row of frame frames/10, at least 20)
  awk -F, -v col="$1" -v warm=$(( frames / 10 > 20 ? frames / 10 : 20 )) '
    NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
    $1 == warm { w = $c } { last = $c } END { print last - w }' "$csv"
}
written=$(sed -n 's/.* \([0-9]*\) of \([0-9]*\) written$/\1/p' "$log" | tail -1)
bench_summary "$HELIO_SUITE" "frames written" "${written:-0}/$frames" "frames" "8 sim ranks -> 2 compositor ranks, ${seconds} s"
bench_summary "$HELIO_SUITE" "simulation RSS growth" "$(growth sim_rss_max_kib)" "KiB" "largest rank, warm-up to end"
bench_summary "$HELIO_SUITE" "compositor RSS growth" "$(growth comp0_rss_kib)/$(growth comp1_rss_kib)" "KiB" "rank 0/rank 1, warm-up to end"
exit "$status"
