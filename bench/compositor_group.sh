# Starting and stopping a helio-compositor group for a suite (sourced by bench/suite_scale.sh
# and bench/suite_memory.sh). The group runs under mpiexec in its own process group, on a
# random loopback port, and is stopped (SIGTERM to its root, then the whole group) by
# group_stop or when the suite exits.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1

GROUP_PID=""
GROUP_DIR=""

# group_start K DIR [helio-compositor options...]: contact file DIR/contact, log DIR/compositor.err,
# PNGs under DIR/out.
group_start() {
  local k="$1" dir="$2" attempt port i
  shift 2
  mkdir -p "$dir/out"
  for attempt in 1 2 3 4 5; do
    rm -f "$dir/contact"
    port=$((20000 + (RANDOM * 32768 + RANDOM) % 12000))  # below the ephemeral range the loadgen's N connections use
    setsid mpiexec -n "$k" --oversubscribe "$HELIO_BIN/helio-compositor" --listen "tcp://127.0.0.1:$port" \
      --contact "$dir/contact" --output-root "$dir/out" --verbose "$@" >"$dir/compositor.out" 2>"$dir/compositor.err" &
    GROUP_PID=$!
    GROUP_DIR="$dir"
    for i in $(seq 600); do
      [ -s "$dir/contact" ] && return 0
      kill -0 "$GROUP_PID" 2>/dev/null || break
      sleep 0.1
    done
    group_stop
    grep -q "in use" "$dir/compositor.err" 2>/dev/null || break
    echo "bench: port $port is taken, trying another" >&2
  done
  echo "bench: helio-compositor (K = $k) did not start:" >&2
  cat "$dir/compositor.err" >&2
  return 1
}

group_root_pid() { sed -n 's/^pid *= *\([0-9]*\).*/\1/p' "$GROUP_DIR/contact" 2>/dev/null; }

group_stop() {
  [ -n "$GROUP_PID" ] || return 0
  local root i
  root="$(group_root_pid)"
  if [ -n "$root" ]; then kill -TERM "$root" 2>/dev/null || true; fi
  for i in $(seq 200); do
    kill -0 "$GROUP_PID" 2>/dev/null || break
    sleep 0.1
  done
  kill -KILL -- "-$GROUP_PID" 2>/dev/null || true
  wait "$GROUP_PID" 2>/dev/null || true
  GROUP_PID=""
}
