"""Charts for bench/suite_throughput.sh:
  throughput_rates.png  ray-march samples/s and slice pixels/s of heliograph against plain
                        OpenMP loops over the same data (bench-throughput --csv)
  throughput_demo.png   helio-demo with rendering on and off: step-loop time, and the time
                        render() blocks the simulation against the render's own time
Usage: throughput.py RATES_CSV DEMO_CSV OUTDIR
Prints the headline figures for bench_summary as lines "figure|value|unit|note"."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PLAIN = {"march": "plain OpenMP trilinear", "slice": "plain OpenMP bilinear+LUT"}


def load(path, numeric):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in numeric:
            r[k] = float(r[k])
    return rows


def cases(rows, kind):
    return list(dict.fromkeys((r["data"], r["image"]) for r in rows if r["kind"] == kind))


def rates_chart(rows, out):
    kinds = [k for k in ("march", "slice") if any(r["kind"] == k for r in rows)]
    fig, axes = plt.subplots(1, len(kinds), figsize=(7 * len(kinds), 5), squeeze=False)
    for ax, kind in zip(axes[0], kinds):
        cs = cases(rows, kind)
        methods = list(dict.fromkeys(r["method"] for r in rows if r["kind"] == kind))
        width = 0.8 / len(methods)
        for mi, m in enumerate(methods):
            xs, ys, cpu, labels = [], [], [], []
            for ci, c in enumerate(cs):
                r = next((r for r in rows if r["kind"] == kind and (r["data"], r["image"]) == c and r["method"] == m),
                         None)
                if not r:
                    continue
                base = next(b for b in rows if b["kind"] == kind and (b["data"], b["image"]) == c
                            and b["method"] == PLAIN[kind])
                xs.append(ci + (mi - (len(methods) - 1) / 2) * width)
                ys.append(r["rate_millions_per_s"])
                cpu.append(r["rate_per_cpu_s"])
                labels.append(f"{r['rate_millions_per_s'] / base['rate_millions_per_s']:.2f}")
            bars = ax.bar(xs, ys, width, label=m)
            ax.scatter(xs, [c / 2 for c in cpu], marker="_", s=200, c="black", zorder=4)
            for b, text in zip(bars, labels):
                ax.annotate(text, (b.get_x() + b.get_width() / 2, b.get_height()), ha="center", va="bottom",
                            fontsize=7)
        ax.scatter([], [], marker="_", s=200, c="black", label="same, from CPU time (per CPU-second / 2)")
        ax.set_xticks(range(len(cs)))
        ax.set_xticklabels([f"field {d}\nimage {i}" for d, i in cs])
        unit = "samples" if kind == "march" else "pixels"
        ax.set_ylabel(f"million {unit} per second (wall)")
        ax.set_title(f"{'volume ray-march (LUT and compositing included)' if kind == 'march' else '2D slice'}: "
                     f"numbers = ratio to the {PLAIN[kind]} loop", fontsize=9)
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"heliograph on PoCL against plain OpenMP loops, same data, same {os.cpu_count()} cores (shared)",
                 fontsize=11)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "throughput_rates.png"), dpi=110)
    plt.close(fig)


def configs(demo):
    return list(dict.fromkeys((int(r["ranks"]), r["grid"], int(r["steps"])) for r in demo))


def best(demo, cfg, render):
    mine = [r for r in demo if (int(r["ranks"]), r["grid"], int(r["steps"])) == cfg and r["render"] == render]
    return min(mine, key=lambda r: r["loop_s"] + r["finish_s"]) if mine else None


def demo_chart(rows, out):
    cfgs = configs(rows)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.8))
    names = [f"{ranks} rank{'s' if ranks > 1 else ''}, {grid}\n{steps} steps" for ranks, grid, steps in cfgs]
    xs = range(len(cfgs))
    for render, colour, dx in (("true", "tab:orange", -0.2), ("false", "tab:blue", 0.2)):
        ys, labels = [], []
        for cfg in cfgs:
            r = best(rows, cfg, render)
            ys.append(r["loop_s"] + r["finish_s"] if r else 0)
        a1.bar([x + dx for x in xs], ys, 0.4, color=colour,
               label=f"rendering {'on' if render == 'true' else 'off'} (step loop + finish, best run)")
    for x, cfg in zip(xs, cfgs):
        on, off = best(rows, cfg, "true"), best(rows, cfg, "false")
        if on and off:
            t_on, t_off = on["loop_s"] + on["finish_s"], off["loop_s"] + off["finish_s"]
            a1.annotate(f"+{100 * (t_on - t_off) / t_off:.0f}%", (x - 0.2, t_on), ha="center", va="bottom", fontsize=8)
    a1.set_xticks(list(xs))
    a1.set_xticklabels(names, fontsize=8)
    a1.set_ylabel("seconds")
    a1.set_title("helio-demo turbulence, a frame (2 scenes, 512^2) every 10 steps, state computed every step",
                 fontsize=9)
    a1.legend(fontsize=8)
    a1.grid(True, axis="y", alpha=0.3)
    ons = [best(rows, cfg, "true") for cfg in cfgs]
    a2.bar([x - 0.2 for x in xs], [r["render_ms_median"] for r in ons], 0.4, label="render_ms (median per scene frame)")
    a2.bar([x + 0.2 for x in xs], [r["blocked_ms_median"] for r in ons], 0.4,
           label="blocked_ms (median per render() call)")
    for x, r in zip(xs, ons):
        a2.annotate(f"{r['blocked_ms_median'] / r['render_ms_median']:.2f}", (x + 0.2, r["blocked_ms_median"]),
                    ha="center", va="bottom", fontsize=8)
    a2.set_xticks(list(xs))
    a2.set_xticklabels(names, fontsize=8)
    a2.set_ylabel("milliseconds")
    a2.set_title("time render() holds the step against the frame's render time (numbers: ratio)", fontsize=9)
    a2.legend(fontsize=8)
    a2.grid(True, axis="y", alpha=0.3)
    fig.suptitle(f"In-situ cost on {os.cpu_count()} shared cores: the simulation ranks and the background "
                 f"rendering share them", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "throughput_demo.png"), dpi=110)
    plt.close(fig)


def goals(rates):
    """Issue #15's goal 1, case by case, from CPU-time rates (the wall rates move with the load
    of a shared machine): the march without skipping against a plain loop doing the same work,
    and skipping against no skipping on the dense and the three-quarters transparent field;
    and goal 4's slices against the plain bilinear + LUT loop."""
    for data, image in cases(rates, "march"):
        mine = {r["method"]: r["rate_per_cpu_s"] for r in rates if r["kind"] == "march" and (r["data"], r["image"]) == (data, image)}
        on, off = mine.get("heliograph (default: skip_empty on)"), mine.get("heliograph (skip_empty off)")
        full = mine.get("plain OpenMP trilinear+LUT+over")
        if not (on and off and full):
            continue
        sparse = data.endswith("1/4")
        checks = [("skipping / no skipping", on / off, 3.0 if sparse else 1.0)]
        if not sparse:
            checks.append(("no skipping / plain loop with LUT+over", off / full, 1.0))
        for what, ratio, goal in checks:
            # Rates of one binary move by a few percent from run to run here: within 3% of
            # the goal is reported as such, not as met.
            verdict = "met" if ratio >= goal else "within 3% (noise), not met" if ratio >= 0.97 * goal else "not met"
            yield (f"goal: {what} ({data} -> {image})", f"{ratio:.3f}", "x", f"goal >= {goal:g}x per CPU-s: {verdict}")
    # Goal 4's slices: the whole render_slice (tile included) against the plain loop.
    for data, image in cases(rates, "slice"):
        mine = {r["method"]: r["rate_per_cpu_s"] for r in rates if r["kind"] == "slice" and (r["data"], r["image"]) == (data, image)}
        ours, plain = mine.get("heliograph"), mine.get(PLAIN["slice"])
        if not (ours and plain):
            continue
        ratio = ours / plain
        verdict = "met" if ratio >= 0.9 else "within 3% (noise), not met" if ratio >= 0.97 * 0.9 else "not met"
        yield (f"goal: slices / plain loop ({data} -> {image})", f"{ratio:.3f}", "x",
               f"goal >= 0.9x per CPU-s: {verdict}")
    # Goal 4's dome: its CPU time per sample against the perspective camera's, same field.
    for data, image in cases(rates, "camera"):
        mine = {r["method"]: r["rate_per_cpu_s"] for r in rates if r["kind"] == "camera" and (r["data"], r["image"]) == (data, image)}
        persp, dome = mine.get("heliograph perspective"), mine.get("heliograph dome")
        if not (persp and dome):
            continue
        ratio = persp / dome
        verdict = "met" if ratio <= 1.5 else "within 3% (noise), not met" if ratio <= 1.03 * 1.5 else "not met"
        yield (f"goal: dome / perspective, CPU time per sample ({data} -> {image})", f"{ratio:.2f}", "x",
               f"goal <= 1.5x: {verdict}; {dome:.1f} vs {persp:.1f} Msamples per CPU-s")
    # The dome's skipping on the three-quarters transparent field (no goal of its own: seen from
    # the box centre, on the visible quarter's edge, about half the lattice samples lie in
    # visible bricks, so skipping can give about 2x).
    for data, image in cases(rates, "camera"):
        mine = {r["method"]: r["rate_per_cpu_s"] for r in rates if r["kind"] == "camera" and (r["data"], r["image"]) == (data, image)}
        on, off = mine.get("heliograph dome (default: skip_empty on)"), mine.get("heliograph dome (skip_empty off)")
        if on and off:
            yield (f"dome: skipping / no skipping ({data} -> {image})", f"{on / off:.2f}", "x",
                   "per CPU-s; from the box centre, on the visible quarter's edge: about half the samples "
                   "lie in visible bricks")


def headline(rates, demo):
    for kind, what in (("march", "ray-march samples/s"), ("slice", "slice pixels/s")):
        cs = cases(rates, kind)
        if not cs:
            continue
        c = cs[-1]  # the largest case
        mine = {r["method"]: r for r in rates if r["kind"] == kind and (r["data"], r["image"]) == c}
        base = mine[PLAIN[kind]]
        ours = mine.get("heliograph (default: skip_empty on)", mine.get("heliograph"))
        note = (f"field {c[0]}, image {c[1]}: {ours['rate_millions_per_s']:.1f} vs "
                f"{base['rate_millions_per_s']:.1f} M/s wall; from CPU time "
                f"{ours['rate_per_cpu_s'] / base['rate_per_cpu_s']:.2f}")
        if kind == "march":
            off = mine["heliograph (skip_empty off)"]
            full = mine["plain OpenMP trilinear+LUT+over"]
            note += (f"; skip_empty off {off['rate_millions_per_s'] / base['rate_millions_per_s']:.2f}; "
                     f"vs a plain loop with LUT+over {ours['rate_millions_per_s'] / full['rate_millions_per_s']:.2f}")
        yield (f"{what} / plain OpenMP loop", f"{ours['rate_millions_per_s'] / base['rate_millions_per_s']:.2f}", "x",
               note)
    yield from goals(rates)
    for data, image in cases(rates, "march"):
        mine = {r["method"]: r for r in rates if r["kind"] == "march" and (r["data"], r["image"]) == (data, image)}
        lit, plain_on = mine.get("heliograph (shading on)"), mine.get("heliograph (default: skip_empty on)")
        if lit and plain_on:
            yield (f"shading's cost: time shaded / unshaded ({data} -> {image})",
                   f"{lit['cpu_ms'] / plain_on['cpu_ms']:.2f}", "x",
                   "CPU time per frame, skipping on; six more trilinear reads per visible sample")
    cfgs = configs(demo)
    if not cfgs:
        return
    main_cfg = cfgs[0]  # the first configuration run: 2 ranks
    on, off = best(demo, main_cfg, "true"), best(demo, main_cfg, "false")
    t_on, t_off = on["loop_s"] + on["finish_s"], off["loop_s"] + off["finish_s"]
    others = [(cfg, best(demo, cfg, "true")) for cfg in cfgs[1:]]
    extra = "".join(f"; {c[0]} rank(s) {c[1]}: {r['blocked_ms_median']:.1f} / {r['render_ms_median']:.0f} ms"
                    for c, r in others if r)
    yield ("demo blocked / render (medians)", f"{on['blocked_ms_median'] / on['render_ms_median']:.3f}", "x",
           f"{main_cfg[0]} ranks {main_cfg[1]}: {on['blocked_ms_median']:.1f} ms blocked per render() call, "
           f"{on['render_ms_median']:.0f} ms per scene frame in the background{extra}")
    # Issue #15's goal 5: what render() has the simulation's thread compute itself (thread
    # CPU time beyond the source's own calls and the MPI waits for the other ranks, which
    # Open MPI spends polling; median per call), per scene, against one copy of a rank's
    # block. The goal is judged on the cold copy: in situ the block is not in cache when
    # render() reads it (the simulation has streamed through its state since); the warm
    # copy, the same buffers again, is printed beside it, and so are the waits and the wall
    # time render() held the step (on these 2 shared cores it also waits for the cores the
    # background render holds).
    for cfg in cfgs:
        r = best(demo, cfg, "true")
        if r and r["copy_cold_ms"] > 0.0 and r["scenes"] > 0:
            share = r["own_cpu_ms_median"] / r["scenes"]
            ratio = share / r["copy_cold_ms"]
            warm = f"{share / r['copy_ms']:.0f}x" if r["copy_ms"] > 0 else "below the clock"
            yield (f"goal: render()'s own work per scene / one block copy ({cfg[0]} rank(s) {cfg[1]})",
                   f"{ratio:.1f}", "x",
                   f"goal <= 3: {'met' if ratio <= 3.0 else 'not met'}; {share:.2f} ms CPU per scene "
                   f"({int(r['scenes'])} per call: {r['blocked_cpu_ms_median']:.2f} ms, of it "
                   f"{r['source_cpu_ms_median']:.2f} in the source and {r['wait_cpu_ms_median']:.2f} waiting in MPI); "
                   f"a cold copy of the block {r['copy_cold_ms']:.3f} ms, warm {r['copy_ms']:.3f} ms "
                   f"({warm}); wall time held {r['blocked_ms_median']:.1f} ms "
                   f"(source {r['source_ms_median']:.1f})")
    n_on = len([r for r in demo if (int(r["ranks"]), r["grid"], int(r["steps"])) == main_cfg and r["render"] == "true"])
    # What a frame costs the machine, not only the clock: on a CPU device the background
    # render's threads take cores the ranks would step on.
    for cfg in cfgs:
        r_on, r_off = best(demo, cfg, "true"), best(demo, cfg, "false")
        if r_on and r_off and r_on["frames"] > 0:
            cpu_frame = (r_on["cpu_s"] - r_off["cpu_s"]) / r_on["frames"]
            yield (f"demo CPU-s per scene frame ({cfg[0]} rank(s) {cfg[1]})", f"{cpu_frame:.3f}", "s",
                   f"all ranks' CPU time with rendering on minus off, over {int(r_on['frames'])} scene frames; "
                   f"wall time per scene frame {r_on['render_ms_median'] / 1000:.3f} s (median render_ms)")
    yield ("demo step overhead at a frame per 10 steps", f"{100 * (t_on - t_off) / t_off:.0f}", "%",
           f"turbulence {main_cfg[1]}, {main_cfg[2]} steps, {main_cfg[0]} ranks: {t_on:.1f} s vs {t_off:.1f} s "
           f"(loop + finish, best of {n_on}); {1000 * t_off / (main_cfg[2] + 1):.0f} ms per demo step")


def main():
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    rates = load(sys.argv[1], ("work", "ms", "rate_millions_per_s", "cpu_ms", "rate_per_cpu_s"))
    demo = load(sys.argv[2], ("run", "ranks", "steps", "frames", "render_ms_median", "blocked_ms_median", "dropped", "init_s",
                              "loop_s", "finish_s", "cpu_s", "source_ms_median", "blocked_cpu_ms_median",
                              "source_cpu_ms_median", "wait_cpu_ms_median", "own_cpu_ms_median", "copy_ms", "copy_cold_ms",
                              "scenes"))
    rates_chart(rates, sys.argv[3])
    if demo:
        demo_chart(demo, sys.argv[3])
    for fig in headline(rates, demo):
        print("|".join(fig))
    return 0


if __name__ == "__main__":
    sys.exit(main())
