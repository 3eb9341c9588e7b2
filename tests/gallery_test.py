#!/usr/bin/python3
"""docs/GALLERY.md against the examples it shows (standard library only): a section for every
examples/*.toml and none for an example that is gone, and every image it shows committed in
docs/gallery/ (or, for Entity's frames, docs/gallery-entity/) as a PNG 480 pixels wide, with
no image left over. The images themselves come
from scripts/gallery.sh, which renders the examples (too slow for every test run)."""

import os
import re
import struct
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def main():
    doc = open(os.path.join(ROOT, "docs", "GALLERY.md"), encoding="utf-8").read()
    examples = sorted(n[:-5] for n in os.listdir(os.path.join(ROOT, "examples")) if n.endswith(".toml"))
    sections = re.findall(r"^## `([^`]+)`$", doc, re.M)
    problems = []
    if sorted(sections) != examples:
        problems.append("sections %s, examples %s: run scripts/gallery.sh" % (sorted(sections), examples))
    shown = re.findall(r"!\[[^\]]*\]\((gallery(?:-entity)?/[^)]+\.png)\)", doc)
    for section in sections:
        body = doc.split("## `%s`" % section, 1)[1].split("\n## ", 1)[0]
        if not re.search(r"!\[[^\]]*\]\(gallery/", body):
            problems.append("section %s shows no image" % section)
    for rel in shown:
        path = os.path.join(ROOT, "docs", rel)
        try:
            with open(path, "rb") as f:
                head = f.read(24)
        except OSError:
            problems.append("%s is shown but not committed" % rel)
            continue
        if head[:8] != b"\x89PNG\r\n\x1a\n" or struct.unpack(">I", head[16:20])[0] != 480:
            problems.append("%s is not a PNG 480 pixels wide" % rel)
    on_disk = {folder + "/" + n for folder in ("gallery", "gallery-entity")
               for n in os.listdir(os.path.join(ROOT, "docs", folder))}
    for extra in sorted(on_disk - set(shown)):
        problems.append("%s is committed but not shown" % extra)
    for p in problems:
        print("gallery_test: " + p, file=sys.stderr)
    print("gallery_test: %d example(s), %d image(s)" % (len(sections), len(shown)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
