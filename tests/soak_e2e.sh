#!/usr/bin/env bash
# Soak: `mpiexec -n 2 helio-compositor` on loopback and `mpiexec -n 8` simulation ranks
# (soak_driver) rendering FRAMES small frames into it. The driver checks that every frame was
# written, none dropped, and that resident memory and descriptors stay flat on both sides;
# this script also checks that the compositor's descriptors return to their count before the
# simulation once it has gone (no leaked connection) and that it stops cleanly on SIGTERM.
#   tests/soak_e2e.sh BIN FRAMES [CSV]      (ctest soak_short: 200 frames; bench: 2000)
set -euo pipefail
bin="$1"
frames="$2"
csv="${3:--}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
work="$(mktemp -d)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
port=$(( 20000 + RANDOM % 20000 ))
mpiexec -n 2 --oversubscribe "$bin/helio-compositor" --listen "tcp://127.0.0.1:$port" \
  --contact "$work/compositor.contact" --output-root "$work" > "$work/compositor.log" 2>&1 &
mpi=$!
pids+=("$mpi")
for _ in $(seq 200); do [ -s "$work/compositor.contact" ] && break; sleep 0.1; done
[ -s "$work/compositor.contact" ] || { echo "soak: compositor did not start"; cat "$work/compositor.log"; exit 1; }
ranks=()
for _ in $(seq 50); do
  mapfile -t ranks < <(ps -o pid= -o comm= --ppid "$mpi" | awk '$2 ~ /^helio-composit/ {print $1}' | sort -n)
  [ ${#ranks[@]} -eq 2 ] && break
  sleep 0.1
done
[ ${#ranks[@]} -eq 2 ] || { echo "soak: expected 2 compositor ranks under mpiexec $mpi, found ${#ranks[*]}"; exit 1; }
fds() { ls "/proc/$1/fd" | wc -l; }
before=("$(fds "${ranks[0]}")" "$(fds "${ranks[1]}")")
rc=0
HELIO_COMPOSITOR="$work/compositor.contact" mpiexec -n 8 --oversubscribe "$bin/soak_driver" "$frames" "$work/out" "$csv" \
  "${ranks[@]}" || rc=$?
sleep 1  # the compositor closes a departed peer's connection on its own time
after=("$(fds "${ranks[0]}")" "$(fds "${ranks[1]}")")
echo "soak: compositor descriptors before the simulation ${before[*]}, after it left ${after[*]}"
[ "${before[*]}" = "${after[*]}" ] || { echo "soak: the compositor kept descriptors of the departed simulation"; rc=1; }
root_pid=$(sed -n 's/^pid = //p' "$work/compositor.contact")
kill -TERM "$root_pid"
for _ in $(seq 100); do kill -0 "$mpi" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$mpi" 2>/dev/null; then echo "soak: compositor still running 10 s after SIGTERM"; exit 1; fi
wait "$mpi" || { echo "soak: compositor exited non-zero after SIGTERM"; tail "$work/compositor.log"; exit 1; }
grep -E "stopped:" "$work/compositor.log" || true
grep -q "stopped: $frames frame(s) written (0 incomplete, 0 failed)" "$work/compositor.log" ||
  { echo "soak: the compositor did not write all $frames frames complete"; rc=1; }
[ $rc -eq 0 ] && echo "soak_e2e: ok" || echo "soak_e2e: FAILED"
exit $rc
