"""TactileScrape-v0: the scraping skill as a control problem at the tactile sensor's rate (50 Hz)."""
import gymnasium as gym
import numpy as np
from gymnasium import spaces

from .. import _core
from . import _common

_WHERE = "tactus.envs.TactileScrape-v0"
POSITION_BOUND_M = 10.0     # hand positions are clipped to +-10 m (the scenes span well under 1 m)
COMPONENT_BOUND = 1000.0    # sensed / desired components (units of their spread) clipped to +-1000


class TactileScrapeEnv(gym.Env):
    """The skill's coupled DMPs drive the impedance target at 1 kHz; every step the agent adds a
    correction to that target and the world runs until the next tactile frame (20 ms).

    Observation (a Dict of new float32 arrays): `pressure_kpa` (pads, rows, cols) of the latest
    frame, `hand_pose` (x, y, z in m, quaternion w, x, y, z), `phase` (the DMPs' canonical phase z,
    1 at the start, falling towards 0), `action_phase` (the skill's action phase 0 .. P-1 at z; P:
    between phases), `desired` and `sensed` (the skill's tactile components, in units of their
    spread over the demonstrations; `sensed` low-pass filtered as the episode runner feeds it back).

    Action: 3 numbers in [-1, 1], times `max_correction_m` (default 0.02 m), added to the target's
    x, y, z (world frame) for the 20 physics steps of the frame. Zeros are the skill as the
    command line runs it (with `feedback_weights`, zero by default).

    Reward: -||sensed - desired||^2 * dt_frame / T for the frame (T the skill's duration), the term
    whose sum over an episode is `tactus-headless learn`'s episode reward; plus `failure_reward`
    once when the tool slips out of the hand or the physics diverges (those end the episode early
    and would otherwise spare the agent the remaining frames' negative reward).

    Terminated when the movement (the skill's duration plus `extra_s`) is over or the episode
    failed (info["status"]: "ok", "lost-object", "diverged"); never truncated.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 50}

    def __init__(self, scene="scrape-elevated", skill=None, render_mode=None, feedback_weights=None, max_correction_m=0.02,
                 failure_reward=-1000.0, extra_s=0.2, sensed_filter_s=0.05, render_width=640, render_height=400):
        self.render_mode = _common.check_render_mode(render_mode, self.metadata["render_modes"], _WHERE)
        self._render_size = _common.render_size(render_width, render_height, _WHERE)
        self._max_correction_m = _common.number(max_correction_m, "max_correction_m", _WHERE, 0.0, 0.1)
        self._failure_reward = _common.number(failure_reward, "failure_reward", _WHERE, -1e9, 0.0)
        self._extra_s = _common.number(extra_s, "extra_s", _WHERE, 0.0, 60.0)
        self._sensed_filter_s = _common.number(sensed_filter_s, "sensed_filter_s", _WHERE, 0.0, 10.0)
        self._control = None
        self._engine_seed = 0
        self._load(_common.scene_name(scene, _WHERE), _common.skill_path(skill))
        self._theta = self._weights(feedback_weights)
        pads, rows, cols = self._control.pad_shape
        k = self._control.components
        self.observation_space = spaces.Dict({
            "pressure_kpa": spaces.Box(0.0, self._control.saturation_kpa, (pads, rows, cols), np.float32),
            "hand_pose": spaces.Box(-POSITION_BOUND_M, POSITION_BOUND_M, (7,), np.float32),
            "phase": spaces.Box(0.0, 1.0, (1,), np.float32),
            "action_phase": spaces.Discrete(self._control.phase_count + 1),
            "desired": spaces.Box(-COMPONENT_BOUND, COMPONENT_BOUND, (k,), np.float32),
            "sensed": spaces.Box(-COMPONENT_BOUND, COMPONENT_BOUND, (k,), np.float32),
        })
        self.action_space = spaces.Box(-1.0, 1.0, (3,), np.float64)

    # ------------------------------------------------------------------ set-up
    def _load(self, scene, skill):
        old = self._control
        control = _core.envs.ScrapeControl(skill, scene, extra_s=self._extra_s, sensed_filter_s=self._sensed_filter_s,
                                           max_correction_m=self._max_correction_m)
        if old is not None and (control.components, control.phase_count, control.pad_shape) != (
                old.components, old.phase_count, old.pad_shape):
            raise ValueError(f"{_WHERE}: skill '{skill}' on scene '{scene}' has {control.components} components, "
                             f"{control.phase_count} phases and pads {control.pad_shape}; this environment's spaces "
                             f"were made for {old.components}, {old.phase_count} and {old.pad_shape} (make a new one)")
        self._control, self._scene, self._skill = control, scene, skill

    def _weights(self, feedback_weights):
        n = self._control.feedback_size
        if feedback_weights is None or (isinstance(feedback_weights, str) and feedback_weights == "zeros"):
            return np.zeros(n)
        if isinstance(feedback_weights, str) and feedback_weights == "skill":
            theta = np.asarray(self._control.skill_theta, dtype=np.float64)
            if theta.size != n:
                raise ValueError(f"{_WHERE}: feedback_weights='skill': the skill file holds no learned weights")
            return theta
        if isinstance(feedback_weights, str):
            raise ValueError(f"{_WHERE}: feedback_weights: '{feedback_weights}'; allowed: 'zeros', 'skill' or {n} numbers")
        return _common.action_vector(feedback_weights, n, _WHERE + ": feedback_weights")

    # ------------------------------------------------------------------ gymnasium API
    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = set(options) - {"scene", "skill", "feedback_weights"}
        if unknown:
            raise ValueError(f"{_WHERE}: unknown reset option(s) {sorted(unknown)}; allowed: scene, skill, feedback_weights")
        if "scene" in options or "skill" in options:
            scene = _common.scene_name(options.get("scene", self._scene), _WHERE)
            skill = _common.skill_path(options.get("skill", self._skill))
            if (scene, skill) != (self._scene, self._skill):
                self._load(scene, skill)
        if "feedback_weights" in options:
            self._theta = self._weights(options["feedback_weights"])
        self._engine_seed = _common.engine_seed(self.np_random)
        self._control.reset(self._theta, self._engine_seed)
        return self._observation(), self._info()

    def step(self, action):
        a = np.clip(_common.action_vector(action, 3, _WHERE), -1.0, 1.0)
        reward, frames, done = self._control.step(a * self._max_correction_m)
        status = self._control.status
        if status != "ok":
            reward += self._failure_reward
        info = self._info()
        info["frames"] = frames
        return self._observation(), float(reward), bool(done), False, info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        return self._control.render(*self._render_size)

    # ------------------------------------------------------------------ helpers
    def _observation(self):
        # Values come clamped into the spaces' bounds from C++ (a numpy pass here cost more than
        # the copy itself).
        obs = self._control.observation(POSITION_BOUND_M, COMPONENT_BOUND)
        obs["action_phase"] = np.int64(obs["action_phase"])
        return obs

    def _info(self):
        c = self._control
        return {"status": c.status, "message": c.message, "time_s": c.time_s, "frames_total": c.frames,
                "episode_reward": c.episode_reward, "engine_seed": self._engine_seed, "scene": c.scene}

    @property
    def skill_path(self):
        return self._skill

    @property
    def scene(self):
        return self._scene
