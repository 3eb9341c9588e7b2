#!/usr/bin/env bash
# Writes docs/CONFIG.md from the code's own key table (helio-config reference --markdown).
# --check: exit 1 when the committed file differs from what the code says (run by ctest).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${HELIO_BIN:-$root/build/bin}"
doc="$root/docs/CONFIG.md"
render() {
  cat <<'HEAD'
# Configuration keys

Every key heliograph reads from a simulation's TOML file, with its type, default, range and
meaning. This file is generated from the parser's own key table by
`scripts/gen_config_doc.sh` (`build/bin/helio-config reference --markdown`), and a test fails
when the two differ. Check a file before a long run with `build/bin/helio-config check run.toml`.

HEAD
  "$bin/helio-config" reference --markdown
  cat <<'TAIL'

## Automatic colour ranges

In situ nobody knows a field's range before the run, so a scene's `min` and `max` are
optional: an end the file leaves out comes from the data, each frame, over every rank's cells
(not only the rank that writes the PNG). `range = "auto"` takes both ends from the data even
where they are given; `range = "fixed"` keeps the old defaults 0 and 1 for an end not given.

- `range_policy` says how the range moves from frame to frame: `"grow"` (the default) only
  widens, so a colour means the same value all through a movie; `"frame"` fits every frame
  anew; `"first"` is set by the first frame and kept (and costs nothing after it).
- `range_percentiles = [0.5, 99.5]` puts the automatic ends at those percentiles rather than
  at the extremes, so a few hot cells do not wash out the rest. They come from two histograms
  summed over the ranks: 4096 bins even in the floats' own order (about logarithmic in |v|,
  so a single huge value does not crowd the rest into one bin), then 4096 within the bin that
  holds each end. Each end lands within a few hundred float ulps of the exact percentile.
- A log scene takes its range from the positive values only. NaN and Inf never count. A frame
  without a usable value keeps the range before it (0..1, or 1..10 for log, before the first);
  a constant field gets a range around its value.
- The colorbar shows the range the frame used, and its PNG records it in the `min` and `max`
  text chunks, frame by frame.

The step pays for it: render() scans each automatic scene's cells, about as long as one copy
of the block, and adds one small reduction per call for all of them; percentiles cost three
more passes over the block (about 20 copies of it) and two more reductions (`docs/PERFORMANCE.md`, "Automatic ranges"). A fixed
range, or `"first"` after its first frame, costs nothing.
Field-line colours (`render.fieldlines.min`/`max`, automatic when min >= max) come from the
lines each frame draws, and follow `render.fieldlines.range_policy` the same way (`"grow"`
by default).
TAIL
}
if [ "${1:-}" = "--check" ]; then
  if ! diff -u "$doc" <(render); then
    echo "docs/CONFIG.md is out of date: run scripts/gen_config_doc.sh" >&2
    exit 1
  fi
  exit 0
fi
render > "$doc"
echo "wrote $doc"
