"""tactus.learn: learn a skill's tactile feedback weights with episodic REPS (`tactus-headless learn`)."""
import os

from . import _core

__all__ = ["learn"]


def learn(skill, scene, updates=6, episodes=20, runs=3, sigma=1.5, epsilon=0.5, threads=None, out=None, seed=0,
          progress=None):
    """Runs `tactus-headless learn --skill SKILL --scene SCENE ...` in this process and returns the dict
    it prints with --json ("tasks": one entry per scene). `scene` is a name, a path or a list of them.
    With out=DIR the same files are written (learning_<scene>.json, rewards_<scene>.csv,
    skill_<scene>.json, fig4_4.png). Episodes run on `threads` threads (default: the machine's cores)
    with the GIL released; progress(scene, run, set, mean_reward, failed_episodes) is called after each
    set with the GIL held (an exception it raises stops further calls and is raised at the end)."""
    scenes = [scene] if isinstance(scene, (str, os.PathLike)) else list(scene)
    return _core._learn(os.fspath(skill), [os.fspath(s) for s in scenes], updates, episodes, runs, sigma, epsilon,
                        threads, None if out is None else os.fspath(out), seed, progress)
