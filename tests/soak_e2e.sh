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
source "$(dirname "${BASH_SOURCE[0]}")/e2e_lib.sh"  # $work, cleanup, start_compositor
start_compositor "$bin" 2 "$work/compositor.log" --output-root "$work" || { echo "soak: FAILED"; exit 1; }
mpi=$compositor_pid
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
stop_compositor soak "$work/compositor.log" || exit 1
grep -E "stopped:" "$work/compositor.log" || true
grep -q "stopped: $frames frame(s) written (0 incomplete, 0 failed)" "$work/compositor.log" ||
  { echo "soak: the compositor did not write all $frames frames complete"; rc=1; }
[ $rc -eq 0 ] && echo "soak_e2e: ok" || echo "soak_e2e: FAILED"
exit $rc
