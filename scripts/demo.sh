#!/usr/bin/env bash
# README's main job: installs what is missing, builds heliograph, and runs the demo
# simulation rendering to PNGs, then makes the movie.
#   scripts/demo.sh [examples/X.toml]             compositor as its own MPI job (2 ranks)
#   scripts/demo.sh --embedded [examples/X.toml]  compositor as a thread of simulation rank 0
# Output: runs/<example>/<simulation name>/renders/*.png and one .mp4 per scene.
# The demo queues many frames per rank (its steps are nearly free) and ranks start at
# different speeds (kernel compiles), so the compositor keeps up to 96 frames in flight.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
embedded=0
if [ "${1:-}" = "--embedded" ]; then embedded=1; shift; fi
toml="$(realpath "${1:-$root/examples/turbulence_volume.toml}")"
source "$root/scripts/deps.sh"
helio_install_deps
helio_build "$root"
bin="$root/build/bin"
"$bin/helio-demo" --check "$toml" >/dev/null

name="$(basename "$toml" .toml)"
run="$root/runs/$name"
rm -rf "$run"
mkdir -p "$run"
cd "$run"
compositor=""
cleanup() { [ -n "$compositor" ] && kill "$compositor" 2>/dev/null || true; }
trap cleanup EXIT

if [ "$embedded" = 0 ]; then
  port=$(( 5700 + RANDOM % 2000 ))
  mpirun -n 2 --oversubscribe "$bin/helio-compositor" --listen "tcp://127.0.0.1:$port" \
    --contact "$run/compositor.contact" --max-frames 96 > compositor.log 2>&1 &
  compositor=$!
  for _ in $(seq 100); do [ -s compositor.contact ] && break; sleep 0.1; done
  [ -s compositor.contact ] || { echo "helio-compositor did not start:"; cat compositor.log; exit 1; }
  echo "heliograph demo: compositor group (2 ranks) on tcp://127.0.0.1:$port"
  export HELIO_COMPOSITOR="$run/compositor.contact"
else
  cat > "$run/embedded.toml" < "$toml"
  printf '\n[render.compositor]\n  mode = "embedded"\n' >> "$run/embedded.toml"
  toml="$run/embedded.toml"
  echo "heliograph demo: embedded compositor (a thread of simulation rank 0)"
fi

echo "heliograph demo: mpirun -n 4 helio-demo $(basename "$toml")"
mpirun -n 4 --oversubscribe "$bin/helio-demo" "$toml" 2> demo.err | tee demo.log | grep --line-buffered -E "^helio-demo"

if [ -n "$compositor" ]; then
  # The simulation has ended its session; let the group write its last frames, then stop it.
  for _ in $(seq 600); do grep -q "finished:" compositor.log && break; sleep 0.1; done
  root_pid="$(sed -n 's/^pid = //p' compositor.contact)"
  kill -TERM "$root_pid" 2>/dev/null || true  # the group writes what is in flight, then exits
  for _ in $(seq 200); do kill -0 "$compositor" 2>/dev/null || break; sleep 0.1; done
  compositor=""
fi

renders="$(find "$run" -type d -name renders | head -1)"
count=$(ls "$renders"/*.png 2>/dev/null | wc -l)
[ "$count" -gt 0 ] || { echo "no PNGs were written; see $run/demo.err and $run/compositor.log"; exit 1; }
echo "heliograph demo: $count PNG(s) in $renders"
/usr/bin/python3 "$root/scripts/render.py" movie -m "$renders" || echo "(movie not made)"
for prefix in $(ls "$renders" | sed -n 's/[0-9]\{8\}\.png$//p' | sort -u); do
  /usr/bin/python3 "$root/scripts/render.py" movie -p "$prefix" "$renders" >/dev/null 2>&1 || true
done
echo "heliograph demo: movies: $(ls "$renders"/*.mp4 2>/dev/null | tr '\n' ' ')"
