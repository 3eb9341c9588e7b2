"""Judges every peer image against the reference renderer's and gathers the timings.

    compare.py IMAGES.csv TIMES.csv DIR...

Each DIR was prepared by bench-peers and rendered by the peers; its times_<tool>.csv files
hold rows tool,setting,samples_per_ray,ms. TIMES.csv gets all of them with the field's name
in front. IMAGES.csv gets one row per image DIR/<tool>_<setting>.npy (vtkraw_<setting>.npy
next to each vtk one; timing-only rows such as vtk-newdata have no image):
  field,tool,setting,samples_per_ray,ms,rmse_lsb,max_lsb,over2_pct,interior_max_lsb,interior_mean_lsb
RMSE and max over all pixels and channels in 8-bit steps against DIR/reference.npy, the share
of pixels off by more than 2 steps, and the largest and mean signed error over the pixels at
least 2 pixels inside the box's silhouette: against the reference, or for the constant field
against its closed-form colour (scene.json's constant_pixel)."""
import csv
import glob
import json
import os
import sys

import numpy as np

IMAGE_FIELDS = ["field", "tool", "setting", "samples_per_ray", "ms", "rmse_lsb", "max_lsb", "over2_pct",
                "interior_max_lsb", "interior_mean_lsb"]


def silhouette_interior(scene, margin=2):
    """Pixels whose centre lies at least `margin` pixels inside the box as the camera sees it
    (the axis-aligned view down -z sees the box's x, y extent)."""
    w, h, H = scene["width"], scene["height"], scene["ortho_height"]
    W = H * w / h
    px = -W / 2 + (np.arange(w) + 0.5) * W / w
    py = H / 2 - (np.arange(h) + 0.5) * H / h
    m = margin * H / h
    inx = (px >= scene["lo"][0] + m) & (px <= scene["hi"][0] - m)
    iny = (py >= scene["lo"][1] + m) & (py <= scene["hi"][1] - m)
    return iny[:, None] & inx[None, :]


def judge(img, ref, interior, truth):
    d = img.astype(np.int64) - ref.astype(np.int64)
    worst = np.abs(d).max(axis=2)
    inner = d[interior] if truth is None else img[interior].astype(np.float64) - truth
    return {
        "rmse_lsb": float(np.sqrt(np.mean(d.astype(np.float64) ** 2))),
        "max_lsb": int(worst.max()),
        "over2_pct": float(100.0 * np.mean(worst > 2)),
        "interior_max_lsb": float(np.abs(inner).max()),
        "interior_mean_lsb": float(inner.mean()),
    }


def read_times(dirname):
    rows = []
    for path in sorted(glob.glob(os.path.join(dirname, "times_*.csv"))):
        with open(path, newline="") as f:
            rows += list(csv.DictReader(f))
    return rows


def main():
    if len(sys.argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    images_csv, times_csv, dirs = sys.argv[1], sys.argv[2], sys.argv[3:]
    images, times = [], []
    for d in dirs:
        with open(os.path.join(d, "scene.json")) as f:
            scene = json.load(f)
        ref = np.load(os.path.join(d, "reference.npy"))
        interior = silhouette_interior(scene)
        truth = np.asarray(scene["constant_pixel"]) * 255.0 if "constant_pixel" in scene else None
        for r in read_times(d):
            times.append({"field": scene["field"], **r})
            if "-" in r["tool"] or r["tool"] == "reference":
                continue
            for tool in [r["tool"]] + (["vtkraw"] if r["tool"] == "vtk" else []):
                path = os.path.join(d, f"{tool}_{r['setting']}.npy")
                if not os.path.exists(path):
                    print(f"compare: {path} is missing", file=sys.stderr)
                    return 1
                img = np.load(path)
                if img.shape != ref.shape:
                    print(f"compare: {path} is {img.shape}, the reference {ref.shape}", file=sys.stderr)
                    return 1
                row = {"field": scene["field"], "tool": tool, "setting": r["setting"],
                       "samples_per_ray": r["samples_per_ray"], "ms": r["ms"]}
                row.update(judge(img, ref, interior, truth))
                images.append(row)
    with open(times_csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["field", "tool", "setting", "samples_per_ray", "ms"])
        w.writeheader()
        w.writerows(times)
    with open(images_csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=IMAGE_FIELDS)
        w.writeheader()
        for row in images:
            w.writerow({k: (f"{v:.4f}" if isinstance(v, float) else v) for k, v in row.items()})
    for row in images:
        print(f"  {row['field']:9s} {row['tool']:11s} {row['setting']:>5s} {float(row['ms']):9.1f} ms  rmse "
              f"{row['rmse_lsb']:.3f}  max {row['max_lsb']:3d}  >2: {row['over2_pct']:5.2f}%  interior max "
              f"{row['interior_max_lsb']:.2f} mean {row['interior_mean_lsb']:+.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
