"""CPU cost of one TactileScrape-v0 step against the C++ episode runner's cost per frame (the same
20 ms of simulated control without Python in the loop).

    PYTHONPATH=build/release/python .venv/bin/python bench/python_env_step.py --episodes 3

Both figures are CPU time of this process (time.process_time: robust on a shared machine), on the
same scene, skill and world seeds: the environment stepped with zero corrections through
gymnasium.make's wrappers, and tasks::EpisodeRunner::run (tactus-headless learn's episodes)
called once per episode from Python with the episode's engine seed, the two interleaved episode by
episode. Prints one JSON object; `ratio` is env step / runner frame (total CPU over all episodes).
"""
import argparse
import json
import time

import numpy as np

import tactus  # noqa: F401
import tactus.envs
from tactus import _core
from tactus.envs import _common


def env_episode(env, seed):
    """(CPU s, steps, engine seed) of one episode with zero corrections."""
    zero = np.zeros(3)
    _, info = env.reset(seed=seed)
    steps, done = 0, False
    t0 = time.process_time()
    while not done:
        _, _, terminated, truncated, _ = env.step(zero)
        done = terminated or truncated
        steps += 1
    return time.process_time() - t0, steps, info["engine_seed"]


def runner_episode(runner, engine_seed):
    """(CPU s, frames) of the same episode run by tasks::EpisodeRunner in one call."""
    theta = np.zeros(runner.feedback_size)
    t0 = time.process_time()
    r = runner.run(theta, engine_seed)
    return time.process_time() - t0, r["frames"]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--episodes", type=int, default=3)
    p.add_argument("--scene", default="scrape-elevated")
    p.add_argument("--skill", default=None)
    p.add_argument("--repeat", type=int, default=2, help="rounds over the episodes' seeds")
    a = p.parse_args(argv)
    env = tactus.envs.make("TactileScrape-v0", scene=a.scene, skill=a.skill)
    runner = _core.envs.ScrapeEpisodes(_common.skill_path(a.skill), a.scene)
    # Interleaved episode by episode on the same worlds, so a change of the machine's load hits both.
    env_cpu = run_cpu = 0.0
    env_steps = run_frames = 0
    ratios = []
    for _ in range(a.repeat):
        for seed in range(1, a.episodes + 1):
            cpu, steps, engine_seed = env_episode(env, seed)
            rcpu, frames = runner_episode(runner, engine_seed)
            env_cpu, env_steps, run_cpu, run_frames = env_cpu + cpu, env_steps + steps, run_cpu + rcpu, run_frames + frames
            ratios.append((cpu / steps) / (rcpu / frames))
    env.close()
    env_us, run_us = 1e6 * env_cpu / env_steps, 1e6 * run_cpu / run_frames
    out = {"env_step_cpu_us": env_us, "runner_frame_cpu_us": run_us, "ratio": env_us / run_us,
           "ratio_median_of_episodes": float(np.median(ratios)), "episodes": len(ratios), "scene": a.scene,
           "target_ratio": 1.15}
    print(json.dumps(out))
    return out


if __name__ == "__main__":
    main()
