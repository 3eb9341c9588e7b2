"""Chart of the soak (bench/suite_soak.sh): resident memory and open descriptors of the
simulation ranks (largest) and of each compositor rank against the frame number."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    src, out = sys.argv[1], sys.argv[2]
    with open(src) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"soak.py: no samples in {src}")
    frame = [int(r["frame"]) for r in rows]
    comps = sorted({k.split("_")[0] for k in rows[0] if k.startswith("comp")})
    fig, (mem, fds) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    mem.plot(frame, [int(r["sim_rss_max_kib"]) / 1024 for r in rows], label="simulation (largest of 8 ranks)")
    for c in comps:
        mem.plot(frame, [int(r[f"{c}_rss_kib"]) / 1024 for r in rows], label=f"compositor rank {c[4:]}")
    mem.set_ylabel("resident memory (MiB)")
    mem.set_ylim(bottom=0)
    mem.legend()
    mem.grid(alpha=0.3)
    fds.plot(frame, [int(r["sim_fds_max"]) for r in rows], label="simulation (largest of 8 ranks)")
    for c in comps:
        fds.plot(frame, [int(r[f"{c}_fds"]) for r in rows], label=f"compositor rank {c[4:]}")
    fds.set_ylabel("open file descriptors")
    fds.set_xlabel("frame")
    fds.set_ylim(bottom=0)
    fds.legend()
    fds.grid(alpha=0.3)
    fig.suptitle(f"Soak: {frame[-1] + 1} frames, 8 simulation ranks into 2 compositor ranks (samples every "
                 f"{frame[2] - frame[1] if len(frame) > 2 else 1} frames)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
