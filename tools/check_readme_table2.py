#!/usr/bin/python3
"""Checks the README's "MOTA (%) on every scenario" table against a table2.json.

usage: check_readme_table2.py README.md TABLE2.json
Every row of the README table (scenario | paper | baseline (a) | baseline (b) | dynobs | dynobs
point IoU) must give the JSON's mean ± sample std of MOTA for each method and the mean dynamic-point
IoU of dynobs, rounded to 0.1 as the README writes them. Prints each mismatch (README line, what
it says, what the table gives) and exits 1 if there is one, 2 if a file or the README table cannot
be read.
"""
import json
import re
import sys

HEADING = "**MOTA (%) on every scenario**"
METHODS = ["paper", "baseline-nn", "baseline-centroid-kf", "dynobs"]
CELL = re.compile(r"^\**(?P<mean>[−-]?\d+(?:\.\d+)?) ± (?P<std>\d+(?:\.\d+)?)\**$")
IOU = re.compile(r"^(?P<mean>\d+(?:\.\d+)?) %$")


def number(text):
    return float(text.replace("−", "-"))


def readme_rows(path):
    """(line number, scenario, [(mean, std) per method], iou) for each row of the table."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    try:
        start = next(i for i, line in enumerate(lines) if line.startswith(HEADING))
    except StopIteration:
        raise SystemExit(f"{path}: no line starting with {HEADING!r}") from None
    rows, seen_table = [], False
    for i in range(start + 1, len(lines)):
        line = lines[i]
        if not line.startswith("|"):
            if seen_table:
                break
            continue
        seen_table = True
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells[0] in ("scenario", "") or set(cells[0]) <= set("-"):
            continue
        if len(cells) != 6:
            raise SystemExit(f"{path}:{i + 1}: expected 6 cells, got {len(cells)}: {line}")
        values = []
        for c in cells[1:5]:
            m = CELL.match(c)
            if not m:
                raise SystemExit(f"{path}:{i + 1}: expected 'mean ± std', got {c!r}")
            values.append((number(m["mean"]), number(m["std"])))
        m = IOU.match(cells[5])
        if not m:
            raise SystemExit(f"{path}:{i + 1}: expected 'NN.N %' for the IoU, got {cells[5]!r}")
        rows.append((i + 1, cells[0], values, number(m["mean"])))
    if not rows:
        raise SystemExit(f"{path}: the table after {HEADING!r} has no rows")
    return rows


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    readme, table_path = sys.argv[1], sys.argv[2]
    try:
        with open(table_path, encoding="utf-8") as f:
            cells = {(c["scenario"], c["method"]): c for c in json.load(f)["cells"]}
        rows = readme_rows(readme)
    except (OSError, ValueError, KeyError) as e:
        print(f"check_readme_table2: {e}", file=sys.stderr)
        return 2
    except SystemExit as e:
        print(e, file=sys.stderr)
        return 2
    bad = 0
    for line, scenario, values, iou in rows:
        for method, (mean, std) in zip(METHODS, values):
            c = cells.get((scenario, method))
            if c is None:
                print(f"{readme}:{line}: {scenario} / {method}: not in {table_path}")
                bad += 1
                continue
            want = (round(100 * c["mota"]["mean"], 1), round(100 * c["mota"]["std"], 1))
            if (mean, std) != want:
                print(f"{readme}:{line}: {scenario} / {method}: README {mean} ± {std}, "
                      f"table {want[0]} ± {want[1]}")
                bad += 1
        c = cells.get((scenario, "dynobs"))
        if c is not None and iou != round(100 * c["dynamic_iou"]["mean"], 1):
            print(f"{readme}:{line}: {scenario} / dynobs point IoU: README {iou} %, "
                  f"table {round(100 * c['dynamic_iou']['mean'], 1)} %")
            bad += 1
    if bad:
        print(f"check_readme_table2: {bad} figure(s) of the README differ from {table_path}")
        return 1
    print(f"check_readme_table2: the README's {len(rows)} rows match {table_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
