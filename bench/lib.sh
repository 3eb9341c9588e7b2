# Functions shared by bench/run.sh and the suites (bench/suite_*.sh source it).

# Packages only the benchmarks need (the peers, virtual X for VTK). Add to this list rather
# than installing from a suite.
HELIO_BENCH_PACKAGES=(python3-numpy python3-matplotlib python3-vtk9 python3-yt xvfb)

# Needs scripts/deps.sh sourced first (bench/run.sh does).
bench_install_extras() { helio_install_packages "${HELIO_BENCH_PACKAGES[@]}"; }

# Debian's own interpreter: the python3 first on PATH may be a build that cannot see
# Debian's numpy and matplotlib.
bench_find_python() {
  local py
  for py in /usr/bin/python3 "$(command -v python3 || true)"; do
    [ -x "$py" ] && "$py" -c "import numpy, matplotlib" 2>/dev/null && { echo "$py"; return 0; }
  done
  echo "bench: no Python 3 with numpy and matplotlib found (install python3-numpy python3-matplotlib)" >&2
  return 1
}

# bench_summary SUITE FIGURE VALUE UNIT [NOTE]: one headline figure for the summary table.
bench_summary() {
  local note="${5:-}"
  local figure="$2"  # quoted like the note: a figure's name may hold commas ("(turbulent, steep band, 512^2)")
  printf '%s,"%s",%s,%s,"%s"\n' "$1" "${figure//\"/\'}" "$3" "$4" "${note//\"/\'}" >> "$HELIO_RESULTS/summary.csv"
}

# bench_run_stamp SUITE COMMIT [QUICK]: when and at which commit SUITE's summary rows were
# measured (bench/results/summary_runs.csv, one row per suite), so a rerun of some suites
# leaves the others' dates standing in PERFORMANCE.md.
bench_run_stamp() {
  local f="$HELIO_RESULTS/summary_runs.csv" kind="bench/run.sh"
  [ "${3:-0}" = 1 ] && kind="bench/run.sh --quick"
  [ -f "$f" ] || echo "suite,date,commit,how" > "$f"
  awk -F, -v s="$1" 'NR == 1 || $1 != s' "$f" > "$f.tmp" && mv "$f.tmp" "$f"
  printf '%s,%s,%s,%s\n' "$1" "$(date -u '+%Y-%m-%d %H:%M UTC')" "$2" "$kind" >> "$f"
}

# Drops a suite's old summary rows before it runs again.
bench_summary_clear() {
  local f="$HELIO_RESULTS/summary.csv"
  [ -f "$f" ] || return 0
  awk -F, -v s="$1" 'NR == 1 || $1 != s' "$f" > "$f.tmp" && mv "$f.tmp" "$f"
}
