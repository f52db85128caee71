#!/usr/bin/python3
"""tools/miss_causes.py on a hand-built run directory whose classes are known, and on bad input.

The sensor sits still at the origin, 12 m maximum range, K = 5. Object 1 walks at 11 m (range
band), object 2 at 3 m disappears for four frames and comes back (entry), object 3 is missed once
at 3 m in the middle of a long run (other), object 5 right after a two-frame absence, too short
to be an entry (other); objects 1-3 are missed in frame 0 (first).
"""
import json
import os
import subprocess
import sys
import tempfile

TOOL = os.path.join(os.path.dirname(__file__), "..", "..", "tools", "miss_causes.py")


def write(path, text):
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def run(*args):
    p = subprocess.run([sys.executable, TOOL, *args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def build(d):
    write(os.path.join(d, "meta.yaml"),
          'scenario: "synthetic"\nsensor_max_range: 12\nscoring_min_visible_points: 5\n')
    write(os.path.join(d, "poses.txt"),
          "# timestamp tx ty tz qx qy qz qw\n" +
          "".join(f"{0.1 * i:.1f} 0 0 0 0 0 0 1\n" for i in range(0, 22)))
    gt = ["frame,time,id,class,moving,visible_points,x,y,z"]
    for f in range(20):
        t = 0.1 * (f + 1)
        gt.append(f"{f},{t:.1f},1,pedestrian,1,20,11,0,0")
        # Object 2 does not count in frames 6-9 (2 points), counts again from frame 10.
        gt.append(f"{f},{t:.1f},2,pedestrian,1,{2 if 6 <= f <= 9 else 20},3,0,0")
        gt.append(f"{f},{t:.1f},3,pedestrian,1,20,0,3,0")
        gt.append(f"{f},{t:.1f},4,cuboid,0,20,0,-3,0")  # static: never counts
        # Object 5 misses only frames 8-9: too short an absence to count as a new entry.
        gt.append(f"{f},{t:.1f},5,pedestrian,1,{2 if 8 <= f <= 9 else 20},-3,0,0")
    write(os.path.join(d, "gt.csv"), "\n".join(gt) + "\n")
    misses = ["frame,time,gt_id,visible_points,x,y,z,gap,nearest"]
    for oid, x, y in ((1, 11, 0), (2, 3, 0), (3, 0, 3)):
        misses.append(f"0,0.1,{oid},20,{x},{y},0,-1,nan")                  # first x3
    misses.append("1,0.2,3,20,0,3,0,1,nan")                                # first
    misses.append("5,0.6,1,20,11,0,0,1,nan")                               # range
    misses.append("10,1.1,2,20,3,0,0,5,nan")                               # entry
    misses.append("12,1.3,2,20,3,0,0,1,nan")                               # entry (10 + 2)
    misses.append("13,1.4,2,20,3,0,0,1,nan")                               # other (10 + 3)
    misses.append("15,1.6,3,20,0,3,0,1,nan")                               # other
    misses.append("10,1.1,5,20,-3,0,0,3,nan")                              # other (short gap)
    write(os.path.join(d, "misses.csv"), "\n".join(misses) + "\n")


def main():
    failures = []

    def check(cond, what):
        if not cond:
            failures.append(what)

    with tempfile.TemporaryDirectory() as d, tempfile.TemporaryDirectory() as o:
        build(d)
        out_json = os.path.join(o, "causes.json")
        code, out, err = run(d, "--json", out_json)
        check(code == 0, f"exit {code}: {err}")
        with open(out_json, encoding="utf-8") as f:
            result = json.load(f)
        check(result["classes"] == {"first": 4, "range": 1, "entry": 2, "other": 3},
              f"classes {result['classes']}")
        check(result["misses"] == 10, f"misses {result['misses']}")
        check(result["num_gt"] == 74, f"num_gt {result['num_gt']}")  # 20 + 16 + 20 + 18
        check("total: 10 misses in 74" in out, out)
        # A wider band takes object 2's and 3's misses at 3 m into the range class too.
        code, out, err = run(d, "--band", "9.5", "--json", out_json)
        with open(out_json, encoding="utf-8") as f:
            wide = json.load(f)["classes"]
        check(wide == {"first": 4, "range": 6, "entry": 0, "other": 0}, f"wide band {wide}")

        # An output inside an input is refused, and nothing is written.
        code, out, err = run(d, "--json", os.path.join(d, "gt.csv"))
        check(code == 2 and "refused: it lies inside the input" in err, f"json in input: {err}")
        with open(os.path.join(d, "gt.csv"), encoding="utf-8") as f:
            check(f.readline().startswith("frame,time,id"), "gt.csv was overwritten")
        code, out, err = run(d, "--json", d)
        check(code == 2 and "refused" in err, f"json is input: {err}")

        # Bad input: named file and line, exit 2, no traceback.
        write(os.path.join(d, "misses.csv"), "frame,time,gt_id,x,y,z\n3,0.4,1,11,0,zero\n")
        code, out, err = run(d)
        check(code == 2 and "misses.csv: line 2: expected numbers" in err and
              "Traceback" not in err, f"bad number: {code} {err}")
        write(os.path.join(d, "misses.csv"), "frame,time,id,x,y,z\n")
        code, out, err = run(d)
        check(code == 2 and "misses.csv: line 1: no column gt_id" in err, f"bad header: {err}")
        build(d)
        write(os.path.join(d, "meta.yaml"), "scoring_min_visible_points: 5\n")
        code, out, err = run(d)
        check(code == 2 and "meta.yaml: no 'sensor_max_range'" in err, f"no range: {err}")
        build(d)
        write(os.path.join(d, "poses.txt"), "0 0 0 0 0 0 0 1\n0 1 0 0 0 0 0 1\n")
        code, out, err = run(d)
        check(code == 2 and "poses.txt: line 2: time 0.0 does not increase" in err,
              f"poses: {err}")
        code, out, err = run(os.path.join(d, "nowhere"))
        check(code == 2 and "nowhere/meta.yaml" in err, f"missing dir: {err}")

    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
