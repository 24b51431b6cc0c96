"""Episodic REPS in plain numpy on TactileScrapeWeights-v0 (thesis 3.5): a Gaussian policy over
the 18 feedback weights, one episode per sample, the update bounded by a KL divergence epsilon.

    PYTHONPATH=build/release/python .venv/bin/python examples/python/reps_weights.py --updates 6 --episodes 20

Prints the mean reward of every set of episodes; the thesis's settings are the defaults
(6 updates x 20 episodes, initial sigma 1.5, epsilon 0.5), as in `tactus-headless learn`.
"""
import argparse
import json

import numpy as np

import tactus  # noqa: F401  (registers the environments)
import tactus.envs


def reps_weights(rewards, epsilon):
    """Sample weights of episodic REPS: w_i = exp((R_i - max R) / eta) with the temperature eta
    minimizing the dual g(eta) = eta * epsilon + eta * log(mean(exp((R - max R) / eta))) + max R,
    found by golden-section search on log(eta). Returns (weights normalized to sum 1, eta)."""
    r = np.asarray(rewards, dtype=np.float64)
    shifted = r - r.max()

    def dual(log_eta):
        eta = np.exp(log_eta)
        return eta * epsilon + eta * np.log(np.mean(np.exp(shifted / eta)))

    spread = max(np.ptp(r), 1e-12)
    lo, hi = np.log(spread) - 12.0, np.log(spread) + 12.0
    golden = (np.sqrt(5.0) - 1.0) / 2.0
    a, b = hi - golden * (hi - lo), lo + golden * (hi - lo)
    for _ in range(200):
        if dual(a) < dual(b):
            hi, b = b, a
            a = hi - golden * (hi - lo)
        else:
            lo, a = a, b
            b = lo + golden * (hi - lo)
    eta = np.exp(0.5 * (lo + hi))
    w = np.exp(shifted / eta)
    return w / w.sum(), eta


def kl_to_uniform(weights):
    """KL(p || uniform) of normalized sample weights: what the REPS bound limits."""
    p = weights[weights > 0]
    return float(np.sum(p * np.log(p * len(weights))))


def run(updates=6, episodes=20, sigma=1.5, epsilon=0.5, seed=1, scene="scrape-elevated", skill=None):
    env = tactus.envs.make("TactileScrapeWeights-v0", scene=scene, skill=skill)
    rng = np.random.default_rng(seed)
    n = env.action_space.shape[0]
    mean, cov = np.zeros(n), sigma**2 * np.eye(n)
    history = []
    env.reset(seed=seed)
    for update in range(updates + 1):
        thetas = rng.multivariate_normal(mean, cov, size=episodes)
        rewards = np.empty(episodes)
        failed = 0
        for i, theta in enumerate(thetas):
            env.reset()  # a new world seed for every episode, drawn from the first reset's seed
            _, rewards[i], _, _, info = env.step(np.clip(theta, env.action_space.low, env.action_space.high))
            failed += info["status"] != "ok"
        history.append({"set": update, "mean_reward": float(rewards.mean()), "failed": failed})
        print(json.dumps(history[-1]), flush=True)
        if update == updates:
            break
        w, _ = reps_weights(rewards, epsilon)
        mean = w @ thetas
        d = thetas - mean
        cov = (w[:, None] * d).T @ d + 1e-6 * np.eye(n)  # weighted ML covariance, kept positive definite
    env.close()
    return {"sets": history, "final_mean": mean.tolist()}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--updates", type=int, default=6)
    p.add_argument("--episodes", type=int, default=20)
    p.add_argument("--sigma", type=float, default=1.5)
    p.add_argument("--epsilon", type=float, default=0.5)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--scene", default="scrape-elevated")
    p.add_argument("--skill", default=None, help="skill name or file (default: the shipped skill)")
    a = p.parse_args(argv)
    if a.updates < 0 or a.episodes < 2 or not a.sigma > 0 or not a.epsilon > 0:
        p.error("need --updates >= 0, --episodes >= 2, --sigma > 0, --epsilon > 0")
    return run(a.updates, a.episodes, a.sigma, a.epsilon, a.seed, a.scene, a.skill)


if __name__ == "__main__":
    main()
