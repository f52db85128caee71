#!/usr/bin/python3
"""Plots MOTA per scenario and method, mean and sample std over the seeds (Table 2 as a picture).

usage: plot_mota.py TABLE2.json OUT.png
Reads the table2.json written by `dynobs table2`; scenarios without ground-truth objects (static
scenes, MOTA n/a) are drawn as the number of dynamic track reports per run instead. When the table
holds the dynobs method and others, a last panel draws dynobs's margin over each of them seed by
seed (mean and sample std of the per-seed MOTA difference, `dynobs_margins`).
"""
import json
import math
import os
import sys

from plot_common import LABELS, finite, plt, save_png


MARGIN_TOP = 40.0  # MOTA points: baseline (a)'s margins (100-300) are drawn to here and labelled


def draw_margins(ax, margins, methods):
    group = []
    for m in margins:
        if m["scenario"] not in group:
            group.append(m["scenario"])
    others = [m for m in methods if m != "dynobs"]
    width = 0.8 / max(len(methods), 1)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for m in margins:
        if m["method"] not in others:
            continue
        k = methods.index(m["method"])
        x = group.index(m["scenario"]) + (k - (len(methods) - 1) / 2) * width
        mean, sd = 100 * m["mota_difference_mean"], 100 * m["mota_difference_std"]
        colour = colours[k % len(colours)]
        if mean > MARGIN_TOP:
            ax.bar(x, MARGIN_TOP, width, color=colour, alpha=0.5)
            ax.text(x, MARGIN_TOP, f"{mean:.0f}", ha="center", va="bottom", fontsize=6)
        else:
            ax.bar(x, mean, width, yerr=sd, capsize=2, color=colour)
        ax.text(x, -4.5, f"{m['seeds_won']}/{m['seeds']}", ha="center", va="top", fontsize=6)
    ax.axhline(0, color="black", linewidth=0.8)
    ax.set_xticks(range(len(group)))
    ax.set_xticklabels(group, rotation=30, ha="right")
    ax.set_ylim(-8, MARGIN_TOP + 5)
    ax.set_ylabel("dynobs − method, same seed (MOTA points)")
    ax.set_title("margin seed by seed (seeds won below)", fontsize=9)
    ax.grid(axis="y", alpha=0.3)


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    with open(sys.argv[1]) as f:
        table = json.load(f)
    cells = table.get("cells")
    if not isinstance(cells, list) or not cells:
        raise SystemExit(f"{sys.argv[1]}: no 'cells' list")
    scenarios, methods = [], []
    for c in cells:
        if c["scenario"] not in scenarios:
            scenarios.append(c["scenario"])
        if c["method"] not in methods:
            methods.append(c["method"])
    by = {(c["scenario"], c["method"]): c for c in cells}
    scored = [s for s in scenarios if any(finite(by.get((s, m), {}).get("mota", {}).get("mean"))
                                          for m in methods)]
    static = [s for s in scenarios if s not in scored]
    margins = [m for m in table.get("dynobs_margins", []) if m.get("seeds", 0) > 1]
    panels = [p for p in (scored, static) if p]
    fig = plt.figure(figsize=(4 + 1.6 * len(scenarios), 8.5 if margins else 4.5))
    grid = fig.add_gridspec(2 if margins else 1, len(panels),
                            width_ratios=[max(len(p), 1) for p in panels])
    axes = [[fig.add_subplot(grid[0, i]) for i in range(len(panels))]]
    width = 0.8 / max(len(methods), 1)
    if margins:
        draw_margins(fig.add_subplot(grid[1, :]), margins, methods)
    for ax, group in zip(axes[0], panels):
        is_static = group is static
        for k, m in enumerate(methods):
            xs, ys, es = [], [], []
            for i, s in enumerate(group):
                c = by.get((s, m))
                if c is None:
                    continue
                if is_static:
                    v = [r["dynamic_track_frames"] for r in c["runs"]]
                    mean = sum(v) / len(v) if v else math.nan
                    sd = (math.sqrt(sum((x - mean) ** 2 for x in v) / (len(v) - 1))
                          if len(v) > 1 else 0.0)
                else:
                    mean = 100 * c["mota"]["mean"] if finite(c["mota"]["mean"]) else math.nan
                    sd = 100 * c["mota"]["std"] if finite(c["mota"].get("std")) else 0.0
                xs.append(i + (k - (len(methods) - 1) / 2) * width)
                ys.append(mean)
                es.append(sd)
            ax.bar(xs, ys, width, yerr=es, capsize=2, label=LABELS.get(m, m))
        ax.set_xticks(range(len(group)))
        ax.set_xticklabels(group, rotation=30, ha="right")
        if is_static:
            ax.set_ylabel("dynamic track reports per run (all false)")
            ax.set_yscale("symlog", linthresh=10)
            ax.set_ylim(bottom=0)
        else:
            ax.set_ylabel("MOTA (%; bars below 0 are cut)")
            ax.set_ylim(0, 100)
        ax.grid(axis="y", alpha=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, ncol=len(methods), loc="upper center",
               bbox_to_anchor=(0.5, 0.965 if margins else 0.93),
               fontsize=9, frameon=False)
    seeds = sorted({r["seed"] for c in cells for r in c["runs"]})
    fig.suptitle(f"dynobs table2: mean and sample std over seeds {seeds[0]}..{seeds[-1]}"
                 if seeds else "dynobs table2")
    fig.tight_layout(rect=(0, 0, 1, 0.93 if margins else 0.86))
    save_png(fig, sys.argv[2], dpi=110)


if __name__ == "__main__":
    main()
