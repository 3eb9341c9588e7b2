#!/usr/bin/env bash
# The whole pipeline as a user runs it: `mpiexec -n 2 helio-compositor` and `helio-tap` as
# their own jobs on loopback, `mpiexec -n 4` simulation ranks (pipeline_driver) rendering a 2D,
# a 3D and a 3D dome run into them; then the same with the embedded compositor. The driver checks every
# PNG against the in-process composite; this script checks the tap saw every frame and that
# the compositor stops cleanly on SIGTERM. Everything it starts, it stops (trap).
set -euo pipefail
bin="$1"
source "$(dirname "${BASH_SOURCE[0]}")/e2e_lib.sh"  # $work, cleanup, start_compositor
cd "$work"
start_compositor "$bin" 2 "$work/compositor.log" --tap @TAP@ || exit 1
"$bin/helio-tap" "tcp://127.0.0.1:$((port + 10))" --count 9 --save "$work/tap" --timeout 60 > tap.log 2>&1 &
tap=$!
pids+=($tap)
sleep 0.5  # a PUB socket drops what is sent before the subscriber connects
HELIO_COMPOSITOR="$work/compositor.contact" mpiexec -n 4 --oversubscribe "$bin/pipeline_driver" external "$work/out"
wait "$tap" || { echo "helio-tap did not see 9 frames"; cat tap.log; exit 1; }
echo "tap: $(grep -c . tap.log) line(s); saved: $(ls "$work/tap" | tr '\n' ' ')"
stop_compositor pipeline_e2e compositor.log || exit 1
grep -E "frame|cycle" compositor.log | head -3
mpiexec -n 4 --oversubscribe "$bin/pipeline_driver" embedded "$work/out"
echo "pipeline_e2e: ok"
