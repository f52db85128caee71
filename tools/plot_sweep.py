#!/usr/bin/python3
"""Plots MOTA against a swept value, with the 95 % interval over seeds as error bars.

usage: plot_sweep.py SUMMARY.csv OUT.png X
Reads the summary.csv of `dynobs sweep` (the swept keys but the seed, `seeds`, then
M_mean, M_std, M_ci95_low, M_ci95_high, M_n per metric) and draws mota_mean against column X,
one line per combination of the other swept keys (e.g. per method).
"""
import csv
import math
import sys

from plot_common import plt, save_png


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan  # "null": undefined (no ground truth, or one seed for an interval)


def main():
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    src, out, x_key = sys.argv[1:]
    with open(src, newline="") as f:
        reader = csv.DictReader(f)
        header = reader.fieldnames or []
        rows = list(reader)
    if "seeds" not in header or x_key not in header:
        raise SystemExit(f"{src}: expected a sweep summary with columns seeds and {x_key}")
    keys = header[: header.index("seeds")]
    others = [k for k in keys if k != x_key]
    xs = [r[x_key] for r in rows]
    numeric = all(not math.isnan(number(x)) for x in xs)
    categories = list(dict.fromkeys(xs))
    series = {}
    for r in rows:
        label = ", ".join(f"{k}={r[k]}" for k in others) or "MOTA"
        series.setdefault(label, []).append(r)
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for label, rs in series.items():
        pos = [number(r[x_key]) if numeric else categories.index(r[x_key]) for r in rs]
        order = sorted(range(len(rs)), key=lambda i: pos[i])
        px = [pos[i] for i in order]
        mean = [100 * number(rs[i]["mota_mean"]) for i in order]
        low = [100 * number(rs[i]["mota_ci95_low"]) for i in order]
        high = [100 * number(rs[i]["mota_ci95_high"]) for i in order]
        err = [[0 if math.isnan(lo) else m - lo for m, lo in zip(mean, low)],
               [0 if math.isnan(hi) else hi - m for m, hi in zip(mean, high)]]
        ax.errorbar(px, mean, yerr=err, marker="o", capsize=4, lw=1.5, label=label)
    if not numeric:
        ax.set_xticks(range(len(categories)))
        ax.set_xticklabels(categories)
    seeds = sorted({r["seeds"] for r in rows})
    ax.set_title(f"MOTA against {x_key} (mean and 95 % interval over {'/'.join(seeds)} seeds)")
    ax.set_xlabel(x_key)
    ax.set_ylabel("MOTA (%)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_png(fig, out, dpi=110)


if __name__ == "__main__":
    main()
