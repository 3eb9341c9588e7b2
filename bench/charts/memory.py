"""Charts for bench/suite_memory.sh: heliograph's resident memory on a simulation rank against
its local block and image, the replicated field-line grid against its bin, and the compositor
root against image size and frames in flight.
    memory.py SIM.csv COMPOSITOR.csv PERF_DIR [--summary FILE]"""
import argparse
import os

from suite_chart import plt, read, save, style, write_summary

MB = 1024.0 * 1024.0


def f(r, k):
    return float(r[k])


def goal(r):  # one float32 copy of the block (ghosts included) plus its tile
    return f(r, "block_bytes") + f(r, "tile_bytes")


def chart_sim(rows, path):
    cells = sorted((r for r in rows if r["series"] == "cells"), key=lambda r: f(r, "local_cells"))
    sized = [r for r in rows if r["series"] == "size"]
    sizes = sorted(sized + [r for r in cells if sized and r["cells_per_axis"] == sized[0]["cells_per_axis"]],
                   key=lambda r: f(r, "size"))
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    ax = axes[0]
    x = [f(r, "local_cells") for r in cells]
    ax.plot(x, [f(r, "peak_kib") * 1024 / MB for r in cells], "o-", label="peak RSS above the start, one frame at a time")
    ax.plot(x, [goal(r) / MB for r in cells], "k--", label="goal: block (float32, ghosts) + its tile")
    ax.plot(x, [f(r, "device_bytes") / MB for r in cells], "s-", label="OpenCL buffers kept between frames")
    ax.plot(x, [f(r, "queued_peak_kib") * 1024 / MB for r in cells], "^-", label="more with 3 frames queued back to back")
    style(ax, "local cells per rank (n^3)", "MiB", f"Simulation rank, volume scene at {cells[0]['size']}^2 {cells[0]['wire']}")
    ax = axes[1]
    x = [f(r, "size") for r in sizes]
    ax.plot(x, [f(r, "peak_kib") * 1024 / MB for r in sizes], "o-", label="peak RSS above the start")
    ax.plot(x, [goal(r) / MB for r in sizes], "k--", label="goal: block + tile")
    ax.plot(x, [f(r, "tile_bytes") / MB for r in sizes], "v-", label="the tile (wire message)")
    ax.plot(x, [f(r, "device_bytes") / MB for r in sizes], "s-", label="OpenCL buffers kept")
    style(ax, "image width = height, pixels", "MiB",
          f"Simulation rank, {sizes[0]['cells_per_axis']}^3 block, against image size", xbase=2)
    save(fig, path)


def chart_fieldlines(rows, path):
    with_lines = sorted((r for r in rows if r["series"] == "fieldlines"), key=lambda r: int(r["bin"]))
    n = int(with_lines[0]["cells_per_axis"])
    base = [r for r in rows if r["series"] == "cells" and int(r["cells_per_axis"]) == n and r["size"] == with_lines[0]["size"]][0]
    fig, ax = plt.subplots(figsize=(8, 5))
    b = [int(r["bin"]) for r in with_lines]
    ax.plot(b, [max(1.0, (f(r, "peak_kib") - f(base, "peak_kib")) * 1024) / MB for r in with_lines], "o-",
            label=f"measured: peak RSS with lines minus without ({n}^3 grid, one rank)")
    ax.plot(b, [f(r, "coarse_peak_bytes") / MB for r in with_lines], "k--",
            label="coarse grid: 3 float per coarse cell + its reduction buffer (4 double)")
    for g in (512, 2048, 8192):
        ax.plot(b, [((g + k - 1) // k) ** 3 * 12 / MB for k in b], ":", label=f"kept grid for a {g}^3 global grid")
    style(ax, "render.fieldlines.bin (cells per coarse cell and axis)", "MiB on every rank",
          "Replicated coarse field-line grid against bin", xbase=2)
    save(fig, path)


def comp_rows(rows):
    return [r for r in rows if int(r["ranks"]) > 1]


def idle_kib(rows, size):  # the root's RSS before the first session of its group
    first = min((r for r in rows if int(r["width"]) == size), key=lambda r: (int(r["window"]), int(r["ranks"])))
    return f(first, "root_base_kib")


def chart_compositor(rows, path):
    rs = comp_rows(rows)
    fig, ax = plt.subplots(figsize=(8, 5))
    for s in sorted({int(r["width"]) for r in rs}):
        pts = sorted((r for r in rs if int(r["width"]) == s), key=lambda r: int(r["window"]))
        line, = ax.plot([int(r["window"]) for r in pts], [f(r, "root_peak_kib") / 1024 for r in pts], "o-",
                        label=f"{s}x{s}, {pts[0]['ranks']} ranks, {f(pts[0], 'box_px') / (s * s):.1f} tile px per image px")
        ax.axhline(idle_kib(rows, s) / 1024, color=line.get_color(), ls=":", lw=1)
    ax.plot([], [], "k:", lw=1, label="the root before its first session (idle)")
    style(ax, "frames in flight (sent before the oldest is on disk)", "compositor root peak RSS, MiB",
          "helio-compositor root (K = 1) against frames in flight", xbase=2, ylog=False)
    save(fig, path)


def summary(sim, comp, path):
    cells = sorted((r for r in sim if r["series"] == "cells"), key=lambda r: f(r, "local_cells"))
    top = cells[-1]
    peak = f(top, "peak_kib") * 1024
    lines = [
        (f"sim peak / (block + tile) at {top['cells_per_axis']}^3", f"{peak / goal(top):.2f}", "ratio",
         f"peak {peak / MB:.1f} MiB, block {f(top, 'block_bytes') / MB:.1f} MiB, tile {f(top, 'tile_bytes') / MB:.2f} MiB, "
         f"{top['size']}^2 {top['wire']}"),
        (f"sim peak per local cell at {top['cells_per_axis']}^3", f"{peak / f(top, 'local_cells'):.2f}", "B/cell",
         "goal 4 B/cell + the tile"),
        (f"OpenCL buffers kept at {top['cells_per_axis']}^3", f"{f(top, 'device_bytes') / MB:.2f}", "MiB",
         "the float footprint image and LUT/bricks; the block is read in place on host-memory devices"),
    ]
    lines_rows = [r for r in sim if r["series"] == "fieldlines" and r["bin"] == "4"]
    if lines_rows:
        r = lines_rows[0]
        lines.append(("coarse field-line grid at bin 4", f"{f(r, 'coarse_field_bytes') / MB:.2f}", "MiB",
                      f"{r['cells_per_axis']}^3 grid, replicated on every rank (+ {(f(r, 'coarse_peak_bytes') - f(r, 'coarse_field_bytes')) / MB:.2f} MiB while reducing)"))
    rs = comp_rows(comp)
    if rs:
        big = max(rs, key=lambda r: (int(r["width"]), int(r["window"])))
        one = min((r for r in rs if r["width"] == big["width"]), key=lambda r: int(r["window"]))
        lines.append((f"compositor root peak at {big['width']}^2 with {big['window']} frames in flight",
                      f"{f(big, 'root_peak_kib') / 1024:.1f}", "MiB",
                      f"1 frame in flight: {f(one, 'root_peak_kib') / 1024:.1f} MiB; {big['ranks']} ranks, K = 1"))
    write_summary(path, lines)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("sim")
    ap.add_argument("comp")
    ap.add_argument("perf")
    ap.add_argument("--summary")
    a = ap.parse_args()
    sim, comp = read(a.sim), read(a.comp)
    os.makedirs(a.perf, exist_ok=True)
    chart_sim(sim, os.path.join(a.perf, "memory_sim.png"))
    chart_fieldlines(sim, os.path.join(a.perf, "memory_fieldlines.png"))
    chart_compositor(comp, os.path.join(a.perf, "memory_compositor.png"))
    if a.summary:
        summary(sim, comp, a.summary)


if __name__ == "__main__":
    main()
