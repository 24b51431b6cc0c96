"""TactileScrapeWeights-v0: one step per episode, the action is the skill's feedback weights."""
import gymnasium as gym
import numpy as np
from gymnasium import spaces

from .. import _core
from . import _common

_WHERE = "tactus.envs.TactileScrapeWeights-v0"


class TactileScrapeWeightsEnv(gym.Env):
    """A black-box problem as the thesis poses it: choose the 18 feedback weights theta (one per
    tactile component, action phase and motion dimension; order as in the skill file's
    `feedback_theta`), run one whole episode of the skill with them, get its reward. The episode
    is tasks::EpisodeRunner's, exactly as `tactus-headless learn` runs it, so REPS or CMA-ES on this
    environment optimizes what `learn` optimizes.

    Observation: a constant [0.0] (the problem has no context). Action: the weights, each in
    [-max_weight, max_weight] (default 10; values outside are clipped). Reward: the episode reward
    R = -(1/T) sum_k ||y_k - y_bar(t_k)||^2 dt, plus `failure_reward` when the tool was lost or the
    physics diverged (info["status"]); `learn` instead replaces a failed episode's reward by its
    set's worst successful reward minus max(1, sd), which needs the whole set. Every step ends the
    episode (terminated=True).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 1}

    def __init__(self, scene="scrape-elevated", skill=None, render_mode=None, max_weight=10.0, failure_reward=-1000.0,
                 extra_s=0.2, sensed_filter_s=0.05, render_width=640, render_height=400):
        self.render_mode = _common.check_render_mode(render_mode, self.metadata["render_modes"], _WHERE)
        self._render_size = _common.render_size(render_width, render_height, _WHERE)
        self._max_weight = _common.number(max_weight, "max_weight", _WHERE, 1e-6, 1e6)
        self._failure_reward = _common.number(failure_reward, "failure_reward", _WHERE, -1e9, 0.0)
        self._extra_s = _common.number(extra_s, "extra_s", _WHERE, 0.0, 60.0)
        self._sensed_filter_s = _common.number(sensed_filter_s, "sensed_filter_s", _WHERE, 0.0, 10.0)
        self._episodes = None
        self._load(_common.scene_name(scene, _WHERE), _common.skill_path(skill))
        n = self._episodes.feedback_size
        self.observation_space = spaces.Box(0.0, 1.0, (1,), np.float32)
        self.action_space = spaces.Box(-self._max_weight, self._max_weight, (n,), np.float64)
        self._last = None  # (theta, engine seed) of the last episode, for render()
        self._engine_seed = 0

    def _load(self, scene, skill):
        old = self._episodes
        episodes = _core.envs.ScrapeEpisodes(skill, scene, extra_s=self._extra_s, sensed_filter_s=self._sensed_filter_s)
        if old is not None and episodes.feedback_size != old.feedback_size:
            raise ValueError(f"{_WHERE}: skill '{skill}' has {episodes.feedback_size} feedback weights; this environment's "
                             f"action space was made for {old.feedback_size} (make a new one)")
        self._episodes, self._scene, self._skill = episodes, scene, skill

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = set(options) - {"scene", "skill"}
        if unknown:
            raise ValueError(f"{_WHERE}: unknown reset option(s) {sorted(unknown)}; allowed: scene, skill")
        if options:
            scene = _common.scene_name(options.get("scene", self._scene), _WHERE)
            skill = _common.skill_path(options.get("skill", self._skill))
            if (scene, skill) != (self._scene, self._skill):
                self._load(scene, skill)
        self._engine_seed = _common.engine_seed(self.np_random)
        self._last = None
        return np.zeros(1, np.float32), {"engine_seed": self._engine_seed, "scene": self._scene}

    def step(self, action):
        theta = np.clip(_common.action_vector(action, self.action_space.shape[0], _WHERE), -self._max_weight, self._max_weight)
        r = self._episodes.run(theta, self._engine_seed)
        reward = r["reward"] + (self._failure_reward if r["status"] != "ok" else 0.0)
        self._last = (theta, self._engine_seed)
        info = {"status": r["status"], "message": r["message"], "frames": r["frames"], "simulated_s": r["simulated_s"],
                "episode_reward": r["reward"], "engine_seed": self._engine_seed, "scene": self._scene}
        return np.zeros(1, np.float32), float(reward), True, False, info

    def render(self):
        """The scene at the end of the last episode (replayed frame by frame, so it costs one more
        episode); before any step, the end of an episode without feedback."""
        if self.render_mode != "rgb_array":
            return None
        theta, seed = self._last if self._last is not None else (np.zeros(self.action_space.shape[0]), self._engine_seed)
        return self._episodes.final_render(theta, seed, *self._render_size)

    @property
    def skill_path(self):
        return self._skill

    @property
    def scene(self):
        return self._scene
