"""Prints bench/results/summary.csv as a table and writes it into docs/PERFORMANCE.md
between the <!-- summary:begin --> and <!-- summary:end --> markers, with the machine and,
suite by suite (bench/results/summary_runs.csv, which bench/run.sh keeps), the date and the
commit its figures came from."""
import argparse
import csv
import os
import platform
import re
import sys


def machine():
    cpu = platform.processor() or "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, {platform.system()} {platform.release()}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("summary")
    ap.add_argument("doc")
    ap.add_argument("--runs", default="")
    a = ap.parse_args()
    runs = []
    if a.runs and os.path.exists(a.runs):
        with open(a.runs, newline="") as f:
            runs = list(csv.DictReader(f))
    with open(a.summary, newline="") as f:
        rows = list(csv.DictReader(f))
    head = ["suite", "figure", "value", "unit", "note"]
    widths = [max(len(h), *(len(r[h]) for r in rows)) if rows else len(h) for h in head]
    print("  ".join(h.ljust(w) for h, w in zip(head, widths)))
    for r in rows:
        print("  ".join(r[h].ljust(w) for h, w in zip(head, widths)))
    suites = sorted({r["suite"] for r in rows})
    when = {r["suite"]: r for r in runs}
    parts = []
    for s in suites:
        r = when.get(s)
        parts.append(f"{s} {r['date']}, commit `{r['commit']}` ({r['how']})" if r else f"{s} (date not recorded)")
    md = [f"Measured on {machine()}; " + "; ".join(parts) + ".", "",
          "| suite | figure | value | unit | note |", "|---|---|---:|---|---|"]
    md += [f"| {r['suite']} | {r['figure']} | {r['value']} | {r['unit']} | {r['note']} |" for r in rows]
    try:
        with open(a.doc) as f:
            doc = f.read()
    except OSError:
        print(f"bench: {a.doc} not found; summary not written there", file=sys.stderr)
        return 0
    pat = re.compile(r"(<!-- summary:begin -->\n).*?(<!-- summary:end -->)", re.S)
    if not pat.search(doc):
        print(f"bench: no summary markers in {a.doc}; summary not written there", file=sys.stderr)
        return 0
    doc = pat.sub(lambda m: m.group(1) + "\n".join(md) + "\n" + m.group(2), doc)
    tmp = a.doc + ".tmp"
    with open(tmp, "w") as f:
        f.write(doc)
    os.replace(tmp, a.doc)
    return 0


if __name__ == "__main__":
    sys.exit(main())
