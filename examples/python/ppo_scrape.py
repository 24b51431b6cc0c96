"""Stable-Baselines3 PPO trained briefly on TactileScrape-v0: a neural policy that corrects the
skill's impedance target from the tactile observation, 50 times a second.

Stable-Baselines3 (and PyTorch, which it pulls in) is not among the project's pinned packages
(python/requirements.txt), because PyTorch is large; install it into the environment yourself:

    .venv/bin/pip install stable-baselines3
    PYTHONPATH=build/release/python .venv/bin/python examples/python/ppo_scrape.py --timesteps 20000

Prints the mean episode return of the policy before and after training (deterministic actions,
the same evaluation seeds), and of the skill without corrections.
"""
import argparse
import json

import numpy as np

import tactus  # noqa: F401  (registers the environments)
import tactus.envs


def evaluate(env, act, seeds):
    returns = []
    for s in seeds:
        obs, _ = env.reset(seed=int(s))
        done, total = False, 0.0
        while not done:
            obs, reward, terminated, truncated, _ = env.step(act(obs))
            total += reward
            done = terminated or truncated
        returns.append(total)
    return float(np.mean(returns))


def run(timesteps=20000, n_steps=256, seed=1, scene="scrape-elevated", eval_episodes=2, skill=None):
    from stable_baselines3 import PPO  # optional: see the module's docstring

    env = tactus.envs.make("TactileScrape-v0", scene=scene, skill=skill)
    model = PPO("MultiInputPolicy", env, n_steps=n_steps, batch_size=min(64, n_steps), seed=seed, verbose=0)
    eval_env = tactus.envs.make("TactileScrape-v0", scene=scene, skill=skill)
    seeds = 1000 + np.arange(eval_episodes)
    zero = evaluate(eval_env, lambda obs: np.zeros(3), seeds)
    policy = lambda obs: model.predict(obs, deterministic=True)[0]  # noqa: E731
    before = evaluate(eval_env, policy, seeds)
    model.learn(total_timesteps=timesteps)
    after = evaluate(eval_env, policy, seeds)
    result = {"timesteps": timesteps, "zero_correction_return": zero, "return_before": before, "return_after": after}
    print(json.dumps(result))
    env.close()
    eval_env.close()
    return result


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--timesteps", type=int, default=20000)
    p.add_argument("--n-steps", type=int, default=256, help="PPO rollout length per update")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--scene", default="scrape-elevated")
    p.add_argument("--eval-episodes", type=int, default=2)
    p.add_argument("--skill", default=None)
    a = p.parse_args(argv)
    if a.timesteps < 1 or a.n_steps < 2 or a.eval_episodes < 1:
        p.error("need --timesteps >= 1, --n-steps >= 2, --eval-episodes >= 1")
    return run(a.timesteps, a.n_steps, a.seed, a.scene, a.eval_episodes, a.skill)


if __name__ == "__main__":
    main()
