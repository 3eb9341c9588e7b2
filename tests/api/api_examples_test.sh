#!/usr/bin/env bash
# The C and Fortran examples against the C++ demo: islands_c and islands_fortran render the
# same TOML as helio-demo (2D and 3D), on 2 ranks, once with the embedded compositor and once
# through an external helio-compositor group; every frame must match helio-demo's within
# 1 LSB. Usage: api_examples_test.sh BIN_DIR SOURCE_DIR ["islands_c islands_fortran"]
set -euo pipefail
bin="$(cd "$1" && pwd)"
src="$(cd "$2" && pwd)"
programs="${3:-islands_c islands_fortran}"
. "$src/tests/e2e_lib.sh"

# run NAME FOLDER PROGRAM ARGS...: the program on 2 ranks in FOLDER, its output kept.
run() {
  local name="$1" dir="$2"
  shift 2
  mkdir -p "$dir"
  if ! (cd "$dir" && mpiexec -n 2 --oversubscribe "$@" > run.log 2>&1); then
    echo "$name failed:"
    cat "$dir/run.log"
    return 1
  fi
}

# same_frames NAME REF_DIR DIR: DIR holds every frame of REF_DIR, each within 1 LSB.
same_frames() {
  local name="$1" ref="$2" dir="$3" n=0 f
  for f in $(cd "$ref" && find . -name '*.png' | sort); do
    [ -f "$dir/$f" ] || { echo "$name: missing $f"; return 1; }
    "$bin/png_diff" "$ref/$f" "$dir/$f" 1 > "$work/diff.txt" || { echo "$name: $f: $(cat "$work/diff.txt")"; return 1; }
    n=$((n + 1))
  done
  [ "$n" -gt 0 ] || { echo "$name: helio-demo wrote no frame in $ref"; return 1; }
  echo "$name: $n frame(s) within 1 LSB of helio-demo's ($(cat "$work/diff.txt"))"
}

for case in islands_2d islands_3d; do
  toml="$src/examples/api/$case.toml"
  run "helio-demo $case" "$work/demo/$case" "$bin/helio-demo" "$toml" --steps 2
  for program in $programs; do
    run "$program $case (embedded)" "$work/$program/$case" "$bin/$program" "$toml" 2 2.0
    grep -q "frames=[1-9][0-9]* dropped=0" "$work/$program/$case/run.log" ||
      { echo "$program $case: no frames or some dropped:"; cat "$work/$program/$case/run.log"; exit 1; }
    same_frames "$program $case embedded" "$work/demo/$case" "$work/$program/$case"
  done
done

# A Fortran code that rebalances: its slab cuts move by a cell after every frame
# (helio_relayout); its frames still match helio-demo's.
if [[ " $programs " == *" islands_fortran "* ]]; then
  run "islands_fortran islands_3d (rebalancing)" "$work/rebalance" "$bin/islands_fortran" \
    "$src/examples/api/islands_3d.toml" 2 2.0 rebalance
  grep -q "relayout" "$work/rebalance/run.log" || { echo "no relayout was logged:"; cat "$work/rebalance/run.log"; exit 1; }
  same_frames "islands_fortran islands_3d rebalancing" "$work/demo/islands_3d" "$work/rebalance"
fi

# An external compositor group of 2 ranks; the programs send to it in turn, 2D and 3D. It
# writes each session's frames where the simulation runs (the folder the session names).
start_compositor "$bin" 2 "$work/compositor.log"
for case in islands_2d islands_3d; do
  for program in $programs; do
    out="$work/external/$program/$case"
    mkdir -p "$out"
    (cd "$out" && HELIO_COMPOSITOR="$work/compositor.contact" mpiexec -n 2 --oversubscribe \
       "$bin/$program" "$src/examples/api/$case.toml" 2 2.0 > run.log 2>&1) ||
      { echo "$program $case (external) failed:"; cat "$out/run.log"; exit 1; }
    grep -q "compositor: external" "$out/run.log" ||
      { echo "$program $case: not through the external compositor:"; cat "$out/run.log"; exit 1; }
  done
done
stop_compositor "external" "$work/compositor.log" 20
for case in islands_2d islands_3d; do
  for program in $programs; do
    same_frames "$program $case external" "$work/demo/$case" "$work/external/$program/$case"
  done
done
