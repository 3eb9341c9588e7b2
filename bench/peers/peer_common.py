"""What the VTK and yt peers share: reading DIR/scene.json and DIR/field.npy (written by
bench-peers), the transfer function in plain numbers, timing, and writing an image as the
other tools' are written (uint8, shape (h, w, 3), row 0 at the top)."""
import argparse
import json
import os
import sys
import time

import numpy as np


def load(dirname):
    with open(os.path.join(dirname, "scene.json")) as f:
        scene = json.load(f)
    field = np.load(os.path.join(dirname, "field.npy"))  # [z, y, x], cell-centred
    return scene, field


def normalized(scene, v):
    """heliograph's linear value mapping: t = (v - min) / (max - min), clamped to [0, 1]."""
    return np.clip((np.asarray(v, dtype=np.float64) - scene["min"]) / (scene["max"] - scene["min"]), 0.0, 1.0)


def colour(scene, t):
    """The colormap: linear between the table's entries, entry i at t = i / (size - 1)."""
    table = np.asarray(scene["colormap"], dtype=np.float64)
    x = np.linspace(0.0, 1.0, len(table))
    return np.stack([np.interp(t, x, table[:, c]) for c in range(3)], axis=-1)


def alpha(scene, t):
    """The ramp: opacity of one reference step ds0, linear between its points."""
    ramp = np.asarray(scene["ramp"], dtype=np.float64)
    return np.interp(t, ramp[:, 0], ramp[:, 1])


def extinction(scene, t):
    """Opacity per unit length of the ramp: 1 - (1 - a)^(ds / ds0) = 1 - exp(-sigma ds)."""
    a = np.minimum(alpha(scene, t), 1.0 - 1e-12)
    return -np.log1p(-a) / scene["ds0"]


def to8(rgb):
    """[0, 1] -> 8 bits, rounding halves up, as heliograph's compositor does."""
    return np.floor(np.clip(rgb, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


def best_of(render, frames):
    """Best wall time (ms) of `frames` calls after one warm-up call, and the last result."""
    out = render()
    best = float("inf")
    for _ in range(frames):
        t0 = time.perf_counter()
        out = render()
        best = min(best, (time.perf_counter() - t0) * 1e3)
    return best, out


def save(dirname, name, image8):
    np.save(os.path.join(dirname, name + ".npy"), np.ascontiguousarray(image8, dtype=np.uint8))


def arguments(tool, default_samples):
    """The peers' command line: DIR... --samples A,B --frames K --newdata S."""
    ap = argparse.ArgumentParser(prog=f"{tool}_peer.py")
    ap.add_argument("dirs", nargs="+", help="folders prepared by bench-peers")
    ap.add_argument("--samples", default=default_samples, help="comma-separated settings")
    ap.add_argument("--frames", type=int, default=3, help="timed renders per setting (after one warm-up)")
    ap.add_argument("--newdata", type=int, default=None,
                    help="also time this setting with new data every frame, as in situ")
    a = ap.parse_args()
    a.samples = [int(x) for x in a.samples.split(",")]
    return a


class Times:
    """DIR/times_<tool>.csv: rows tool,setting,samples_per_ray,ms (also echoed to stdout)."""

    def __init__(self, dirname, tool):
        self.f = open(os.path.join(dirname, f"times_{tool}.csv"), "w")
        self.f.write("tool,setting,samples_per_ray,ms\n")

    def row(self, tool, setting, samples_per_ray, ms):
        line = f"{tool},{setting},{samples_per_ray:.1f},{ms:.2f}"
        self.f.write(line + "\n")
        self.f.flush()
        print(line, flush=True)


def fail(tool, message):
    print(f"{tool}: {message}", file=sys.stderr)
    sys.exit(1)
