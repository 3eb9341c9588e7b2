# Shared by the shell end-to-end tests (sourced): Open MPI's settings for root and 2 cores, a
# scratch folder removed on exit with every process the test started, and a compositor group
# started on a free loopback port. HELIO_KEEP=1 keeps the folder for a look afterwards.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
work="$(mktemp -d)"
pids=()
e2e_cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  [ -n "${HELIO_KEEP:-}" ] && { echo "kept $work"; return; }
  rm -rf "$work"
}
trap e2e_cleanup EXIT

# start_compositor BIN RANKS LOG [FLAGS...]: `mpiexec -n RANKS helio-compositor` writing
# $work/compositor.contact, on a random port below Linux's ephemeral range (32768 up, where
# other tests' outgoing connections live), tried again on another port when the one drawn is
# taken. A flag @TAP@ becomes the tap's address, port + 10. Sets $port (rank c listens on
# port + c) and $compositor_pid (mpiexec's); returns non-zero, showing the log, when it cannot
# start.
start_compositor() {
  local bin="$1" ranks="$2" log="$3"
  shift 3
  local attempt flags
  for attempt in 1 2 3 4 5 6 7 8; do
    port=$(( 20000 + RANDOM % 12000 ))
    flags=("$@")
    flags=("${flags[@]//@TAP@/tcp://127.0.0.1:$((port + 10))}")
    rm -f "$work/compositor.contact"
    mpiexec -n "$ranks" --oversubscribe "$bin/helio-compositor" --listen "tcp://127.0.0.1:$port" \
      --contact "$work/compositor.contact" --verbose "${flags[@]}" > "$log" 2>&1 &
    compositor_pid=$!
    pids+=("$compositor_pid")
    for _ in $(seq 600); do  # 60 s: mpiexec alone can take seconds on a loaded machine
      [ -s "$work/compositor.contact" ] && return 0
      kill -0 "$compositor_pid" 2>/dev/null || break
      sleep 0.1
    done
    kill -9 "$compositor_pid" 2>/dev/null || true
    wait "$compositor_pid" 2>/dev/null || true
    grep -q "Address already in use\|in use" "$log" || break
    echo "port $port is taken; trying another"
  done
  echo "the compositor did not start; its log:"
  cat "$log"
  return 1
}

# stop_compositor NAME LOG [SECONDS]: SIGTERM to the root rank (it writes what is in flight),
# then expects mpiexec to exit 0 within SECONDS (10 by default).
stop_compositor() {
  local name="$1" log="$2" seconds="${3:-10}" root_pid
  root_pid=$(sed -n 's/^pid = //p' "$work/compositor.contact")
  kill -TERM "$root_pid"
  for _ in $(seq $((seconds * 10))); do kill -0 "$compositor_pid" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$compositor_pid" 2>/dev/null; then echo "$name: compositor still running $seconds s after SIGTERM"; return 1; fi
  wait "$compositor_pid" || { echo "$name: compositor exited non-zero after SIGTERM"; tail "$log"; return 1; }
}
