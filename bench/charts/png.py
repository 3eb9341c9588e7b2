"""Charts for bench/suite_png.sh from bench/results/png_encode.csv (bench-png --csv):
  png_tradeoff.png  encode speed against file size, one point per zlib level x row filter x
                    strategy on one thread, per frame, with libpng's defaults and heliograph's
  png_threads.png   encode speed against the strip thread count for a few settings
Usage: png.py CSV OUTDIR
Prints the headline figures for bench_summary as lines "figure|value|unit|note"."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STRATEGY_COLOURS = {"default": "tab:blue", "filtered": "tab:green", "rle": "tab:red", "huffman": "tab:purple"}
FILTER_MARKERS = {"none": "o", "sub": "v", "up": "^", "avg": "s", "paeth": "D", "all": "*"}


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in ("level", "threads", "bytes"):
            r[k] = int(r[k])
        for k in ("mpx_per_s", "mb_per_s", "ms"):
            r[k] = float(r[k])
    return rows


def label(r):
    return f"level {r['level']}, {r['filter']}, {r['strategy']}"


def tradeoff(rows, images, out):
    fig, axes = plt.subplots(len(images), 1, figsize=(11, 4.6 * len(images)), squeeze=False)
    for ax, image in zip(axes[:, 0], images):
        mine = [r for r in rows if r["image"] == image]
        grid = [r for r in mine if r["setting"] == "grid"]
        for r in grid:
            ax.scatter(r["mpx_per_s"], r["bytes"] / 1024, c=STRATEGY_COLOURS.get(r["strategy"], "grey"),
                       marker=FILTER_MARKERS.get(r["filter"], "x"), s=14 + 4 * r["level"], alpha=0.7,
                       edgecolors="none")
        for r in mine:
            if r["setting"] == "libpng":
                ax.scatter(r["mpx_per_s"], r["bytes"] / 1024, marker="X", s=160, c="black", zorder=5,
                           label=f"libpng defaults: {r['mpx_per_s']:.1f} Mpx/s, {r['bytes'] / 1024:.0f} KB")
            if r["setting"] == "default":
                ax.scatter(r["mpx_per_s"], r["bytes"] / 1024, marker="P", s=180, c="gold", edgecolors="black",
                           zorder=6, label=f"heliograph default ({label(r)}, {r['threads']} threads): "
                                           f"{r['mpx_per_s']:.1f} Mpx/s, {r['bytes'] / 1024:.0f} KB")
        # Legend entries for the colour and marker codes.
        for s, c in STRATEGY_COLOURS.items():
            if any(r["strategy"] == s for r in grid):
                ax.scatter([], [], c=c, marker="o", label=f"strategy {s}")
        for f, m in FILTER_MARKERS.items():
            if any(r["filter"] == f for r in grid):
                ax.scatter([], [], c="grey", marker=m, label=f"filter {f}")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("encode speed (megapixels/s, log); the grid on one thread")
        ax.set_ylabel("PNG size (KB, log)")
        ax.set_title(f"{image}, centre 1024x1024\n(marker size grows with the zlib level 0..9)", fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    fig.suptitle("PNG encoding of heliograph frames: speed against size, one point per zlib level x row filter "
                 "x strategy", fontsize=11)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "png_tradeoff.png"), dpi=110)
    plt.close(fig)


def threads(rows, images, out):
    fig, axes = plt.subplots(1, len(images), figsize=(6.5 * len(images), 4.6), squeeze=False)
    for ax, image in zip(axes[0], images):
        mine = [r for r in rows if r["image"] == image]
        swept = {}
        for r in mine:
            if r["setting"] == "threads":
                swept.setdefault(label(r), []).append(r)
        for name, pts in swept.items():
            pts.sort(key=lambda r: r["threads"])
            ax.plot([r["threads"] for r in pts], [r["mpx_per_s"] for r in pts], marker="o",
                    label=f"{name} ({pts[-1]['bytes'] / 1024:.0f} KB)")
        for r in mine:
            if r["setting"] == "libpng":
                ax.axhline(r["mpx_per_s"], color="black", ls="--", label=f"libpng defaults, 1 thread")
        ax.set_xscale("log", base=2)
        counts = sorted({r["threads"] for r in mine if r["setting"] == "threads"})
        ax.set_xticks(counts)
        ax.set_xticklabels([str(c) for c in counts])
        ax.set_xlabel("strip threads (1 = libpng writes one stream)")
        ax.set_ylabel("encode speed (megapixels/s)")
        ax.set_ylim(bottom=0)
        ax.set_title(f"{image}, centre 1024x1024", fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"PNG encode speed against strip threads ({os.cpu_count()} cores here, shared)", fontsize=11)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "png_threads.png"), dpi=110)
    plt.close(fig)


def headline(rows, images):
    """Per frame: heliograph's default against libpng's defaults. The default's setting is
    also in the thread sweep (same level, filter, strategy and threads): the best of the two
    measurements counts, as both are the same configuration."""
    for n, image in enumerate(images):
        mine = [r for r in rows if r["image"] == image]
        lib = next(r for r in mine if r["setting"] == "libpng")
        ours = next(r for r in mine if r["setting"] == "default")
        same = [r for r in mine if r["setting"] in ("default", "threads") and label(r) == label(ours)]
        fast = max((r for r in same if r["threads"] == ours["threads"]), key=lambda r: r["mpx_per_s"])
        one = max((r for r in same if r["threads"] == 1), key=lambda r: r["mpx_per_s"], default=None)
        yield (f"PNG encode speed ({image}): default / libpng defaults", f"{fast['mpx_per_s'] / lib['mpx_per_s']:.1f}",
               "x", f"1024^2: {fast['mpx_per_s']:.0f} vs {lib['mpx_per_s']:.1f} Mpx/s; {fast['bytes'] / 1024:.0f} vs "
               f"{lib['bytes'] / 1024:.0f} KB ({label(ours)}, {ours['threads']} strip threads)")
        if one and n == 0:
            yield (f"PNG strips ({image}): {ours['threads']} threads / 1 stream", f"{fast['mpx_per_s'] / one['mpx_per_s']:.2f}",
                   "x", f"same setting; {one['mpx_per_s']:.0f} Mpx/s on one stream; {os.cpu_count()} shared cores")


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    rows = load(sys.argv[1])
    images = list(dict.fromkeys(r["image"] for r in rows))
    if not images:
        print(f"png.py: no rows in {sys.argv[1]}", file=sys.stderr)
        return 1
    tradeoff(rows, images, sys.argv[2])
    threads(rows, images, sys.argv[2])
    for fig in headline(rows, images):
        print("|".join(fig))
    return 0


if __name__ == "__main__":
    sys.exit(main())
