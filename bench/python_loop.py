#!/usr/bin/env python3
"""The Python twin of `tactus-headless bench --only step20_tactile_loop`: a loop of world.step(20) and
world.tactile() on the scrape scene, timed in CPU seconds of this thread (time.thread_time, as the CLI's
bench uses CLOCK_THREAD_CPUTIME_ID), reported in microseconds per iteration.

    PYTHONPATH=build/release/python .venv/bin/python bench/python_loop.py --seconds 5 [--json]
"""
import argparse
import json
import sys
import time

import tactus


def measure(budget_s):
    world = tactus.World(tactus.Scene.load("scrape"), seed=0)
    checksum = 0.0
    loops = 0
    cpu0, wall0 = time.thread_time(), time.perf_counter()
    while time.thread_time() - cpu0 < budget_s:
        for _ in range(10):
            world.step(20)
            frame = world.tactile()
            checksum += frame.t
        loops += 10
    cpu, wall = time.thread_time() - cpu0, time.perf_counter() - wall0
    return {"value": 1e6 * cpu / loops, "wall_value": 1e6 * wall / loops, "unit": "us per iteration",
            "iterations": loops, "frames": world.frame_count, "frame_t_sum_s": checksum}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seconds", type=float, default=2.0, help="CPU time to measure, 0.1 .. 60 (default 2)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    a = p.parse_args(argv)
    if not 0.1 <= a.seconds <= 60:
        p.error(f"--seconds: '{a.seconds}' is out of range; allowed: 0.1 .. 60")
    r = measure(a.seconds)
    if a.json:
        print(json.dumps({"python_step20_tactile_loop": r}))
    else:
        for k, v in r.items():
            print(f"{k}: {v}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
