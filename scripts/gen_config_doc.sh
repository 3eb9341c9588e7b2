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
