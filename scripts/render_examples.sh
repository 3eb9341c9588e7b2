#!/usr/bin/env bash
# Renders every examples/*.toml through helio-demo (4 simulation ranks, embedded compositor)
# and gathers the PNGs in OUT/<example>/. Two such folders, made before and after a change
# that must not alter any image, compare with `cmp` file by file (the PNGs hold no clock).
#   scripts/render_examples.sh OUT [--steps N] [--ranks N] [EXAMPLE...]
# --steps N cuts each run to N simulation steps (fewer frames, same pictures per frame).
# Needs a build in build/ (scripts/test.sh or scripts/demo.sh make one).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -ge 1 ] || { echo "usage: $0 OUT [--steps N] [--ranks N] [EXAMPLE...]" >&2; exit 2; }
out="$(realpath -m "$1")"; shift
steps="" ranks=4 names=()
while [ $# -gt 0 ]; do
  case "$1" in
    --steps) steps="$2"; shift 2 ;;
    --ranks) ranks="$2"; shift 2 ;;
    *) names+=("$1"); shift ;;
  esac
done
[ ${#names[@]} -gt 0 ] || names=($(ls "$root/examples" | sed -n 's/\.toml$//p'))
source "$root/scripts/deps.sh"
bin="$root/build/bin"
[ -x "$bin/helio-demo" ] || { echo "no $bin/helio-demo: build first (scripts/test.sh)" >&2; exit 1; }
mkdir -p "$out"
for name in "${names[@]}"; do
  toml="$root/examples/$name.toml"
  [ -f "$toml" ] || { echo "no example $toml" >&2; exit 1; }
  work="$(mktemp -d)"
  if [ -n "$steps" ]; then
    sed -E "s/^([[:space:]]*steps[[:space:]]*=)[[:space:]]*[0-9]+/\1 $steps/" "$toml" > "$work/run.toml"
  else
    cp "$toml" "$work/run.toml"
  fi
  printf '\n[render.compositor]\n  mode = "embedded"\n' >> "$work/run.toml"
  start=$(date +%s)
  if ! (cd "$work" && mpirun -n "$ranks" --oversubscribe "$bin/helio-demo" run.toml > demo.log 2> demo.err); then
    echo "$name: helio-demo failed; its log:" >&2
    cat "$work/demo.err" >&2
    exit 1
  fi
  rm -rf "${out:?}/$name"
  mkdir -p "$out/$name"
  find "$work" -path '*/renders/*.png' -exec cp {} "$out/$name/" \;
  echo "$name: $(ls "$out/$name" | wc -l) PNG(s) in $(( $(date +%s) - start )) s"
  rm -rf "$work"
done
