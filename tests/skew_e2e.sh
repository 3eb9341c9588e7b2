#!/usr/bin/env bash
# Frames are complete or not sent (#17): under ordinary start-up skew, 8 simulation ranks and
# an external 2-rank compositor group on the machine's 2 cores, a tiny image, a frame every
# step and every default, each repetition writes every frame of the run, complete, and each
# the same bytes as the embedded mode's. (Before the ranks agreed on drops, 3 to 5 of these 14
# frames came out INCOMPLETE: each rank dropped from its own queue.) With a third argument
# (flood_sender's path), one more repetition runs under the flood test's hostile traffic: a
# sender with the token sending, for the whole run, tiles of sessions that never begin, of
# bogus sessions whose frames never complete, under a wrong token and far too large. Everything
# it starts, it stops (trap).
set -euo pipefail
bin="$1"
reps="${2:-3}"
flooder="${3:-}"
source "$(dirname "${BASH_SOURCE[0]}")/e2e_lib.sh"  # $work, cleanup, start_compositor
cd "$work"
cat > skew.toml <<'TOML'
[simulation]
  name   = "skew"
  engine = "srpic"
[grid]
  resolution = [200, 150]
  extent     = [[-20.0, 20.0], [-15.0, 15.0]]
  [grid.metric]
    metric = "minkowski"
[[particles.species]]
  label  = "e-"
  mass   = 1.0
  charge = -1.0
[[particles.species]]
  label  = "e+"
  mass   = 1.0
  charge = 1.0
[demo]
  problem = "islands"
  steps   = 6
  dt      = 2.0
  seed    = 1
[render]
  enable   = true
  interval = 1
  width    = 200
  height   = 150
  [[render.scene]]
    field    = "N"
    log      = true
    min      = 0.1
    max      = 10.0
  [[render.scene]]
    field    = "Jz"
    min      = -1.5
    max      = 1.5
    colormap = "cool2warm"
TOML

# The embedded mode, in a folder with no contact file: the frames to match.
mkdir emb
(cd emb && mpiexec -n 8 --oversubscribe "$bin/helio-demo" ../skew.toml > demo.log 2>&1) ||
  { echo "skew_e2e: the embedded run failed"; tail -20 emb/demo.log; exit 1; }
want=$(ls emb/skew/renders | wc -l)
[ "$want" -ge 14 ] || { echo "skew_e2e: the embedded run wrote $want frames, expected 14"; exit 1; }

runs=$reps
[ -n "$flooder" ] && runs=$((reps + 1))
for rep in $(seq "$runs"); do
  rm -rf skew
  start_compositor "$bin" 2 "$work/compositor.log" || exit 1
  flood=""
  if [ "$rep" -gt "$reps" ]; then  # the flood outlasts the demo; it is stopped with the group
    "$flooder" "$work/compositor.contact" "$work/flood.report" 120 > flood.log 2>&1 &
    flood=$!
    pids+=("$flood")
    sleep 1
  fi
  HELIO_COMPOSITOR="$work/compositor.contact" mpiexec -n 8 --oversubscribe "$bin/helio-demo" skew.toml > demo.log 2>&1 ||
    { echo "skew_e2e: run $rep: the demo failed"; tail -20 demo.log; exit 1; }
  if [ -n "$flood" ]; then
    kill -TERM "$flood" 2>/dev/null || true
    wait "$flood" 2>/dev/null || true
  fi
  # Under the flood the group still holds the flooder's never-completing frames, which it
  # writes, incomplete, before it exits: on a loaded machine that took 14 s once (CI with two
  # builds beside it), so that run gets longer.
  stop_compositor skew_e2e compositor.log "$([ -n "$flood" ] && echo 40 || echo 10)" || exit 1
  # The run's own frames (the flooder's bogus sessions write theirs, incomplete, elsewhere).
  grep "frame cycle" compositor.log | grep -F -- "/skew/renders/" > frames.log || true
  complete=$(grep -c "complete, received" frames.log || true)
  if grep -q "INCOMPLETE" frames.log || [ "$complete" -ne "$want" ]; then
    echo "skew_e2e: run $rep: $complete complete frame(s) of $want; the compositor's log:"
    grep -E "frame cycle|stopped" compositor.log | head -40
    grep -E "dropped|skipped" demo.log | head -5
    exit 1
  fi
  for f in emb/skew/renders/*.png; do
    cmp -s "$f" "skew/renders/$(basename "$f")" || { echo "skew_e2e: run $rep: $(basename "$f") differs from the embedded mode's"; exit 1; }
  done
  under=""
  [ -n "$flood" ] && under=" under the flood ($(grep -o '[0-9]* message(s) received' compositor.log | tail -1), $(grep -o '[0-9]* rejected' compositor.log | tail -1))"
  echo "run $rep$under: $complete of $want frames complete and identical to the embedded mode; $(grep -o 'dropped=[0-9]*' demo.log | head -1)"
done
echo "skew_e2e: ok"
