"""Gymnasium environments over the Tactus engine (docs/python-envs.md).

    import gymnasium as gym
    import tactus                                  # registers tactus/TactileScrape-v0, ...
    env = gym.make("tactus/TactileScrape-v0")      # or tactus.envs.make("TactileScrape-v0")
    obs, info = env.reset(seed=1)

TactileScrape-v0         the scraping skill at 50 Hz; the action corrects the impedance target
TactileScrapeWeights-v0  one step per episode: the action is the skill's 18 feedback weights
InHandPose-v0            a tool gripped at a random pose; the action is the pose estimate

Each is the C++ code of the command line (tactus-headless learn, grasps) behind gymnasium's spaces.
"""
from .._env_registration import ENV_NAMES, register_all

register_all()

from ._inhand import InHandPoseEnv  # noqa: E402
from ._scrape import TactileScrapeEnv  # noqa: E402
from ._weights import TactileScrapeWeightsEnv  # noqa: E402

__all__ = ["ENV_NAMES", "InHandPoseEnv", "TactileScrapeEnv", "TactileScrapeWeightsEnv", "make"]


def make(name, **kwargs):
    """Creates the environment NAME ("TactileScrape-v0" or "tactus/TactileScrape-v0") through
    gymnasium.make, so its wrappers (order enforcing, passive checker) are the same; kwargs go to the
    environment's constructor (render_mode too)."""
    import gymnasium

    if not isinstance(name, str):
        raise TypeError(f"tactus.envs.make: name must be a string, got {type(name).__name__}")
    short = name[len("tactus/"):] if name.startswith("tactus/") else name
    if short not in ENV_NAMES:
        raise ValueError(f"tactus.envs.make: unknown environment '{name}'; known: {', '.join(ENV_NAMES)}")
    return gymnasium.make("tactus/" + short, **kwargs)
