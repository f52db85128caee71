#!/usr/bin/python3
"""Plots MOTA against the fault rate, one panel per fault kind (dynobs faults as a picture).

usage: plot_faults.py FAULTS.json OUT.png
Reads the faults.json written by `dynobs faults`: each line is one (scenario, method), each point
the mean over the seeds with the sample std as an error bar.
"""
import json
import math
import sys

from plot_common import LABELS, finite, plt, save_png

TITLES = {
    "drop": "dropped frames",
    "pose_position": "pose position noise (σ per frame)",
    "pose_orientation": "pose orientation noise (σ per frame)",
    "pose_delay": "pose delay",
    "sector_dropout": "lost azimuth sectors (of 8)",
    "blinded": "blinded seconds (no points)",
    "frame_time_jitter": "frame stamp jitter (σ)",
    "point_time_jitter": "point time jitter (σ)",
}


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    with open(sys.argv[1]) as f:
        study = json.load(f)
    faults, cells = study.get("faults"), study.get("cells")
    if not isinstance(faults, list) or not faults or not isinstance(cells, list):
        raise SystemExit(f"{sys.argv[1]}: no 'faults' or 'cells' list")
    lines = []
    for c in cells:
        key = (c["scenario"], c["method"])
        if key not in lines:
            lines.append(key)
    many_scenarios = len({s for s, _ in lines}) > 1
    cols = min(4, len(faults))
    rows = (len(faults) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols, 3.0 * rows + 0.8), squeeze=False)
    for n, fault in enumerate(faults):
        ax = axes[n // cols][n % cols]
        name, unit = fault["fault"], fault["unit"]
        scale = 100 if unit == "fraction" else 1
        for scenario, method in lines:
            pts = [c for c in cells if c["fault"] == name and c["scenario"] == scenario and
                   c["method"] == method and finite(c["rate"])]
            pts.sort(key=lambda c: c["rate"])
            xs = [scale * c["rate"] for c in pts]
            ys = [100 * c["mota"]["mean"] if finite(c["mota"]["mean"]) else math.nan for c in pts]
            es = [100 * c["mota"]["std"] if finite(c["mota"].get("std")) else 0.0 for c in pts]
            label = LABELS.get(method, method) + (f" ({scenario})" if many_scenarios else "")
            ax.errorbar(xs, ys, yerr=es, marker="o", ms=4, capsize=2, label=label)
        ax.set_title(TITLES.get(name, name), fontsize=10)
        ax.set_xlabel("%" if unit == "fraction" else unit)
        if n % cols == 0:
            ax.set_ylabel("MOTA (%)")
        ax.grid(alpha=0.3)
    for n in range(len(faults), rows * cols):
        axes[n // cols][n % cols].axis("off")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, ncol=max(1, len(lines)), loc="upper center",
               bbox_to_anchor=(0.5, 0.965), fontsize=9, frameon=False)
    seeds = sorted({r["seed"] for r in study.get("runs", [])})
    scen = ", ".join(sorted({s for s, _ in lines}))
    fig.suptitle(f"dynobs faults: MOTA vs fault rate, {scen}, mean and sample std over seeds "
                 f"{seeds[0]}..{seeds[-1]}" if seeds else "dynobs faults", fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.92))
    save_png(fig, sys.argv[2], dpi=100)


if __name__ == "__main__":
    main()
