#!/usr/bin/env bash
# Two hosts for real (#17): the simulation ranks (tests/daemon/fault_sim.cpp, 4 ranks, a frame
# every 50 ms) and a 2-rank compositor group run in two network namespaces this test makes,
# joined by a veth pair whose addresses exist only inside them, so every tile crosses a real
# (virtual) link off loopback, with CURVE as the compositor requires there. Then, while frames
# stream: a bandwidth cap on the link (tc tbf), and a 5 s partition (the link set down).
# Asserted: frames are delayed or dropped, never cut (no INCOMPLETE frame) nor corrupt (every
# PNG's chunks and image data check); delivery resumes after the partition; both sides count
# what they sent, dropped and wrote; every wait is bounded and both jobs end. The namespaces,
# the link and every process are removed at the end. Without root or network namespaces the
# test says so and is skipped (exit 77), never passed silently.
#
#   two_hosts_e2e.sh BIN_DIR FAULT_SIM
set -euo pipefail
bin="$(cd "$1" && pwd)"
fault_sim="$(realpath "$2")"
source "$(dirname "${BASH_SOURCE[0]}")/e2e_lib.sh"  # $work, pids, e2e_cleanup
cd "$work"

skip() {
  echo "two_hosts_e2e: SKIPPED: $*"
  exit 77
}
command -v ip > /dev/null || skip "no ip(8) here (Debian's iproute2)"
[ "$(id -u)" -eq 0 ] || skip "network namespaces need root"
for tool in tc python3; do
  command -v "$tool" > /dev/null || { echo "two_hosts_e2e: FAILED: $tool is missing (scripts/deps.sh installs it)"; exit 1; }
done

id=$$
sim_ns="helio_sim_$id" comp_ns="helio_comp_$id"
sim_if="hs$id" comp_if="hc$id"
net="10.213.$((id % 200 + 20))"
teardown() {
  # The jobs first (mpiexec and, should it leave them, its ranks, found by namespace), then
  # the namespaces: deleting one deletes its veth end, once nothing runs in it.
  for p in "${pids[@]}"; do kill -TERM "$p" 2> /dev/null || true; done
  sleep 0.5
  for ns in "$sim_ns" "$comp_ns"; do
    ip netns pids "$ns" 2> /dev/null | xargs -r kill -9 2> /dev/null || true
  done
  ip netns del "$sim_ns" 2> /dev/null || true
  ip netns del "$comp_ns" 2> /dev/null || true
  e2e_cleanup
}
trap teardown EXIT
ip netns add "$sim_ns" 2> netns.err || skip "cannot make a network namespace: $(cat netns.err)"
ip netns add "$comp_ns"
ip link add "$sim_if" type veth peer name "$comp_if" 2> veth.err || skip "cannot make a veth pair: $(cat veth.err)"
ip link set "$sim_if" netns "$sim_ns"
ip link set "$comp_if" netns "$comp_ns"
ip -n "$sim_ns" addr add "$net.1/24" dev "$sim_if"
ip -n "$comp_ns" addr add "$net.2/24" dev "$comp_if"
for ns in "$sim_ns" "$comp_ns"; do ip -n "$ns" link set lo up; done
ip -n "$sim_ns" link set "$sim_if" up
ip -n "$comp_ns" link set "$comp_if" up
in_sim() { ip netns exec "$sim_ns" "$@"; }
in_comp() { ip netns exec "$comp_ns" "$@"; }

fail() {
  echo "two_hosts_e2e: FAILED: $*"
  echo "--- compositor log (last lines)"; tail -15 compositor.log 2> /dev/null || true
  echo "--- simulation log (last lines)"; tail -15 sim.err 2> /dev/null || true
  exit 1
}
# complete / incomplete frames the group has written so far
complete() { grep -c ", complete, received" compositor.log || true; }
wait_for() {  # wait_for SECONDS WHAT CONDITION...
  local limit="$1" what="$2"
  shift 2
  for _ in $(seq $((limit * 10))); do
    "$@" && return 0
    kill -0 "$sim" 2> /dev/null || fail "the simulation ended while waiting for $what"
    sleep 0.1
  done
  fail "$what did not happen within $limit s"
}
at_least() { [ "$(complete)" -ge "$1" ]; }
max_cycle() { ls sim/faults/renders 2> /dev/null | sed -n 's/^N_0*\([0-9][0-9]*\)\.png$/\1/p' | sort -n | tail -1; }

"$bin/helio-compositor" --keygen keys > keygen.log 2>&1 || fail "helio-compositor --keygen: $(cat keygen.log)"
port=$((20000 + RANDOM % 10000))
in_comp mpiexec -n 2 --oversubscribe "$bin/helio-compositor" --listen "tcp://$net.2:$port" \
  --curve-secret keys/server.key --contact "$work/compositor.contact" --output-root "$work" --verbose > compositor.log 2>&1 &
compositor_pid=$!
pids+=("$compositor_pid")
for _ in $(seq 600); do [ -s compositor.contact ] && break; kill -0 "$compositor_pid" 2> /dev/null || break; sleep 0.1; done
[ -s compositor.contact ] || fail "the compositor did not start"
grep -q "endpoints = \[\"tcp://$net.2:$port\", \"tcp://$net.2:$((port + 1))\"\]" compositor.contact ||
  fail "the contact file does not name the link's address: $(grep endpoints compositor.contact)"

# The session's frame timeout (30 s) outlasts the partition: a frame held up by it is delayed.
in_sim env HELIO_COMPOSITOR="$work/compositor.contact" mpiexec -n 4 --oversubscribe "$fault_sim" sim STOP \
  --pace-ms 50 --max-steps 100000 --frame-timeout 30 --curve keys > sim.out 2> sim.err &
sim=$!
pids+=("$sim")
t0=$(date +%s.%N)
wait_for 90 "10 frames over the link" at_least 10
grep -q "connected to 2 compositor rank(s) from $work/compositor.contact (CURVE)" sim.err ||
  fail "the simulation did not connect with CURVE"
since() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }
echo "link: 10 frames complete over $net.1 -> $net.2 (CURVE) after $(since "$t0") s"

# A bandwidth cap on what the simulation sends (tbf on its end of the link), below the run's
# rate (about 2.5 Mbit/s). Its queue holds 10 s, so the cap delays packets rather than drops
# them: a lossy link would also add TCP's retransmission back-off, which can hold a tile
# beyond the frame timeout (then the frame is written incomplete by design: see the note).
in_sim tc qdisc add dev "$sim_if" root tbf rate 1mbit burst 32kbit latency 10s 2> tc.err ||
  fail "cannot cap the link with tc tbf: $(cat tc.err)"
before=$(complete)
sleep 3
capped=$(( $(complete) - before ))
[ "$capped" -gt 0 ] || fail "no frame came through the 1 Mbit/s cap in 3 s"
echo "capped at 1 Mbit/s: $capped frames complete in 3 s"
in_sim tc qdisc del dev "$sim_if" root

# A 5 s partition: the link goes down under the streaming ranks, then comes back.
wait_for 20 "a frame after the cap" at_least $((before + capped + 1))
cut_at=$(max_cycle)
written_before=$(complete)
in_sim ip link set "$sim_if" down
sleep 5
during=$(( $(complete) - written_before ))
in_sim ip link set "$sim_if" up
up_at=$(date +%s.%N)
wait_for 60 "frames after the partition" at_least $((written_before + during + 20))
resumed_s=$(since "$up_at")

touch STOP
for _ in $(seq 600); do kill -0 "$sim" 2> /dev/null || break; sleep 0.1; done
kill -0 "$sim" 2> /dev/null && fail "a simulation rank hangs 60 s after STOP"
wait "$sim" || fail "the simulation exited non-zero"
for _ in $(seq 100); do grep -q "session .* finished" compositor.log && break; sleep 0.1; done
root_pid=$(sed -n 's/^pid = //p' compositor.contact)
kill -TERM "$root_pid" 2> /dev/null || fail "the compositor's root rank (pid $root_pid) was gone before SIGTERM"
for _ in $(seq 200); do kill -0 "$compositor_pid" 2> /dev/null || break; sleep 0.1; done
kill -0 "$compositor_pid" 2> /dev/null && fail "the compositor still runs 20 s after SIGTERM"
wait "$compositor_pid" || fail "the compositor exited non-zero"

# Nothing cut, nothing corrupt, every gap counted.
grep -q "INCOMPLETE" compositor.log && fail "a frame was cut: $(grep -m1 INCOMPLETE compositor.log)"
grep -q "NOT WRITTEN" compositor.log && fail "a frame was not written: $(grep -m1 'NOT WRITTEN' compositor.log)"
python3 - sim/faults/renders << 'PY' || fail "a PNG does not check"
import os, struct, sys, zlib
folder = sys.argv[1]
names = sorted(n for n in os.listdir(folder) if n.endswith(".png"))
for n in names:
    data = open(os.path.join(folder, n), "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", n
    at, idat, seen = 8, b"", []
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        crc, = struct.unpack(">I", data[at + 8 + length:at + 12 + length])
        assert zlib.crc32(kind + body) & 0xFFFFFFFF == crc, f"{n}: bad CRC in {kind}"
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
        if kind == b"IDAT":
            idat += body
        seen.append(kind)
        at += 12 + length
    assert seen[0] == b"IHDR" and seen[-1] == b"IEND", n
    channels = {2: 3, 6: 4}[colour]
    assert len(zlib.decompress(idat)) == height * (1 + width * channels * depth // 8), f"{n}: short image data"
print(f"{len(names)} PNGs check (chunks, CRCs, image data)")
PY
sent=$(sed -n 's/.*ended by the simulation: last cycle [0-9]*, \([0-9]*\) frame(s) sent, \([0-9]*\) dropped.*/\1 \2/p' compositor.log | tail -1)
finished=$(grep -o "finished: [0-9]* frame(s) written, [0-9]* incomplete, [0-9]* failed" compositor.log | tail -1)
pngs=$(ls sim/faults/renders | grep -c '^N_' || true)
read -r sent_n dropped_n <<< "$sent"
[ -n "$sent_n" ] || fail "the session's end was not logged"
[ "$pngs" -eq "$sent_n" ] || fail "rank 0 sent $sent_n frames but $pngs were written"
after=$(ls sim/faults/renders | sed -n 's/^N_0*\([0-9][0-9]*\)\.png$/\1/p' | sort -n | awk -v c="$cut_at" '$1 > c' | head -1)
echo "partition 5 s: $during frame(s) written while the link was down; the first cycle after the cut, $after" \
  "(the last before it $cut_at), came through; 20 more frames within $resumed_s s of the link's return"
echo "simulation: $(grep -o 'fault_sim: .*' sim.out); rank 0 sent $sent_n, dropped $dropped_n"
echo "compositor: $finished; $pngs PNGs"
echo "two_hosts_e2e: ok (namespaces $sim_ns / $comp_ns, veth $net.1 <-> $net.2)"
