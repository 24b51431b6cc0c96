"""What the environments share: finding skills, drawing engine seeds, checking arguments."""
import os

import numpy as np

from .. import _core

DEFAULT_SKILL = "scrape"  # assets/skills/scrape.json, built as docs/python-envs.md describes
SCRAPE_SCENES = ("scrape", "scrape-elevated", "scrape-ramp")


def skill_path(skill):
    """A skill NAME (assets/skills/NAME.json) or a path to a skill file; ValueError naming both
    places when neither exists."""
    if skill is None:
        skill = DEFAULT_SKILL
    if not isinstance(skill, (str, os.PathLike)):
        raise TypeError(f"skill must be a skill name or a path, got {type(skill).__name__}")
    skill = os.fspath(skill)
    if os.path.isfile(skill):
        return skill
    skills_dir = os.path.join(_core.envs.assets_dir(), "skills")
    named = os.path.join(skills_dir, skill + ".json")
    if os.path.isfile(named):
        return named
    known = sorted(f[:-5] for f in os.listdir(skills_dir) if f.endswith(".json")) if os.path.isdir(skills_dir) else []
    raise ValueError(f"skill '{skill}' is neither a file nor a shipped skill (known in {skills_dir}: {', '.join(known) or 'none'})")


def scene_name(scene, where):
    if not isinstance(scene, (str, os.PathLike)):
        raise TypeError(f"{where}: scene must be a scene name or a path, got {type(scene).__name__}")
    return os.fspath(scene)


def engine_seed(np_random):
    """The engine's seed for one episode, drawn from the environment's generator (so reset(seed=s)
    fixes it and reset() without a seed moves on to a new one)."""
    return int(np_random.integers(0, 2**63 - 1))


def number(value, name, where, lo, hi):
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{where}: {name} must be a number, got {type(value).__name__}")
    value = float(value)
    if not np.isfinite(value) or value < lo or value > hi:
        raise ValueError(f"{where}: {name}: '{value:g}' is out of range; allowed: {lo:g} .. {hi:g}")
    return value


def action_vector(action, size, where):
    """The action as a new float64 vector of `size` finite numbers (TypeError / ValueError else)."""
    try:
        a = np.array(action, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise TypeError(f"{where}: the action must be {size} numbers, got {type(action).__name__}") from e
    if a.shape != (size,):
        raise ValueError(f"{where}: the action must have shape ({size},), got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{where}: the action must be finite, got {a}")
    return a


def check_render_mode(render_mode, modes, where):
    if render_mode is not None and render_mode not in modes:
        raise ValueError(f"{where}: render_mode '{render_mode}' is not supported; allowed: None, {', '.join(modes)}")
    return render_mode


def render_size(width, height, where):
    for name, v in (("render_width", width), ("render_height", height)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
            raise TypeError(f"{where}: {name} must be an integer, got {type(v).__name__}")
        if not 16 <= v <= 8192:
            raise ValueError(f"{where}: {name}: '{v}' is out of range; allowed: 16 .. 8192")
    return int(width), int(height)
