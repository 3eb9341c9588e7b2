#!/usr/bin/env bash
# Installs what is missing, builds heliograph (Release) and runs the whole test suite.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/deps.sh"
helio_install_deps
helio_build "$root"
cd "$root/build"
ctest --output-on-failure -j2 --timeout 600
