"""CPU cost of one TactileScrape-v0 step against the C++ episode runner's cost per frame (the same
20 ms of simulated control without Python in the loop).

    PYTHONPATH=build/release/python .venv/bin/python bench/python_env_step.py --episodes 3

Both figures are CPU time of this process (time.process_time: robust on a shared machine), on the
same scene, skill and world seeds: the environment stepped with zero corrections through
gymnasium.make's wrappers, and tasks::EpisodeRunner::run (tactus-headless learn's episodes)
called once per episode from Python. Prints one JSON object; `ratio` is env step / runner frame.
"""
import argparse
import json
import time

import numpy as np

import tactus  # noqa: F401
import tactus.envs
from tactus import _core
from tactus.envs import _common


def env_steps(scene, skill, seeds):
    env = tactus.envs.make("TactileScrape-v0", scene=scene, skill=skill)
    zero = np.zeros(3)
    steps, cpu = 0, 0.0
    for s in seeds:
        env.reset(seed=int(s))
        done = False
        t0 = time.process_time()
        while not done:
            _, _, terminated, truncated, _ = env.step(zero)
            done = terminated or truncated
            steps += 1
        cpu += time.process_time() - t0
    env.close()
    return cpu, steps


def runner_frames(scene, skill, seeds):
    runner = _core.envs.ScrapeEpisodes(_common.skill_path(skill), scene)
    theta = np.zeros(runner.feedback_size)
    frames, cpu = 0, 0.0
    for s in seeds:
        t0 = time.process_time()
        r = runner.run(theta, int(s))
        cpu += time.process_time() - t0
        frames += r["frames"]
    return cpu, frames


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--episodes", type=int, default=3)
    p.add_argument("--scene", default="scrape-elevated")
    p.add_argument("--skill", default=None)
    p.add_argument("--repeat", type=int, default=2, help="alternate the two measurements this often; best of each")
    a = p.parse_args(argv)
    seeds = range(1, a.episodes + 1)
    env_best, run_best = float("inf"), float("inf")
    for _ in range(a.repeat):
        cpu, steps = env_steps(a.scene, a.skill, seeds)
        env_best = min(env_best, 1e6 * cpu / steps)
        cpu, frames = runner_frames(a.scene, a.skill, seeds)
        run_best = min(run_best, 1e6 * cpu / frames)
    out = {"env_step_cpu_us": env_best, "runner_frame_cpu_us": run_best, "ratio": env_best / run_best,
           "episodes": a.episodes, "steps_per_episode": steps // a.episodes, "scene": a.scene, "target_ratio": 1.15}
    print(json.dumps(out))
    return out


if __name__ == "__main__":
    main()
