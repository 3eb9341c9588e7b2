#!/usr/bin/env bash
# README's main job: installs what is missing, builds heliograph, and renders.
# Until the demo simulation lands this draws the chart of every built-in colormap.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/deps.sh"
helio_install_deps
helio_build "$root"
out="$root/build/renders"
mkdir -p "$out"
"$root/build/bin/helio-colormaps" "$out/colormaps.png"
echo "heliograph demo: wrote $out/colormaps.png"
