"""Charts and headline figures of the accuracy suite (bench/suite_accuracy.sh).

  accuracy.py --results DIR --charts DIR   draws DIR/accuracy_{samples,lut,early_term,wire,preintegrate}.png
  accuracy.py --results DIR --headlines    prints one headline per line: figure|value|unit|note

Reads the CSVs bench-accuracy wrote (bench/results/accuracy_*.csv). Needs matplotlib
(Debian's python3-matplotlib); run it with /usr/bin/python3."""
import argparse
import csv
import os
import sys


def load(results, name):
    path = os.path.join(results, f"accuracy_{name}.csv")
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in ("value", "ms", "composite_ms", "rmse_lsb", "mean_alpha"):
            r[k] = float(r[k])
        for k in ("image", "samples", "n_lut", "max_lsb", "subdomains", "emulated", "ref_stride", "wire_bytes",
                  "px_compared", "px_flagged", "ref_samples"):
            r[k] = int(float(r[k]))
    return rows


def pick(rows, **kw):
    return [r for r in rows if all(r[k] == v for k, v in kw.items())]


def stride_note(rows):
    strides = sorted({(r["image"], r["ref_stride"]) for r in rows if r["ref_stride"] > 1})
    return "; ".join(f"{s}² compared on every {k}nd pixel per axis" for s, k in strides)


# --- charts -------------------------------------------------------------------------------


def plt_setup():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams.update({"font.size": 10, "axes.grid": True, "grid.alpha": 0.3, "legend.fontsize": 8.5})
    return plt


def error_axes(ax_rmse, ax_max, xlabel):
    ax_rmse.set_xlabel(xlabel)
    ax_max.set_xlabel(xlabel)
    ax_rmse.set_ylabel("RMSE against the reference (8-bit LSB; 0 drawn at 0.001)")
    ax_max.set_ylabel("max error against the reference (8-bit LSB)")
    ax_rmse.set_yscale("log")
    ax_max.set_yscale("symlog", linthresh=1)
    ax_max.axhline(1, color="0.4", lw=0.8, ls=":")
    ax_max.set_ylim(bottom=0)


def label_points(ax, xs, ys, labels, color):
    # Alternating above / below so neighbouring labels do not run into each other.
    for i, (x, y, t) in enumerate(zip(xs, ys, labels)):
        ax.annotate(t, (x, y), textcoords="offset points", xytext=(4, 4 if i % 2 == 0 else -10), fontsize=7,
                    color=color)


def ms_axis(ax):
    """Log x for times, with plain numbers as labels (a narrow range gets no 1.3x10^2 clutter)."""
    from matplotlib.ticker import FuncFormatter
    ax.set_xscale("log")
    plain = FuncFormatter(lambda v, _: f"{v:g}")
    ax.xaxis.set_major_formatter(plain)
    lo, hi = ax.get_xlim()
    ax.xaxis.set_minor_formatter(plain if hi / lo < 20 else FuncFormatter(lambda v, _: ""))
    ax.tick_params(axis="x", which="minor", labelsize=7.5)


def fmt_knob(v):
    return f"{v:g}"


def draw_knob_chart(plt, rows, out, title, series_styles, refs, knob_label, knob_log):
    """x = ms per frame, y = error, one point per knob value (labelled); a third panel shows
    the ms against the knob itself, which the first two only give as point labels."""
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(17, 5.6), gridspec_kw={"width_ratios": [1, 1, 0.75]})
    for (series, size), (color, marker, label) in series_styles.items():
        for ref, ls, ref_label in refs:
            pts = sorted(pick(rows, series=series, image=size, ref=ref), key=lambda r: r["value"])
            if not pts:
                continue
            xs = [r["ms"] for r in pts]
            name = f"{label}{ref_label}"
            kw = dict(ls=ls, marker=marker, color=color, label=name, mfc=color if ls == "-" else "none", lw=1.0)
            a.plot(xs, [max(r["rmse_lsb"], 1e-3) for r in pts], **kw)
            b.plot(xs, [r["max_lsb"] for r in pts], **kw)
            if ls == "-":
                labels = [fmt_knob(r["value"]) for r in pts]
                label_points(a, xs, [max(r["rmse_lsb"], 1e-3) for r in pts], labels, color)
                label_points(b, xs, [r["max_lsb"] for r in pts], labels, color)
                c.plot([r["value"] for r in pts], xs, marker=marker, color=color, label=label)
    for ax in (a, b):
        ms_axis(ax)
    error_axes(a, b, "ms per frame (renderer: upload, bricks, march, read-back)")
    if knob_log:
        c.set_xscale("log", base=2)
    c.set_xlabel(knob_label)
    c.set_ylabel("ms per frame")
    c.set_ylim(bottom=0)
    handles, labels = a.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=8.5, frameon=False)
    c.legend(loc="best", fontsize=7.5)
    fig.suptitle(title + f"\npoints labelled with {knob_label}; times: best of 2 or more frames, machine shared with other builds",
                 fontsize=10.5)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.savefig(out, dpi=110)
    plt.close(fig)


def chart_samples(plt, rows, out):
    sizes = sorted({r["image"] for r in rows})
    colors = {"skip": "tab:blue", "noskip": "tab:orange", "defaults": "tab:green"}
    names = {"skip": "skipping on", "noskip": "skipping off", "defaults": "all other knobs at defaults"}
    markers = ["o", "s", "^"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(13, 5.6))
    for si, size in enumerate(sizes):
        ls = "-" if si == 0 else "--"
        for series, color in colors.items():
            pts = sorted(pick(rows, series=series, image=size), key=lambda r: r["value"])
            if not pts:
                continue
            xs = [r["ms"] for r in pts]
            lab = [fmt_knob(r["value"]) for r in pts]
            kw = dict(ls=ls, marker=markers[si % 3], color=color, label=f"{size}², {names[series]}")
            a.plot(xs, [max(r["rmse_lsb"], 1e-3) for r in pts], **kw)
            b.plot(xs, [r["max_lsb"] for r in pts], **kw)
            if series != "defaults":
                label_points(a, xs, [max(r["rmse_lsb"], 1e-3) for r in pts], lab, color)
                # Many points sit at 1 LSB: only those above it get a label here.
                big = [(x, r["max_lsb"], t) for x, r, t in zip(xs, pts, lab) if r["max_lsb"] > 1]
                label_points(b, [p[0] for p in big], [p[1] for p in big], [p[2] for p in big], color)
    for ax in (a, b):
        ms_axis(ax)
        ax.legend(loc="upper right")
    error_axes(a, b, "ms per frame (renderer: upload, bricks, march, read-back)")
    field = rows[0]["field"] if rows else ""
    ref = rows[0]["ref_samples"] if rows else 0
    note = stride_note(rows)
    fig.suptitle(f"samples per diagonal (point labels; on the right only above 1 LSB) against the dense reference "
                 f"({ref} samples)\n{field} field, medium opacity, n_lut 4096, no early termination, one block; "
                 "skipping changes the time, not the image" + (f"\n{note}" if note else ""), fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def chart_preintegrate(plt, rows, out):
    colors = {"point": ("tab:orange", "s", "point samples (LUT per sample)"),
              "preintegrated": ("tab:blue", "o", "pre-integrated segments (preintegrate = true)")}
    fig, (a, b) = plt.subplots(1, 2, figsize=(13, 5.6))
    for series, (color, marker, name) in colors.items():
        pts = sorted(pick(rows, series=series), key=lambda r: r["value"])
        if not pts:
            continue
        xs = [r["ms"] for r in pts]
        lab = [fmt_knob(r["value"]) for r in pts]
        a.plot(xs, [max(r["rmse_lsb"], 1e-3) for r in pts], marker=marker, color=color, label=name)
        b.plot(xs, [r["max_lsb"] for r in pts], marker=marker, color=color, label=name)
        label_points(a, xs, [max(r["rmse_lsb"], 1e-3) for r in pts], lab, color)
        label_points(b, xs, [r["max_lsb"] for r in pts], lab, color)
    for ax in (a, b):
        ms_axis(ax)
        ax.legend(loc="upper right")
    a.axhline(0.5, color="tab:green", lw=0.8, ls="--")
    b.axhline(2, color="tab:green", lw=0.8, ls="--")
    error_axes(a, b, "ms per frame (renderer: upload, bricks, march, read-back)")
    r0 = rows[0]
    note = stride_note(rows)
    fig.suptitle(f"point samples against pre-integrated segments, {r0['field']} field, steep band, {r0['image']}², "
                 f"n_lut {r0['n_lut']}, one block (points labelled with samples)\nagainst the pre-integrated double "
                 f"reference at {r0['ref_samples']} samples (the continuous integral); dashed: the goal, RMSE 0.5 "
                 "and max 2 LSB" + (f"; {note}" if note else ""), fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def chart_wire(plt, rows, out):
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(16, 5.4), gridspec_kw={"width_ratios": [1, 1, 0.8]})
    colors = {"faint rgba8": "tab:red", "faint rgba16f": "tab:blue", "dense rgba8": "tab:orange",
              "dense rgba16f": "tab:cyan"}
    for series, color in colors.items():
        for emulated, ls, mk in ((0, "-", "o"), (1, "--", "s")):
            pts = sorted(pick(rows, series=series, emulated=emulated, ref="lattice"), key=lambda r: r["value"])
            if not pts:
                continue
            xs = [r["subdomains"] for r in pts]
            kw = dict(ls=ls, marker=mk, color=color, mfc=color if not emulated else "none",
                      label=f"{series}, {'emulated' if emulated else 'real split'}")
            a.plot(xs, [max(r["rmse_lsb"], 1e-3) for r in pts], **kw)
            b.plot(xs, [r["max_lsb"] for r in pts], **kw)
            if not emulated:
                c.plot(xs, [r["composite_ms"] for r in pts], ls=ls, marker=mk, color=color, label=series)
    from matplotlib.ticker import FuncFormatter, LogLocator
    for ax in (a, b, c):
        ax.set_xscale("log", base=2)
        ax.xaxis.set_major_locator(LogLocator(base=4))
        ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    error_axes(a, b, "subdomains along each ray")
    b.set_ylim(0, 400)
    c.set_xlabel("subdomains along each ray (real split)")
    c.set_ylabel("composite ms per frame (decode + ordered reduce + 8 bits)")
    c.set_yscale("log")
    handles, labels = a.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=8.5, frameon=False)
    c.legend(loc="upper left", fontsize=7.5)
    real = pick(rows, emulated=0, ref="lattice")
    emu = pick(rows, emulated=1, ref="lattice")
    checks = pick(rows, ref="emulation_check")
    worst = max((r["max_lsb"] for r in checks), default=None)
    t = "rgba8 against rgba16f tiles, error against the reference on the same lattice (n_lut 4096, no early termination)\n"
    if real:
        t += f"real: {real[0]['field']} field split into slabs along the view, {real[0]['image']}², 400 samples; "
    if emu:
        t += f"emulated: {emu[0]['field']} pattern repeated along the view, {emu[0]['image']}², 4096 steps through the depth"
    if worst is not None:
        t += f"\nemulation = real split of the same grid within {worst} LSB at {', '.join(str(r['subdomains']) for r in checks[:1])} slabs"
    fig.suptitle(t, fontsize=10)
    fig.tight_layout(rect=(0, 0.09, 1, 1))
    fig.savefig(out, dpi=110)
    plt.close(fig)


def charts(results, out_dir):
    plt = plt_setup()
    os.makedirs(out_dir, exist_ok=True)
    s = load(results, "samples")
    if s:
        chart_samples(plt, s, os.path.join(out_dir, "accuracy_samples.png"))
    lut = load(results, "lut")
    if lut:
        size = lut[0]["image"]
        styles = {("viridis", size): ("tab:blue", "o", "viridis (256 entries)"),
                  ("cmr.fusion", size): ("tab:red", "s", "cmr.fusion (511 entries)")}
        note = stride_note(lut)
        draw_knob_chart(plt, lut, os.path.join(out_dir, "accuracy_lut.png"),
                        f"n_lut: LUT against the exact transfer function, {lut[0]['field']} field, dense opacity, "
                        f"{size}², 400 samples" + (f"; {note}" if note else ""),
                        styles, [("lattice", "-", ", vs exact TF on the same lattice"),
                                 ("dense", "--", ", vs dense reference (4096 samples)")], "n_lut", True)
    et = load(results, "early_term")
    if et:
        size = et[0]["image"]
        styles = {("medium", size): ("tab:green", "o", "medium opacity"),
                  ("dense", size): ("tab:purple", "s", "dense opacity")}
        note = stride_note(et)
        draw_knob_chart(plt, et, os.path.join(out_dir, "accuracy_early_term.png"),
                        f"early_term_alpha against no early termination, {et[0]['field']} field, {size}², 400 samples, "
                        "n_lut 4096" + (f"; {note}" if note else ""),
                        styles, [("lattice", "-", ", vs same lattice"), ("dense", "--", ", vs dense reference")],
                        "early_term_alpha", False)
    w = load(results, "wire")
    if w:
        chart_wire(plt, w, os.path.join(out_dir, "accuracy_wire.png"))
    pi = load(results, "preintegrate")
    if pi:
        chart_preintegrate(plt, pi, os.path.join(out_dir, "accuracy_preintegrate.png"))


# --- headline figures ---------------------------------------------------------------------


def headlines(results):
    out = []
    s = load(results, "samples")
    if s:
        size = min(r["image"] for r in s)
        skip = sorted(pick(s, series="skip", image=size), key=lambda r: r["value"])
        at = {r["value"]: r for r in skip}
        first = None
        for i, r in enumerate(skip):
            if all(q["max_lsb"] <= 1 for q in skip[i:]):
                first = r
                break
        if first:
            base = at.get(400.0)
            ratio = f", {first['ms'] / base['ms']:.2f}x the ms of 400 samples" if base else ""
            out.append((f"samples for max error <= 1 LSB ({size}^2)", f"{first['value']:g}", "samples",
                        f"{first['ms']:.0f} ms per frame{ratio}; dense reference {first['ref_samples']} samples"))
        if 400.0 in at:
            r = at[400.0]
            out.append((f"error at samples 400 ({size}^2)", f"{r['max_lsb']}", "LSB max",
                        f"RMSE {r['rmse_lsb']:.3f} LSB, {r['ms']:.0f} ms per frame"))
        for sz in sorted({r["image"] for r in s}):
            a = {r["value"]: r for r in pick(s, series="skip", image=sz)}
            b = {r["value"]: r for r in pick(s, series="noskip", image=sz)}
            if 400.0 in a and 400.0 in b:
                out.append((f"empty-space skipping speed-up at 400 samples ({sz}^2)", f"{b[400.0]['ms'] / a[400.0]['ms']:.2f}",
                            "x", f"{b[400.0]['ms']:.0f} -> {a[400.0]['ms']:.0f} ms; image bit-identical"))
        d = {r["value"]: r for r in pick(s, series="defaults", image=size)}
        if 400.0 in d:
            r = d[400.0]
            out.append((f"error with every default ({size}^2)", f"{r['max_lsb']}", "LSB max",
                        f"RMSE {r['rmse_lsb']:.3f} LSB against the dense reference; samples 400, n_lut {r['n_lut']}, "
                        f"early_term {r['early_term']}, wire {r['wire']}"))
    lut = load(results, "lut")
    if lut:
        f = {r["value"]: r for r in pick(lut, series="cmr.fusion", ref="lattice")}
        if 256.0 in f and 4096.0 in f:
            out.append(("cmr.fusion n_lut 256 vs 4096", f"{f[256.0]['max_lsb']} vs {f[4096.0]['max_lsb']}", "LSB max",
                        f"RMSE {f[256.0]['rmse_lsb']:.3f} vs {f[4096.0]['rmse_lsb']:.3f} LSB against the exact transfer function"))
        for cmap in ("viridis", "cmr.fusion"):
            pts = sorted(pick(lut, series=cmap, ref="lattice"), key=lambda r: r["value"])
            ok = next((r for i, r in enumerate(pts) if all(q["max_lsb"] <= 1 for q in pts[i:])), None)
            if ok:
                out.append((f"smallest n_lut with max error <= 1 LSB ({cmap})", f"{ok['value']:g}", "entries",
                            "against the exact transfer function on the same lattice"))
    et = load(results, "early_term")
    if et:
        d = {r["value"]: r for r in pick(et, series="dense", ref="lattice")}
        if 0.99 in d and 1.0 in d:
            out.append(("early_term_alpha 0.99 speed-up (dense opacity)", f"{d[1.0]['ms'] / d[0.99]['ms']:.2f}", "x",
                        f"max {d[0.99]['max_lsb']} LSB, RMSE {d[0.99]['rmse_lsb']:.3f} LSB against no early termination"))
    w = load(results, "wire")
    if w:
        for emulated in (0, 1):
            pts = pick(w, emulated=emulated, ref="lattice")
            if not pts:
                continue
            deepest = max(r["subdomains"] for r in pts)
            for tf in ("faint", "dense"):
                a = pick(pts, series=f"{tf} rgba8", subdomains=deepest)
                b = pick(pts, series=f"{tf} rgba16f", subdomains=deepest)
                if a and b:
                    kind = "emulated" if emulated else "real"
                    out.append((f"{tf} volume at {deepest} {kind} subdomains: rgba8 vs rgba16f",
                                f"{a[0]['max_lsb']} vs {b[0]['max_lsb']}", "LSB max",
                                f"RMSE {a[0]['rmse_lsb']:.2f} vs {b[0]['rmse_lsb']:.2f} LSB"))
        checks = pick(w, ref="emulation_check")
        if checks:
            out.append(("emulated vs real split (wire benchmark)", f"{max(r['max_lsb'] for r in checks)}", "LSB max",
                        f"at {' and '.join(sorted({str(r['subdomains']) for r in checks}))} slabs; both wires and opacities"))
    pi = load(results, "preintegrate")
    if pi:
        size = pi[0]["image"]
        point = {r["value"]: r for r in pick(pi, series="point")}
        seg = {r["value"]: r for r in pick(pi, series="preintegrated")}
        if 400.0 in point and 400.0 in seg:
            p4, s4 = point[400.0], seg[400.0]
            met = "met" if s4["rmse_lsb"] <= 0.5 and s4["max_lsb"] <= 2 else "not met"
            out.append((f"goal: pre-integrated error at 400 samples (turbulent, steep band, {size}^2)",
                        f"{s4['rmse_lsb']:.3f}", "LSB RMSE",
                        f"max {s4['max_lsb']} LSB (point samples: RMSE {p4['rmse_lsb']:.3f}, max {p4['max_lsb']}); "
                        f"goal RMSE <= 0.5 and max <= 2: {met}"))
            # The fewest pre-integrated samples at or below point-400's RMSE and max, and its time.
            ok = [r for v, r in sorted(seg.items()) if r["rmse_lsb"] <= p4["rmse_lsb"] and r["max_lsb"] <= p4["max_lsb"]]
            if ok:
                r = ok[0]
                ratio = r["ms"] / p4["ms"]
                out.append((f"goal: time of point-400's error, pre-integrated / point ({size}^2)", f"{ratio:.2f}", "x",
                            f"{r['value']:g} pre-integrated samples, {r['ms']:.0f} vs {p4['ms']:.0f} ms; "
                            f"goal <= 0.5: {'met' if ratio <= 0.5 else 'not met'}"))
            out.append((f"pre-integrated / point, ms at 400 samples ({size}^2)", f"{s4['ms'] / p4['ms']:.2f}", "x",
                        f"{s4['ms']:.0f} vs {p4['ms']:.0f} ms per frame"))
    for fig, value, unit, note in out:
        print(f"{fig}|{value}|{unit}|{note}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", required=True)
    ap.add_argument("--charts")
    ap.add_argument("--headlines", action="store_true")
    a = ap.parse_args()
    if a.headlines:
        headlines(a.results)
        return 0
    if not a.charts:
        print("accuracy.py: give --charts DIR or --headlines", file=sys.stderr)
        return 2
    try:
        charts(a.results, a.charts)
    except ImportError as e:
        print(f"accuracy.py: matplotlib is missing ({e}); install python3-matplotlib", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
