#!/usr/bin/env bash
# Regenerates docs/GALLERY.md and its images: every examples/*.toml rendered through
# helio-demo (scripts/render_examples.sh: 4 ranks, embedded compositor), the last frame of
# each scene scaled to 480 pixels wide with ffmpeg, written to docs/gallery/<example>_<scene>.png,
# and one section per example with its own description (the TOML's opening comment).
#   scripts/gallery.sh        (every example: the page lists them all; about 40 s on 2 cores)
# Needs a build in build/ and ffmpeg.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
command -v ffmpeg > /dev/null || { echo "gallery: ffmpeg is needed (Debian: apt install ffmpeg)" >&2; exit 1; }
[ $# -eq 0 ] || { echo "usage: $0 (it renders every example)" >&2; exit 2; }
names=($(ls "$root/examples" | sed -n 's/\.toml$//p'))
work="$(mktemp -d /tmp/helio-gallery-XXXXXX)"
trap 'rm -rf "$work"' EXIT
bash "$root/scripts/render_examples.sh" "$work" "${names[@]}"
rm -rf "$root/docs/gallery"
mkdir -p "$root/docs/gallery"
doc="$root/docs/GALLERY.md"
{
  echo "# Gallery"
  echo
  echo "What each example in \`examples/\` draws: the last frame of every scene in the order of"
  echo "its \`[[render.scene]]\` list, scaled to 480 pixels wide (a run writes them at full size)."
  echo "\`scripts/gallery.sh\` renders every example with helio-demo (4 ranks) and rewrites this"
  echo "page and \`docs/gallery/\`; run it again after a change that alters a picture."
  for name in "${names[@]}"; do
    toml="$root/examples/$name.toml"
    echo
    echo "## \`$name\`"
    echo
    # The opening comment, less its first line's "helio-demo:" and the command line.
    sed -n '/^#/!q; s/^# \{0,1\}//p' "$toml" | grep -v '^ *mpirun ' | sed '1s/^helio-demo: \(.\)/\U\1/' | tr '\n' ' ' |
      sed 's/  */ /g; s/ $//'
    echo
    echo
    # Scenes in the order of the run's [[render.scene]] list: the PNGs' "scene" text.
    for prefix in $(ls "$work/$name" | sed -E 's/[0-9]{8}\.png$//' | sort -u); do
      last="$(ls "$work/$name/$prefix"*.png | sort | tail -1)"
      index="$(python3 -B -c 'import sys; sys.path.insert(0, sys.argv[1]); import render; print(render.png_text(sys.argv[2]).get("scene", ""))' \
        "$root/scripts" "$last")"
      echo "${index:-0} $prefix $last"
    done | sort -n | while read -r _ prefix last; do
      img="gallery/${name}_${prefix%_}.png"
      ffmpeg -v error -nostdin -y -i "$last" -vf "scale=480:-2:flags=lanczos" "$root/docs/$img"
      echo "![$name, ${prefix%_} (cycle $(basename "$last" .png | grep -o '[0-9]\{8\}$'))]($img)"
    done
  done
  # Entity's frames (integrations/entity/run.sh makes them; docs/gallery-entity/ is kept).
  cat "$root/integrations/entity/gallery.md"
} > "$doc.tmp"
mv "$doc.tmp" "$doc"
echo "gallery: wrote $doc and $(ls "$root/docs/gallery" | wc -l) image(s)"
