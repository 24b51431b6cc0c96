"""Tactus for Python: the simulated tactile gripper world and the learning algorithms of the C++ engine.

    import tactus
    world = tactus.World(tactus.Scene.load("grasp"), seed=0)
    world.step(20)
    frame = world.tactile()          # frame.pressure_kpa: (pads, rows, cols) read-only numpy view

Everything here is the same C++ code the command line (tactus-headless) runs; docs/python.md has the API.
Importing needs no display or GL: World.render() makes its EGL context on first use.
"""
import os as _os

# An installed package (pip install .) carries the scenes and objects in tactus/assets; a build tree
# uses the checkout's assets/ compiled into the engine. An explicit TACTUS_ASSETS_DIR wins.
_packaged_assets = _os.path.join(_os.path.dirname(__file__), "assets")
if not _os.environ.get("TACTUS_ASSETS_DIR") and _os.path.isdir(_packaged_assets):
    _os.environ["TACTUS_ASSETS_DIR"] = _packaged_assets

from . import _core  # noqa: E402
from ._core import Body, Gripper, Layout, Pose, Scene, TactileFrame, World, object_names, sensor_names  # noqa: E402
from ._world import GraspResult, grasp  # noqa: E402
from .learning import learn  # noqa: E402
from ._env_registration import register_all as _register_envs  # noqa: E402

_register_envs()  # gymnasium.make("tactus/TactileScrape-v0") after `import tactus` (tactus.envs)

__all__ = [
    "Body", "Gripper", "GraspResult", "Layout", "Pose", "Scene", "TactileFrame", "World",
    "grasp", "learn", "object_names", "sensor_names",
]
__version__ = "0.1.0"


def __getattr__(name):
    # Submodules on first use (tactus.dmp, tactus.io, ...), so `import tactus` stays light.
    import importlib
    if name in ("dmp", "reps", "tactile", "localization", "skill", "io", "envs", "sweep"):
        return importlib.import_module("." + name, __name__)
    raise AttributeError(f"module 'tactus' has no attribute '{name}'")
