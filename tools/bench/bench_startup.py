#!/usr/bin/python3
"""Start-up cost of the dynobs executable: wall time, peak RSS and the shared libraries loaded.

    tools/bench/bench_startup.py build/dynobs [--reps 10] [--out F.json]

Runs `dynobs --help` and `dynobs perceive` on a one-second recording (made first with
`dynobs sim`), each --reps times, and writes the median wall time, the median peak RSS (from
wait4) and the number of shared objects in the process (counted with LD_DEBUG=files) as JSON.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time


def run_once(argv, env=None):
    t0 = time.perf_counter()
    proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"bench_startup: {' '.join(argv)} failed")
    return wall, usage.ru_maxrss / 1024.0, usage.ru_utime + usage.ru_stime


def shared_objects(argv):
    env = dict(os.environ, LD_DEBUG="files")
    err = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env,
                         check=True, text=True).stderr
    names = set()
    for line in err.splitlines():
        if "calling init:" in line:
            names.add(line.split("calling init:")[1].strip())
    return sorted(names)


def measure(name, argv, reps):
    runs = [run_once(argv) for _ in range(reps)]
    libs = shared_objects(argv)
    heavy = [n for n in libs if any(k in n for k in ("OSMesa", "LLVM", "libav", "libx264"))]
    return {
        "name": name,
        "argv": argv,
        "repetitions": reps,
        "median_wall_s": round(statistics.median(r[0] for r in runs), 4),
        "min_wall_s": round(min(r[0] for r in runs), 4),
        "median_cpu_s": round(statistics.median(r[2] for r in runs), 4),
        "median_peak_rss_mib": round(statistics.median(r[1] for r in runs), 1),
        "shared_objects": len(libs),
        "osmesa_llvm_libav_loaded": heavy,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dynobs")
    ap.add_argument("--reps", type=int, default=10)
    ap.add_argument("--out", default="")
    a = ap.parse_args()
    exe = os.path.abspath(a.dynobs)
    with tempfile.TemporaryDirectory() as tmp:
        rec = os.path.join(tmp, "rec")
        subprocess.run([exe, "sim", "table2_pedestrians", "--duration", "1", "--out", rec],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        results = [
            measure("help", [exe, "--help"], a.reps),
            measure("perceive_1s", [exe, "perceive", rec, "--out", os.path.join(tmp, "t.csv"),
                                    "--quiet"], a.reps),
        ]
    text = json.dumps({"executable": exe, "benchmarks": results}, indent=2)
    print(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text + "\n")


if __name__ == "__main__":
    main()
