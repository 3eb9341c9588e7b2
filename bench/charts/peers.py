"""Charts and headline figures of the peers suite (bench/suite_peers.sh).

    peers.py RESULTS WORK PERF

Reads RESULTS/peers_images.csv and peers_times.csv (bench/peers/compare.py) and the images
under WORK/<field>/ (bench-peers and the peers), draws
  PERF/peers_speed_accuracy.png  error against time, one point per tool and sampling setting
  PERF/peers_montage.png         the blobs images next to the reference, and their errors
  PERF/peers_constant.png        the constant-field check: each tool's error map
and prints the headline figures, one per line: figure|value|unit|note."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

STYLE = {  # tool: label, colour, marker
    "heliograph": ("heliograph (samples S)", "tab:blue", "o"),
    "vtk": ("VTK window (sample distance diag/S)", "tab:red", "s"),
    "vtkraw": ("VTK ray-cast image, before display", "tab:orange", "D"),
    "yt": ("yt (N samples per cell)", "tab:green", "^"),
}
COMPARABLE = {"heliograph": "400", "vtk": "400", "vtkraw": "400", "yt": "1"}


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def pick(rows, **kw):
    return [r for r in rows if all(r[k] == v for k, v in kw.items())]


def one(rows, **kw):
    got = pick(rows, **kw)
    if not got:
        raise SystemExit(f"peers.py: no row with {kw}")
    return got[0]


def speed_accuracy(images, times, size, out):
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.2))
    blobs = pick(images, field="blobs")
    for ax, key, ylabel in ((axes[0], "rmse_lsb", "8-bit RMSE against the reference (LSB)"),
                            (axes[1], "max_lsb", "largest 8-bit error (LSB)")):
        for tool, (label, colour, marker) in STYLE.items():
            rows = sorted(pick(blobs, tool=tool), key=lambda r: float(r["ms"]))
            if not rows:
                continue
            x = [float(r["ms"]) for r in rows]
            y = [float(r[key]) for r in rows]
            ax.plot(x, y, marker=marker, color=colour, label=label, linestyle="-" if tool != "vtkraw" else ":",
                    markerfacecolor="none" if tool == "vtkraw" else colour)
            for r, xi, yi in zip(rows, x, y):
                ax.annotate(r["setting"], (xi, yi), textcoords="offset points", xytext=(4, 4), fontsize=8, color=colour)
            new = pick(times, field="blobs", tool=f"{tool}-newdata")
            if new:
                warm = one(blobs, tool=tool, setting=new[0]["setting"])
                xn = float(new[0]["ms"])
                ax.plot([float(warm["ms"]), xn], [float(warm[key])] * 2, color=colour, linestyle="--", linewidth=1)
                ax.plot([xn], [float(warm[key])], marker="x", color=colour, markersize=9,
                        label=f"{tool}: new data every frame ({new[0]['setting']})")
        ax.set_xscale("log")
        ax.set_xlabel("ms per frame (warm, best of a few; log scale)")
        ax.set_ylabel(ylabel)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8, loc="best")
    fig.suptitle(f"The peers on the 256³ blobs field, {size}² image: one point per tool and sampling setting "
                 "(heliograph's frame includes uploading the field)", fontsize=11)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def error_map(img, ref):
    return np.abs(img.astype(np.int64) - ref.astype(np.int64)).max(axis=2)


def montage(images, work, field, names, out, title):
    ref = np.load(os.path.join(work, field, "reference.npy"))
    n = len(names) + 1
    fig, axes = plt.subplots(2, n, figsize=(4.2 * n, 8.8))
    axes[0][0].imshow(ref, interpolation="nearest")
    axes[0][0].set_title("reference (double precision)", fontsize=9)
    axes[1][0].axis("off")
    axes[1][0].text(0.5, 0.5, "|error| per pixel\n(largest channel,\n8-bit steps)", ha="center", va="center",
                    fontsize=10, transform=axes[1][0].transAxes)
    shown = None
    for k, (tool, setting) in enumerate(names, start=1):
        img = np.load(os.path.join(work, field, f"{tool}_{setting}.npy"))
        r = one(images, field=field, tool=tool, setting=setting)
        axes[0][k].imshow(img, interpolation="nearest")
        axes[0][k].set_title(f"{STYLE[tool][0].split(' (')[0]} [{setting}]\n{float(r['ms']):.0f} ms", fontsize=9)
        shown = axes[1][k].imshow(error_map(img, ref), cmap="magma", vmin=0, vmax=8, interpolation="nearest")
        axes[1][k].set_title(f"rmse {float(r['rmse_lsb']):.2f}, max {r['max_lsb']} LSB", fontsize=9)
    for ax in axes.flat:
        ax.set_xticks([])
        ax.set_yticks([])
    fig.colorbar(shown, ax=list(axes[1][1:]), shrink=0.8, label="|error| (LSB, clipped at 8)")
    fig.suptitle(title, fontsize=11)
    fig.savefig(out, dpi=110)
    plt.close(fig)


def headlines(images, times, size):
    def ms(tool, setting, table=times):
        return float(one(table, field="blobs", tool=tool, setting=setting)["ms"])

    ours = ms("heliograph", "400")
    fixed = ms("heliograph-fixed", "400")
    vtk, yt = ms("vtk", "400"), ms("yt", "1")
    def new(tool, setting):
        got = pick(times, field="blobs", tool=f"{tool}-newdata", setting=setting)
        if not got:
            return "new data every frame: not timed in the quick run"
        t = float(got[0]["ms"])
        return f"with new data every frame {t:.0f} ms = {t / ours:.2f}x"

    lines = [
        ("time VTK / heliograph (256^3 field; >1: heliograph faster)", f"{vtk / ours:.2f}", "x",
         f"warm: VTK {vtk:.0f} ms, heliograph {ours:.0f} ms (of it {fixed:.0f} ms per frame whatever the image: "
         f"the block's scan and brick classification); VTK {new('vtk', '400')}"),
        ("time yt / heliograph (256^3 field; >1: heliograph faster)", f"{yt / ours:.2f}", "x",
         f"warm: yt {yt:.0f} ms at 1 sample per cell; yt {new('yt', '1')}"),
    ]
    # Issue #15's goals. heliograph's time is always the in-situ one (the block scanned and
    # classified every frame); VTK's warm time reuses its tables.
    def verdict(value, goal, at_least=True):
        met = value >= goal if at_least else value <= goal
        return "met" if met else "not met"
    err = {t: float(one(images, field="blobs", tool=t, setting=COMPARABLE[t])["rmse_lsb"]) for t in ("heliograph", "vtk")}
    lower = "lower" if err["heliograph"] < err["vtk"] else "not lower"
    lines.append(("goal: VTK warm / heliograph (256^3 field)", f"{vtk / ours:.2f}", "x",
                  f"goal >= 2x at lower error: {verdict(vtk / ours, 2.0)}; RMSE {err['heliograph']:.3f} vs "
                  f"{err['vtk']:.3f} LSB ({lower})"))
    got = pick(times, field="blobs", tool="vtk-newdata", setting="400")
    if got:
        t = float(got[0]["ms"])
        lines.append(("goal: VTK with new data every frame / heliograph (256^3 field)", f"{t / ours:.2f}", "x",
                      f"goal >= 3x at lower error: {verdict(t / ours, 3.0)}; VTK {t:.0f} ms, heliograph {ours:.0f} ms"))
    # The goal holds for a dense field too: the constant one is the suite's dense field (64^3,
    # nothing to skip), timed warm only.
    c_ours = float(one(times, field="constant", tool="heliograph", setting="400")["ms"])
    c_vtk = float(one(times, field="constant", tool="vtk", setting="400")["ms"])
    c_err = {t: float(one(images, field="constant", tool=t, setting=COMPARABLE[t])["rmse_lsb"]) for t in ("heliograph", "vtk")}
    c_lower = "lower" if c_err["heliograph"] < c_err["vtk"] else "not lower"
    lines.append(("goal: VTK warm / heliograph (64^3 constant field: dense)", f"{c_vtk / c_ours:.2f}", "x",
                  f"goal >= 2x at lower error: {verdict(c_vtk / c_ours, 2.0)}; VTK {c_vtk:.1f} ms, heliograph "
                  f"{c_ours:.1f} ms; RMSE {c_err['heliograph']:.3f} vs {c_err['vtk']:.3f} LSB ({c_lower}); "
                  "new data every frame not timed on it"))
    # The goal is stated for a 512^2 frame; a quick run's smaller image only shows the share.
    judged = verdict(fixed / ours, 0.10, at_least=False) if size == 512 else f"not judged at {size}^2"
    lines.append((f"goal: fixed per-frame cost / a {size}^2 frame (256^3 block)", f"{fixed / ours:.3f}", "ratio",
                  f"goal <= 0.10 at 512^2: {judged}; {fixed:.1f} of {ours:.1f} ms (the same frame at 8^2)"))
    # Figure names carry no commas: bench_summary writes them unquoted.
    for tool, what in (("heliograph", "heliograph at 400 samples"), ("vtk", "VTK at sample distance diag/400"),
                       ("yt", "yt at 1 sample per cell")):
        r = one(images, field="blobs", tool=tool, setting=COMPARABLE[tool])
        note = f"max {r['max_lsb']} LSB, {float(r['over2_pct']):.2f}% of pixels off by more than 2"
        if tool == "vtk":
            raw = one(images, field="blobs", tool="vtkraw", setting="400")
            note += (f"; its ray-cast image before the display step: rmse {float(raw['rmse_lsb']):.2f}, "
                     f"max {raw['max_lsb']} LSB")
        lines.append((f"8-bit RMSE vs reference: {what}", f"{float(r['rmse_lsb']):.3f}", "LSB", note))
    return lines


def main():
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    results, work, perf = sys.argv[1:]
    images = read(os.path.join(results, "peers_images.csv"))
    times = read(os.path.join(results, "peers_times.csv"))
    os.makedirs(perf, exist_ok=True)
    size = int(np.load(os.path.join(work, "blobs", "reference.npy")).shape[0])
    speed_accuracy(images, times, size, os.path.join(perf, "peers_speed_accuracy.png"))
    montage(images, work, "blobs", [("heliograph", "400"), ("vtk", "400"), ("vtkraw", "400"), ("yt", "1")],
            os.path.join(perf, "peers_montage.png"),
            f"256³ blobs field, {size}² image, comparable sampling (~1 sample per cell along the ray)")
    csize = int(np.load(os.path.join(work, "constant", "reference.npy")).shape[0])
    montage(images, work, "constant", [("heliograph", "400"), ("vtk", "400"), ("vtkraw", "400"), ("yt", "1")],
            os.path.join(perf, "peers_constant.png"),
            f"Convention check: a constant field (64³, {csize}² image), every pixel inside the box known in closed form")
    for figure, value, unit, note in headlines(images, times, size):
        print(f"{figure}|{value}|{unit}|{note}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
