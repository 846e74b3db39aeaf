"""Gymnasium-style environments over the simulated SMART head (docs/PYTHON.md).

Both take both eyes' images and the joint state as the observation and joint velocity or position
targets as the action:
- VergenceEnv: the reward is minus the absolute horizontal disparity at the fovea (pixels), as
  active-efficient-coding vergence learners use.
- AttentionEnv: the reward is 1 for a fixation on an object not fixated before in the episode.
The API is Gymnasium's (reset(seed=...) -> (obs, info), step(action) -> (obs, reward,
terminated, truncated, info), observation_space, action_space, render()); they are registered
with Gymnasium as "smart/Vergence-v0" and "smart/Attention-v0" when Gymnasium is installed, and
work without it (smart.spaces stands in for gymnasium.spaces).
"""
import numpy as np

from . import Head, default_scene

try:  # Gymnasium's own spaces when it is there, so that its tools accept them
    from gymnasium import spaces as _spaces
    from gymnasium import Env as _EnvBase
except ImportError:  # Debian 12: no Gymnasium package
    from . import spaces as _spaces
    _EnvBase = object

__all__ = ["AttentionEnv", "VergenceEnv", "check_env"]

CONTROL_PERIOD_S = 0.02  # one control frame of the C++ loop (vergence.control_period_s)
# Depth at or beyond this is the far plane (models/smart_head.xml: 60 m): nothing was met.
FAR_DEPTH_M = 50.0


class _HeadEnv(_EnvBase):
    """What both environments share: the head, the spaces, the actions, the start pose, render().

    action_mode "velocity": the action is the four joints' velocities (rad/s: neck pan, neck tilt,
    left eye pan, right eye pan), each within the model's velocity limit; the targets are the
    current angles plus velocity x control period, clipped to the joint limits. "position": the
    action is the four joints' angle targets (rad) within the joint limits. Either way the head
    slews towards the targets at its velocity limits, as the firmware does, for one control period.
    Observation: {"left", "right"}: (H, W, 3) uint8 BGR images, top row first; "joints": float32
    [4 angles (rad), 4 velocities (rad/s)]. An episode is truncated after max_steps steps.
    reset(seed=S) draws the start pose from S: the same seed gives the same episode.
    """

    _channels = ("color", "depth")

    metadata = {"render_modes": ["rgb_array"], "render_fps": int(round(1 / CONTROL_PERIOD_S))}

    def __init__(self, scene=None, width=320, height=240, camera="ideal", action_mode="velocity",
                 max_steps=200, config=None, render_mode="rgb_array"):
        if action_mode not in ("velocity", "position"):
            raise ValueError("action_mode: expected 'velocity' or 'position', got %r" % (action_mode,))
        if int(max_steps) < 1:
            raise ValueError("max_steps: expected at least 1, got %r" % (max_steps,))
        if render_mode not in (None, "rgb_array"):
            raise ValueError("render_mode: expected 'rgb_array' or None, got %r" % (render_mode,))
        self.head = Head(scene or default_scene(), width, height, camera=camera,
                         channels=self._channels, config=config)
        self.action_mode = action_mode
        self.max_steps = int(max_steps)
        self.render_mode = render_mode
        self._lower = np.asarray(self.head.lower_limits)
        self._upper = np.asarray(self.head.upper_limits)
        self._vmax = np.asarray(self.head.velocity_limits)
        h, w = self.head.height, self.head.width
        image = _spaces.Box(0, 255, shape=(h, w, 3), dtype=np.uint8)
        joint_bound = np.concatenate([np.maximum(np.abs(self._lower), np.abs(self._upper)),
                                      4 * self._vmax]).astype(np.float32)
        self.observation_space = _spaces.Dict({
            "left": image,
            "right": _spaces.Box(0, 255, shape=(h, w, 3), dtype=np.uint8),
            "joints": _spaces.Box(-joint_bound, joint_bound, dtype=np.float32),
        })
        if action_mode == "velocity":
            self.action_space = _spaces.Box(-self._vmax.astype(np.float32),
                                            self._vmax.astype(np.float32), dtype=np.float32)
        else:
            self.action_space = _spaces.Box(self._lower.astype(np.float32),
                                            self._upper.astype(np.float32), dtype=np.float32)
        self._steps = 0
        self._frame = None

    # -- Gymnasium API ------------------------------------------------------------------------
    def reset(self, *, seed=None, options=None):
        if seed is not None or not hasattr(self, "_rng"):
            self._rng = np.random.default_rng(seed)
            self.action_space.seed(None if seed is None else int(seed) + 1)
            self.observation_space.seed(None if seed is None else int(seed) + 2)
        # Start pose: the neck turned a little, the eyes crossed or diverged by up to 6 degrees.
        neck_pan, neck_tilt = self._rng.uniform(-0.25, 0.25), self._rng.uniform(-0.15, 0.10)
        vergence, version = self._rng.uniform(-0.05, 0.1), self._rng.uniform(-0.1, 0.1)
        q = np.array([neck_pan, neck_tilt, version + vergence / 2, version - vergence / 2])
        self.head.place(list(np.clip(q, self._lower, self._upper)))
        self._steps = 0
        obs, info = self._observe()
        return obs, info

    def step(self, action):
        action = np.asarray(action, dtype=np.float64)
        if action.shape != (4,):
            raise ValueError("action: expected shape (4,) (neck_pan, neck_tilt, left_eye_pan, "
                             "right_eye_pan), got %s" % (action.shape,))
        if not np.all(np.isfinite(action)):
            raise ValueError("action: values must be finite, got %s" % (action,))
        if self.action_mode == "velocity":
            velocity = np.clip(action, -self._vmax, self._vmax)
            angles = np.asarray(self.head.state()["angles"])
            targets = angles + velocity * CONTROL_PERIOD_S
        else:
            targets = action
        self.head.command(list(np.clip(targets, self._lower, self._upper)))
        self.head.step(CONTROL_PERIOD_S)
        self._steps += 1
        obs, info = self._observe()
        reward, terminated = self._reward(info)
        truncated = self._steps >= self.max_steps and not terminated
        return obs, float(reward), bool(terminated), truncated, info

    def render(self):
        """Both eyes side by side, RGB (H, 2W, 3) uint8: what render_mode "rgb_array" returns."""
        if self._frame is None:
            return None
        return np.concatenate([self._frame["left"]["color"][..., ::-1],
                               self._frame["right"]["color"][..., ::-1]], axis=1)

    def close(self):
        self.head = None

    # -- internals ----------------------------------------------------------------------------
    def _observe(self):
        self._frame = frame = self.head.render()
        state = self.head.state()
        joints = np.concatenate([state["angles"], state["velocities"]]).astype(np.float32)
        obs = {"left": frame["left"]["color"], "right": frame["right"]["color"], "joints": joints}
        disparity, depth = fovea_disparity(frame)
        info = {"disparity_px": disparity, "fixation_depth_m": depth, "time": frame["time"],
                "step": self._steps}
        return obs, info


class VergenceEnv(_HeadEnv):
    """Vergence on the simulated head: turn the eyes so that both look at the same point.

    Reward: -|u_right - cx_right| in pixels, where u_right is where the point the left eye's
    optical axis meets (from the rendered depth at the left image's principal point) projects in
    the right image; -width where nothing is met. The episode never terminates by itself.
    Actions, observations and episodes: _HeadEnv.
    """

    def _reward(self, info):
        if np.isfinite(info["disparity_px"]):
            return -abs(info["disparity_px"]), False
        return -float(self.head.width), False


class AttentionEnv(_HeadEnv):
    """Attention on the simulated head: fixate one object after another.

    A fixation is both eyes' optical axes on the same object (the segmentation at each eye's
    principal point) with the disparity at the fovea within fixation_disparity_deg (as an angle
    of the right eye: atan(disparity / fx), 1 degree by default, the order of the closed loop's
    vergence errors on round objects). The reward is
    1 for a fixation on an object not fixated before in the episode, else 0; info["fixated"]
    lists the objects fixated so far, info["object"] the one under the left eye's axis ("" for
    none). The episode terminates when every object of the scene has been fixated.
    Actions, observations and episodes: _HeadEnv.
    """

    _channels = ("color", "depth", "segmentation")

    def __init__(self, *args, fixation_disparity_deg=1.0, **kwargs):
        super().__init__(*args, **kwargs)
        if not float(fixation_disparity_deg) > 0:
            raise ValueError("fixation_disparity_deg: expected a positive angle, got %r"
                             % (fixation_disparity_deg,))
        self.fixation_disparity_deg = float(fixation_disparity_deg)
        self._names = dict(self.head.object_ids)  # segmentation id -> object name
        self._fixated = []

    def reset(self, *, seed=None, options=None):
        self._fixated = []
        obs, info = super().reset(seed=seed, options=options)
        frame = self._frame
        info["object"] = self._object_name(_axis_value(frame["left"]["segmentation"],
                                                       frame["left"]["camera"]))
        info["fixated"] = []
        return obs, info

    def _reward(self, info):
        frame = self._frame
        ids = [_axis_value(frame[eye]["segmentation"], frame[eye]["camera"])
               for eye in ("left", "right")]
        name = self._object_name(ids[0])
        info["object"] = name
        reward = 0.0
        on_one = ids[0] != 0 and ids[0] == ids[1]
        fx = frame["right"]["camera"]["fx"]
        converged = (np.isfinite(info["disparity_px"]) and np.degrees(
            np.arctan(abs(info["disparity_px"]) / fx)) <= self.fixation_disparity_deg)
        if on_one and converged and name not in self._fixated:
            self._fixated.append(name)
            reward = 1.0
        info["fixated"] = list(self._fixated)
        return reward, len(self._fixated) == len(self.head.objects)

    def _object_name(self, segment_id):
        return self._names.get(segment_id, "")


def _axis_value(image, camera):
    """The value of image at the camera's principal point (its optical axis)."""
    h, w = image.shape[:2]
    u = min(max(int(round(camera["cx"])), 0), w - 1)
    v = min(max(int(round(camera["cy"])), 0), h - 1)
    return int(image[v, u])


def fovea_disparity(frame):
    """(horizontal disparity in pixels at the fovea, depth in metres) of a rendered frame.

    The point the left eye's optical axis meets: the depth image at the left camera's principal
    point, back-projected; then projected into the right camera. Disparity is u_right - cx_right
    (0: both eyes on the same point, > 0: the right eye looks to the left of it). NaN where the
    axis meets nothing within the far plane.
    """
    left, right = frame["left"], frame["right"]
    cl = left["camera"]
    depth = left["depth"]
    u, v = int(round(cl["cx"])), int(round(cl["cy"]))
    h, w = depth.shape
    u, v = min(max(u, 0), w - 1), min(max(v, 0), h - 1)
    z = float(depth[v, u])
    if not np.isfinite(z) or z <= 0 or z > FAR_DEPTH_M:
        return float("nan"), float("nan")
    p_left = np.array([(u - cl["cx"]) / cl["fx"] * z, (v - cl["cy"]) / cl["fy"] * z, z, 1.0])
    p_world = np.asarray(cl["world_T_camera"]) @ p_left
    cr = right["camera"]
    p_right = np.linalg.solve(np.asarray(cr["world_T_camera"]), p_world)
    if p_right[2] <= 0:
        return float("nan"), z
    u_right = cr["fx"] * p_right[0] / p_right[2] + cr["cx"]
    return float(u_right - cr["cx"]), z


def check_env(env, seed=0, steps=5):
    """The checks Gymnasium's check_env makes, without Gymnasium: raises AssertionError.

    Spaces are spaces with dtypes and shapes; reset returns (obs, info) with obs in the
    observation space; step returns a 5-tuple of the right types; the same seed and the same
    actions give the same observations and rewards; a bad action raises ValueError.
    """
    for name in ("observation_space", "action_space"):
        space = getattr(env, name)
        assert hasattr(space, "sample") and hasattr(space, "contains"), name + " is not a space"

    def rollout():
        obs, info = env.reset(seed=seed)
        assert isinstance(info, dict), "reset must return (obs, info) with info a dict"
        assert env.observation_space.contains(obs), "reset's observation is outside the space"
        env.action_space.seed(seed)
        trace = [obs]
        rewards = []
        for _ in range(steps):
            action = env.action_space.sample()
            assert env.action_space.contains(action)
            result = env.step(action)
            assert isinstance(result, tuple) and len(result) == 5, "step must return a 5-tuple"
            obs, reward, terminated, truncated, info = result
            assert env.observation_space.contains(obs), "step's observation is outside the space"
            assert isinstance(reward, float), "reward must be a float"
            assert isinstance(terminated, bool) and isinstance(truncated, bool)
            assert isinstance(info, dict)
            trace.append(obs)
            rewards.append(reward)
        return trace, rewards

    first, first_rewards = rollout()
    second, second_rewards = rollout()
    assert first_rewards == second_rewards, "the same seed and actions gave other rewards"
    for a, b in zip(first, second):
        for key in a:
            assert np.array_equal(a[key], b[key]), "the same seed gave another observation " + key
    frame = env.render()
    assert frame is None or (frame.dtype == np.uint8 and frame.ndim == 3)
    for bad in (np.zeros(3), np.full(4, np.nan)):
        try:
            env.step(bad)
        except ValueError:
            pass
        else:
            raise AssertionError("a bad action %r was accepted" % (bad,))


try:
    import gymnasium as _gymnasium

    _gymnasium.register(id="smart/Vergence-v0", entry_point="smart.envs:VergenceEnv")
    _gymnasium.register(id="smart/Attention-v0", entry_point="smart.envs:AttentionEnv")
except Exception:  # no Gymnasium, or registered already
    pass
