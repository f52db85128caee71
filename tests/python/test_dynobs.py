"""The dynobs Python module as a user scripts it (run by ctest: PYTHONPATH has the module,
DYNOBS_BIN the executable). A short simulated recording, then: read it, run the pipeline on its
arrays, perceive and score it, and compare with what the executable writes."""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

import dynobs

BIN = os.environ["DYNOBS_BIN"]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAILED:", what)


def main():
    tmp = tempfile.mkdtemp(prefix="dynobs_python_test_")
    try:
        rec_dir = os.path.join(tmp, "rec")
        subprocess.run([BIN, "sim", "table2_pedestrians", "--duration", "1.5", "--quiet",
                        "--out", rec_dir], check=True)

        rec = dynobs.read_recording(rec_dir)
        check(len(rec) == 15, f"15 frames, got {len(rec)}")
        check(rec.poses.shape[1] == 8 and rec.poses.shape[0] > 100, f"poses {rec.poses.shape}")
        f = rec.frame(3)
        check(f["points"].shape == (len(f["time"]), 3), "points (N, 3) and N times")
        check(f["points"].dtype == np.float32 and f["time"].max() < 0.11, "times within the frame")
        check(rec.meta["sensor_frame"] == "lidar", f"meta {rec.meta.get('sensor_frame')}")
        check(rec.has_gt and len(rec.gt()["id"]) > 0, "ground truth rows")
        try:
            rec.frame(99)
            check(False, "frame 99 of 15 raised no IndexError")
        except IndexError:
            pass
        try:
            dynobs.read_recording(os.path.join(tmp, "nothing"))
            check(False, "a missing recording raised nothing")
        except RuntimeError as e:
            check("nothing" in str(e), f"the error names the directory: {e}")

        # perceive, as the executable does it.
        mine = os.path.join(tmp, "py_tracks.csv")
        done = dynobs.perceive(rec_dir, mine)
        check(done["frames"] == 15 and done["skipped"] == 0, f"perceive {done}")
        cli = os.path.join(tmp, "cli_tracks.csv")
        subprocess.run([BIN, "perceive", rec_dir, "--quiet", "--out", cli], check=True)
        check(open(mine).read() == open(cli).read(), "perceive() writes the CLI's tracks.csv")

        # The pipeline on arrays gives the same tracks, frame by frame.
        rows = {}
        with open(cli) as fh:
            for r in csv.DictReader(fh):
                rows.setdefault(int(r["frame"]), []).append(r)
        pipe = dynobs.Pipeline({})
        for i in range(len(rec)):
            fr = rec.frame(i)
            out = pipe.process(fr["points"], fr["time"], rec.poses, stamp=fr["stamp"])
            expected = rows.get(fr["index"], [])
            check(out["tracks"].shape == (len(expected), 15),
                  f"frame {i}: {out['tracks'].shape[0]} tracks, tracks.csv has {len(expected)}")
            for t, r in zip(out["tracks"], expected):
                check(int(t[0]) == int(r["id"]) and abs(t[2] - float(r["x"])) < 1e-4,
                      f"frame {i}: track {int(t[0])} at x {t[2]} vs {r['id']} at {r['x']}")
            check(out["labels"].shape[0] == out["cloud"].shape[0], "one label per cloud point")
        check(set(np.unique(out["labels"])) <= {0, 1, 2, 3, 4}, "point labels 0..4")
        try:
            pipe.process(np.zeros((4, 2)), np.zeros(4), rec.poses)
            check(False, "(4, 2) points raised nothing")
        except ValueError:
            pass
        try:
            dynobs.Pipeline({"dbscan.eps": -1})
            check(False, "a negative dbscan.eps raised nothing")
        except ValueError as e:
            check("dbscan.eps" in str(e), f"the error names the parameter: {e}")

        # score, as dynobs score scores it by default (K and T of the recording's meta.yaml).
        m = dynobs.score(os.path.join(rec_dir, "gt.csv"), cli)
        js = os.path.join(tmp, "m.json")
        subprocess.run([BIN, "score", "--gt", os.path.join(rec_dir, "gt.csv"), "--tracks", cli,
                        "--quiet", "--json", js], check=True)
        with open(js) as fh:
            ref = json.load(fh)
        check(abs(m["mota"] - ref["mota"]) < 1e-6, f"score() MOTA {m['mota']} vs {ref['mota']}")
        check(m["num_gt"] == ref["num_gt"] > 0, "num_gt as dynobs score")
        strict = dynobs.score(os.path.join(rec_dir, "gt.csv"), cli, motchallenge=True)
        check(strict["num_fp"] >= m["num_fp"], "motchallenge counts at least as many FPs")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"{0 if failures else 1} passed, {1 if failures else 0} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
