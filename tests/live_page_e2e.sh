#!/usr/bin/env bash
# helio-tap's live page in a real browser: a small demo through a compositor and
# `helio-tap --http`, the page loaded in headless Chromium, its images checked as they appear,
# update, survive a compositor restart, and show in a screenshot (tests/live_page_e2e.py does
# the work and says what it checks). Screenshots land in ARTIFACT_DIR (grid.png, viewer.png).
#   tests/live_page_e2e.sh BIN_DIR ARTIFACT_DIR
# Chromium is needed by this test only, so it is installed here rather than with the build
# dependencies; when it cannot be, the test fails saying so (it is never skipped).
set -euo pipefail
bin="$1"
artifacts="$2"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/deps.sh"  # helio_install_packages; Open MPI's settings for root and 2 cores
if ! command -v chromium >/dev/null 2>&1; then
  echo "live_page_e2e: installing Debian's chromium (needed by this test only)"
  if ! helio_install_packages chromium || ! command -v chromium >/dev/null 2>&1; then
    echo "live_page_e2e: FAILED: Debian's chromium is not installed and could not be installed" \
         "(apt-get install chromium, as root or through sudo); this test needs a real browser" >&2
    exit 1
  fi
fi
if [ ! -x /usr/bin/python3 ]; then
  echo "live_page_e2e: FAILED: /usr/bin/python3 (Debian's python3) is missing" >&2
  exit 1
fi
exec /usr/bin/python3 "$root/tests/live_page_e2e.py" "$bin" "$artifacts"
