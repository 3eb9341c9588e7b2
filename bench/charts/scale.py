"""Charts for bench/suite_scale.sh: composite time and latency against the number of emulated
simulation ranks N for each compositor group size K, and wire bytes per active pixel against
IceT's sparse-image bound.
    scale.py RUNS.csv FRAMES.csv PERF_DIR [--summary FILE]
--summary writes the suite's headline rows as FIGURE|VALUE|UNIT|NOTE lines."""
import argparse
import os

from suite_chart import plt, read, save, style, write_summary


def by_k(rows):
    out = {}
    for r in rows:
        out.setdefault(int(r["compositors"]), []).append(r)
    for k in out:
        out[k].sort(key=lambda r: int(r["ranks"]))
    return out


def per_active(r, column):
    return float(r[column]) / max(1.0, float(r["active_px"]))


def chart_times(rows, path):
    groups = by_k(rows)
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    for k, rs in sorted(groups.items()):
        n = [int(r["ranks"]) for r in rs]
        axes[0].plot(n, [float(r["composite_ms"]) for r in rs], "o-", label=f"K = {k} compositor rank(s)")
        axes[1].plot(n, [float(r["latency_ms"]) for r in rs], "o-", label=f"K = {k}")
    size = f'{rows[0]["width"]}x{rows[0]["height"]} {rows[0]["wire"]}'
    style(axes[0], "emulated simulation ranks N", "composite (local reduce + MPI tree), ms",
          f"Composite time per frame, {size} (median of {rows[0]['frames']})", xbase=2, legend_size=10)
    style(axes[1], "emulated simulation ranks N", "last tile sent -> PNG on disk, ms",
          "Latency per frame (one frame in flight)", xbase=2, legend_size=10)
    save(fig, path)


def chart_bytes(rows, path):
    rs = sorted(by_k(rows)[min(by_k(rows))], key=lambda r: int(r["ranks"]))
    n = [int(r["ranks"]) for r in rs]
    fig, ax = plt.subplots(figsize=(8, 5))
    series = [
        ("wire_bytes", "sent, " + rs[0]["wire"] + ": box or row spans, whichever is smaller", "o-"),
        ("rgba8_bytes", "bounding boxes only, rgba8 (protocol 1)", "s-"),
        ("spans8_bytes", "row spans, rgba8", "^-"),
        ("spans16f_bytes", "row spans, rgba16f", "v-"),
        ("icet8_bytes", "IceT sparse, 8-bit (4 B/px + 8 B/run)", "k--"),
        ("icet_float_bytes", "IceT sparse, float (16 B/px + 8 B/run)", "k:"),
    ]
    for col, label, fmt in series:
        ax.plot(n, [per_active(r, col) for r in rs], fmt, label=label)
    style(ax, "emulated simulation ranks N", "bytes on the wire per active pixel",
          f'Tile bytes per active pixel, {rs[0]["width"]}x{rs[0]["height"]} (headers included)', xbase=2, ylog=False)
    save(fig, path)


def summary(rows, path):
    groups = by_k(rows)
    k = 2 if 2 in groups else min(groups)
    top = max(groups[k], key=lambda r: int(r["ranks"]))
    one = min(groups[k], key=lambda r: int(r["ranks"]))
    n = top["ranks"]
    worst = max(int(r["max_lsb"]) for r in rows)
    frames = sum(int(r["frames"]) + 1 for r in rows)
    lines = [
        (f"composite ms at N={n} K={k}", top["composite_ms"], "ms",
         f"median of {top['frames']} frames at {top['width']}^2 {top['wire']}; N={one['ranks']}: {one['composite_ms']} ms; shared noisy machine"),
        (f"latency tile->PNG at N={n} K={k}", top["latency_ms"], "ms", f"N={one['ranks']}: {one['latency_ms']} ms"),
        (f"rgba8 row spans / IceT 8-bit bound at N={n}", f"{float(top['spans8_bytes']) / float(top['icet8_bytes']):.2f}",
         "ratio", f"per active px: spans {per_active(top, 'spans8_bytes'):.2f} B, IceT {per_active(top, 'icet8_bytes'):.2f} B, "
         f"bounding boxes {per_active(top, 'rgba8_bytes'):.2f} B (protocol 1)"),
        (f"wire bytes per active px at N={n}", f"{per_active(top, 'wire_bytes'):.2f}", "B/px",
         f"{top['wire']} as sent, {float(top['wire_bytes']) / 2**20:.1f} MiB per frame; {top['span_tiles']} of {top['tiles']} tiles in spans"),
        ("max LSB of any N-rank frame vs the one-rank frame", str(worst), "LSB", f"{frames} frames, rgba16f wire"),
    ]
    write_summary(path, lines)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs")
    ap.add_argument("frames")
    ap.add_argument("perf")
    ap.add_argument("--summary")
    a = ap.parse_args()
    rows = read(a.runs)
    os.makedirs(a.perf, exist_ok=True)
    chart_times(rows, os.path.join(a.perf, "scale_composite.png"))
    chart_bytes(rows, os.path.join(a.perf, "scale_bytes.png"))
    if a.summary:
        summary(rows, a.summary)


if __name__ == "__main__":
    main()
