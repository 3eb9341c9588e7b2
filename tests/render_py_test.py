#!/usr/bin/python3
"""scripts/render.py as a user runs it: movies made from generated PNG frames (read back with
ffprobe and ffmpeg), the preview of a TOML through helio-preview (its PNG and summary line),
and the error paths. Standard library only; every run is bounded by a timeout and works in a
temporary folder that is removed afterwards.

Needs: HELIO_BIN = the folder holding helio-preview (ctest sets it); ffmpeg and ffprobe on PATH.
"""

import json
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "scripts", "render.py")
TIMEOUT = 60


def write_png(path, width, height, rgb, text=None):
    """An 8-bit RGB PNG of one colour per pixel, rgb(x, y) -> (r, g, b), with tEXt chunks
    from `text` ({key: value}) ahead of the image data, as heliograph writes them."""
    rows = bytearray()
    for y in range(height):
        rows.append(0)  # filter: none
        for x in range(width):
            rows.extend(rgb(x, y))

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)))
        for key, value in (text or {}).items():
            f.write(chunk(b"tEXt", key.encode("latin-1") + b"\0" + value.encode("latin-1")))
        f.write(chunk(b"IDAT", zlib.compress(bytes(rows))))
        f.write(chunk(b"IEND", b""))


def solid(colour):
    return lambda x, y: colour


def run(args, env=None):
    return subprocess.run([sys.executable, SCRIPT] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, timeout=TIMEOUT, env=env)


def probe(path):
    out = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
                          "stream=codec_name,pix_fmt,width,height,nb_read_frames", "-of", "json", path],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, timeout=TIMEOUT,
                         check=True).stdout
    return json.loads(out)["streams"][0]


def first_frame_rgb(path, width, height):
    raw = subprocess.run(["ffmpeg", "-v", "error", "-nostdin", "-i", path, "-frames:v", "1", "-f", "rawvideo",
                          "-pix_fmt", "rgb24", "-"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         timeout=TIMEOUT, check=True).stdout
    assert len(raw) == 3 * width * height, (len(raw), width, height)
    return lambda x, y: tuple(raw[3 * (y * width + x): 3 * (y * width + x) + 3])


def close_colour(got, want, tol=24):
    return all(abs(a - b) <= tol for a, b in zip(got, want))


RED, BLUE, GREEN = (220, 30, 30), (30, 40, 220), (30, 200, 60)


class Movie(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="render-py-test-")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def frames(self, prefix, cycles, width, height, colour, scene=None):
        text = None if scene is None else {"time": "1.5", "scene": str(scene), "field": prefix}
        for c in cycles:
            write_png(os.path.join(self.tmp, "%s%08d.png" % (prefix, c)), width, height, solid(colour), text)

    def test_single_scene_with_gaps_and_odd_size(self):
        self.frames("N_", [0, 2, 4, 6, 10], 33, 21, RED)
        r = run(["movie", "-r", "12", self.tmp])
        self.assertEqual(r.returncode, 0, r.stderr)
        out = os.path.join(self.tmp, "N.mp4")
        s = probe(out)
        self.assertEqual((s["codec_name"], s["pix_fmt"]), ("h264", "yuv420p"))
        self.assertEqual(int(s["nb_read_frames"]), 5)
        self.assertEqual((s["width"], s["height"]), (34, 22))  # padded up to even sizes
        px = first_frame_rgb(out, 34, 22)
        self.assertTrue(close_colour(px(16, 10), RED), px(16, 10))
        self.assertIn("wrote " + out, r.stdout)

    def test_merge_two_scenes_in_two_columns_keeps_common_cycles(self):
        self.frames("N_", [0, 1, 2, 3, 4], 30, 20, RED)
        self.frames("Bmag_", [1, 2, 3, 4, 5], 30, 20, BLUE)
        r = run(["movie", "-m", "-c", "2", "-r", "10", "-z", "2", self.tmp])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(r.stderr, r"\b2 cycle\(s\) missing in some scene were dropped; 4 frame\(s\) kept")
        out = os.path.join(self.tmp, "merged.mp4")
        s = probe(out)
        self.assertEqual(int(s["nb_read_frames"]), 4)
        self.assertEqual((s["width"], s["height"]), (60, 20))
        px = first_frame_rgb(out, 60, 20)
        # Frames without a scene index go by prefix: Bmag_ on the left, N_ on the right.
        self.assertIn("carries no scene index, so the panels go by file name", r.stderr)
        self.assertTrue(close_colour(px(12, 10), BLUE), px(12, 10))
        self.assertTrue(close_colour(px(46, 10), RED), px(46, 10))

    def test_merged_panels_follow_the_scene_list_and_fill_the_grid(self):
        # The run's order is N, Bmag, Jz: not the name order.
        self.frames("N_", [3, 4], 20, 20, RED, scene=0)
        self.frames("Bmag_", [3, 4], 20, 20, BLUE, scene=1)
        self.frames("Jz_", [3, 4], 20, 20, GREEN, scene=2)
        r = run(["movie", "-m", self.tmp])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("scene index", r.stderr)
        s = probe(os.path.join(self.tmp, "merged.mp4"))
        self.assertEqual((s["width"], s["height"]), (60, 20))  # 3 x 1: no empty fourth panel
        px = first_frame_rgb(os.path.join(self.tmp, "merged.mp4"), 60, 20)
        for x, colour in ((10, RED), (30, BLUE), (50, GREEN)):
            self.assertTrue(close_colour(px(x, 10), colour), (x, px(x, 10)))
        self.assertIn("in 3 x 1 panels", r.stdout)

    def test_grid_from_the_count_leaves_no_panel_empty(self):
        for n, want in ((2, (2, 1)), (3, (3, 1)), (4, (2, 2)), (6, (3, 2)), (8, (4, 2)), (9, (3, 3))):
            for k in range(n):
                write_png(os.path.join(self.tmp, "S%d_%08d.png" % (k, 1)), 16, 16, solid(RED), {"scene": str(k)})
            r = run(["movie", "-m", "-r", "5", self.tmp])
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("in %d x %d panels" % want, r.stdout)
            s = probe(os.path.join(self.tmp, "merged.mp4"))
            self.assertEqual((s["width"], s["height"]), (16 * want[0], 16 * want[1]))
            for name in os.listdir(self.tmp):
                os.remove(os.path.join(self.tmp, name))

    def test_default_rate_makes_a_short_run_last_three_seconds(self):
        self.frames("N_", range(11), 16, 16, RED)
        r = run(["movie", self.tmp])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("(3.0 s)", r.stdout)
        out = subprocess.run(["ffprobe", "-v", "error", "-show_entries", "format=duration", "-of", "csv=p=0",
                              os.path.join(self.tmp, "N.mp4")], stdout=subprocess.PIPE, universal_newlines=True,
                             timeout=TIMEOUT, check=True).stdout
        self.assertAlmostEqual(float(out), 3.0, delta=0.2)
        self.assertEqual(int(probe(os.path.join(self.tmp, "N.mp4"))["nb_read_frames"]), 11)
        # --fps sets it.
        r = run(["movie", "--fps", "11", self.tmp])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("11 fps (1.0 s)", r.stdout)

    def test_merge_three_scenes_of_different_sizes_in_two_columns(self):
        self.frames("A_", [7, 8], 20, 14, RED)
        self.frames("B_", [7, 8], 25, 11, BLUE)
        self.frames("C_", [7, 8], 19, 15, GREEN)
        r = run(["movie", "-m", "-c", "2", self.tmp])
        self.assertEqual(r.returncode, 0, r.stderr)
        s = probe(os.path.join(self.tmp, "merged.mp4"))
        # Panels of the largest frame (25 x 15), 2 x 2 of them as asked, the fourth left black.
        self.assertIn("-c 2 leaves 1 panel(s) empty", r.stderr)
        self.assertEqual((s["width"], s["height"]), (50, 30))
        self.assertEqual(int(s["nb_read_frames"]), 2)
        px = first_frame_rgb(os.path.join(self.tmp, "merged.mp4"), 50, 30)
        self.assertTrue(close_colour(px(8, 6), RED))
        self.assertTrue(close_colour(px(33, 5), BLUE))
        self.assertTrue(close_colour(px(8, 22), GREEN))
        self.assertTrue(close_colour(px(38, 24), (0, 0, 0)))

    def test_larger_compression_gives_a_smaller_file(self):
        self.frames("N_", range(6), 64, 48, RED)
        for c in range(6):  # some detail, so the rate factor matters
            write_png(os.path.join(self.tmp, "N_%08d.png" % c), 64, 48,
                      lambda x, y, c=c: ((x * 7 + c * 13) % 256, (y * 11) % 256, (x * y + c) % 256))
        sizes = []
        for z in (0, 4):
            r = run(["movie", "-z", str(z), self.tmp])
            self.assertEqual(r.returncode, 0, r.stderr)
            sizes.append(os.path.getsize(os.path.join(self.tmp, "N.mp4")))
        self.assertGreater(sizes[0], sizes[1])

    def test_no_matching_pngs(self):
        write_png(os.path.join(self.tmp, "notes.png"), 4, 4, solid(RED))
        r = run(["movie", self.tmp])
        self.assertEqual(r.returncode, 1)
        self.assertIn("no rendered PNGs", r.stderr)
        self.frames("N_", [1], 4, 4, RED)
        r = run(["movie", "-p", "Rho_", self.tmp])
        self.assertEqual(r.returncode, 1)
        self.assertIn("no PNGs named Rho_", r.stderr)
        self.assertIn("'N_'", r.stderr)

    def test_several_prefixes_need_p(self):
        self.frames("N_", [1, 2], 8, 8, RED)
        self.frames("Bmag_", [1, 2], 8, 8, BLUE)
        r = run(["movie", self.tmp])
        self.assertEqual(r.returncode, 1)
        self.assertIn("2 scenes found", r.stderr)
        self.assertIn("'Bmag_', 'N_'", r.stderr)
        self.assertIn("-p PREFIX", r.stderr)
        self.assertFalse(any(n.endswith(".mp4") for n in os.listdir(self.tmp)))
        r = run(["movie", "-p", "Bmag_", self.tmp])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.isfile(os.path.join(self.tmp, "Bmag.mp4")))

    def test_missing_ffmpeg(self):
        self.frames("N_", [1, 2], 8, 8, RED)
        empty = os.path.join(self.tmp, "empty-bin")
        os.mkdir(empty)
        env = dict(os.environ, PATH=empty)
        r = run(["movie", self.tmp], env=env)
        self.assertEqual(r.returncode, 1)
        self.assertIn("ffmpeg not found on PATH", r.stderr)


class Preview(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="render-py-preview-")
        self.env = dict(os.environ)
        self.assertIn("HELIO_BIN", self.env, "ctest sets HELIO_BIN to the folder of helio-preview")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def toml(self, name, text):
        path = os.path.join(self.tmp, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    VOLUME = """
[simulation]
name = "box"
[grid]
resolution = [32, 24, 16]
extent = [[0.0, 4.0], [-1.5, 1.5], [0.0, 2.0]]
[render]
enable = true
interval = 10
width = 160
height = 120
time_label = true
[render.moving_view]
velocity = [0.25, 0.0, -0.1]
start_time = 1.0
[[render.scene]]
field = "N"
[[render.scene]]
field = "Bmag"
label = "|B|"
"""

    def summary(self, stdout):
        lines = stdout.strip().splitlines()
        self.assertEqual(len(lines), 1, stdout)
        m = re.match(r"^helio-preview: mode=(?P<mode>volume|flat slice|meridional slice|none) "
                     r"metric=(?P<metric>\S+)"
                     r"(?: eye=\((?P<eye>[^)]*)\) ortho_height=(?P<oh>\S+)(?: fov=(?P<fov>\S+))?)?"
                     r"(?: eye=\((?P<dome_eye>[^)]*)\) zenith=\((?P<zenith>[^)]*)\) dome_fov=(?P<dome_fov>\S+)"
                     r" dome_radius=(?P<dome_radius>\S+))?"
                     r"(?: scene=(?P<scene>\d+) label=\"(?P<label>[^\"]*)\")?"
                     r"(?: seeds=(?P<seeds>\d+))? "
                     r"region=(?P<region>\S+) out=(?P<out>.+)$", lines[0])
        self.assertIsNotNone(m, lines[0])
        return m

    def test_volume_preview_line_and_png(self):
        path = self.toml("box.toml", self.VOLUME)
        out = os.path.join(self.tmp, "p.png")
        r = run(["preview", "-o", out, "-t", "3", "-s", "1", path], env=self.env)
        self.assertEqual(r.returncode, 0, r.stderr)
        m = self.summary(r.stdout)
        self.assertEqual((m["mode"], m["metric"], m["out"]), ("volume", "minkowski", out))
        # The default camera: 1.7 region diagonals from the centre along (1, 1, 1), moved by
        # velocity * (3 - 1) with the region.
        lo, hi = (0.0, -1.5, 0.0), (4.0, 1.5, 2.0)
        diag = math.sqrt(sum((b - a) ** 2 for a, b in zip(lo, hi)))
        pan = (0.5, 0.0, -0.2)
        eye = [0.5 * (a + b) + 1.7 * diag / math.sqrt(3) + p for a, b, p in zip(lo, hi, pan)]
        got = [float(v) for v in m["eye"].split(",")]
        for g, w in zip(got, eye):
            self.assertAlmostEqual(g, w, delta=1e-5 * max(1.0, abs(w)))
        self.assertAlmostEqual(float(m["oh"]), diag, delta=1e-5 * diag)
        region = json.loads(m["region"])
        self.assertEqual(len(region), 3)
        for (a, b), l, h, p in zip(region, lo, hi, pan):
            self.assertAlmostEqual(a, l + p, places=5)
            self.assertAlmostEqual(b, h + p, places=5)
        with open(out, "rb") as f:
            head = f.read(24)
        self.assertEqual(head[:8], b"\x89PNG\r\n\x1a\n")
        w, h = struct.unpack(">II", head[16:24])
        self.assertEqual(h, 120)
        self.assertGreater(w, 160)  # the colorbar margin

    def test_default_output_and_flat_slice(self):
        path = self.toml("flat.toml", """
[simulation]
name = "sheet"
[grid]
resolution = [64, 32]
extent = [[-2.0, 2.0], [-1.0, 1.0]]
[render]
enable = true
interval = 1
width = 128
height = 64
[render.extent]
x1 = [-1.0, 1.0]
[[render.scene]]
field = "Rho"
""")
        r = run(["preview", path], env=self.env)
        self.assertEqual(r.returncode, 0, r.stderr)
        m = self.summary(r.stdout)
        self.assertEqual(m["mode"], "flat slice")
        self.assertIsNone(m["eye"])
        self.assertEqual(json.loads(m["region"]), [[-1, 1], [-1, 1]])
        self.assertEqual(m["out"], os.path.join(self.tmp, "sheet_preview.png"))
        self.assertTrue(os.path.isfile(m["out"]))

    def test_inactive_grid_warns_and_writes_nothing(self):
        path = self.toml("line.toml", """
[simulation]
name = "line"
[grid]
resolution = [64]
extent = [[0.0, 1.0]]
[render]
enable = true
interval = 1
[[render.scene]]
field = "N"
""")
        r = run(["preview", path], env=self.env)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("mode=none", r.stdout)
        self.assertIn("nothing drawn", r.stderr)
        self.assertEqual(os.listdir(self.tmp), ["line.toml"])

    def test_toml_errors_name_key_and_line(self):
        text = self.VOLUME.replace("width = 160", "width = -5")
        line = text.splitlines().index("width = -5") + 1
        path = self.toml("bad.toml", text)
        r = run(["preview", path], env=self.env)
        self.assertEqual(r.returncode, 1)
        self.assertRegex(r.stderr, re.escape(path) + ":%d: error: render\\.width" % line)
        self.assertEqual(r.stdout, "")
        # A scene index past the last is accepted for parity (the geometry is the same for
        # every scene): a warning, and the summary names no scene.
        r = run(["preview", "-s", "4", "-o", os.path.join(self.tmp, "s4.png"), self.toml("box.toml", self.VOLUME)],
                env=self.env)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("scene 4 does not exist", r.stderr)
        m = self.summary(r.stdout)
        self.assertEqual((m["scene"], m["label"]), ("4", "(none)"))

    def test_missing_helio_preview(self):
        empty = os.path.join(self.tmp, "no-bin")
        os.mkdir(empty)
        r = run(["preview", self.toml("box.toml", self.VOLUME)], env=dict(os.environ, HELIO_BIN=empty))
        self.assertEqual(r.returncode, 1)
        self.assertIn("helio-preview not found", r.stderr)
        self.assertIn("build heliograph first: bash scripts/test.sh", r.stderr)

    def test_usage_texts(self):
        for cmd, usage in (("preview", "usage: render.py preview [-h] [-o OUT] [-t TIME] [-s SCENE] toml"),
                           ("movie", "usage: render.py movie [-h] [-p PREFIX] [-c COLS] [-m] [-r FRAMERATE] "
                                     "[-z COMPRESSION] path")):
            r = run([cmd, "-h"])
            self.assertEqual(r.returncode, 0)
            self.assertEqual(r.stdout.splitlines()[0], usage)
        # The shebang runs the script directly too.
        r = subprocess.run([SCRIPT, "-h"], stdout=subprocess.PIPE, universal_newlines=True, timeout=TIMEOUT)
        self.assertEqual(r.returncode, 0)
        self.assertIn("{preview,movie}", r.stdout)


if __name__ == "__main__":
    for tool in ("ffmpeg", "ffprobe"):
        if not shutil.which(tool):
            sys.exit("render_py_test: %s is needed on PATH (Debian: apt install ffmpeg)" % tool)
    unittest.main(verbosity=2)
