#!/usr/bin/env bash
# Runs the Entity setups of runs/ (a 3D turbulence box, SR; a 2D magnetosphere on a
# quasi-spherical grid; the GR Wald problem on a quasi-Kerr-Schild grid) on 2 ranks, each
# four ways: without rendering, through heliograph with its embedded compositor, through
# heliograph with an external helio-compositor, and with Entity's own renderer (the raytrace
# branch). Prints one table row per run (markdown, also in WORK/results.md) and leaves the
# frames in WORK/runs/<case>/<way>/. Not part of CI (see build.sh).
#
#   bash integrations/entity/run.sh [WORK] [CASE...]      (after build.sh, same WORK)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
work="$(cd "${1:-entity-work}" && pwd)"
[ $# -gt 0 ] && shift
cases=(turbulence_3d magnetosphere_2d wald_gr)
[ $# -gt 0 ] && cases=("$@")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# One OpenMP thread per rank for Entity's kernels; ranks unbound so that PoCL's thread
# ([render] device_threads = 1) can use the other core.
export OMP_NUM_THREADS=1 OMP_PROC_BIND=false
# More threads than cores (2 ranks, PoCL's, the compositor's): ranks waiting in MPI yield the
# core instead of spinning on it.
export OMPI_MCA_mpi_yield_when_idle=1
pgen_of() { case "$1" in turbulence_3d) echo turbulence;; magnetosphere_2d) echo magnetosphere;; wald_gr) echo wald;; esac; }

# REPEAT runs (default 3) of entity.xc on 2 ranks in DIR/1, DIR/2, ... with TOML, each with
# /usr/bin/time's wall and CPU seconds; the table takes the fastest (the machine is shared).
repeat="${REPEAT:-3}"
entity_run() {
  local exe="$1" dir="$2" toml="$3" r
  shift 3
  for r in $(seq "${FIRST:-1}" "${LAST:-$repeat}"); do
    mkdir -p "$dir/$r"
    cp "$toml" "$dir/$r/"
    (cd "$dir/$r" && env "$@" /usr/bin/time -f "%e %U %S" -o time.txt \
       mpiexec -n 2 --bind-to none "$exe" -input "$(basename "$toml")" > run.log 2>&1) ||
      { echo "run in $dir/$r failed:"; tail -30 "$dir/$r/run.log"; return 1; }
  done
}

# A table row from a run's folder (OFF: the run without rendering, for what rendering added).
row() {
  /usr/bin/python3 - "$@" <<'PY'
import glob, os, re, sys
case, way, d, off = sys.argv[1:5]
def ms(text):
    total = 0.0
    for v, u in re.findall(r"([\d.]+)(ms|µs|ns|s|m|h)\b", text):
        total += float(v) * {"h": 3.6e6, "m": 6e4, "s": 1e3, "ms": 1.0, "µs": 1e-3, "ns": 1e-6}[u]
    return total
def one(d):  # Entity's loop time (its last "Elapsed time"), steps, CPU seconds of all ranks
    log = open(os.path.join(d, "run.log"), errors="replace").read()
    wall, user, sys_ = (float(x) for x in open(os.path.join(d, "time.txt")).read().split()[-3:])
    steps = int(re.search(r"Runtime: .*\[(\d+) steps\]", log).group(1))
    return ms(re.findall(r"Elapsed time: ([^\n]*)", log)[-1]), user + sys_, steps, log, d
def run(d):  # the fastest of the repeats
    return min(one(r) for r in sorted(glob.glob(os.path.join(d, "[0-9]*"))))
loop, cpu, steps, log, best = run(d)
loop0, cpu0, _, _, _ = run(off)
pngs = glob.glob(os.path.join(best, "**", "*.png"), recursive=True)
n = len(pngs)
kb = sum(os.path.getsize(p) for p in pngs) / max(1, n) / 1024
h = re.search(r"heliograph: frames=(\d+) dropped=(\d+) calls=(\d+) blocked_ms_median=([\d.]+) "
              r"source_ms_median=([\d.]+) render_ms_median=([\d.]+)", log)
held = f"{h.group(4)} (source {h.group(5)})" if h else ""
background = h.group(6) if h else ""
added = f"{(loop - loop0) / n:.0f}" if n else ""
cpu_added = f"{(cpu - cpu0) / n:.2f}" if n else ""
print(f"| {case} | {way} | {loop / steps:.1f} | {n} | {added} | {cpu_added} | {held} | {background} | {kb:.0f} |")
print(f"{case} {way}: best of {len(glob.glob(os.path.join(d, '[0-9]*')))} runs, {best}", file=sys.stderr)
PY
}

results="$work/results.md"
{
  echo "| case | way | ms per step | scene-frames | loop ms added per scene-frame | CPU s added per scene-frame | heliograph: ms render() holds the step, median | heliograph: background ms per scene-frame, median | PNG KB, mean |"
  echo "|---|---|---:|---:|---:|---:|---|---:|---:|"
} | tee "$results"
for case in "${cases[@]}"; do
  p="$(pgen_of "$case")"
  toml="$here/runs/$case.toml"
  out="$work/runs/$case"
  rm -rf "$out"
  # Without rendering: the same file with the render table switched off.
  mkdir -p "$out/off"
  sed '/^\[output.render\]/,/^  \[/ s/^  enable\( *\)= true/  enable\1= false/' "$toml" > "$out/off.toml"
  entity_run "$work/build-$p/src/entity.xc" "$out/off" "$out/off.toml"
  row "$case" "no rendering" "$out/off" "$out/off" | tee -a "$results"
  entity_run "$work/build-$p/src/entity.xc" "$out/embedded" "$toml"
  row "$case" "heliograph, embedded compositor" "$out/embedded" "$out/off" | tee -a "$results"
  # External: a 1-rank helio-compositor group on loopback, one per run (2 cores: the
  # simulation has both).
  for r in $(seq "$repeat"); do
    ext="$out/external/$r"
    mkdir -p "$ext"
    port=$(( 20000 + RANDOM % 12000 ))
    (cd "$ext" && mpiexec -n 1 "$work/heliograph/bin/helio-compositor" --listen "tcp://127.0.0.1:$port" \
       --contact compositor.contact > compositor.log 2>&1) &
    comp=$!
    for _ in $(seq 300); do [ -s "$ext/compositor.contact" ] && break; sleep 0.1; done
    FIRST=$r LAST=$r entity_run "$work/build-$p/src/entity.xc" "$out/external" "$toml" \
      HELIO_COMPOSITOR="$ext/compositor.contact"
    kill -TERM "$(sed -n 's/^pid = //p' "$ext/compositor.contact")" 2>/dev/null || true
    wait "$comp" || true
  done
  row "$case" "heliograph, external compositor" "$out/external" "$out/off" | tee -a "$results"
  entity_run "$work/raytrace-$p/src/entity.xc" "$out/raytrace" "$toml"
  row "$case" "Entity's raytrace renderer" "$out/raytrace" "$out/off" | tee -a "$results"
done
echo "frames in $work/runs/<case>/<way>/; table in $results"
