"""tactus.reps: episodic relative entropy policy search, the code behind `tactus-headless reps update / reps sample`.

    policy = tactus.reps.GaussianPolicy.isotropic(np.zeros(18), sigma=0.1)
    thetas = policy.sample(20, seed=0)                 # the draws of `reps sample --count 20 --seed 0`
    u = tactus.reps.update(thetas, rewards, epsilon=0.5)
    policy = u["policy"]
"""
from ._core.reps import GaussianPolicy, load_policy, read_samples, save_policy, update, write_samples_csv

__all__ = ["GaussianPolicy", "load_policy", "read_samples", "save_policy", "update", "write_samples_csv"]
