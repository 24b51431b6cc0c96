#!/usr/bin/env python3
"""Benchmark of tactus.sweep on a LocalCluster (docs/sweeps.md, "Benchmark"):

1. scheduling overhead per job: a sweep of N trivial jobs (`simulate --scene grasp --seconds 0`) on
   one worker, (time from the first submit to the last result) / N minus the command's own time run
   directly (mean of the same N runs, each a fresh process);
2. speed-up: the same sweep of 8 equal jobs (`grasps --count C`, seeds 1..8) on 1 and on 2 workers.

Prints the load average before each part: other processes on the cores skew both figures.
Usage: PYTHONPATH=build/release/python .venv/bin/python bench/sweep_bench.py [--trivial N] [--count C]
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import tactus.sweep
from tactus.sweep.headless import find_headless


def load() -> str:
    return " ".join(f"{v:.2f}" for v in os.getloadavg())


def direct_seconds(headless: str, argv: list[str], repeats: int) -> float:
    t0 = time.monotonic()
    for _ in range(repeats):
        subprocess.run([headless, *argv], check=True, capture_output=True)
    return (time.monotonic() - t0) / repeats


def sweep_seconds(spec_text: str, workers: int, folder: Path, headless: str) -> dict:
    spec = folder / f"spec_{workers}.toml"
    spec.write_text(spec_text)
    out = folder / f"out_{workers}"
    shutil.rmtree(out, ignore_errors=True)
    t0 = time.monotonic()
    counts = tactus.sweep.run(spec, out, local_workers=workers, headless=headless, progress=None)
    counts["total_s"] = time.monotonic() - t0
    if counts["failed"]:
        sys.exit(f"sweep_bench: {counts['failed']} jobs failed, see {out}/results.jsonl")
    lines = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    # Jobs in flight on average (2 when both workers always had one) and the CPU share each job got
    # (1 on idle cores; less when other processes share them).
    counts["jobs_in_flight"] = sum(l["wall_s"] for l in lines) / counts["jobs_s"]
    counts["cpu_per_wall"] = sum(l["cpu_s"] for l in lines) / sum(l["wall_s"] for l in lines)
    return counts


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--trivial", type=int, default=24, help="trivial jobs for the overhead (default 24)")
    p.add_argument("--count", type=int, default=6, help="grasps per job of the speed-up sweep (default 6)")
    p.add_argument("--headless", help="tactus-headless (default: as tactus.sweep finds it)")
    args = p.parse_args()
    headless = find_headless(args.headless)
    with tempfile.TemporaryDirectory(prefix="tactus-sweep-bench-") as tmp:
        folder = Path(tmp)
        print(f"load average before the overhead part: {load()}")
        own = direct_seconds(headless, ["simulate", "--scene", "grasp", "--seconds", "0", "--json"], args.trivial)
        trivial = (f'kind = "simulate"\n[options]\nscene = "grasp"\nseconds = 0\n'
                   f'[grid]\nseed = "1..{args.trivial}"\n')
        c = sweep_seconds(trivial, 1, folder, headless)
        per_job = c["jobs_s"] / args.trivial
        overhead = {"jobs": args.trivial, "command_s": own, "per_job_s": per_job, "overhead_per_job_s": per_job - own,
                    "cluster_start_and_stop_s": c["total_s"] - c["jobs_s"]}
        print(json.dumps({"overhead": overhead}))
        print(f"load average before the speed-up part: {load()}")
        equal = (f'kind = "grasps"\n[options]\nobject = "hammer"\ncount = {args.count}\n'
                 f'[grid]\nseed = "1..8"\n')
        one = sweep_seconds(equal, 1, folder, headless)
        two = sweep_seconds(equal, 2, folder, headless)
        speedup = {"jobs": 8, "grasps_per_job": args.count, "one_worker_s": one["jobs_s"], "two_workers_s": two["jobs_s"],
                   "speedup": one["jobs_s"] / two["jobs_s"],
                   "jobs_in_flight": [one["jobs_in_flight"], two["jobs_in_flight"]],
                   "cpu_per_wall": [one["cpu_per_wall"], two["cpu_per_wall"]], "load_after": load()}
        print(json.dumps({"speedup": speedup}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
