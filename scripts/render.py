#!/usr/bin/python3
"""heliograph's helper for rendered frames (standard library only, Python 3.9 or later).

  render.py preview [-o OUT] [-t TIME] [-s SCENE] sim.toml
      Runs helio-preview: draws the frame geometry a run would produce (domain and region
      outline, colorbar, time label) from the TOML alone and prints a one-line summary.
      helio-preview is looked up in $HELIO_BIN (a folder, or the program itself) when that is
      set, else beside this script (an installed bin/), else in ../build/bin next to it, else
      on PATH.

  render.py movie [-p PREFIX] [-c COLS] [-m] [-r FRAMERATE] [-z COMPRESSION] folder
      Encodes the frames <prefix><cycle, 8 digits>.png found in the folder into an H.264 MP4
      (libx264, yuv420p) with ffmpeg, written to <folder>/<name>.mp4, where <name> is the
      prefix without its trailing separator ("N_" -> N.mp4) or "merged" with -m. Frames are
      ordered by cycle; gaps in the cycle numbers are fine. With -m every scene found becomes
      one panel of a grid, row by row in the order of the run's [[render.scene]] list (the
      "scene" text heliograph writes into each PNG; by prefix for frames without it), and
      only the cycles present in every scene are kept. The grid leaves no panel empty: of the
      layouts that hold every scene exactly, the one nearest 16:9, unless -c sets the panels
      per row. Panels are padded to the largest frame, and the movie to even sizes, as
      yuv420p needs. The frame rate is 30 fps, or lower so that the movie lasts at least 3 s,
      unless -r (--fps) sets it.

Compression (-z) picks the x264 constant rate factor (CRF; lower means better quality and
larger files): CRF = min(51, 12 + 6 z), with preset "slow" at z = 0 and "medium" otherwise.
So 0 is near transparent (CRF 12), the default 1 visually lossless for renders (CRF 18),
2 about x264's own default (CRF 24), and every further step roughly halves the file size.
"""

import argparse
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile

PROG = "render.py"
FRAME_RE = re.compile(r"^(?P<prefix>.*)(?P<cycle>\d{8})\.png$")
BUILD_HINT = "build heliograph first: bash scripts/test.sh"


def fail(message):
    print("%s: error: %s" % (PROG, message), file=sys.stderr)
    return 1


# --- preview ---------------------------------------------------------------------------------

def find_helio_preview():
    """The helio-preview program, or None, and the places looked at."""
    looked = []
    env = os.environ.get("HELIO_BIN")
    if env:
        candidate = os.path.join(env, "helio-preview") if os.path.isdir(env) else env
        looked.append(candidate + " ($HELIO_BIN)")
        return (candidate if os.path.isfile(candidate) and os.access(candidate, os.X_OK) else None), looked
    here = os.path.dirname(os.path.realpath(__file__))
    for candidate in (os.path.join(here, "helio-preview"),
                      os.path.normpath(os.path.join(here, "..", "build", "bin", "helio-preview"))):
        looked.append(candidate)
        if os.path.isfile(candidate) and os.access(candidate, os.X_OK):
            return candidate, looked
    looked.append("PATH")
    return shutil.which("helio-preview"), looked


def cmd_preview(args):
    program, looked = find_helio_preview()
    if not program:
        return fail("helio-preview not found (looked in %s); %s" % (", ".join(looked), BUILD_HINT))
    argv = [program]
    if args.out is not None:
        argv += ["-o", args.out]
    argv += ["-t", repr(args.time), "-s", str(args.scene), args.toml]
    try:
        return subprocess.call(argv)
    except OSError as e:
        return fail("cannot run %s: %s" % (program, e))


# --- movie -----------------------------------------------------------------------------------

def png_size(path):
    """(width, height) from a PNG's IHDR chunk, or None when the file is not a PNG."""
    try:
        with open(path, "rb") as f:
            head = f.read(24)
    except OSError:
        return None
    if len(head) < 24 or head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def png_text(path):
    """The tEXt chunks ahead of a PNG's image data, as {key: value}; {} for anything unreadable."""
    out = {}
    try:
        with open(path, "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                return out
            while True:
                head = f.read(8)
                if len(head) < 8:
                    break
                length, kind = struct.unpack(">I4s", head)
                if kind in (b"IDAT", b"IEND"):
                    break
                data = f.read(length)
                f.read(4)  # CRC
                if kind == b"tEXt" and b"\0" in data:
                    key, value = data.split(b"\0", 1)
                    out[key.decode("latin-1")] = value.decode("latin-1")
    except OSError:
        pass
    return out


def scene_order(folder, scenes, prefixes, cycle):
    """The prefixes in the order of their scenes in the run's [[render.scene]] list (the "scene"
    text of their frame at `cycle`), or by name when some frame does not carry it."""
    index = {}
    for p in prefixes:
        value = png_text(os.path.join(folder, scenes[p][cycle])).get("scene", "")
        if not value.isdigit():
            print("%s: note: %s carries no scene index, so the panels go by file name"
                  % (PROG, scenes[p][cycle]), file=sys.stderr)
            return sorted(prefixes)
        index[p] = int(value)
    return sorted(prefixes, key=lambda p: (index[p], p))


def choose_grid(n, width, height):
    """(cols, rows) with cols * rows == n, so no panel is empty, whose movie is nearest 16:9."""
    best = None
    for cols in range(1, n + 1):
        if n % cols == 0:
            rows = n // cols
            score = abs(math.log(cols * width / (rows * height) / (16.0 / 9.0)))
            if best is None or score < best[0]:
                best = (score, cols, rows)
    return best[1], best[2]


def scan_frames(folder):
    """{prefix: {cycle: file name}} for every <prefix><8-digit cycle>.png in the folder."""
    scenes = {}
    for name in sorted(os.listdir(folder)):
        m = FRAME_RE.match(name)
        if m and os.path.isfile(os.path.join(folder, name)):
            scenes.setdefault(m.group("prefix"), {})[int(m.group("cycle"))] = name
    return scenes


def movie_name(prefix):
    stem = prefix.rstrip("_-. ")
    return (stem or "movie") + ".mp4"


def x264_settings(level):
    return min(51, 12 + 6 * level), ("slow" if level == 0 else "medium")


def describe(prefixes):
    return ", ".join("'%s'" % p for p in prefixes)


def link_sequence(folder, names, into):
    """Numbers the frames 0, 1, ... in `into` (links, or copies where links are refused), so the
    image2 reader sees no gaps."""
    os.makedirs(into)
    for i, name in enumerate(names):
        src = os.path.abspath(os.path.join(folder, name))
        dst = os.path.join(into, "%08d.png" % i)
        try:
            os.symlink(src, dst)
        except OSError:
            shutil.copyfile(src, dst)
    return os.path.join(into, "%08d.png")


def cmd_movie(args):
    folder = args.path
    if not os.path.isdir(folder):
        return fail("%s is not a folder of rendered PNGs" % folder)
    if args.cols is not None and args.cols < 1:
        return fail("-c/--cols must be at least 1, got %d" % args.cols)
    if args.framerate is not None and not args.framerate > 0:
        return fail("-r/--framerate must be > 0, got %s" % args.framerate)
    if args.compression < 0:
        return fail("-z/--compression must be 0 or more, got %d" % args.compression)
    ffmpeg = shutil.which("ffmpeg")
    if not ffmpeg:
        return fail("ffmpeg not found on PATH; install it (Debian: apt install ffmpeg) and retry")

    scenes = scan_frames(folder)
    if not scenes:
        return fail("no rendered PNGs (<prefix><8-digit cycle>.png) in %s" % folder)
    if args.merge:
        if args.prefix is not None:
            print("%s: note: -p is ignored with -m: every scene is merged" % PROG, file=sys.stderr)
        prefixes = sorted(scenes)
        common = set.intersection(*(set(scenes[p]) for p in prefixes))
        every = set.union(*(set(scenes[p]) for p in prefixes))
        dropped = len(every) - len(common)
        if not common:
            return fail("the scenes %s share no cycle, so there is no frame to merge" % describe(prefixes))
        if dropped:
            print("%s: %d cycle(s) missing in some scene were dropped; %d frame(s) kept"
                  % (PROG, dropped, len(common)), file=sys.stderr)
        cycles = sorted(common)
        prefixes = scene_order(folder, scenes, prefixes, cycles[0])
        out = os.path.join(folder, "merged.mp4")
    else:
        if args.prefix is not None:
            if args.prefix not in scenes:
                return fail("no PNGs named %s<8-digit cycle>.png in %s (prefixes found: %s)"
                            % (args.prefix, folder, describe(sorted(scenes))))
            prefixes = [args.prefix]
        elif len(scenes) == 1:
            prefixes = list(scenes)
        else:
            return fail("%d scenes found (prefixes %s): pick one with -p PREFIX, or merge them with -m"
                        % (len(scenes), describe(sorted(scenes))))
        cycles = sorted(scenes[prefixes[0]])
        out = os.path.join(folder, movie_name(prefixes[0]))

    # Panel size: the largest frame of any scene (frames are padded to it, top-left aligned).
    width = height = 0
    for p in prefixes:
        for c in cycles:
            size = png_size(os.path.join(folder, scenes[p][c]))
            if size is None:
                return fail("%s is not a PNG" % os.path.join(folder, scenes[p][c]))
            width, height = max(width, size[0]), max(height, size[1])

    n = len(prefixes)
    if args.cols is None:
        cols, rows = choose_grid(n, width, height)
    else:
        cols = min(args.cols, n)
        rows = (n + cols - 1) // cols
        if cols * rows > n:
            print("%s: note: -c %d leaves %d panel(s) empty; without -c the grid holds every scene exactly"
                  % (PROG, args.cols, cols * rows - n), file=sys.stderr)
    crf, preset = x264_settings(args.compression)
    if args.framerate is not None:
        rate, fps = "%g" % args.framerate, args.framerate
    elif len(cycles) >= 90:
        rate, fps = "30", 30.0
    else:  # a rational rate, so the movie lasts 3 s exactly
        rate, fps = "%d/3" % len(cycles), len(cycles) / 3.0
    with tempfile.TemporaryDirectory(prefix="render-movie-") as tmp:
        argv = [ffmpeg, "-hide_banner", "-loglevel", "error", "-nostdin", "-y"]
        for i, p in enumerate(prefixes):
            pattern = link_sequence(folder, [scenes[p][c] for c in cycles], os.path.join(tmp, str(i)))
            argv += ["-framerate", rate, "-start_number", "0", "-i", pattern]
        graph = ["[%d:v]pad=%d:%d:0:0:black,format=rgb24[p%d]" % (i, width, height, i) for i in range(n)]
        if n == 1:
            last = "p0"
        else:
            layout = "|".join("%d_%d" % ((i % cols) * width, (i // cols) * height) for i in range(n))
            graph.append("%sxstack=inputs=%d:layout=%s:fill=black[grid]"
                         % ("".join("[p%d]" % i for i in range(n)), n, layout))
            last = "grid"
        graph.append("[%s]pad=ceil(iw/2)*2:ceil(ih/2)*2:0:0:black,format=yuv420p[out]" % last)
        argv += ["-filter_complex", ";".join(graph), "-map", "[out]", "-r", rate,
                 "-c:v", "libx264", "-preset", preset, "-crf", str(crf), "-pix_fmt", "yuv420p",
                 "-movflags", "+faststart", out]
        result = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                universal_newlines=True)
    if result.returncode != 0:
        sys.stderr.write(result.stderr)
        return fail("ffmpeg failed (exit %d) writing %s" % (result.returncode, out))
    w, h = cols * width, rows * height
    print("%s: wrote %s: %d frame(s), %dx%d, %.4g fps (%.1f s), %d scene(s)%s (CRF %d, preset %s)"
          % (PROG, out, len(cycles), w + w % 2, h + h % 2, fps, len(cycles) / fps, n,
             " in %d x %d panels" % (cols, rows) if n > 1 else "", crf, preset))
    return 0


# --- command line ----------------------------------------------------------------------------

def build_parser():
    parser = argparse.ArgumentParser(prog=PROG, description="Preview a render setup, or turn rendered frames into a movie.")
    sub = parser.add_subparsers(dest="command", metavar="{preview,movie}")
    sub.required = True

    pv = sub.add_parser("preview", usage="%(prog)s [-h] [-o OUT] [-t TIME] [-s SCENE] toml", help="draw the geometry a run will render, from its .toml alone",
                        description="Draws what the renderer would frame for a simulation .toml, "
                                    "without data, and prints a one-line summary.")
    pv.add_argument("toml", help="the simulation .toml")
    pv.add_argument("-o", "--out", metavar="OUT",
                    help="PNG to write (default: <toml_dir>/<simulation.name>_preview.png)")
    pv.add_argument("-t", "--time", metavar="TIME", type=float, default=0.0,
                    help="simulation time at which the moving view is placed (default 0)")
    pv.add_argument("-s", "--scene", metavar="SCENE", type=int, default=0,
                    help="scene whose colorbar and label are drawn; the outline is the same for all (default 0)")
    pv.set_defaults(run=cmd_preview)

    mv = sub.add_parser("movie", usage="%(prog)s [-h] [-p PREFIX] [-c COLS] [-m] [-r FRAMERATE] [-z COMPRESSION] path",
                        help="encode rendered PNGs into an MP4 with ffmpeg",
                        description="Encodes <prefix><cycle>.png frames into <path>/<name>.mp4 with ffmpeg "
                                    "(H.264, yuv420p).",
                        epilog="Compression: CRF = min(51, 12 + 6 * COMPRESSION), preset slow at 0 and medium "
                               "above; 0 is the best quality, larger values give smaller files.")
    mv.add_argument("path", help="folder holding the rendered PNGs")
    mv.add_argument("-p", "--prefix", metavar="PREFIX",
                    help="file name prefix of the scene to encode (needed when several scenes are present, without -m)")
    mv.add_argument("-c", "--cols", metavar="COLS", type=int, default=None,
                    help="panels per row when merging scenes (default: chosen from the count of scenes, "
                         "so that no panel is empty)")
    mv.add_argument("-m", "--merge", action="store_true",
                    help="put every scene side by side in one movie (default: false)")
    mv.add_argument("-r", "--framerate", "--fps", metavar="FRAMERATE", type=float, default=None,
                    help="frames per second of the movie (default: 30, or lower so that it lasts at least 3 s)")
    mv.add_argument("-z", "--compression", metavar="COMPRESSION", type=int, default=1,
                    help="0 = best quality; each step up gives a smaller file (default: 1)")
    mv.set_defaults(run=cmd_movie)
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
