#!/usr/bin/env bash
# The whole pipeline as a user runs it: `mpiexec -n 2 helio-compositor` and `helio-tap` as
# their own jobs on loopback, `mpiexec -n 4` simulation ranks (pipeline_driver) rendering a 2D,
# a 3D and a 3D dome run into them; then the same with the embedded compositor. The driver checks every
# PNG against the in-process composite; this script checks the tap saw every frame and that
# the compositor stops cleanly on SIGTERM. Everything it starts, it stops (trap).
set -euo pipefail
bin="$1"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
work="$(mktemp -d)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
[ -n "${HELIO_KEEP:-}" ] && trap - EXIT
port=$(( 20000 + RANDOM % 20000 ))
cd "$work"
mpiexec -n 2 --oversubscribe "$bin/helio-compositor" --listen "tcp://127.0.0.1:$port" \
  --tap "tcp://127.0.0.1:$((port + 10))" --contact "$work/compositor.contact" > compositor.log 2>&1 &
pids+=($!)
for _ in $(seq 100); do [ -s compositor.contact ] && break; sleep 0.1; done
[ -s compositor.contact ] || { echo "compositor did not start"; cat compositor.log; exit 1; }
"$bin/helio-tap" "tcp://127.0.0.1:$((port + 10))" --count 9 --save "$work/tap" --timeout 60 > tap.log 2>&1 &
tap=$!
pids+=($tap)
sleep 0.5  # a PUB socket drops what is sent before the subscriber connects
HELIO_COMPOSITOR="$work/compositor.contact" mpiexec -n 4 --oversubscribe "$bin/pipeline_driver" external "$work/out"
wait "$tap" || { echo "helio-tap did not see 9 frames"; cat tap.log; exit 1; }
echo "tap: $(grep -c . tap.log) line(s); saved: $(ls "$work/tap" | tr '\n' ' ')"
root_pid=$(sed -n 's/^pid = //p' compositor.contact)
kill -TERM "$root_pid"
for _ in $(seq 100); do kill -0 "${pids[0]}" 2>/dev/null || break; sleep 0.1; done
if kill -0 "${pids[0]}" 2>/dev/null; then echo "compositor still running 10 s after SIGTERM"; exit 1; fi
wait "${pids[0]}" || { echo "compositor exited non-zero after SIGTERM"; tail compositor.log; exit 1; }
grep -E "frame|cycle" compositor.log | head -3
mpiexec -n 4 --oversubscribe "$bin/pipeline_driver" embedded "$work/out"
echo "pipeline_e2e: ok"
