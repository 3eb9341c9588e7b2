"""What bench/charts/scale.py and memory.py share: reading a suite's CSV, one look for every
axis, saving a figure, and the headline lines a suite turns into bench_summary rows."""
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (re-exported for the chart scripts)


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def style(ax, xlabel, ylabel, title, xbase=None, ylog=True, legend_size=8):
    """Log axes (x in powers of xbase, or decades), labels, grid and legend."""
    if xbase:
        ax.set_xscale("log", base=xbase)
    else:
        ax.set_xscale("log")
    if ylog:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=legend_size)


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_summary(path, lines):
    """One FIGURE|VALUE|UNIT|NOTE line per headline figure."""
    with open(path, "w") as out:
        for line in lines:
            out.write("|".join(str(x) for x in line) + "\n")
