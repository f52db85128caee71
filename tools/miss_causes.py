#!/usr/bin/python3
"""Sorts the misses of `dynobs run --out` directories by their likely cause.

usage: miss_causes.py RUNDIR [RUNDIR ...] [--first N] [--band M] [--entry N] [--json FILE]

Reads RUNDIR/misses.csv (the scorer's misses), gt.csv, poses.txt and meta.yaml, and puts each miss
in the first class it fits:
- first: in the run's first N frames (default 2): the motion tests have no reference yet;
- range: the object's centre lies within M m (default 1.5) of the sensor's maximum range
  (meta.yaml sensor_max_range), where it has no past return within range to be judged against;
- entry: within N frames (default 3) of the object counting again after at least N frames in
  which it did not (out of view, occluded, or too few points), or of its first frame;
- other.
Prints the count and share of each class per directory and in total; --json writes the totals
(atomically; a path that is, or lies inside, a RUNDIR is refused).
Exits 2, naming the file and line, when an input cannot be read.
"""
import argparse
import bisect
import csv
import json
import math
import os
import sys
import tempfile

CLASSES = ["first", "range", "entry", "other"]


class InputError(Exception):
    pass


def read_meta(path):
    meta = {}
    try:
        with open(path, encoding="utf-8") as f:
            for line in f:
                if ":" in line and not line.startswith((" ", "#")):
                    key, value = line.split(":", 1)
                    meta[key.strip()] = value.strip().strip('"')
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}")
    return meta


def meta_number(meta, key, path):
    if key not in meta:
        raise InputError(f"{path}: no '{key}'")
    try:
        value = float(meta[key])
    except ValueError:
        raise InputError(f"{path}: '{key}' is '{meta[key]}', expected a number")
    if not math.isfinite(value):
        raise InputError(f"{path}: '{key}' is '{meta[key]}', expected a finite number")
    return value


def read_csv(path, columns):
    """Rows of the named columns as floats, with their line numbers."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.DictReader(f)
            missing = [c for c in columns if c not in (reader.fieldnames or [])]
            if missing:
                raise InputError(f"{path}: line 1: no column {', '.join(missing)}")
            rows = []
            for row in reader:
                try:
                    values = {c: float(row[c]) for c in columns}
                except (TypeError, ValueError):
                    raise InputError(f"{path}: line {reader.line_num}: expected numbers in "
                                     f"{', '.join(columns)}")
                if not all(math.isfinite(v) for v in values.values()):
                    raise InputError(f"{path}: line {reader.line_num}: a value is not finite")
                rows.append(values)
            return rows
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}")


def read_poses(path):
    """(times, positions) of a TUM trajectory, in time order."""
    times, positions = [], []
    try:
        with open(path, encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                if not line.strip() or line.startswith("#"):
                    continue
                cells = line.split()
                try:
                    t, x, y, z = (float(c) for c in cells[:4])
                except ValueError:
                    raise InputError(f"{path}: line {number}: expected 'time x y z qx qy qz qw'")
                if len(cells) != 8:
                    raise InputError(f"{path}: line {number}: expected 8 fields, got {len(cells)}")
                if times and not t > times[-1]:
                    raise InputError(f"{path}: line {number}: time {t} does not increase")
                times.append(t)
                positions.append((x, y, z))
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}")
    if not times:
        raise InputError(f"{path}: no pose")
    return times, positions


def sensor_at(times, positions, t):
    """The pose at or just after t (the last one past the end)."""
    i = min(bisect.bisect_left(times, t - 1e-9), len(times) - 1)
    return positions[i]


def classify(run, first_frames, band, entry_frames):
    meta_path = os.path.join(run, "meta.yaml")
    meta = read_meta(meta_path)
    max_range = meta_number(meta, "sensor_max_range", meta_path)
    k = meta_number(meta, "scoring_min_visible_points", meta_path)
    gt = read_csv(os.path.join(run, "gt.csv"), ["frame", "id", "moving", "visible_points"])
    misses = read_csv(os.path.join(run, "misses.csv"),
                      ["frame", "time", "gt_id", "x", "y", "z"])
    times, positions = read_poses(os.path.join(run, "poses.txt"))
    counting = {}
    for g in gt:
        if g["moving"] != 0 and g["visible_points"] >= k:
            counting.setdefault(int(g["id"]), []).append(int(g["frame"]))
    # The frame each object last started to count: its first, or after entry_frames without.
    started = {}
    for oid, frames in counting.items():
        frames.sort()
        start, previous = frames[0], None
        for f in frames:
            if previous is not None and f - previous > entry_frames:
                start = f
            started[(oid, f)] = start
            previous = f
    first_frame = min((int(g["frame"]) for g in gt), default=0)
    counts = dict.fromkeys(CLASSES, 0)
    for m in misses:
        frame, oid = int(m["frame"]), int(m["gt_id"])
        s = sensor_at(times, positions, m["time"])
        distance = math.dist(s, (m["x"], m["y"], m["z"]))
        if frame - first_frame < first_frames:
            cls = "first"
        elif distance >= max_range - band:
            cls = "range"
        elif frame - started.get((oid, frame), frame) < entry_frames:
            cls = "entry"
        else:
            cls = "other"
        counts[cls] += 1
    num_gt = sum(len(f) for f in counting.values())
    return counts, num_gt


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+", metavar="RUNDIR")
    parser.add_argument("--first", type=int, default=2, help="first frames (default 2)")
    parser.add_argument("--band", type=float, default=1.5,
                        help="m below the maximum range (default 1.5)")
    parser.add_argument("--entry", type=int, default=3, help="frames after (re)entry (default 3)")
    parser.add_argument("--json", help="write the totals as JSON")
    args = parser.parse_args(argv)
    if args.first < 0 or args.entry < 1 or not (math.isfinite(args.band) and args.band >= 0):
        parser.error("--first must be >= 0, --entry >= 1 and --band a finite number >= 0")
    if args.json:
        # An output never overwrites an input: the JSON may not be, or lie inside, a run directory.
        out = os.path.realpath(args.json)
        for run in args.runs:
            r = os.path.realpath(run)
            if out == r or out.startswith(r.rstrip(os.sep) + os.sep):
                print(f"miss_causes: --json {args.json}: refused: it lies inside the input {run}",
                      file=sys.stderr)
                return 2
    total = dict.fromkeys(CLASSES, 0)
    total_gt = 0
    try:
        for run in args.runs:
            counts, num_gt = classify(run, args.first, args.band, args.entry)
            total_gt += num_gt
            for c in CLASSES:
                total[c] += counts[c]
            print(f"{run}: " + ", ".join(f"{c} {counts[c]}" for c in CLASSES) +
                  f" of {num_gt} ground-truth object frames")
    except InputError as e:
        print(f"miss_causes: {e}", file=sys.stderr)
        return 2
    misses = sum(total.values())
    print(f"total: {misses} misses in {total_gt} ground-truth object frames")
    for c in CLASSES:
        share = 100.0 * total[c] / total_gt if total_gt else float("nan")
        print(f"  {c:6s} {total[c]:5d}  {share:5.1f} % of the frames")
    if args.json:
        result = {"misses": misses, "num_gt": total_gt, "classes": total,
               "options": {"first": args.first, "band": args.band, "entry": args.entry}}
        fd, tmp = tempfile.mkstemp(prefix=".miss_causes.", dir=os.path.dirname(out) or ".")
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as f:
                json.dump(result, f, indent=2)
                f.write("\n")
            os.replace(tmp, out)
        except BaseException:
            os.unlink(tmp)
            raise
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
