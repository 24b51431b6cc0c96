"""InHandPose-v0: a tool gripped at a random in-hand pose; the agent estimates the pose."""
import gymnasium as gym
import numpy as np
from gymnasium import spaces

from .. import _core
from . import _common

_WHERE = "tactus.envs.InHandPose-v0"
TOOLS = ("hammer", "saw", "screwdriver", "spatula", "tape")  # the thesis's five tools
POSITION_BOUND_CM = 20.0


class InHandPoseEnv(gym.Env):
    """A benchmark for learned in-hand localizers (thesis chapter 2): every episode grips one of
    `objects` (drawn uniformly) at a random reachable pose with the engine's grasp task (the draw of
    `tactus-headless grasps`: grip point within the object file's offset of the pad centre, angle in
    its [grasp] range, redrawn while the pose would put the tool inside the hand) and lets it settle.

    Observation: `pressure_kpa` (pads, rows, cols) of the first full frame after settling,
    `opening_m` (jaw opening), `accel_g` (both jaws' accelerometers, hand frame) and `object` (index
    into `objects`). Action: the estimate (x_cm, y_cm, angle_deg) of the object's reference frame in
    the hand plane. Reward: -(position_error_cm + angle_error_deg / deg_per_cm), the angle error
    modulo the object's symmetry and with wrap-around (as `tactus-headless localize` scores it); by
    default one centimetre weighs as much as 6 degrees (deg_per_cm = 6). One step per episode.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 1}

    def __init__(self, objects=TOOLS, scene="grasp", render_mode=None, grip_force_n=15.0, settle_s=0.5,
                 deg_per_cm=6.0, render_width=640, render_height=400):
        self.render_mode = _common.check_render_mode(render_mode, self.metadata["render_modes"], _WHERE)
        self._render_size = _common.render_size(render_width, render_height, _WHERE)
        if isinstance(objects, str):
            objects = (objects,)
        try:
            objects = tuple(objects)
        except TypeError as e:
            raise TypeError(f"{_WHERE}: objects must be object names, got {type(objects).__name__}") from e
        if not objects or not all(isinstance(o, str) for o in objects):
            raise ValueError(f"{_WHERE}: objects must be a non-empty list of object names (e.g. {', '.join(TOOLS)})")
        self.objects = objects
        self._grip_force_n = _common.number(grip_force_n, "grip_force_n", _WHERE, 0.5, 200.0)
        self._settle_s = _common.number(settle_s, "settle_s", _WHERE, 0.0, 10.0)
        self._deg_per_cm = _common.number(deg_per_cm, "deg_per_cm", _WHERE, 1e-6, 1e6)
        self._trial = _core.envs.InHandPoseTrial(_common.scene_name(scene, _WHERE))
        pads, rows, cols = self._trial.pad_shape
        accel = self._trial.accel_range_g
        self.observation_space = spaces.Dict({
            "pressure_kpa": spaces.Box(0.0, self._trial.saturation_kpa, (pads, rows, cols), np.float32),
            "opening_m": spaces.Box(0.0, self._trial.opening_range_m, (1,), np.float32),
            "accel_g": spaces.Box(-accel, accel, (2, 3), np.float32),
            "object": spaces.Discrete(len(self.objects)),
        })
        low = np.array([-POSITION_BOUND_CM, -POSITION_BOUND_CM, -180.0])
        self.action_space = spaces.Box(low, -low, (3,), np.float64)
        self._object = 0
        self._engine_seed = 0

    @property
    def cell_centers_cm(self):
        """(pads, rows, cols, 2): the hand-plane x, y (cm) of every cell centre, a new array."""
        return self._trial.cell_centers_cm

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = set(options) - {"object"}
        if unknown:
            raise ValueError(f"{_WHERE}: unknown reset option(s) {sorted(unknown)}; allowed: object")
        if "object" in options:
            if options["object"] not in self.objects:
                raise ValueError(f"{_WHERE}: option object: '{options['object']}' is not one of {', '.join(self.objects)}")
            self._object = self.objects.index(options["object"])
            self.np_random.integers(len(self.objects))  # the same draws whether or not the object is chosen
        else:
            self._object = int(self.np_random.integers(len(self.objects)))
        self._engine_seed = _common.engine_seed(self.np_random)
        self._trial.reset(self.objects[self._object], self._engine_seed, grip_force_n=self._grip_force_n,
                          settle_s=self._settle_s)
        return self._observation(), {"object": self.objects[self._object], "engine_seed": self._engine_seed}

    def step(self, action):
        x_cm, y_cm, angle_deg = _common.action_vector(action, 3, _WHERE)
        position_error_cm, angle_error_deg = self._trial.pose_error(x_cm, y_cm, angle_deg)
        reward = -(position_error_cm + angle_error_deg / self._deg_per_cm)
        info = {"object": self.objects[self._object], "true_pose": self._trial.true_pose,
                "position_error_cm": position_error_cm, "angle_error_deg": angle_error_deg,
                "symmetry_deg": self._trial.symmetry_deg, "engine_seed": self._engine_seed}
        return self._observation(), float(reward), True, False, info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        return self._trial.render(*self._render_size)

    def _observation(self):
        obs = self._trial.observation()  # clamped into the spaces' bounds in C++
        obs["object"] = np.int64(self._object)
        return obs
