"""Charts and headline figures of the field-line suite (bench/suite_fieldlines.sh).

    fieldlines.py RESULTS/fieldlines.csv PERF

Draws PERF/fieldlines_bin.png (the bin sweep at step_frac 0.5), PERF/fieldlines_step.png
(the step_frac sweep at bin 4): x = trace ms, y = deviation of the drawn lines from the
analytic dipole lines in pixels of a 512-pixel frame of the whole domain, one point per knob
value, worst line (max) and typical point (median); and PERF/fieldlines_memory.png: the
replicated coarse grid per rank against bin for larger 3D grids. Prints the headline
figures, one per line: figure|value|unit|note."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DEFAULT_BIN, DEFAULT_STEP = 4, 0.5
CASES = {
    "meridional": "2D meridional, qspherical {n}² (log r, r in [1, 20])",
    "cartesian": "3D Cartesian {n}³ beside the dipole",
}


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        r["bin"] = int(r["bin"])
        r["cells"] = int(r["cells"])
        for k in ("step_frac", "trace_ms", "build_ms", "dev_max", "dev_median", "dev_px_max", "dev_px_median"):
            r[k] = float(r[k]) if r[k] else None
        for k in ("lines", "points", "steps_stops"):
            r[k] = int(r[k]) if r[k] else None
        for k in ("coarse_cells", "coarse_bytes", "peak_bytes"):
            r[k] = int(r[k])
    return rows


def sweep_chart(rows, knob, fixed, out, title):
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.2))
    for ax, case in zip(axes, CASES):
        pts = sorted((r for r in rows if r["case"] == case and r[fixed[0]] == fixed[1]), key=lambda r: r[knob])
        if not pts:
            continue
        x = [r["trace_ms"] for r in pts]
        for key, label, style in (("dev_px_max", "worst line (max)", dict(marker="o", color="tab:red")),
                                  ("dev_px_median", "typical point (median)",
                                   dict(marker="s", color="tab:blue", markerfacecolor="none"))):
            y = [r[key] for r in pts]
            ax.plot(x, y, label=label, **style)
            for k, (r, xi, yi) in enumerate(zip(pts, x, y)):
                default = r[knob] == (DEFAULT_BIN if knob == "bin" else DEFAULT_STEP)
                # Labels alternate above and below the points, so close points stay readable.
                ax.annotate(f"{knob} {r[knob]:g}" + (" (default)" if default else ""), (xi, yi),
                            textcoords="offset points", xytext=(5, 5 if k % 2 == 0 else -12), fontsize=8,
                            fontweight="bold" if default else "normal")
        ax.axhline(1.0, color="grey", linestyle=":", linewidth=1)
        ax.text(0.01, 1.05, "1 pixel", fontsize=8, color="grey", va="bottom", transform=ax.get_yaxis_transform())
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.margins(x=0.15)
        ax.set_xlabel("trace ms (one frame's lines, best of 3; log)")
        ax.set_ylabel("distance from the analytic line (pixels of a 512² frame; log)")
        ax.set_title(CASES[case].format(n=pts[0]["cells"]) + f", {pts[0]['lines']} lines", fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def memory_chart(rows, out):
    fig, ax = plt.subplots(figsize=(8, 5.2))
    mem = [r for r in rows if r["case"] == "memory"]
    for n, colour in zip(sorted({r["cells"] for r in mem}), ("tab:green", "tab:blue", "tab:purple", "tab:red")):
        pts = sorted((r for r in mem if r["cells"] == n), key=lambda r: r["bin"])
        bins = [r["bin"] for r in pts]
        ax.plot(bins, [r["coarse_bytes"] / 2**20 for r in pts], marker="o", color=colour,
                label=f"{n}³ grid: coarse field kept")
        ax.plot(bins, [r["peak_bytes"] / 2**20 for r in pts], marker="o", color=colour, linestyle="--",
                markerfacecolor="none", label=f"{n}³ grid: peak with the reduction buffer")
    ax.axvline(DEFAULT_BIN, color="grey", linestyle=":")
    ax.text(DEFAULT_BIN * 1.05, ax.get_ylim()[0] * 2 if ax.get_ylim()[0] > 0 else 0.01, "default bin", fontsize=8)
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xticks([1, 2, 4, 8, 16])
    ax.set_xticklabels(["1", "2", "4", "8", "16"])
    ax.set_xlabel("bin (fine cells per coarse cell per axis)")
    ax.set_ylabel("MiB on every rank (log)")
    ax.set_title("The replicated coarse field-line grid per rank against bin (3D, any number of ranks)", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def headlines(rows):
    out = []
    # Figure names carry no commas: bench_summary writes them unquoted.
    for case, what in (("cartesian", "3D dipole"), ("meridional", "2D meridional dipole")):
        d = [r for r in rows if r["case"] == case and r["bin"] == DEFAULT_BIN and r["step_frac"] == DEFAULT_STEP][0]
        out.append((f"field-line deviation at the defaults (bin 4 and step_frac 0.5): {what}",
                    f"{d['dev_px_median']:.3f}", "px",
                    f"median over the drawn lines on a 512-px frame of a {d['cells']}-cell grid; worst line "
                    f"{d['dev_px_max']:.2f} px ({100 * d['dev_max']:.2f}% of r); trace {d['trace_ms']:.1f} ms for "
                    f"{d['lines']} lines"))
    m = {(r["cells"], r["bin"]): r for r in rows if r["case"] == "memory"}
    r512, r1024 = m[(512, DEFAULT_BIN)], m[(1024, DEFAULT_BIN)]
    out.append(("replicated coarse field-line grid per rank at bin 4 for a 512^3 grid",
                f"{r512['coarse_bytes'] / 2**20:.1f}", "MiB",
                f"peak {r512['peak_bytes'] / 2**20:.0f} MiB with the reduction buffer; 1024^3: "
                f"{r1024['coarse_bytes'] / 2**20:.0f} MiB (peak {r1024['peak_bytes'] / 2**20:.0f})"))
    return out


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    rows = load(sys.argv[1])
    perf = sys.argv[2]
    os.makedirs(perf, exist_ok=True)
    sweep_chart(rows, "bin", ("step_frac", DEFAULT_STEP), os.path.join(perf, "fieldlines_bin.png"),
                "Field lines of a dipole: bin 1..16 at step_frac 0.5, one point per bin")
    sweep_chart(rows, "step_frac", ("bin", DEFAULT_BIN), os.path.join(perf, "fieldlines_step.png"),
                "Field lines of a dipole: step_frac 0.1..1 at bin 4, one point per step_frac")
    memory_chart(rows, os.path.join(perf, "fieldlines_memory.png"))
    for figure, value, unit, note in headlines(rows):
        print(f"{figure}|{value}|{unit}|{note}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
