#!/usr/bin/python3
"""Plots estimated against true obstacle speed over time (the paper's Figure 6).

usage: plot_speed.py DIR OUT.png
Reads DIR/table3_speed_<scenario>_<method>.csv (frame,time,gt_id,track_id,true_speed,est_speed,...),
written by `dynobs table3`, and draws one panel per scenario.
"""
import csv
import glob
import math
import os
import sys

from plot_common import plt, save_png

LABELS = {
    "paper": "paper's method (OBB rigid-body KF + centre correction)",
    "baseline-centroid-kf": "baseline (b): centroid CV Kalman (ref [28] style)",
    "baseline-nn": "baseline (a): nearest-point motion",
    "dynobs": "dynobs method (beyond the paper)",
}


def read(path):
    t, true_v, est_v = [], [], []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            try:
                t.append(float(row["time"]))
                true_v.append(float(row["true_speed"]))
                e = row["est_speed"]
                est_v.append(float(e) if e not in ("", "nan", "null") else math.nan)
            except (KeyError, ValueError) as err:
                raise SystemExit(f"{path}: bad row {row}: {err}")
    return t, true_v, est_v


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    src, out = sys.argv[1], sys.argv[2]
    files = sorted(glob.glob(os.path.join(src, "table3_speed_*.csv")))
    if not files:
        raise SystemExit(f"{src}: no table3_speed_*.csv files")
    by_scenario = {}
    for path in files:
        stem = os.path.basename(path)[len("table3_speed_"):-len(".csv")]
        for method in sorted(LABELS, key=len, reverse=True):
            if stem.endswith("_" + method):
                by_scenario.setdefault(stem[: -len(method) - 1], []).append((method, path))
                break
    fig, axes = plt.subplots(len(by_scenario), 1, figsize=(9, 3.6 * len(by_scenario)), squeeze=False)
    for ax, (scenario, runs) in zip(axes[:, 0], sorted(by_scenario.items())):
        drawn_truth = False
        for method, path in runs:
            t, true_v, est_v = read(path)
            if not drawn_truth and t:
                ax.plot(t, true_v, "k-", lw=2, label="ground truth")
                drawn_truth = True
            ax.plot(t, est_v, ".-", ms=3, lw=1, label=LABELS.get(method, method))
        ax.set_title(f"{scenario}: estimated vs true speed (seed of the first run)")
        ax.set_xlabel("time (s)")
        ax.set_ylabel("speed (m/s)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    save_png(fig, out, dpi=110)
    print(f"plot: {out}")


if __name__ == "__main__":
    main()
