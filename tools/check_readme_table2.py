#!/usr/bin/python3
"""Checks the README's Table 2 figures against a table2.json.

usage: check_readme_table2.py README.md TABLE2.json
Two tables of the README are checked, at the rounding the README writes:
- "MOTA (%) on every scenario": each row (scenario | paper | baseline (a) | baseline (b) | dynobs |
  dynobs point IoU) gives the JSON's mean ± sample std of MOTA per method (0.1) and the mean
  dynamic-point IoU of dynobs (0.1);
- "Table 2 — `table2_pedestrians`": each "dynobs, ..." / "dynobs method" row gives miss,
  false-positive and mismatch rate, MOTA and dynamic-point IoU (0.1, in %) and the detection
  latency (0.01 s), each mean ± std.
Prints each mismatch (README line, what it says, what the table gives) and exits 1 if there is
one, 2 if a file or a README table cannot be read.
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


PEDESTRIANS_HEADING = "**Table 2 — `table2_pedestrians`**"
PEDESTRIAN_ROWS = [("dynobs, paper's method", "paper"),
                   ("dynobs, baseline (a)", "baseline-nn"),
                   ("dynobs, baseline (b)", "baseline-centroid-kf"),
                   ("**dynobs method**", "dynobs")]
# (JSON key, scale, digits) per column after the method's name
PEDESTRIAN_COLUMNS = [("miss_rate", 100, 1), ("fp_rate", 100, 1), ("mismatch_rate", 100, 1),
                      ("mota", 100, 1), ("dynamic_iou", 100, 1), ("latency", 1, 2)]


def table_after(lines, heading, path):
    """(line number, cells) of each body row of the first table after the heading line."""
    try:
        start = next(i for i, line in enumerate(lines) if line.startswith(heading))
    except StopIteration:
        raise SystemExit(f"{path}: no line starting with {heading!r}") from None
    rows, seen = [], False
    for i in range(start + 1, len(lines)):
        if not lines[i].startswith("|"):
            if seen:
                break
            continue
        seen = True
        cells = [c.strip() for c in lines[i].strip().strip("|").split("|")]
        if set(cells[0]) <= set("-"):
            continue
        rows.append((i + 1, cells))
    return rows[1:]  # without the header row


def readme_rows(path, lines):
    """(line number, scenario, [(mean, std) per method], iou) for each row of the table."""
    rows = []
    for line, cells in table_after(lines, HEADING, path):
        if len(cells) != 6:
            raise SystemExit(f"{path}:{line}: expected 6 cells, got {len(cells)}")
        values = []
        for c in cells[1:5]:
            m = CELL.match(c)
            if not m:
                raise SystemExit(f"{path}:{line}: expected 'mean ± std', got {c!r}")
            values.append((number(m["mean"]), number(m["std"])))
        m = IOU.match(cells[5])
        if not m:
            raise SystemExit(f"{path}:{line}: expected 'NN.N %' for the IoU, got {cells[5]!r}")
        rows.append((line, cells[0], values, number(m["mean"])))
    if not rows:
        raise SystemExit(f"{path}: the table after {HEADING!r} has no rows")
    return rows


def pedestrian_mismatches(path, lines, cells):
    out, found = [], 0
    for line, row in table_after(lines, PEDESTRIANS_HEADING, path):
        method = next((m for label, m in PEDESTRIAN_ROWS if row[0].startswith(label)), None)
        if method is None:
            continue
        found += 1
        if len(row) != 1 + len(PEDESTRIAN_COLUMNS):
            raise SystemExit(f"{path}:{line}: expected {1 + len(PEDESTRIAN_COLUMNS)} cells")
        c = cells.get(("table2_pedestrians", method))
        if c is None:
            out.append(f"{path}:{line}: table2_pedestrians / {method}: not in the table")
            continue
        for text, (key, scale, digits) in zip(row[1:], PEDESTRIAN_COLUMNS):
            m = CELL.match(text)
            if not m:
                raise SystemExit(f"{path}:{line}: expected 'mean ± std', got {text!r}")
            said = (number(m["mean"]), number(m["std"]))
            want = (round(scale * c[key]["mean"], digits), round(scale * c[key]["std"], digits))
            if said != want:
                out.append(f"{path}:{line}: table2_pedestrians / {method} / {key}: README "
                           f"{said[0]} ± {said[1]}, table {want[0]} ± {want[1]}")
    if found == 0:
        raise SystemExit(f"{path}: the table after {PEDESTRIANS_HEADING!r} has no dynobs rows")
    return out


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    readme, table_path = sys.argv[1], sys.argv[2]
    try:
        with open(table_path, encoding="utf-8") as f:
            cells = {(c["scenario"], c["method"]): c for c in json.load(f)["cells"]}
        with open(readme, encoding="utf-8") as f:
            lines = f.read().split("\n")
        rows = readme_rows(readme, lines)
        pedestrians = pedestrian_mismatches(readme, lines, cells)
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
    for message in pedestrians:
        print(message)
        bad += 1
    if bad:
        print(f"check_readme_table2: {bad} figure(s) of the README differ from {table_path}")
        return 1
    print(f"check_readme_table2: the README's {len(rows)} scenario rows and its pedestrian rows "
          f"match {table_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
