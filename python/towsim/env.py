"""A learning environment for depth control, in Gymnasium's API shape (reset/step/render,
observation_space/action_space), in pure Python on towsim.Simulation. It does not import
gymnasium; docs/python.md shows the one line that makes it a ``gymnasium.Env``."""

import math

import numpy as np

from ._errors import SimulationError
from ._scene import as_scene
from ._simulation import Simulation


class Box:
    """A box of arrays, shaped like ``gymnasium.spaces.Box(low, high, shape, dtype, seed)``:
    ``low``, ``high``, ``shape``, ``dtype``, ``sample()``, ``contains(x)``, ``seed(n)``."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.dtype = np.dtype(dtype)
        if shape is None:
            shape = np.broadcast(np.asarray(low), np.asarray(high)).shape
        self.shape = tuple(shape)
        self.low = np.broadcast_to(np.asarray(low, self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, self.dtype), self.shape).copy()
        if np.any(self.low > self.high):
            raise ValueError("Box: low must not exceed high")
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """A uniform sample (bounds finite), as float32 arrays."""
        lo = np.where(np.isfinite(self.low), self.low, -1.0)
        hi = np.where(np.isfinite(self.high), self.high, 1.0)
        return self._rng.uniform(lo, hi).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and bool(np.all(x >= self.low))
                and bool(np.all(x <= self.high)))

    def __repr__(self):
        return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"


#: The observation's features, in the default order.
FEATURES = ("depth_error", "depth_rate", "pitch", "pitch_rate", "weight_position",
            "weight_velocity", "target_depth")


def default_reward(env, sample, action, previous_action):
    """−|z − z_target| / |z_target| minus ``action_rate_penalty`` (a − a_prev)²; before
    control starts (no target) only the penalty."""
    penalty = env.action_rate_penalty * (action - previous_action) ** 2
    target = sample["target_z_m"]
    if not math.isfinite(target):
        return -penalty
    return -abs(sample["vehicle_z_m"] - target) / abs(target) - penalty


class DepthControlEnv:
    """Depth control of the towed vehicle by its shifting weight, one control period a step.

    - **observation** (float32, each feature divided by its scale, clipped to ±``obs_clip``):
      depth error (sensor reading − target) / 2 m, depth rate / 0.5 m/s, vehicle pitch / 10°,
      pitch rate / 10°/s, weight position / its travel limit, weight velocity (mean over the
      last step) / its speed limit, target depth / the deepest target. ``observation`` picks
      and orders features (FEATURES); ``scales`` changes scales. The target is the one the
      next action is applied against (before control starts: the first one).
    - **action**: one number in [−1, 1], the weight's speed command as a fraction of
      ``action_scale`` (default ``vehicle.weight.max_speed``; 1.0 makes it m/s), held for
      ``action_repeat`` control periods (``controller.period``); the drive limits it as it
      limits the PID.
    - **reward**: ``reward_fn(env, sample, action, previous_action)``, by default
      −|z − z_target| / |z_target| − ``action_rate_penalty`` (a − a_prev)².
    - **terminated**: numerical trouble (reward ``failure_reward``; info["failure"] says what)
      or the vehicle outside ``depth_band`` (z_min, z_max) [m] (default: the targets ± 5 m,
      below the surface). **truncated**: at the scene's ``simulation.duration``.
    - ``reset(seed)`` sets ``waves.seed`` and ``sensor.depth.seed`` to seed (in [0, 2^31 − 1])
      and seeds the episode generator with it; ``reset()`` draws the next episode's seed from
      that generator (seeded 0 until a seed is given), so unseeded episodes differ and repeat
      from run to run, as Gymnasium expects. The very first unseeded reset keeps the scene's
      own seeds (the scene's ``towsim run``). info["seed"] is the seed used (None: the scene's).
      ``options={"set": {...}}`` overrides more keys for the episode.
      ``start="control"`` (default) runs the free towing before the first target inside
      reset(), where commands have no effect; a number starts at that time instead.
    - ``render()``: an RGB array (towsim.Renderer, OSMesa); ``result()``: the episode as a
      towsim.RunResult (its timeseries and summary.json as ``towsim run`` gives them).

    The scene's ``controller.mode`` is set to external.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}
    #: The space class: towsim.env.Box, or gymnasium.spaces.Box in a gymnasium subclass.
    space = Box

    def __init__(self, scene, set=None, *, observation=FEATURES, scales=None, obs_clip=10.0,
                 action_scale=None, action_repeat=1, action_rate_penalty=0.01,
                 depth_band=None, reward_fn=default_reward, failure_reward=-10.0,
                 start="control", render_mode="rgb_array", render_size=(640, 360),
                 camera="follow"):
        base = as_scene(scene, set)
        if base.controller_mode != "external":
            base = base.with_set({"controller.mode": "external"})
        self.scene = base
        unknown = [f for f in observation if f not in FEATURES]
        if unknown:
            raise ValueError(f"observation: unknown features {unknown}; known: {FEATURES}")
        self.features = tuple(observation)
        schedule = base.schedule
        if not schedule:
            raise ValueError("DepthControlEnv: the scene has no controller.schedule (no target "
                             "depth to track)")
        self._schedule = schedule
        depths = [z for _, z in schedule]
        self.scales = {"depth_error": 2.0, "depth_rate": 0.5, "pitch": 10.0, "pitch_rate": 10.0,
                       "weight_position": base.weight_travel_limit,
                       "weight_velocity": base.weight_max_speed,
                       "target_depth": max(abs(z) for z in depths) or 1.0}
        for k, v in (scales or {}).items():
            if k not in self.scales:
                raise ValueError(f"scales: unknown feature {k!r}; known: {FEATURES}")
            if not v > 0:
                raise ValueError(f"scales[{k!r}] must be > 0, got {v}")
            self.scales[k] = float(v)
        self.obs_clip = float(obs_clip)
        self.action_scale = float(base.weight_max_speed if action_scale is None else action_scale)
        if not self.action_scale > 0:
            raise ValueError(f"action_scale must be > 0, got {action_scale}")
        self.action_repeat = int(action_repeat)
        if self.action_repeat < 1:
            raise ValueError(f"action_repeat must be >= 1, got {action_repeat}")
        self.action_rate_penalty = float(action_rate_penalty)
        self.reward_fn = reward_fn
        self.failure_reward = float(failure_reward)
        if depth_band is None:
            depth_band = (min(depths) - 5.0, min(max(depths) + 5.0, 0.0))
        self.depth_band = (float(depth_band[0]), float(depth_band[1]))
        if not self.depth_band[0] < self.depth_band[1]:
            raise ValueError(f"depth_band must be (z_min, z_max) with z_min < z_max, got "
                             f"{depth_band}")
        self.start = start
        self.render_mode = render_mode
        self.render_size = render_size
        self.camera = camera

        self.dt = base.dt
        self.steps_per_control = max(1, round(base.controller_period / self.dt))
        self.steps_per_action = self.steps_per_control * self.action_repeat
        n = len(self.features)
        self.observation_space = self.space(-self.obs_clip, self.obs_clip, (n,), np.float32)
        self.action_space = self.space(-1.0, 1.0, (1,), np.float32)
        self.sim = None
        self._renderer = None
        self._done = True
        self._seed_rng = np.random.default_rng(0)  # draws the seeds of unseeded episodes
        self._episodes = 0
        self._seed = None

    # The target the drive applies at time t (engine/pid.h TargetAt), or None.
    def target_at(self, t):
        z = None
        for te, ze in self._schedule:
            if te <= t + 1e-9:
                z = ze
        return z

    def _start_steps(self):
        """Steps run in reset(): to the first control instant whose command meets a target, or
        to the first control instant at or after ``start``. The drive's control instants are
        after steps 1, 1 + n, 1 + 2n, … (n steps per control period), as for the built-in PID,
        whose first command follows the first step; a command set there acts over the next
        step, as the PID's does."""
        spc = self.steps_per_control
        if self.start == "control":
            t0 = self._schedule[0][0]
            k = max(0, math.ceil((t0 / self.dt - 1.0) / spc - 1e-9))
            return k * spc + 1
        if float(self.start) < 0:
            raise ValueError(f"start must be 'control' or a time >= 0, got {self.start!r}")
        k = max(0, math.ceil((float(self.start) / self.dt - 1.0) / spc - 1e-9))
        return k * spc + 1

    def reset(self, seed=None, options=None):
        scene = self.scene
        sets = {}
        if seed is not None:
            if not 0 <= int(seed) <= 2**31 - 1:
                raise ValueError(f"reset(): seed must be in [0, 2^31 - 1], got {seed!r}")
            self._seed_rng = np.random.default_rng(int(seed))
        elif self._episodes > 0:
            seed = int(self._seed_rng.integers(0, 2**31 - 1, endpoint=True))
        self._episodes += 1
        self._seed = None if seed is None else int(seed)
        if seed is not None:
            sets = {"waves.seed": int(seed), "sensor.depth.seed": int(seed)}
        if options and options.get("set"):
            sets.update(options["set"])
        if sets:
            scene = scene.with_set(sets)
        if seed is not None:
            self.action_space.seed(seed)
        self.sim = Simulation(scene)
        self._done = False
        self._previous_action = 0.0
        self._failure = None
        try:
            self.sim.step(self._start_steps())
        except SimulationError as e:
            self._failure = str(e)
        self._weight_before = self.sim.sample()["weight_pos_m"]
        sample = self.sim.sample()
        return self._observation(sample, 0.0), self._info(sample)

    def step(self, action):
        if self._done:
            raise RuntimeError("step(): the episode is over (or never began): call reset()")
        a = np.asarray(action, dtype=float).reshape(-1)
        if a.size != 1 or not math.isfinite(a[0]):
            raise ValueError(f"step(): the action must be one finite number, got {action!r}")
        a = min(1.0, max(-1.0, float(a[0])))
        self.sim.set_weight_command(a * self.action_scale)
        before = self.sim.sample()["weight_pos_m"]
        failure = self._failure
        if failure is None:
            try:
                self.sim.step(self.steps_per_action)
            except SimulationError as e:
                failure = self._failure = str(e)
        sample = self.sim.sample()
        rate = (sample["weight_pos_m"] - before) / (self.steps_per_action * self.dt)
        z = sample["vehicle_z_m"]
        if failure is not None or not math.isfinite(z):
            reward, terminated = self.failure_reward, True
        else:
            reward = float(self.reward_fn(self, sample, a, self._previous_action))
            terminated = not (self.depth_band[0] <= z <= self.depth_band[1])
        truncated = not terminated and self.sim.step_count >= self.sim.scene_steps
        self._previous_action = a
        self._done = terminated or truncated
        return self._observation(sample, rate), reward, terminated, truncated, self._info(sample)

    def _observation(self, sample, weight_rate):
        target = self.target_at(sample["t_s"])
        if target is None:
            target = self._schedule[0][1]
        vehicle = self.sim.vehicle
        raw = {
            "depth_error": sample["measured_z_m"] - target,
            "depth_rate": vehicle.velocity[2],
            "pitch": sample["vehicle_pitch_deg"],
            # Nose up positive: x forward, z up, so y points to port and nose up is −ω_y.
            "pitch_rate": -math.degrees(vehicle.angular_velocity[1]),
            "weight_position": sample["weight_pos_m"],
            "weight_velocity": weight_rate,
            "target_depth": target,
        }
        obs = np.array([raw[f] / self.scales[f] for f in self.features], dtype=np.float64)
        obs = np.nan_to_num(obs, nan=0.0)
        return np.clip(obs, -self.obs_clip, self.obs_clip).astype(np.float32)

    def _info(self, sample):
        target = self.target_at(sample["t_s"])
        return {"t_s": sample["t_s"], "sample": sample,
                "target_z_m": self._schedule[0][1] if target is None else target,
                "failure": self._failure, "seed": self._seed}

    def render(self):
        """The system now as an RGB array (height x width x 3, uint8)."""
        if self.sim is None:
            raise RuntimeError("render(): call reset() first")
        if self._renderer is None:
            from .rendering import Renderer

            self._renderer = Renderer(self.scene, *self.render_size, camera=self.camera)
        return self._renderer.render(self.sim)

    def result(self):
        """The episode so far as a towsim.RunResult (samples at the output interval)."""
        if self.sim is None:
            raise RuntimeError("result(): call reset() first")
        return self.sim.result()

    def close(self):
        self._renderer = None
