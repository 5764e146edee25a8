"""towsim.DepthControlEnv: Gymnasium's API contract, seeding, and the PID through it."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest

import towsim
from conftest import HELD_M, SHORT

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "python"


def make(scene_path, **kw):
    return towsim.DepthControlEnv(scene_path, set=SHORT, **kw)


def test_api_contract(scene_path):
    env = make(scene_path)
    assert env.observation_space.shape == (7,) and env.action_space.shape == (1,)
    assert env.observation_space.dtype == np.float32
    assert np.all(env.action_space.low == -1) and np.all(env.action_space.high == 1)
    obs, info = env.reset(seed=3)
    assert env.observation_space.contains(obs)
    # reset ran the free towing: the first action meets the first target (t = 5 s).
    assert info["t_s"] == pytest.approx(5.0) and info["target_z_m"] == -15.5
    steps, rewards = 0, []
    truncated = terminated = False
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample() * 0.2)
        assert env.observation_space.contains(obs) and obs.dtype == np.float32
        assert isinstance(reward, float) and reward <= 0
        rewards.append(reward)
        steps += 1
    assert truncated and not terminated  # at the scene's 30 s
    assert steps == 3000 - 500 and info["t_s"] == pytest.approx(30.0)  # after reset's 500
    with pytest.raises(RuntimeError, match="reset"):
        env.step([0.0])
    r = env.result()
    assert r.complete and len(r) == 301


def test_observation_scaling_and_the_default_reward(scene_path):
    env = make(scene_path)
    obs, info = env.reset()
    s = info["sample"]
    f = dict(zip(env.features, obs))
    assert f["depth_error"] == pytest.approx((s["measured_z_m"] + 15.5) / 2, rel=1e-6)
    assert f["target_depth"] == pytest.approx(-15.5 / 15.5)
    assert f["weight_position"] == pytest.approx(0.0, abs=HELD_M / 0.4)  # scaled by the 0.4 m limit
    obs, reward, *_ , info = env.step([1.0])
    s = info["sample"]
    assert s["weight_command_mps"] == pytest.approx(0.2)  # a = 1: the speed limit
    expected = -abs(s["vehicle_z_m"] + 15.5) / 15.5 - 0.01 * (1.0 - 0.0) ** 2
    assert reward == pytest.approx(expected)
    # The drive takes a command at the end of the next step: the weight moves from the second.
    obs, *_ = env.step([1.0])
    assert dict(zip(env.features, obs))["weight_velocity"] == pytest.approx(1.0, abs=0.05)


def test_pitch_rate_matches_the_pitch_it_changes(scene_path):
    env = make(scene_path, observation=("pitch", "pitch_rate"), scales={"pitch": 1, "pitch_rate": 1},
               action_repeat=1)
    env.reset()
    rates, pitches = [], []
    for _ in range(300):
        obs, *_ = env.step([0.5])
        pitches.append(obs[0])
        rates.append(obs[1])
    # The sign and the unit: central differences of the pitch [deg] over 0.02 s against the
    # rate [deg/s]. They agree to within 10 % of the largest rate (measured, while the weight is
    # driven; 1-4 % with it still), not to the bit: the rate read after a step is the velocity
    # the step's impulses left, which the next step's solve (the weight's slider among it)
    # changes again before it moves the body. 20 % bounds that; a wrong sign or radians would be
    # off by 200 % or 98 %.
    p = np.array(pitches, dtype=float)
    fd = (p[2:] - p[:-2]) / 0.02
    np.testing.assert_allclose(fd, rates[1:-1], rtol=0, atol=0.2 * np.max(np.abs(rates)))


def test_seed_sets_the_sea_and_the_sensor(scene_path):
    noisy = {**SHORT, "waves.type": "jonswap", "sensor.depth.noise_std": 0.05}
    env = towsim.DepthControlEnv(scene_path, set=noisy)

    def episode(seed):
        obs, _ = env.reset(seed=seed)
        out = [obs]
        for _ in range(50):
            out.append(env.step([0.3])[0])
        return np.array(out)

    a, b, c = episode(1), episode(1), episode(2)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)
    assert env.sim.scene.to_yaml().count("seed: 2") == 2  # waves.seed and sensor.depth.seed


def test_bad_input(scene_path):
    with pytest.raises(ValueError, match="unknown features"):
        make(scene_path, observation=("depth", "pitch"))
    env = make(scene_path)
    with pytest.raises(RuntimeError, match="reset"):
        env.step([0.0])
    env.reset()
    with pytest.raises(ValueError, match="one finite number"):
        env.step([float("nan")])
    with pytest.raises(ValueError, match="one finite number"):
        env.step([0.1, 0.2])


def test_unseeded_resets_draw_new_seeds_reproducibly(scene_path):
    env, other = make(scene_path), make(scene_path)
    assert env.reset()[1]["seed"] is None  # the first: the scene's own seeds
    drawn = [env.reset()[1]["seed"] for _ in range(3)]
    assert len(set(drawn)) == 3 and all(0 <= s <= 2**31 - 1 for s in drawn)
    assert env.reset(seed=5)[1]["seed"] == 5
    after = [env.reset()[1]["seed"] for _ in range(2)]
    other.reset(seed=5)
    assert [other.reset()[1]["seed"] for _ in range(2)] == after  # reproducible from the seed
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=2**31)


def test_leaving_the_depth_band_terminates(scene_path):
    env = make(scene_path, depth_band=(-15.6, -15.4))
    env.reset()
    terminated = False
    for _ in range(2000):
        *_, terminated, truncated, info = env.step([1.0])
        if terminated:
            break
    assert terminated and not (-15.6 <= info["sample"]["vehicle_z_m"] <= -15.4)


def test_the_pid_through_the_env_gets_the_cli_result(scene_path):
    spec = importlib.util.spec_from_file_location("pid_through_env",
                                                  EXAMPLES / "pid_through_env.py")
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    python_pid = example.run_pid_episode(scene_path, set=SHORT)
    builtin = towsim.run(scene_path, set=SHORT)
    assert python_pid.complete
    # The same PID arithmetic, the same limits, applied at the same instant: the same run. Only
    # weight_command_mps differs: a row of the built-in PID's run shows the command it has just
    # computed from that row's state, a row of an external run the command in force, set before
    # the last step (the caller answers after the row is taken).
    assert python_pid.summary["stages"] == builtin.summary["stages"]
    for name, values in builtin.timeseries.items():
        if name != "weight_command_mps":
            np.testing.assert_array_equal(python_pid.timeseries[name], values, err_msg=name)


def test_render_returns_an_rgb_image(scene_path):
    env = make(scene_path, render_size=(160, 96))
    env.reset()
    img = env.render()
    assert img.shape == (96, 160, 3) and img.dtype == np.uint8
    assert img.std() > 5  # a picture, not a blank buffer
